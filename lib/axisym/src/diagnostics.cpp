// granvisc axisym: profiles, runout, dissipation, shear bands, stress ratios (diagnostics.hpp).
#include "granvisc/axisym/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "granvisc/axisym/parallel.hpp"
#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/well_posedness.hpp"

namespace granvisc::axisym {

namespace {
constexpr double kDeg = 180.0 / rheology::pi;
}

DiagnosticSet DiagnosticSet::from_names(const std::vector<std::string>& names) {
    DiagnosticSet s{false, false, false, false, false, false};
    for (const auto& n : names)
        if ((n == "all" || n == "none") && names.size() > 1)
            throw std::invalid_argument(
                "diagnostic '" + n +
                "' with others: expected all or none alone, or a list of "
                "profiles, vtk, lode_field, dissipation, shear_bands, stress_ratios, well_posedness");
    for (const auto& n : names) {
        if (n == "all") s = DiagnosticSet{};
        else if (n == "none") s = DiagnosticSet{false, false, false, false, false, false, false};
        else if (n == "profiles") s.profiles = true;
        else if (n == "vtk") s.vtk = true;
        else if (n == "lode_field") s.lode_field = true;
        else if (n == "dissipation") s.dissipation = true;
        else if (n == "shear_bands") s.shear_bands = true;
        else if (n == "stress_ratios") s.stress_ratios = true;
        else if (n == "well_posedness") s.well_posedness = true;
        else
            throw std::invalid_argument("diagnostic '" + n +
                                        "': expected all, none or a list of profiles, vtk, lode_field, "
                                        "dissipation, shear_bands, stress_ratios, well_posedness");
    }
    return s;
}

std::vector<std::string> DiagnosticSet::names() const {
    std::vector<std::string> v;
    if (profiles) v.push_back("profiles");
    if (vtk) v.push_back("vtk");
    if (lode_field) v.push_back("lode_field");
    if (dissipation) v.push_back("dissipation");
    if (shear_bands) v.push_back("shear_bands");
    if (stress_ratios) v.push_back("stress_ratios");
    if (well_posedness) v.push_back("well_posedness");
    return v;
}

void validate(const DiagnosticParams& d) {
    using rheology::detail::require;
    require(d.shear_band_rate > 0 && std::isfinite(d.shear_band_rate), "shear_band_rate", d.shear_band_rate, "> 0 1/s");
    require(d.shear_band_lode > 0 && d.shear_band_lode < rheology::pi / 6, "shear_band_lode", d.shear_band_lode,
            "in (0, pi/6) rad");
    require(d.lode_bins >= 2 && d.lode_bins % 2 == 0, "lode_bins", d.lode_bins, "an even number >= 2");
    require(d.sand_fraction > 0 && d.sand_fraction < 1, "sand_fraction", d.sand_fraction, "in (0, 1)");
}

std::vector<double> deposit_profile(const Grid& g, const std::vector<double>& alpha) {
    std::vector<double> h(g.nr, 0.0);
    for (int i = 0; i < g.nr; ++i) {
        double s = 0;
        for (int j = 0; j < g.nz; ++j) s += alpha[g.c(i, j)];
        h[i] = s * g.h;
    }
    return h;
}

double runout_radius(const Grid& g, const std::vector<double>& h, double threshold, double r_start) {
    // start at r_start, then at the first column there that carries sand
    int i0 = 0;
    while (i0 < g.nr && g.r_centre(i0) < r_start) ++i0;
    while (i0 < g.nr && h[i0] < threshold) ++i0;
    if (i0 == g.nr) return 0.0;
    for (int i = i0 + 1; i < g.nr; ++i)
        if (h[i] < threshold) {
            const double r1 = g.r_centre(i - 1), r2 = g.r_centre(i);
            return r1 + (h[i - 1] - threshold) / (h[i - 1] - h[i]) * (r2 - r1);
        }
    return g.nr * g.h;  // reaches the outer wall
}

double sand_beyond(const Grid& g, const std::vector<double>& h, double r_front) {
    if (h.size() != static_cast<std::size_t>(g.nr))
        throw std::invalid_argument("sand_beyond: the profile needs one value per column");
    double beyond = 0, total = 0;
    for (int i = 0; i < g.nr; ++i) {
        const double v = h[i] * g.r_centre(i);
        total += v;
        if (g.r_centre(i) > r_front) beyond += v;
    }
    return total > 0 ? beyond / total : 0.0;
}

DepositDifference deposit_difference(const Grid& g, const std::vector<double>& h_ref, const std::vector<double>& h,
                                     double threshold, double r_start, const std::vector<double>& levels) {
    if (h_ref.size() != static_cast<std::size_t>(g.nr) || h.size() != h_ref.size())
        throw std::invalid_argument("deposit_difference: profiles need one value per column");
    DepositDifference d;
    auto change = [](double value, double reference) { return reference > 0 ? value / reference - 1.0 : std::nan(""); };
    d.runout = change(runout_radius(g, h, threshold, r_start), runout_radius(g, h_ref, threshold, r_start));
    double diff = 0, vol = 0, dmax = 0, hmax = 0;  // the columns' common factor 2 pi dr cancels
    for (int i = 0; i < g.nr; ++i) {
        diff += std::fabs(h[i] - h_ref[i]) * g.r_centre(i);
        vol += h_ref[i] * g.r_centre(i);
        dmax = std::max(dmax, std::fabs(h[i] - h_ref[i]));
        hmax = std::max(hmax, h_ref[i]);
    }
    d.volume = vol > 0 ? diff / vol : std::nan("");
    d.height = hmax > 0 ? dmax / hmax : std::nan("");
    d.levels = levels;
    for (double level : levels)
        d.contours.push_back(change(runout_radius(g, h, level, r_start), runout_radius(g, h_ref, level, r_start)));
    return d;
}

void DissipationHistogram::reset(int bins) {
    edges_deg.resize(bins + 1);
    for (int b = 0; b <= bins; ++b) edges_deg[b] = -30.0 + 60.0 * b / bins;
    energy.assign(bins, 0.0);
}

void DissipationHistogram::accumulate(const Simulation& s, double dt, const DiagnosticParams& d) {
    (void)d;
    const Grid& g = s.grid();
    const Properties& pr = s.properties();
    const int bins = static_cast<int>(energy.size());
    const std::vector<double>& alpha = s.alpha();
    // per-chunk histograms, added in order (deterministic)
    std::vector<std::vector<double>> part(kReductionChunks, std::vector<double>(bins, 0.0));
    parallel_chunks(static_cast<std::ptrdiff_t>(g.cells()), kReductionChunks,
                    [&](int c, std::ptrdiff_t b, std::ptrdiff_t e) {
                        for (std::ptrdiff_t k = b; k < e; ++k) {
                            const double a = alpha[k];
                            if (!(a > 0)) continue;
                            const auto inv = rheology::deviatoric_invariants(cell_strain_rate(pr, k));
                            if (inv.at_rest) continue;
                            const double power = 4.0 * a * pr.eta_sand[k] * inv.norm * inv.norm;  // [W/m^3]
                            const int i = static_cast<int>(k % g.nr);
                            int bin = static_cast<int>(std::floor((inv.theta * kDeg + 30.0) / 60.0 * bins));
                            bin = std::clamp(bin, 0, bins - 1);
                            part[c][bin] += power * 2.0 * rheology::pi * g.cell_volume(i) * dt;
                        }
                    });
    for (const auto& p : part)
        for (int b = 0; b < bins; ++b) energy[b] += p[b];
}

double DissipationHistogram::total() const {
    double s = 0;
    for (double e : energy) s += e;
    return s;
}

double DissipationHistogram::fraction_within(double limit_deg) const {
    const double tot = total();
    if (!(tot > 0)) return 0.0;
    double s = 0;
    for (std::size_t b = 0; b < energy.size(); ++b)
        if (edges_deg[b] >= -limit_deg - 1e-9 && edges_deg[b + 1] <= limit_deg + 1e-9) s += energy[b];
    return s / tot;
}

ShearBands shear_bands(const Simulation& s, const DiagnosticParams& d) {
    const Grid& g = s.grid();
    const Properties& pr = s.properties();
    ShearBands out;
    const double cell_area = g.h * g.h;
    out.isochoric_area =
        cell_area * parallel_sum(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
            if (s.alpha()[k] < d.sand_fraction) return 0.0;
            const auto inv = rheology::deviatoric_invariants(cell_strain_rate(pr, k));
            return (inv.norm > d.shear_band_rate && std::fabs(inv.theta) < d.shear_band_lode) ? 1.0 : 0.0;
        });
    out.fast_area =
        cell_area * parallel_sum(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
            if (s.alpha()[k] < d.sand_fraction) return 0.0;
            return rheology::scaled_norm(rheology::deviator(cell_strain_rate(pr, k))) > d.shear_band_rate ? 1.0 : 0.0;
        });
    return out;
}

