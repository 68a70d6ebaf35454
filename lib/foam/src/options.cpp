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

const char* solver_name(Solver s) { return s == Solver::inter_foam ? "interFoam" : "multiphaseInterFoam"; }

Solver parse_solver(const std::string& name) {
    if (name == "interFoam") return Solver::inter_foam;
    if (name == "multiphaseInterFoam") return Solver::multiphase_inter_foam;
    throw std::invalid_argument("solver = '" + name + "': expected interFoam or multiphaseInterFoam");
}

const char* time_stepping_name(TimeStepping t) {
    return t == TimeStepping::viscous_limit ? "viscous-limit" : "courant";
}

TimeStepping parse_time_stepping(const std::string& name) {
    if (name == "viscous-limit") return TimeStepping::viscous_limit;
    if (name == "courant") return TimeStepping::courant;
    throw std::invalid_argument("time stepping = '" + name + "': expected viscous-limit or courant");
}

const char* decomposition_name(Decomposition d) { return d == Decomposition::simple ? "simple" : "scotch"; }

Decomposition parse_decomposition(const std::string& name) {
    if (name == "simple") return Decomposition::simple;
    if (name == "scotch") return Decomposition::scotch;
    throw std::invalid_argument("decomposition = '" + name + "': expected simple or scotch");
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
