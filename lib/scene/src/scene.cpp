#include "granvisc/scene/scene.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace granvisc::scene {

using nlohmann::json;

namespace {

std::string split_section(const std::string& path, std::string& name) {
    const auto dot = path.find('.');
    if (dot == std::string::npos) { name.clear(); return path; }
    name = path.substr(dot + 1);
    return path.substr(0, dot);
}

std::string show(const json& v) {
    std::string s = v.dump();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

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

void check_number(const Key& k, double v, const std::string& where) {
    const bool ok = std::isfinite(v) && (k.min_open ? v > k.min : v >= k.min) && (k.max_open ? v < k.max : v <= k.max);
    if (!ok) {
        std::ostringstream o;
        o.precision(12);
        o << where << ": " << v << (k.unit.empty() ? "" : " " + k.unit) << " is out of range: expected " << range_text(k);
        throw SceneError(o.str());
    }
}

void check_choice(const Key& k, const std::string& s, const std::string& where) {
    if (k.choices.empty()) return;
    for (const auto& c : k.choices) if (c == s) return;
    throw SceneError(where + ": \"" + s + "\" is not one of " + range_text(k));
}

/// Validate one value against its key (type, range, choices); returns it normalised.
json check(const Key& k, const json& v) {
    const std::string& where = k.path;
    switch (k.type) {
        case Type::number:
            if (!v.is_number()) throw SceneError(where + ": " + show(v) + " is not a number");
            check_number(k, v.get<double>(), where);
            return v.get<double>();
        case Type::integer: {
            if (!v.is_number_integer() && !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
                throw SceneError(where + ": " + show(v) + " is not a whole number");
            check_number(k, v.get<double>(), where);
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

const Key* Schema::find(const std::string& path) const {
    for (const auto& k : keys) if (k.path == path) return &k;
    return nullptr;
}

json read_scene_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw SceneError("--scene " + path + ": cannot be read (expected a JSON scene file)");
    try {
        return json::parse(in, nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        throw SceneError("--scene " + path + ": not valid JSON (" + std::string(e.what()) + ")");
    }
}

json resolve(const Schema& schema, const json& file, const json& overrides) {
    json out = json::object();
    out["command"] = schema.command;
    for (const auto& k : schema.keys) {
        std::string name;
        const std::string sec = split_section(k.path, name);
        out[sec][name] = k.value;
    }
    if (!file.is_null()) {
        if (!file.is_object()) throw SceneError("scene: expected a JSON object with sections material, geometry, numerics, effects, output");
        for (auto it = file.begin(); it != file.end(); ++it) {
            const std::string& sec = it.key();
            if (sec == "command") {
                if (!it.value().is_string() || it.value().get<std::string>() != schema.command)
                    throw SceneError("command: " + show(it.value()) + " does not match the subcommand \"" + schema.command + "\"");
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
        out[sec][name] = check(*k, it.value());
    }
    // Defaults are validated too (a schema bug would otherwise slip through).
    for (const auto& k : schema.keys) {
        const json& v = at(out, k.path);
        if (!v.is_null()) check(k, v);
    }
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
        std::size_t used = 0;
        double v = 0;
        try { v = std::stod(s, &used); } catch (const std::exception&) { used = 0; }
        if (used < s.size() && used > 0 && s[used] == '/') {  // a fraction such as 1/600
            std::size_t used2 = 0;
            const std::string den = s.substr(used + 1);
            double d = 0;
            try { d = std::stod(den, &used2); } catch (const std::exception&) { used2 = 0; }
            if (used2 == den.size() && !den.empty() && d != 0) { v /= d; used = s.size(); }
        }
        if (used != s.size() || s.empty()) throw SceneError(k.flag + " '" + s + "' is not a number");
        if (!std::isfinite(v)) throw SceneError(k.flag + " '" + s + "' is not a finite number");
        return v;
    };
    auto items = [](const std::string& s) {
        std::vector<std::string> out;
        std::string cur;
        for (char c : s) {
            if (c == ',' || c == ' ' || c == '\t') { if (!cur.empty()) out.push_back(cur); cur.clear(); }
            else cur += c;
        }
        if (!cur.empty()) out.push_back(cur);
        return out;
    };
    switch (k.type) {
        case Type::number: return number(text);
        case Type::integer: {
            const double v = number(text);
            if (std::floor(v) != v) throw SceneError(k.flag + " '" + text + "' is not a whole number");
            return static_cast<long long>(v);
        }
        case Type::boolean:
            if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
            if (text == "false" || text == "0" || text == "no" || text == "off") return false;
            throw SceneError(k.flag + " '" + text + "': expected true or false");
        case Type::string: return text;
        case Type::number_list: {
            json a = json::array();
            for (const auto& s : items(text)) a.push_back(number(s));
            return a;
        }
        case Type::string_list: {
            json a = json::array();
            for (const auto& s : items(text)) a.push_back(s);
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
