// bench_collapse: the low cylinder (paper section 4, h0 = 0.1 m, r0 = 0.2 m, 0.5 x 0.2 m) to
// t = 0.5 s with granvisc's axisymmetric solver: wall time, steps, linear-solver iterations,
// CPU time (user + system, all threads), stage times, peak memory, runout and the contours where the
// deposit falls below 5, 10 and 20 mm, for a list of cell sizes (the mesh-refinement study) and
// thread counts. Not part of ctest (numbers go in tests/bench/README.md with the machine).
//   bench_collapse [cell ...] [--threads N] [--model dp|mc|mn] [--t-end T] [--diagnostics]
//                  [--momentum-transport advective|conservative] [--wall-viscosity cell-mean|wall]
//                  [--momentum-tol TOL] [--pressure-tol TOL] [--sweeps N] [--coarse-scale S] [--w-levels N]
//                  [--p-sweeps N] [--p-coarse-scale S] [--setup-interval N] [--p-setup-interval N]
//                  [--setup-growth G]
//                  [--dt-growth G] [--max-dt S] [--courant C] [--scheme bdf2|euler] [--corrections N]
//                  [--trace FILE] [--write-every T]
// --sweeps, --coarse-scale, --w-levels and --setup-interval set the momentum solver's multigrid,
// --p-sweeps, --p-coarse-scale and --p-setup-interval the pressure solver's, --setup-growth both's; these and the
// tolerances are the linear solvers' options (linear_solver.hpp); the last three the time step (the largest ratio of
// two successive steps, solver.hpp; the case's max_dt and max_courant), to measure what they cost; --scheme and
// --corrections the time scheme and the viscosity's Picard corrections per step. --trace writes each step's t, dt
// and iterations to FILE; --write-every prints the contours every T seconds. Reference
// (axisym-notes.md): serial OpenFOAM interFoam, plain DP, 1.67 mm: 278 steps, 104 s, 0.2 GB, runout 0.335 m.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"
#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/threads.hpp"

using namespace granvisc;

