// Playing (issue 7, target 7) a compiled hsfanim_rig document: thousands of
// looping animations of three channels each.
//   - play_forward: one Player::advance of a 30 Hz frame per iteration;
//     per_channel is its time divided by the channels.
//   - play_seek: Player::seek to a random tick (fixed seed) per iteration,
//     per channel likewise.
//   - play_peer_stream_keys: the hardware's floor, every key of every
//     channel summed from memory in order; per_channel is the time of one
//     channel's key pair (what a frame of forward playback reads), averaged.
//   - play_frame_at_limit: play_forward on a rig of as many channels as a
//     program may have (rt::max_frame_count, on a third as many animations and
//     targets): one frame of the most playback work a file can ask for
//     (reliability.md §7 B.7), in milliseconds against a 60 Hz frame.
//   - play_events_at_limit: on as many animations as a program may have,
//     each ending at a tick of its own (hsfanim_rig --ends), one call from
//     tick 0 past every end: an event per animation, each its own sub-step
//     (the seek back to 0 before each call is not timed).
// allocs_per_iteration counts the operator new calls of the Player's calls
// in the timed loop (none are allowed while playing).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "allocations.h"
#include "failure.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "hsfanim/rt/ticks.h"
#include "inputs.h"

namespace hsfanim::bench {
namespace {

struct Rig {
    std::vector<std::uint8_t> bytes;  // outlives the program
    std::optional<rt::Program> program;
    double channels = 0;
};

// Reads and opens the rig; on failure skips the benchmark and returns false.
bool open_rig(benchmark::State& state, const std::string& path, Rig& rig) {
    rig.bytes = read_file(path);
    rt::Error error;
    rig.program = rt::Program::open(rig.bytes.data(), rig.bytes.size(), &error);
    if (!rig.program) {
        fail(state, error.message);
        return false;
    }
    if (const auto* interpolators = rig.program->document().interpolators()) rig.channels = interpolators->size();
    if (rig.channels == 0) {
        fail(state, "the rig has no channel");
        return false;
    }
    return true;
}

// A Player of the rig; on failure skips the benchmark and returns none.
std::optional<rt::Player> player_of(benchmark::State& state, const Rig& rig) {
    auto player = rt::Player::create(*rig.program);
    if (!player) fail(state, "Player::create ran out of memory");
    return player;
}

// per_channel: the time of one iteration divided by `channels` (in seconds).
void per_channel(benchmark::State& state, double channels) {
    state.counters["per_channel"] =
        benchmark::Counter(channels, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void report_player(benchmark::State& state, double channels, std::uint64_t allocated) {
    per_channel(state, channels);
    state.counters["channels"] = channels;
    state.counters["allocs_per_iteration"] =
        benchmark::Counter(static_cast<double>(allocated), benchmark::Counter::kAvgIterations);
}

// Times `call(player, i)` per iteration i on a Player of the rig at `path`.
template <class Call>
void play(benchmark::State& state, const std::string& path, Call call) {
    Rig rig;
    if (!open_rig(state, path, rig)) return;
    auto player = player_of(state, rig);
    if (!player) return;
    std::uint64_t allocated = 0;
    std::size_t i = 0;
    for (auto _ : state) {
        const std::uint64_t before = allocations();
        call(*player, i++);
        allocated += allocations() - before;
        benchmark::DoNotOptimize(player->target(0).translation);
    }
    report_player(state, rig.channels, allocated);
}

void play_forward(benchmark::State& state, const std::string& path) {
    play(state, path, [](rt::Player& player, std::size_t) { player.advance(1.0 / 30); });
}

// Ticks drawn before timing from a fixed seed (splitmix64), over the longest
// timeline of the rig at `path`, in eighths of a tick.
std::vector<double> random_ticks(const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    std::uint32_t end = 1;
    if (auto program = rt::Program::open(bytes.data(), bytes.size(), nullptr)) {
        if (const auto* timelines = program->document().timelines()) {
            for (const fb::Timeline* t : *timelines) {
                const rt::Ticks ticks(*t);
                if (!ticks.empty()) end = std::max(end, ticks.back());
            }
        }
    }
    std::vector<double> ticks(1024);
    std::uint64_t seed = 7;
    for (double& t : ticks) {
        std::uint64_t z = (seed += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        t = static_cast<double>((z ^ (z >> 31)) % (std::uint64_t{end} * 8)) / 8.0;
    }
    return ticks;
}

void play_seek(benchmark::State& state, const std::string& path) {
    const std::vector<double> ticks = random_ticks(path);
    play(state, path, [&](rt::Player& player, std::size_t i) { player.seek(ticks[i % ticks.size()]); });
}

void stream_keys(benchmark::State& state, const std::string& path) {
    Rig rig;
    if (!open_rig(state, path, rig)) return;
    // Every channel's key bytes, exact floats or quantized records, in file order.
    std::vector<std::span<const std::uint8_t>> keys;
    double key_count = 0;
    std::size_t key_bytes = 0;
    for (const fb::Interpolator* in : *rig.program->document().interpolators()) {
        key_count += in->key_count();
        if (const auto* v = in->values()) {
            keys.emplace_back(reinterpret_cast<const std::uint8_t*>(v->data()), v->size() * sizeof(float));
            key_bytes += keys.back().size();
        }
        if (const auto* q = in->quant_keys()) {
            keys.emplace_back(q->data(), q->size());
            key_bytes += keys.back().size();
        }
    }
    for (auto _ : state) {
        std::uint64_t sum = 0;
        for (std::span<const std::uint8_t> k : keys) {
            const std::uint8_t* p = k.data();
            const std::size_t words = k.size() / sizeof(std::uint64_t);
            for (std::size_t w = 0; w < words; ++w) {
                std::uint64_t x;
                __builtin_memcpy(&x, p + w * sizeof x, sizeof x);
                sum += x;
            }
            for (std::size_t b = words * sizeof(std::uint64_t); b < k.size(); ++b) sum += p[b];
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(key_bytes));
    // A channel's key pair: the keys of all channels, two at a time.
    per_channel(state, key_count / 2);
    state.counters["key_pairs"] = key_count / 2;
}

void play_events(benchmark::State& state, const std::string& path) {
    Rig rig;
    if (!open_rig(state, path, rig)) return;
    auto player = player_of(state, rig);
    if (!player) return;
    const double end = rig.program->animation_count() + 1.0;
    std::uint64_t allocated = 0;
    for (auto _ : state) {
        state.PauseTiming();
        player->seek(0);
        state.ResumeTiming();
        const std::uint64_t before = allocations();
        player->advance_ticks(end);
        allocated += allocations() - before;
        benchmark::DoNotOptimize(player->target(0).translation);
    }
    if (!player->animation(rig.program->animation_count() - 1).finished) fail(state, "the call did not reach every end");
    report_player(state, rig.channels, allocated);
    state.counters["events"] = rig.program->animation_count();
}

}  // namespace

void register_play_benchmarks(const Inputs& inputs) {
    if (!inputs.rig.empty()) {
        benchmark::RegisterBenchmark("play_forward", play_forward, inputs.rig)->UseRealTime();
        benchmark::RegisterBenchmark("play_seek", play_seek, inputs.rig)->UseRealTime();
        benchmark::RegisterBenchmark("play_peer_stream_keys", stream_keys, inputs.rig)->UseRealTime();
    }
    if (!inputs.rig_limit.empty()) {
        benchmark::RegisterBenchmark("play_frame_at_limit", play_forward, inputs.rig_limit)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    if (!inputs.rig_ends.empty()) {
        benchmark::RegisterBenchmark("play_events_at_limit", play_events, inputs.rig_ends)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

}  // namespace hsfanim::bench
