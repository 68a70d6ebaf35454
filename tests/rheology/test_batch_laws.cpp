// ViscosityBatch under the mu(I) laws (batch.hpp, friction.hpp): Jop et al.'s mu(I) and Barker &
// Gray's regularised mu(I) in the vector loops give the scalar kernel's viscosity to 1e-13 for
// every surface, calibration and instruction set - ||D|| -> 0, p -> 0, p = 0, I near 0 and
// large, theta near +-30 deg, extreme magnitudes, the regularised law's switch at I_1^N, the
// edges of the vector path - and the stress satisfies the yield condition of its cell's mu,
// with mu from the laws' definitions written out here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "batch_helpers.hpp"
#include "granvisc/rheology/rheology.hpp"

using namespace granvisc::rheology;
using granvisc::test::batch_isas;
using granvisc::test::random_cells;
using granvisc::test::worst_difference;
using granvisc::test::worst_residual;
using granvisc::test::worst_vector_difference;

namespace {

using granvisc::test::Law;
const auto laws = granvisc::test::mu_i_laws;

struct SurfaceCase {
    Surface surface;
    MnCalibration calibration;
};
const SurfaceCase surfaces[] = {{Surface::drucker_prager, MnCalibration::isochoric},
                                {Surface::mohr_coulomb, MnCalibration::isochoric},
                                {Surface::matsuoka_nakai, MnCalibration::isochoric},
                                {Surface::matsuoka_nakai, MnCalibration::meridian}};

ViscosityParams params(const SurfaceCase& s, const FrictionParams& f) {
    ViscosityParams p;
    p.surface = s.surface;
    p.mn_calibration = s.calibration;
    p.friction = f;
    return p;
}

std::string label(const SurfaceCase& s, const Law& l, BatchIsa isa) {
    return std::string(short_name(s.surface)) + (s.calibration == MnCalibration::meridian ? " (meridian)" : "") + ", " +
           l.name + ", " + to_string(isa);
}

/// The inertial number and the laws from their definitions (friction.hpp's header):
/// I = 2 ||D|| d / sqrt(p / rho_s); Jop et al.: mu_s + (mu_2 - mu_s) / (I_0 / I + 1);
/// Barker & Gray: (mu_s I_0 + mu_d I + mu_inf I^2) / (I_0 + I) above I_1^N,
/// sqrt(alpha / ln(A_minus / I)) below, A_minus = I_1^N exp(alpha / mu(I_1^N)^2).
double inertial(const FrictionParams& f, double norm, double p) {
    return 2 * norm * f.grain_diameter / std::sqrt(p / f.rho_s);
}
double upper_branch(const FrictionParams& f, double i) {
    return (f.mu_s * f.i_0 + f.mu_d * i + f.mu_inf * i * i) / (f.i_0 + i);
}
double mu_definition(const FrictionParams& f, double i) {
    if (f.law == FrictionLaw::mu_i) return f.mu_s + (f.mu_2 - f.mu_s) / (f.i_0 / i + 1);
    if (i >= f.i_1n) return upper_branch(f, i);
    const double m1 = upper_branch(f, f.i_1n), a_minus = f.i_1n * std::exp(f.alpha_reg / (m1 * m1));
    return std::sqrt(f.alpha_reg / std::log(a_minus / i));
}

}  // namespace

TEST_CASE(
    "batch under mu(I) laws: the vector loop equals the scalar kernel for 10^5 random tensors, every surface, "
    "law and instruction set",
    "[rheology][batch][friction]") {
    std::vector<double> p;
    // I from 1e-7 to 1e3: both branches of the regularised law, mu above 0.8 (MN's loop) at high I
    const std::vector<Sym3> d = random_cells(100000, 7, p);
    for (const Law& l : laws())
        for (const SurfaceCase& s : surfaces) {
            const ViscosityModel model(params(s, l.f));
            for (BatchIsa isa : batch_isas()) {
                const ViscosityBatch batch(model, isa);
                INFO(label(s, l, isa));
                REQUIRE(batch.vectorised());
                double share = 0;
                CHECK(worst_vector_difference(batch, model, d, p, share) < 1e-13);
                CHECK(worst_difference(batch, model, d, p) < 1e-13);
                // the cells the loop leaves to the scalar kernel: MN's mu above 0.8 (I > ~5 for the
                // regularised laws, I > ~1.3 for mu_2 = 0.9), none otherwise
                const bool mn_high = s.surface == Surface::matsuoka_nakai &&
                                     (l.f.law == FrictionLaw::mu_i_regularised || l.f.mu_2 > 0.8);
                INFO("share on the vector path " << share);
                CHECK(share > (mn_high ? 0.75 : 0.999));
            }
        }
}

