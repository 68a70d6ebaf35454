#include "granvisc/shallow/auto_choice.hpp"

#include <algorithm>
#include <cmath>

#include "granvisc/io/number.hpp"

namespace granvisc::shallow {

namespace rh = granvisc::rheology;

namespace {
bool contains(const std::vector<rh::Surface>& v, rh::Surface s) { return std::find(v.begin(), v.end(), s) != v.end(); }
}  // namespace

std::vector<rh::Surface> layer1d_models(std::vector<rh::Surface> named, bool want_auto) {
    if (want_auto && !contains(named, rh::Surface::drucker_prager)) named.push_back(rh::Surface::drucker_prager);
    return named;
}

std::vector<rh::Surface> sweep_models(std::vector<rh::Surface> named) {
    if (!contains(named, rh::Surface::drucker_prager)) named.insert(named.begin(), rh::Surface::drucker_prager);
    return named;
}

std::vector<EpsChoice> choose_per_eps(const SweepResult& res, const solver1d::LayerParams& layer, double tolerance) {
    std::vector<EpsChoice> out;
    const double mu = std::tan(layer.slope);  // Bagnold: mu = tan(zeta) throughout the depth
    for (const auto& r : res.runs) {
        if (r.model != rh::Surface::drucker_prager || !r.error.empty()) continue;
        out.push_back({r.eps, rh::choose_surface_by_dissipation(
                                  r.result.lode_bin_edges, r.result.power, mu, tolerance,
                                  "95% of the dissipation of a DP pilot run, eps = " + io::significant(r.eps, 3),
                                  layer.viscosity.mn_calibration)});
    }
    return out;
}

AutoSweep run_sweep_with_auto(const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                              const solver1d::MarchOptions& march, const SweepParams& sweep, bool want_auto,
                              const SweepStop& stop) {
    AutoSweep out{run_sweep(layer, spread, march, sweep, stop), sweep.models, {}};
    if (!want_auto || out.result.stopped) return out;
    out.choices = choose_per_eps(out.result, layer, sweep.tol);
    bool need_mn = false;
    for (const auto& c : out.choices) need_mn |= c.choice.surface != rh::Surface::drucker_prager;
    if (need_mn && !contains(out.models, rh::Surface::matsuoka_nakai)) {
        SweepParams with_mn = sweep;
        with_mn.models.push_back(rh::Surface::matsuoka_nakai);
        out.result = run_sweep(layer, spread, march, with_mn, stop);
        out.models = with_mn.models;
    }
    return out;
}

}  // namespace granvisc::shallow
