// granvisc axisym: one time step with its retry (see step_control.hpp).
#include "granvisc/axisym/step_control.hpp"

#include <algorithm>
#include <cmath>

#include "granvisc/rheology/params.hpp"

namespace granvisc::axisym {

void validate(const StepControl& c) {
    using rheology::detail::require;
    require(c.failed_residual > 0 && c.failed_residual < 1, "failed_residual", c.failed_residual, "in (0, 1)");
    require(c.reject_courant > 1 && std::isfinite(c.reject_courant), "reject_courant", c.reject_courant, "> 1");
    require(c.max_retries >= 0, "max_retries", c.max_retries, ">= 0");
}

StepVerdict judge_step(const StepReport& rep, double dt, const SolverOptions& so, const StepControl& c) {
    using rheology::detail::num;
    StepVerdict v;
    if (!rep.finite) v.failure = "non-finite velocity, pressure or volume fraction";
    else if (rep.courant > so.blowup_courant)
        v.failure = "Courant number " + num(rep.courant) + " far above max_courant " + num(so.max_courant);
    else if (!rep.momentum.converged && !(rep.momentum.residual < c.failed_residual))
        v.failure = "momentum solve failed (relative residual " + num(rep.momentum.residual) + ")";
    else if (!rep.pressure.converged && !(rep.pressure.residual < c.failed_residual))
        v.failure = "pressure solve failed (relative residual " + num(rep.pressure.residual) + ")";
    const bool too_fast = rep.courant > c.reject_courant * so.max_courant;
    v.redo = !v.failure.empty() || too_fast;
    if (v.redo)
        v.retry_dt =
            dt *
            (std::isfinite(rep.courant) && rep.courant > 0 ? std::min(0.5, 0.8 * so.max_courant / rep.courant) : 0.25);
    return v;
}

StepAttempt step_with_retry(Simulation& sim, double dt, const StepStart& start, const SolverOptions& so,
                            const StepControl& c) {
    StepAttempt a;
    for (int attempt = 0;; ++attempt) {
        a.report = sim.step(dt);
        a.dt = dt;
        const StepVerdict v = judge_step(a.report, dt, so, c);
        a.failure = v.failure;
        if (!v.redo || attempt >= c.max_retries) return a;
        start.restore(sim);  // back to the state before the step, with a smaller step
        dt = v.retry_dt;
        ++a.redone;
    }
}

}  // namespace granvisc::axisym
