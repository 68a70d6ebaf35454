#include "granvisc/scene/scene.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/scene/material_keys.hpp"
#include "granvisc/scene/number_text.hpp"

namespace granvisc::scene {

using nlohmann::json;

namespace {

std::string split_section(const std::string& path, std::string& name) {
    const auto dot = path.find('.');
    if (dot == std::string::npos) {
        name.clear();
        return path;
    }
    name = path.substr(dot + 1);
    return path.substr(0, dot);
}

/// A scene value in a message: its JSON text, escaped and cut (io::quote, without the quotes
/// for numbers and literals). Values are depth-limited when read, so dump() cannot recurse deep.
std::string show(const json& v) { return io::shown(v.dump(-1, ' ', false, json::error_handler_t::replace)); }

const char* type_name(Type t) {
    switch (t) {
        case Type::number: return "number";
        case Type::integer: return "integer";
        case Type::boolean: return "boolean";
        case Type::string: return "string";
        case Type::number_list: return "list of numbers";
        case Type::string_list: return "list of strings";
    }
    return "?";
}

std::string range_text(const Key& k) {
    if (!k.choices.empty()) {
        std::string s;
        for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? ", " : "") + k.choices[i];
        return s;
    }
    std::ostringstream o;
    o.precision(6);
    const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
    if (lo && hi) o << (k.min_open ? "(" : "[") << k.min << ", " << k.max << (k.max_open ? ")" : "]");
    else if (lo) o << (k.min_open ? "> " : ">= ") << k.min;
    else if (hi) o << (k.max_open ? "< " : "<= ") << k.max;
    return o.str();
}

/// `typed`: the value as the user typed it (a flag's text), shown instead of v when given.
void check_number(const Key& k, double v, const std::string& where, const std::string& typed = "") {
    if (k.validated) return;  // the parameter struct's validate() checks it (check_material)
    const bool ok = std::isfinite(v) && (k.min_open ? v > k.min : v >= k.min) && (k.max_open ? v < k.max : v <= k.max);
    if (!ok) throw SceneError(out_of_range_message(k, v, where, typed));
}

void check_choice(const Key& k, const std::string& s, const std::string& where) {
    if (k.choices.empty()) return;
    for (const auto& c : k.choices)
        if (c == s) return;
    throw SceneError(where + ": " + rheology::unknown_name_message(choice_kind(k.path), io::shown(s), k.choices));
}

/// Validate one value against its key (type, range, choices); returns it normalised.
json check(const Key& k, const json& v, const std::string& typed = "") {
    const std::string& where = k.path;
    switch (k.type) {
        case Type::number:
            if (!v.is_number()) throw SceneError(where + ": " + show(v) + " is not a number");
            check_number(k, v.get<double>(), where, typed);
            return v.get<double>();
        case Type::integer: {
            if (!v.is_number_integer() && !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
                throw SceneError(where + ": " + show(v) + " is not a whole number");
            check_number(k, v.get<double>(), where, typed);  // the range first: then the conversion is exact
            return static_cast<long long>(v.get<double>());
        }
        case Type::boolean:
            if (!v.is_boolean()) throw SceneError(where + ": " + show(v) + " is not true or false");
            return v;
        case Type::string:
            if (!v.is_string()) throw SceneError(where + ": " + show(v) + " is not a string");
            check_choice(k, v.get<std::string>(), where);
            return v;
        case Type::number_list: {
            if (!v.is_array()) throw SceneError(where + ": " + show(v) + " is not a list of numbers");
            json out = json::array();
            for (std::size_t i = 0; i < v.size(); ++i) {
                const std::string w = where + "[" + std::to_string(i) + "]";
                if (!v[i].is_number()) throw SceneError(w + ": " + show(v[i]) + " is not a number");
                check_number(k, v[i].get<double>(), w);
                out.push_back(v[i].get<double>());
            }
            return out;
        }
        case Type::string_list: {
            if (v.is_string()) {  // a single name stands for a list of one
                check_choice(k, v.get<std::string>(), where);
                return json::array({v});
            }
            if (!v.is_array()) throw SceneError(where + ": " + show(v) + " is not a list of strings");
            for (std::size_t i = 0; i < v.size(); ++i) {
                const std::string w = where + "[" + std::to_string(i) + "]";
                if (!v[i].is_string()) throw SceneError(w + ": " + show(v[i]) + " is not a string");
                check_choice(k, v[i].get<std::string>(), w);
            }
            return v;
        }
    }
    return v;
}

}  // namespace

std::string choice_kind(const std::string& path) {
    const std::string last = path.substr(path.rfind('.') + 1);
    if (last == "yield_surface" || last == "openfoam_model") return rheology::surface_kind;
    if (last == "friction") return rheology::friction_law_kind;
    if (last == "mn_calibration") return rheology::mn_calibration_kind;
    std::string words = last;
    for (char& c : words)
        if (c == '_') c = ' ';
    return words;
}

std::string out_of_range_message(const Key& k, double v, const std::string& where, const std::string& typed) {
    std::ostringstream o;
    o.precision(12);
    o << where << ": ";
    if (typed.empty()) o << v;
    else o << io::shown(typed);
    const std::string range = range_text(k);  // empty: any finite number
    o << (k.unit.empty() ? "" : " " + k.unit) << " is out of range: expected "
      << (range.empty() ? "a finite number" : range);
    return o.str();
}

const Key* Schema::find(const std::string& path) const {
    for (const auto& k : keys)
        if (k.path == path) return &k;
    return nullptr;
}

namespace {

/// The path of the value being read (for messages), duplicate keys and the nesting depth,
/// followed through the parser's events.
class ReadGuard {
public:
    explicit ReadGuard(std::string file) : file_(std::move(file)) {}

