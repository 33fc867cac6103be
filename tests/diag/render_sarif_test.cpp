#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/render.h"
#include "hsfanim/diag/sink.h"

using hsfanim::diag::Code;
using hsfanim::diag::DiagnosticSink;
using hsfanim::diag::FileReport;
using hsfanim::diag::info;
using hsfanim::diag::Location;
using hsfanim::diag::Offset;
using hsfanim::diag::render_sarif;
using hsfanim::diag::Severity;
using hsfanim::diag::SinkOptions;
using hsfanim::diag::SourceFile;
using hsfanim::diag::SourcePtr;
using nlohmann::json;

namespace {

constexpr std::string_view kDoor =
    "<Animdef>\n"
    "  <Animation Name=\"door\">\n"
    "    <Timeline>0 10 5 20</Timeline>\n"
    "    <QuatRotInterpolator>[0 0 0 2]</QuatRotInterpolator>\n"
    "  </Animation>\n"
    "</Animdef>\n";

SourcePtr make_source(std::string name, std::string_view text) {
    return std::make_shared<const SourceFile>(std::move(name), std::string(text));
}

Offset position_of(const SourcePtr& src, std::string_view needle) {
    const std::size_t at = src->text().find(needle);
    REQUIRE(at != std::string_view::npos);
    return static_cast<Offset>(at);
}

FileReport report_of(std::string name, const DiagnosticSink& sink) {
    return FileReport{std::move(name), sink.diagnostics(), sink.dropped(),
                      sink.errors(),   sink.warnings(),    sink.notes()};
}

json sarif_of(const std::vector<FileReport>& files) {
    return json::parse(render_sarif(files, "1.2.3"));
}

}  // namespace

TEST_CASE("a SARIF 2.1.0 log with one run of hsfanim") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")), {"5", "10"},
                "/Animdef/Animation[1]/Timeline")
        .note(Location::at(src, position_of(src, "10 5")), "previous tick here");
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, position_of(src, "[0 0 0 2]")), {"2"});
    sink.finish();
    const std::string text = render_sarif(std::vector{report_of("door.xml", sink)}, "1.2.3");
    CHECK(text.back() == '\n');
    const json log = json::parse(text);

    CHECK(log["$schema"] == "https://json.schemastore.org/sarif-2.1.0.json");
    CHECK(log["version"] == "2.1.0");
    REQUIRE(log["runs"].size() == 1);
    const json& run = log["runs"][0];
    CHECK(run["columnKind"] == "unicodeCodePoints");

    const json& driver = run["tool"]["driver"];
    CHECK(driver["name"] == "hsfanim");
    CHECK(driver["version"] == "1.2.3");
    CHECK_FALSE(driver.contains("informationUri"));
    // Rules in catalogue order: the timeline codes come before the key codes.
    REQUIRE(driver["rules"].size() == 2);
    const json& rule = driver["rules"][0];
    CHECK(rule["id"] == "TICK_NOT_INCREASING");
    CHECK(rule["shortDescription"]["text"] == info(Code::TICK_NOT_INCREASING).summary);
    CHECK(rule["fullDescription"]["text"] == info(Code::TICK_NOT_INCREASING).explanation);
    CHECK(rule["defaultConfiguration"]["level"] == "error");
    CHECK(driver["rules"][1]["id"] == "KEY_QUAT_NOT_UNIT");
    CHECK(driver["rules"][1]["defaultConfiguration"]["level"] == "warning");

    REQUIRE(run["artifacts"].size() == 1);
    CHECK(run["artifacts"][0]["location"]["uri"] == "door.xml");
    CHECK(run["artifacts"][0]["roles"] == json::array({"analysisTarget"}));

    REQUIRE(run["results"].size() == 2);
    const json& tick = run["results"][0];
    CHECK(tick["ruleId"] == "TICK_NOT_INCREASING");
    CHECK(tick["ruleIndex"] == 0);
    CHECK(tick["level"] == "error");
    CHECK(tick["message"]["text"] == "tick 5 does not come after tick 10");
    REQUIRE(tick["locations"].size() == 1);
    const json& physical = tick["locations"][0]["physicalLocation"];
    CHECK(physical["artifactLocation"]["uri"] == "door.xml");
    CHECK(physical["region"] == json{{"startLine", 3}, {"startColumn", 20}});
    CHECK(tick["locations"][0]["logicalLocations"] ==
          json::array(
              {{{"fullyQualifiedName", "/Animdef/Animation[1]/Timeline"}, {"kind", "element"}}}));
    REQUIRE(tick["relatedLocations"].size() == 1);
    const json& related = tick["relatedLocations"][0];
    CHECK(related["id"] == 1);
    CHECK(related["message"]["text"] == "previous tick here");
    CHECK(related["physicalLocation"]["region"] == json{{"startLine", 3}, {"startColumn", 17}});
    CHECK_FALSE(tick.contains("occurrenceCount"));
    CHECK_FALSE(tick.contains("properties"));

    const json& quat = run["results"][1];
    CHECK(quat["ruleId"] == "KEY_QUAT_NOT_UNIT");
    CHECK(quat["ruleIndex"] == 1);
    CHECK(quat["level"] == "warning");
    CHECK(quat["locations"][0]["physicalLocation"]["region"] ==
          json{{"startLine", 4}, {"startColumn", 26}});
    CHECK_FALSE(quat["locations"][0].contains("logicalLocations"));
    CHECK_FALSE(quat.contains("relatedLocations"));
}

