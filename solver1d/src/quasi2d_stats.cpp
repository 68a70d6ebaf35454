// granvisc solver1d: the quasi-2D station statistics (see quasi2d_stats.hpp).
#include "granvisc/solver1d/quasi2d_stats.hpp"

#include <algorithm>
#include <cmath>

#include "granvisc/solver1d/scaling.hpp"

namespace granvisc::solver1d {

Quasi2dStatistics::Quasi2dStatistics(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                                     double length, MarchResult& res)
    : prm_(prm), spread_(spread), opt_(opt), length_(length), res_(res) {
    bin_ = opt.lode_bin_deg * rheology::pi / 180.0;
    nbins_ = static_cast<int>(std::ceil(2.0 * (rheology::pi / 6.0) / bin_ - 1e-9));
    res.lode_bin_edges.clear();
    for (int b = 0; b <= nbins_; ++b)
        res.lode_bin_edges.push_back(std::fmin(-rheology::pi / 6.0 + b * bin_, rheology::pi / 6.0));
    res.power.assign(nbins_, 0.0);
}

void Quasi2dStatistics::add(Station st, const std::vector<FaceSample>& faces, double dx) {
    const int n = static_cast<int>(faces.size()) - 1;
    const double dsigma = 1.0 / n;
    const bool counted = dx > 0.0;
    // A flowing-region point with Lode angle theta and eq. 45 estimate t45 at z/h = sigma.
    auto consider = [&](double theta, double t45, double sigma) {
        st.lode_max = std::fmax(st.lode_max, std::fabs(theta));
        if (!counted) return;  // the inlet: an imposed profile
        res_.lode_eq45_max = std::fmax(res_.lode_eq45_max, std::fabs(t45));
        if (std::fabs(theta) > res_.lode_max) {
            res_.lode_max = std::fabs(theta);
            res_.lode_at_max = theta;
            res_.lode_max_x = st.x;
            res_.lode_max_zh = sigma;
            res_.lode_eq45_at_max = t45;
        }
    };
    const double g = prm_.gravity, eps = spread_.eps;
    double dmax = 0;
    std::vector<rheology::DeviatoricInvariants> inv(n + 1);
    set_depth_profile(st, faces, prm_.viscosity.rho);
    for (int f = 0; f <= n; ++f) {
        inv[f] = rheology::deviatoric_invariants(faces[f].d);
        dmax = std::fmax(dmax, inv[f].norm);
    }
    for (int f = 0; f <= n; ++f) {
        const FaceSample& fs = faces[f];
        const double r = inv[f].norm;
        const double theta = inv[f].theta;
        const auto yv = rheology::yield_viscosity(prm_.viscosity, fs.d, fs.p);
        const double eor = yv.eta / prm_.viscosity.rho;
        if (!(eor >= prm_.viscosity.nu_min && eor <= prm_.viscosity.nu_max)) ++res_.capped_faces;
        if (counted) {
            const double vol =
                st.width_ratio * st.depth * ((f == 0 || f == n) ? 0.5 : 1.0) * dsigma * dx;  // b(0) = 1 m
            const double pw = 4.0 * prm_.viscosity.rho * fs.nu * r * r * vol;
            int b = static_cast<int>(std::floor((theta + rheology::pi / 6.0) / bin_));
            b = std::clamp(b, 0, nbins_ - 1);
            res_.power[b] += pw;
            power_total_ += pw;
            if (std::fabs(theta) < 5.0 * rheology::pi / 180.0) power_low_ += pw;
        }
        if (!(r >= opt_.flow_floor * dmax) || !(r > 0)) continue;  // not in the flowing region
        consider(theta, lode_eq45(fs.d, eps, length_, g), f * dsigma);
    }
    // The edge of the flowing region, ||D|| = flow_floor * max ||D||, lies between faces;
    // theta there (linear interpolation in sigma) makes max|theta| independent of where the
    // faces happen to fall (it is largest at the edge, next to the free surface).
    const double floor_d = opt_.flow_floor * dmax;
    for (int f = 1; f < n; ++f) {  // not into the surface face (du/dz = 0 there by the BC row)
        const double r0 = inv[f - 1].norm, r1 = inv[f].norm;
        if (!((r0 >= floor_d) != (r1 >= floor_d)) || !(floor_d > 0)) continue;
        const double t = (r0 - floor_d) / (r0 - r1);
        const double th = inv[f - 1].theta + t * (inv[f].theta - inv[f - 1].theta);
        const double e0 = lode_eq45(faces[f - 1].d, eps, length_, g);
        const double e1 = lode_eq45(faces[f].d, eps, length_, g);
        consider(th, e0 + t * (e1 - e0), (f - 1 + t) * dsigma);
    }
    res_.stations.push_back(st);
}

void Quasi2dStatistics::finish() { res_.power_fraction_5deg = power_total_ > 0 ? power_low_ / power_total_ : 0.0; }

}  // namespace granvisc::solver1d