namespace {
RatioStats stats_of(std::vector<double> v) {
    RatioStats s;
    s.cells = static_cast<long>(v.size());
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.min = v.front();
    s.max = v.back();
    const std::size_t k = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size()))) - 1;
    s.p99 = v[std::min(k, v.size() - 1)];
    return s;
}
}  // namespace

StressRatios stress_ratios(const Simulation& s, const DiagnosticParams& d, std::vector<double>* mc_dp,
                           std::vector<double>* mn_dp) {
    const Grid& g = s.grid();
    const Properties& pr = s.properties();
    rheology::ViscosityParams dp = s.materials().sand, mc = dp, mn = dp;
    dp.surface = rheology::Surface::drucker_prager;
    mc.surface = rheology::Surface::mohr_coulomb;
    mn.surface = rheology::Surface::matsuoka_nakai;
    const double undefined = std::numeric_limits<double>::quiet_NaN();  // in the air, at rest
    std::vector<double> rmc(g.cells(), undefined), rmn(g.cells(), undefined);
    std::vector<char> valid(g.cells(), 0);
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        if (s.alpha()[k] < d.sand_fraction) return;
        const auto D = cell_strain_rate(pr, k);
        const auto ydp = rheology::yield_viscosity(dp, D, s.p()[k]);
        if (ydp.at_rest || !(ydp.eta > 0)) return;
        const auto ymc = rheology::yield_viscosity(mc, D, s.p()[k]);
        const auto ymn = rheology::yield_viscosity(mn, D, s.p()[k]);
        rmc[k] = ymc.eta / ydp.eta;  // same D: ||T_dev|| = 2 eta ||D||
        rmn[k] = ymn.eta / ydp.eta;
        valid[k] = 1;
    });
    std::vector<double> a, b;
    for (std::size_t k = 0; k < g.cells(); ++k)
        if (valid[k]) {
            a.push_back(rmc[k]);
            b.push_back(rmn[k]);
        }
    StressRatios out{stats_of(std::move(a)), stats_of(std::move(b))};
    if (mc_dp) *mc_dp = std::move(rmc);
    if (mn_dp) *mn_dp = std::move(rmn);
    return out;
}