TEST_CASE("batch under mu(I) laws: the strain-rate floor and the pressure floor act as in the scalar kernel",
          "[rheology][batch][friction]") {
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(5000, 3, p);
    for (const Law& l : laws())
        for (const SurfaceCase& s : surfaces) {
            ViscosityParams prm = params(s, l.f);
            prm.strain_rate_floor = 1.0;  // about half the cells (||D|| from 1e-3 to 1e3) count as at rest
            prm.p_min = 100.0;
            const ViscosityModel model(prm);
            for (BatchIsa isa : batch_isas()) {
                INFO(label(s, l, isa));
                const ViscosityBatch batch(model, isa);
                double share = 0;
                CHECK(worst_vector_difference(batch, model, d, p, share) < 1e-13);
                CHECK(worst_difference(batch, model, d, p) < 1e-13);
            }
        }
}

TEST_CASE(
    "batch under mu(I) laws: equals the scalar kernel at ||D|| -> 0, p -> 0, p = 0, I near 0 and large, at the "
    "edges of the vector path, at extreme magnitudes and for NaN",
    "[rheology][batch][friction][hard]") {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::mt19937_64 g(23);
    const std::vector<Sym3> shapes = granvisc::test::hard_shapes(g);  // +-30 deg, 0, shear, random
    // ||D|| from 1e-140 (DP's range only) to 1e140; the vector path's bounds on p and k ||D||
    // (batch_law_lo, _hi = 1e-50, 1e50; k = 0.05 for d = 0.5 mm, rho_s = 2500) on either side
    const double scales[] = {1e-140, 1e-95, 1e-49, 1e-48, 1e-20, 1e-5, 1, 1e5, 1e20, 1e51, 1e52, 1e95, 1e140};
    const double pressures[] = {0,
                                -1,
                                1e-300,
                                1e-60,
                                1e-50 * (1 - 1e-15),
                                1e-50,
                                1e-50 * (1 + 1e-15),
                                1e-20,
                                1e-3,
                                1,
                                1e3,
                                1e6,
                                1e20,
                                1e50,
                                1e50 * (1 + 1e-15),
                                1e60,
                                1e300,
                                inf,
                                nan};
    std::vector<Sym3> d;
    std::vector<double> p;
    for (const Sym3& sh : shapes)
        for (double sc : scales)
            for (double pr : pressures) {
                d.push_back(sc * sh);
                p.push_back(pr);
            }
    d.push_back(Sym3{});  // at rest: nu_max
    p.push_back(1e3);
    d.push_back(Sym3{nan, 0, 0, 0, 0, 0});  // NaN in: the scalar kernel decides
    p.push_back(1e3);
    for (const Law& l : laws())
        for (const SurfaceCase& s : surfaces) {
            const ViscosityModel model(params(s, l.f));
            for (BatchIsa isa : batch_isas()) {
                const ViscosityBatch batch(model, isa);
                std::vector<double> nu(d.size());
                batch(d.data(), p.data(), nu.data(), d.size());
                INFO(label(s, l, isa));
                double worst = 0;
                std::size_t at = 0;
                for (std::size_t i = 0; i < d.size(); ++i) {
                    const double e = granvisc::test::relative_difference(nu[i], model.kinematic_viscosity(d[i], p[i]));
                    if (!(e <= worst)) {
                        worst = e;
                        at = i;
                    }
                }
                INFO("worst at cell " << at << ": ||D|| " << norm(d[at]) << ", p " << p[at]);
                CHECK(worst <= 1e-13);
                CHECK(nu[d.size() - 2] == model.params().nu_max);
                CHECK(nu[7 * std::size(pressures)] == model.params().nu_min);  // ||D|| 1e-5, p = 0
            }
        }
}