    bool event(int depth, json::parse_event_t ev, json& parsed) {
        using E = json::parse_event_t;
        switch (ev) {
            case E::object_start:
            case E::array_start:
                element_starts();
                if (depth >= max_scene_depth)
                    throw SceneError(file_ + ": " + where() + " is nested deeper than " +
                                     std::to_string(max_scene_depth) +
                                     " levels: expected a scene of sections, keys and lists");
                frames_.push_back(Frame{ev == E::object_start, {}, {}, 0});
                break;
            case E::object_end:
            case E::array_end:
                if (!frames_.empty()) frames_.pop_back();
                break;
            case E::key: {
                Frame& f = frames_.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second)
                    throw SceneError(file_ + ": " + where() + " is given twice: expected each key once");
                break;
            }
            case E::value: element_starts(); break;
        }
        return true;
    }

    /// "material.rho", "geometry.tensor[2]"; `pending`: the array element not yet started.
    std::string where(bool pending = false) const {
        std::string w;
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            if (f.object) {
                if (f.key.empty()) continue;
                w += (w.empty() ? "" : ".") + f.key;
            } else {
                const std::size_t idx = pending && i + 1 == frames_.size() ? f.count : (f.count ? f.count - 1 : 0);
                w += "[" + std::to_string(idx) + "]";
            }
        }
        return w.empty() ? "the scene" : io::shown(w, 120);
    }

private:
    struct Frame {
        bool object;
        std::set<std::string> keys;
        std::string key;
        std::size_t count;  ///< arrays: elements started
    };
    void element_starts() {
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().count;
    }
    std::string file_;
    std::vector<Frame> frames_;
};

}  // namespace

json read_scene_file(const std::string& path) {
    const std::string named = "--scene " + io::quote(path, 200);
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw SceneError(named + ": " + std::strerror(errno) + " (expected a JSON scene file)");
    if (S_ISDIR(st.st_mode)) throw SceneError(named + ": is a folder: expected a JSON scene file");
    if (!S_ISREG(st.st_mode))
        throw SceneError(named + ": is not a regular file (a FIFO, device or socket): expected a JSON scene file");
    if (st.st_size > max_scene_bytes)
        throw SceneError(named + ": " + std::to_string(st.st_size) + " bytes: expected a scene file of at most " +
                         std::to_string(max_scene_bytes) + " bytes");
    std::string text;
    {
        const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) throw SceneError(named + ": cannot be read (" + std::strerror(errno) + ")");
        char buf[65536];
        for (;;) {
            const ssize_t n = ::read(fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                const int e = errno;
                ::close(fd);
                throw SceneError(named + ": cannot be read (" + std::strerror(e) + ")");
            }
            if (n == 0) break;
            text.append(buf, static_cast<std::size_t>(n));
            if (text.size() > static_cast<std::size_t>(max_scene_bytes)) {
                ::close(fd);
                throw SceneError(named + ": more than " + std::to_string(max_scene_bytes) +
                                 " bytes: expected a scene file of at most that size");
            }
        }
        ::close(fd);
    }
    ReadGuard guard(named);
    try {
        return json::parse(
            text, [&guard](int depth, json::parse_event_t ev, json& parsed) { return guard.event(depth, ev, parsed); },
            true,
            /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (const auto k = what.find("] "); k != std::string::npos) what = what.substr(k + 2);
        throw SceneError(named + ": not valid JSON (" + io::shown(what, 160) + ")");
    } catch (const json::out_of_range& e) {  // 406: a number beyond the double range, such as 1e400
        std::string what = e.what(), number;
        if (const auto a = what.find('\''), b = what.rfind('\''); a != std::string::npos && b > a)
            number = what.substr(a + 1, b - a - 1);
        throw SceneError(named + ": " + guard.where(true) + ": " + io::shown(number) +
                         " is out of range: expected a finite number (magnitude below 1.8e308)");
    }
}

