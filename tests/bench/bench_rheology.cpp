// Benchmark (not a test): viscosity evaluations per second for each yield surface over 10^6
// random strain-rate tensors on one core, against a memory-bound loop that reads the same 6
// doubles (plus p) and writes 1 per cell (and its vectorised twin), through both entry points:
// ViscosityModel::kinematic_viscosity per cell, and ViscosityBatch (batch.hpp) on each
// instruction set the CPU has. Best of several repetitions; prints JSON with --json.
//
//   build/tests/bench/bench_rheology [--cells N] [--reps R] [--json]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "granvisc/rheology/batch.hpp"
#include "granvisc/rheology/viscosity.hpp"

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

template <class F>
double best_seconds(int reps, F&& f) {
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        const auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t n = 1000000;
    int reps = 7;
    bool json = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--cells") && i + 1 < argc) n = std::stoul(argv[++i]);
        else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::stoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--json")) json = true;
    }
    Cells c = make_cells(n);
    double sink = 0;

    // The memory-bound reference: read 6 doubles and p, write one double per cell.
    const double t_mem = best_seconds(reps, [&] {
        for (std::size_t i = 0; i < n; ++i) {
            const double* d = &c.d[6 * i];
            c.nu[i] = d[0] + d[1] + d[2] + d[3] + d[4] + d[5] + c.p[i];
        }
        sink += c.nu[n / 2];
    });
    // The same traffic without the scalar chain of additions: 8 cells (48 doubles) at a time
    // into 8 independent sums, which the compiler vectorises - the floor of any kernel.
    const double t_stream = best_seconds(reps, [&] {
        const double* d = c.d.data();
        std::size_t i = 0;
        for (; i + 8 <= n; i += 8) {
            double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
            for (int m = 0; m < 6; ++m)
                for (int l = 0; l < 8; ++l) acc[l] += d[6 * i + 8 * m + l];
            for (int l = 0; l < 8; ++l) c.nu[i + l] = acc[l] + c.p[i + l];
        }
        for (; i < n; ++i) c.nu[i] = d[6 * i] + c.p[i];
        sink += c.nu[n / 2];
    });

    // Rows: a name, the seconds, and the DP row of the same entry point it is compared with.
    struct Row {
        std::string name;
        double seconds;
        std::size_t dp;
    };
    std::vector<Row> rows = {{"memory-bound loop (read 6+1, write 1)", t_mem, 2},
                             {"memory-bound loop, vectorised", t_stream, 2}};
    // The kernels: each surface with sin(phi), and DP with mu(I) (the inertial number per cell).
    std::vector<std::pair<std::string, ViscosityParams>> kernels;
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        ViscosityParams prm;
        prm.surface = s;
        kernels.emplace_back(long_name(s), prm);
    }
    {
        ViscosityParams prm;
        prm.friction.law = FrictionLaw::mu_i;
        kernels.emplace_back("Drucker-Prager with mu(I)", prm);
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
    auto add_rows = [&](const std::string& entry, auto&& run_kernel) {
        const std::size_t dp = rows.size();
        for (const auto& [name, prm] : kernels) {
            const double t = best_seconds(reps, [&] { sink += run_kernel(prm, c); });
            rows.push_back({name + ", " + entry, t, dp});
        }
        ViscosityParams mc;
        mc.surface = Surface::mohr_coulomb;
        const double t = best_seconds(reps, [&] { sink += run_kernel(mc, tri); });
        rows.push_back({"Mohr-Coulomb at theta = +-30 deg, " + entry, t, dp});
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
    std::string isas_run;
    for (BatchIsa isa : {BatchIsa::baseline, BatchIsa::avx2, BatchIsa::avx512}) {
        if (ViscosityBatch(ViscosityModel(ViscosityParams{}), isa).isa() != isa) continue;  // not on this CPU
        add_rows(std::string("batch ") + to_string(isa), [&](const ViscosityParams& prm, Cells& cc) {
            const ViscosityBatch batch(ViscosityModel(prm), isa);
            batch(reinterpret_cast<const Sym3*>(cc.d.data()), cc.p.data(), cc.nu.data(), n);
            return cc.nu[n / 2];
        });
    }
    const double cells = static_cast<double>(n);
    if (json) {
        std::printf("{\"cells\": %zu, \"reps\": %d, \"results\": [", n, reps);
        for (std::size_t k = 0; k < rows.size(); ++k)
            std::printf(
                "%s{\"name\": \"%s\", \"seconds\": %.6g, \"evals_per_s\": %.6g, \"ns_per_eval\": %.4g, "
                "\"relative_to_dp\": %.4g, \"relative_to_memory_bound\": %.4g}",
                k ? ", " : "", rows[k].name.c_str(), rows[k].seconds, cells / rows[k].seconds,
                1e9 * rows[k].seconds / cells, rows[k].seconds / rows[rows[k].dp].seconds, rows[k].seconds / t_mem);
        std::printf("], \"checksum\": %.17g}\n", sink);
    } else {
        std::printf("%zu cells, best of %d, one core; vs DP: against DP through the same entry point\n", n, reps);
        std::printf("%-52s %12s %10s %8s %8s\n", "kernel", "evals/s", "ns/eval", "vs DP", "vs mem");
        for (const auto& r : rows)
            std::printf("%-52s %12.4g %10.3f %8.2f %8.2f\n", r.name.c_str(), cells / r.seconds, 1e9 * r.seconds / cells,
                        r.seconds / rows[r.dp].seconds, r.seconds / t_mem);
        std::printf("(checksum %.6g)\n", sink);
    }
    return 0;
}
