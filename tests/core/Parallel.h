#pragma once
// The Monte Carlo tests' independent draws on all cores: parallelFor(n, f) calls f(i) once for
// every i in [0, n) on std::thread::hardware_concurrency() threads (APSIDA_MC_THREADS overrides
// the count; 1 runs serially on the calling thread). Each draw must be seeded by its index and
// write its result to slot i only; the caller then gathers the slots in index order, so the
// results do not depend on the thread count. gtest's EXPECT/ASSERT are thread-safe with pthreads
// (an ASSERT in f ends that call of f only).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <thread>
#include <vector>

namespace apsida::test {

inline unsigned monteCarloThreads() {
    const char* env = std::getenv("APSIDA_MC_THREADS");
    const int forced = env ? std::atoi(env) : 0;
    if (forced > 0)
        return static_cast<unsigned>(forced);
    return std::max(1u, std::thread::hardware_concurrency());
}

template <class F>
void parallelFor(std::size_t n, F&& f) {
    const std::size_t threads = std::min<std::size_t>(monteCarloThreads(), n);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < n; i = next++)
            f(i);
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool)
        t.join();
}

}  // namespace apsida::test
