#include "granvisc/scene/auto_surface.hpp"

namespace granvisc::scene {

void to_json(nlohmann::json& j, const SurfaceChoice& ch) {
    j = {{"chosen", rheology::short_name(ch.surface)},          {"reason", ch.reason},
         {"lode_bound_deg", ch.theta_max * 180 / rheology::pi}, {"stress_error_mc_vs_dp", ch.stress_error_mc},
         {"stress_error_mn_vs_dp", ch.stress_error_mn},         {"tolerance", ch.tolerance}};
}

}  // namespace granvisc::scene
