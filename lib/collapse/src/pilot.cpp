// granvisc collapse: auto's pilot run (see pilot.hpp).
#include "granvisc/collapse/pilot.hpp"

#include <cmath>
#include <stdexcept>

#include "granvisc/io/number.hpp"
#include "granvisc/scene/choice_record.hpp"

namespace granvisc::collapse {

namespace rh = granvisc::rheology;

double pilot_cell(const CollapseCase& c) {
    CollapseCase pilot = c;
    pilot.numerics.cell = std::fmax(c.numerics.cell, 0.01);
    try {
        validate(pilot);
    } catch (const std::invalid_argument&) {
        return c.numerics.cell;
    }
    return pilot.numerics.cell;
}

double rule_friction(const rh::FrictionParams& f) { return rh::needs_inertial_number(f) ? f.mu_s : std::sin(f.phi); }

rh::SurfaceChoice choose_from_run(const RunResult& dp, const CollapseCase& c, double tolerance,
                                  const std::string& source) {
    std::vector<double> edges;
    for (double e : dp.dissipation.edges_deg) edges.push_back(e * rh::pi / 180.0);
    const rh::FrictionParams& f = c.sand.friction;
    rh::SurfaceChoice ch = rh::choose_surface_by_dissipation(edges, dp.dissipation.energy, rule_friction(f), tolerance,
                                                             source, c.sand.mn_calibration);
    if (rh::needs_inertial_number(f))
        ch.reason +=
            std::string(" (friction ") + rh::to_string(f.law) +
            ": the same rule, on the DP run with that law, at its quasi-static mu_s = " + io::significant(f.mu_s, 4) +
            ")";
    return ch;
}

std::optional<PilotChoice> choose_by_pilot(const CollapseCase& c, const RunSettings& settings, double tolerance,
                                           const std::function<bool()>& stop) {
    CollapseCase pilot = c;
    pilot.numerics.cell = pilot_cell(c);
    RunSettings ps = settings;
    ps.diagnostics = axisym::DiagnosticSet::from_names({"dissipation"});
    RunCallbacks cb;
    cb.stop = stop;
    const RunResult r = run_collapse(pilot, rh::Surface::drucker_prager, ps, cb);
    if (r.status == RunStatus::interrupted) return std::nullopt;
    if (!r.completed() || r.dissipation.energy.empty())
        throw std::runtime_error("yield_surface auto: the DP pilot run did not complete (" + status_text(r) + ")");
    PilotChoice p;
    p.choice = choose_from_run(r, c, tolerance,
                               "95% of the energy dissipated in a DP pilot run at " +
                                   io::significant(pilot.numerics.cell * 1e3, 3) + " mm cells");
    p.record = scene::choice_record(p.choice);
    p.record.put("pilot", io::Record()
                              .put("cell", pilot.numerics.cell, "m")
                              .count("steps", r.steps)
                              .put("wall_s", r.wall_s, "s")
                              .put("dissipation_fraction_lode_5deg", r.dissipation_fraction_lode_5deg, "1"));
    return p;
}

}  // namespace granvisc::collapse
