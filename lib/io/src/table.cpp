#include "granvisc/io/table.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "granvisc/io/npy.hpp"
#include "granvisc/io/number.hpp"

namespace granvisc::io {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool allowed(const std::vector<std::size_t>& widths, std::size_t w) {
    return std::find(widths.begin(), widths.end(), w) != widths.end();
}

std::string widths_text(const std::vector<std::size_t>& widths) {
    std::string s;
    for (std::size_t i = 0; i < widths.size(); ++i)
        s += (i == 0 ? "" : (i + 1 == widths.size() ? " or " : ", ")) + std::to_string(widths[i]);
    return s;
}

std::string trim(std::string_view v) {
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r')) v.remove_suffix(1);
    return std::string(v);
}

/// One CSV field as a number: from_chars, plus the spellings of Python and spreadsheets.
bool parse_number(std::string_view f, double& v) {
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
    if (!f.empty() && f.front() == '+') f.remove_prefix(1);
    if (f.empty()) return false;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec == std::errc() && r.ptr == f.data() + f.size()) return true;
    std::string low(f);
    for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (low == "nan" || low == "-nan") {
        v = nan;
        return true;
    }
    if (low == "inf" || low == "infinity") {
        v = std::numeric_limits<double>::infinity();
        return true;
    }
    if (low == "-inf" || low == "-infinity") {
        v = -std::numeric_limits<double>::infinity();
        return true;
    }
    return false;
}

/// Rows of a text table before their width is known.
struct TextRows {
    std::vector<std::vector<double>> values;
    std::vector<std::string> error;
    std::vector<std::size_t> line;
    void push(std::vector<double> row, std::string e, std::size_t ln) {
        values.push_back(std::move(row));
        error.push_back(std::move(e));
        line.push_back(ln);
    }
};

/// The table: the width of the header (when it has an allowed count) or of the first good row
/// with an allowed count; every row with another count is a bad row, and a bad row's values NaN.
void finish(Table& t, TextRows& r, const std::vector<std::size_t>& widths) {
    if (t.width == 0)
        for (std::size_t i = 0; i < r.values.size(); ++i)
            if (r.error[i].empty() && allowed(widths, r.values[i].size())) {
                t.width = r.values[i].size();
                break;
            }
    const std::size_t n = r.values.size();
    t.rows = n;
    t.storage.assign(n * t.width, nan);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& row = r.values[i];
        std::string& e = r.error[i];
        if (e.empty() && row.size() != t.width)
            e = std::to_string(row.size()) + " values: expected " +
                (t.width ? std::to_string(t.width) : widths_text(widths));
        if (e.empty()) std::copy(row.begin(), row.end(), t.storage.begin() + static_cast<std::ptrdiff_t>(i * t.width));
        else t.bad.push_back({i, r.line[i], e});
    }
    t.values = t.storage.data();
    t.line = std::move(r.line);
}

Table read_csv(std::string_view b, const std::vector<std::size_t>& widths) {
    Table t;
    t.format = TableFormat::csv;
    TextRows rows;
    std::vector<double> row;
    std::size_t pos = 0, line = 0;
    bool first = true;
    while (pos < b.size()) {
        std::size_t end = b.find('\n', pos);
        if (end == std::string::npos) end = b.size();
        const std::string_view ln(b.data() + pos, end - pos);
        pos = end + 1;
        ++line;
        const std::string_view content = ln.substr(0, ln.find_last_not_of(" \t\r") + 1);
        if (content.empty() || content.find_first_not_of(" \t") == std::string_view::npos) continue;
        if (content[content.find_first_not_of(" \t")] == '#') continue;
        row.clear();
        std::string error;
        std::size_t f0 = 0;
        std::vector<std::string> names;
        while (true) {
            const std::size_t c = content.find(',', f0);
            const std::string_view field =
                content.substr(f0, c == std::string_view::npos ? std::string_view::npos : c - f0);
            double v = 0;
            if (parse_number(field, v)) row.push_back(v);
            else {
                if (error.empty()) {  // appended: g++ 12 warns falsely (-Wrestrict) on "'" + string
                    error = "'";
                    error += trim(field);
                    error += "' is not a number";
                }
                names.push_back(trim(field));
            }
            if (c == std::string_view::npos) break;
            f0 = c + 1;
        }
        if (first && row.empty() && !names.empty()) {  // a header line: names only
            t.header = names;
            if (allowed(widths, names.size())) t.width = names.size();
            first = false;
            continue;
        }
        first = false;
        if (!error.empty()) row.resize(row.size() + names.size(), nan);
        rows.push(row, error, line);
    }
    finish(t, rows, widths);
    return t;
}

