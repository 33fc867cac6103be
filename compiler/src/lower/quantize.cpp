// Quantizing keys (quantize.h; encoding: schema/hsfanim.fbs "Quantized keys").
//
// Per eligible track:
//   1. the candidates are 1..bits bits per component (quaternions 2..15);
//   2. the limit is --max-error, or without it the error that `bits` bits
//      give on this track (measured first);
//   3. the fewest bits whose every key decodes within the limit win. Each
//      key is decoded as soon as it is encoded, with runtime-min's decoder
//      (rt::KeyReader over the stream being built, so what is measured is
//      what plays), and a candidate is abandoned at its first key beyond the
//      limit, which makes ruling out too few bits cheap;
//   4. the winner is kept only if it is smaller than the exact keys (decimal
//      keys where the track has them, else floats: decimal.h), in
//      the bytes the builder writes for either (vectors with their length
//      prefixes and table offsets, the extra vtable slots), unless the
//      options say otherwise. (Vtables are shared, so what one more of them
//      costs is known only for the whole file: lower.cpp compares the file
//      both ways once more.)
//
// Vector components: min is the smallest value of the component; step its
// range / (2^b - 1) as a float rounded up, so that min + step * (2^b - 1)
// reaches the largest value (stepped down one ulp if that would overflow
// float, Q3, or pass rt::max_key_value, which the runtime refuses; a track
// that still does stays exact); each value takes the nearest integer, or a
// neighbour of it when the float rounding of the decoded value makes that
// one nearer.
// Quaternions: normalised in double; the largest component is the first of
// largest magnitude; the other three take their nearest integers, pulled
// towards 0 (largest magnitude first) if their squares would sum past 1 (Q4;
// only possible with very few bits).
#include "quantize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "bit_stream.h"
#include "packing.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/program.h"

