// granvisc collapse: the aspect sweep's collapses on worker threads (see aspect_sweep_parts.hpp).
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "aspect_sweep_parts.hpp"
#include "granvisc/axisym/threads.hpp"

namespace granvisc::collapse {

int run_on_workers(std::size_t jobs, int workers, int threads_per_run, const std::function<void(std::size_t)>& job) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        axisym::set_threads(threads_per_run);  // this thread's OpenMP team
        for (std::size_t i = next++; i < jobs; i = next++) job(i);
    };
    const int used = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(workers), jobs));
    if (used <= 1) {
        const int before = axisym::threads();
        worker();
        axisym::set_threads(before);
    } else {
        std::vector<std::thread> pool;
        for (int w = 0; w < used; ++w) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
    }
    return used;
}

}  // namespace granvisc::collapse
