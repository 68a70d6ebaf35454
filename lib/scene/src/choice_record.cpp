#include "granvisc/scene/choice_record.hpp"

namespace granvisc::scene {

nlohmann::json choice_record(const rheology::SurfaceChoice& ch) {
    return {{"chosen", rheology::short_name(ch.surface)},          {"reason", ch.reason},
            {"lode_bound_deg", ch.theta_max * 180 / rheology::pi}, {"stress_error_mc_vs_dp", ch.stress_error_mc},
            {"stress_error_mn_vs_dp", ch.stress_error_mn},         {"tolerance", ch.tolerance}};
}

}  // namespace granvisc::scene
