// granvisc element: its scene's parameters (rheology/parameter.hpp), bound to the fields of
// Inputs, and the Request they describe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "granvisc/element/element.hpp"
#include "granvisc/rheology/parameter.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::element {

/// What an element scene sets, field by field.
struct Inputs {
    rheology::ViscosityParams viscosity;  ///< the material keys, the friction law, k_MN's calibration
    std::vector<double> tensor;           ///< geometry.tensor (optional)
    std::string batch;                    ///< geometry.batch (optional)
    double p = 1.0;
    bool table1 = false;
    int lode_sweep = 0;
    std::vector<std::string> models;  ///< the names of default_models()
    double auto_tolerance = 0.01;
    std::string svg, out;  ///< output.svg, output.out (optional)
    bool strict = false, json = false, force = false;
    Inputs();
};

/// Every parameter of an element scene, each bound to its field of `in`.
std::vector<rheology::Parameter> parameters(Inputs& in);

/// The parameters of a viscosity evaluated on its own, from the C interface (lib/capi), as
/// `--batch` evaluates it: those of parameters(in) in the material section, the friction law,
/// k_MN's calibration and geometry.p (the pressure of every tensor, when the tensors have none of
/// their own).
std::vector<rheology::Parameter> viscosity_parameters(Inputs& in);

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
    std::optional<std::string> svg;  ///< the figure's file, when asked for
    bool json = false, force = false;
};

/// The request of resolved inputs (the regularised law's I_1^N when not given); throws
/// scene::SceneError for a combination the keys do not allow.
Request request(const Inputs& in, const scene::Resolution& r);

}  // namespace granvisc::element
