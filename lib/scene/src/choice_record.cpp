#include "granvisc/scene/choice_record.hpp"

namespace granvisc::scene {

io::Record choice_record(const rheology::SurfaceChoice& ch) {
    io::Record r;
    r.put("chosen", rheology::short_name(ch.surface)).put("reason", ch.reason);
    r.put("lode_bound_deg", ch.theta_max * 180 / rheology::pi, "deg");
    r.put("stress_error_mc_vs_dp", ch.stress_error_mc, "1").put("stress_error_mn_vs_dp", ch.stress_error_mn, "1");
    r.put("tolerance", ch.tolerance, "1");
    return r;
}

}  // namespace granvisc::scene
