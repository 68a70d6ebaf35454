// granvisc C interface, inside: what every entry point shares - the parameter set behind the
// opaque granvisc_params, its keys turned into a scene's overrides, and the per-thread error,
// warnings and returned text, with the one place where an exception becomes a return code.
#pragma once

#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "granvisc.h"
#include "granvisc/scene/scene.hpp"

/// Scene keys and their values, in the order set (a key set again replaces its value).
struct granvisc_params {
    struct Entry {
        std::string key;
        bool is_text = false;
        double number = 0;
        std::string text;
    };
    std::vector<Entry> entries;
    void set(Entry e);
};

namespace granvisc::capi {

/// The calls' per-thread state: the last error, the last call's warnings, its returned text.
struct ThreadState {
    std::string error, warnings, text;
};
ThreadState& state();

/// Run `f`; 0 when it returns, 2 (the command line's exit code for a refusal) with the message
/// in state().error when it throws. The warnings are those `f` leaves in state().warnings.
template <class F>
int guarded(F&& f) {
    ThreadState& s = state();
    s.warnings.clear();
    try {
        f();
        s.error.clear();
        return 0;
    } catch (const std::exception& e) {
        s.error = e.what();
    } catch (...) {
        s.error = "unknown error";
    }
    s.warnings.clear();
    return 2;
}

/// Append a warning (one line) to the call's warnings.
void warn(const std::string& w);

/// Whether `p` is a parameter a call takes: a key in the sections material and effects (the
/// others, the tensors and p, are the call's arguments).
bool is_parameter(const scene::Parameter& p);

/// What a parameter set gives a scene: the numbers as a scene file's values, the texts as flags
/// (read as the flag reads them, named as typed in a range error).
struct Overrides {
    nlohmann::json file = nlohmann::json::object();
    std::map<std::string, scene::FlagText> flags;
};

/// The overrides of a scene of `schema` that `prm` (may be null) sets. An unknown key is left for
/// scene::resolve to refuse in its words; a key of `schema` that is no parameter is refused.
Overrides overrides(const granvisc_params* prm, const scene::Schema& schema);

/// Put a number (or a list) into a scene file's key "section.name".
void put(nlohmann::json& file, const std::string& path, const nlohmann::json& value);

}  // namespace granvisc::capi
