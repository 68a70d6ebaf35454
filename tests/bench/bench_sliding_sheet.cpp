// bench_sliding_sheet: Coulomb's sliding block in granvisc's axisymmetric solver, for
// examples/accuracy_cost.py: the case of tests/sliding_sheet.hpp (the one
// tests/foam/test_openfoam.cpp runs in OpenFOAM), set sliding at U0 on the no-slip base (the
// r-faces inside the sheet, as tests/axisym/test_verification.cpp does). Prints one JSON
// document: the sand-weighted radial velocity of the middle at t = 0.01, ..., 0.06 s, with the
// exact U0 - a t (a: test::sliding_deceleration, the base's friction of the sheet's weight and of
// the air above it), the steps and the CPU time.
//   bench_sliding_sheet [--cell H] [--max-courant C] [--max-dt S] [--threads N]
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"
#include "granvisc/axisym/solver.hpp"
#include "granvisc/axisym/threads.hpp"

#include "../axisym/helpers.hpp"
#include "../sliding_sheet.hpp"

using namespace granvisc;

namespace {
double parse(const char* flag, const char* s) {
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !(v > 0) || !std::isfinite(v)) {
        std::fprintf(stderr, "bench_sliding_sheet: %s '%s': expected a number > 0\n", flag, s);
        std::exit(2);
    }
    return v;
}
}  // namespace

int main(int argc, char** argv) {
    collapse::CollapseCase c = test::sliding_sheet_case();
    int threads = 1;
    for (int a = 1; a < argc; ++a) {
        const std::string s = argv[a];
        if (a + 1 >= argc) {
            std::fprintf(stderr,
                         "bench_sliding_sheet: '%s': expected one of --cell H, --max-courant C, --max-dt S, "
                         "--threads N, each with its value\n",
                         s.c_str());
            return 2;
        }
        if (s == "--cell") c.numerics.cell = parse("--cell", argv[++a]);
        else if (s == "--max-courant") c.numerics.max_courant = parse("--max-courant", argv[++a]);
        else if (s == "--max-dt") c.numerics.max_dt = parse("--max-dt", argv[++a]);
        else if (s == "--threads") threads = static_cast<int>(parse("--threads", argv[++a]));
        else {
            std::fprintf(stderr, "bench_sliding_sheet: unknown option '%s'\n", s.c_str());
            return 2;
        }
    }
    try {
        collapse::validate(c);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_sliding_sheet: %s\n", e.what());
        return 2;
    }
    const int nt = axisym::set_threads(threads);
    const axisym::Grid g = collapse::case_grid(c);
    axisym::Materials m;  // as run_collapse builds them from the case
    m.sand = c.sand;
    m.rho_air = c.air.rho;
    m.nu_air = c.air.nu;
    axisym::SolverOptions o;
    o.max_courant = c.numerics.max_courant;
    o.max_dt = c.numerics.max_dt;
    o.gravity = c.gravity;
    axisym::Simulation s(g, m, o, collapse::initial_alpha(c, g));
    s.initialise();
    const double u0 = test::sheet_u0, r_a = c.geometry.r_inner, r_b = c.geometry.r_inner + c.geometry.r0,
                 hs = c.geometry.h0;
    std::vector<double> u = s.u();
    for (int j = 0; j < g.nz; ++j)
        for (int i = 1; i < g.nr; ++i)
            if (g.z_centre(j) < hs && g.r_centre(i - 1) > r_a && g.r_centre(i) < r_b) u[g.u(i, j)] = u0;
    s.set_state(s.alpha(), u, s.w(), s.p(), 0.0, 0);
    const double decel = axisym::test::sliding_deceleration(std::sin(c.sand.friction.phi), c.gravity, c.sand.rho, hs,
                                                            c.air.rho, c.geometry.domain_z - hs,
                                                            0.5 * (test::sheet_middle_lo + test::sheet_middle_hi));
    std::printf(
        "{\"cell\": %.17g, \"cells\": [%d, %d], \"max_courant\": %.17g, \"max_dt\": %.17g, \"threads\": %d, "
        "\"u0\": %.17g, \"deceleration\": %.17g, \"samples\": [",
        c.numerics.cell, g.nr, g.nz, o.max_courant, o.max_dt, nt, u0, decel);
    double dt = 0;
    for (int k = 1; k <= 6; ++k) {
        const double t_out = 0.01 * k;
        while (s.time() < t_out - 1e-12) {
            dt = std::min(s.stable_dt(dt), t_out - s.time());
            if (!s.step(dt).finite) {
                std::fprintf(stderr, "bench_sliding_sheet: non-finite state at t = %g s\n", s.time());
                return 1;
            }
        }
        double sa = 0;  // sand-weighted radial velocity of the middle
        const double um = axisym::test::sand_radial_velocity(g, s, test::sheet_middle_lo, test::sheet_middle_hi, sa);
        if (!(sa > 0)) {
            std::fprintf(stderr, "bench_sliding_sheet: no sand left in r in [0.85, 0.90] m at t = %g s\n", s.time());
            return 1;
        }
        std::printf("%s{\"t\": %.17g, \"u\": %.17g, \"exact\": %.17g}", k > 1 ? ", " : "", s.time(), um,
                    std::max(0.0, u0 - decel * s.time()));
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double cpu = double(ru.ru_utime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec) + double(ru.ru_stime.tv_sec) +
                       1e-6 * double(ru.ru_stime.tv_usec);
    std::printf("], \"steps\": %ld, \"cpu_s\": %.6g}\n", s.steps(), cpu);
    return 0;
}
