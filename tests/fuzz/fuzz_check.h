// The invariant check of every fuzz target. A broken invariant must be a
// crash the fuzzer can see (and a replay run can report), so it traps
// instead of throwing or returning. No dependencies: the runtime's targets
// use it too.
#pragma once

#include <cstdio>

namespace hsfanim::fuzz {

// Prints which invariant broke (libFuzzer keeps stderr with the crash) and traps.
[[noreturn]] inline void broken(const char* what, const char* file, int line) {
    std::fprintf(stderr, "fuzz invariant broken: %s (%s:%d)\n", what, file, line);
    std::fflush(stderr);
    __builtin_trap();
}

#define HSFANIM_FUZZ_CHECK(cond)                                         \
    do {                                                                 \
        if (!(cond)) ::hsfanim::fuzz::broken(#cond, __FILE__, __LINE__); \
    } while (false)

}  // namespace hsfanim::fuzz
