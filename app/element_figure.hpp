// granvisc element: Fig. 3 of the paper, the yield surfaces in the deviatoric plane, as SVG.
#pragma once

#include <string>
#include <vector>

#include "granvisc/element/element.hpp"

namespace granvisc::app {

/// The surfaces of setup.models in the deviatoric plane of principal stresses (compression
/// positive, radius ||T_dev||/p with the eq. 8 norm), with the stress states of `reports`
/// marked (the tensors a user evaluated).
std::string deviatoric_plane_svg(const element::Setup& setup, const std::vector<element::Report>& reports);

}  // namespace granvisc::app
