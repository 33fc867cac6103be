// Numbers as text that the document model reads back exactly. Internal to
// hsfanim::raise.
#pragma once

#include <charconv>
#include <cstdint>
#include <span>
#include <string>

namespace hsfanim::raise {

/// Appends the shortest decimal that the document model (which reads numbers
/// as doubles) and the compiler (which rounds them to float) turn back into
/// exactly `f`, sign of zero included. Precondition: `f` is finite.
void append_float(std::string& out, float f);

/// Appends the components of a unit vector (a quaternion, an axis, a
/// direction), separated by blanks, so that lowering gives back exactly `v`:
/// it keeps a vector whose length is within 2^-22 of 1 as written and
/// normalises any other (compiler/src/lower/vectors.h), so the decimals are
/// chosen, within each float's rounding interval, to keep that length.
void append_unit(std::string& out, std::span<const float> v);

template <class Int>
void append_integer(std::string& out, Int v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

template <class Int>
[[nodiscard]] std::string integer_text(Int v) {
    std::string s;
    append_integer(s, v);
    return s;
}

}  // namespace hsfanim::raise
