// Test helper: an XML document compiled in memory the way `hsfanim compile`
// does (load, check, lower), opened as a runtime Program and played.
#pragma once

#include <doctest/doctest.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"

namespace rt_test {

inline std::vector<std::uint8_t> compile(std::string_view xml) {
    hsfanim::diag::DiagnosticSink sink(hsfanim::diag::SinkOptions{});
    std::optional<std::vector<std::uint8_t>> out;
    if (auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink)) {
        (void)hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink);
        if (!sink.has_errors()) {
            out = hsfanim::lower::lower(*doc, hsfanim::check::resolve(*doc), hsfanim::lower::LowerOptions{}, sink);
        }
    }
    REQUIRE(out.has_value());
    return *out;
}

/// A compiled document with its program and a player at tick 0.
struct Played {
    std::vector<std::uint8_t> bytes;
    std::optional<hsfanim::rt::Program> program;
    std::optional<hsfanim::rt::Player> player;

    explicit Played(std::string_view xml) : bytes(compile(xml)) {
        hsfanim::rt::Error e;
        program = hsfanim::rt::Program::open(bytes.data(), bytes.size(), &e);
        REQUIRE_MESSAGE(program.has_value(), e.message);
        player = hsfanim::rt::Player::create(*program);
        REQUIRE(player.has_value());
    }
    Played(const Played&) = delete;
    Played& operator=(const Played&) = delete;

    hsfanim::rt::Player& operator*() { return *player; }
    hsfanim::rt::Player* operator->() { return &*player; }
};

/// The angle of a rotation about +z, in degrees (signed by the z component).
inline double z_degrees(const hsfanim::rt::Quat& q) {
    const double a = hsfanim::rt::angle_degrees(q);
    return q.z < 0 ? -a : a;
}

}  // namespace rt_test
