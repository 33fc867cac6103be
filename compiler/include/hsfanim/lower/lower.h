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
//     kept as User);
//   - with options.quantize, the eligible tracks' keys quantized
//     (quantize.cpp; QuantizeOptions below), where that makes them smaller.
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

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::lower {

/// The format version lowering writes (schema: Document.format_version): the
/// lowest minor whose features the file uses.
inline constexpr std::uint16_t format_major = 1;
inline constexpr std::uint16_t format_minor = 0;            // keys are floats or strings
inline constexpr std::uint16_t format_minor_quantized = 1;  // 1.1: some track is quantized
inline constexpr std::uint16_t format_minor_decimal = 2;    // 1.2: decimal keys or packed ticks

/// Lossy quantization of keys (`hsfanim compile --quantize`; the encoding is
/// schema/hsfanim.fbs's "Quantized keys"). Eligible tracks: Pos, Trail,
/// Scale, Color, AxisRot (each component over the track's own range) and
/// QuatRot (smallest-three); Matrix and string keys stay exact, and so do the
/// tracks whose playback does not stay near their keys' error: Pos tracks
/// that orient their target along the path (FollowPath, `f`, `fl`: the
/// orientation is the direction between nearby points, which a small
/// position error turns by degrees where keys are close together) and
/// QuatRot tracks with [es N] spins (the spin's axis comes from the
/// difference of two keys, divided by the sine of their angle).
///
/// The error of a track is measured by decoding every key with runtime-min's
/// decoder (rt::KeyReader, what plays) and comparing it with the exact float:
///   - vector kinds: the largest absolute difference of any one component of
///     any key, in the track's units (the document's units for Pos, Trail and
///     Scale, colour units for Color, degrees for AxisRot);
///   - QuatRot: the largest angle, in degrees, of the rotation between a
///     decoded key and its exact one.
/// The bound holds at keys; between keys a linear curve stays within it,
/// splines (b, t, squad) combine the keys' errors with their basis weights.
struct QuantizeOptions {
    bool enabled = false;
    /// The most bits per stored component, 1..16; quaternions use at most 15
    /// (a 48-bit record) and at least 2.
    unsigned bits = 16;
    /// Set: every quantized track keeps within this error (see above); each
    /// track gets the fewest bits (up to `bits`) that do, and stays exact when
    /// `bits` cannot. Unset: each track gets the fewest bits that are as
    /// accurate on it as `bits` bits (a constant track needs 1).
    std::optional<double> max_error;
    /// Quantize a track even when its quantized keys would not be smaller
    /// than its exact keys (for tests; the command never sets it).
    bool even_if_larger = false;
};

struct LowerOptions {
    QuantizeOptions quantize;
};

/// The bytes of an .hsfa file by what they hold; they add up to the file's
/// size. Strings count where they are first written (names of targets with
/// the targets); shared vtables where they are first written.
struct SectionSizes {
    std::size_t header = 0;   // root offset, identifier, the Document table, padding
    std::size_t strings = 0;  // Document name, version, vendor, file and Document.strings
    std::size_t targets = 0;
    std::size_t timelines = 0;
    std::size_t keys_exact = 0;      // Interpolator.values
    std::size_t keys_decimal = 0;    // Interpolator.dec_digits, dec_base, dec_bits, dec_keys
    std::size_t keys_quantized = 0;  // Interpolator.quant_min, quant_step, quant_keys
    std::size_t interpolators = 0;   // everything else of the interpolators
    std::size_t animations = 0;
    std::size_t sensors = 0;
    std::size_t trailer = 0;  // the integrity trailer

    [[nodiscard]] std::size_t total() const {
        return header + strings + targets + timelines + keys_exact + keys_decimal + keys_quantized + interpolators +
               animations + sensors + trailer;
    }
};

/// One track that quantization considered (an eligible interpolator).
struct TrackReport {
    enum class Outcome : std::uint8_t {
        quantized,
        over_error,       // exact: even the most bits allowed exceed max_error
        not_smaller,      // exact: quantized keys would not be smaller than the exact ones
        unrepresentable,  // exact: the range does not fit a float step
        follows_path,     // exact: a Pos track that orients its target along its path
        spins,            // exact: a QuatRot track with [es N] keys
    };
    std::uint32_t interpolator = 0;  // index into Document.interpolators
    std::string animation;           // the hierarchical name of the animation that owns it ("" unnamed)
    const char* kind = "";           // "Pos", "QuatRot", ...
    std::uint32_t keys = 0;
    Outcome outcome = Outcome::quantized;
    unsigned bits = 0;            // bits per stored component; 0 when kept exact
    double max_error = 0;         // the largest error of any key, decoded (0 when exact)
    std::size_t exact_bytes = 0;  // the key data stored exactly (decimal keys, else floats)
    std::size_t bytes = 0;        // the key data as written (== exact_bytes when exact)
};

/// What lowering wrote, for `hsfanim compile --stats`.
struct LowerReport {
    std::uint16_t format_minor = lower::format_minor;  // the minor written
    SectionSizes sections;
    std::vector<TrackReport> tracks;  // in interpolator order; empty without quantization
};

/// Lowers `doc` to a finished, identifier-stamped ("HSFA") FlatBuffer
/// followed by its integrity trailer (hsfanim/rt/integrity.h): an .hsfa file.
/// Returns nullopt, having reported why, when the document cannot be
/// represented (see the preconditions above). Thread-safe: no shared state.
/// With `report`, fills it in when lowering succeeds.
[[nodiscard]] std::optional<std::vector<std::uint8_t>> lower(const model::Document& doc,
                                                             const check::Resolved& resolved,
                                                             const LowerOptions& options,
                                                             diag::DiagnosticSink& sink,
                                                             LowerReport* report = nullptr);

}  // namespace hsfanim::lower