WellPosedShares well_posed_shares(const rheology::ViscosityParams& sand, const std::vector<double>& alpha,
                                  const std::vector<double>& norm_d, const std::vector<double>& p,
                                  const std::vector<double>& eta_sand, double sand_fraction) {
    const rheology::FrictionParams& f = sand.friction;
    if (!rheology::needs_inertial_number(f))
        throw std::invalid_argument("well_posed_shares: friction law constant: expected mu_i or mu_i_regularised");
    const std::size_t n = alpha.size();
    if (norm_d.size() != n || p.size() != n || eta_sand.size() != n)
        throw std::invalid_argument("well_posed_shares: alpha, ||D||, p and eta_sand need one value per cell");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    WellPosedShares out;
    bool has_range = true;
    try {
        out.i_1n = rheology::well_posed_i1n(f);
        out.i_2n = rheology::well_posed_i2n(f);
    } catch (const std::invalid_argument&) {  // ill-posed at every I: no range to split by
        has_range = false;
        out.i_1n = out.i_2n = nan;
    }
    const double eta_cap = sand.rho * sand.nu_max * (1 - 1e-12);
    long rest = 0, ill = 0, low = 0, high = 0, below = 0;
    std::vector<double> flowing_i;
    for (std::size_t k = 0; k < n; ++k) {
        if (!(alpha[k] >= sand_fraction)) continue;
        ++out.sand_cells;
        if (norm_d[k] <= sand.strain_rate_floor || !(norm_d[k] > 0) || eta_sand[k] >= eta_cap) {
            ++rest;
            continue;
        }
        const double i = rheology::inertial_number(norm_d[k], std::max(p[k], sand.p_min), f);
        flowing_i.push_back(i);
        const bool below_range = has_range && i < out.i_1n;
        below += below_range;
        if (rheology::well_posedness_coefficient(f, i) > 0) {
            ++ill;
            low += below_range;
            high += has_range && i > out.i_2n;
        }
    }
    const double cells = static_cast<double>(out.sand_cells);
    auto share = [&](long m) { return out.sand_cells > 0 ? static_cast<double>(m) / cells : nan; };
    out.at_rest = share(rest);
    out.ill_posed = share(ill);
    out.well_posed = share(out.sand_cells - rest - ill);
    out.ill_posed_low = has_range ? share(low) : nan;
    out.ill_posed_high = has_range ? share(high) : nan;
    out.below_i1n = has_range ? share(below) : nan;
    out.i_median = out.i_p99 = nan;
    if (!flowing_i.empty()) {
        std::sort(flowing_i.begin(), flowing_i.end());
        const auto at = [&](double q) {
            const std::size_t m = static_cast<std::size_t>(std::ceil(q * static_cast<double>(flowing_i.size()))) - 1;
            return flowing_i[std::min(m, flowing_i.size() - 1)];
        };
        out.i_median = at(0.5);
        out.i_p99 = at(0.99);
    }
    return out;
}

WellPosedShares well_posed_shares(const Simulation& s, const DiagnosticParams& d) {
    std::vector<double> norm_d, theta;
    strain_invariants(s, norm_d, theta);
    return well_posed_shares(s.materials().sand, s.alpha(), norm_d, s.p(), s.properties().eta_sand, d.sand_fraction);
}

void strain_invariants(const Simulation& s, std::vector<double>& norm_d, std::vector<double>& theta,
                       double sand_fraction) {
    const Grid& g = s.grid();
    norm_d.assign(g.cells(), 0.0);
    theta.assign(g.cells(), 0.0);
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const auto inv = rheology::deviatoric_invariants(cell_strain_rate(s.properties(), k));
        norm_d[k] = inv.norm;
        theta[k] = s.alpha()[k] < sand_fraction ? std::nan("") : inv.theta;
    });
}

}  // namespace granvisc::axisym
