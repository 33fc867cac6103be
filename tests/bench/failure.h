// A benchmark that cannot measure (its input does not open, lint or lower)
// skips with the reason and makes hsfanim_bench exit 1, so that the smoke
// test and tests/bench/run notice it.
#pragma once

#include <benchmark/benchmark.h>

#include <atomic>

namespace hsfanim::bench {

inline std::atomic<bool> g_failed{false};

inline void fail(benchmark::State& state, const char* reason) {
    g_failed = true;
    state.SkipWithError(reason);
}

[[nodiscard]] inline bool failed() { return g_failed; }

}  // namespace hsfanim::bench
