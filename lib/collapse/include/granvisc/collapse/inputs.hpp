// granvisc collapse: what a collapse study reads from its scene - the case (on a preset), the
// run settings, the models and the outputs - as typed structs, with the parameters that bind
// each scene key to its field.
//
// parameters(in) lists the study's keys in the order of the collapse schema: the preset and the
// geometry (each geometry key optional: null takes the preset's), gravity, the sand
// (rheology/material.hpp) and the air, the effects, the numerics (the case's, the solver's:
// axisym/solver_parameters.hpp, the run's budgets) and the outputs of a run. The command adds
// the OpenFOAM case's keys (granvisc::foam) and the aspect sweep's (sweep_parameters). After
// scene::resolve has written the values into the fields, make_case() and make_settings() give
// the library structs, checked before any computation; a library call (not only the app) goes
// the same way: a scene JSON and flags in, the typed structs out.
#pragma once

#include <string>
#include <vector>

#include "granvisc/collapse/aspect_sweep.hpp"
#include "granvisc/collapse/case.hpp"
#include "granvisc/collapse/run.hpp"
#include "granvisc/rheology/parameter.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::collapse {

struct Inputs {
    /// sand, air, numerics, gravity and runout threshold, bound to their keys; its geometry is
    /// the preset's
    CollapseCase c = preset("cylinder-low");
    Geometry geometry;  ///< the geometry keys, each over the preset's only where given
    std::string case_name = "cylinder-low";
    RunSettings settings;
    std::vector<std::string> models = {"dp", "mc", "mn"};  ///< "auto": chosen from a coarse DP pilot run
    double auto_tolerance = 0.01;
    std::vector<std::string> diagnostics = {"all"};
    bool inviscid_air = false;
    int threads = 0;
    std::vector<double> contour_levels = {0.05, 0.1, 0.2};  ///< fractions of h0
    std::string vtk_format = "xml";                         ///< xml: .vti + .pvd per model; legacy: ASCII .vtk
    bool run = false, force = false, json = false, clean_staging = false;
    std::string out;  ///< the output folder of a run ("": none)
};

/// The study's parameters, each bound to its field of `in` (see above).
std::vector<rheology::Parameter> parameters(Inputs& in);

/// The aspect-ratio sweep's inputs: the parameters (aspects null: no sweep) and the number of
/// collapses run at once (0: the idle cores).
struct SweepInputs {
    AspectSweepParams params;
    int workers = 0;
};
std::vector<rheology::Parameter> sweep_parameters(SweepInputs& in);

/// The case: the bound sand, air and numerics on the preset's geometry, then every geometry key
/// the scene (or a flag) set; the regularised law's I_1^N when not given; validated. Throws
/// std::invalid_argument naming the field.
CollapseCase make_case(const Inputs& in, const scene::Resolution& r);

/// The yield surfaces named (auto, resolved by the pilot run, left out) and whether auto is
/// among them; throws std::invalid_argument when there is none.
std::vector<rheology::Surface> named_surfaces(const std::vector<std::string>& names, bool& want_auto);

/// The run settings, validated; without an output folder the fields are not computed.
RunSettings make_settings(const Inputs& in, bool have_out);

}  // namespace granvisc::collapse
