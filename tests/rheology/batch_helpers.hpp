// What the batch tests share: the instruction sets this CPU runs, the mu(I) coefficient sets,
// random cells, and the batch's largest difference from the scalar kernel, through the public
// entry point and through the vector loop alone.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "barker_gray.hpp"
#include "granvisc/rheology/batch.hpp"
#include "granvisc/rheology/stress.hpp"
#include "granvisc/rheology/well_posedness.hpp"
#include "random_tensors.hpp"

namespace granvisc::test {

/// The instruction sets this CPU runs (baseline always).
inline std::vector<rheology::BatchIsa> batch_isas() {
    using rheology::BatchIsa;
    std::vector<BatchIsa> out;
    for (BatchIsa i : {BatchIsa::baseline, BatchIsa::avx2, BatchIsa::avx512}) {
        const rheology::ViscosityBatch b(rheology::ViscosityModel(rheology::ViscosityParams{}), i);
        if (b.isa() == i) out.push_back(i);
    }
    return out;
}

/// A friction law's coefficients and a name for the test's messages.
struct Law {
    std::string name;
    rheology::FrictionParams f;
};

/// Jop et al.'s glass beads; the same with mu_2 = 0.9 (above the MN loop's mu range); Barker &
/// Gray's coefficients, with and without mu_inf; granvisc's defaults for the regularised law.
inline std::vector<Law> mu_i_laws() {
    using rheology::FrictionLaw;
    rheology::FrictionParams jop;
    jop.law = FrictionLaw::mu_i;
    rheology::FrictionParams steep = jop;
    steep.mu_2 = 0.9;
    rheology::FrictionParams bg = barker_gray();
    bg.i_1n = rheology::well_posed_i1n(bg);
    rheology::FrictionParams bg0 = bg;
    bg0.mu_inf = 0.0;
    bg0.i_1n = rheology::well_posed_i1n(bg0);
    rheology::FrictionParams reg;
    reg.law = FrictionLaw::mu_i_regularised;
    reg.i_1n = rheology::well_posed_i1n(reg);
    return {{"mu(I)", jop},
            {"mu(I), mu_2 0.9", steep},
            {"regularised, Barker-Gray", bg},
            {"regularised, mu_inf 0", bg0},
            {"regularised, defaults", reg}};
}

/// The hard unit-norm shapes: theta = -30 deg and +30 deg exactly, within 1e-5 deg of -30, theta
/// = 0, simple shear, and one random deviator (random_deviatoric from g).
inline std::vector<rheology::Sym3> hard_shapes(std::mt19937_64& g) {
    using rheology::Sym3;
    const double s3 = 1.0 / std::sqrt(3.0);
    return {Sym3::diagonal(-2 * s3, s3, s3),
            Sym3::diagonal(2 * s3, -s3, -s3),
            Sym3::diagonal(-2 * s3, s3 * (1 + 1e-7), s3 * (1 - 1e-7)),
            Sym3::diagonal(1, 0, -1),
            Sym3{0, 0, 0, 0.5, 0, 0},
            random_deviatoric(g)};
}

/// Relative difference of nu from the scalar kernel's ref; infinite where one is NaN and the other not.
inline double relative_difference(double nu, double ref) {
    if (std::isnan(nu) || std::isnan(ref)) return std::isnan(nu) && std::isnan(ref) ? 0.0 : HUGE_VAL;
    return nu == ref ? 0.0 : std::fabs(nu - ref) / std::fabs(ref);
}

/// Largest relative difference between the batch and the scalar kernel over the cells.
inline double worst_difference(const rheology::ViscosityBatch& batch, const rheology::ViscosityModel& model,
                               const std::vector<rheology::Sym3>& d, const std::vector<double>& p) {
    std::vector<double> nu(d.size(), -1.0);
    batch(d.data(), p.data(), nu.data(), d.size());
    double worst = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        const double e = relative_difference(nu[i], model.kinematic_viscosity(d[i], p[i]));
        if (!(e <= worst)) worst = e;
    }
    return worst;
}

