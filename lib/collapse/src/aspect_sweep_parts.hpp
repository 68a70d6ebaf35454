// granvisc collapse: the aspect-ratio sweep's parts (private): the pool that runs its
// collapses and the analysis of their deposits (aspect_sweep.hpp states what both compute).
#pragma once

#include <cstddef>
#include <functional>

#include "granvisc/collapse/aspect_sweep.hpp"

namespace granvisc::collapse {

/// job(0), ..., job(jobs - 1), each once, on min(workers, jobs) threads (the calling thread alone
/// for one), each with an OpenMP team of threads_per_run (the calling thread's team is restored);
/// the jobs are taken in their order as threads come free. Returns the number of threads used.
int run_on_workers(std::size_t jobs, int workers, int threads_per_run, const std::function<void(std::size_t)>& job);

/// Per a: the contours, the front's settling, the differences against DP and auto's rule on the
/// DP run; then the thresholds and Lube et al.'s slopes (the runs of `out` done).
void analyse(AspectSweepResult& out, const AspectSweepParams& p);

}  // namespace granvisc::collapse
