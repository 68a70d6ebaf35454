// granvisc collapse: the subcommand's inputs - the study's (granvisc::collapse), the OpenFOAM
// case's (granvisc::foam) and the aspect sweep's - bound to one schema, and the ways of running
// that use them (--run: collapse.cpp, --openfoam DIR: collapse_openfoam.cpp, --sweep-aspect:
// collapse_sweep.cpp).
#pragma once

#include <string>

#include "granvisc/collapse/inputs.hpp"
#include "granvisc/collapse/study.hpp"
#include "granvisc/foam/inputs.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::app {

struct CollapseCommand {
    collapse::Inputs study;
    foam::Inputs foam;
    collapse::SweepInputs sweep;
    scene::Schema schema;  ///< bound to the three above (the command is not moved once made)
    scene::Resolution scene;
    bool dry_run = false;
    std::string resume;  ///< --resume DIR ("": a new run)

    CollapseCommand();
    CollapseCommand(const CollapseCommand&) = delete;
    CollapseCommand& operator=(const CollapseCommand&) = delete;
};

/// Keys that only one way of running uses (--run, --openfoam), refused where they would be
/// ignored. Throws UsageError.
void refuse_ignored_keys(const CollapseCommand& cmd);

/// --openfoam DIR: write one model's OpenFOAM case of `c` (every check before anything is
/// written) and print what was written.
void write_openfoam_case(collapse::CollapseCase c, const CollapseCommand& cmd);

/// --sweep-aspect: checks everything, runs the sweep, prints text or JSON, writes --out DIR
/// (sweep.json, sweep.svg, sweep.txt) with the runs' restart states while it runs; `resume`:
/// go on with the sweep in its folder (its finished runs kept, the others resumed or run).
void run_collapse_sweep(const collapse::CollapseCase& base, const collapse::RunSettings& settings,
                        const CollapseCommand& cmd, const collapse::StudyResume* resume = nullptr);

}  // namespace granvisc::app
