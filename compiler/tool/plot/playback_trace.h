// Playback recorded for a plot: runtime-min's Player run from tick 0 with
// the input events posted at their ticks (as `hsfanim play` runs it), its
// state copied at each sampled tick, and what can be read off that record:
// where an animation's timeline positions (keyframes, cycle starts) fell in
// global ticks, and when sensors started animations.
//
// Everything is the real playback: delays, loops, ping-pong, accel/decel and
// sensor chains come from the Player, never from a second model of them. The
// one thing computed beside it is where keys sit on an animation's timeline
// (rt::time_of over the Document's ticks, as the Player places them), since
// the Player does not expose it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "input_events.h"
#include "plot/chart.h"

namespace hsfanim::tool::plot {

struct Sample {
    double tick = 0;
    std::vector<rt::TargetState> targets;               // by target index
    std::vector<std::vector<rt::ColorState>> colors;    // by target index
    std::vector<std::uint32_t> trail_points;            // by target: points of its trails shown
    std::vector<rt::AnimationState> animations;         // by animation index
};

struct HostActionAt {
    double tick = 0;
    std::string text;  // "INFOTEXT Hello"
};

struct Trace {
    std::vector<Sample> samples;        // increasing ticks
    std::vector<HostActionAt> actions;  // in the order they ran
};

/// Plays `program` from tick 0 and records it at `ticks` (increasing), with
/// `events` (sorted by tick) posted at their ticks. nullopt only when the
/// Player cannot be created (out of memory).
[[nodiscard]] std::optional<Trace> record(const rt::Program& program, std::span<const double> ticks,
                                          std::span<const InputEventAt> events);

/// The loop period of an animation, as the Player takes it: the tick of its
/// last key over all its interpolators, at least its timeline's last tick
/// (0 without a timeline).
[[nodiscard]] double animation_length(const rt::Program& program, std::uint32_t animation);

/// The timeline tick of every key of Document.interpolators[interpolator]
/// on `animation`'s timeline, in key order.
[[nodiscard]] std::vector<double> key_positions(const rt::Program& program, std::uint32_t animation,
                                                std::uint32_t interpolator);

/// The global ticks at which `animation` was at timeline tick `position`
/// during the recorded playback (in every pass of its loops and ping-pong,
/// accel/decel included), increasing.
[[nodiscard]] std::vector<double> ticks_at_position(const rt::Program& program, const Trace& trace,
                                                    std::uint32_t animation, double position);

/// The passes `animation` played (each its length in ticks: a loop's cycles,
/// and the forward and backward halves of a ping-pong), as global ticks from
/// the pass's start to its end (the finish, or the last sample while it still
/// plays), in order; empty for an animation that plays one pass.
[[nodiscard]] std::vector<Span> passes(const rt::Program& program, const Trace& trace, std::uint32_t animation);

/// When animations were started by a sensor (not scheduled at the previous
/// sample, scheduled now) or restarted (their clock went back), outermost
/// only (children follow their parent): tick and animation.
struct Start {
    double tick = 0;
    std::uint32_t animation = 0;
};
[[nodiscard]] std::vector<Start> starts(const rt::Program& program, const Trace& trace);

/// The tick after which nothing the chosen program does by itself changes:
/// played with `events` in steps of one tick, the last tick at which a
/// finite animation runs, or two full cycles after an endless one starts,
/// and at least the last event's tick; at most `cap`.
[[nodiscard]] double default_end(const rt::Program& program, std::span<const InputEventAt> events, double cap);

}  // namespace hsfanim::tool::plot
