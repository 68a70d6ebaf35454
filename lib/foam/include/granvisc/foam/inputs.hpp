// granvisc foam: what the collapse command reads for an OpenFOAM case (--openfoam DIR) - the
// folder, the plug-in's yield surface and the OpenfoamOptions - with the parameters that bind
// each scene key to its field (rheology/parameter.hpp). The slope domain's lengths are optional
// (null: their defaults from r0, resolve_slope), as are the wedge's angle (null: 5 deg) and the
// slope's (null: 15 deg).
#pragma once

#include <string>
#include <vector>

#include "granvisc/foam/options.hpp"
#include "granvisc/rheology/parameter.hpp"
#include "granvisc/rheology/yield_surface.hpp"

namespace granvisc::foam {

struct Inputs {
    std::string folder;                                           ///< output.openfoam ("": no case)
    rheology::Surface model = rheology::Surface::drucker_prager;  ///< the plug-in's yield surface
    OpenfoamOptions options;
};

/// The OpenFOAM case's parameters, each bound to its field of `in`, in the collapse schema's order.
std::vector<rheology::Parameter> parameters(Inputs& in);

}  // namespace granvisc::foam