json resolve(const Schema& schema, const json& file, const json& overrides, const json& typed) {
    json out = json::object();
    out["command"] = schema.command;
    for (const auto& k : schema.keys) {
        std::string name;
        const std::string sec = split_section(k.path, name);
        out[sec][name] = k.value;
    }
    if (!file.is_null()) {
        if (!file.is_object())
            throw SceneError(
                "scene: expected a JSON object with sections material, geometry, numerics, effects, output");
        for (auto it = file.begin(); it != file.end(); ++it) {
            const std::string& sec = it.key();
            if (sec == "command") {
                if (!it.value().is_string() || it.value().get<std::string>() != schema.command)
                    throw SceneError("command: " + show(it.value()) + " does not match the subcommand \"" +
                                     schema.command + "\"");
                continue;
            }
            if (sec == "description" || sec == "$comment") continue;  // free text, kept as is
            if (!out.contains(sec) || !out[sec].is_object())
                throw SceneError(sec + ": unknown section for " + schema.command +
                                 " (expected material, geometry, numerics, effects, output)");
            if (!it.value().is_object()) throw SceneError(sec + ": " + show(it.value()) + " is not an object");
            for (auto jt = it.value().begin(); jt != it.value().end(); ++jt) {
                const std::string path = sec + "." + jt.key();
                const Key* k = schema.find(path);
                if (!k) throw SceneError(path + ": unknown key for " + schema.command);
                if (!jt.value().is_null() || !k->value.is_null()) out[sec][jt.key()] = check(*k, jt.value());
            }
        }
        if (file.contains("description")) out["description"] = file["description"];
    }
    for (auto it = overrides.begin(); it != overrides.end(); ++it) {
        const Key* k = schema.find(it.key());
        if (!k) throw SceneError(it.key() + ": unknown key for " + schema.command);
        std::string name;
        const std::string sec = split_section(it.key(), name);
        const bool has_text = typed.is_object() && typed.contains(it.key()) && typed[it.key()].is_string();
        out[sec][name] = check(*k, it.value(), has_text ? typed[it.key()].get<std::string>() : std::string());
    }
    // Defaults are validated too (a schema bug would otherwise slip through).
    for (const auto& k : schema.keys) {
        const json& v = at(out, k.path);
        if (!v.is_null()) check(k, v);
    }
    check_material(schema, out, typed);
    return out;
}

const json& at(const json& scene, const std::string& path) {
    std::string name;
    const std::string sec = split_section(path, name);
    if (!scene.contains(sec) || !scene.at(sec).contains(name)) throw SceneError(path + ": missing from the scene");
    return scene.at(sec).at(name);
}

json parse_flag_value(const Key& k, const std::string& text) {
    auto number = [&](const std::string& s) {
        const NumberText n = parse_number_text(s);
        if (!n.ok) throw SceneError(k.flag + " " + io::quote(s) + " " + n.why);
        return n.value;
    };
    auto items = [](const std::string& s) {
        std::vector<std::string> out;
        std::string cur;
        for (char c : s) {
            if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                if (!cur.empty()) out.push_back(cur);
                cur.clear();
            } else cur += c;
        }
        if (!cur.empty()) out.push_back(cur);
        return out;
    };
    auto text_of = [&](const std::string& s) {  // JSON strings are UTF-8: the scene is recorded as JSON
        try {
            (void)json(s).dump();
        } catch (const json::type_error&) {
            throw SceneError(k.flag + " " + io::quote(s) + ": expected UTF-8 text");
        }
        return s;
    };
    switch (k.type) {
        case Type::number: return number(text);
        case Type::integer: {
            const double v = number(text);
            if (std::floor(v) != v) throw SceneError(k.flag + " " + io::quote(text) + " is not a whole number");
            return v;  // converted by check() after its range check
        }
        case Type::boolean:
            if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
            if (text == "false" || text == "0" || text == "no" || text == "off") return false;
            throw SceneError(k.flag + " " + io::quote(text) + ": expected true or false");
        case Type::string: return text_of(text);
        case Type::number_list: {
            json a = json::array();
            for (const auto& s : items(text)) a.push_back(number(s));
            return a;
        }
        case Type::string_list: {
            json a = json::array();
            for (const auto& s : items(text)) a.push_back(text_of(s));
            return a;
        }
    }
    return text;
}

std::string markdown_table(const Schema& schema) {
    std::ostringstream o;
    o << "| key | type | unit | default | range | flag | meaning |\n|---|---|---|---|---|---|---|\n";
    for (const auto& k : schema.keys) {
        std::string range = range_text(k);
        o << "| `" << k.path << "` | " << type_name(k.type) << " | " << k.unit << " | `"
          << (k.value.is_null() ? std::string("-") : k.value.dump()) << "` | " << range << " | "
          << (k.flag.empty() ? "" : "`" + k.flag + "`") << " | " << k.help << " |\n";
    }
    return o.str();
}

}  // namespace granvisc::scene
