// granvisc axisym: one time step with its retry - the step is taken, judged, and redone from its
// start with a smaller dt when the judgement asks for it.
//
// The acceptance rule (judge_step): a step that ends far above the Courant limit
// (reject_courant x max_courant) or fails is redone from its start with a smaller dt,
// dt x min(0.5, 0.8 max_courant / Courant) (x 0.25 when the Courant number is not finite or
// zero), at most max_retries times (the velocity can jump within a step when the sand at a
// corner starts to yield). A step fails when it leaves non-finite fields, a Courant number
// above blowup_courant, or a linear solve that did not converge and ended above
// failed_residual. A step that still fails after its retries is a blow-up: the caller restores
// the state the step started from (StepStart) and stops. Another acceptance rule drops in by
// replacing judge_step; step_with_retry only takes, judges and redoes.
#pragma once

#include <string>
#include <vector>

#include "granvisc/axisym/solver.hpp"

namespace granvisc::axisym {

struct StepControl {
    double failed_residual = 1e-3;  ///< a linear solve ending above this relative residual fails; (0, 1)
    /// a step ending with a Courant number above reject_courant x max_courant (or failing) is redone
    /// from its start with a smaller dt, at most max_retries times; > 1
    double reject_courant = 2.0;
    int max_retries = 6;  ///< >= 0
};
void validate(const StepControl& c);

/// What judge_step makes of a finished step.
struct StepVerdict {
    std::string failure;  ///< why the step failed ("" when it did not)
    bool redo = false;    ///< take the step again, from its start, with retry_dt
    double retry_dt = 0;  ///< the smaller step [s] (redo only)
};

/// The acceptance rule above, for a step of size dt that gave `rep`.
StepVerdict judge_step(const StepReport& rep, double dt, const SolverOptions& so, const StepControl& c);

/// The state a step starts from (Simulation::state: the fields, the time, the step count and
/// the time scheme's history), to go back to.
struct StepStart {
    SolverState state;
    explicit StepStart(const Simulation& sim) : state(sim.state()) {}
    /// Back to this state, bit for bit.
    void restore(Simulation& sim) const { sim.restore(state); }
};

/// A step taken with its retries.
struct StepAttempt {
    StepReport report;    ///< of the last attempt
    double dt = 0;        ///< its size [s]
    int redone = 0;       ///< attempts thrown away
    std::string failure;  ///< why the last attempt failed ("" when it was accepted)
};

/// Take a step of dt from `start` (sim's state) and redo it as judge_step says; a failed last
/// attempt is left in sim for the caller (restore `start` to go back).
StepAttempt step_with_retry(Simulation& sim, double dt, const StepStart& start, const SolverOptions& so,
                            const StepControl& c);

}  // namespace granvisc::axisym
