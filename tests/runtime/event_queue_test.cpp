// EventQueue (runtime-min/src/event_queue.h), against a std::set of (time, id)
// under random sets, moves, erases and pops.
#include "event_queue.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace {

using hsfanim::rt::EventQueue;

TEST_CASE("rt: EventQueue orders by time, then id, as a sorted set does") {
    constexpr std::uint32_t n = 64;
    EventQueue q;
    q.reset(n);
    std::set<std::pair<double, std::uint32_t>> want;
    std::vector<double> time(n, -1);  // -1: not queued
    std::mt19937 rng(7);
    const auto erase_want = [&](std::uint32_t id) {
        if (time[id] >= 0) want.erase({time[id], id});
        time[id] = -1;
    };
    for (int step = 0; step < 20000; ++step) {
        const auto id = static_cast<std::uint32_t>(rng() % n);
        switch (rng() % 4) {
            case 0:
            case 1: {  // few distinct times, so that ties are common
                const double t = static_cast<double>(rng() % 8);
                erase_want(id);
                want.insert({t, id});
                time[id] = t;
                q.set(id, t);
                break;
            }
            case 2:
                erase_want(id);
                q.erase(id);
                break;
            default:
                if (want.empty()) break;
                REQUIRE(q.top() == want.begin()->second);
                REQUIRE(q.top_time() == want.begin()->first);
                REQUIRE(q.pop() == want.begin()->second);
                time[want.begin()->second] = -1;
                want.erase(want.begin());
        }
        REQUIRE(q.empty() == want.empty());
        REQUIRE(q.contains(id) == (time[id] >= 0));
        if (!want.empty()) REQUIRE(q.top() == want.begin()->second);
    }
    q.clear();
    CHECK(q.empty());
    for (std::uint32_t id = 0; id < n; ++id) CHECK_FALSE(q.contains(id));
}

}  // namespace
