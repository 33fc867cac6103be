// Diagnostics: what was found, where, and how bad it is.
//
// Codes, phases, default severities and message templates all come from the
// one catalogue (catalogue.def); nothing else invents a code.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/source.h"

namespace hsfanim::diag {

enum class Severity : std::uint8_t { note, warning, error };

/// Where in the pipeline a diagnostic arises.
enum class Phase : std::uint8_t { io, xml, schema, semantic, limit, hoops, internal };

/// The stable codes. The enumerator name is the code users see
/// (`[TICK_NOT_INCREASING]`), so enumerators are never renamed or reused.
enum class Code : std::uint16_t {
#define HSFANIM_DIAG(id, phase, severity, message, summary, explanation) id,
#include "hsfanim/diag/catalogue.def"
#undef HSFANIM_DIAG
};

/// One catalogue entry.
struct CodeInfo {
    Code code;
    std::string_view id;           // "TICK_NOT_INCREASING"
    Phase phase;
    Severity severity;             // default severity
    std::string_view message;      // fmt template, arguments are strings: "{} after {}"
    std::string_view summary;      // one line: what the code means
    std::string_view explanation;  // why it matters and how to fix it
};

/// The whole catalogue, in declaration order.
[[nodiscard]] std::span<const CodeInfo> catalogue();
[[nodiscard]] const CodeInfo& info(Code code);
/// Looks a code up by its id; nullptr when unknown.
[[nodiscard]] const CodeInfo* find_code(std::string_view id);

[[nodiscard]] std::string_view to_string(Severity s);
[[nodiscard]] std::string_view to_string(Phase p);

/// A secondary location with its own message ("first defined here").
struct Note {
    Location location;
    std::string message;
};

struct Diagnostic {
    Code code{};
    Severity severity = Severity::error;  // after the user's overrides
    Location location;
    std::string message;    // fully formatted
    std::string path;       // structural path, e.g. /Animdef/Animation[2]/Timeline
    std::vector<Note> notes;
    std::uint32_t repeats = 1;  // identical findings folded into this one

    [[nodiscard]] std::string_view id() const { return info(code).id; }
};

/// Formats a catalogue template with string arguments; a template/argument
/// mismatch is a programming error and yields the template with "<?>".
[[nodiscard]] std::string format_message(std::string_view templ,
                                         std::span<const std::string> args);

}  // namespace hsfanim::diag
