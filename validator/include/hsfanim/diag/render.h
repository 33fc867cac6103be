// Rendering diagnostics: compiler-style text, JSON and SARIF 2.1.0.
#pragma once

#include <cstddef>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/diagnostic.h"

namespace hsfanim::diag {

/// The findings of one input, as the renderers take them.
struct FileReport {
    std::string name;                          // display name of the input
    std::span<const Diagnostic> diagnostics;   // sorted by position
    std::size_t dropped = 0;                   // not kept because of --max-issues
    std::size_t errors = 0, warnings = 0, notes = 0;  // counts incl. folded/dropped
};

struct TextStyle {
    bool color = false;        // ANSI colours (only on a terminal)
    bool show_source = true;   // the source line and a caret under the column
};

/// Text as compilers print it:
///
///   door.xml:12:7: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING]
///      12 |     0 10 5 20
///         |          ^
///   door.xml:12:5: note: previous tick here
///
/// Without a column the location is `file:line:` and no caret is drawn; a
/// folded diagnostic ends with "(and N more like this)". Control bytes in
/// messages and names (C0 but TAB/LF, DEL, C1) are printed escaped.
void render_text(std::ostream& out, const Diagnostic& d, const TextStyle& style);

/// One JSON document for all inputs; the schema is validator/report.schema.json.
[[nodiscard]] std::string render_json(std::span<const FileReport> files);

/// A SARIF 2.1.0 log with one run of the tool `hsfanim` at `tool_version`; rules
/// are the catalogue entries that occur, with their summaries.
[[nodiscard]] std::string render_sarif(std::span<const FileReport> files, std::string_view tool_version);

/// Replaces control characters (C0 except TAB and LF, DEL, and the UTF-8
/// encodings of C1) with \xNN / \u00NN escapes; keeps valid UTF-8 otherwise.
[[nodiscard]] std::string printable(std::string_view text);

}  // namespace hsfanim::diag
