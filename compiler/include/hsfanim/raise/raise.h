// Raising: a verified compiled program (.hsfa) back to animation XML, the
// inverse of hsfanim::lower. `hsfanim decompile` is its command.
//
// What comes out: a complete UTF-8 document (XML declaration, 2-space
// indentation, one element per line; a Timeline's ticks and an
// interpolator's keys on the element's line, or wrapped onto lines of their
// own when long) which, checked and lowered with default options, gives the
// program's bytes again. The binary stores everything resolved, and the XML
// is written so that resolving it again gives the same values:
//   - TargetObjects for the leading targets that need one (a name, a pivot,
//     rotation, scale, collision flag or sub-targets, or no path), and as
//     many more as the order of first reference needs; every other target is
//     written as the descriptor of the first Animation, Condition or Action
//     that names it, so the compiler adds it at the same index;
//     TargetObjects of one descriptor alias the first named of them;
//   - animations nested as in the tree, each with its last name component;
//     Target and the playback parameters only where they differ from what
//     the animation would inherit (its parent's, or the default);
//   - instances as InstanceOf (a name that resolves to the source from the
//     instance's scope) without Timeline or interpolators;
//   - each non-instance animation's Timeline, equal ones again (the compiler
//     shares them); modifiers resolved per item in the binary are written on
//     the items, with what every item has in common as the Modifiers
//     attribute;
//   - string keys quoted, InstanceCreate's three fields joined with "$$";
//     morph names kept, the names of other interpolators (which the binary
//     drops) left out;
//   - floats in their shortest form that reads back, through the document
//     model's double, as the same float; integers exactly;
//   - numeric keys as rt::KeyReader (the player's decoder) reads them: a
//     quantized track (format 1.1, `compile --quantize`) is written with the
//     values it decodes to. XML has no quantized spelling, so such a track
//     lowers to an exact one that plays the same keys, not to these bytes;
//     Raised::decoded_tracks counts them.
// Strings are escaped for XML (& < > " always; TAB, LF, CR, DEL and the C1
// controls as character references, so no control character appears raw).
//
// What cannot be raised, and is refused with a one-line reason naming the
// table and index: a format minor version newer than runtime-min knows
// (its additions would be lost); text that XML 1.0 cannot carry (invalid
// UTF-8, NUL and the other C0 controls but TAB/LF/CR, U+FFFE, U+FFFF) and a
// string key holding '"'; and what lowering never produces from any
// document: values it does not write (a modifier the interpolator kind does
// not accept, TCB parameters on a key that is not 't', default-valued
// vectors, a present empty string), timelines, interpolators or strings out
// of first-use order or stored twice, targets out of first-reference order,
// two targets with one descriptor unless both are TargetObjects and one has
// a name for the other to alias (Path="TOB:name"), a nested animation
// without the target its parent has, names that no reference can resolve to
// (unnamed or ambiguous ANIM:/SSR:/InstanceOf sources), nesting deeper than
// the reader accepts.
//
// What is not detected here: a buffer whose values are all representable but
// whose bytes lowering would lay out differently (FlatBuffers permits many
// layouts of one value). A caller that must be sure compiles the XML and
// compares the bytes; `hsfanim decompile` does so before writing anything.
//
// Thread-safe (no shared state); the program is only read.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "hsfanim/rt/program.h"

namespace hsfanim::raise {

struct Raised {
    std::string xml;
    /// Quantized tracks written with their decoded values. When not 0, the
    /// XML lowers to exact tracks instead: not to the program's bytes, but
    /// to a program that raises to the same XML.
    std::size_t decoded_tracks = 0;
};

/// The XML of `program` (see above), or nullopt when it cannot be written
/// exactly; `why`, when not null, then receives the reason (one line of
/// English, without the file's name).
[[nodiscard]] std::optional<Raised> raise_xml(const rt::Program& program, std::string* why);

}  // namespace hsfanim::raise