int main(int argc, char** argv) {
    std::vector<double> cells;
    int threads = 0;
    double t_end = 0.5;
    std::string trace;
    double write_every = 0;
    bool diagnostics = false;
    axisym::MomentumTransportForm form = axisym::SolverOptions{}.momentum_transport;
    axisym::WallViscosity wall = axisym::SolverOptions{}.wall_viscosity;
    rheology::Surface surface = rheology::Surface::drucker_prager;
    axisym::SolverOptions solver;    // the linear solvers' knobs, for measuring what they cost
    double max_dt = 0, courant = 0;  // the case's time-step knobs (0: the preset's)
    for (int a = 1; a < argc; ++a) {
        const std::string s = argv[a];
        if (s == "--threads" && a + 1 < argc) threads = std::atoi(argv[++a]);
        else if (s == "--t-end" && a + 1 < argc) t_end = std::atof(argv[++a]);
        else if (s == "--diagnostics") diagnostics = true;
        else if (s == "--momentum-tol" && a + 1 < argc) solver.momentum_solver.rel_tol = std::atof(argv[++a]);
        else if (s == "--pressure-tol" && a + 1 < argc) solver.pressure_solver.rel_tol = std::atof(argv[++a]);
        else if (s == "--sweeps" && a + 1 < argc) solver.momentum_solver.smoothing_sweeps = std::atoi(argv[++a]);
        else if (s == "--coarse-scale" && a + 1 < argc) solver.momentum_solver.coarse_scale = std::atof(argv[++a]);
        else if (s == "--w-levels" && a + 1 < argc) solver.momentum_solver.w_levels = std::atoi(argv[++a]);
        else if (s == "--setup-interval" && a + 1 < argc) solver.momentum_solver.setup_interval = std::atoi(argv[++a]);
        else if (s == "--p-setup-interval" && a + 1 < argc)
            solver.pressure_solver.setup_interval = std::atoi(argv[++a]);
        else if (s == "--setup-growth" && a + 1 < argc)
            solver.momentum_solver.setup_growth = solver.pressure_solver.setup_growth = std::atof(argv[++a]);
        else if (s == "--p-sweeps" && a + 1 < argc) solver.pressure_solver.smoothing_sweeps = std::atoi(argv[++a]);
        else if (s == "--p-coarse-scale" && a + 1 < argc) solver.pressure_solver.coarse_scale = std::atof(argv[++a]);
        else if (s == "--dt-growth" && a + 1 < argc) solver.dt_growth = std::atof(argv[++a]);
        else if (s == "--trace" && a + 1 < argc) trace = argv[++a];
        else if (s == "--scheme" && a + 1 < argc)
            solver.time_scheme = rheology::from_name<axisym::TimeScheme>(argv[++a]);
        else if (s == "--corrections" && a + 1 < argc) solver.viscosity_corrections = std::atoi(argv[++a]);
        else if (s == "--write-every" && a + 1 < argc) write_every = std::atof(argv[++a]);
        else if (s == "--max-dt" && a + 1 < argc) max_dt = std::atof(argv[++a]);
        else if (s == "--courant" && a + 1 < argc) courant = std::atof(argv[++a]);
        else if (s == "--momentum-transport" && a + 1 < argc)
            form = rheology::from_name<axisym::MomentumTransportForm>(argv[++a]);
        else if (s == "--wall-viscosity" && a + 1 < argc) wall = rheology::from_name<axisym::WallViscosity>(argv[++a]);
        else if (s == "--model" && a + 1 < argc) {
            const std::string m = argv[++a];
            surface = m == "mc"   ? rheology::Surface::mohr_coulomb
                      : m == "mn" ? rheology::Surface::matsuoka_nakai
                                  : rheology::Surface::drucker_prager;
        } else {
            char* end = nullptr;
            const double cell = std::strtod(s.c_str(), &end);
            if (end == s.c_str() || *end != '\0' || !(cell > 0)) {
                std::fprintf(
                    stderr,
                    "bench_collapse: '%s': expected a cell size in m (> 0) or one of --threads N, --model dp|mc|mn, "
                    "--t-end T, --diagnostics, --momentum-transport F, --wall-viscosity W, --momentum-tol TOL, "
                    "--pressure-tol TOL, --sweeps N, --coarse-scale S, --w-levels N, --dt-growth G, --max-dt S, "
                    "--courant "
                    "C\n",
                    s.c_str());
                return 2;
            }
            cells.push_back(cell);
        }
    }
    if (cells.empty()) cells.push_back(1.0 / 600.0);
    const int nt = axisym::set_threads(threads);
    std::printf(
        "# low cylinder, %s, t_end %.3g s, %d thread(s), diagnostics %s, %s momentum transport, %s wall viscosity\n",
        rheology::short_name(surface), t_end, nt, diagnostics ? "all" : "none", rheology::name_of(form),
        rheology::name_of(wall));
    std::printf("%-9s %-9s %-6s %-8s %-8s %-10s %-10s %-8s %-7s %-7s %-30s %-8s %s\n", "cell_mm", "cells", "steps",
                "wall_s", "cpu_s", "runout_m", "h_inf_m", "vol_err", "mom_it", "p_it", "stages vof/prop/mom/proj [s]",
                "maxrss_MB", "contours 5/10/20 mm [m]");
    double cpu_before = 0;
    for (double cell : cells) {
        collapse::CollapseCase c = collapse::preset("cylinder-low");
        c.numerics.cell = cell;
        c.numerics.t_end = t_end;
        if (max_dt > 0) c.numerics.max_dt = max_dt;
        if (write_every > 0) {
            c.numerics.write_times.clear();
            for (double t = write_every; t < t_end - 1e-9; t += write_every) c.numerics.write_times.push_back(t);
        }
        if (courant > 0) c.numerics.max_courant = courant;
        collapse::RunSettings s;
        s.solver = solver;
        if (!diagnostics) s.diagnostics = axisym::DiagnosticSet::from_names({"none"});
        s.solver.momentum_transport = form;
        s.solver.wall_viscosity = wall;
        collapse::RunCallbacks cb;
        FILE* tf = trace.empty() ? nullptr : std::fopen(trace.c_str(), "w");
        if (tf)
            cb.progress = [&](const collapse::Progress& p) { std::fprintf(tf, "%ld %.6e %.6e\n", p.step, p.t, p.dt); };
        const collapse::RunResult r = collapse::run_collapse(c, surface, s, cb);
        if (tf) std::fclose(tf);
        rusage ru{};
        getrusage(RUSAGE_SELF, &ru);
        const auto& st = r.stage_times;
        const axisym::Grid g = collapse::case_grid(c);
        // where the final deposit falls below a fraction of h0 (the body; README "Outputs")
        auto contour = [&](double f) { return axisym::runout_radius(g, r.h_final, f * c.geometry.h0, r.r_start); };
        const double cpu = double(ru.ru_utime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec) +
                           double(ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_stime.tv_usec);
        std::printf(
            "%-9.4g %-9d %-6ld %-8.2f %-8.2f %-10.4f %-10.4f %-8.1e %-7.1f %-7.1f %5.2f/%5.2f/%6.2f/%6.2f         "
            "%-8.0f %.5f/%.5f/%.5f %s\n",
            cell * 1e3, c.numerics.cells_r(c.geometry) * c.numerics.cells_z(c.geometry), r.steps, r.wall_s,
            cpu - cpu_before, r.runout, r.final_height, r.volume_error, double(r.momentum_iterations) / double(r.steps),
            double(r.pressure_iterations) / double(r.steps), st.interface, st.properties, st.momentum, st.projection,
            static_cast<double>(ru.ru_maxrss) / 1024.0, contour(0.05), contour(0.1), contour(0.2),
            collapse::status_text(r).c_str());
        for (const auto& sn : r.snapshots)
            std::printf("#   t=%.3f contours %.5f/%.5f/%.5f front %.5f\n", sn.t,
                        axisym::runout_radius(g, sn.h, 0.05 * c.geometry.h0, r.r_start),
                        axisym::runout_radius(g, sn.h, 0.1 * c.geometry.h0, r.r_start),
                        axisym::runout_radius(g, sn.h, 0.2 * c.geometry.h0, r.r_start), sn.runout);
        std::fflush(stdout);
        cpu_before = cpu;
    }
}
