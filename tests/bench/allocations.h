// Counting heap allocations, to show that playback allocates nothing per
// frame: hsfanim_bench replaces the global operator new (allocations.cpp)
// with one that counts every call, on every thread, then allocates as usual.
#pragma once

#include <cstdint>

namespace hsfanim::bench {

/// The number of operator new calls (every form) since the program started.
[[nodiscard]] std::uint64_t allocations();

}  // namespace hsfanim::bench
