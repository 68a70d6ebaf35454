// granvisc scenes: a parameter's key and flag, the refusals' words, the renamed flags.
#include <sstream>

#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::scene {

using nlohmann::json;
using rheology::ParamGroup;

std::string key_name(const Parameter& p) { return p.degrees ? p.name + "_deg" : p.name; }

std::string section(const Parameter& p) {
    if (!p.section.empty()) return p.section;
    switch (p.group) {
        case ParamGroup::geometry: return "geometry";
        case ParamGroup::material: return "material";
        case ParamGroup::numerics: return "numerics";
        case ParamGroup::effects: return "effects";
        case ParamGroup::output:
        case ParamGroup::openfoam: return "output";
        case ParamGroup::sweep: return "numerics";
    }
    return "";
}

std::string key_path(const Parameter& p) { return section(p) + "." + key_name(p); }

std::string flag(const Parameter& p) {
    if (!p.flag.empty()) return p.flag;
    std::string f = "--" + key_name(p);
    for (char& c : f)
        if (c == '_') c = '-';
    return f;
}

const Parameter* Schema::find(const std::string& path) const {
    for (const auto& k : keys)
        if (key_path(k) == path) return &k;
    return nullptr;
}

json default_json(const Parameter& p) {
    const rheology::ParamValue& v = p.default_value;
    if (v.null) return nullptr;
    switch (p.kind) {
        case ParamKind::number: return v.number;
        case ParamKind::integer: return static_cast<long long>(v.number);
        case ParamKind::boolean: return v.number != 0;
        case ParamKind::text: return v.text;
        case ParamKind::numbers: return v.numbers;
        case ParamKind::names: return v.names;
    }
    return nullptr;
}

const std::vector<RenamedFlag>& renamed_flags() {
    static const std::vector<RenamedFlag> flags = {
        {"--phi", "material.phi_deg", false},   {"--i0", "material.i_0", false},
        {"--i1n", "material.i_1n", false},      {"--rho-air", "material.air_rho", false},
        {"--nu-air", "material.air_nu", false}, {"--model", "output.openfoam_model", true},
    };
    return flags;
}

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

std::string out_of_range_message(const Parameter& p, double v, const std::string& where, const std::string& typed) {
    std::ostringstream o;
    o.precision(12);
    o << where << ": ";
    if (typed.empty()) o << v;
    else o << io::shown(typed);
    o << (p.unit.empty() ? "" : " " + p.unit) << " is out of range: expected ";
    const std::string range = rheology::range_text(p);  // empty: any finite number
    if (!p.choices.empty()) o << rheology::join_names(p.choices);
    else o << (range.empty() ? "a finite number" : range);
    return o.str();
}

const json& at(const json& scene, const std::string& path) {
    const auto dot = path.find('.');
    const std::string sec = path.substr(0, dot), name = dot == std::string::npos ? "" : path.substr(dot + 1);
    if (!scene.contains(sec) || !scene.at(sec).contains(name)) throw SceneError(path + ": missing from the scene");
    return scene.at(sec).at(name);
}

}  // namespace granvisc::scene
