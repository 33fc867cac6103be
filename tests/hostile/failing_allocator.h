// An allocator that fails on request, for the out-of-memory test
// (oom_sweep.cpp, reliability.md §7 A.12): failing_allocator.cpp replaces the
// global operator new / new[] (every variant: throwing, nothrow, aligned) and
// installs libxml2's allocation hooks. Once armed with N, a kind and a mode,
// the N-th allocation of that kind fails: operator new throws std::bad_alloc
// (the nothrow forms return null), a libxml2 hook returns NULL. Mode::once:
// only that one allocation fails ("fail once"); Mode::from: it and every later
// one of that kind fail ("fail from N on", memory that stays exhausted).
//
// Not thread-safe: the test runs everything on one thread.
#pragma once

namespace oom {

/// Routes libxml2's allocations through the counting hooks. Call before
/// libxml2 is initialised (xmlGcMemSetup must come before xmlInitParser,
/// which model::initialize calls).
void install_libxml_hooks();

enum class Kind { operator_new, libxml };
enum class Mode { once, from };

/// Starts counting allocations of `kind`; the `n`-th one from now fails
/// (n >= 1), and with Mode::from every one after it too; none when n == 0.
void arm(Kind kind, long n, Mode mode = Mode::once);

/// True while one of the libxml2 hooks runs (only libxml2 calls them): a
/// crash inside malloc or free then is libxml2's, whichever frame shows.
bool in_libxml_hook();

struct Count {
    long allocations = 0;  // of the armed kind, made while armed, the failed one included
    bool failed = false;   // the n-th was reached and failed
    long failures = 0;     // allocations that failed (1 with Mode::once)
};

/// Stops counting; tells what happened since arm().
Count disarm();

}  // namespace oom
