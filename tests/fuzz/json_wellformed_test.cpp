// json_wellformed.h against nlohmann::json::accept, the check fuzz_lint made
// before: the same verdict on hand-picked corner cases and on random
// mutations of a real SARIF log.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/render.h"
#include "hsfanim/diag/sink.h"
#include "json_wellformed.h"

using hsfanim::fuzz::json_wellformed;

namespace {

bool agree(std::string_view text) { return json_wellformed(text) == nlohmann::json::accept(text); }

}  // namespace

TEST_CASE("json_wellformed: corner cases, with nlohmann::json::accept's verdicts") {
    const std::vector<std::string> cases = {
        "", " ", "null", " null ", "nul", "nulll", "true", "false", "tru", "0", "-0", "01", "-", "1.", "1.5",
        ".5", "1e5", "1E+5", "1e-5", "1e", "1e+", "-01", "2.0e10", "[]", "[ ]", "[1,]", "[,1]", "[1 2]",
        "[1,2]", "{}", "{ }", "{\"a\":1}", "{\"a\" : 1 , \"b\":[]}", "{\"a\"}", "{\"a\":}", "{a:1}",
        "{\"a\":1,}", "{1:1}", "[[[[]]]]", "[[[]]", "[]]", "\"\"", "\"a", "\"\\\"\"", "\"\\/\"", "\"\\x\"",
        "\"\\u0041\"", "\"\\u00g1\"", "\"\\u004\"", "\"\\ud83d\\ude00\"", "\"\\ud83d\"", "\"\\ude00\"",
        "\"\\ud83d\\u0041\"", "\"\\ud83dx\"", std::string("\"\x01\""), "\"\t\"", "\"\x7f\"",
        "\"\xc2\x80\"", "\"\xc1\xbf\"", "\"\xe0\x9f\xbf\"", "\"\xe0\xa0\x80\"", "\"\xed\xa0\x80\"",
        "\"\xed\x9f\xbf\"", "\"\xf0\x8f\xbf\xbf\"", "\"\xf0\x90\x80\x80\"", "\"\xf4\x90\x80\x80\"",
        "\"\xf4\x8f\xbf\xbf\"", "\"\xf5\x80\x80\x80\"", "\"\xff\"", "\"\xc2\"", "\"\xe2\x82\"",
        std::string("\"a\0\"", 4), "\r\n\t[1]\n", "\f[1]", "[1]x", "1 2",
        "{\"a\":{\"b\":{\"c\":[true,false,null,-1.5e-3]}}}"};
    for (const std::string& c : cases) {
        CAPTURE(c);
        CHECK(agree(c));
    }
    // Where they differ: nlohmann reads a NUL byte between tokens as the end
    // of the text; JSON has no such rule, and the reports never hold one.
    CHECK(nlohmann::json::accept(std::string("null\0x", 6)));
    CHECK_FALSE(json_wellformed(std::string("null\0x", 6)));
}

TEST_CASE("json_wellformed: random mutations of a SARIF log, with nlohmann::json::accept's verdicts") {
    auto source = std::make_shared<const hsfanim::diag::SourceFile>("door.xml", "<Animdef>\n  <Animation/>\n</Animdef>\n");
    hsfanim::diag::DiagnosticSink sink;
    sink.report(hsfanim::diag::Code::INTERNAL_ERROR, hsfanim::diag::Location::at(source, 12), {"quote \" \\ \x1b \xc3\xa9"});
    sink.finish();
    const hsfanim::diag::FileReport report{"door.xml", sink.diagnostics(), 0, sink.errors(), sink.warnings(), sink.notes()};
    const std::string log = hsfanim::diag::render_sarif({&report, 1}, "1.0");
    REQUIRE(json_wellformed(log));

    constexpr std::string_view kBytes = "{}[],:\"\\ \n0123456789-+.eEtrufalsn/bu\x01\x7f\xc2\x80\xe0\xed\xf0\xf4\xff";
    std::mt19937 rng(8259);
    int disagreements = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string text = log;
        for (int edits = 1 + static_cast<int>(rng() % 3); edits > 0; --edits) {
            const std::size_t at = rng() % text.size();
            const char byte = kBytes[rng() % kBytes.size()];
            switch (rng() % 3) {
                case 0: text[at] = byte; break;
                case 1: text.insert(at, 1, byte); break;
                default: text.erase(at, 1);
            }
        }
        if (!agree(text)) {
            ++disagreements;
            CAPTURE(text);
        }
    }
    CHECK(disagreements == 0);
}
