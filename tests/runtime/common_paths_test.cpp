// The player's common paths (a linear Pos or Scale, a slerped QuatRot with
// no modifiers: state.h Path) against the general path on the same keys:
// the same values, bit for bit, at every frame. A channel takes the general
// path as soon as it has modifiers, so the reference is the same document
// with each key written as `[l ...]` (linear: the curve the common paths
// play), which must change nothing but the path.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "../fuzz/fuzz_play.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "rt_compile.h"

namespace rt = hsfanim::rt;

namespace {

// Five animations of three channels each on their own targets, keys from a
// fixed sequence: looping, ping-pong, once, two keys per tick, one key
// only; `linear_keys`: every key written as [l ...].
std::string rig(bool linear_keys) {
    std::uint64_t state = 3;
    const auto next = [&] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 40) / 16777216.0;  // [0, 1)
    };
    const auto key = [&](const std::string& values) { return linear_keys ? "[l " + values + "]" : "[" + values + "]"; };
    std::string xml = "<Animdef TicksPerSecond=\"30\">\n";
    for (int a = 0; a < 5; ++a) {
        xml += "<Animation Name=\"a" + std::to_string(a) + "\" Target=\"SPATH:MODEL/t" + std::to_string(a) +
               "\" Loop=\"" + (a == 2 ? "0" : "1") + "\" RLoop=\"" + (a == 1 ? "1" : "0") + "\"><Timeline>";
        const int ticks = 5 + a * 3;
        const int keys = a == 3 ? 2 * ticks : a == 4 ? 1 : ticks;
        int tick = 0;
        for (int k = 0; k < ticks; ++k, tick += 1 + static_cast<int>(next() * 5)) xml += (k ? " " : "") + std::to_string(tick);
        xml += "</Timeline><PosInterpolator>";
        for (int k = 0; k < keys; ++k) {
            xml += key(std::to_string(next() * 20 - 10) + " " + std::to_string(next()) + " " + std::to_string(-next()));
        }
        xml += "</PosInterpolator><QuatRotInterpolator>";
        for (int k = 0; k < keys; ++k) {
            double q[4] = {next() - 0.5, next() - 0.5, next() - 0.5, next() - 0.5};
            if (k % 3 == 2) q[3] = -q[3];  // some turns the long way round: the sign fix
            const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            xml += key(std::to_string(q[0] / n) + " " + std::to_string(q[1] / n) + " " + std::to_string(q[2] / n) + " " +
                       std::to_string(q[3] / n));
        }
        xml += "</QuatRotInterpolator><ScaleInterpolator>";
        for (int k = 0; k < keys; ++k) xml += key(std::to_string(0.5 + next()) + " 1 " + std::to_string(1 + next()));
        xml += "</ScaleInterpolator></Animation>\n";
    }
    return xml + "</Animdef>\n";
}

bool same(const rt::TargetState& a, const rt::TargetState& b) {
    return a.translation.x == b.translation.x && a.translation.y == b.translation.y &&
           a.translation.z == b.translation.z && a.rotation.x == b.rotation.x && a.rotation.y == b.rotation.y &&
           a.rotation.z == b.rotation.z && a.rotation.w == b.rotation.w && a.scale.x == b.scale.x &&
           a.scale.y == b.scale.y && a.scale.z == b.scale.z && a.changed == b.changed;
}

}  // namespace

TEST_CASE("rt: the common paths play exactly what the general path plays") {
    rt_test::Played common(rig(false));
    rt_test::Played general(rig(true));
    // The reference really takes the general path: its interpolators have modifiers.
    for (const auto* ip : *general.program->document().interpolators()) REQUIRE(ip->modifiers() != nullptr);
    for (const auto* ip : *common.program->document().interpolators()) REQUIRE(ip->modifiers() == nullptr);
    std::uint64_t compared = 0;
    const auto compare = [&] {
        for (std::uint32_t t = 0; t < common->target_count(); ++t) {
            CHECK(same(common->target(t), general->target(t)));
            ++compared;
        }
    };
    // Frames of one tick (every frame on a key's tick or a third of the way),
    // of fractions of a tick, and seeks back and forth (segments re-entered
    // out of order).
    for (int frame = 0; frame < 200; ++frame) {
        const double ticks = frame % 50 < 25 ? 1.0 : 0.37;
        common->advance_ticks(ticks);
        general->advance_ticks(ticks);
        compare();
    }
    for (const double tick : {3.0, 41.5, 0.0, 17.25, 16.0, 250.0, 1e-10, 5.0 - 1e-10}) {
        common->seek(tick);
        general->seek(tick);
        compare();
        common->advance_ticks(1);
        general->advance_ticks(1);
        compare();
    }
    CHECK(compared > 600);
}

TEST_CASE("rt: changed bits when the common and the general path write one target in one call") {
    // Animation order decides who writes last (DECISIONS: animation order,
    // then document order); the general one first, then the common one, and
    // the other way round, on the same component and on others, with a
    // colour (a general channel that writes no pose) beside them.
    const std::string common = "<PosInterpolator>[0 0 0] [4 0 0] [4 0 0] [0 0 0]</PosInterpolator>"
                               "<QuatRotInterpolator>[0 0 0 1] [0 0 1 0] [0 1 0 0] [0 0 0 1]</QuatRotInterpolator>";
    const std::string general = "<PosInterpolator>[l 0 0 0] [l 4 0 0] [l 0 0 0] [l 0 0 0]</PosInterpolator>"
                                "<ColorInterpolator Type=\"diffuse\">[1 0 0] [0 1 0] [0 1 0] [0 0 1]</ColorInterpolator>";
    for (const bool general_first : {true, false}) {
        const std::string& a = general_first ? general : common;
        const std::string& b = general_first ? common : general;
        const std::string xml = "<Animdef TicksPerSecond=\"4\">"
                                "<Animation Name=\"a\" Target=\"SPATH:MODEL/t\" Loop=\"1\"><Timeline>0 2 3 6</Timeline>" +
                                a + "</Animation><Animation Name=\"b\" Target=\"SPATH:MODEL/t\" Loop=\"1\" Delay=\"1\">"
                                    "<Timeline>0 1 3 4</Timeline>" + b + "</Animation></Animdef>";
        rt_test::Played played(xml);
        hsfanim::fuzz::play_and_check(*played.program);  // traps on a changed bit a full comparison disagrees with
        for (int frame = 0; frame < 40; ++frame) {
            const hsfanim::fuzz::Before before(*played);
            played->advance_ticks(frame % 3 == 0 ? 1 : 0.5);
            before.check(*played);
        }
    }
}
