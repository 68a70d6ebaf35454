// granvisc axisym: the solver's parameters (see solver_parameters.hpp).
#include "granvisc/axisym/solver_parameters.hpp"

namespace granvisc::axisym {

std::vector<rheology::Parameter> solver_parameters(SolverOptions& o) {
    namespace rh = granvisc::rheology;
    using rh::ParamGroup;
    // one preconditioner for both systems: the row reads the momentum system's, sets both
    rh::Parameter linear_solver = rh::choice("linear_solver", o.momentum_solver.preconditioner,
                                             "CG preconditioner: multigrid, jacobi, or ldlt (direct)");
    linear_solver.set = [&o](const rh::ParamValue& v) {
        o.momentum_solver.preconditioner = o.pressure_solver.preconditioner = rh::from_name<Preconditioner>(v.text);
    };
    std::vector<rh::Parameter> rows = {
        std::move(linear_solver),
        rh::choice("advection", o.advection,
                   "momentum advection: tvd (van Leer, second order) or upwind (first order)"),
        rh::choice(
            "momentum_transport", o.momentum_transport,
            "momentum transport form: advective (rho (v . grad) v from u^n) or conservative (rho v moved with the "
            "VOF's mass fluxes, in its sweeps)"),
        rh::choice(
            "wall_viscosity", o.wall_viscosity,
            "viscosity at the corners on the no-slip walls (their friction): cell-mean (the adjacent cells') or wall "
            "(the kernel at the wall's own shear rate and pressure: Coulomb-consistent)"),
        rh::choice("time_scheme", o.time_scheme,
                   "time discretisation: bdf2 (second order, variable step; the first step and the conservative "
                   "momentum transport's own moves are backward Euler) or euler (backward Euler)"),
        rh::integer("viscosity_corrections", o.viscosity_corrections,
                    "Picard corrections of the lagged viscosity per step: eta re-evaluated at the step's new "
                    "velocity and the momentum system solved again")
            .range(0, 5),
        rh::number("rel_tol_momentum", o.momentum_solver.rel_tol, "", "relative residual of the momentum solve")
            .range(0, 1, true, true),
        rh::number("rel_tol_pressure", o.pressure_solver.rel_tol, "", "relative residual of the pressure solve")
            .range(0, 1, true, true),
    };
    for (auto& p : rows) p.in(ParamGroup::numerics);
    return rows;
}

}  // namespace granvisc::axisym
