// granvisc C interface, inside: what granvisc_run and granvisc_resume share - the result they
// fill, the user's progress callback, the command line's switches a run stands for - and the
// runs they dispatch to (run_collapse.cpp, run_shallow.cpp).
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "granvisc.h"
#include "granvisc/scene/scene.hpp"

struct granvisc_result {
    struct Array {
        std::string name, unit;
        std::vector<std::size_t> shape;
        std::vector<double> values;
    };
    int status = GRANVISC_COMPLETED;
    std::string message, document, warnings;
    std::vector<Array> arrays;

    void warn(const std::string& w) { warnings += w + "\n"; }
    void add(std::string name, std::string unit, std::vector<std::size_t> shape, std::vector<double> values) {
        arrays.push_back({std::move(name), std::move(unit), std::move(shape), std::move(values)});
    }
};

namespace granvisc::capi {

/// The user's progress callback, and whether it asked to stop.
struct UserProgress {
    granvisc_progress callback = nullptr;
    void* user = nullptr;
    double fraction = 0, time = 0;
    bool stop_requested = false;
    /// Report the progress; true when the callback asks to stop (then for good).
    bool stop() {
        if (!stop_requested && callback) stop_requested = callback(fraction, time, user) != 0;
        return stop_requested;
    }
};

/// The switches of the command line this entry point stands for (`collapse --run --json`,
/// `shallow --json`), so that the recorded scene says what was done.
std::map<std::string, scene::FlagText> as_run_with_json(const scene::Schema& schema);

/// `over`'s sections over the scene object `file`, key by key where both are objects (a section
/// that is no object replaces the file's).
void merge_scene(nlohmann::json& file, const nlohmann::json& over);

/// `collapse --run --json` on the scene `file` (run_collapse.cpp).
void run_collapse(granvisc_result& res, const nlohmann::json& file, UserProgress& progress);
/// `collapse --resume dir` with the run-control keys of `overrides` (run_collapse.cpp).
void resume_collapse(granvisc_result& res, const std::string& dir, const nlohmann::json& overrides,
                     UserProgress& progress);
/// `shallow --json` on the scene `file` (run_shallow.cpp).
void run_shallow(granvisc_result& res, const nlohmann::json& file, UserProgress& progress);

}  // namespace granvisc::capi
