#pragma once

#include <functional>
#include <thread>
#include <vector>

// The commands that run many independent simulations (`simulate --runs`, `soak`) run
// `worker` on `threads` threads, this one included, and return when all have returned. Each
// worker takes its next run from a shared counter.
namespace needlesteer::cli {

inline void runOnThreads(long threads, const std::function<void()>& worker) {
    std::vector<std::thread> pool;
    for (long j = 1; j < threads; ++j) {
        pool.emplace_back(worker);
    }
    worker();
    for (auto& t : pool) {
        t.join();
    }
}

}  // namespace needlesteer::cli
