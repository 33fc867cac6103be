// Lowering: a checked document model in, the compiled binary (.hsfa) out.
//
// This is the only code that writes FlatBuffers (schema/hsfanim.fbs). It lowers
// FROM the checker's resolution (check::resolve), so the compiler plays what
// the linter judged: hierarchical names, inherited parameters, enclosing
// TargetObjects and InstanceOf are taken from there, not worked out again.
//
// What it does, in order of the schema:
//   - targets: every TargetObject (document order), then every descriptor an
//     Animation (pre-order) or a Condition/Action (document order) names
//     that is not yet known, deduplicated by resolved descriptor (kind, and
//     the descriptor after its prefix, trimmed); TOB: follows the alias;
//   - the Timelines of the Animations that have one (instances point at
//     their source's), equal ones once, with entry modifiers resolved
//     against the Timeline's Modifiers;
//   - interpolators in animation pre-order, then document order, with key
//     modifiers resolved against the interpolator's Modifiers, quaternions,
//     axes and directions normalised, string keys put into the shared string
//     table, and keys_per_tick = m / n when m = k*n keys;
//   - animations in the resolver's pre-order; sensors with their conditions
//     (unknown events dropped) and actions (unknown types dropped, '$' types
//     kept as User).
//
// Output is deterministic: the same document gives the same bytes (a fixed
// order of creation, no pointers, hash order or time, defaults not written).
//
// Preconditions: `resolved` is check::resolve(doc), and `doc` passed
// check::check with no errors. If errors were downgraded or ignored by the
// user's options, lowering still never writes an invalid binary: where the
// document breaks an invariant of the format (ticks not increasing, key
// counts, arity, a zero quaternion, a value beyond the format's range ...)
// it reports the rule's code to `sink` and returns nullopt. Where the format
// has a documented fallback (an unresolved target is no target, an unknown
// event drops its condition), it uses it silently: the checker has spoken.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::lower {

/// The format version lowering writes (schema: Document.format_version).
inline constexpr std::uint16_t format_major = 1;
inline constexpr std::uint16_t format_minor = 0;

struct LowerOptions {
    // Nothing to choose yet: the exact float encoding is the only one. Lossy
    // quantization (--quantize, issue 3) will add its settings here.
};

/// Lowers `doc` to a finished, identifier-stamped ("HSFA") FlatBuffer
/// followed by its integrity trailer (hsfanim/rt/integrity.h): an .hsfa file.
/// Returns nullopt, having reported why, when the document cannot be
/// represented (see the preconditions above). Thread-safe: no shared state.
[[nodiscard]] std::optional<std::vector<std::uint8_t>> lower(const model::Document& doc,
                                                             const check::Resolved& resolved,
                                                             const LowerOptions& options,
                                                             diag::DiagnosticSink& sink);

}  // namespace hsfanim::lower
