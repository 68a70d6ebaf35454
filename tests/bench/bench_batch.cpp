// Benchmark (not a test): `granvisc element --batch` end to end from a .npy file on one core -
// process start, reading, checking every row, the batch kernel for each surface, writing the
// .npy result - in tensors per second, best of several runs; and the Python module
// (granvisc.viscosity, 10^6 tensors in process) when a Python 3 with numpy is given.
//
//   build/tests/bench/bench_batch [--tensors N] [--reps R] [--models dp,mc,mn] [--python PY]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "granvisc/io/npy.hpp"

int main(int argc, char** argv) {
    std::size_t n = 1000000;
    int reps = 5;
    std::string models = "dp,mc,mn", python;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--tensors") n = std::stoul(argv[i + 1]);
        else if (a == "--reps") reps = std::stoi(argv[i + 1]);
        else if (a == "--models") models = argv[i + 1];
        else if (a == "--python") python = argv[i + 1];
    }
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("granvisc-bench-batch-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path in = dir / "in.npy", out = dir / "out.npy";
    {
        std::vector<double> v(7 * n);
        std::mt19937_64 g(42);
        std::normal_distribution<double> u(0, 1);
        std::uniform_real_distribution<double> lp(1, 5);
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < 6; ++k) v[7 * i + static_cast<std::size_t>(k)] = u(g);
            v[7 * i + 6] = std::pow(10.0, lp(g));
        }
        std::ofstream(in, std::ios::binary) << granvisc::io::npy_bytes({n, 7}, v.data());
    }
    const std::string cmd = std::string("'") + GRANVISC_EXE + "' element --batch '" + in.string() + "' --out '" +
                            out.string() + "' --force --models " + models + " 2>/dev/null";
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        if (std::system(cmd.c_str()) != 0) {
            std::fprintf(stderr, "bench_batch: %s failed\n", cmd.c_str());
            return 1;
        }
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf(
        "element --batch .npy -> .npy, models %s, %zu tensors (7 columns in, %zu bytes out): best of %d %.3f s = %.3g "
        "tensors/s\n",
        models.c_str(), n, static_cast<std::size_t>(fs::file_size(out)), reps, best, n / best);
    if (!python.empty()) {
        const fs::path py = dir / "bench.py";
        std::ofstream(py) << "import time, numpy as np, granvisc\n"
                             "g = np.random.default_rng(42)\n"
                             "D = g.normal(size=("
                          << n << ", 6)); p = 10.0 ** g.uniform(1, 5, size=" << n
                          << ")\n"
                             "for m in ('dp', 'mc', 'mn'):\n"
                             "    best = 1e300\n"
                             "    for r in range("
                          << reps
                          << "):\n"
                             "        t0 = time.perf_counter(); eta = granvisc.viscosity(D, p, model=m, phi_deg=36.5)\n"
                             "        best = min(best, time.perf_counter() - t0)\n"
                             "    print('granvisc.viscosity(D, p, model=%r), %d tensors: best of "
                          << reps << " %.1f ms = %.3g tensors/s' % (m, len(D), 1e3 * best, len(D) / best))\n";
        const std::string pc =
            "PYTHONPATH='" + std::string(GRANVISC_PYTHON_DIR) + "' '" + python + "' '" + py.string() + "'";
        if (std::system(pc.c_str()) != 0) std::fprintf(stderr, "bench_batch: the Python benchmark failed\n");
    }
    fs::remove_all(dir);
    return 0;
}
