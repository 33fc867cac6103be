#include "plot/playback_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/clock.h"
#include "hsfanim/rt/maths.h"

namespace hsfanim::tool::plot {
namespace {

constexpr double eps = 1e-9;

const fb::Animation& anim(const rt::Program& p, std::uint32_t a) { return *p.document().animations()->Get(a); }

rt::Ticks timeline_ticks(const rt::Program& p, const fb::Animation& a) {
    if (a.timeline() < 0) return {};
    return rt::Ticks(*p.document().timelines()->Get(static_cast<flatbuffers::uoffset_t>(a.timeline())));
}

// The passes an animation plays (each `length` ticks; a ping-pong cycle is two),
// or infinity for an endless loop.
double pass_count(const fb::Animation& a, double length) {
    if (a.loop() == 1 && length > 0) return std::numeric_limits<double>::infinity();
    return (a.loop() == 0 ? 1.0 : static_cast<double>(a.loop())) * (a.rloop() ? 2 : 1);
}

// The time u within a forward pass at which the (monotonic) accel/decel
// profile reaches `position`.
double time_within_pass(double position, double length, double accel, double decel) {
    if (accel == 0 && decel == 0) return position;
    double lo = 0, hi = length;
    for (int i = 0; i < 64; ++i) {
        const double mid = (lo + hi) / 2;
        (rt::trapezoid(mid, length, accel, decel) < position ? lo : hi) = mid;
    }
    return (lo + hi) / 2;
}

// The global ticks at which the animation's relative tick passed each of
// `rs` (increasing): between two samples where its clock ran, the relative
// tick advances one for one with the global tick.
std::vector<double> global_ticks(const Trace& trace, std::uint32_t a, const std::vector<double>& rs) {
    std::vector<double> out;
    const auto& ss = trace.samples;
    for (std::size_t i = 0; i < ss.size(); ++i) {
        const rt::AnimationState& now = ss[i].animations[a];
        double lo = now.tick;
        bool inclusive = true;
        double earliest = ss[i].tick;
        bool finishing = false;
        if (i > 0) {
            const rt::AnimationState& before = ss[i - 1].animations[a];
            const bool active = now.running || (now.finished && !before.finished);
            if (!active) continue;
            const bool restarted = now.tick < before.tick - eps;
            lo = restarted ? 0 : before.tick;
            inclusive = restarted || !before.running;
            earliest = ss[i - 1].tick;
            finishing = now.finished && !before.finished && before.running && !restarted;
        } else if (!now.running) {
            continue;
        }
        for (const double r : rs) {
            if (r > now.tick + eps) break;
            if (r > lo + eps || (inclusive && r >= lo - eps)) {
                // It finished in between: its clock stopped at the end, so count from the sample before.
                const double g = finishing ? earliest + (r - lo) : ss[i].tick - (now.tick - r);
                out.push_back(std::clamp(g, earliest, ss[i].tick));
            }
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(), [](double x, double y) { return std::fabs(x - y) < 1e-7; }),
              out.end());
    return out;
}

// The relative ticks of every pass at which the animation is at `position`
// (forward passes reach it at u, backward ones at length - u), up to the
// largest relative tick recorded.
std::vector<double> relative_ticks(const rt::Program& p, const Trace& trace, std::uint32_t a, double position) {
    const fb::Animation& fa = anim(p, a);
    const double length = animation_length(p, a);
    if (length <= 0) return position == 0 ? std::vector<double>{0} : std::vector<double>{};
    double r_max = 0;
    for (const Sample& s : trace.samples) r_max = std::max(r_max, s.animations[a].tick);
    const double passes = std::min(pass_count(fa, length), std::floor(r_max / length) + 1);
    const double u = time_within_pass(position, length, fa.accel_time(), fa.decel_time());
    std::vector<double> out;
    for (double c = 0; c < passes; ++c) {
        const bool backward = fa.rloop() && std::fmod(c, 2) == 1;
        out.push_back(c * length + (backward ? length - u : u));
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

std::optional<Trace> record(const rt::Program& program, std::span<const double> ticks,
                            std::span<const InputEventAt> events) {
    auto player = rt::Player::create(program);
    if (!player) return std::nullopt;
    Trace trace;
    trace.samples.reserve(ticks.size());
    std::size_t next = 0;
    const auto take_actions = [&] {
        for (const rt::HostAction& h : player->actions()) {
            std::string text = h.type_name;
            if (*h.value != '\0') text += std::string(" ") + h.value;
            trace.actions.push_back({h.tick, std::move(text)});
        }
        player->clear_actions();
    };
    for (const double t : ticks) {
        while (next < events.size() && events[next].tick <= t) {
            const InputEventAt& ev = events[next++];
            player->advance_ticks(ev.tick - player->tick());
            player->post(ev.event, ev.target);
            take_actions();
        }
        player->advance_ticks(t - player->tick());
        take_actions();
        Sample s;
        s.tick = t;
        for (std::uint32_t i = 0; i < program.target_count(); ++i) {
            const rt::TargetState& ts = player->target(i);
            s.targets.push_back(ts);
            const auto colors = player->colors(ts);
            s.colors.emplace_back(colors.begin(), colors.end());
            std::uint32_t points = 0;
            for (const rt::TrailState& tr : player->trails(ts)) points += tr.last - tr.first;
            s.trail_points.push_back(points);
        }
        for (std::uint32_t i = 0; i < program.animation_count(); ++i) s.animations.push_back(player->animation(i));
        trace.samples.push_back(std::move(s));
    }
    return trace;
}

double animation_length(const rt::Program& program, std::uint32_t animation) {
    const fb::Animation& a = anim(program, animation);
    const auto ticks = timeline_ticks(program, a);
    if (ticks.empty()) return 0;
    double length = ticks.back();
    for (std::uint32_t k = 0; k < a.interpolator_count(); ++k) {
        const fb::Interpolator* ip = program.document().interpolators()->Get(a.first_interpolator() + k);
        length = std::max(length, rt::time_of(ticks, static_cast<double>(ip->key_count() - 1) / ip->keys_per_tick()));
    }
    return length;
}

std::vector<double> key_positions(const rt::Program& program, std::uint32_t animation, std::uint32_t interpolator) {
    const auto ticks = timeline_ticks(program, anim(program, animation));
    const fb::Interpolator* ip = program.document().interpolators()->Get(interpolator);
    std::vector<double> out;
    if (ticks.empty()) return out;
    for (std::uint32_t j = 0; j < ip->key_count(); ++j) {
        out.push_back(rt::time_of(ticks, static_cast<double>(j) / ip->keys_per_tick()));
    }
    return out;
}

std::vector<double> ticks_at_position(const rt::Program& program, const Trace& trace, std::uint32_t animation,
                                      double position) {
    return global_ticks(trace, animation, relative_ticks(program, trace, animation, position));
}

std::vector<Span> passes(const rt::Program& program, const Trace& trace, std::uint32_t animation) {
    const fb::Animation& fa = anim(program, animation);
    const double length = animation_length(program, animation);
    const double count = pass_count(fa, length);
    if (length <= 0 || count <= 1 || trace.samples.empty()) return {};
    double r_max = 0;
    for (const Sample& s : trace.samples) r_max = std::max(r_max, s.animations[animation].tick);
    std::vector<double> rs;
    for (double c = 0; c <= count && c * length <= r_max; ++c) rs.push_back(c * length);
    std::vector<double> bounds = global_ticks(trace, animation, rs);
    if (trace.samples.back().animations[animation].running) bounds.push_back(trace.samples.back().tick);
    std::vector<Span> out;
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
        if (bounds[k + 1] > bounds[k] + 1e-7) out.push_back({bounds[k], bounds[k + 1]});
    }
    return out;
}

std::vector<Start> starts(const rt::Program& program, const Trace& trace) {
    std::vector<Start> out;
    const auto& ss = trace.samples;
    for (std::size_t i = 1; i < ss.size(); ++i) {
        std::vector<bool> began(program.animation_count(), false);
        for (std::uint32_t a = 0; a < program.animation_count(); ++a) {
            const rt::AnimationState& now = ss[i].animations[a];
            const rt::AnimationState& before = ss[i - 1].animations[a];
            const bool restarted = now.scheduled && (now.tick < before.tick - eps || (before.finished && !now.finished));
            if (!((now.scheduled && !before.scheduled && !before.finished) || restarted)) continue;
            began[a] = true;
            const std::int32_t parent = anim(program, a).parent();
            if (parent >= 0 && began[static_cast<std::size_t>(parent)]) continue;
            const double since = now.running ? now.tick - (restarted ? 0 : before.tick) : 0;
            out.push_back({std::clamp(ss[i].tick - since, ss[i - 1].tick, ss[i].tick), a});
        }
    }
    return out;
}

double default_end(const rt::Program& program, std::span<const InputEventAt> events, double cap) {
    auto player = rt::Player::create(program);
    if (!player) return 1;
    const fb::Document& d = program.document();
    double end = events.empty() ? 0 : events.back().tick;
    double horizon = end;  // a sensor may still arm until then
    for (std::uint32_t s = 0; s < program.sensor_count(); ++s) {
        horizon = std::max(horizon, static_cast<double>(d.delay()) + d.sensors()->Get(s)->delay());
    }
    std::vector<double> length(program.animation_count());
    std::vector<bool> endless(program.animation_count());
    for (std::uint32_t a = 0; a < program.animation_count(); ++a) {
        length[a] = animation_length(program, a);
        endless[a] = std::isinf(pass_count(anim(program, a), length[a]));
    }
    std::size_t next = 0;
    for (double g = 0; g <= cap; ++g) {
        while (next < events.size() && events[next].tick <= g) {
            player->advance_ticks(events[next].tick - player->tick());
            player->post(events[next].event, events[next].target);
            ++next;
        }
        player->advance_ticks(g - player->tick());
        bool pending = false;
        for (std::uint32_t a = 0; a < program.animation_count(); ++a) {
            const rt::AnimationState& st = player->animation(a);
            const fb::Animation& fa = anim(program, a);
            const double cycle = length[a] * (fa.rloop() ? 2 : 1);
            if (st.running) {
                const double origin = g - st.tick;  // where its relative tick 0 lies
                end = std::max(end, origin + (endless[a] ? 2 * cycle : pass_count(fa, length[a]) * length[a]));
            }
            if (!endless[a] && st.scheduled && !st.finished) pending = true;
        }
        if (!pending && g > std::max(end, horizon)) break;
    }
    return std::min(end, cap);
}

}  // namespace hsfanim::tool::plot
