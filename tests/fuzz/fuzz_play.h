// What the fuzz targets that reach the runtime share: play an opened Program
// through every host entry point for a while and check that everything it
// reports is finite and in range. Bounded work per input whatever the file
// says (at most kMaxTargets targets and kMaxAnimations animations are driven
// and read), so that a large but valid file cannot time the fuzzer out.
#pragma once

#include <cmath>
#include <cstdint>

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

inline void play_and_check(const rt::Program& program) {
    auto player = rt::Player::create(program);
    HSFANIM_FUZZ_CHECK(player.has_value());
    const std::uint32_t targets = program.target_count() < kMaxTargets ? program.target_count() : kMaxTargets;
    const std::uint32_t animations =
        program.animation_count() < kMaxAnimations ? program.animation_count() : kMaxAnimations;
    const double steps[] = {0, 1, 0.5, 2.5, 7, 13, 40, 100, 1000, 1e6};
    for (std::size_t i = 0; i < sizeof steps / sizeof steps[0]; ++i) {
        player->advance_ticks(steps[i]);
        check_state(program, *player);
        const auto event = static_cast<rt::InputEvent>(i % 3);
        for (std::uint32_t t = 0; t < targets; ++t) player->post(event, t);
        if (i == 3) {
            for (std::uint32_t a = 0; a < animations; ++a) player->restart(a);
        } else if (i == 5) {
            for (std::uint32_t a = 0; a < animations; ++a) player->deactivate(a);
        } else if (i == 6) {
            for (std::uint32_t a = 0; a < animations; ++a) player->activate(a, a);
        } else if (i == 8) {
            for (std::uint32_t a = 0; a < animations; ++a) player->reset(a);
        }
        player->clear_actions();
    }
    player->seek(123.25);
    check_state(program, *player);
    player->advance(0.75);  // seconds, through ticks_per_second
    check_state(program, *player);
}

}  // namespace hsfanim::fuzz
