// granvisc C interface: granvisc_run and granvisc_resume - a solver run on a scene, as the
// command line runs it (run_collapse.cpp, run_shallow.cpp), and the result's accessors.
//
// The scene (a file read as --scene reads it, a JSON object over it) is resolved against the
// command's schema - the same parameters as the command line's (app/collapse_command.hpp,
// app/shallow.cpp), so a key or value is refused in its words - and run through the library
// study the command line runs (collapse/study.hpp, shallow/study.hpp), which gives the document.
// Every exception ends here: a refusal (std::invalid_argument) is GRANVISC_REFUSED, any other
// GRANVISC_FAILED.
#include <exception>
#include <map>
#include <new>
#include <stdexcept>
#include <string>

#include "run.hpp"

namespace sc = granvisc::scene;
using nlohmann::json;

namespace granvisc::capi {

void merge_scene(json& file, const json& over) {
    for (auto it = over.begin(); it != over.end(); ++it) {
        json& sec = file[it.key()];
        if (sec.is_object() && it.value().is_object()) {
            for (auto jt = it.value().begin(); jt != it.value().end(); ++jt) sec[jt.key()] = jt.value();
        } else {
            sec = it.value();
        }
    }
}

std::map<std::string, sc::FlagText> as_run_with_json(const sc::Schema& schema) {
    std::map<std::string, sc::FlagText> flags;
    for (const char* path : {"output.run", "output.json"})
        if (schema.find(path)) flags[path] = sc::FlagText("true");
    return flags;
}

}  // namespace granvisc::capi

using granvisc::capi::UserProgress;

namespace {

/// The scene file (may be null) with `overrides` (JSON text of a scene object, may be null) over
/// it, section by section.
json scene_of(const char* scene_file, const char* overrides) {
    json file = scene_file ? sc::read_scene_file(scene_file) : json(nullptr);
    if (!overrides) return file;
    const json over = sc::parse_scene_text(overrides, "scene");
    if (!over.is_object() || file.is_null()) return over.is_null() ? file : over;
    if (!file.is_object()) return file;  // resolve refuses it
    granvisc::capi::merge_scene(file, over);
    return file;
}

/// A new result filled by `run`, every exception caught: a refusal (std::invalid_argument) is
/// GRANVISC_REFUSED, with neither document nor arrays, any other GRANVISC_FAILED. NULL only when
/// the result itself cannot be allocated.
template <class Run>
granvisc_result* guarded(const Run& run) {
    granvisc_result* res = nullptr;
    try {
        res = new granvisc_result();
    } catch (...) {
        return nullptr;
    }
    try {
        run(*res);
    } catch (const std::invalid_argument& e) {
        res->status = GRANVISC_REFUSED;
        res->message = e.what();
    } catch (const std::bad_alloc&) {
        res->status = GRANVISC_FAILED;
        res->message = "out of memory";
    } catch (const std::exception& e) {
        res->status = GRANVISC_FAILED;
        res->message = e.what();
    } catch (...) {
        res->status = GRANVISC_FAILED;
        res->message = "unknown error";
    }
    if (res->status == GRANVISC_REFUSED) {
        res->document.clear();
        res->arrays.clear();
    }
    return res;
}

}  // namespace

extern "C" {

granvisc_result* granvisc_run(const char* command, const char* scene_file, const char* scene_json,
                              granvisc_progress progress, void* user) {
    return guarded([&](granvisc_result& res) {
        UserProgress p{progress, user};
        const std::string cmd = command ? command : "";
        if (cmd != "collapse" && cmd != "shallow")
            throw std::invalid_argument("command '" + cmd + "': expected collapse or shallow");
        const json file = scene_of(scene_file, scene_json);
        if (cmd == "collapse") granvisc::capi::run_collapse(res, file, p);
        else granvisc::capi::run_shallow(res, file, p);
    });
}

granvisc_result* granvisc_resume(const char* folder, const char* scene_json, granvisc_progress progress, void* user) {
    return guarded([&](granvisc_result& res) {
        UserProgress p{progress, user};
        const json over = scene_json ? sc::parse_scene_text(scene_json, "scene") : json(nullptr);
        granvisc::capi::resume_collapse(res, folder ? folder : "", over, p);
    });
}

int granvisc_result_status(const granvisc_result* r) { return r ? r->status : GRANVISC_REFUSED; }
const char* granvisc_result_message(const granvisc_result* r) { return r ? r->message.c_str() : ""; }
const char* granvisc_result_document(const granvisc_result* r) { return r ? r->document.c_str() : ""; }
const char* granvisc_result_warnings(const granvisc_result* r) { return r ? r->warnings.c_str() : ""; }
size_t granvisc_result_arrays(const granvisc_result* r) { return r ? r->arrays.size() : 0; }

const char* granvisc_result_array_name(const granvisc_result* r, size_t i) {
    return r && i < r->arrays.size() ? r->arrays[i].name.c_str() : nullptr;
}

const char* granvisc_result_array_unit(const granvisc_result* r, size_t i) {
    return r && i < r->arrays.size() ? r->arrays[i].unit.c_str() : nullptr;
}

const double* granvisc_result_array(const granvisc_result* r, size_t i, size_t* ndim, const size_t** shape) {
    if (!r || i >= r->arrays.size()) return nullptr;
    const granvisc_result::Array& a = r->arrays[i];
    if (ndim) *ndim = a.shape.size();
    if (shape) *shape = a.shape.data();
    return a.values.data();
}

void granvisc_result_free(granvisc_result* r) { delete r; }

}  // extern "C"
