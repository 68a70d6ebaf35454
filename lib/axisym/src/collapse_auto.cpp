#include "granvisc/rheology/constants.hpp"
#include "granvisc/axisym/collapse_auto.hpp"

#include <cmath>
#include <stdexcept>

#include "granvisc/io/number.hpp"

namespace granvisc::axisym {

namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;

double pilot_cell(const co::CollapseCase& c) {
    co::CollapseCase pilot = c;
    pilot.numerics.cell = std::fmax(c.numerics.cell, 0.01);
    try {
        co::validate(pilot);
    } catch (const std::invalid_argument&) {
        return c.numerics.cell;
    }
    return pilot.numerics.cell;
}

std::optional<PilotChoice> choose_by_pilot(const co::CollapseCase& c, const RunSettings& settings, double tolerance,
                                           const std::function<bool()>& stop) {
    co::CollapseCase pilot = c;
    pilot.numerics.cell = pilot_cell(c);
    RunSettings ps = settings;
    ps.diagnostics = DiagnosticSet::from_names({"dissipation"});
    RunCallbacks cb;
    cb.stop = stop;
    const RunResult r = run_collapse(pilot, rh::Surface::drucker_prager, ps, cb);
    if (r.status == "interrupted") return std::nullopt;
    if (r.status != "completed" || r.dissipation.energy.empty())
        throw std::runtime_error("yield_surface auto: the DP pilot run did not complete (" + r.status + ")");
    std::vector<double> edges;
    for (double e : r.dissipation.edges_deg) edges.push_back(e * rheology::pi / 180.0);
    const double q95 = scene::dissipation_quantile(edges, r.dissipation.energy, 0.95);
    PilotChoice p;
    p.choice = scene::choose_surface(q95, std::sin(c.sand.friction.phi), tolerance,
                                     "95% of the energy dissipated in a DP pilot run at " +
                                         io::significant(pilot.numerics.cell * 1e3, 3) + " mm cells",
                                     c.sand.mn_calibration);
    p.record = p.choice;
    p.record["pilot"] = {{"cell", pilot.numerics.cell},
                         {"steps", r.steps},
                         {"wall_s", r.wall_s},
                         {"dissipation_fraction_lode_5deg", r.dissipation_fraction_lode_5deg}};
    return p;
}

}  // namespace granvisc::axisym
