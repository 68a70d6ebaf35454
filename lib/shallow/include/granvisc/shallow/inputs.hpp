// granvisc shallow: what the inclined-layer study reads from its scene - the mode, the
// epsilons, the layer (slope, depth, gravity, the sand), the spreading, the solvers' options,
// the sweep's and the outputs - as the solver's typed structs, with the parameters that bind
// each scene key to its field (rheology/parameter.hpp). After scene::resolve has written the
// values into the fields, finish() gives the 1D mode the quasi-2D mode's resolution and
// tolerances; a library call goes the same way as the command.
#pragma once

#include <string>
#include <vector>

#include "granvisc/rheology/parameter.hpp"
#include "granvisc/shallow/sweep.hpp"
#include "granvisc/solver1d/layer1d.hpp"
#include "granvisc/solver1d/march.hpp"

namespace granvisc::shallow {

struct Inputs {
    std::string mode = "quasi2d";  ///< 1d or quasi2d
    std::vector<double> eps = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5};
    std::vector<std::string> models = {"dp", "mc", "mn"};  ///< "auto": the simplest accurate enough
    solver1d::LayerParams layer;
    solver1d::SpreadingParams spread;
    solver1d::MarchOptions march;
    solver1d::Layer1dOptions one_d;
    SweepParams sweep;
    std::string svg;  ///< the quasi-2D figure ("": none)
    std::string out;  ///< the output folder of the depth profiles (outputs.hpp; "": none)
    bool json = false, force = false;
};

/// The study's parameters, each bound to its field of `in`, in the shallow schema's order.
std::vector<rheology::Parameter> parameters(Inputs& in);

/// After resolution: the 1D mode's N_z and IDA tolerances are the quasi-2D mode's.
void finish(Inputs& in);

}  // namespace granvisc::shallow
