// runtime-min: the values of keys, as floats, decimal or quantized
// (schema/hsfanim.fbs, "Decimal keys", "Quantized keys" and invariants
// P1-P3, Q1-Q4).
//
// Contract:
//   - KeyReader::read is the one decoder of key values: the player reads
//     every key through it, and so do the tools (dump, decompile) and the
//     compiler when it measures the error a quantization gives. What is
//     measured is therefore exactly what plays.
//   - Decoding is O(1) per key, allocates nothing, throws nothing.
//   - A KeyReader made from an interpolator of an opened Program (or from
//     parts that satisfy Q1-Q4) reads every key below key_count safely; it
//     holds pointers into the buffer (or the parts), which must outlive it.
#pragma once

#include <cstdint>

namespace hsfanim::fb {
struct Interpolator;
}

namespace hsfanim::rt {

class Program;

/// The most floats a key has (a Matrix key); a buffer this long takes any key.
inline constexpr std::uint32_t max_key_floats = 16;

/// Bits of one quantized key record (Q2): stride * bits for the vector kinds,
/// 3 + 3 * bits for quaternions (smallest-three).
[[nodiscard]] constexpr std::uint64_t quant_record_bits(bool quaternion, std::uint32_t stride,
                                                        unsigned bits) {
    return quaternion ? 3 + 3 * std::uint64_t{bits} : std::uint64_t{stride} * bits;
}

/// A quantized vector component: integer `q` of a component stored as
/// (min, step) decodes to float(min + step * q), computed in double.
[[nodiscard]] float dequantize(float min, float step, std::uint32_t q);

/// A decimal component: integer `q` of a component stored as (base, digits)
/// decodes to float(double(base + q) / 10^digits).
[[nodiscard]] float decimal_value(std::int32_t base, unsigned digits, std::uint32_t q);

/// A smallest-three component: integer `q` (1 .. 2^bits - 1) of `bits`
/// (2..15) bits decodes to (q - 2^(bits-1)) / (2^(bits-1) - 1) / sqrt(2).
[[nodiscard]] double dequantize_small(std::uint32_t q, unsigned bits);

/// A reader of one interpolator's numeric keys.
class KeyReader {
public:
    KeyReader() = default;
    /// The keys of `ip`, an interpolator of a Program that opened (verified)
    /// with a numeric kind; string kinds give a reader of stride 0.
    explicit KeyReader(const fb::Interpolator& ip);

    /// Exact floats: key k is values[k * stride .. + stride).
    [[nodiscard]] static KeyReader exact(const float* values, std::uint32_t stride);
    /// Quantized vector components (stride 1 or 3): the packed records and the
    /// per-component min and step (stride floats each).
    [[nodiscard]] static KeyReader quantized(const std::uint8_t* packed, const float* min, const float* step,
                                             std::uint32_t stride, unsigned bits);
    /// Smallest-three quaternions of `bits` bits per component.
    [[nodiscard]] static KeyReader quaternions(const std::uint8_t* packed, unsigned bits);
    /// Decimal keys: the packed records (may be null when every width is 0),
    /// the per-component base integers and widths (stride each), and the
    /// number of decimals.
    [[nodiscard]] static KeyReader decimal(const std::uint8_t* packed, const std::int32_t* base,
                                           const std::uint8_t* widths, std::uint32_t stride, unsigned digits);

    [[nodiscard]] std::uint32_t stride() const { return stride_; }
    /// 0 for floats and decimal keys, else the bits per quantized component.
    [[nodiscard]] unsigned bits() const { return bits_; }
    /// Whether the keys are decimal (exact, packed).
    [[nodiscard]] bool is_decimal() const { return base_ != nullptr; }

    /// Writes key `key` into out[0 .. stride()). Precondition: key < the
    /// interpolator's key_count.
    void read(std::uint32_t key, float* out) const;
    /// Where the keys lie: key k's bytes start at byte k * bits / 8 of
    /// `base` (null when there are none to read: string keys, decimal keys
    /// of width 0), for asking the cache for them ahead of a read.
    struct Records {
        const std::uint8_t* base = nullptr;
        std::uint32_t bits = 0;
    };
    [[nodiscard]] Records records() const;

    /// The keys below this are read with one 64-bit load per field (8
    /// bytes of the vector remain at each field's first byte), the others
    /// byte by byte; 0 for readers made from parts (the factories above),
    /// which do not know the vectors' sizes.
    [[nodiscard]] std::uint32_t word_keys() const { return word_keys_; }

private:
    // What read() needs for floats and for decimal keys of up to 4
    // components comes first, in 64 bytes: the player reads keys of
    // thousands of channels a frame, each reader one cache line.
    const float* values_ = nullptr;
    const std::uint8_t* packed_ = nullptr;
    const std::int32_t* base_ = nullptr;
    std::uint32_t record_bits_ = 0;  // decimal: sum of widths_
    // Keys below this have 8 readable bytes at every field's first byte, so
    // a field is one 64-bit load (set from the vector's size by the
    // interpolator constructor; 0: every field read byte by byte).
    std::uint32_t word_keys_ = 0;
    std::uint32_t stride_ = 0;
    std::uint8_t digits_ = 0;
    std::uint8_t bits_ = 0;
    bool quaternion_ = false;
    // Decimal keys of up to 4 components: base_ and widths_ copied here, so
    // that a key read touches the packed record only (each of those small
    // vectors would cost a cache miss).
    std::int32_t near_base_[4] = {};
    std::uint8_t near_widths_[4] = {};
    const float* min_ = nullptr;
    const float* step_ = nullptr;
    const std::uint8_t* widths_ = nullptr;
};

/// The number of floats per key of Document.interpolators[interpolator]; 0
/// when it is out of range or has string keys.
[[nodiscard]] std::uint32_t key_stride(const Program& program, std::uint32_t interpolator);

/// Writes key `key` of Document.interpolators[interpolator] into
/// out[0 .. key_stride()) (max_key_floats always suffice). Returns false,
/// writing nothing, when the interpolator or key is out of range or the
/// interpolator has string keys. Holds ('*') are not followed: this is the
/// key as stored.
bool key_value(const Program& program, std::uint32_t interpolator, std::uint32_t key, float* out);

}  // namespace hsfanim::rt
