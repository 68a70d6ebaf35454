// granvisc scenes: a flag's text as the value of its parameter (see parse_flag_value in
// scene.hpp).
#include <cmath>

#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/scene/number_text.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::scene {

using nlohmann::json;

namespace {

/// The items of a list: separated by commas or white space.
std::vector<std::string> items(const std::string& s) {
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
}

}  // namespace

json parse_flag_value(const Parameter& p, const std::string& text, const std::string& typed_flag) {
    const std::string f = typed_flag.empty() ? flag(p) : typed_flag;
    auto number = [&](const std::string& s) {
        const NumberText n = parse_number_text(s);
        if (!n.ok) throw SceneError(f + " " + io::quote(s) + " " + n.why);
        return n.value;
    };
    auto text_of = [&](const std::string& s) {  // JSON strings are UTF-8: the scene is recorded as JSON
        try {
            (void)json(s).dump();
        } catch (const json::type_error&) {
            throw SceneError(f + " " + io::quote(s) + ": expected UTF-8 text");
        }
        return s;
    };
    auto list = [&](const char* what) {
        const std::vector<std::string> v = items(text);
        if (v.empty())
            throw SceneError(f + " " + io::quote(text) + ": expected at least one " +
                             (p.choices.empty() ? std::string(what) : "of " + rheology::join_names(p.choices)));
        return v;
    };
    switch (p.kind) {
        case ParamKind::number: return number(text);
        case ParamKind::integer: {
            const double v = number(text);
            if (std::floor(v) != v) throw SceneError(f + " " + io::quote(text) + " is not a whole number");
            return v;  // converted by resolve() after its range check
        }
        case ParamKind::boolean:
            if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
            if (text == "false" || text == "0" || text == "no" || text == "off") return false;
            throw SceneError(f + " " + io::quote(text) + ": expected true or false");
        case ParamKind::text: return text_of(text);
        case ParamKind::numbers: {
            json a = json::array();
            for (const auto& s : list("number")) a.push_back(number(s));
            return a;
        }
        case ParamKind::names: {
            json a = json::array();
            for (const auto& s : list("name")) a.push_back(text_of(s));
            return a;
        }
    }
    return text;
}

}  // namespace granvisc::scene
