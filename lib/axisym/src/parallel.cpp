// granvisc axisym: thread count of the OpenMP loops (see parallel.hpp).
#include "granvisc/axisym/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace granvisc::axisym {

/// Cores that other processes keep busy now: reads of /proc/stat's "cpu" line 70 ms apart, while
/// this process sleeps, so all the busy time is someone else's; the least of six windows, so
/// that a process starting next to this one (the other end of a pipe: a python3 starting up
/// keeps a core busy for a moment) counts less (NaN when /proc/stat can't be read).
double busy_cores_sampled() {
    auto read = [](unsigned long long& busy, unsigned long long& total) {
        std::ifstream f("/proc/stat");
        std::string name;
        unsigned long long v[8] = {};  // user nice system idle iowait irq softirq steal
        if (!(f >> name) || name != "cpu") return false;
        for (auto& x : v)
            if (!(f >> x)) return false;
        total = 0;
        for (auto x : v) total += x;
        busy = total - v[3] - v[4];
        return true;
    };
    const long cpus = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
    unsigned long long b0 = 0, t0 = 0;
    if (!read(b0, t0)) return std::nan("");
    double least = std::nan("");
    for (int window = 0; window < 6; ++window) {
        std::this_thread::sleep_for(std::chrono::milliseconds(70));
        unsigned long long b1 = 0, t1 = 0;
        if (!read(b1, t1)) return std::nan("");
        // counters can step back (iowait, steal on some hypervisors): such a window is skipped
        const double db = static_cast<double>(b1) - static_cast<double>(b0);
        const double dt = static_cast<double>(t1) - static_cast<double>(t0);
        if (db >= 0 && dt > 0) {
            const double busy = std::min(1.0, db / dt) * static_cast<double>(cpus);
            if (!(busy >= least)) least = busy;
        }
        b0 = b1;
        t0 = t1;
    }
    return least;
}

int set_threads(int n) {
#ifdef _OPENMP
    if (n <= 0) {
        // all cores, unless other processes keep them busy: a fork-join team whose threads
        // are time-sliced against other work waits at every barrier, so it can be many times
        // slower than one thread (lib/axisym/README.md). The result does not depend on it.
        n = omp_get_num_procs();
        // the lesser of the busy cores now and the 1-minute load average: the load average
        // remembers the run that ended a minute ago, the sample sees a process that is only
        // starting; work that lasts shows in both. Either may be missing (infinite: unknown).
        double load[1] = {0.0};
        double busy = getloadavg(load, 1) == 1 && load[0] >= 0 ? load[0] : HUGE_VAL;
        if (!(busy < 0.5)) {  // below half a core the lesser rounds to 0 anyway: no 0.42 s sample
            const double now = busy_cores_sampled();
            if (std::isfinite(now)) busy = std::min(busy, now);
        }
        if (!std::isfinite(busy)) busy = 0;  // neither known: all cores
        n = std::max(1, n - static_cast<int>(std::lround(busy)));
    }
    omp_set_num_threads(n);
    return n;
#else
    (void)n;
    return 1;
#endif
}

int threads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

}  // namespace granvisc::axisym
