// Invariant C1 (schema/hsfanim.fbs; reliability.md §7 B.7): what one Player
// holds. Buffers built by hand whose vectors are offsets to one shared table,
// so that a few MB name a million targets, animations, sensors, conditions,
// actions or sub-targets, and a few hundred KB hundreds of animations that
// each play the same hundreds of interpolators. Each count opens at its
// limit (rt::max_count, or rt::max_frame_count for animations, channels and
// segment-switch keys) and is refused one above it, with C1 named; the FlatBuffers
// verifier (size / 4 tables) passes every one of them, and before C1 the
// sums were taken in 32 bits by Player::create.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "sealed.h"

namespace rt = hsfanim::rt;
namespace fb = hsfanim::fb;

namespace {

using Builder = flatbuffers::FlatBufferBuilder;
template <class T>
using Offsets = std::vector<flatbuffers::Offset<T>>;

const fb::FormatVersion v1_2(1, 2);

constexpr std::uint32_t kMax = rt::max_count;
constexpr std::uint32_t kFrameMax = rt::max_frame_count;

std::string refusal(const std::vector<std::uint8_t>& bytes) {
    rt::Error e;
    if (rt::Program::open(bytes.data(), bytes.size(), &e)) return "opens";
    return std::string(rt::to_string(e.code)) + ": " + e.message;
}

void finish(Builder& b, fb::DocumentBuilder& db) {
    db.add_format_version(&v1_2);
    b.Finish(db.Finish(), fb::DocumentIdentifier());
}

// A document of these timelines, interpolators, animations and strings, sealed.
std::vector<std::uint8_t> played(Builder& b, const Offsets<fb::Timeline>& timelines,
                                 const Offsets<fb::Interpolator>& interpolators,
                                 const Offsets<fb::Animation>& animations,
                                 const Offsets<flatbuffers::String>& strings = {}) {
    const auto tlv = b.CreateVector(timelines);
    const auto ipv = b.CreateVector(interpolators);
    const auto av = b.CreateVector(animations);
    const auto sv = b.CreateVector(strings);
    fb::DocumentBuilder db(b);
    db.add_strings(sv);
    db.add_timelines(tlv);
    db.add_interpolators(ipv);
    db.add_animations(av);
    finish(b, db);
    return test_support::sealed(b);
}

// `animations` animations (one shared table) that each play the same
// `interpolators` interpolators (one shared table) of timeline 0.
std::vector<std::uint8_t> channels(std::uint32_t animations, std::uint32_t interpolators) {
    Builder b;
    const std::vector<std::uint32_t> ticks{0, 10};
    const Offsets<fb::Timeline> timelines{fb::CreateTimelineDirect(b, &ticks)};
    const std::vector<float> values{0, 0, 0, 1, 2, 3};
    const auto vv = b.CreateVector(values);
    fb::InterpolatorBuilder ib(b);
    ib.add_kind(fb::InterpolatorKind::Pos);
    ib.add_key_count(2);
    ib.add_values(vv);
    const Offsets<fb::Interpolator> ips(interpolators, ib.Finish());
    fb::AnimationBuilder ab(b);
    ab.add_timeline(0);
    ab.add_first_interpolator(0);
    ab.add_interpolator_count(interpolators);
    return played(b, timelines, ips, Offsets<fb::Animation>(animations, ab.Finish()));
}

// `n` targets (one shared table), with `subs` sub-targets (one shared table) in one vector.
std::vector<std::uint8_t> targets(std::uint32_t n, std::uint32_t subs) {
    Builder b;
    const Offsets<fb::SubTarget> st(subs, fb::CreateSubTarget(b));
    const auto sv = subs == 0 ? 0 : b.CreateVector(st);
    const Offsets<fb::Target> ts(n, fb::CreateTarget(b, fb::TargetKind::Spath, 0, 0, fb::CameraRole::None, 0,
                                                     nullptr, nullptr, nullptr, false, sv));
    const auto tv = b.CreateVector(ts);
    fb::DocumentBuilder db(b);
    db.add_targets(tv);
    finish(b, db);
    return test_support::sealed(b);
}

std::vector<std::uint8_t> animations(std::uint32_t n) {
    Builder b;
    const Offsets<fb::Animation> as(n, fb::AnimationBuilder(b).Finish());
    const auto av = b.CreateVector(as);
    fb::DocumentBuilder db(b);
    db.add_animations(av);
    finish(b, db);
    return test_support::sealed(b);
}

// `sensors` sensors, or one sensor of `conditions` conditions and `actions` actions.
std::vector<std::uint8_t> sensors(std::uint32_t sensors, std::uint32_t conditions, std::uint32_t actions) {
    Builder b;
    const Offsets<fb::Condition> cs(conditions, fb::CreateCondition(b, fb::Event::OnLClick));
    const Offsets<fb::Action> xs(actions, fb::CreateAction(b, fb::ActionType::Activate));
    const auto cv = b.CreateVector(cs);
    const auto xv = b.CreateVector(xs);
    const Offsets<fb::Sensor> ss(sensors, fb::CreateSensor(b, true, 0, cv, xv));
    const auto sv = b.CreateVector(ss);
    fb::DocumentBuilder db(b);
    db.add_sensors(sv);
    finish(b, db);
    return test_support::sealed(b);
}

// `animations` animations (one shared table) that each play the same
// SegSwitch interpolator of `keys` keys, each naming segment "MODEL/s".
std::vector<std::uint8_t> segment_switches(std::uint32_t animations, std::uint32_t keys) {
    Builder b;
    std::vector<std::uint32_t> ticks(keys);
    for (std::uint32_t i = 0; i < keys; ++i) ticks[i] = i;
    const Offsets<fb::Timeline> timelines{fb::CreateTimelineDirect(b, &ticks)};
    const std::vector<std::uint32_t> strings(keys, 0);
    const Offsets<flatbuffers::String> texts{b.CreateString("MODEL/s")};
    const auto sv = b.CreateVector(strings);
    const Offsets<fb::Interpolator> ips{fb::CreateInterpolator(b, fb::InterpolatorKind::SegSwitch, 0, keys, 1, 0, sv)};
    fb::AnimationBuilder ab(b);
    ab.add_timeline(0);
    ab.add_interpolator_count(1);
    return played(b, timelines, ips, Offsets<fb::Animation>(animations, ab.Finish()), texts);
}

// `n` targets of SPATH "MODEL/a", then `n` of "MODEL/a/b" (two shared
// tables), and a sensor whose OnLClick condition is on target 0 and whose
// action is "$hit".
std::vector<std::uint8_t> shared_paths(std::uint32_t n) {
    Builder b;
    const auto parent = fb::CreateTarget(b, fb::TargetKind::Spath, b.CreateString("MODEL/a"));
    const auto child = fb::CreateTarget(b, fb::TargetKind::Spath, b.CreateString("MODEL/a/b"));
    Offsets<fb::Target> ts(n, parent);
    ts.resize(2 * std::size_t{n}, child);
    const Offsets<fb::Condition> cs{fb::CreateCondition(b, fb::Event::OnLClick, fb::RefKind::Target, 0)};
    const Offsets<fb::Action> xs{fb::CreateAction(b, fb::ActionType::User, b.CreateString("$hit"))};
    const auto cv = b.CreateVector(cs);
    const auto xv = b.CreateVector(xs);
    const Offsets<fb::Sensor> ss{fb::CreateSensor(b, true, 0, cv, xv)};
    const auto tv = b.CreateVector(ts);
    const auto sv = b.CreateVector(ss);
    fb::DocumentBuilder db(b);
    db.add_targets(tv);
    db.add_sensors(sv);
    finish(b, db);
    return test_support::sealed(b);
}

void check_c1(const std::vector<std::uint8_t>& bytes, const std::string& counted, std::uint32_t limit = kMax) {
    CHECK(refusal(bytes) ==
          "invariant: C1: the program has " + counted + ", more than the " + std::to_string(limit) + " a player holds");
}

}  // namespace

