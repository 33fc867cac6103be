#include "hsfanim/diag/sink.h"

#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

using hsfanim::diag::Code;
using hsfanim::diag::DiagnosticSink;
using hsfanim::diag::Location;
using hsfanim::diag::Offset;
using hsfanim::diag::Phase;
using hsfanim::diag::Severity;
using hsfanim::diag::SinkOptions;
using hsfanim::diag::SourceFile;
using hsfanim::diag::SourcePtr;

namespace {

SourcePtr make_source() {
    return std::make_shared<const SourceFile>("door.xml",
                                              "<Animdef>\n"
                                              "  <Animation Name=\"door\">\n"
                                              "    <Timeline>0 10 5 20 15 30 25</Timeline>\n"
                                              "  </Animation>\n"
                                              "</Animdef>\n");
}

// Reports one "tick 5 does not come after tick 10" at `at`.
void report_tick(DiagnosticSink& sink, const SourcePtr& src, Offset at, std::string later = "5",
                 std::string earlier = "10") {
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, at),
                {std::move(later), std::move(earlier)}, "/Animdef/Animation[1]/Timeline");
}

}  // namespace

TEST_CASE("report formats the catalogue message and keeps the location and path") {
    const SourcePtr src = make_source();
    DiagnosticSink sink;
    auto r = sink.report(Code::TICK_NOT_INCREASING, Location::at(src, 52), {"5", "10"},
                         "/Animdef/Animation[1]/Timeline");
    CHECK(r.kept());
    REQUIRE(sink.diagnostics().size() == 1);
    const auto& d = sink.diagnostics()[0];
    CHECK(d.code == Code::TICK_NOT_INCREASING);
    CHECK(d.id() == "TICK_NOT_INCREASING");
    CHECK(d.severity == Severity::error);
    CHECK(d.message == "tick 5 does not come after tick 10");
    CHECK(d.path == "/Animdef/Animation[1]/Timeline");
    CHECK(d.location.source == src);
    CHECK(d.location.offset == 52);
    CHECK(d.location.known);
    CHECK(d.repeats == 1);
    CHECK(sink.errors() == 1);
    CHECK(sink.warnings() == 0);
    CHECK(sink.has_errors());
    CHECK(sink.saw_phase(Phase::semantic));
    CHECK_FALSE(sink.saw_phase(Phase::xml));
}

TEST_CASE("notes attach to the diagnostic just reported") {
    const SourcePtr src = make_source();
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, 52), {"5", "10"})
        .note(Location::at(src, 49), "previous tick here")
        .note(Location::file(src), "second note");
    REQUIRE(sink.diagnostics().size() == 1);
    const auto& notes = sink.diagnostics()[0].notes;
    REQUIRE(notes.size() == 2);
    CHECK(notes[0].message == "previous tick here");
    CHECK(notes[0].location.offset == 49);
    CHECK(notes[1].message == "second note");
    CHECK_FALSE(notes[1].location.known);
}

TEST_CASE("a template/argument mismatch keeps the template visible") {
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, {}, {"5"});
    REQUIRE(sink.diagnostics().size() == 1);
    CHECK(sink.diagnostics()[0].message == "tick {} does not come after tick {} <?>");
}

TEST_CASE("identical findings fold after fold_after") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.fold_after = 2;
    DiagnosticSink sink(options);
    for (Offset at : {Offset{52}, Offset{57}, Offset{62}, Offset{64}, Offset{66}})
        report_tick(sink, src, at);
    // A different message is a different finding.
    report_tick(sink, src, 70, "25", "30");

    REQUIRE(sink.diagnostics().size() == 3);
    CHECK(sink.diagnostics()[0].location.offset == 52);
    CHECK(sink.diagnostics()[0].repeats == 1);
    CHECK(sink.diagnostics()[1].location.offset == 57);
    CHECK(sink.diagnostics()[1].repeats == 4);
    CHECK(sink.diagnostics()[2].message == "tick 25 does not come after tick 30");
    CHECK(sink.diagnostics()[2].repeats == 1);
    CHECK(sink.errors() == 6);  // folded ones still count
    CHECK(sink.dropped() == 0);
}

TEST_CASE("a folded report is not kept, so its notes are discarded") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.fold_after = 1;
    DiagnosticSink sink(options);
    report_tick(sink, src, 52);
    auto folded = sink.report(Code::TICK_NOT_INCREASING, Location::at(src, 57), {"5", "10"});
    CHECK_FALSE(folded.kept());
    folded.note(Location::at(src, 49), "ignored");
    REQUIRE(sink.diagnostics().size() == 1);
    CHECK(sink.diagnostics()[0].repeats == 2);
    CHECK(sink.diagnostics()[0].notes.empty());
}

TEST_CASE("fold_after = 0 keeps every finding") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.fold_after = 0;
    DiagnosticSink sink(options);
    for (int i = 0; i < 5; ++i) report_tick(sink, src, 52);
    CHECK(sink.diagnostics().size() == 5);
    CHECK(sink.errors() == 5);
}

TEST_CASE("max_issues drops the rest and counts them") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.max_issues = 2;
    DiagnosticSink sink(options);
    report_tick(sink, src, 52, "5", "10");
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, 20), {"2"});
    report_tick(sink, src, 62, "15", "20");
    auto dropped = sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, 30), {"3"});
    CHECK_FALSE(dropped.kept());

    CHECK(sink.diagnostics().size() == 2);
    CHECK(sink.dropped() == 2);
    CHECK(sink.errors() == 2);  // dropped ones still count
    CHECK(sink.warnings() == 2);
}

