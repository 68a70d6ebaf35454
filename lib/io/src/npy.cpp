#include "granvisc/io/npy.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace granvisc::io {

namespace {

constexpr char magic[] = "\x93NUMPY";
/// The most float64 values whose byte count a size_t holds.
constexpr std::size_t max_values = std::numeric_limits<std::size_t>::max() / sizeof(double);

bool little_endian_host() {
    const std::uint16_t one = 1;
    unsigned char b = 0;
    std::memcpy(&b, &one, 1);
    return b == 1;
}

/// The text of the header entry `key` up to its delimiter: a quoted string, a tuple, a list, or a word.
std::string header_value(const std::string& h, const std::string& key, const std::string& what) {
    const std::size_t k = h.find("'" + key + "'");
    if (k == std::string::npos) throw std::invalid_argument(what + ": .npy header has no '" + key + "'");
    std::size_t i = h.find(':', k);
    if (i == std::string::npos) throw std::invalid_argument(what + ": .npy header entry '" + key + "' has no value");
    ++i;
    while (i < h.size() && h[i] == ' ') ++i;
    if (i >= h.size()) throw std::invalid_argument(what + ": .npy header entry '" + key + "' has no value");
    const char open = h[i];
    if (open == '\'' || open == '"') {
        const std::size_t e = h.find(open, i + 1);
        if (e == std::string::npos) throw std::invalid_argument(what + ": unterminated string in the .npy header");
        return h.substr(i, e - i + 1);
    }
    if (open == '(' || open == '[') {
        int depth = 0;
        for (std::size_t e = i; e < h.size(); ++e) {
            depth += h[e] == '(' || h[e] == '[';
            depth -= h[e] == ')' || h[e] == ']';
            if (depth == 0) return h.substr(i, e - i + 1);
        }
        throw std::invalid_argument(what + ": unbalanced brackets in the .npy header");
    }
    std::size_t e = i;
    while (e < h.size() && h[e] != ',' && h[e] != '}') ++e;
    std::string v = h.substr(i, e - i);
    while (!v.empty() && v.back() == ' ') v.pop_back();
    if (v.empty()) throw std::invalid_argument(what + ": .npy header entry '" + key + "' has no value");
    return v;
}

bool is_f8(const std::string& quoted) { return quoted == "'<f8'" || quoted == "'f8'" || quoted == "'float64'"; }

std::string header_block(const std::string& dict) {
    // Version 1.0: magic (6) + version (2) + length (2) + dict + padding + '\n', a multiple of 64.
    std::string h = dict;
    const std::size_t total = 10 + h.size() + 1;
    h.append((64 - total % 64) % 64, ' ');
    h += '\n';
    if (h.size() > 65535) throw std::invalid_argument(".npy header too long for version 1.0");
    std::string out(magic, 6);
    out += '\x01';
    out += '\x00';
    out += static_cast<char>(h.size() & 0xff);
    out += static_cast<char>((h.size() >> 8) & 0xff);
    return out + h;
}

std::string data_bytes(const double* data, std::size_t n) {
    if (!little_endian_host()) throw std::runtime_error(".npy writer: big-endian hosts are not supported");
    return std::string(reinterpret_cast<const char*>(data), n * sizeof(double));
}

}  // namespace