Table read_jsonl(std::string_view b, const std::vector<std::size_t>& widths, const std::vector<std::string>& keys) {
    Table t;
    t.format = TableFormat::jsonl;
    TextRows rows;
    std::size_t pos = 0, line = 0;
    std::vector<double> row;
    auto add = [&](const nlohmann::json& v, std::string& error, const std::string& where) {
        if (v.is_number()) row.push_back(v.get<double>());
        else if (v.is_null()) row.push_back(nan);
        else if (error.empty()) error = where + v.dump() + " is not a number";
    };
    while (pos < b.size()) {
        std::size_t end = b.find('\n', pos);
        if (end == std::string::npos) end = b.size();
        const std::string ln = trim(std::string_view(b.data() + pos, end - pos));
        pos = end + 1;
        ++line;
        if (ln.empty()) continue;
        row.clear();
        std::string error;
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(ln);
        } catch (const nlohmann::json::parse_error&) {
            error = "not a JSON value";
        }
        if (error.empty()) {
            if (j.is_array()) {
                for (const auto& v : j) add(v, error, "");
            } else if (j.is_object()) {
                for (const auto& [k, v] : j.items())
                    if (std::find(keys.begin(), keys.end(), k) == keys.end() && error.empty())
                        error = "unknown key \"" + k + "\" (expected " + [&] {
                            std::string s;
                            for (const auto& x : keys) s += (s.empty() ? "\"" : ", \"") + x + "\"";
                            return s;
                        }() + ")";
                for (const auto& k : keys) {
                    if (!j.contains(k)) continue;
                    const auto& v = j[k];
                    if (v.is_array())
                        for (const auto& x : v) add(x, error, "\"" + k + "\": ");
                    else add(v, error, "\"" + k + "\": ");
                }
            } else {
                error = "expected an array of numbers or an object";
            }
        }
        if (!error.empty()) row.clear();
        rows.push(row, error, line);
    }
    finish(t, rows, widths);
    return t;
}

Table read_npy(std::string_view b, const std::string& what, const std::vector<std::size_t>& widths) {
    const NpyHeader a = parse_npy_header(b, what);
    Table t;
    t.format = TableFormat::npy;
    t.header = a.fields;
    std::size_t rows = 0, w = 0;
    std::vector<std::size_t> shape = a.shape;
    if (!a.fields.empty()) shape.push_back(a.fields.size());
    if (shape.size() == 1) {
        rows = 1;
        w = shape[0];
    } else if (shape.size() == 2) {
        rows = shape[0];
        w = shape[1];
    } else {
        std::string s;
        for (std::size_t d : shape) s += (s.empty() ? "" : ", ") + std::to_string(d);
        throw std::invalid_argument(what + ": .npy shape (" + s + "): expected (n, " + widths_text(widths) + ")");
    }
    if (!allowed(widths, w))
        throw std::invalid_argument(what + ": .npy rows of " + std::to_string(w) + " values: expected " +
                                    widths_text(widths));
    t.width = w;
    t.rows = rows;
    if (a.fortran_order && a.shape.size() == 2) {
        NpyArray c = parse_npy(b, what);  // transposed to C order
        t.storage = std::move(c.data);
        t.values = t.storage.data();
    } else {
        if (a.data_offset % alignof(double) != 0) {  // not aligned for direct reading: copy
            t.storage.resize(a.values);
            std::memcpy(t.storage.data(), b.data() + a.data_offset, a.values * sizeof(double));
            t.values = t.storage.data();
        } else {
            t.values = reinterpret_cast<const double*>(b.data() + a.data_offset);
        }
    }
    return t;
}

}  // namespace

const char* to_string(TableFormat f) {
    return f == TableFormat::npy ? "npy" : (f == TableFormat::jsonl ? "jsonl" : "csv");
}

TableFormat sniff_table_format(std::string_view b) {
    if (b.size() >= 6 && b.substr(0, 6) == std::string_view("\x93NUMPY", 6)) return TableFormat::npy;
    const std::size_t i = b.find_first_not_of(" \t\r\n");
    if (i != std::string::npos && (b[i] == '[' || b[i] == '{')) return TableFormat::jsonl;
    return TableFormat::csv;
}

Table read_table(std::string_view bytes, const std::string& what, const std::vector<std::size_t>& widths,
                 const std::vector<std::string>& object_keys) {
    switch (sniff_table_format(bytes)) {
        case TableFormat::npy: return read_npy(bytes, what, widths);
        case TableFormat::jsonl: return read_jsonl(bytes, widths, object_keys);
        case TableFormat::csv: break;
    }
    return read_csv(bytes, widths);
}

std::string table_header_bytes(TableFormat format, const std::vector<std::string>& names, std::size_t rows) {
    if (format == TableFormat::npy) return npy_structured_header(rows, names);
    if (format == TableFormat::jsonl) return std::string();
    std::string s;
    for (std::size_t k = 0; k < names.size(); ++k) s += (k ? "," : "") + names[k];
    return s + '\n';
}

void append_table_rows(TableFormat format, const std::vector<std::string>& names, std::size_t rows, const double* v,
                       std::string& s) {
    const std::size_t w = names.size();
    if (format == TableFormat::npy) {
        s.append(reinterpret_cast<const char*>(v), rows * w * sizeof(double));
        return;
    }
    if (format == TableFormat::csv) {
        for (std::size_t i = 0; i < rows; ++i) {
            for (std::size_t k = 0; k < w; ++k) {
                if (k) s += ',';
                append_shortest(s, v[i * w + k]);
            }
            s += '\n';
        }
        return;
    }
    for (std::size_t i = 0; i < rows; ++i) {
        s += '{';
        for (std::size_t k = 0; k < w; ++k) {
            if (k) s += ',';
            s += '"';
            s += names[k];
            s += "\":";
            const double x = v[i * w + k];
            if (std::isfinite(x)) append_shortest(s, x);
            else s += "null";
        }
        s += "}\n";
    }
}

std::string table_bytes(TableFormat format, const std::vector<std::string>& names, std::size_t rows, const double* v) {
    std::string s = table_header_bytes(format, names, rows);
    append_table_rows(format, names, rows, v, s);
    return s;
}

}  // namespace granvisc::io
