// What the fuzz targets that reach the runtime share: play an opened Program
// through every host entry point for a while and check that everything it
// reports is finite and in range, and that every `changed` bit a call
// reports is what comparing the whole state before and after the call gives
// (the player only compares what the call wrote). Bounded work per input
// whatever the file says (at most kMaxTargets targets and kMaxAnimations
// animations are driven and read), so that a large but valid file cannot
// time the fuzzer out.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"

namespace hsfanim::fuzz {

inline constexpr std::uint32_t kMaxTargets = 32;
inline constexpr std::uint32_t kMaxAnimations = 32;

inline bool finite3(const rt::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline void check_state(const rt::Program& program, const rt::Player& player) {
    HSFANIM_FUZZ_CHECK(std::isfinite(player.tick()));
    const std::uint32_t targets = player.target_count() < kMaxTargets ? player.target_count() : kMaxTargets;
    for (std::uint32_t t = 0; t < targets; ++t) {
        const rt::TargetState& s = player.target(t);
        HSFANIM_FUZZ_CHECK(finite3(s.translation) && finite3(s.scale));
        const rt::Quat& q = s.rotation;
        HSFANIM_FUZZ_CHECK(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w));
        for (float m : s.matrix.m) HSFANIM_FUZZ_CHECK(std::isfinite(m));
        HSFANIM_FUZZ_CHECK(std::isfinite(s.vertex_morph.weight) && std::isfinite(s.color_morph.weight));
        for (const rt::ColorState& c : player.colors(s)) HSFANIM_FUZZ_CHECK(finite3(c.rgb));
        for (const rt::TrailState& tr : player.trails(s)) {
            HSFANIM_FUZZ_CHECK(tr.first <= tr.last);
            const std::uint32_t n = tr.last - tr.first < 8 ? tr.last - tr.first : 8;
            for (std::uint32_t i = 0; i < n; ++i) HSFANIM_FUZZ_CHECK(finite3(player.trail_point(tr, i)));
        }
    }
    const std::uint32_t animations =
        program.animation_count() < kMaxAnimations ? program.animation_count() : kMaxAnimations;
    for (std::uint32_t a = 0; a < animations; ++a) {
        const rt::AnimationState& s = player.animation(a);
        HSFANIM_FUZZ_CHECK(std::isfinite(s.tick) && std::isfinite(s.position));
    }
    for (const rt::HostAction& action : player.actions()) {
        HSFANIM_FUZZ_CHECK(action.type_name != nullptr && action.value != nullptr && action.target_text != nullptr);
        HSFANIM_FUZZ_CHECK(std::isfinite(action.tick));
    }
}

/// The state a call may change, of the first kMaxTargets targets and
/// kMaxAnimations animations, copied before the call.
class Before {
public:
    explicit Before(const rt::Player& player) : camera_(player.camera()) {
        const std::uint32_t targets = player.target_count() < kMaxTargets ? player.target_count() : kMaxTargets;
        for (std::uint32_t t = 0; t < targets; ++t) {
            const rt::TargetState& s = player.target(t);
            targets_.push_back(s);
            colors_.emplace_back(player.colors(s).begin(), player.colors(s).end());
            trails_.emplace_back(player.trails(s).begin(), player.trails(s).end());
        }
        for (std::uint32_t a = 0; a < kMaxAnimations; ++a) animations_.push_back(player.animation(a));
    }

