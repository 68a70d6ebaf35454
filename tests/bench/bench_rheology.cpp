// Benchmark (not a test): viscosity evaluations per second for each yield surface and friction
// law over 10^6 random strain-rate tensors on one core, against a memory-bound loop that reads the
// same 6 doubles (plus p) and writes 1 per cell (and its vectorised twin), through both entry
// points: ViscosityModel::kinematic_viscosity per cell, and ViscosityBatch (batch.hpp) on each
// instruction set the CPU has. Best of several repetitions; prints JSON with --json.
//
//   build/tests/bench/bench_rheology [--cells N] [--reps R] [--only TEXT] [--cpu-time] [--json]
//
// --only runs the rows whose name contains TEXT (the memory loops always run). Each evaluation
// runs inside evaluate(), never inlined, so that valgrind --tool=callgrind
// --toggle-collect='evaluate*' counts the instructions of the kernel alone (tests/bench/README.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <time.h>
#include <vector>

#include "granvisc/rheology/batch.hpp"
#include "granvisc/rheology/viscosity.hpp"
#include "granvisc/rheology/well_posedness.hpp"

using namespace granvisc::rheology;

namespace {

struct Cells {
    std::vector<double> d;  // 6 per cell, xx yy zz xy xz yz
    std::vector<double> p;
    std::vector<double> nu;
};

Cells make_cells(std::size_t n) {
    Cells c;
    c.d.resize(6 * n);
    c.p.resize(n);
    c.nu.resize(n);
    std::mt19937_64 g(42);
    std::uniform_real_distribution<double> u(-1, 1), lp(0, 4);
    for (std::size_t i = 0; i < n; ++i) {
        const double a = u(g), b = u(g);
        double* d = &c.d[6 * i];
        d[0] = a;
        d[1] = b;
        d[2] = -a - b;
        d[3] = 0.3 * u(g);
        d[4] = 0.3 * u(g);
        d[5] = 0.3 * u(g);
        c.p[i] = std::pow(10.0, lp(g));
    }
    return c;
}

/// One evaluation of a kernel over the cells, out of line (callgrind's --toggle-collect).
__attribute__((noinline)) double evaluate(const std::function<double()>& f) { return f(); }

/// Wall-clock seconds, or with --cpu-time the thread's CPU seconds (not counting the time the
/// scheduler gives other processes: steadier on a loaded machine).
bool cpu_time = false;
double now() {
    if (!cpu_time) return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double best_seconds(int reps, const std::function<double()>& f, double& sink) {
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        const double t0 = now();
        sink += evaluate(f);
        best = std::min(best, now() - t0);
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t n = 1000000;
    int reps = 7;
    bool json = false;
    std::string only;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--cells") && i + 1 < argc) n = std::stoul(argv[++i]);
        else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::stoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
        else if (!std::strcmp(argv[i], "--json")) json = true;
        else if (!std::strcmp(argv[i], "--cpu-time")) cpu_time = true;
    }
    Cells c = make_cells(n);
    double sink = 0;

    auto wanted = [&](const std::string& name) { return name.find(only) != std::string::npos; };
    const std::string mem_name = "memory-bound loop (read 6+1, write 1)", stream_name = "memory-bound loop, vectorised";
    // The memory-bound reference: read 6 doubles and p, write one double per cell.
    const double t_mem = !wanted(mem_name) ? -1.0
                                           : best_seconds(
                                                 reps,
                                                 [&] {
                                                     for (std::size_t i = 0; i < n; ++i) {
                                                         const double* d = &c.d[6 * i];
                                                         c.nu[i] = d[0] + d[1] + d[2] + d[3] + d[4] + d[5] + c.p[i];
                                                     }
                                                     return c.nu[n / 2];
                                                 },
                                                 sink);
    // The same traffic without the scalar chain of additions: 8 cells (48 doubles) at a time
    // into 8 independent sums, which the compiler vectorises - the floor of any kernel.
    const double t_stream = !wanted(stream_name) ? -1.0
                                                 : best_seconds(
                                                       reps,
                                                       [&] {
                                                           const double* d = c.d.data();
                                                           std::size_t i = 0;
                                                           for (; i + 8 <= n; i += 8) {
                                                               double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
                                                               for (int m = 0; m < 6; ++m)
                                                                   for (int l = 0; l < 8; ++l)
                                                                       acc[l] += d[6 * i + 8 * m + l];
                                                               for (int l = 0; l < 8; ++l)
                                                                   c.nu[i + l] = acc[l] + c.p[i + l];
                                                           }
                                                           for (; i < n; ++i) c.nu[i] = d[6 * i] + c.p[i];
                                                           return c.nu[n / 2];
                                                       },
                                                       sink);

    // Rows: a name, the seconds, the DP row of the same entry point and the row of the same
    // surface with constant friction, which it is compared with.
    struct Row {
        std::string name;
        double seconds;
        std::size_t dp, constant;
    };
    std::vector<Row> rows = {{mem_name, t_mem, 0, 0}, {stream_name, t_stream, 0, 0}};
    // The kernels: each surface with sin(phi), with Jop et al.'s mu(I) and with Barker & Gray's
    // regularised mu(I) (the default coefficients, I_1^N from well_posed_i1n), the inertial
    // number per cell (d = 0.5 mm, rho_s = 2500 kg/m^3: I from 3e-4 to 4e-2 here).
    struct Kernel {
        std::string name;
        ViscosityParams prm;
    };
    std::vector<Kernel> kernels;
    FrictionParams regularised;
    regularised.law = FrictionLaw::mu_i_regularised;
    regularised.i_1n = well_posed_i1n(regularised);
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        ViscosityParams prm;
        prm.surface = s;
        kernels.push_back({long_name(s), prm});
        prm.friction.law = FrictionLaw::mu_i;
        kernels.push_back({std::string(long_name(s)) + " with mu(I)", prm});
        prm.friction = regularised;
        kernels.push_back({std::string(long_name(s)) + " with regularised mu(I)", prm});
    }
    // Every cell within 1e-3 deg of theta = +-30 deg: the worst case of MC (the discriminant).
    Cells tri = make_cells(n);
    for (std::size_t i = 0; i < n; ++i) {
        double* d = &tri.d[6 * i];
        const double a = d[0], s = (i % 2 ? 1.0 : -1.0) * (1.0 + 1e-5 * d[1]);
        d[0] = 2 * a * s;
        d[1] = -a * s * (1 + 1e-5 * d[3]);
        d[2] = -d[0] - d[1];
        d[3] = d[4] = d[5] = 0.0;
    }
    using RunKernel = std::function<double(const ViscosityParams&, Cells&)>;
    auto add_rows = [&](const std::string& entry, const RunKernel& run_kernel) {
        const std::size_t first = rows.size();
        std::size_t constant = first;
        for (const Kernel& k : kernels) {
            const std::string name = k.name + ", " + entry;
            if (k.prm.friction.law == FrictionLaw::constant) constant = rows.size();
            if (!wanted(name)) {
                rows.push_back({name, -1.0, first, constant});  // not run
                continue;
            }
            const double t = best_seconds(
                reps, [&] { return run_kernel(k.prm, c); }, sink);
            rows.push_back({name, t, first, constant});
        }
        ViscosityParams mc;
        mc.surface = Surface::mohr_coulomb;
        const std::string name = "Mohr-Coulomb at theta = +-30 deg, " + entry;
        const double t = name.find(only) == std::string::npos ? -1.0
                                                              : best_seconds(
                                                                    reps, [&] { return run_kernel(mc, tri); }, sink);
        rows.push_back({name, t, first, first + 3});
    };
    // The per-cell entry point every solver calls: ViscosityModel::kinematic_viscosity.
    add_rows("per cell", [&](const ViscosityParams& prm, Cells& cc) {
        const ViscosityModel model(prm);
        for (std::size_t i = 0; i < n; ++i) {
            const double* d = &cc.d[6 * i];
            cc.nu[i] = model.kinematic_viscosity(Sym3{d[0], d[1], d[2], d[3], d[4], d[5]}, cc.p[i]);
        }
        return cc.nu[n / 2];
    });
    // The same models through ViscosityBatch (batch.hpp), on each instruction set this CPU has.
    for (BatchIsa isa : {BatchIsa::baseline, BatchIsa::avx2, BatchIsa::avx512}) {
        if (ViscosityBatch(ViscosityModel(ViscosityParams{}), isa).isa() != isa) continue;  // not on this CPU
        add_rows(std::string("batch ") + to_string(isa), [&, isa](const ViscosityParams& prm, Cells& cc) {
            const ViscosityBatch batch(ViscosityModel(prm), isa);
            batch(reinterpret_cast<const Sym3*>(cc.d.data()), cc.p.data(), cc.nu.data(), n);
            return cc.nu[n / 2];
        });
    }
    double below = 0;  // the share of cells on the regularised law's low branch
    for (std::size_t i = 0; i < n; ++i) {
        const double* d = &c.d[6 * i];
        const double i_num =
            inertial_number(norm(deviator(Sym3{d[0], d[1], d[2], d[3], d[4], d[5]})), c.p[i], regularised);
        below += i_num < regularised.i_1n ? 1.0 : 0.0;
    }
    const double cells = static_cast<double>(n);
    auto ratio = [&](const Row& r, std::size_t ref) {
        return r.seconds > 0 && rows[ref].seconds > 0 ? r.seconds / rows[ref].seconds : 0.0;
    };
    if (json) {
        std::printf("{\"cells\": %zu, \"reps\": %d, \"i_1n\": %.6g, \"share_below_i_1n\": %.4g, \"results\": [", n,
                    reps, regularised.i_1n, below / cells);
        bool first = true;
        for (const Row& r : rows) {
            if (!(r.seconds > 0)) continue;
            std::printf(
                "%s{\"name\": \"%s\", \"seconds\": %.6g, \"evals_per_s\": %.6g, \"ns_per_eval\": %.4g, "
                "\"relative_to_dp\": %.4g, \"relative_to_constant_friction\": %.4g, \"relative_to_memory_bound\": "
                "%.4g}",
                first ? "" : ", ", r.name.c_str(), r.seconds, cells / r.seconds, 1e9 * r.seconds / cells,
                ratio(r, r.dp), ratio(r, r.constant), r.seconds / t_mem);
            first = false;
        }
        std::printf("], \"checksum\": %.17g}\n", sink);
    } else {
        std::printf(
            "%zu cells, best of %d, one core; vs DP, vs constant: against DP, and against the same surface with\n"
            "constant friction, through the same entry point; regularised mu(I): I_1^N = %.4g, %.0f%% of the "
            "cells below it\n",
            n, reps, regularised.i_1n, 100.0 * below / cells);
        std::printf("%-62s %12s %10s %8s %8s %8s\n", "kernel", "evals/s", "ns/eval", "vs DP", "vs const", "vs mem");
        for (const Row& r : rows) {
            if (!(r.seconds > 0)) continue;
            std::printf("%-62s %12.4g %10.3f %8.2f %8.2f %8.2f\n", r.name.c_str(), cells / r.seconds,
                        1e9 * r.seconds / cells, ratio(r, r.dp), ratio(r, r.constant), ratio(r, 0));
        }
        std::printf("(checksum %.6g)\n", sink);
    }
    return 0;
}
