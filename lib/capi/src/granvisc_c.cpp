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

bool is_parameter(const sc::Schema& schema, const std::string& path) {
    return schema.find(path) && (path.rfind("material.", 0) == 0 || path.rfind("effects.", 0) == 0);
}

json overrides(const granvisc_params* prm, const sc::Schema& schema, json& typed) {
    json out = json::object();
    if (!prm) return out;
    for (const auto& e : prm->entries) {
        const sc::Key* k = schema.find(e.key);
        if (k && !is_parameter(schema, e.key))
            throw sc::SceneError(e.key + ": not a parameter: the tensors and p are the call's arguments");
        if (!e.is_text) {
            out[e.key] = e.number;
        } else if (k) {
            out[e.key] = sc::parse_flag_value(*k, e.text);
            typed[e.key] = e.text;
        } else {
            out[e.key] = e.text;  // unknown: scene::resolve refuses it in its words
        }
    }
    return out;
}

namespace {
/// The parameter keys of `schema` as granvisc_keys describes them.
std::string keys_json(const sc::Schema& schema) {
    auto bound = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    auto type = [](sc::Type t) {
        switch (t) {
            case sc::Type::number: return "number";
            case sc::Type::integer: return "integer";
            case sc::Type::boolean: return "boolean";
            case sc::Type::string: return "string";
            case sc::Type::number_list: return "number_list";
            case sc::Type::string_list: return "string_list";
        }
        return "";
    };
    json out = json::array();
    for (const sc::Key& k : schema.keys) {
        if (!is_parameter(schema, k.path)) continue;
        const bool numeric =
            k.type == sc::Type::number || k.type == sc::Type::integer || k.type == sc::Type::number_list;
        out.push_back({{"key", k.path},
                       {"name", k.path.substr(k.path.find('.') + 1)},
                       {"type", type(k.type)},
                       {"unit", k.unit},
                       {"default", k.value},
                       {"min", numeric ? bound(k.min) : json(nullptr)},
                       {"max", numeric ? bound(k.max) : json(nullptr)},
                       {"min_open", k.min_open},
                       {"max_open", k.max_open},
                       {"choices", k.choices},
                       {"flag", k.flag},
                       {"help", k.help}});
    }
    return out.dump();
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
    static const std::string viscosity = keys_json(granvisc::element::viscosity_schema());
    static const std::string element = keys_json(granvisc::element::scene_schema());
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
