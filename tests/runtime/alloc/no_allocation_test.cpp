// runtime-min allocates nothing while it plays: the global operator new is
// replaced by a counting one (this executable only), and thousands of frames,
// seeks, events and controls must not call it.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../rt_compile.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* counted(std::size_t n) {
    if (counting.load()) allocations.fetch_add(1);
    void* p = std::malloc(n == 0 ? 1 : n);
    if (p == nullptr) std::abort();
    return p;
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {
const char* kDoc =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"30\">\n"
        "<TargetObject Name=\"d\" Path=\"SPATH:MODEL/door\" Pivot=\"1 0 0\"/>\n"
        "<Animation Name=\"a\" Target=\"TOB:d\" Loop=\"1\" RLoop=\"1\" AccelTime=\"3\" DecelTime=\"3\">"
        "<Timeline>0 [ea 10] 20 40</Timeline>"
        "<PosInterpolator Name=\"p\" FollowPath=\"1\">[b 0 0 0] [b 1 2 3] [[t 0.5 0 0] 4 5 6] [0 0 0]</PosInterpolator>"
        "<QuatRotInterpolator Name=\"q\">[0 0 0 1] [b 0 0 1 0] [[es 2] 0 1 0 0] [0 0 0 1]</QuatRotInterpolator>"
        "<ColorInterpolator Name=\"c\">[0 0 0] [1 1 1] [0 1 0] [1 0 0]</ColorInterpolator>"
        "<TrailInterpolator Name=\"t\">[0 0 0] [1 1 1] [2 0 0] [3 3 3]</TrailInterpolator>"
        "<SegSwitchInterpolator Name=\"s\">\"SPATH:MODEL/door\" \"SPATH:MODEL/x\"</SegSwitchInterpolator>"
        "<VertexMorphInterpolator Name=\"m\">\"SPATH:0\" \"SPATH:1\" [d \"SPATH:2\"]</VertexMorphInterpolator>"
        "</Animation>\n"
        "<Animation Name=\"b\" Target=\"SPATH:MODEL/lid\" Active=\"0\"><Timeline>0 10</Timeline>"
        "<AxisRotInterpolator Name=\"r\">0 90</AxisRotInterpolator></Animation>\n"
        "<Sensor Name=\"s\"><Condition Target=\"TOB:d\" Event=\"ONLCLICK\"/>"
        "<Action Target=\"ANIM:b\" Type=\"RESTART\"/><Action Type=\"INFOTEXT\" Value=\"hi\" Delay=\"2\"/>"
        "<Action Type=\"DOACTION\" Value=\"x\"/></Sensor>\n"
        "<Sensor Name=\"f\"><Condition Target=\"ANIM:b\" Event=\"ONANIMFINISHED\"/>"
        "<Action Target=\"ANIM:b\" Type=\"ACTIVATE\" Value=\"5\"/></Sensor>\n"
        "</Animdef>\n";

// Plays `player` for thousands of frames, seeks and controls; returns the
// allocations made meanwhile.
long play_counting(hsfanim::rt::Player& player) {
    double sink = 0;
    allocations = 0;
    counting = true;
    for (int frame = 0; frame < 5000; ++frame) {
        player.advance(1.0 / 60);
        if (frame % 97 == 0) player.post(hsfanim::rt::InputEvent::click, 0);
        if (frame % 500 == 0) player.clear_actions();
        for (std::uint32_t t = 0; t < player.target_count(); ++t) sink += player.target(t).matrix.m[12];
    }
    for (int s = 0; s < 200; ++s) player.seek(s * 7.5);
    player.deactivate(0);
    player.activate(0, 3);
    player.reset(1);
    player.restart(1);
    counting = false;
    CHECK(sink == sink);  // keeps the reads
    return allocations.load();
}
}  // namespace

TEST_CASE("rt: no allocation across thousands of frames, seeks, events and controls") {
    rt_test::Played p(kDoc);
    CHECK(play_counting(*p) == 0);
}

TEST_CASE("rt: no allocation playing quantized keys") {
    hsfanim::diag::DiagnosticSink sink(hsfanim::diag::SinkOptions{});
    auto doc = hsfanim::model::load(kDoc, "t.xml", hsfanim::model::LoadOptions{}, sink);
    REQUIRE(doc.has_value());
    (void)hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink);
    REQUIRE(!sink.has_errors());
    hsfanim::lower::LowerOptions options;
    options.quantize.enabled = true;
    options.quantize.bits = 11;
    options.quantize.even_if_larger = true;  // every Pos, QuatRot, Color, Trail and AxisRot track
    const auto bytes = hsfanim::lower::lower(*doc, hsfanim::check::resolve(*doc), options, sink);
    REQUIRE(bytes.has_value());
    hsfanim::rt::Error e;
    auto program = hsfanim::rt::Program::open(bytes->data(), bytes->size(), &e);
    REQUIRE_MESSAGE(program.has_value(), e.message);
    CHECK(program->minor_version() >= hsfanim::lower::format_minor_quantized);
    auto player = hsfanim::rt::Player::create(*program);
    REQUIRE(player.has_value());
    CHECK(play_counting(*player) == 0);
}
