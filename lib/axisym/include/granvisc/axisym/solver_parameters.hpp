// granvisc axisym: the solver's parameters a user sets (rheology/parameter.hpp), each bound to
// its field of SolverOptions: the CG preconditioner of both systems, the momentum advection
// scheme and transport form, the walls' viscosity and the two relative tolerances. The
// collapse command's scene keys and flags are made from them.
#pragma once

#include <vector>

#include "granvisc/axisym/solver.hpp"
#include "granvisc/rheology/parameter.hpp"

namespace granvisc::axisym {

std::vector<rheology::Parameter> solver_parameters(SolverOptions& o);

}  // namespace granvisc::axisym
