// Running independent jobs on N threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace hsfanim::tool {

/// Calls fn(i) for every i in [0, count) on at most `threads` threads (the
/// calling thread is one of them). Jobs must be independent; fn must not throw.
template <class Fn>
void for_each_parallel(std::size_t count, unsigned threads, Fn&& fn) {
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < count; i = next++) fn(i);
    };
    const std::size_t extra = std::min<std::size_t>(threads > 0 ? threads - 1 : 0, count > 0 ? count - 1 : 0);
    std::vector<std::thread> pool;
    pool.reserve(extra);
    for (std::size_t t = 0; t < extra; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

/// The default for -j: the number of cores.
[[nodiscard]] inline unsigned default_jobs() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n;
}

}  // namespace hsfanim::tool
