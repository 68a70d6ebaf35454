// granvisc element test at scale: the element test's per-surface numbers for many strain-rate
// tensors at once, through the vectorised kernel (rheology/batch.hpp).
//
// For each tensor D [1/s] (Sym3: xx yy zz xy xz yz) and pressure p [Pa], and for each requested
// yield surface s, with ||D|| the eq. 8 norm of dev(D) (||A|| = sqrt(tr(A^2)/2)):
//   eta_s     [Pa s]   the viscosity on the yield surface, uncapped (+inf at rest)
//   nu_s      [m^2/s]  clamp(eta_s / rho, nu_min, nu_max), the cap of viscosity.hpp
//   radius_s  [-]      ||T_dev|| / p = 2 eta_s ||D|| / p (0 at rest; NaN when p = 0)
//   ratio_s   [-]      ||T_dev,s|| / ||T_dev,DP||: radius_s over DP's yield radius (NaN at rest)
// and the Lode angle theta [rad] of dev(D) (eq. 12; 0 at rest). These are the numbers of
// element::evaluate (element.hpp) for the same tensor; a trace is removed as there (the kernel
// evaluates dev(D)), without the warning, which the caller gives per batch.
//
// eta comes from the batch kernel run with rho = 1 and no cap, where nu = eta; the cap is then
// applied with the real rho by capped_kinematic_viscosity, the formula element::evaluate uses.
// von Mises without a yield stress uses tau_y = sin(phi) p per tensor, as element::evaluate
// does: the kernel's Drucker-Prager loop with a constant mu = sin(phi) and no pressure floor
// evaluates exactly tau_y / (2 ||D||). Plain C++14 and header-only, so that the C interface
// (lib/capi) compiles it into its shared library as it is.
#ifndef GRANVISC_ELEMENT_BATCH_EVAL_HPP
#define GRANVISC_ELEMENT_BATCH_EVAL_HPP

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "granvisc/rheology/batch.hpp"
#include "granvisc/rheology/params.hpp"

namespace granvisc {
namespace element {

/// The columns of one surface: value i at pointer[i * stride]; any pointer may be null (not wanted).
struct BatchSurfaceOut {
    double* eta = nullptr;     ///< [Pa s]
    double* nu = nullptr;      ///< [m^2/s]
    double* radius = nullptr;  ///< ||T_dev|| / p [-]
    double* ratio = nullptr;   ///< relative to DP [-]
    std::size_t stride = 1;    ///< distance between the values of consecutive tensors
};

/// Evaluates the surfaces of `surfaces` with the parameters `viscosity` (its `surface` field is
/// ignored). tau_y < 0: von Mises with tau_y = sin(phi) p of each tensor. Call validate() on the
/// parameters first (rheology::validate); the evaluator itself does not throw.
class BatchEvaluator {
public:
    BatchEvaluator(const std::vector<rheology::Surface>& surfaces, const rheology::ViscosityParams& viscosity,
                   double tau_y = -1.0)
        : surfaces_(surfaces), prm_(viscosity) {
        dp_ = make(rheology::Surface::drucker_prager, viscosity);
        for (rheology::Surface s : surfaces) {
            if (s == rheology::Surface::von_mises && !(tau_y >= 0)) {
                rheology::ViscosityParams v = viscosity;  // tau_y = sin(phi) p: DP, constant mu, p as given
                v.friction.law = rheology::FrictionLaw::constant;
                v.p_min = 0.0;
                models_.push_back(make(rheology::Surface::drucker_prager, v));
            } else {
                rheology::ViscosityParams v = viscosity;
                v.tau_y = tau_y;
                models_.push_back(make(s, v));
            }
        }
    }

    const std::vector<rheology::Surface>& surfaces() const { return surfaces_; }
    /// Whether every surface goes through the vectorised loop (false for mu(I) laws).
    bool vectorised() const {
        bool all = dp_->vectorised();
        for (const auto& m : models_) all = all && m->vectorised();
        return all;
    }

