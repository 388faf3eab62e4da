#include "parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace rrr::analysis {

bool parallelFor(int n, const std::function<void(int)>& body, const RunControl& control) {
    if (n <= 0) return !(control.cancel && control.cancel->load());
    int threads = control.threads > 0 ? control.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, n);
    std::atomic<int> next{0}, done{0};
    const auto cancelled = [&control] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };
    const auto work = [&](bool reporting) {
        for (;;) {
            if (cancelled()) return;
            const int i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= n) return;
            body(i);
            const int finished = done.fetch_add(1, std::memory_order_relaxed) + 1;
            if (reporting && control.progress) control.progress(double(finished) / n);
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(std::size_t(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, false);
    work(true);
    for (std::thread& t : pool) t.join();
    const bool complete = done.load() == n;
    if (complete && control.progress) control.progress(1.0);
    return complete;
}

}  // namespace rrr::analysis