NpyHeader parse_npy_header(std::string_view b, const std::string& what) {
    if (b.size() < 10 || b.compare(0, 6, magic, 6) != 0)
        throw std::invalid_argument(what + ": not a NumPy .npy file (no \\x93NUMPY magic)");
    const unsigned major = static_cast<unsigned char>(b[6]);
    std::size_t len = 0, start = 0;
    if (major == 1) {
        len = static_cast<unsigned char>(b[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(b[9])) << 8);
        start = 10;
    } else if (major == 2 || major == 3) {
        if (b.size() < 12) throw std::invalid_argument(what + ": truncated .npy header");
        for (int i = 3; i >= 0; --i) len = (len << 8) | static_cast<unsigned char>(b[8 + i]);
        start = 12;
    } else {
        throw std::invalid_argument(what + ": .npy format version " + std::to_string(major) + ": expected 1, 2 or 3");
    }
    if (b.size() < start + len) throw std::invalid_argument(what + ": truncated .npy header");
    const std::string h(b.substr(start, len));
    NpyHeader a;
    const std::string descr = header_value(h, "descr", what);
    if (descr.front() == '[') {  // structured: [('name', '<f8'), ...]
        std::size_t i = 1;
        while (true) {
            const std::size_t open = descr.find('(', i);
            if (open == std::string::npos) break;
            const std::size_t close = descr.find(')', open);
            const std::string item = descr.substr(open + 1, close - open - 1);
            const std::size_t q1 = item.find_first_of("'\"");
            const std::size_t q2 = q1 == std::string::npos ? q1 : item.find(item[q1], q1 + 1);
            const std::size_t comma = q2 == std::string::npos ? q2 : item.find(',', q2);
            if (close == std::string::npos || comma == std::string::npos)
                throw std::invalid_argument(what + ": malformed .npy field (" + item + "): expected ('name', '<f8')");
            std::string type = item.substr(comma + 1);
            while (!type.empty() && type.front() == ' ') type.erase(type.begin());
            while (!type.empty() && type.back() == ' ') type.pop_back();
            if (!is_f8(type))
                throw std::invalid_argument(what + ": .npy field " + item.substr(q1, q2 - q1 + 1) + " has dtype " +
                                            type + ": expected float64 ('<f8')");
            a.fields.push_back(item.substr(q1 + 1, q2 - q1 - 1));
            i = close + 1;
        }
        if (a.fields.empty()) throw std::invalid_argument(what + ": .npy structured dtype without fields");
    } else if (!is_f8(descr)) {
        throw std::invalid_argument(what + ": .npy dtype " + descr +
                                    ": expected float64 ('<f8'); convert with "
                                    "numpy.asarray(a, dtype='<f8')");
    }
    a.fortran_order = header_value(h, "fortran_order", what) == "True";
    const std::string shape = header_value(h, "shape", what);
    std::size_t count = 1;
    for (std::size_t i = 1; i < shape.size();) {
        if (shape[i] >= '0' && shape[i] <= '9') {
            std::size_t e = i, v = 0;
            bool overflow = false;
            while (e < shape.size() && shape[e] >= '0' && shape[e] <= '9') {
                const std::size_t digit = static_cast<std::size_t>(shape[e++] - '0');
                overflow |= v > (max_values - digit) / 10;
                v = v * 10 + digit;
            }
            if (overflow || (v != 0 && count > max_values / v))
                throw std::invalid_argument(what + ": .npy shape " + shape + " holds too many values");
            a.shape.push_back(v);
            count *= v;
            i = e;
        } else {
            ++i;
        }
    }
    if (!a.fields.empty()) {
        if (count > max_values / a.fields.size())
            throw std::invalid_argument(what + ": .npy shape " + shape + " holds too many values");
        count *= a.fields.size();
    }
    const std::size_t bytes = count * sizeof(double);
    if (b.size() - start - len < bytes)
        throw std::invalid_argument(what + ": .npy data truncated: " + std::to_string(b.size() - start - len) +
                                    " bytes for " + std::to_string(count) + " float64 values");
    a.data_offset = start + len;
    a.values = count;
    return a;
}

NpyArray parse_npy(std::string_view b, const std::string& what) {
    const NpyHeader hd = parse_npy_header(b, what);
    NpyArray a;
    a.shape = hd.shape;
    a.fields = hd.fields;
    if (!a.fields.empty()) a.shape.push_back(a.fields.size());
    const std::size_t count = hd.values, start = hd.data_offset, len = 0;
    const bool fortran = hd.fortran_order;
    if (!little_endian_host()) throw std::runtime_error(".npy reader: big-endian hosts are not supported");
    a.data.resize(count);
    if (count) std::memcpy(a.data.data(), b.data() + start + len, count * sizeof(double));
    if (fortran && a.shape.size() > 1 && a.fields.empty()) {  // to C order
        std::vector<double> c(count);
        const std::size_t nd = a.shape.size();
        std::vector<std::size_t> idx(nd, 0);
        for (std::size_t f = 0; f < count; ++f) {  // f walks Fortran order (first index fastest)
            std::size_t off = 0;
            for (std::size_t d = 0; d < nd; ++d) off = off * a.shape[d] + idx[d];
            c[off] = a.data[f];
            for (std::size_t d = 0; d < nd && ++idx[d] == a.shape[d]; ++d) idx[d] = 0;
        }
        a.data.swap(c);
    }
    return a;
}

std::string npy_bytes(const std::vector<std::size_t>& shape, const double* data) {
    std::string s = "(";
    std::size_t n = 1;
    for (std::size_t i = 0; i < shape.size(); ++i) {
        s += (i ? ", " : "") + std::to_string(shape[i]);
        n *= shape[i];
    }
    s += shape.size() == 1 ? ",)" : ")";  // a Python tuple: (n,) but (n, 6)
    return header_block("{'descr': '<f8', 'fortran_order': False, 'shape': " + s + ", }") + data_bytes(data, n);
}

std::string npy_structured_header(std::size_t rows, const std::vector<std::string>& fields) {
    std::string d = "[";
    for (const auto& f : fields) d += "('" + f + "', '<f8'), ";
    if (!fields.empty()) d.resize(d.size() - 2);
    d += "]";
    return header_block("{'descr': " + d + ", 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }");
}

std::string npy_structured_bytes(std::size_t rows, const std::vector<std::string>& fields, const double* data) {
    return npy_structured_header(rows, fields) + data_bytes(data, rows * fields.size());
}

}  // namespace granvisc::io
