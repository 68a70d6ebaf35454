// Benchmark (not a test): viscosity evaluations per second for each yield surface over 10^6
// random strain-rate tensors on one core, against a memory-bound loop that reads the same 6
// doubles (plus p) and writes 1 per cell. Best of several repetitions; prints JSON with --json.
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
        d[0] = a; d[1] = b; d[2] = -a - b;
        d[3] = 0.3 * u(g); d[4] = 0.3 * u(g); d[5] = 0.3 * u(g);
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

    struct Row { const char* name; double seconds; };
    std::vector<Row> rows = {{"memory-bound loop", t_mem}};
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
    std::vector<std::string> names;  // stable storage for the row names
    names.reserve(kernels.size());
    for (const auto& [name, prm] : kernels) {
        const ViscosityModel model(prm);
        const double t = best_seconds(reps, [&] {
            for (std::size_t i = 0; i < n; ++i) {
                const double* d = &c.d[6 * i];
                c.nu[i] = model.kinematic_viscosity(Sym3{d[0], d[1], d[2], d[3], d[4], d[5]}, c.p[i]);
            }
            sink += c.nu[n / 2];
        });
        names.push_back(name);
        rows.push_back({names.back().c_str(), t});
    }
    const double t_dp = rows[1].seconds;
    if (json) {
        std::printf("{\"cells\": %zu, \"reps\": %d, \"results\": [", n, reps);
        for (std::size_t k = 0; k < rows.size(); ++k)
            std::printf("%s{\"name\": \"%s\", \"seconds\": %.6g, \"evals_per_s\": %.6g, \"ns_per_eval\": %.4g, \"relative_to_dp\": %.4g}",
                        k ? ", " : "", rows[k].name, rows[k].seconds, n / rows[k].seconds, 1e9 * rows[k].seconds / n,
                        rows[k].seconds / t_dp);
        std::printf("], \"checksum\": %.17g}\n", sink);
    } else {
        std::printf("%zu cells, best of %d, one core\n", n, reps);
        std::printf("%-28s %12s %10s %10s\n", "kernel", "evals/s", "ns/eval", "vs DP");
        for (const auto& r : rows)
            std::printf("%-28s %12.4g %10.3f %10.2f\n", r.name, n / r.seconds, 1e9 * r.seconds / n, r.seconds / t_dp);
        std::printf("(checksum %.6g)\n", sink);
    }
    return 0;
}
