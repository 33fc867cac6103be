// StreamedKeys (validator/src/check/streamed_keys.cpp): judging keys while
// the document is read, and freeing them, reports exactly what checking the
// whole model reports: for every file of the corpus, under sink options that
// make the order of reports matter (folding, a cap), and for the layouts that
// need what the streamed rules keep (a Timeline after its interpolators).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/streamed_keys.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/model/load.h"
#include "lint_string.h"

namespace {

namespace fs = std::filesystem;
using namespace hsfanim;
using hsfanim::test::one_animation;

// Counts what the reader handed over, and what it let go.
struct Counting final : model::KeyConsumer {
    check::StreamedKeys inner;
    std::size_t taken = 0, kept = 0;
    std::size_t timelines_taken = 0;
    bool take(const model::Document& doc, const model::Animation& owner, const model::Interpolator& ip) override {
        const bool t = inner.take(doc, owner, ip);
        (t ? taken : kept) += 1;
        return t;
    }
    bool take(const model::Document& doc, const model::Animation& owner, const model::Timeline& t) override {
        const bool took = inner.take(doc, owner, t);
        timelines_taken += took ? 1 : 0;
        return took;
    }
};

struct Run {
    std::string report;  // every field of every diagnostic, and the sink's counts
    std::size_t taken = 0, kept = 0;
    std::size_t dropped_keys = 0;  // summed over the model's interpolators
    std::size_t dropped_entries = 0;  // and Timelines
    std::size_t timelines_taken = 0;
};

std::string describe(const diag::DiagnosticSink& sink) {
    std::ostringstream out;
    for (const diag::Diagnostic& d : sink.diagnostics()) {
        out << diag::info(d.code).id << ' ' << static_cast<int>(d.severity) << ' ' << d.location.known << ' '
            << d.location.offset << ' ' << d.location.has_column << ' ' << d.path << " x" << d.repeats << ": "
            << d.message << '\n';
        for (const diag::Note& n : d.notes) out << "  note " << n.location.offset << ": " << n.message << '\n';
    }
    out << "errors " << sink.errors() << " warnings " << sink.warnings() << " notes " << sink.notes()
        << " dropped " << sink.dropped() << '\n';
    return out.str();
}

void sum_dropped(const model::Animation& a, Run& run) {
    for (const model::Interpolator& ip : a.interpolators) run.dropped_keys += ip.dropped_keys;
    for (const model::Timeline& t : a.timelines) run.dropped_entries += t.dropped_entries;
    for (const model::Animation& c : a.children) sum_dropped(c, run);
}

Run lint(std::string_view xml, bool streamed, const diag::SinkOptions& sink_options) {
    diag::DiagnosticSink sink(sink_options);
    Counting consumer;
    model::LoadOptions load;
    check::CheckOptions options;
    if (streamed) {
        load.key_consumer = &consumer;
        options.streamed = &consumer.inner;
    }
    Run run;
    if (auto doc = model::load(xml, "t.xml", load, sink)) {
        (void)check::check(*doc, options, sink);
        for (const model::Animation& a : doc->animdef.animations) sum_dropped(a, run);
        for (const model::TargetObject& t : doc->animdef.target_objects) {
            for (const model::Animation& a : t.animations) sum_dropped(a, run);
        }
    }
    sink.finish();
    run.report = describe(sink);
    run.taken = consumer.taken;
    run.kept = consumer.kept;
    run.timelines_taken = consumer.timelines_taken;
    return run;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Sink options under which the order of reports shows: folding after one,
// and a cap that drops most of a file's findings.
std::vector<diag::SinkOptions> orders() {
    std::vector<diag::SinkOptions> out(3);
    out[1].fold_after = 1;
    out[2].max_issues = 2;
    return out;
}


}  // namespace

TEST_CASE("streamed keys: every corpus file reports the same as the whole model") {
    // Relative to the source root, where ctest runs every unit test (hsfanim_add_test).
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator("corpus")) {
        if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() > 100);
    std::size_t taken = 0, timelines = 0, with_findings = 0;
    for (const fs::path& f : files) {
        const std::string xml = read(f);
        for (const diag::SinkOptions& o : orders()) {
            const Run whole = lint(xml, false, o);
            const Run streamed = lint(xml, true, o);
            INFO(f.string(), " fold_after ", o.fold_after, " max_issues ", o.max_issues);
            CHECK(streamed.report == whole.report);
            CHECK(whole.dropped_keys == 0);
            CHECK(whole.dropped_entries == 0);
            taken += streamed.taken;
            timelines += streamed.timelines_taken;
            if (streamed.dropped_keys != 0 && whole.report.find("KEY") != std::string::npos) ++with_findings;
        }
    }
    // The corpus exercises the streamed path, findings included, not only the kept one.
    CHECK(taken > 100);
    // Few corpus Timelines are longer than what one keeps anyway: the cases below add some.
    CHECK(timelines > 0);
    CHECK(with_findings > 10);
}

TEST_CASE("streamed keys: every interpolator's keys are freed, the texts that name targets kept") {
    const std::string xml = one_animation(
        "<PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>\n"
        "    <SegSwitchInterpolator>SPATH:MODEL/a SPATH:MODEL/b</SegSwitchInterpolator>");
    const Run r = lint(xml, true, {});
    CHECK(r.taken == 2);
    CHECK(r.kept == 0);
    CHECK(r.dropped_keys == 4);
}

