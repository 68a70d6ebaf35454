// bench_huppert: Huppert's viscous gravity current (tests/axisym/helpers.hpp, huppert_spread) at
// each cell size given, for the spreading rate that lib/axisym/README.md ("Limitations") reports:
// r_N / Huppert's at t = 2, 4, 8 s and d(r_N^8)/dt over 4-8 s / Huppert's, one line per cell.
//   bench_huppert [cell ...]   (default: 4, 3, 2, 1.5, 1.25, 1 mm)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../axisym/helpers.hpp"

int main(int argc, char** argv) {
    std::vector<double> cells;
    for (int a = 1; a < argc; ++a) {
        char* end = nullptr;
        const double c = std::strtod(argv[a], &end);
        if (end == argv[a] || *end != '\0' || !(c > 0) || !(c <= 4e-3)) {
            std::fprintf(stderr, "bench_huppert: cell '%s': expected a size in (0, 0.004] m\n", argv[a]);
            return 2;
        }
        cells.push_back(c);
    }
    if (cells.empty()) cells = {4e-3, 3e-3, 2e-3, 1.5e-3, 1.25e-3, 1e-3};
    std::printf(
        "| cell [mm] | r_N / Huppert's at 2, 4, 8 s | d(r_N^8)/dt over 4-8 s / Huppert's | steps | volume error |\n");
    std::printf("|---|---|---|---|---|\n");
    for (double cell : cells) {
        const auto run = granvisc::axisym::test::huppert_spread(cell);
        if (!run.finite) {
            std::fprintf(stderr, "bench_huppert: the run at %g m became non-finite\n", cell);
            return 1;
        }
        std::printf("| %.3g | %.3f, %.3f, %.3f | %.3f | %ld | %.1e |\n", cell * 1e3, run.r_n[0] / run.r_huppert[0],
                    run.r_n[1] / run.r_huppert[1], run.r_n[2] / run.r_huppert[2], run.rate, run.steps,
                    run.volume_error);
        std::fflush(stdout);
    }
    return 0;
}