    /// n tensors d, pressures p[i * p_stride] (p_stride 0: one pressure for all); `out` has one
    /// entry per surface of the constructor; theta [rad] (theta[i * theta_stride]) may be null.
    void operator()(const rheology::Sym3* d, const double* p, std::size_t p_stride, std::size_t n,
                    const BatchSurfaceOut* out, double* theta, std::size_t theta_stride = 1) const {
        const std::size_t block = 1024;
        double pb[block], norm[block], eta_dp[block], eta[block];
        bool want_norm = false, want_dp = false;  // only what the outputs need
        for (std::size_t k = 0; k < models_.size(); ++k) {
            want_norm = want_norm || out[k].radius || out[k].ratio;
            want_dp = want_dp || out[k].ratio;
        }
        for (std::size_t i0 = 0; i0 < n; i0 += block) {
            const std::size_t m = n - i0 < block ? n - i0 : block;
            for (std::size_t i = 0; i < m; ++i) pb[i] = p[(i0 + i) * p_stride];
            const rheology::Sym3* dd = d + i0;
            if (theta) {
                for (std::size_t i = 0; i < m; ++i) {
                    const rheology::DeviatoricInvariants inv =
                        rheology::deviatoric_invariants(rheology::deviator(dd[i]));
                    norm[i] = inv.norm;
                    theta[(i0 + i) * theta_stride] = inv.theta;
                }
            } else if (want_norm) {
                for (std::size_t i = 0; i < m; ++i) norm[i] = rheology::scaled_norm(rheology::deviator(dd[i]));
            }
            if (want_dp) (*dp_)(dd, pb, eta_dp, m);
            for (std::size_t k = 0; k < models_.size(); ++k) {
                (*models_[k])(dd, pb, eta, m);
                const BatchSurfaceOut& o = out[k];
                if (!want_norm) {  // eta and nu only
                    for (std::size_t i = 0; i < m; ++i) {
                        const std::size_t at = (i0 + i) * o.stride;
                        if (o.eta) o.eta[at] = eta[i];
                        if (o.nu) o.nu[at] = rheology::capped_kinematic_viscosity(prm_, eta[i]);
                    }
                    continue;
                }
                for (std::size_t i = 0; i < m; ++i) {
                    const double e = eta[i], r = norm[i], pp = pb[i];
                    const bool at_rest = !(r > 0.0) || r <= prm_.strain_rate_floor;
                    const double pf = pp > prm_.p_min ? pp : prm_.p_min;  // the pressure the kernel used
                    const double radius = !(pp > 0.0) ? nan() : (at_rest ? 0.0 : 2.0 * e * r / pp);
                    const double y_dp = want_dp ? 2.0 * eta_dp[i] * r / pf : 0.0;
                    const std::size_t at = (i0 + i) * o.stride;
                    if (o.eta) o.eta[at] = e;
                    if (o.nu) o.nu[at] = rheology::capped_kinematic_viscosity(prm_, e);
                    if (o.radius) o.radius[at] = radius;
                    if (o.ratio) o.ratio[at] = at_rest || !(pp > 0.0) ? nan() : radius / y_dp;
                }
            }
        }
    }

private:
    static double nan() { return std::numeric_limits<double>::quiet_NaN(); }

    /// The kernel with rho = 1 and no cap: its nu is eta [Pa s].
    static std::unique_ptr<rheology::ViscosityBatch> make(rheology::Surface s, rheology::ViscosityParams v) {
        v.surface = s;
        v.rho = 1.0;
        v.nu_min = 0.0;
        v.nu_max = std::numeric_limits<double>::infinity();
        return std::unique_ptr<rheology::ViscosityBatch>(new rheology::ViscosityBatch(rheology::ViscosityModel(v)));
    }

    std::vector<rheology::Surface> surfaces_;
    rheology::ViscosityParams prm_;
    std::unique_ptr<rheology::ViscosityBatch> dp_;
    std::vector<std::unique_ptr<rheology::ViscosityBatch>> models_;
};

}  // namespace element
}  // namespace granvisc

#endif
