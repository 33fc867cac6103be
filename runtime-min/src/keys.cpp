// Decoding keys (hsfanim/rt/keys.h; the encodings are schema/hsfanim.fbs's
// "Decimal keys" and "Quantized keys").
//
// The arithmetic is fixed here and nowhere else: a decimal component is
// (base + q) / 10^d, one division of two exact doubles (|base + q| < 2^33,
// 10^d exact for d <= 22) rounded to float once, so it is the same on every
// IEEE machine; the compiler checks, with this code, that it gives back each
// key's float exactly. A quantized vector component is
// min + step * q in double, rounded to float once; a smallest-three component
// is (q - h) / (h - 1) / sqrt(2) with h = 2^(bits-1), and the largest
// component sqrt(1 - sum of squares) (clamped at 0, which a verified buffer
// never needs: Q4), all in double, each component rounded to float once.
#include "hsfanim/rt/keys.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hsfanim/rt/program.h"
#include "key_layout.h"

namespace hsfanim::rt {

float dequantize(float min, float step, std::uint32_t q) {
    return static_cast<float>(double{min} + double{step} * q);
}

float decimal_value(std::int32_t base, unsigned digits, std::uint32_t q) {
    const auto k = static_cast<double>(std::int64_t{base} + std::int64_t{q});
    return static_cast<float>(k / layout::pow10(digits));
}

double dequantize_small(std::uint32_t q, unsigned bits) {
    const double h = static_cast<double>(std::uint32_t{1} << (bits - 1));
    return (static_cast<double>(q) - h) / (h - 1) * (1 / std::numbers::sqrt2);
}

KeyReader::KeyReader(const fb::Interpolator& ip) {
    const fb::InterpolatorKind kind = ip.kind();
    if (layout::string_keys(kind)) return;
    stride_ = layout::stride(kind);
    const flatbuffers::Vector<std::uint8_t>* packed = nullptr;
    if (ip.dec_base() != nullptr) {
        packed = ip.dec_keys();
        *this = decimal(packed != nullptr ? packed->data() : nullptr, ip.dec_base()->data(), ip.dec_bits()->data(),
                        stride_, ip.dec_digits());
    } else {
        bits_ = static_cast<std::uint8_t>(ip.quant_bits());
        if (bits_ == 0) {
            values_ = ip.values() != nullptr ? ip.values()->data() : nullptr;
            return;
        }
        packed = ip.quant_keys();
        packed_ = packed->data();
        quaternion_ = kind == fb::InterpolatorKind::QuatRot;
        if (!quaternion_) {
            min_ = ip.quant_min()->data();
            step_ = ip.quant_step()->data();
        }
    }
    // Key k's fields start at most at bit (k + 1) * R of the vector (R bits
    // a record; a field of width 0 may start at the record's end), so at
    // most at byte (k + 1) * R / 8: 8 bytes from there are inside the vector
    // for every k with (k + 1) * R <= 8 * (size - 8).
    const std::uint64_t record = records().bits;
    if (packed != nullptr && record > 0 && packed->size() > 8) {
        word_keys_ = static_cast<std::uint32_t>(
            std::min<std::uint64_t>(ip.key_count(), std::uint64_t{8} * (packed->size() - 8) / record));
    }
}

KeyReader KeyReader::exact(const float* values, std::uint32_t stride) {
    KeyReader r;
    r.values_ = values;
    r.stride_ = stride;
    return r;
}

KeyReader KeyReader::quantized(const std::uint8_t* packed, const float* min, const float* step,
                               std::uint32_t stride, unsigned bits) {
    KeyReader r;
    r.packed_ = packed;
    r.min_ = min;
    r.step_ = step;
    r.stride_ = stride;
    r.bits_ = static_cast<std::uint8_t>(bits);
    return r;
}

KeyReader KeyReader::quaternions(const std::uint8_t* packed, unsigned bits) {
    KeyReader r;
    r.packed_ = packed;
    r.stride_ = 4;
    r.bits_ = static_cast<std::uint8_t>(bits);
    r.quaternion_ = true;
    return r;
}

KeyReader KeyReader::decimal(const std::uint8_t* packed, const std::int32_t* base, const std::uint8_t* widths,
                             std::uint32_t stride, unsigned digits) {
    KeyReader r;
    r.packed_ = packed;
    r.base_ = base;
    r.widths_ = widths;
    r.stride_ = stride;
    r.digits_ = static_cast<std::uint8_t>(digits);
    for (std::uint32_t i = 0; i < stride; ++i) r.record_bits_ += widths[i];
    if (stride <= 4) {
        std::copy(base, base + stride, r.near_base_);
        std::copy(widths, widths + stride, r.near_widths_);
    }
    return r;
}

void KeyReader::read(std::uint32_t key, float* out) const {
    // The same bits either way: one 64-bit load where 8 bytes remain, else byte by byte.
    const bool words = key < word_keys_;
    const auto field = [&](std::uint64_t at, unsigned n) {
        return words ? layout::read_bits_word(packed_, at, n) : layout::read_bits(packed_, at, n);
    };
    if (base_ != nullptr) {
        const std::int32_t* base = stride_ <= 4 ? near_base_ : base_;
        const std::uint8_t* widths = stride_ <= 4 ? near_widths_ : widths_;
        std::uint64_t at = std::uint64_t{key} * record_bits_;
        for (std::uint32_t i = 0; i < stride_; ++i) {
            out[i] = decimal_value(base[i], digits_, field(at, widths[i]));
            at += widths[i];
        }
        return;
    }
    if (bits_ == 0) {
        const float* v = values_ + std::uint64_t{key} * stride_;
        for (std::uint32_t i = 0; i < stride_; ++i) out[i] = v[i];
        return;
    }
    std::uint64_t at = std::uint64_t{key} * quant_record_bits(quaternion_, stride_, bits_);
    if (!quaternion_) {
        for (std::uint32_t i = 0; i < stride_; ++i, at += bits_) {
            out[i] = dequantize(min_[i], step_[i], field(at, bits_));
        }
        return;
    }
    const std::uint32_t largest = field(at, 2);
    const bool negative = field(at + 2, 1) != 0;
    at += 3;
    double sum = 0;
    for (std::uint32_t i = 0; i < 4; ++i) {
        if (i == largest) continue;
        const double c = dequantize_small(field(at, bits_), bits_);
        at += bits_;
        sum += c * c;
        out[i] = static_cast<float>(c);
    }
    const double l = std::sqrt(std::fmax(0.0, 1.0 - sum));
    out[largest] = static_cast<float>(negative ? -l : l);
}

KeyReader::Records KeyReader::records() const {
    if (bits_ == 0 && base_ == nullptr) return {reinterpret_cast<const std::uint8_t*>(values_), stride_ * 32};
    const std::uint64_t bits = base_ != nullptr ? record_bits_ : quant_record_bits(quaternion_, stride_, bits_);
    return {packed_, static_cast<std::uint32_t>(bits)};
}

std::uint32_t key_stride(const Program& program, std::uint32_t interpolator) {
    const auto* ips = program.document().interpolators();
    if (ips == nullptr || interpolator >= ips->size()) return 0;
    const fb::InterpolatorKind kind = ips->Get(interpolator)->kind();
    return layout::string_keys(kind) ? 0 : layout::stride(kind);
}

bool key_value(const Program& program, std::uint32_t interpolator, std::uint32_t key, float* out) {
    if (key_stride(program, interpolator) == 0) return false;
    const fb::Interpolator* ip = program.document().interpolators()->Get(interpolator);
    if (key >= ip->key_count()) return false;
    KeyReader(*ip).read(key, out);
    return true;
}

}  // namespace hsfanim::rt