TEST_CASE("count limits: rt::max_count is 2^20, rt::max_frame_count 2^17") {
    CHECK(kMax == 1048576);
    CHECK(kFrameMax == 131072);
}

TEST_CASE("count limits: animations that share their interpolators count every channel (C1)") {
    CHECK(refusal(channels(512, 256)) == "opens");
    check_c1(channels(513, 256), "131328 channels (interpolators of animations and instances)", kFrameMax);
    // 65537 x 65536 channels wrap a 32-bit sum to 65536: refused in 64 bits, before any pass walks them.
    check_c1(channels(65537, 65536), "4295032832 channels (interpolators of animations and instances)", kFrameMax);
}

TEST_CASE("count limits: a player of the most channels a program may have") {
    const std::vector<std::uint8_t> bytes = channels(512, 256);
    rt::Error e;
    const auto program = rt::Program::open(bytes.data(), bytes.size(), &e);
    REQUIRE(program);
    auto player = rt::Player::create(*program);
    REQUIRE(player);
    player->advance_ticks(5);
    for (const std::uint32_t a : {0U, 511U}) {
        CHECK(player->animation(a).running);
        CHECK(player->animation(a).position == doctest::Approx(5));
    }
}

TEST_CASE("count limits: targets and sub-targets (C1)") {
    CHECK(refusal(targets(kMax, 0)) == "opens");
    check_c1(targets(kMax + 1, 0), "1048577 targets");
    CHECK(refusal(targets(1, kMax)) == "opens");
    check_c1(targets(1, kMax + 1), "1048577 sub-targets");
}

