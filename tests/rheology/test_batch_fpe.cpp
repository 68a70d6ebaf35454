// ViscosityBatch (batch.hpp) raises no floating-point exception: with FE_INVALID, FE_DIVBYZERO
// and FE_OVERFLOW trapped, as OpenFOAM's FOAM_SIGFPE traps them, the batch evaluates hard cells -
// ||D|| = 0, an isotropic D (||dev D|| = 0), p = 0 and below, subnormal p, tiny and huge
// magnitudes, theta = +-30 deg exactly and within 1e-5 deg - for every surface, friction law
// and instruction set, through the entry point (blocks of 128 cells and single cells). The
// vector loop computes both sides of every select in every lane, and GCC may evaluate an
// operation on each side before it selects: a lane whose unused side takes the root of a
// negative number, divides by zero or overflows stops the test with SIGFPE (Catch2 names it).
// The domain: finite D, p <= 1e150 Pa, and p <= 1e280 ||D|| where ||D|| > 0 (eta itself finite);
// there the per-cell kernel raises none either, which the test checks first.
#include <catch2/catch.hpp>

#include <cfenv>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "batch_helpers.hpp"
#include "granvisc/rheology/rheology.hpp"

#if defined(__GLIBC__)
#include <fenv.h>  // feenableexcept, fedisableexcept (GNU)
#define GRANVISC_TEST_TRAPS 1
#else
#define GRANVISC_TEST_TRAPS 0
#endif

using namespace granvisc::rheology;
using granvisc::test::batch_isas;

namespace {

constexpr int trapped = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

/// The traps on for the guard's lifetime (glibc), the flags cleared before and after.
class Traps {
public:
    Traps() {
        std::feclearexcept(FE_ALL_EXCEPT);
#if GRANVISC_TEST_TRAPS
        feenableexcept(trapped);
#endif
    }
    ~Traps() {
#if GRANVISC_TEST_TRAPS
        fedisableexcept(trapped);
#endif
        std::feclearexcept(FE_ALL_EXCEPT);
    }
    Traps(const Traps&) = delete;
    Traps& operator=(const Traps&) = delete;
};

/// Which of the trapped exceptions f raised (flags only, no trap), as text.
template <class F>
std::string raised(F&& f) {
    std::feclearexcept(FE_ALL_EXCEPT);
    f();
    const int e = std::fetestexcept(trapped);
    std::feclearexcept(FE_ALL_EXCEPT);
    std::string s;
    if (e & FE_INVALID) s += "invalid ";
    if (e & FE_DIVBYZERO) s += "division by zero ";
    if (e & FE_OVERFLOW) s += "overflow ";
    return s;
}

struct Cells {
    std::vector<Sym3> d;
    std::vector<double> p;
};

/// Shapes x scales x pressures within the domain (the file's header).
Cells hard_cells() {
    std::mt19937_64 g(41);
    std::vector<Sym3> shapes = granvisc::test::hard_shapes(g);  // +-30 deg, 0, shear, random
    shapes.push_back(Sym3{0.3, 0.1, 0.2, 0.01, 0, 0});          // |tr D| above 16 ||dev D||
    shapes.push_back(Sym3::diagonal(1, 1, 1));                  // isotropic: ||dev D|| = 0, tr D = 3
    shapes.push_back(Sym3{});                                   // at rest
    // the vector path's bounds on ||D||^2 (1e+-200, 1e+-290) and on k ||D|| (k = 0.05 here:
    // 1e-50 ... 1e50) on either side; 1e-300: ||D||^2 underflows to 0
    const double scales[] = {1e-300, 1e-200, 1e-140, 1e-100, 1e-60, 1e-49, 1e-48, 1e-20, 1e-5,
                             1e-3,   1,      1e3,    1e5,    1e20,  1e51,  1e52,  1e100, 1e140};
    const double pressures[] = {0,    -0.0, -1,  -1e5, 1e-320, 1e-300, 1e-60, 1e-50, 1e-20,
                                1e-3, 1,    1e3, 1e6,  1e20,   1e50,   1e60,  1e100, 1e150};
    Cells c;
    for (const Sym3& sh : shapes)
        for (double sc : scales)
            for (double pr : pressures) {
                const double r = sc * norm(deviator(sh));  // ||dev D||, eq. 8
                if (r > 0 && pr > 1e280 * r) continue;     // eta above the largest double
                c.d.push_back(sc * sh);
                c.p.push_back(pr);
            }
    return c;
}

using granvisc::test::Law;

/// Constant friction and the mu(I) coefficient sets of batch_helpers.hpp.
std::vector<Law> laws() {
    std::vector<Law> out{{"constant", FrictionParams{}}};
    for (const Law& l : granvisc::test::mu_i_laws()) out.push_back(l);
    return out;
}

struct SurfaceCase {
    Surface surface;
    MnCalibration calibration;
};
const SurfaceCase surfaces[] = {{Surface::von_mises, MnCalibration::isochoric},
                                {Surface::drucker_prager, MnCalibration::isochoric},
                                {Surface::mohr_coulomb, MnCalibration::isochoric},
                                {Surface::matsuoka_nakai, MnCalibration::isochoric},
                                {Surface::matsuoka_nakai, MnCalibration::meridian}};

/// The models of one surface and law: the defaults, and with a strain-rate floor and a pressure
/// floor.
std::vector<ViscosityParams> models(const SurfaceCase& s, const Law& l) {
    ViscosityParams a;
    a.surface = s.surface;
    a.mn_calibration = s.calibration;
    a.friction = l.f;
    ViscosityParams b = a;
    b.strain_rate_floor = 1e-3;
    b.p_min = 10.0;
    return {a, b};
}

std::string label(const ViscosityParams& prm, const Law& l, BatchIsa isa) {
    return std::string(short_name(prm.surface)) + (prm.mn_calibration == MnCalibration::meridian ? " meridian" : "") +
           ", " + l.name + (prm.p_min > 0 ? ", floors" : "") + ", " + to_string(isa);
}

}  // namespace

