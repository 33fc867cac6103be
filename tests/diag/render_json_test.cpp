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
using hsfanim::diag::Location;
using hsfanim::diag::Offset;
using hsfanim::diag::render_json;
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

// Keys of an object in document order.
std::vector<std::string> keys(const nlohmann::ordered_json& obj) {
    std::vector<std::string> out;
    for (const auto& [key, value] : obj.items()) out.push_back(key);
    return out;
}

}  // namespace

TEST_CASE("the JSON report, field by field") {
    const SourcePtr src = make_source("door.xml", kDoor);
    SinkOptions options;
    options.max_issues = 3;
    options.fold_after = 1;
    DiagnosticSink sink(options);
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")), {"5", "10"},
                "/Animdef/Animation[1]/Timeline")
        .note(Location::at(src, position_of(src, "10 5")), "previous tick here");
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "20<")), {"5", "10"});
    Location no_column = Location::at(src, position_of(src, "<QuatRot"));
    no_column.has_column = false;
    sink.report(Code::SCHEMA_INVALID, no_column, {"not expected"},
                "/Animdef/Animation[1]/QuatRotInterpolator");
    sink.report(Code::IO_NOT_TEXT, Location::file(src), {"gzip data"});
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, position_of(src, "[0 0 0 2]")),
                {"2"});  // dropped
    sink.finish();

    const FileReport file = report_of("door.xml", sink);
    const auto doc = json::parse(render_json({&file, 1}));

    CHECK(doc["version"] == 1);
    REQUIRE(doc["files"].size() == 1);
    const auto& f = doc["files"][0];
    CHECK(f["name"] == "door.xml");
    CHECK(f["errors"] == 4);
    CHECK(f["warnings"] == 1);
    CHECK(f["notes"] == 0);
    CHECK(f["dropped"] == 1);
    REQUIRE(f["diagnostics"].size() == 3);

    SUBCASE("a file-level diagnostic comes first, with null positions") {
        const auto& d = f["diagnostics"][0];
        CHECK(d["code"] == "IO_NOT_TEXT");
        CHECK(d["severity"] == "error");
        CHECK(d["phase"] == "io");
        CHECK(d["message"] == "input is not XML text (gzip data)");
        CHECK(d["line"].is_null());
        CHECK(d["column"].is_null());
        CHECK(d["offset"].is_null());
        CHECK(d["path"].is_null());
        CHECK(d["repeats"] == 1);
        CHECK(d["notes"] == json::array());
    }
    SUBCASE("a located diagnostic with a fold and a note") {
        const auto& d = f["diagnostics"][1];
        CHECK(d["code"] == "TICK_NOT_INCREASING");
        CHECK(d["severity"] == "error");
        CHECK(d["phase"] == "semantic");
        CHECK(d["message"] == "tick 5 does not come after tick 10");
        CHECK(d["line"] == 3);
        CHECK(d["column"] == 20);
        CHECK(d["offset"] == position_of(src, "5 20"));
        CHECK(d["path"] == "/Animdef/Animation[1]/Timeline");
        CHECK(d["repeats"] == 2);
        REQUIRE(d["notes"].size() == 1);
        CHECK(d["notes"][0] ==
              json{{"message", "previous tick here"}, {"line", 3}, {"column", 17}});
    }
    SUBCASE("a diagnostic without a column") {
        const auto& d = f["diagnostics"][2];
        CHECK(d["code"] == "SCHEMA_INVALID");
        CHECK(d["phase"] == "schema");
        CHECK(d["line"] == 4);
        CHECK(d["column"].is_null());
        CHECK(d["offset"] == position_of(src, "<QuatRot"));
        CHECK(d["path"] == "/Animdef/Animation[1]/QuatRotInterpolator");
    }
}

TEST_CASE("the JSON report keeps a stable key order") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")), {"5", "10"})
        .note(Location::at(src, position_of(src, "10 5")), "previous tick here");
    const FileReport file = report_of("door.xml", sink);
    const auto doc = nlohmann::ordered_json::parse(render_json({&file, 1}));
    CHECK(keys(doc) == std::vector<std::string>{"version", "files"});
    CHECK(keys(doc["files"][0]) == std::vector<std::string>{"name", "errors", "warnings", "notes",
                                                            "dropped", "diagnostics"});
    CHECK(keys(doc["files"][0]["diagnostics"][0]) ==
          std::vector<std::string>{"code", "severity", "phase", "message", "line", "column",
                                   "offset", "path", "repeats", "notes"});
    CHECK(keys(doc["files"][0]["diagnostics"][0]["notes"][0]) ==
          std::vector<std::string>{"message", "line", "column"});
}

TEST_CASE("the JSON report is pretty-printed with two spaces and ends with a newline") {
    DiagnosticSink sink;
    sink.report(Code::IO_CANNOT_READ, Location{}, {"gone.xml", "No such file or directory"});
    const FileReport file = report_of("gone.xml", sink);
    CHECK(render_json({&file, 1}) ==
          R"({
  "version": 1,
  "files": [
    {
      "name": "gone.xml",
      "errors": 1,
      "warnings": 0,
      "notes": 0,
      "dropped": 0,
      "diagnostics": [
        {
          "code": "IO_CANNOT_READ",
          "severity": "error",
          "phase": "io",
          "message": "cannot read 'gone.xml': No such file or directory",
          "line": null,
          "column": null,
          "offset": null,
          "path": null,
          "repeats": 1,
          "notes": []
        }
      ]
    }
  ]
}
)");
}

TEST_CASE("the JSON report lists every file, even clean ones, in order") {
    const SourcePtr src = make_source("b.xml", kDoor);
    DiagnosticSink clean;
    DiagnosticSink dirty;
    dirty.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, position_of(src, "[0 0 0 2]")), {"2"});
    const std::vector<FileReport> files{report_of("a.xml", clean), report_of("b.xml", dirty)};
    const auto doc = json::parse(render_json(files));
    REQUIRE(doc["files"].size() == 2);
    CHECK(doc["files"][0]["name"] == "a.xml");
    CHECK(doc["files"][0]["diagnostics"] == json::array());
    CHECK(doc["files"][1]["name"] == "b.xml");
    CHECK(doc["files"][1]["warnings"] == 1);
    CHECK(doc["files"][1]["diagnostics"][0]["severity"] == "warning");
    CHECK(doc["files"][1]["diagnostics"][0]["line"] == 4);
    CHECK(doc["files"][1]["diagnostics"][0]["column"] == 26);
}

TEST_CASE("no inputs: an empty list") {
    CHECK(json::parse(render_json({})) == json{{"version", 1}, {"files", json::array()}});
}

TEST_CASE("control characters are JSON-escaped and invalid UTF-8 becomes U+FFFD") {
    DiagnosticSink sink;
    sink.report(Code::INTERNAL_ERROR, Location{}, {"esc\x1b bad\xFF end"});
    const FileReport file = report_of("bad\xFEname.xml", sink);
    const std::string text = render_json({&file, 1});
    CHECK(text.find("\\u001b") != std::string::npos);
    const auto doc = json::parse(text);
    CHECK(doc["files"][0]["name"] == "bad\xEF\xBF\xBDname.xml");
    CHECK(doc["files"][0]["diagnostics"][0]["message"] ==
          "internal error: esc\x1b bad\xEF\xBF\xBD end");
}