TEST_CASE("streamed keys: key targets resolve against names written after them") {
    // TOB:later is defined after the keys that name it; TOB:nowhere is not defined at all.
    const std::string xml =
        "<Animdef>\n  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <SegSwitchInterpolator>TOB:later TOB:nowhere</SegSwitchInterpolator>\n"
        "    <InstanceCreateInterpolator>\"TOB:later$$TOB:nowhere$$\" \"TOB:nowhere$$TOB:later$$\""
        "</InstanceCreateInterpolator>\n"
        "  </Animation>\n  <TargetObject Name=\"later\" Path=\"SPATH:MODEL/later\"/>\n</Animdef>\n";
    const Run whole = lint(xml, false, {});
    CHECK(whole.report.find("TOB_UNRESOLVED") != std::string::npos);
    const Run streamed = lint(xml, true, {});
    CHECK(streamed.dropped_keys == 4);
    CHECK(streamed.report == whole.report);
}

TEST_CASE("streamed keys: a Timeline after its interpolators still places KEYS_PAST_END") {
    // 4 keys on 2 ticks: keys 3 and 4 lie past the last tick; the Timeline comes last.
    const std::string xml =
        "<Animdef>\n  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\">\n"
        "    <PosInterpolator>[0 0 0] [1 1 1] [2 2 2] [3 3 3]</PosInterpolator>\n"
        "    <Timeline>0 10</Timeline>\n  </Animation>\n</Animdef>\n";
    const Run whole = lint(xml, false, {});
    const Run streamed = lint(xml, true, {});
    CHECK(whole.report.find("KEYS_PAST_END") != std::string::npos);
    CHECK(streamed.report == whole.report);
    CHECK(streamed.dropped_keys == 4);
    // And with the Timeline first, where only that one offset is kept.
    const std::string first = one_animation("<PosInterpolator>[0 0 0] [1 1 1] [2 2 2] [3 3 3]</PosInterpolator>");
    CHECK(lint(first, true, {}).report == lint(first, false, {}).report);
    CHECK(lint(first, false, {}).report.find("KEYS_PAST_END") != std::string::npos);
}

TEST_CASE("streamed keys: findings come back in the order the rules found them") {
    // Three identical findings then a fourth: folded into the third, as from the whole model.
    const std::string xml = one_animation(
        "<ColorInterpolator>[2 0 0] [2 0 0] [2 0 0] [2 0 0] [1 1 1 1] [l 0 0 0]</ColorInterpolator>",
        "<Timeline>0 1 2 3 4 5</Timeline>");
    for (const diag::SinkOptions& o : orders()) {
        const Run whole = lint(xml, false, o);
        CHECK(whole.report.find("KEY_COLOR_RANGE") != std::string::npos);
        CHECK(lint(xml, true, o).report == whole.report);
    }
}

TEST_CASE("streamed keys: drop_keys gives the keys' storage away and counts them") {
    model::Interpolator ip;
    ip.keys.resize(3);
    ip.numbers.resize(9);
    ip.key_extras.resize(1);
    CHECK(ip.key_count() == 3);
    model::Interpolator storage;
    storage.keys.resize(1);
    ip.drop_keys(storage);
    CHECK(ip.keys.capacity() == 0);
    CHECK(ip.numbers.capacity() == 0);
    CHECK(ip.key_extras.capacity() == 0);
    CHECK(ip.dropped_keys == 3);
    CHECK(ip.key_count() == 3);
    // The storage keeps the room, and nothing in it.
    CHECK(storage.keys.empty());
    CHECK(storage.keys.capacity() >= 3);
    CHECK(storage.numbers.capacity() >= 9);
    CHECK(storage.key_extras.empty());
}

TEST_CASE("streamed keys: a Timeline keeps its first and last ticks") {
    model::Timeline t;
    for (std::int64_t k = 0; k < 9; ++k) t.entries.push_back({static_cast<model::Offset>(k), 0, k * 10});
    t.entries[7].extra = 0;
    t.entry_modifiers.resize(1);
    t.drop_entries();
    CHECK(t.entries.size() == 1 + model::Timeline::kept_tail);
    CHECK(t.entry_modifiers.empty());
    CHECK(t.dropped_entries == 4);
    CHECK(t.entry_count() == 9);
    CHECK(t.tick_at(0) == 0);
    for (std::size_t i = 5; i < 9; ++i) CHECK(t.tick_at(i) == static_cast<std::int64_t>(i) * 10);
    CHECK(t.modifiers_of(t.entries[3]).empty());
}

TEST_CASE("streamed keys: tick findings and their notes come back from a long Timeline") {
    // Eight ticks, the fourth not increasing (a note points at the third), and one with 'f'
    // (not applicable to a Timeline entry); 8 keys, so T3 has nothing to say.
    const std::string xml = one_animation("<PosInterpolator>" + std::string(8 * 8, ' ') + "</PosInterpolator>",
                                 "<Timeline>0 1 2 2 [f 4] 5 6 7</Timeline>");
    std::string keys;
    for (int i = 0; i < 8; ++i) keys += "[0 0 0] ";
    const std::string doc = one_animation("<PosInterpolator>" + keys + "</PosInterpolator>",
                                 "<Timeline>0 1 2 2 [f 4] 5 6 7</Timeline>");
    const Run whole = lint(doc, false, {});
    CHECK(whole.report.find("TICK_NOT_INCREASING") != std::string::npos);
    CHECK(whole.report.find("note") != std::string::npos);
    CHECK(whole.report.find("MODIFIER_NOT_APPLICABLE") != std::string::npos);
    const Run streamed = lint(doc, true, {});
    CHECK(streamed.timelines_taken == 1);
    CHECK(streamed.dropped_entries == 3);
    CHECK(streamed.report == whole.report);
    CHECK(lint(xml, true, {}).report == lint(xml, false, {}).report);
}