TEST_CASE("batch, regularised mu(I): each branch is its definition, and the law is continuous at I_1^N",
          "[rheology][batch][friction]") {
    // Drucker-Prager without the cap: y = 2 rho nu ||D|| / p is mu itself. I from 1e-20 I_1^N
    // (L = ln(I_1^N / I) = 46, p up to 1e44 Pa) to 1e3 I_1^N, and within 1e-15 ... 1e-3 of I_1^N on
    // either side, every cell on the vector path.
    std::mt19937_64 g(29);
    const Sym3 unit = granvisc::test::random_deviatoric(g);
    const double r = norm(unit);
    for (const Law& l : laws()) {
        if (l.f.law != FrictionLaw::mu_i_regularised) continue;
        const FrictionParams& f = l.f;
        ViscosityParams prm = params(surfaces[0], f);
        prm.nu_min = 0;
        prm.nu_max = 1e300;
        std::vector<double> ratio;  // I / I_1^N
        for (double e = -20; e <= 3; e += 0.25) ratio.push_back(std::pow(10.0, e));
        for (double e : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15}) {
            ratio.push_back(1 - e);
            ratio.push_back(1 + e);
        }
        ratio.push_back(1);
        std::vector<Sym3> d(ratio.size(), unit);
        std::vector<double> p(ratio.size());
        const double k = 2 * f.grain_diameter * std::sqrt(f.rho_s);
        for (std::size_t i = 0; i < ratio.size(); ++i)
            p[i] = std::pow(k * r / (ratio[i] * f.i_1n), 2);  // I = k r / sqrt(p)
        for (BatchIsa isa : batch_isas()) {
            const ViscosityBatch batch(ViscosityModel(prm), isa);
            std::vector<double> nu(d.size());
            batch(d.data(), p.data(), nu.data(), d.size());
            INFO(l.name << ", " << to_string(isa));
            double worst = 0, below = 0, above = 0;
            for (std::size_t i = 0; i < d.size(); ++i) {
                const double y = 2 * prm.rho * nu[i] * r / p[i];
                const double i_num = inertial(f, r, p[i]);
                const double e = std::fabs(y / mu_definition(f, i_num) - 1);
                worst = e > worst ? e : worst;
                (i_num < f.i_1n ? below : above) += 1;
            }
            CHECK(worst < 1e-13);
            CHECK(below > 70);
            CHECK(above > 10);
            std::size_t scalar = 0;  // cells the vector loop leaves to the scalar kernel
            for (std::size_t i = 0; i < d.size(); ++i)
                scalar += detail::needs_scalar(batch.constants(), reinterpret_cast<const double*>(&d[i]), p[i]) ? 1 : 0;
            CHECK(scalar == 0);
            // continuity: within 1e-12 of I_1^N on either side mu differs by less than its slope allows
            const std::size_t lo = ratio.size() - 4, hi = ratio.size() - 3;  // I_1^N (1 -+ 1e-12)
            const double y_lo = 2 * prm.rho * nu[lo] * r / p[lo], y_hi = 2 * prm.rho * nu[hi] * r / p[hi];
            CHECK(std::fabs(y_hi - y_lo) < 1e-11 * y_lo);
        }
    }
}

TEST_CASE("batch under mu(I) laws: the stress satisfies the yield condition of its cell's mu to 1e-12",
          "[rheology][batch][friction][yield]") {
    // The reference is the yield condition (eqs. 23, 26, 29 on Jacobi principal stresses) with mu
    // from its definition; MC and MN take mu limited to mu_limit as the kernel does (stress.hpp).
    // MN's I1 I2 / I3 = k grows as 1 / (1 - mu^2): where the regularised mu reaches mu_limit (I
    // above ~9) its relative residual keeps fewer digits (5e-10, as for phi -> 90 deg, test_batch.cpp).
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(20000, 5, p);
    for (const Law& l : laws()) {
        auto mu_of = [&](double norm_d, double pr) { return mu_definition(l.f, inertial(l.f, norm_d, pr)); };
        std::vector<Sym3> d_lo, d_hi;  // mu below 0.95 and above
        std::vector<double> p_lo, p_hi;
        for (std::size_t i = 0; i < d.size(); ++i) {
            const bool hi = mu_of(norm(d[i]), p[i]) > 0.95;
            (hi ? d_hi : d_lo).push_back(d[i]);
            (hi ? p_hi : p_lo).push_back(p[i]);
        }
        for (const SurfaceCase& s : surfaces) {
            ViscosityParams prm = params(s, l.f);
            prm.nu_min = 0;  // no cap: every cell on the yield surface
            prm.nu_max = 1e300;
            for (BatchIsa isa : batch_isas()) {
                const ViscosityBatch batch(ViscosityModel{prm}, isa);
                REQUIRE(batch.vectorised());
                const double worst = worst_residual(batch, prm, d_lo, p_lo, mu_of);
                const double worst_hi = worst_residual(batch, prm, d_hi, p_hi, mu_of);
                INFO(label(s, l, isa) << ": worst residual " << worst << ", " << worst_hi << " at mu > 0.95 ("
                                      << d_hi.size() << " cells)");
                CHECK(worst < 1e-12);
                CHECK(worst_hi < (s.surface == Surface::matsuoka_nakai ? 5e-10 : 1e-12));
            }
        }
    }
}

