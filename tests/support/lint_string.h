// Test support: lint an XML string under a fake name and render what was
// found, so tests can assert exact diagnostics, locations included.
#pragma once

#include <string>
#include <string_view>

#include "hsfanim/check/check.h"
#include "hsfanim/diag/sink.h"

namespace hsfanim::test {

struct LintRun {
    std::string text;  // every diagnostic rendered as text, no source lines, no colour
    std::size_t errors = 0, warnings = 0, notes = 0;
    bool loaded = false;  // the document was well-formed and a model was built
};

/// Loads `xml` as "t.xml", runs the checks, renders the diagnostics.
[[nodiscard]] LintRun lint(std::string_view xml, check::CheckOptions options = {},
                           diag::SinkOptions sink_options = {});

/// A document of one animation with a two-tick Timeline (or `timeline`),
/// then `body`: `body` is line 4 and starts at column 5.
[[nodiscard]] std::string one_animation(std::string_view body,
                                        std::string_view timeline = "<Timeline>0 10</Timeline>");

/// Only the diagnostics with `code`, rendered.
[[nodiscard]] std::string lint_code(std::string_view xml, std::string_view code,
                                    check::CheckOptions options = {});

}  // namespace hsfanim::test
