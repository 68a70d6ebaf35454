#include "granvisc/scene/material_keys.hpp"

#include <stdexcept>

#include "granvisc/rheology/well_posedness.hpp"

namespace granvisc::scene {

namespace rh = granvisc::rheology;
using nlohmann::json;

Key material_key(const rh::MaterialParam& p, const rh::ViscosityParams& defaults) {
    return param_key(p, p.optional ? json(nullptr) : json(rh::typed_value(p, defaults)));
}

const rh::MaterialParam& material_param(const std::string& name) {
    const rh::MaterialParam* p = rh::find_material_param(name);
    if (!p) throw std::logic_error("no material parameter " + name + " is declared (rheology/material.hpp)");
    return *p;
}

void add_material_keys(Schema& schema, const rh::ViscosityParams& defaults, const std::vector<std::string>& names) {
    if (names.empty()) {
        for (const rh::MaterialParam* p = rh::material_params_begin(); p != rh::material_params_end(); ++p)
            schema.add(material_key(*p, defaults));
        return;
    }
    for (const auto& n : names) schema.add(material_key(material_param(n), defaults));
}

void default_i1n(const json& resolved, rh::FrictionParams& f) {
    if (f.law != rh::FrictionLaw::mu_i_regularised || value_at(resolved, "material.i_1n") || f.mu_d <= f.mu_s) return;
    try {
        f.i_1n = rh::well_posed_i1n(f);
    } catch (const std::invalid_argument& e) {
        throw SceneError(std::string("material.i_1n: not given, and ") + e.what());
    }
}

const json* value_at(const json& resolved, const std::string& path) {
    const auto dot = path.find('.');
    const std::string sec = path.substr(0, dot), name = path.substr(dot + 1);
    if (!resolved.contains(sec) || !resolved.at(sec).is_object() || !resolved.at(sec).contains(name)) return nullptr;
    const json& v = resolved.at(sec).at(name);
    return v.is_null() ? nullptr : &v;
}

void material_from_scene(const json& resolved, rh::ViscosityParams& v) {
    for (const rh::MaterialParam* p = rh::material_params_begin(); p != rh::material_params_end(); ++p)
        if (const json* x = value_at(resolved, p->key)) rh::set_typed_value(*p, v, x->get<double>());
}

void check_material(const Schema& schema, const json& resolved, const json& typed) {
    bool any = false;
    for (const auto& k : schema.keys) any |= k.validated && rh::find_material_param(k.path);
    try {
        if (any) {
            rh::ViscosityParams v;  // the declared defaults, each in its range, under the scene's values
            material_from_scene(resolved, v);
            rh::validate_ranges(v);
            for (const rh::MaterialParam* p = rh::material_params_begin(); p != rh::material_params_end(); ++p)
                if (const json* x = value_at(resolved, p->key); x && p->optional)  // its 0 in v means "not given"
                    rh::check_range(*p, x->get<double>());
        }
        for (const auto& check : schema.checks) check(resolved);
    } catch (const rh::ParameterError& e) {
        const std::string path = e.key;
        const Key* k = schema.find(path);
        if (!k) throw;
        const bool has_text = typed.is_object() && typed.contains(path) && typed[path].is_string();
        throw SceneError(out_of_range_message(*k, scene::at(resolved, path).get<double>(), path,
                                              has_text ? typed[path].get<std::string>() : std::string()));
    }
}

}  // namespace granvisc::scene