    /// Checks the `changed` bits the call that followed reported.
    void check(const rt::Player& player) const {
        for (std::uint32_t t = 0; t < targets_.size(); ++t) {
            const rt::TargetState& now = player.target(t);
            HSFANIM_FUZZ_CHECK(now.changed == changed(targets_[t], colors_[t], trails_[t], player, now));
        }
        for (std::uint32_t a = 0; a < animations_.size(); ++a) {
            const rt::AnimationState& was = animations_[a];
            const rt::AnimationState& now = player.animation(a);
            const bool differs = was.seg_switch != now.seg_switch ||
                                 std::memcmp(was.instance, now.instance, sizeof was.instance) != 0 ||
                                 was.running != now.running || was.finished != now.finished ||
                                 was.scheduled != now.scheduled;
            HSFANIM_FUZZ_CHECK(now.changed == differs);
        }
        const rt::CameraState& c = player.camera();
        const bool moved = !same(c.position, camera_.position) || !same(c.target, camera_.target) ||
                           !same(c.up, camera_.up) || c.field[0] != camera_.field[0] || c.field[1] != camera_.field[1];
        HSFANIM_FUZZ_CHECK(c.changed == moved);
    }

private:
    static bool same(const rt::Vec3& a, const rt::Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

    static std::uint32_t changed(const rt::TargetState& was, const std::vector<rt::ColorState>& colors,
                                 const std::vector<rt::TrailState>& trails, const rt::Player& player,
                                 const rt::TargetState& now) {
        std::uint32_t bits = 0;
        const auto set = [&](bool differs, std::uint32_t bit) { bits |= differs ? bit : 0U; };
        set(!same(was.translation, now.translation), rt::changed_translation);
        const rt::Quat &p = was.rotation, &q = now.rotation;
        set(p.x != q.x || p.y != q.y || p.z != q.z || p.w != q.w, rt::changed_rotation);
        set(!same(was.scale, now.scale), rt::changed_scale);
        set(std::memcmp(was.matrix.m, now.matrix.m, sizeof was.matrix.m) != 0, rt::changed_matrix);
        set(was.visible != now.visible, rt::changed_visible);
        set(was.attribute != now.attribute, rt::changed_attribute);
        set(was.segment != now.segment, rt::changed_segment);
        const auto morph = [](const rt::MorphState& a, const rt::MorphState& b) {
            return a.from != b.from || a.to != b.to || a.weight != b.weight;
        };
        set(morph(was.vertex_morph, now.vertex_morph), rt::changed_vertex_morph);
        set(morph(was.color_morph, now.color_morph), rt::changed_color_morph);
        const auto now_colors = player.colors(now);
        for (std::size_t k = 0; k < colors.size(); ++k) {
            set(!same(colors[k].rgb, now_colors[k].rgb) || colors[k].set != now_colors[k].set, rt::changed_color);
        }
        const auto now_trails = player.trails(now);
        for (std::size_t k = 0; k < trails.size(); ++k) {
            set(trails[k].first != now_trails[k].first || trails[k].last != now_trails[k].last, rt::changed_trail);
        }
        return bits;
    }

    rt::CameraState camera_;
    std::vector<rt::TargetState> targets_;
    std::vector<std::vector<rt::ColorState>> colors_;
    std::vector<std::vector<rt::TrailState>> trails_;
    std::vector<rt::AnimationState> animations_;
};

/// Runs `call` on the player and checks the `changed` bits it reports.
template <class Call>
void checked(rt::Player& player, Call call) {
    const Before before(player);
    call(player);
    before.check(player);
}

inline void play_and_check(const rt::Program& program) {
    auto player = rt::Player::create(program);
    HSFANIM_FUZZ_CHECK(player.has_value());
    const std::uint32_t targets = program.target_count() < kMaxTargets ? program.target_count() : kMaxTargets;
    const std::uint32_t animations =
        program.animation_count() < kMaxAnimations ? program.animation_count() : kMaxAnimations;
    const double steps[] = {0, 1, 0.5, 2.5, 7, 13, 40, 100, 1000, 1e6};
    for (std::size_t i = 0; i < sizeof steps / sizeof steps[0]; ++i) {
        checked(*player, [&](rt::Player& p) { p.advance_ticks(steps[i]); });
        check_state(program, *player);
        const auto event = static_cast<rt::InputEvent>(i % 3);
        for (std::uint32_t t = 0; t < targets; ++t) checked(*player, [&](rt::Player& p) { p.post(event, t); });
        for (std::uint32_t a = 0; a < animations && (i == 3 || i == 5 || i == 6 || i == 8); ++a) {
            checked(*player, [&](rt::Player& p) {
                if (i == 3) p.restart(a);
                if (i == 5) p.deactivate(a);
                if (i == 6) p.activate(a, a);
                if (i == 8) p.reset(a);
            });
        }
        player->clear_actions();
    }
    checked(*player, [](rt::Player& p) { p.seek(123.25); });
    check_state(program, *player);
    checked(*player, [](rt::Player& p) { p.advance(0.75); });  // seconds, through ticks_per_second
    check_state(program, *player);
}

}  // namespace hsfanim::fuzz
