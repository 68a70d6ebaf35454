// granvisc C interface (granvisc.h): parameters checked by rheology::validate, tensors through
// element::BatchEvaluator (the vectorised kernel), exceptions turned into return codes.
#include "granvisc.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/element/batch_eval.hpp"
#include "granvisc/rheology/registry.hpp"

namespace {

namespace rh = granvisc::rheology;

thread_local std::string last_error;

/// The registry's names (registry.hpp), refused in its words; a null calibration: the default.
rh::Surface surface_from(const char* s) { return rh::surface_from_name(s ? s : ""); }
rh::MnCalibration calibration_from(const char* s) {
    return s ? rh::mn_calibration_from_name(s) : rh::ViscosityParams{}.mn_calibration;
}

}  // namespace

extern "C" {

void granvisc_default_params(granvisc_params* prm) {
    rh::ViscosityParams v;
    prm->abi = GRANVISC_C_ABI;
    prm->surface = "mn";
    prm->phi_deg = rh::find_parameter(rh::material_parameters(v), "phi")->typed();  // the declared default, in degrees
    prm->rho = v.rho;
    prm->nu_min = v.nu_min;
    prm->nu_max = v.nu_max;
    prm->tau_y = -1.0;
    prm->strain_rate_floor = v.strain_rate_floor;
    prm->p_min = v.p_min;
    prm->mn_calibration = "isochoric";
}

int granvisc_evaluate(const granvisc_params* prm, size_t n, const double* d, const double* p, size_t p_stride,
                      double* eta, double* nu, double* radius, double* ratio, double* theta) {
    try {
        if (!prm) throw std::invalid_argument("params: NULL");
        if (prm->abi != GRANVISC_C_ABI)
            throw std::invalid_argument("params.abi = " + std::to_string(prm->abi) + ": expected " +
                                        std::to_string(GRANVISC_C_ABI) + " (call granvisc_default_params)");
        if (n > 0 && (!d || !p)) throw std::invalid_argument("d, p: NULL");
        rh::ViscosityParams v;
        v.surface = surface_from(prm->surface);
        v.friction.phi = prm->phi_deg * rh::pi / 180.0;
        v.rho = prm->rho;
        v.nu_min = prm->nu_min;
        v.nu_max = prm->nu_max;
        v.strain_rate_floor = prm->strain_rate_floor;
        v.p_min = prm->p_min;
        v.mn_calibration = calibration_from(prm->mn_calibration);
        v.tau_y = prm->tau_y >= 0 ? prm->tau_y : 1.0;  // checked here only when given
        if (v.surface == rh::Surface::von_mises && prm->tau_y >= 0 && !(prm->tau_y > 0))
            throw std::invalid_argument("tau_y = 0 Pa: expected > 0 for von Mises");
        rh::validate(v);
        if (!std::isfinite(prm->tau_y)) throw std::invalid_argument("tau_y: expected a finite yield stress or < 0");
        const granvisc::element::BatchEvaluator eval({v.surface}, v, prm->tau_y);
        granvisc::element::BatchSurfaceOut out{eta, nu, radius, ratio, 1};
        eval(reinterpret_cast<const rh::Sym3*>(d), p, p_stride, n, &out, theta, 1);
        last_error.clear();
        return 0;
    } catch (const std::exception& e) {
        last_error = e.what();
        return 2;
    }
}

const char* granvisc_last_error(void) { return last_error.c_str(); }

const char* granvisc_version(void) { return GRANVISC_VERSION; }

const char* granvisc_surface_names(void) {
    static const std::string names = rh::join_names(rh::surface_names());
    return names.c_str();
}

}  // extern "C"
