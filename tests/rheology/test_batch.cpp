// ViscosityBatch (batch.hpp): the vectorised loop gives the scalar kernel's viscosity for every
// input, on every instruction set this CPU has, and the stress it implies satisfies the yield
// condition of its surface to round-off - near theta = +-30 deg and 0, at rest, at extreme
// magnitudes, with NaN, across block boundaries.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "granvisc/rheology/rheology.hpp"
#include "batch_helpers.hpp"

using namespace granvisc::rheology;

namespace {
constexpr double deg = pi / 180.0;

ViscosityParams params(Surface s, double phi_deg, MnCalibration c = MnCalibration::isochoric) {
    ViscosityParams p;
    p.surface = s;
    p.friction.phi = phi_deg * deg;
    p.mn_calibration = c;
    p.tau_y = 3.0;
    return p;
}

using granvisc::test::random_cells;
using granvisc::test::worst_difference;

std::vector<BatchIsa> isas() { return granvisc::test::batch_isas(); }

struct Case {
    Surface surface;
    double phi_deg;
    MnCalibration calibration;
};
const Case cases[] = {
    {Surface::drucker_prager, 36.5, MnCalibration::isochoric},
    {Surface::drucker_prager, 20, MnCalibration::isochoric},
    {Surface::mohr_coulomb, 36.5, MnCalibration::isochoric},
    {Surface::mohr_coulomb, 20, MnCalibration::isochoric},
    {Surface::mohr_coulomb, 50, MnCalibration::isochoric},
    {Surface::matsuoka_nakai, 36.5, MnCalibration::isochoric},
    {Surface::matsuoka_nakai, 20, MnCalibration::isochoric},
    {Surface::matsuoka_nakai, 50, MnCalibration::meridian},
    {Surface::matsuoka_nakai, 36.5, MnCalibration::meridian},
    {Surface::von_mises, 36.5, MnCalibration::isochoric},
};

std::string label(const Case& c, BatchIsa isa) {
    return std::string(short_name(c.surface)) + " phi " + std::to_string(c.phi_deg) + " " + to_string(isa);
}
}  // namespace

TEST_CASE("batch: equals the scalar kernel for 10^5 random tensors, every surface and instruction set",
          "[rheology][batch]") {
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(100000, 7, p);  // a third within 1e-6 of +-30 deg, a third near 0
    for (const Case& c : cases) {
        const ViscosityParams prm = params(c.surface, c.phi_deg, c.calibration);
        const ViscosityModel model(prm);
        for (BatchIsa isa : isas()) {
            const ViscosityBatch batch(model, isa);
            INFO(label(c, isa));
            CHECK(batch.vectorised());
            CHECK(worst_difference(batch, model, d, p) < 1e-13);
        }
    }
}

TEST_CASE("batch: the stress satisfies its own yield condition to 1e-12, theta = +-30 deg and 0 included",
          "[rheology][batch]") {
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(100000, 11, p);
    for (const Case& c : cases) {
        ViscosityParams prm = params(c.surface, c.phi_deg, c.calibration);
        prm.nu_min = 0;  // no cap: every cell on the yield surface
        prm.nu_max = 1e300;
        const ViscosityModel model(prm);
        const double mu = std::sin(prm.friction.phi);
        for (BatchIsa isa : isas()) {
            const ViscosityBatch batch(model, isa);
            std::vector<double> nu(d.size());
            batch(d.data(), p.data(), nu.data(), d.size());
            double worst = 0;
            for (std::size_t i = 0; i < d.size(); ++i) {
                // von Mises is pressure independent: its residual is taken at p = 0, where
                // the deviator of T is not a difference of two numbers 1e5 times larger
                const double pt = c.surface == Surface::von_mises ? 0.0 : p[i];
                const Sym3 t = aligned_stress(prm.rho * nu[i], d[i], pt);
                const double r = std::fabs(yield_residual(c.surface, t, mu, prm.tau_y, c.calibration));
                if (!(r <= worst)) worst = r;
            }
            INFO(label(c, isa) << ": worst residual " << worst);
            CHECK(worst < 1e-12);
        }
    }
}