TEST_CASE("SARIF levels follow the user overrides but rule defaults stay the catalogue ones") {
    const SourcePtr src = make_source("door.xml", kDoor);
    SinkOptions options;
    options.werror = true;
    options.overrides = {{Code::TICK_NOT_INCREASING, Severity::note}};
    DiagnosticSink sink(options);
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")),
                {"5", "10"});
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, position_of(src, "[0 0 0 2]")), {"2"});
    const json run = sarif_of({report_of("door.xml", sink)})["runs"][0];
    CHECK(run["results"][0]["level"] == "note");
    CHECK(run["results"][1]["level"] == "error");
    CHECK(run["tool"]["driver"]["rules"][0]["defaultConfiguration"]["level"] == "error");
    CHECK(run["tool"]["driver"]["rules"][1]["defaultConfiguration"]["level"] == "warning");
}

TEST_CASE("SARIF regions: no column, file-level, and no file at all") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    Location no_column = Location::at(src, position_of(src, "<QuatRot"));
    no_column.has_column = false;
    sink.report(Code::SCHEMA_INVALID, no_column, {"not expected"});
    sink.report(Code::IO_NOT_TEXT, Location::file(src), {"gzip data"});
    DiagnosticSink unread;
    unread.report(Code::IO_CANNOT_READ, Location{}, {"gone.xml", "No such file or directory"});
    DiagnosticSink usage;
    usage.report(Code::INTERNAL_ERROR, Location{}, {"no inputs"});
    const json run = sarif_of({report_of("door.xml", sink), report_of("gone.xml", unread),
                               report_of("", usage)})["runs"][0];
    REQUIRE(run["results"].size() == 4);

    const json& schema = run["results"][0]["locations"][0]["physicalLocation"];
    CHECK(schema["region"] == json{{"startLine", 4}});
    const json& file_level = run["results"][1]["locations"][0]["physicalLocation"];
    CHECK(file_level["artifactLocation"]["uri"] == "door.xml");
    CHECK_FALSE(file_level.contains("region"));
    // A file that could not be read is still named, from its report.
    const json& gone = run["results"][2]["locations"][0]["physicalLocation"];
    CHECK(gone == json{{"artifactLocation", {{"uri", "gone.xml"}}}});
    CHECK(run["results"][3]["locations"] == json::array());
    // Artifacts: the inputs that have a name.
    REQUIRE(run["artifacts"].size() == 2);
    CHECK(run["artifacts"][1]["location"]["uri"] == "gone.xml");
    CHECK(run["artifacts"][1]["properties"]["errors"] == 1);
}

TEST_CASE("SARIF: folded diagnostics carry occurrenceCount and properties.repeats") {
    const SourcePtr src = make_source("door.xml", kDoor);
    SinkOptions options;
    options.fold_after = 1;
    DiagnosticSink sink(options);
    for (const char* needle : {"10 5", "5 20", "20<"}) {
        sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, needle)),
                    {"5", "10"});
    }
    const json result = sarif_of({report_of("door.xml", sink)})["runs"][0]["results"][0];
    CHECK(result["occurrenceCount"] == 3);
    CHECK(result["properties"]["repeats"] == 3);
}