/// The vector loop alone (no scalar fix-up), block by block on the batch's instruction set: the
/// largest relative difference from the scalar kernel over the cells it keeps (needs_scalar
/// false), and in `share` the fraction of cells it keeps. A batch whose cells all took the
/// scalar kernel would pass worst_difference; this checks the vector path itself.
inline double worst_vector_difference(const rheology::ViscosityBatch& batch, const rheology::ViscosityModel& model,
                                      const std::vector<rheology::Sym3>& d, const std::vector<double>& p,
                                      double& share) {
    namespace dt = rheology::detail;
    const dt::BatchConstants& c = batch.constants();
    const double* dd = reinterpret_cast<const double*>(d.data());
    std::vector<double> nu(d.size(), -1.0);
    for (std::size_t i0 = 0; i0 < d.size(); i0 += dt::batch_block) {
        const std::size_t m = d.size() - i0 < dt::batch_block ? d.size() - i0 : dt::batch_block;
        switch (batch.isa()) {
#if GRANVISC_BATCH_DISPATCH
            case rheology::BatchIsa::avx512: dt::batch_avx512(c, dd + 6 * i0, p.data() + i0, nu.data() + i0, m); break;
            case rheology::BatchIsa::avx2: dt::batch_avx2(c, dd + 6 * i0, p.data() + i0, nu.data() + i0, m); break;
#endif
            default: dt::batch_baseline(c, dd + 6 * i0, p.data() + i0, nu.data() + i0, m); break;
        }
    }
    double worst = 0, kept = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (dt::needs_scalar(c, dd + 6 * i, p[i])) continue;
        kept += 1;
        const double e = relative_difference(nu[i], model.kinematic_viscosity(d[i], p[i]));
        if (!(e <= worst)) worst = e;
    }
    share = d.empty() ? 0.0 : kept / static_cast<double>(d.size());
    return worst;
}

/// The largest yield residual (stress.hpp) of the batch's stresses T = 2 rho nu D - p I, with
/// the friction coefficient of each cell from mu_of(||D||, p); ||D|| = sqrt(tr(D^2)/2) (eq. 8)
/// written out here.
template <class Mu>
double worst_residual(const rheology::ViscosityBatch& batch, const rheology::ViscosityParams& prm,
                      const std::vector<rheology::Sym3>& d, const std::vector<double>& p, Mu&& mu_of) {
    std::vector<double> nu(d.size());
    batch(d.data(), p.data(), nu.data(), d.size());
    double worst = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
        const rheology::Sym3& e = d[i];
        const double norm =
            std::sqrt(0.5 * (e.xx * e.xx + e.yy * e.yy + e.zz * e.zz + 2 * (e.xy * e.xy + e.xz * e.xz + e.yz * e.yz)));
        const rheology::Sym3 t = rheology::aligned_stress(prm.rho * nu[i], e, p[i]);
        const double r =
            std::fabs(rheology::yield_residual(prm.surface, t, mu_of(norm, p[i]), prm.tau_y, prm.mn_calibration));
        if (!(r <= worst)) worst = r;
    }
    return worst;
}

/// n random deviatoric strain rates (random_deviatoric: a third near theta = +-30 deg, a third
/// near 0) with ||D|| from 1e-3 to 1e3 and pressures p from 1e-3 to 1e5 Pa, both log-uniform.
inline std::vector<rheology::Sym3> random_cells(std::size_t n, unsigned seed, std::vector<double>& p) {
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> lp(-3, 5), scale(-3, 3);
    std::vector<rheology::Sym3> d(n);
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        d[i] = std::pow(10.0, scale(g)) * random_deviatoric(g);
        p[i] = std::pow(10.0, lp(g));
    }
    return d;
}

}  // namespace granvisc::test
