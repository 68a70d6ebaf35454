// granvisc element: its scene keys (granvisc::scene) and the Setup they describe.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/element/element.hpp"
#include "granvisc/scene/auto_surface.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::element {

/// Every key of an element scene, with its flag, unit, default and range.
const scene::Schema& scene_schema();

/// The keys of a viscosity evaluated on its own, from the C interface (lib/capi), as `--batch`
/// evaluates it: the material keys (add_material_keys), material.tau_y, and geometry.p (the
/// pressure of every tensor, when the tensors have none of their own); those of scene_schema().
const scene::Schema& viscosity_schema();

/// The material keys shared by every subcommand (phi, rho, mu(I), the cap), for reuse.
void add_material_keys(scene::Schema& schema);
/// ViscosityParams from a resolved scene's material and effects sections (surface left DP).
rheology::ViscosityParams viscosity_from_scene(const nlohmann::json& scene);

/// What an element scene asks for.
struct Request {
    Setup setup;
    std::vector<double> tensor;  ///< 6 or 9 components, empty when not given
    std::string batch;           ///< file of many tensors ("-": stdin), empty when not given
    std::string batch_out;       ///< where the batch results go; empty: stdout
    bool strict = false;         ///< batch: a bad row stops the run
    bool table1 = false;
    int lode_sweep = 0;
    bool auto_surface = false;  ///< "auto" was among the models
    double auto_tolerance = 0.01;
};
Request request_from_scene(const nlohmann::json& scene);

}  // namespace granvisc::element