TEST_CASE("SARIF: each distinct code is one rule, shared by files") {
    const SourcePtr a = make_source("a.xml", kDoor);
    const SourcePtr b = make_source("b.xml", kDoor);
    DiagnosticSink sa;
    DiagnosticSink sb;
    sa.report(Code::KEY_QUAT_NOT_UNIT, Location::at(a, position_of(a, "[0 0 0 2]")), {"2"});
    sb.report(Code::KEY_QUAT_NOT_UNIT, Location::at(b, position_of(b, "[0 0 0 2]")), {"2"});
    sb.report(Code::TICK_NOT_INCREASING, Location::at(b, position_of(b, "5 20")), {"5", "10"});
    const json run = sarif_of({report_of("a.xml", sa), report_of("b.xml", sb)})["runs"][0];
    REQUIRE(run["tool"]["driver"]["rules"].size() == 2);
    CHECK(run["tool"]["driver"]["rules"][0]["id"] == "TICK_NOT_INCREASING");
    CHECK(run["tool"]["driver"]["rules"][1]["id"] == "KEY_QUAT_NOT_UNIT");
    REQUIRE(run["results"].size() == 3);
    CHECK(run["results"][0]["ruleIndex"] == 1);
    CHECK(run["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] ==
          "a.xml");
    CHECK(run["results"][1]["ruleIndex"] == 1);
    CHECK(run["results"][1]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] ==
          "b.xml");
    CHECK(run["results"][2]["ruleIndex"] == 0);
}

TEST_CASE("SARIF: no diagnostics still gives a run with an empty results array") {
    DiagnosticSink clean;
    const json run = sarif_of({report_of("ok.xml", clean)})["runs"][0];
    CHECK(run["results"] == json::array());
    CHECK(run["tool"]["driver"]["rules"] == json::array());
    CHECK(run["artifacts"][0]["location"]["uri"] == "ok.xml");
}

TEST_CASE("SARIF URIs are percent-encoded references") {
    const auto uri_of = [](std::string name) {
        DiagnosticSink sink;
        return sarif_of(
            {report_of(std::move(name), sink)})["runs"][0]["artifacts"][0]["location"]["uri"];
    };
    CHECK(uri_of("anims/door open.xml") == "anims/door%20open.xml");
    CHECK(uri_of("./a#1?.xml") == "./a%231%3F.xml");
    CHECK(uri_of("100%.xml") == "100%25.xml");
    CHECK(uri_of("c:door.xml") == "c%3Adoor.xml");
    CHECK(uri_of("T\xC3\xBCr.xml") == "T%C3%BCr.xml");
    CHECK(uri_of("<stdin>") == "%3Cstdin%3E");
    CHECK(uri_of("/abs/door.xml") == "file:///abs/door.xml");
}

TEST_CASE("SARIF logical locations name attributes as attributes") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::UNKNOWN_ATTRIBUTE, Location::at(src, position_of(src, "Name")),
                {"Name", "Animation", ""}, "/Animdef/Animation[1]/@Name");
    const json result = sarif_of({report_of("door.xml", sink)})["runs"][0]["results"][0];
    CHECK(result["locations"][0]["logicalLocations"][0] ==
          json{{"fullyQualifiedName", "/Animdef/Animation[1]/@Name"}, {"kind", "attribute"}});
}

TEST_CASE("SARIF related locations stay distinct even when two notes are identical") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::NAME_DUPLICATE, Location::at(src, position_of(src, "Name")),
                {"animation", "door"})
        .note(Location::at(src, position_of(src, "<Animation")), "also here")
        .note(Location::at(src, position_of(src, "<Animation")), "also here");
    const json related =
        sarif_of({report_of("door.xml", sink)})["runs"][0]["results"][0]["relatedLocations"];
    REQUIRE(related.size() == 2);
    CHECK(related[0]["id"] == 1);
    CHECK(related[1]["id"] == 2);
    CHECK(related[0]["physicalLocation"] == related[1]["physicalLocation"]);
}