namespace hsfanim::lower {
namespace {

using Kind = fb::InterpolatorKind;

constexpr unsigned kMaxBits = 16;
constexpr unsigned kMinQuatBits = 2;
constexpr unsigned kMaxQuatBits = 15;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool eligible(Kind k) {
    return k == Kind::Pos || k == Kind::Trail || k == Kind::Scale || k == Kind::Color || k == Kind::AxisRot ||
           k == Kind::QuatRot;
}

std::uint32_t stride_of(Kind k) {
    if (k == Kind::AxisRot) return 1;
    if (k == Kind::QuatRot) return 4;
    return 3;
}

struct Track {
    const std::vector<float>& values;
    std::uint32_t keys = 0;
    std::uint32_t stride = 0;  // at most 4
    bool quat = false;
    // Each component's smallest and largest value (vectors only), found once
    // for all the candidate bit counts: scanning every key for each of up to
    // 16 candidates was most of the time of the candidates ruled out at
    // their first keys.
    std::array<float, 4> lo{}, hi{};
};

Track track_of(const PlanInterpolator& ip) {
    Track t{ip.values, ip.key_count, stride_of(ip.kind), ip.kind == Kind::QuatRot};
    if (t.quat) return t;
    for (std::uint32_t c = 0; c < t.stride; ++c) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (std::uint32_t k = 0; k < t.keys; ++k) {
            const float v = t.values[std::size_t{k} * t.stride + c];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        t.lo[c] = lo;
        t.hi[c] = hi;
    }
    return t;
}

struct Encoding {
    unsigned bits = 0;
    std::vector<float> min, step;
    std::vector<std::uint8_t> packed;
    double error = 0;  // the largest error of any key, decoded
};

// The angle in degrees of the rotation between two quaternions (each
// normalised; q and -q are one rotation): 4 atan2(|a - b|, |a + b|) with b in
// a's hemisphere, which stays accurate for tiny angles, where acos does not.
double angle_degrees(const float* exact, const float* decoded) {
    double a[4], b[4], la = 0, lb = 0, dot = 0;
    for (int i = 0; i < 4; ++i) {
        a[i] = exact[i];
        b[i] = decoded[i];
        la += a[i] * a[i];
        lb += b[i] * b[i];
    }
    la = std::sqrt(la);
    lb = std::sqrt(lb);
    for (int i = 0; i < 4; ++i) {
        a[i] /= la;
        b[i] /= lb;
        dot += a[i] * b[i];
    }
    double diff = 0, sum = 0;
    for (int i = 0; i < 4; ++i) {
        const double bi = dot < 0 ? -b[i] : b[i];
        diff += (a[i] - bi) * (a[i] - bi);
        sum += (a[i] + bi) * (a[i] + bi);
    }
    return 4 * std::atan2(std::sqrt(diff), std::sqrt(sum)) * 180 / std::numbers::pi;
}

double component_error(const float* exact, const float* decoded, std::uint32_t n) {
    double e = 0;
    for (std::uint32_t i = 0; i < n; ++i) e = std::max(e, std::fabs(double{decoded[i]} - double{exact[i]}));
    return e;
}

// Each component's min and step for `bits`; false when no finite step holds
// the component's range.
bool ranges(const Track& t, unsigned bits, std::vector<float>& min, std::vector<float>& step) {
    const std::uint32_t top = (1U << bits) - 1U;
    const double levels = top;
    min.reserve(t.stride);
    step.reserve(t.stride);
    for (std::uint32_t c = 0; c < t.stride; ++c) {
        const float lo = t.lo[c], hi = t.hi[c];
        const double range = double{hi} - double{lo};
        float s = 0;
        if (range > 0) {
            s = static_cast<float>(range / levels);
            // float * (2^16 - 1) is exact in double, so this compares exactly.
            while (double{s} * levels < range) s = std::nextafter(s, std::numeric_limits<float>::infinity());
            if (!std::isfinite(s)) return false;
            // The runtime refuses a track whose top integer decodes beyond rt::max_key_value (or
            // overflows): step down one ulp, as for overflow, else keep the track exact.
            if (!rt::key_value_in_range(rt::dequantize(lo, s, top))) s = std::nextafter(s, 0.0F);
            if (!rt::key_value_in_range(rt::dequantize(lo, s, top))) return false;
        }
        min.push_back(lo);
        step.push_back(s);
    }
    return true;
}

// The integer of `v` in a component stored as (min, step) with `top` levels.
std::uint32_t nearest(float v, float min, float step, std::uint32_t top) {
    if (step == 0) return 0;
    const double x = (double{v} - double{min}) / double{step};
    const auto clamp = [&](double q) {
        return static_cast<std::uint32_t>(std::clamp(q, 0.0, static_cast<double>(top)));
    };
    const std::uint32_t q0 = clamp(std::nearbyint(x));
    std::uint32_t best = q0;
    double best_error = std::fabs(double{rt::dequantize(min, step, q0)} - double{v});
    for (const std::uint32_t q : {q0 > 0 ? q0 - 1 : q0, q0 < top ? q0 + 1 : q0}) {
        const double e = std::fabs(double{rt::dequantize(min, step, q)} - double{v});
        if (e < best_error) {
            best = q;
            best_error = e;
        }
    }
    return best;
}

// Writes the smallest-three record of quaternion `v` at bit `pos`.
void put_quat(const float* v, unsigned bits, std::vector<std::uint8_t>& out, std::uint64_t pos) {
    double q[4], len = 0;
    for (int i = 0; i < 4; ++i) {
        q[i] = v[i];
        len += q[i] * q[i];
    }
    len = std::sqrt(len);
    std::uint32_t largest = 0;
    for (std::uint32_t i = 0; i < 4; ++i) {
        q[i] /= len;
        if (std::fabs(q[i]) > std::fabs(q[largest])) largest = i;
    }
    const auto half = static_cast<std::int64_t>(std::int64_t{1} << (bits - 1));
    const double scale = static_cast<double>(half - 1) * std::numbers::sqrt2;
    std::int64_t n[3];
    double c[3];
    double sum = 0;
    for (std::uint32_t i = 0, j = 0; i < 4; ++i) {
        if (i == largest) continue;
        n[j] = std::clamp(static_cast<std::int64_t>(std::nearbyint(q[i] * scale)), -(half - 1), half - 1);
        c[j] = rt::dequantize_small(static_cast<std::uint32_t>(n[j] + half), bits);
        sum += c[j] * c[j];
        ++j;
    }
    while (sum > 1) {  // Q4: pull the largest stored component towards 0
        int j = 0;
        for (int i = 1; i < 3; ++i) {
            if (std::fabs(c[i]) > std::fabs(c[j])) j = i;
        }
        n[j] += n[j] > 0 ? -1 : 1;
        sum -= c[j] * c[j];
        c[j] = rt::dequantize_small(static_cast<std::uint32_t>(n[j] + half), bits);
        sum += c[j] * c[j];
    }
    put_bits(out, pos, largest, 2);
    put_bits(out, pos + 2, q[largest] < 0 ? 1U : 0U, 1);
    for (unsigned j = 0; j < 3; ++j) {
        put_bits(out, pos + 3 + j * bits, static_cast<std::uint32_t>(n[j] + half), bits);
    }
}

// The track at `bits` bits in `e`, or false: some key decodes beyond
// `limit` (then `representable` stays as it was), or the range does not fit
// (`representable` is left false). `e` is overwritten, so that the
// candidates of one track reuse its vectors.
bool encode(const Track& t, unsigned bits, double limit, bool& representable, Encoding& e) {
    e.bits = bits;
    e.min.clear();
    e.step.clear();
    e.error = 0;
    if (!t.quat && !ranges(t, bits, e.min, e.step)) return false;
    representable = true;
    const std::uint64_t record = rt::quant_record_bits(t.quat, t.stride, bits);
    e.packed.assign(static_cast<std::size_t>((t.keys * record + 7) / 8), 0);
    const rt::KeyReader reader =
        t.quat ? rt::KeyReader::quaternions(e.packed.data(), bits)
               : rt::KeyReader::quantized(e.packed.data(), e.min.data(), e.step.data(), t.stride, bits);
    const std::uint32_t top = (1U << bits) - 1U;
    float decoded[4];
    for (std::uint32_t k = 0; k < t.keys; ++k) {
        const float* v = t.values.data() + std::size_t{k} * t.stride;
        const std::uint64_t pos = k * record;
        if (t.quat) {
            put_quat(v, bits, e.packed, pos);
        } else {
            for (std::uint32_t c = 0; c < t.stride; ++c) {
                put_bits(e.packed, pos + std::uint64_t{c} * bits, nearest(v[c], e.min[c], e.step[c], top),
                         bits);
            }
        }
        reader.read(k, decoded);
        const double error = t.quat ? angle_degrees(v, decoded) : component_error(v, decoded, t.stride);
        if (!(error <= limit)) return false;
        e.error = std::max(e.error, error);
    }
    return true;
}

std::size_t round4(std::size_t n) {
    return (n + 3) & ~std::size_t{3};
}

// What the builder writes for a track's quantized keys, table slots included
// (packing.h gives the same for its exact keys).
std::size_t quantized_written(const Track& t, const Encoding& e) {
    std::size_t n = 4 + 4 + 4 + round4(e.packed.size()) +
                    4 * 2;  // quant_bits, the keys' offset and vector, 4 vtable slots
    if (!t.quat) n += 2 * (4 + 4 + std::size_t{4} * t.stride);  // quant_min, quant_step
    return n;
}

// A Pos track whose direction orients its target (lower.h: kept exact).
bool follows_path(const PlanInterpolator& ip) {
    if (ip.kind != Kind::Pos) return false;
    if (ip.follow_path) return true;
    return std::any_of(ip.mods.modifiers.begin(), ip.mods.modifiers.end(), [](const fb::Modifier& m) {
        return m.curve() == fb::Curve::Follow || m.curve() == fb::Curve::FollowLinear;
    });
}

// A QuatRot track with [es N] keys (lower.h: kept exact).
bool spins(const PlanInterpolator& ip) { return ip.kind == Kind::QuatRot && !ip.mods.spins.empty(); }

// The hierarchical name of the animation whose keys each interpolator is (an
// instance's are its source's).
std::vector<std::string> owners(const Plan& plan) {
    std::vector<std::string> out(plan.interpolators.size());
    std::vector<char> named(plan.interpolators.size(), 0);
    for (const PlanAnimation& a : plan.animations) {
        if (a.instance_of >= 0) continue;
        for (std::uint32_t i = a.first_interpolator; i < a.first_interpolator + a.interpolator_count; ++i) {
            if (i < out.size() && named[i] == 0) {
                out[i] = a.name;
                named[i] = 1;
            }
        }
    }
    return out;
}

}  // namespace

void quantize(Plan& plan, const QuantizeOptions& options, std::vector<TrackReport>& tracks) {
    const std::vector<std::string> names = owners(plan);
    const unsigned bits = std::clamp(options.bits, 1U, kMaxBits);
    Encoding scratch;  // every candidate of every track, until one is kept
    for (std::size_t i = 0; i < plan.interpolators.size(); ++i) {
        PlanInterpolator& ip = plan.interpolators[i];
        if (!eligible(ip.kind)) continue;
        const Track t = track_of(ip);
        TrackReport r;
        r.interpolator = static_cast<std::uint32_t>(i);
        r.animation = names[i];
        r.kind = fb::EnumNameInterpolatorKind(ip.kind);
        r.keys = ip.key_count;
        r.exact_bytes = ip.decimal() ? ip.dec_keys.size() + 4 * ip.dec_base.size() + ip.dec_bits.size()
                                     : std::size_t{4} * t.keys * t.stride;
        r.bytes = r.exact_bytes;
        if (follows_path(ip) || spins(ip)) {
            r.outcome = follows_path(ip) ? TrackReport::Outcome::follows_path : TrackReport::Outcome::spins;
            tracks.push_back(std::move(r));
            continue;
        }
        const unsigned low = t.quat ? kMinQuatBits : 1;
        const unsigned cap = t.quat ? std::clamp(bits, kMinQuatBits, kMaxQuatBits) : bits;

        bool representable = false;
        double limit = kInfinity;
        if (options.max_error) {
            limit = *options.max_error;
        } else if (encode(t, cap, kInfinity, representable, scratch)) {
            limit = scratch.error;
        }
        std::optional<Encoding> best;
        if (options.max_error || representable) {
            for (unsigned b = low; b <= cap && !best; ++b) {
                if (encode(t, b, limit, representable, scratch)) best = std::move(scratch);
            }
        }
        if (!best) {
            r.outcome =
                representable ? TrackReport::Outcome::over_error : TrackReport::Outcome::unrepresentable;
        } else if (!options.even_if_larger && quantized_written(t, *best) >= exact_keys_written(ip)) {
            r.outcome = TrackReport::Outcome::not_smaller;
        } else {
            r.outcome = TrackReport::Outcome::quantized;
            r.bits = best->bits;
            r.max_error = best->error;
            r.bytes = best->packed.size() + std::size_t{8} * (t.quat ? 0 : t.stride);
            ip.quant_bits = static_cast<std::uint8_t>(best->bits);
            ip.quant_min = std::move(best->min);
            ip.quant_step = std::move(best->step);
            ip.quant_keys = std::move(best->packed);
        }
        tracks.push_back(std::move(r));
    }
}

}  // namespace hsfanim::lower
