// granvisc foam: validation of OpenfoamOptions and the solver names (see options.hpp).
#include "granvisc/foam/options.hpp"

#include <sstream>

#include "granvisc/rheology/constants.hpp"

namespace granvisc::foam {

namespace {
std::string num(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}
}  // namespace

const rheology::NameTable<Solver>& name_table(Solver) {
    static const rheology::NameTable<Solver> t{
        "solver", {{Solver::inter_foam, "interFoam"}, {Solver::multiphase_inter_foam, "multiphaseInterFoam"}}};
    return t;
}

const rheology::NameTable<TimeStepping>& name_table(TimeStepping) {
    static const rheology::NameTable<TimeStepping> t{
        "openfoam time step", {{TimeStepping::viscous_limit, "viscous-limit"}, {TimeStepping::courant, "courant"}}};
    return t;
}

const rheology::NameTable<Decomposition>& name_table(Decomposition) {
    static const rheology::NameTable<Decomposition> t{
        "decomposition", {{Decomposition::simple, "simple"}, {Decomposition::scotch, "scotch"}}};
    return t;
}

void validate(const OpenfoamOptions& o) {
    if (!(std::isfinite(o.wedge_angle) && o.wedge_angle > 0 && o.wedge_angle <= max_wedge_angle * (1 + 1e-12)))
        throw std::invalid_argument("wedge_angle = " + num(o.wedge_angle * 180.0 / rheology::pi) +
                                    " deg: expected a wedge opening angle in (0, 10] deg");
    if (o.procs < 1 || o.procs > 4096)
        throw std::invalid_argument("procs = " + std::to_string(o.procs) + ": expected an MPI rank count in [1, 4096]");
    if (o.write_precision < 6 || o.write_precision > 17)
        throw std::invalid_argument("write_precision = " + std::to_string(o.write_precision) +
                                    ": expected significant digits in [6, 17]");
    if (!(std::isfinite(o.initial_dt) && o.initial_dt > 0))
        throw std::invalid_argument("initial_dt = " + num(o.initial_dt) + " s: expected > 0 s");
    if (!(std::isfinite(o.viscous_number) && o.viscous_number > 0 && o.viscous_number <= 10))
        throw std::invalid_argument("viscous_number = " + num(o.viscous_number) + ": expected in (0, 10]");
}

double max_delta_t(double cell, double nu_max, double max_dt, const OpenfoamOptions& o) {
    if (o.time_stepping == TimeStepping::courant) return max_dt;
    return std::fmin(max_dt, o.viscous_number * cell * cell / nu_max);
}

}  // namespace granvisc::foam