TEST_CASE(
    "batch, MN under mu(I): the start is checked over the law's range of mu, and cells above it take the "
    "scalar kernel",
    "[rheology][batch][friction]") {
    const std::vector<Law> ls = laws();
    for (const Law& l : ls)
        for (MnCalibration c : {MnCalibration::isochoric, MnCalibration::meridian}) {
            const ViscosityBatch batch(ViscosityModel(params({Surface::matsuoka_nakai, c}, l.f)));
            INFO(l.name << (c == MnCalibration::meridian ? ", meridian" : ""));
            REQUIRE(batch.vectorised());
            CHECK(batch.mn_steps() >= 1);
            CHECK(batch.mn_steps() <= 3);
            // Jop et al.'s mu < mu_2 everywhere; the regularised mu grows without bound
            const double expected =
                l.f.law == FrictionLaw::mu_i && l.f.mu_2 < detail::batch_mn_mu_max ? l.f.mu_2 : detail::batch_mn_mu_max;
            CHECK(batch.mn_mu_max() == expected);
        }
    // Jop et al.'s coefficients: as many Halley steps as constant friction at phi = 36.5 deg
    CHECK(ViscosityBatch(ViscosityModel(params(surfaces[2], ls[0].f))).mn_steps() == 2);
}

TEST_CASE("batch under mu(I) laws: coefficients outside [1e-20, 1e20] take the scalar kernel", "[rheology][batch]") {
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(1000, 9, p);
    for (const Law& l : laws()) {
        FrictionParams f = l.f;
        f.grain_diameter = 1e-30;  // k = 2 d sqrt(rho_s) = 1e-28
        const ViscosityModel model(params(surfaces[1], f));
        const ViscosityBatch batch(model);
        INFO(l.name);
        CHECK_FALSE(batch.vectorised());
        CHECK(worst_difference(batch, model, d, p) == 0.0);
    }
}

TEST_CASE("batch_half_log_ratio(a, b, c) is within 2 ulp of c + ln(a / b) / 2 over 2^-1000 ... 2^1000",
          "[rheology][batch]") {
    // reference in long double: log1p((a - b) / b) near a = b, log(a / b) elsewhere; every
    // exponent of the domain, near a = b, and around k = +-1 (a / b near 2^-+0.59, where the
    // bit patterns' k and ln z cancel most)
    std::mt19937_64 g(31);
    auto reference = [](double a, double b) {
        const long double q = static_cast<long double>(a) / b;
        return 0.5L * (q > 0.5L && q < 2.0L ? std::log1p((static_cast<long double>(a) - b) / b) : std::log(q));
    };
    const double lo = std::ldexp(1.0, -1000), hi = std::ldexp(1.0, 1000);
    double worst = 0, worst_c = 0;
    long n = 0;
    auto check = [&](double a, double b) {
        if (!(a >= lo && a <= hi && b >= lo && b <= hi)) return;
        ++n;
        const long double ref = reference(a, b);
        if (ref == 0) {
            CHECK(detail::batch_half_log_ratio(a, b, 0.0) == 0.0);
            return;
        }
        const double e = static_cast<double>(std::fabs((detail::batch_half_log_ratio(a, b, 0.0) - ref) / ref));
        worst = e > worst ? e : worst;
        // with an offset (beta of the regularised law): a few ulp of the larger term
        const double c = 12.5;
        const double ec = static_cast<double>(std::fabs(detail::batch_half_log_ratio(a, b, c) - (c + ref)) /
                                              std::max<long double>(c, std::fabs(ref)));
        worst_c = ec > worst_c ? ec : worst_c;
    };
    std::uniform_int_distribution<int> ex(-1000, 999);
    std::uniform_real_distribution<double> m(1, 2), t(-0.6, 0.6);
    for (int i = 0; i < 300000; ++i) {
        const double a = std::ldexp(m(g), ex(g)), b = std::ldexp(m(g), ex(g));
        check(a, b);
        check(a, a * (1 + 1e-10 * static_cast<double>(i % 100)));  // near 1
        check(a, std::nextafter(a, 2 * a));
        check(a, a * std::exp2((i % 2 ? 1 : -1) + t(g)));  // k = +-1
    }
    CHECK(n > 1100000);
    INFO("worst relative error " << worst << ", with c = 12.5 " << worst_c);
    CHECK(worst <= 2 * std::numeric_limits<double>::epsilon());
    CHECK(worst_c <= 2 * std::numeric_limits<double>::epsilon());
}