TEST_CASE(
    "batch: equals the scalar kernel at the meridians, in plane strain, at rest, at extreme magnitudes and for NaN",
    "[rheology][batch]") {
    const double s3 = 1.0 / std::sqrt(3.0), nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<Sym3> d = {
        Sym3::diagonal(-2 * s3, s3, s3),       // theta = -30 deg exactly
        Sym3::diagonal(2 * s3, -s3, -s3),      // +30 deg
        Sym3::diagonal(1, 0, -1),              // theta = 0, I3 = 0
        Sym3::diagonal(1, 1e-300, -1),         // theta -> 0
        Sym3{0, 0, 0, 0.5, 0, 0},              // simple shear
        Sym3{},                                // at rest: nu_max
        Sym3::diagonal(-1.155, 0.577, 0.577),  // the paper's rounded tensor (trace != 0)
        1e-200 * Sym3::diagonal(-2, 1, 1),     // tiny: scalar path
        1e200 * Sym3::diagonal(-2, 1, 1),      // huge: scalar path
        1e-90 * Sym3{0.3, -0.1, -0.2, 0.1, 0.2, 0.3},
        1e90 * Sym3{0.3, -0.1, -0.2, 0.1, 0.2, 0.3},
        Sym3{nan, 0, 0, 0, 0, 0},       // NaN in: the scalar kernel decides
        Sym3::diagonal(3, 3, 3),        // isotropic: at rest
        Sym3{1, 2, -3, 0.1, 0.2, 0.3},  // with p = 0 below: nu_min
        Sym3{1, 2, -3, 0.1, 0.2, 0.3},  // with p < 0 below: the floor, nu_min
    };
    std::vector<double> p = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, -5};
    const std::size_t n0 = d.size();
    for (std::size_t rep = 0; rep < 40; ++rep)  // the same cells again, across block boundaries
        for (std::size_t i = 0; i < n0; ++i) {
            d.push_back(d[i]);
            p.push_back(p[i]);
        }
    for (const Case& c : cases) {
        const ViscosityModel model(params(c.surface, c.phi_deg, c.calibration));
        for (BatchIsa isa : isas()) {
            const ViscosityBatch batch(model, isa);
            std::vector<double> nu(d.size());
            batch(d.data(), p.data(), nu.data(), d.size());
            INFO(label(c, isa));
            for (std::size_t i = 0; i < d.size(); ++i) {
                const double ref = model.kinematic_viscosity(d[i], p[i]);
                INFO("cell " << i % n0);
                if (std::isnan(ref)) {
                    CHECK(std::isnan(nu[i]));
                } else {
                    CHECK(std::fabs(nu[i] - ref) <= 1e-13 * ref);
                }
            }
            CHECK(nu[5] == model.params().nu_max);
            if (c.surface != Surface::von_mises) {
                CHECK(nu[13] == model.params().nu_min);
                CHECK(nu[14] == model.params().nu_min);
            }
        }
    }
}

TEST_CASE("batch: the strain-rate floor and the pressure floor act as in the scalar kernel", "[rheology][batch]") {
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(5000, 3, p);
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        ViscosityParams prm = params(s, 36.5);
        prm.strain_rate_floor = 1.0;  // about half the cells (||D|| from 1e-3 to 1e3) count as at rest
        prm.p_min = 100.0;
        const ViscosityModel model(prm);
        for (BatchIsa isa : isas()) {
            INFO(short_name(s) << " " << to_string(isa));
            CHECK(worst_difference(ViscosityBatch(model, isa), model, d, p) < 1e-13);
        }
    }
}

TEST_CASE("batch: any length gives the scalar kernel's values", "[rheology][batch]") {
    std::vector<double> p;
    const std::vector<Sym3> all = random_cells(1000, 5, p);
    const ViscosityModel mc(params(Surface::mohr_coulomb, 36.5));
    for (std::size_t n : {0, 1, 3, 15, 16, 17, 255, 256, 257, 1000}) {
        std::vector<Sym3> d(all.begin(), all.begin() + n);
        std::vector<double> pp(p.begin(), p.begin() + n);
        for (BatchIsa isa : isas()) {
            REQUIRE(ViscosityBatch(mc, isa).vectorised());
            CHECK(worst_difference(ViscosityBatch(mc, isa), mc, d, pp) < 1e-13);
        }
    }
    // phi = 36.5 deg: two Halley steps after the start
    CHECK(ViscosityBatch(ViscosityModel(params(Surface::matsuoka_nakai, 36.5))).mn_steps() == 2);
}

using granvisc::test::worst_residual;

TEST_CASE("batch: Matsuoka-Nakai with mu -> 1, which it does not vectorise, puts the stress on the yield surface",
          "[rheology][batch]") {
    // These cells take the scalar kernel; the reference is the yield condition (eq. 29 on Jacobi
    // principal stresses). (The mu(I) laws: test_batch_laws.cpp.)
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(2000, 5, p);
    // Matsuoka-Nakai with mu -> 1 (phi = 89 deg): the Halley steps would not converge in 4
    ViscosityParams steep = params(Surface::matsuoka_nakai, 89.0);
    steep.nu_min = 0;
    steep.nu_max = 1e300;
    const ViscosityBatch batch_steep(ViscosityModel{steep});
    CHECK_FALSE(batch_steep.vectorised());
    const double worst = worst_residual(batch_steep, steep, d, p, [&](double, double) { return std::sin(89.0 * deg); });
    INFO("mn phi 89: worst residual " << worst);
    // I1 I2 / I3 = k with k growing as 1 / (1 - mu^2) when mu -> 1: the relative residual keeps
    // fewer digits, so the bound is looser than the other laws' 1e-12
    CHECK(worst < 5e-10);
}