TEST_CASE("over max_issues, a repeat of a kept finding folds instead of being dropped") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.max_issues = 1;
    options.fold_after = 1;
    DiagnosticSink sink(options);
    report_tick(sink, src, 52);
    report_tick(sink, src, 57);
    report_tick(sink, src, 62, "15", "20");
    REQUIRE(sink.diagnostics().size() == 1);
    CHECK(sink.diagnostics()[0].repeats == 2);
    CHECK(sink.dropped() == 1);
    CHECK(sink.errors() == 3);
}

TEST_CASE("ignored codes are neither kept nor counted, but their phase is seen") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.ignore = {Code::TICK_NOT_INCREASING};
    DiagnosticSink sink(options);
    CHECK(sink.ignored(Code::TICK_NOT_INCREASING));
    CHECK_FALSE(sink.ignored(Code::KEY_QUAT_NOT_UNIT));
    auto r = sink.report(Code::TICK_NOT_INCREASING, Location::at(src, 52), {"5", "10"});
    CHECK_FALSE(r.kept());
    CHECK(sink.diagnostics().empty());
    CHECK(sink.errors() == 0);
    CHECK_FALSE(sink.has_errors());
    CHECK(sink.saw_phase(Phase::semantic));
}

TEST_CASE("severity overrides") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.overrides = {{Code::KEY_QUAT_NOT_UNIT, Severity::error},
                         {Code::TICK_NOT_INCREASING, Severity::note}};
    DiagnosticSink sink(options);
    CHECK(sink.effective_severity(Code::KEY_QUAT_NOT_UNIT) == Severity::error);
    CHECK(sink.effective_severity(Code::TICK_NOT_INCREASING) == Severity::note);
    CHECK(sink.effective_severity(Code::UNKNOWN_ELEMENT) == Severity::warning);

    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, 20), {"2"});
    report_tick(sink, src, 52);
    REQUIRE(sink.diagnostics().size() == 2);
    CHECK(sink.diagnostics()[0].severity == Severity::error);
    CHECK(sink.diagnostics()[1].severity == Severity::note);
    CHECK(sink.errors() == 1);
    CHECK(sink.warnings() == 0);
    CHECK(sink.notes() == 1);
}

TEST_CASE("the last override of a code wins") {
    SinkOptions options;
    options.overrides = {{Code::KEY_QUAT_NOT_UNIT, Severity::error},
                         {Code::KEY_QUAT_NOT_UNIT, Severity::note}};
    const DiagnosticSink sink(options);
    CHECK(sink.effective_severity(Code::KEY_QUAT_NOT_UNIT) == Severity::note);
}

TEST_CASE("-Werror turns warnings into errors, and only warnings") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.werror = true;
    options.overrides = {{Code::UNKNOWN_ELEMENT, Severity::note}};
    DiagnosticSink sink(options);
    CHECK(sink.effective_severity(Code::KEY_QUAT_NOT_UNIT) == Severity::error);
    CHECK(sink.effective_severity(Code::TIMELINE_UNUSED) == Severity::note);
    CHECK(sink.effective_severity(Code::UNKNOWN_ELEMENT) == Severity::note);

    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, 20), {"2"});
    sink.report(Code::TIMELINE_UNUSED, Location::at(src, 40),
                {"QuatRotInterpolator", "2", "1", "3"});
    REQUIRE(sink.diagnostics().size() == 2);
    CHECK(sink.diagnostics()[0].severity == Severity::error);
    CHECK(sink.diagnostics()[1].severity == Severity::note);
    CHECK(sink.errors() == 1);
    CHECK(sink.warnings() == 0);
    CHECK(sink.notes() == 1);
}

TEST_CASE("finish sorts file-level diagnostics first, then by offset, stably") {
    const SourcePtr src = make_source();
    DiagnosticSink sink;
    report_tick(sink, src, 62, "15", "20");
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, 20), {"2"});
    sink.report(Code::TIMELINE_EMPTY, Location::file(src));
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, 20), {"3"});
    sink.report(Code::INTERNAL_ERROR, Location{}, {"boom"});
    sink.finish();

    const auto& ds = sink.diagnostics();
    REQUIRE(ds.size() == 5);
    CHECK(ds[0].code == Code::TIMELINE_EMPTY);
    CHECK(ds[1].code == Code::INTERNAL_ERROR);
    CHECK(ds[2].message == "quaternion has length 2; it is normalised when compiled");
    CHECK(ds[3].message == "quaternion has length 3; it is normalised when compiled");
    CHECK(ds[4].code == Code::TICK_NOT_INCREASING);
}

TEST_CASE("reports after finish start new folds") {
    const SourcePtr src = make_source();
    SinkOptions options;
    options.fold_after = 1;
    DiagnosticSink sink(options);
    report_tick(sink, src, 62);
    report_tick(sink, src, 52);
    sink.finish();
    report_tick(sink, src, 57);
    REQUIRE(sink.diagnostics().size() == 2);
    CHECK(sink.diagnostics()[0].repeats == 2);
    CHECK(sink.diagnostics()[1].repeats == 1);
    CHECK(sink.errors() == 3);
}
