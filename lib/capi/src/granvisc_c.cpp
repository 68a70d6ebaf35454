// granvisc C interface (granvisc.h): the parameter sets, the keys they take (the element
// scene's, lib/element element_scene.hpp), the names, the version, the per-thread error and
// warnings. The evaluations are in evaluate.cpp and element.cpp.
#include <cmath>
#include <limits>
#include <string>

#include "capi_state.hpp"
#include "granvisc/element/element_scene.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/rheology/viscosity.hpp"

namespace rh = granvisc::rheology;
namespace sc = granvisc::scene;
using nlohmann::json;

void granvisc_params::set(Entry e) {
    for (Entry& x : entries)
        if (x.key == e.key) {
            x = std::move(e);
            return;
        }
    entries.push_back(std::move(e));
}

namespace granvisc::capi {

ThreadState& state() {
    thread_local ThreadState s;
    return s;
}

void warn(const std::string& w) { state().warnings += w + "\n"; }

bool is_parameter(const sc::Parameter& p) {
    const std::string sec = sc::section(p);
    return sec == "material" || sec == "effects";
}

void put(json& file, const std::string& path, const json& value) {
    const auto dot = path.find('.');
    file[path.substr(0, dot)][path.substr(dot + 1)] = value;
}

Overrides overrides(const granvisc_params* prm, const sc::Schema& schema) {
    Overrides out;
    if (!prm) return out;
    for (const auto& e : prm->entries) {
        const sc::Parameter* k = schema.find(e.key);
        if (k && !is_parameter(*k))
            throw sc::SceneError(e.key + ": not a parameter: the tensors and p are the call's arguments");
        if (!k) out.flags[e.key] = sc::FlagText(e.text);  // unknown: scene::resolve refuses it in its words
        else if (e.is_text) out.flags[e.key] = sc::FlagText(e.text);
        else put(out.file, e.key, e.number);
    }
    return out;
}

namespace {
/// The parameter keys of `schema` as granvisc_keys describes them.
std::string keys_json(const sc::Schema& schema) {
    auto bound = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    auto type = [](rh::ParamKind t) {
        switch (t) {
            case rh::ParamKind::number: return "number";
            case rh::ParamKind::integer: return "integer";
            case rh::ParamKind::boolean: return "boolean";
            case rh::ParamKind::text: return "string";
            case rh::ParamKind::numbers: return "number_list";
            case rh::ParamKind::names: return "string_list";
        }
        return "";
    };
    json out = json::array();
    for (const sc::Parameter& k : schema.keys) {
        if (!is_parameter(k)) continue;
        const bool numeric =
            k.kind == rh::ParamKind::number || k.kind == rh::ParamKind::integer || k.kind == rh::ParamKind::numbers;
        out.push_back({{"key", sc::key_path(k)},
                       {"name", sc::key_name(k)},
                       {"type", type(k.kind)},
                       {"unit", k.unit},
                       {"default", sc::default_json(k)},
                       {"min", numeric ? bound(k.lo) : json(nullptr)},
                       {"max", numeric ? bound(k.hi) : json(nullptr)},
                       {"min_open", k.lo_open},
                       {"max_open", k.hi_open},
                       {"choices", k.choices},
                       {"flag", sc::flag(k)},
                       {"help", k.help}});
    }
    return out.dump();
}

/// The keys of a call's schema, built over fields of its own.
std::string viscosity_keys() {
    granvisc::element::Inputs in;
    sc::Schema s{"element", granvisc::element::viscosity_parameters(in)};
    return keys_json(s);
}
std::string element_keys() {
    granvisc::element::Inputs in;
    sc::Schema s{"element", granvisc::element::parameters(in)};
    return keys_json(s);
}
}  // namespace

}  // namespace granvisc::capi

using namespace granvisc::capi;

extern "C" {

int granvisc_abi(void) { return GRANVISC_C_ABI; }

granvisc_params* granvisc_params_new(void) {
    try {
        return new granvisc_params();
    } catch (...) {
        state().error = "granvisc_params_new: out of memory";
        return nullptr;
    }
}

void granvisc_params_free(granvisc_params* prm) { delete prm; }

// Setting a key leaves the last evaluation's warnings alone: no guarded() here.
int granvisc_params_set(granvisc_params* prm, const char* key, double value) {
    if (!prm || !key) {
        state().error = "granvisc_params_set: NULL argument";
        return 2;
    }
    prm->set({key, false, value, {}});
    return 0;
}

int granvisc_params_set_text(granvisc_params* prm, const char* key, const char* text) {
    if (!prm || !key || !text) {
        state().error = "granvisc_params_set_text: NULL argument";
        return 2;
    }
    prm->set({key, true, 0.0, text});
    return 0;
}

const char* granvisc_keys(const char* call) {
    static const std::string viscosity = viscosity_keys();
    static const std::string element = element_keys();
    const std::string c = call ? call : "";
    if (c == "viscosity") return viscosity.c_str();
    if (c == "element") return element.c_str();
    state().error = "granvisc_keys: unknown call '" + c + "' (known: viscosity, element)";
    return nullptr;
}

const char* granvisc_default_surface(void) { return rh::short_name(rh::ViscosityParams{}.surface); }

const char* granvisc_warnings(void) { return state().warnings.c_str(); }

const char* granvisc_last_error(void) { return state().error.c_str(); }

const char* granvisc_version(void) { return GRANVISC_VERSION; }

const char* granvisc_surface_names(void) {
    static const std::string names = rh::join_names(rh::surface_names());
    return names.c_str();
}

}  // extern "C"
