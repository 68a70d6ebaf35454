// granvisc axisym: deterministic parallel loops (OpenMP).
//
// OpenMP keeps one pool of threads alive, so the many short loops of a multigrid V-cycle pay
// no thread start-up; it ships with g++. Results never depend on the number of threads:
//   - parallel_for splits [0, n) statically; every index is written by exactly one thread;
//   - reductions (dot products, maxima) are summed over a fixed number of chunks
//     (kReductionChunks, independent of the thread count) and the chunk sums are added in
//     order, so the same input gives bit-identical output on 1 or 2 threads.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "granvisc/axisym/threads.hpp"

namespace granvisc::axisym {

inline constexpr int kReductionChunks = 16;
/// Loops shorter than this run on one thread (the fork/join would cost more than it saves).
inline constexpr std::ptrdiff_t kParallelThreshold = 4096;

/// Whether a loop of `work` items opens a parallel region: long enough to pay for the fork and
/// join, and more than one thread to share it. Otherwise it runs as a plain loop, outside
/// OpenMP: a region, even of one thread or with a false `if` clause, ends in libgomp's barrier,
/// whose wake-up is a system call (futex) on every region (a 5 mm collapse on one thread made
/// 580,000 of them, tests/bench/README.md).
inline bool parallel_worth(std::ptrdiff_t work) { return work >= kParallelThreshold && threads() > 1; }

template <class F>
void parallel_for(std::ptrdiff_t n, F&& f) {
    if (!parallel_worth(n)) {
        for (std::ptrdiff_t k = 0; k < n; ++k) f(k);
        return;
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) f(k);
}

/// Run f(chunk, begin, end) for a fixed partition of [0, n) into `chunks` contiguous ranges.
template <class F>
void parallel_chunks(std::ptrdiff_t n, int chunks, F&& f) {
    auto chunk = [&](int c) {
        const std::ptrdiff_t b = n * c / chunks, e = n * (c + 1) / chunks;
        f(c, b, e);
    };
    if (!parallel_worth(n)) {
        for (int c = 0; c < chunks; ++c) chunk(c);
        return;
    }
#pragma omp parallel for schedule(static)
    for (int c = 0; c < chunks; ++c) chunk(c);
}

/// f(j) for j in [0, n), as parallel_for, for a loop whose `work` (items) is not n: rows of a grid.
template <class F>
void parallel_rows(int n, std::ptrdiff_t work, F&& f) {
    if (!parallel_worth(work)) {
        for (int j = 0; j < n; ++j) f(j);
        return;
    }
#pragma omp parallel for schedule(static)
    for (int j = 0; j < n; ++j) f(j);
}

/// Deterministic sum of g(k) over [0, n).
template <class G>
double parallel_sum(std::ptrdiff_t n, G&& g) {
    std::array<double, kReductionChunks> part{};
    parallel_chunks(n, kReductionChunks, [&](int c, std::ptrdiff_t b, std::ptrdiff_t e) {
        double s = 0;
        for (std::ptrdiff_t k = b; k < e; ++k) s += g(k);
        part[c] = s;
    });
    double s = 0;
    for (double v : part) s += v;
    return s;
}

/// The same sum with eight partial sums per chunk, g(k) for k = k0 + l added to sum l, so that
/// the compiler vectorises it (results differ from parallel_sum's in the last bits, and depend
/// on neither the thread count nor the alignment).
template <class G>
double parallel_sum_lanes(std::ptrdiff_t n, G&& g) {
    std::array<double, kReductionChunks> part{};
    parallel_chunks(n, kReductionChunks, [&](int c, std::ptrdiff_t b, std::ptrdiff_t e) {
        double acc[8] = {};
        std::ptrdiff_t k = b;
        for (; k + 8 <= e; k += 8)
            for (int l = 0; l < 8; ++l) acc[l] += g(k + l);
        double s = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
        for (; k < e; ++k) s += g(k);
        part[c] = s;
    });
    double s = 0;
    for (double v : part) s += v;
    return s;
}

/// Deterministic maximum of g(k) over [0, n) (NaN propagates).
template <class G>
double parallel_max(std::ptrdiff_t n, G&& g, double init = 0.0) {
    std::array<double, kReductionChunks> part;
    part.fill(init);
    parallel_chunks(n, kReductionChunks, [&](int c, std::ptrdiff_t b, std::ptrdiff_t e) {
        double m = init;
        for (std::ptrdiff_t k = b; k < e; ++k) {
            const double v = g(k);
            if (!(v <= m)) m = v;  // NaN wins
        }
        part[c] = m;
    });
    double m = init;
    for (double v : part)
        if (!(v <= m)) m = v;
    return m;
}

}  // namespace granvisc::axisym