TEST_CASE(
    "batch with FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW trapped: no exception at ||D|| = 0, p = 0, "
    "theta = +-30 deg and extreme magnitudes, every surface, law and instruction set",
    "[rheology][batch][fpe]") {
    const Cells c = hard_cells();
    const std::size_t n = c.d.size();
    REQUIRE(n > 2000);
    std::vector<double> nu(n), ref(n);
    for (const Law& l : laws())
        for (const SurfaceCase& s : surfaces)
            for (const ViscosityParams& prm : models(s, l)) {
                const ViscosityModel model(prm);
                // the domain: the per-cell kernel raises nothing there
                std::size_t scalar_bad = 0;
                for (std::size_t i = 0; i < n; ++i)
                    if (!raised([&] { ref[i] = model.kinematic_viscosity(c.d[i], c.p[i]); }).empty()) ++scalar_bad;
                INFO(short_name(prm.surface) << ", " << l.name);
                CHECK(scalar_bad == 0);
                for (BatchIsa isa : batch_isas()) {
                    const ViscosityBatch batch(model, isa);
                    INFO(label(prm, l, isa));
                    // flags first, cell by cell (each alone, and filling a block), to name a cell
                    std::string first;
                    std::size_t bad = 0;
                    const std::vector<double> one_p(1);
                    for (std::size_t i = 0; i < n; ++i) {
                        const std::vector<Sym3> dd(detail::batch_block, c.d[i]);
                        const std::vector<double> pp(detail::batch_block, c.p[i]);
                        std::vector<double> out(detail::batch_block);
                        const std::string e = raised([&] {
                            batch(&c.d[i], &c.p[i], out.data(), 1);
                            batch(dd.data(), pp.data(), out.data(), dd.size());
                        });
                        if (e.empty()) continue;
                        if (bad++ == 0) {
                            char where[160];
                            std::snprintf(where, sizeof where, "at D = (%.3g, %.3g, %.3g, %.3g, ...), p %.3g",
                                          c.d[i].xx, c.d[i].yy, c.d[i].zz, c.d[i].xy, c.p[i]);
                            first = e + where;
                        }
                    }
                    INFO(bad << " cells raise; the first: " << first);
                    CHECK(bad == 0);
                    // then trapped, the cells mixed in blocks, as OpenFOAM calls it
                    {
                        const Traps traps;
                        batch(c.d.data(), c.p.data(), nu.data(), n);
                    }
                    double worst = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                        const double e = granvisc::test::relative_difference(nu[i], ref[i]);
                        worst = e > worst ? e : worst;
                    }
                    CHECK(worst <= 1e-13);  // and the values are the per-cell kernel's
                }
            }
}

TEST_CASE("batch with FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW trapped: 10^4 random cells, every law",
          "[rheology][batch][fpe]") {
    std::vector<double> p;
    std::vector<Sym3> d = granvisc::test::random_cells(10000, 43, p);
    for (std::size_t i = 0; i < d.size(); i += 7) p[i] = i % 2 ? 0.0 : -p[i];  // no pressure, and below
    for (std::size_t i = 3; i < d.size(); i += 11) d[i] = Sym3{};              // at rest
    std::vector<double> nu(d.size());
    for (const Law& l : laws())
        for (const SurfaceCase& s : surfaces) {
            const ViscosityParams prm = models(s, l).front();
            for (BatchIsa isa : batch_isas()) {
                INFO(label(prm, l, isa));
                const ViscosityBatch batch(ViscosityModel(prm), isa);
                CHECK(raised([&] { batch(d.data(), p.data(), nu.data(), d.size()); }).empty());
                const Traps traps;
                batch(d.data(), p.data(), nu.data(), d.size());
            }
        }
}