TEST_CASE("count limits: animations (C1)") {
    CHECK(refusal(animations(kFrameMax)) == "opens");
    check_c1(animations(kFrameMax + 1), "131073 animations", kFrameMax);
}

TEST_CASE("count limits: sensors, conditions and actions (C1)") {
    CHECK(refusal(sensors(kMax, 0, 0)) == "opens");
    check_c1(sensors(kMax + 1, 0, 0), "1048577 sensors");
    CHECK(refusal(sensors(1, kMax, kMax)) == "opens");
    check_c1(sensors(1, kMax + 1, 1), "1048577 conditions");
    check_c1(sensors(1, 1, kMax + 1), "1048577 actions");
}

TEST_CASE("count limits: the keys of SegSwitch channels, which each frame walks, are counted (C1)") {
    CHECK(refusal(segment_switches(512, 256)) == "opens");
    check_c1(segment_switches(512, 257), "131584 segment-switch keys (of SegSwitch channels)", kFrameMax);
}

TEST_CASE("count limits: a player of many targets that share SPATHs, clicked") {
    // 2^16 targets of one SPATH and 2^16 below it: as (target, covering
    // target) pairs, 2^32 of them, which Player::create used to build.
    const std::uint32_t n = 1U << 16;
    const std::vector<std::uint8_t> bytes = shared_paths(n);
    rt::Error e;
    const auto program = rt::Program::open(bytes.data(), bytes.size(), &e);
    REQUIRE(program);
    auto player = rt::Player::create(*program);
    REQUIRE(player);
    // A target of the same SPATH as the condition's is not covered by it; one below is.
    player->post(rt::InputEvent::click, 1);
    CHECK(player->actions().empty());
    player->post(rt::InputEvent::click, 2 * n - 1);
    REQUIRE(player->actions().size() == 1);
    CHECK(std::string(player->actions()[0].type_name) == "$hit");
    player->clear_actions();
    player->post(rt::InputEvent::click, 0);
    CHECK(player->actions().size() == 1);
}
