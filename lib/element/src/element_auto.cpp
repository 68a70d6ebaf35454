#include "granvisc/element/element_auto.hpp"

#include <cmath>

#include "granvisc/scene/choice_record.hpp"

namespace granvisc::element {

namespace rh = granvisc::rheology;

rheology::SurfaceChoice choose_for(const Report& r, const Request& rq) {
    const double mu = std::sin(rq.setup.viscosity.friction.phi);
    return rheology::choose_surface(r.tensor.theta, mu, rq.auto_tolerance, "the Lode angle of this tensor",
                                    rq.setup.viscosity.mn_calibration);
}

AutoEvaluation evaluate_with_auto(const Request& rq, const std::function<Report(const Setup&)>& eval) {
    AutoEvaluation out;
    out.report = eval(rq.setup.models.empty()
                          ? Setup{rq.setup.p, {rh::Surface::drucker_prager}, rq.setup.viscosity, rq.setup.tau_y}
                          : rq.setup);
    if (!rq.auto_surface) return out;
    const rheology::SurfaceChoice ch = choose_for(out.report, rq);
    Setup s = rq.setup;
    const Model m = ch.surface;
    bool present = false;
    for (auto x : s.models) present |= x == m;
    if (!present) s.models.push_back(m);
    out.report = eval(s);
    out.choice = scene::choice_record(ch);
    return out;
}

}  // namespace granvisc::element
