// What the fuzz targets of the XML front end share: the walk over a
// diagnostic list and the check that output is printable.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string_view>

#include "fuzz_check.h"
#include "hsfanim/diag/diagnostic.h"
#include "hsfanim/diag/sink.h"

namespace hsfanim::fuzz {

// A location must point into the text it names: at most one past its end.
inline void check_location(const diag::Location& where, std::size_t size) {
    if (!where.known) return;
    HSFANIM_FUZZ_CHECK(where.offset <= size);
    if (where.source) HSFANIM_FUZZ_CHECK(where.source->text().size() == size);
}

inline void check_diagnostics(const diag::DiagnosticSink& sink, std::size_t size) {
    std::size_t errors = 0;
    for (const diag::Diagnostic& d : sink.diagnostics()) {
        check_location(d.location, size);
        for (const diag::Note& n : d.notes) check_location(n.location, size);
        HSFANIM_FUZZ_CHECK(d.repeats >= 1);
        if (d.severity == diag::Severity::error) errors += d.repeats;
    }
    // Counts include folded and dropped diagnostics, so they bound what is kept.
    HSFANIM_FUZZ_CHECK(sink.errors() >= errors);
}

// No raw C0 (but TAB and LF), DEL or UTF-8-encoded C1 byte may reach a terminal.
inline bool printable_output(std::string_view out) {
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto c = static_cast<unsigned char>(out[i]);
        if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) return false;
        if (c == 0xC2 && i + 1 < out.size()) {
            const auto next = static_cast<unsigned char>(out[i + 1]);
            if (next >= 0x80 && next <= 0x9F) return false;
        }
    }
    return true;
}

}  // namespace hsfanim::fuzz