TEST_CASE("batch: the mean normal component tr(D) RN(1/3) is within one ulp of tr(D) / 3.0", "[rheology][batch]") {
    // The bound behind batch_trace_ratio_max (batch.hpp), over every exponent, subnormals included.
    std::mt19937_64 g(7);
    long n = 0, beyond = 0;
    auto check = [&](double x) {
        if (!std::isfinite(x)) return;
        ++n;
        const double a = x / 3.0, b = x * (1.0 / 3.0);
        beyond += b != a && b != std::nextafter(a, b);
    };
    for (int i = 0; i < 1000000; ++i) {
        const std::uint64_t bits = g();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        check(x);
    }
    for (int ex = -1074; ex <= 1023; ++ex)  // 100 mantissas in every binade
        for (int i = 0; i < 100; ++i) check(std::ldexp(1.0 + std::ldexp(double(g() >> 12), -52), ex));
    for (int i = 0; i < 500000; ++i) check(1.0 + i * 0x1p-52);  // consecutive mantissas of [1, 2)
    CHECK(n > 1500000);
    CHECK(beyond == 0);
}

TEST_CASE("batch: equals the scalar kernel with a trace up to 10^3 times ||dev D|| on every instruction set",
          "[rheology][batch]") {
    // Compressible or rounded input: the batch's tr(D) RN(1/3) is within one ulp of the per-cell
    // kernel's tr(D) / 3.0, and the cells whose trace exceeds 16 ||dev D|| take the scalar path.
    std::vector<double> p;
    std::vector<Sym3> d = random_cells(20000, 13, p);
    std::mt19937_64 g(17);
    std::uniform_real_distribution<double> ratio(-3, 3), sign(-1, 1);
    for (Sym3& e : d) {
        const double t = (sign(g) < 0 ? -1 : 1) * std::pow(10.0, ratio(g)) * norm(e) / 3.0;
        e = e + Sym3::diagonal(t, t, t);  // |tr D| / ||dev D|| from 1e-3 to 1e3
    }
    for (const Case& c : cases) {
        const ViscosityModel model(params(c.surface, c.phi_deg, c.calibration));
        for (BatchIsa isa : isas()) {
            INFO(label(c, isa));
            CHECK(worst_difference(ViscosityBatch(model, isa), model, d, p) < 1e-13);
        }
    }
}

TEST_CASE("batch: a surface without a vector loop takes the scalar kernel for every cell, on every instruction set",
          "[rheology][batch]") {
    // One past the last enumerator stands for a newly added surface that batch.hpp has no loop for.
    const Surface added = static_cast<Surface>(static_cast<int>(Surface::matsuoka_nakai) + 1);
    REQUIRE(!detail::has_vector_loop(added));
    for (Surface s : {Surface::von_mises, Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai})
        CHECK(detail::has_vector_loop(s));
    ViscosityParams prm = params(Surface::drucker_prager, 36.5);
    prm.surface = added;
    const ViscosityModel model(prm);
    std::vector<double> p;
    const std::vector<Sym3> d = random_cells(300, 11, p);  // more than two blocks
    for (BatchIsa isa : isas()) {
        const ViscosityBatch batch(model, isa);
        CHECK(!batch.vectorised());
        std::vector<double> nu(d.size(), -1.0);
        batch(d.data(), p.data(), nu.data(), d.size());
        bool all_equal = true;
        for (std::size_t i = 0; i < d.size(); ++i) {
            const double ref = model.kinematic_viscosity(d[i], p[i]);
            all_equal = all_equal && (nu[i] == ref || (std::isnan(nu[i]) && std::isnan(ref)));
        }
        CHECK(all_equal);
    }
    // The block loop itself, reached with such a surface, writes every cell (NaN) and hands them
    // all to the scalar kernel.
    detail::BatchConstants c;
    c.surface = added;
    std::vector<double> nu(d.size(), -1.0);
    CHECK(detail::batch_baseline(c, reinterpret_cast<const double*>(d.data()), p.data(), nu.data(), 100) ==
          detail::BatchRest::all);
    for (std::size_t i = 0; i < 100; ++i) CHECK(std::isnan(nu[i]));
    CHECK(nu[100] == -1.0);
}
