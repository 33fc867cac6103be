// Opening a .hsfa buffer: the checks in the order the header promises.
//
// Why each step is here (design/reliability.md §3): the verifier checks
// ranges and alignment relative to the buffer start only, so the start is
// made 8-byte aligned first; it checks neither enums, nor floats, nor the
// indices one table holds into another vector, so those are checked below,
// once, and playback then indexes without checks. max_tables bounds DAG
// amplification: in a tree every table takes at least 4 bytes of its own, so
// more visits than size / 4 mean shared offsets, which compilers never write.
//
// Why the magnitudes are bounded (max_key_value V = 1e10 and max_tcb T = 10,
// program.h): so that every value a Player samples is finite. Worked out for
// the numeric channels (channels.cpp, curves.cpp, quat.cpp), in double unless
// said otherwise, with every key component |p| <= V (exact values checked one
// by one; quantized ones lie between min and the decoded top integer, both
// checked, as decoding is monotonic):
//   1. The segment parameter s is in [0, 1] (clock.cpp key_segment: y - c
//      with c = ceil(y) - 1, or the last key; ease maps [0, 1] into [0, 1];
//      the follow-path look-ahead s + 0.01 wraps back below 1).
//   2. Linear, discrete: a convex combination of two keys, |v| <= V.
//   3. Kochanek-Bartels tangents: each factor |1 +- t|, |1 +- c|, |1 +- b| is
//      at most 1 + T = 11, so each coefficient (1-t)(1+-c)(1+-b)/2 is at most
//      11^3 / 2 = 665.5; a key difference is at most 2V; the timing
//      correction 2 d1 / (d0 + d1) is in (0, 2] (d0, d2 >= 0, d1 > 0). So
//      |out|, |in| <= 2 * 665.5 * 2V * 2 = 5324 V. (Catmull-Rom `b` and
//      Follow are the case t = c = b = 0.)
//   4. Hermite on [0, 1]: h00 + h01 = 1 with both in [0, 1], |h10|, |h11| <=
//      4/27, so |v| <= V + 4/27 * 2 * 5324 V = (1 + 42592/27) V < 1579 V
//      = 1.579e13 =: H. Intermediate products stay below 1e14, and H is far
//      inside float (FLT_MAX = 3.4e38): translations, scales, colours and
//      AxisRot angles are finite as floats, as are trail points (p - pivot,
//      |.| <= H + V, in float).
//   5. Rotations: unit quaternions (keys verified unit to 1e-4 or decoded
//      from smallest-three with Q4; slerp, squad, axis_angle of a finite
//      angle and rotation_between normalise), so every entry of the rotation
//      matrix is at most 1.001 in magnitude. The follow-path direction
//      divides by a length l only when l > 1e-9, and its squares are below
//      (2H)^2 = 1e27.
//   6. The composed matrix (quat.cpp compose): the linear part s_i * r_ji is
//      at most 1.001 H; the translation c_j + t_j - sum_i c_i L_ij is at most
//      V + H + 3 * V * 1.001 H < 4.8e23 (pivot and a target's initial scale
//      are bounded by V too). Matrix keys are copied, not computed: |m| <= V.
//   7. A timeline entry's `b`/`t` velocity curve is the same Hermite over
//      positions 0, 1, 2, ... (differences 1): finite, and it only picks the
//      key segment, so 1 still holds.
// So the largest sampled magnitude is below 4.8e23, 14 orders of magnitude
// inside float. One caveat the limits cannot cover: `*` on key 0 starts from
// the target's state captured at the animation's start, which is itself a
// sampled value (up to H, not V); a chain of such captures, each taken while
// the previous curve overshoots, grows the envelope by up to H / V each time,
// so the player must clamp what it captures to max_key_value for the bound
// to hold through restarts (channels.cpp capture()).
#include "hsfanim/rt/program.h"

#include <bit>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <new>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/ticks.h"
#include "key_layout.h"

namespace hsfanim::rt {
namespace {

namespace fbs = flatbuffers;

template <class V>
std::size_t len(const V* v) {
    return v == nullptr ? 0 : v->size();
}

bool finite(float x) { return std::isfinite(x); }
bool finite(const fb::Vec3* v) { return v == nullptr || (finite(v->x()) && finite(v->y()) && finite(v->z())); }
bool in_range(const fb::Vec3* v) {
    return v == nullptr || (key_value_in_range(v->x()) && key_value_in_range(v->y()) && key_value_in_range(v->z()));
}
bool unit(double x, double y, double z, double w) { return std::fabs(std::sqrt(x * x + y * y + z * z + w * w) - 1) <= 1e-4; }
bool unit(const fb::Vec3* v) { return v == nullptr || unit(v->x(), v->y(), v->z(), 0); }

using layout::stride;
using layout::string_keys;

template <class E>
bool in_enum(E e, E max) {
    return static_cast<unsigned>(e) <= static_cast<unsigned>(max);
}

fbs::uoffset_t u(std::size_t i) { return static_cast<fbs::uoffset_t>(i); }

// Table i of a vector of tables, asking the cache for table i + 8 (its
// first line: the offset to its vtable and its first fields). The invariant
// passes follow the verifier's, which in a large file has evicted the
// tables: a first read waiting on memory was a third of open (perf).
template <class T>
const T* table_at(const fbs::Vector<fbs::Offset<T>>* v, std::size_t i) {
    constexpr std::size_t ahead = 8;
    if (i + ahead < v->size()) __builtin_prefetch(v->Get(u(i + ahead)));
    return v->Get(u(i));
}

// Fast passes over whole vectors. Each answers "is every item fine?" with
// branch-free arithmetic that the compiler vectorises (the items of a .hsfa
// are most of its bytes, and a branch per item cost several times the
// checksum); only when one says no do the checks below walk the items one by
// one to name the first fault, so the messages are those of the item checks.

// Whether every float is within max_key_value (so finite too). On the bits:
// for every float but NaN, |x| orders as its bits without the sign do, and a
// NaN's are above every finite one's, so this is key_value_in_range() on each
// item. The compiler left the float comparisons scalar (comiss, setb: a
// quarter of the interpolator pass in a profile); integer ones it vectorises.
bool all_key_values_in_range(const float* v, std::size_t n) {
    constexpr std::uint32_t max_bits = std::bit_cast<std::uint32_t>(max_key_value);
    std::uint32_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t bits;
        std::memcpy(&bits, v + i, sizeof bits);
        bad |= (bits & 0x7fffffffU) > max_bits ? 1U : 0U;
    }
    return bad == 0;
}

// Whether every quaternion of n floats (4 each) is a unit one (unit() below).
bool all_unit_quaternions(const float* v, std::size_t n) {
    unsigned bad = 0;
    for (std::size_t q = 0; q + 3 < n; q += 4) {
        bad |= unit(v[q], v[q + 1], v[q + 2], v[q + 3]) ? 0U : 1U;
    }
    return bad == 0;
}

// Whether every modifier has a known curve and known flags.
bool all_modifiers_known(const fbs::Vector<const fb::Modifier*>* m) {
    unsigned bad = 0;
    for (std::size_t k = 0; k < len(m); ++k) {
        const fb::Modifier* x = m->Get(u(k));
        bad |= (in_enum(x->curve(), fb::Curve::MAX) && (x->flags() & ~fb::KeyFlags::ANY) == fb::KeyFlags::NONE) ? 0U : 1U;
    }
    return bad == 0;
}

// The schema's invariants; the first broken one is written to `error`.
class Invariants {
public:
    Invariants(const fb::Document& d, Error* e) : d_(d), e_(e) {}

    bool check() {
        return document() && counts() && targets() && timelines() && interpolators() && animations() && sensors();
    }

private:
    bool fail(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
        if (e_ != nullptr) {
            e_->code = ErrorCode::invariant;
            va_list args;
            va_start(args, fmt);
            std::vsnprintf(e_->message, sizeof e_->message, fmt, args);
            va_end(args);
        }
        return false;
    }

    bool document() {
        if (d_.ticks_per_second() == 0) return fail("D2: ticks_per_second is 0");
        return true;
    }

    // C1, first: every later pass, Player::create and every frame are linear
    // in these counts, and the verifier bounds none of the sums (a range of
    // interpolators is two integers, so any number of animations may name the
    // same thousands of them) and only the sizes of the vectors (size / 4
    // tables, which at 256 MiB is 64 million shared Target tables). Summed in
    // 64 bits: a uint32 sum of channels could wrap.
    // The segment-switch keys, the last count, are summed in the I4 pass of
    // animations(), which walks every channel's interpolator already.
    bool counts() {
        std::uint64_t sub_targets = 0, channels = 0, conditions = 0, actions = 0;
        if (above(len(d_.targets()), "targets") || above(len(d_.animations()), "animations", max_frame_count) ||
            above(len(d_.sensors()), "sensors")) {
            return false;
        }
        for (std::size_t i = 0; i < len(d_.targets()); ++i) sub_targets += len(table_at(d_.targets(), i)->sub_targets());
        for (std::size_t i = 0; i < len(d_.animations()); ++i) channels += table_at(d_.animations(), i)->interpolator_count();
        for (std::size_t i = 0; i < len(d_.sensors()); ++i) {
            const fb::Sensor* s = table_at(d_.sensors(), i);
            conditions += len(s->conditions());
            actions += len(s->actions());
        }
        return !above(sub_targets, "sub-targets") && !above(channels, "channels (interpolators of animations and instances)", max_frame_count) &&
               !above(conditions, "conditions") && !above(actions, "actions");
    }

    // C1: whether `n` is above `limit` (then failed, naming `what`).
    bool above(std::uint64_t n, const char* what, std::uint32_t limit = max_count) {
        if (n <= limit) return false;
        fail("C1: the program has %llu %s, more than the %u a player holds", static_cast<unsigned long long>(n), what,
             limit);
        return true;
    }

    bool targets() {
        for (std::size_t i = 0; i < len(d_.targets()); ++i) {
            const fb::Target* t = table_at(d_.targets(), i);
            if (!in_enum(t->kind(), fb::TargetKind::MAX) || !in_enum(t->camera(), fb::CameraRole::MAX)) {
                return fail("E1: target %zu has an unknown kind or camera role", i);
            }
            if (!finite(t->pivot()) || !finite(t->scale())) return fail("I5: target %zu has a value that is not finite", i);
            if (!in_range(t->pivot()) || !in_range(t->scale())) {
                return fail("target %zu has a pivot or scale beyond %g in magnitude", i, double{max_key_value});
            }
            if (const fb::Quat* q = t->rotation(); q != nullptr && !unit(q->x(), q->y(), q->z(), q->w())) {
                return fail("target %zu has a rotation that is not a unit quaternion", i);
            }
            for (std::size_t s = 0; s < len(t->sub_targets()); ++s) {
                if (!in_enum(t->sub_targets()->Get(u(s))->type(), fb::SubTargetType::MAX)) {
                    return fail("E1: target %zu has a sub-target of unknown type", i);
                }
            }
        }
        return true;
    }

    bool modifiers(const fbs::Vector<const fb::Modifier*>* m, const fbs::Vector<const fb::Tcb*>* tcb, std::size_t n,
                   const char* what, std::size_t i) {
        if (m != nullptr && m->size() != n) return fail("T2/I3: %s %zu has %u modifiers for %zu items", what, i, m->size(), n);
        if (tcb != nullptr && tcb->size() != n) return fail("T2/I3: %s %zu has %u TCB entries for %zu items", what, i, tcb->size(), n);
        const bool known = all_modifiers_known(m);
        for (std::size_t k = 0; k < len(m) && !known; ++k) {
            const fb::Modifier* x = m->Get(u(k));
            if (!in_enum(x->curve(), fb::Curve::MAX) || (x->flags() & ~fb::KeyFlags::ANY) != fb::KeyFlags::NONE) {
                return fail("E1: %s %zu has an unknown modifier", what, i);
            }
        }
        for (std::size_t k = 0; k < len(tcb); ++k) {
            const fb::Tcb* x = tcb->Get(u(k));
            if (!finite(x->tension()) || !finite(x->continuity()) || !finite(x->bias())) {
                return fail("I5: %s %zu has a TCB parameter that is not finite", what, i);
            }
            if (!tcb_in_range(x->tension()) || !tcb_in_range(x->continuity()) || !tcb_in_range(x->bias())) {
                return fail("%s %zu has a TCB parameter beyond %g in magnitude", what, i, double{max_tcb});
            }
        }
        return true;
    }

    // A bit stream of `total` bits (quantized keys, decimal keys, packed
    // ticks): exactly ceil(total / 8) bytes (absent when 0), and the bits of
    // its last byte past the last record 0, so that each stream has one
    // encoding. `rule` and `what` name it in the message.
    bool bit_stream(const fbs::Vector<std::uint8_t>* packed, std::uint64_t total, const char* rule,
                    const char* what, std::size_t i) {
        if (len(packed) != (total + 7) / 8 || (total == 0 && packed != nullptr)) {
            return fail("%s: %s %zu has %zu bytes of packed data, not %llu", rule, what, i, len(packed),
                        static_cast<unsigned long long>((total + 7) / 8));
        }
        if (total % 8 != 0 && (packed->Get(u(len(packed) - 1)) >> (total % 8)) != 0) {
            return fail("%s: %s %zu has bits set past its last record", rule, what, i);
        }
        return true;
    }

    // T3: the fields of packed ticks, which Ticks then reads safely.
    bool packed_ticks(const fb::Timeline& t, std::size_t i) {
        if (t.tick_count() == 0) {
            if (t.tick_base() != 0 || t.tick_bits() != 0 || t.tick_keys() != nullptr) {
                return fail("T3: timeline %zu is not packed but has packed ticks", i);
            }
            return true;
        }
        if (t.ticks()->size() != 0) return fail("T3: timeline %zu has packed ticks beside plain ones", i);
        if (t.tick_bits() == 0 || t.tick_bits() > 32) return fail("T3: timeline %zu has a tick width of %u bits", i, unsigned{t.tick_bits()});
        const std::uint64_t total = std::uint64_t{t.tick_count()} * t.tick_bits();
        const auto* packed = t.tick_keys();
        if (!bit_stream(packed, total, "T3", "timeline", i)) return false;
        return true;
    }

    bool timelines() {
        for (std::size_t i = 0; i < len(d_.timelines()); ++i) {
            const fb::Timeline* t = table_at(d_.timelines(), i);
            if (!packed_ticks(*t, i)) return false;
            const Ticks ticks(*t);
            if (ticks.empty()) return fail("T1: timeline %zu has no ticks", i);
            const bool increase = ticks.increase_up_to(max_time);
            for (std::uint32_t k = 0; k < ticks.size() && !increase; ++k) {
                if (ticks[k] > max_time) return fail("T1: timeline %zu has a tick of 2^31 or more", i);
                if (k > 0 && ticks[k] <= ticks[k - 1]) return fail("T1: timeline %zu has ticks that do not increase", i);
            }
            if (!modifiers(t->modifiers(), t->tcb(), ticks.size(), "timeline", i)) return false;
        }
        return true;
    }

    // Q1-Q4 of a quantized interpolator (quant_bits != 0). Lengths are O(1);
    // quaternion records are decoded once each, as exact values are checked
    // once each.
    bool quantized(const fb::Interpolator& ip, std::size_t i) {
        const fb::InterpolatorKind kind = ip.kind();
        const unsigned bits = ip.quant_bits();
        if (!layout::quantizable(kind, bits)) {
            return fail("Q1: interpolator %zu (%s) cannot be quantized with %u bits", i,
                        fb::EnumNameInterpolatorKind(kind), bits);
        }
        if (ip.values() != nullptr || ip.strings() != nullptr) {
            return fail("Q1: interpolator %zu is quantized but also has exact values or strings", i);
        }
        const bool quat = kind == fb::InterpolatorKind::QuatRot;
        const std::uint32_t n = stride(kind);
        const std::uint64_t total = std::uint64_t{ip.key_count()} * quant_record_bits(quat, n, bits);
        const auto* packed = ip.quant_keys();
        if (!bit_stream(packed, total, "Q2", "interpolator", i)) return false;
        if (quat) {
            if (ip.quant_min() != nullptr || ip.quant_step() != nullptr) {
                return fail("Q3: interpolator %zu (QuatRot) has a quantization range", i);
            }
            const std::uint64_t record = quant_record_bits(true, 4, bits);
            for (std::uint64_t k = 0; k < ip.key_count(); ++k) {
                double sum = 0;
                for (unsigned c = 0; c < 3; ++c) {
                    const std::uint32_t q =
                        layout::read_bits(packed->data(), k * record + 3 + c * bits, bits);
                    if (q == 0) {
                        return fail("Q4: interpolator %zu key %llu has an invalid smallest-three component",
                                    i, static_cast<unsigned long long>(k));
                    }
                    const double x = dequantize_small(q, bits);
                    sum += x * x;
                }
                if (sum > 1) {
                    return fail(
                        "Q4: interpolator %zu key %llu is not a unit quaternion (smallest three too large)",
                        i, static_cast<unsigned long long>(k));
                }
            }
            return true;
        }
        if (len(ip.quant_min()) != n || len(ip.quant_step()) != n) {
            return fail("Q3: interpolator %zu does not have %u quantization minimums and steps", i, n);
        }
        const std::uint32_t top = (std::uint32_t{1} << bits) - 1;
        for (std::uint32_t c = 0; c < n; ++c) {
            const float min = ip.quant_min()->Get(c), step = ip.quant_step()->Get(c);
            if (!finite(min) || !finite(step) || step < 0 || !finite(dequantize(min, step, top))) {
                return fail("Q3: interpolator %zu has a quantization range that is not finite", i);
            }
            // Decoding is monotonic in q (step >= 0, one rounding), so every key decodes
            // within [min, dequantize(min, step, top)]: both ends bound them all.
            if (!key_value_in_range(min) || !key_value_in_range(dequantize(min, step, top))) {
                return fail("interpolator %zu has quantized keys beyond %g in magnitude", i, double{max_key_value});
            }
        }
        return true;
    }

    // P1-P3 of a decimal interpolator (dec_base present). Lengths are O(1)
    // per component; quaternions are decoded once per key, as exact
    // ones are checked once per key.
    bool decimal(const fb::Interpolator& ip, std::size_t i) {
        const fb::InterpolatorKind kind = ip.kind();
        if (string_keys(kind) || ip.quant_bits() != 0 || ip.quant_min() != nullptr || ip.quant_step() != nullptr ||
            ip.quant_keys() != nullptr || ip.values() != nullptr || ip.strings() != nullptr) {
            return fail("P1: interpolator %zu (%s) has decimal keys beside other keys", i,
                        fb::EnumNameInterpolatorKind(kind));
        }
        const std::uint32_t n = stride(kind);
        if (ip.dec_digits() > layout::max_dec_digits) return fail("P1: interpolator %zu has too many decimals", i);
        if (len(ip.dec_base()) != n || len(ip.dec_bits()) != n) {
            return fail("P2: interpolator %zu does not have %u decimal bases and widths", i, n);
        }
        std::uint64_t record = 0;
        for (std::uint32_t c = 0; c < n; ++c) {
            const unsigned bits = ip.dec_bits()->Get(c);
            if (bits > 32) return fail("P2: interpolator %zu has a decimal width over 32 bits", i);
            record += bits;
        }
        // P3 needs no check: |base + q| < 2^31 + 2^32 and d >= 0, so every
        // decoded value is finite and within max_key_value.
        static_assert(2147483648.0 + 4294967295.0 < double{max_key_value});
        const std::uint64_t total = std::uint64_t{ip.key_count()} * record;
        const auto* packed = ip.dec_keys();
        if (!bit_stream(packed, total, "P2", "interpolator", i)) return false;
        if (kind == fb::InterpolatorKind::QuatRot) {
            const KeyReader keys(ip);
            for (std::uint32_t k = 0; k < ip.key_count(); ++k) {
                float q[4];
                keys.read(k, q);
                if (!unit(q[0], q[1], q[2], q[3])) {
                    return fail("interpolator %zu has a quaternion that is not a unit one", i);
                }
            }
        }
        return true;
    }

    bool interpolators() {
        const std::size_t strings = len(d_.strings());
        for (std::size_t i = 0; i < len(d_.interpolators()); ++i) {
            const fb::Interpolator* ip = table_at(d_.interpolators(), i);
            const fb::InterpolatorKind kind = ip->kind();
            if (!in_enum(kind, fb::InterpolatorKind::MAX)) return fail("E1: interpolator %zu has an unknown kind", i);
            if (ip->key_count() == 0 || ip->keys_per_tick() == 0) return fail("I1: interpolator %zu has no keys", i);
            if (ip->key_count() > 0x7fffffffU) return fail("I1: interpolator %zu has too many keys", i);
            const std::uint64_t items = std::uint64_t{ip->key_count()} * stride(kind);
            if (ip->dec_base() != nullptr) {
                if (!decimal(*ip, i)) return false;
            } else if (ip->dec_digits() != 0 || ip->dec_bits() != nullptr || ip->dec_keys() != nullptr) {
                return fail("P1: interpolator %zu is not decimal but has decimal keys", i);
            } else if (ip->quant_bits() != 0) {
                if (!quantized(*ip, i)) return false;
            } else if (ip->quant_min() != nullptr || ip->quant_step() != nullptr ||
                       ip->quant_keys() != nullptr) {
                return fail("Q1: interpolator %zu is not quantized but has quantized keys", i);
            } else if (string_keys(kind)) {
                if (len(ip->strings()) != items || ip->values() != nullptr) {
                    return fail("I2: interpolator %zu does not have %llu string keys", i, static_cast<unsigned long long>(items));
                }
                for (fbs::uoffset_t s = 0; s < ip->strings()->size(); ++s) {
                    if (ip->strings()->Get(s) >= strings) return fail("I2: interpolator %zu names a string that does not exist", i);
                }
            } else {
                if (len(ip->values()) != items || ip->strings() != nullptr) {
                    return fail("I2: interpolator %zu does not have %llu values", i, static_cast<unsigned long long>(items));
                }
                const bool in_range = all_key_values_in_range(ip->values()->data(), ip->values()->size());
                for (fbs::uoffset_t v = 0; v < ip->values()->size() && !in_range; ++v) {
                    if (!finite(ip->values()->Get(v))) return fail("I5: interpolator %zu has a value that is not finite", i);
                    if (!key_value_in_range(ip->values()->Get(v))) {
                        return fail("interpolator %zu has a key value beyond %g in magnitude", i, double{max_key_value});
                    }
                }
                if (kind == fb::InterpolatorKind::QuatRot) {
                    const auto* v = ip->values();
                    const bool units = all_unit_quaternions(v->data(), v->size());
                    for (fbs::uoffset_t q = 0; q + 3 < v->size() && !units; q += 4) {
                        if (!unit(v->Get(q), v->Get(q + 1), v->Get(q + 2), v->Get(q + 3))) {
                            return fail("interpolator %zu has a quaternion that is not a unit one", i);
                        }
                    }
                }
            }
            if (!modifiers(ip->modifiers(), ip->tcb(), ip->key_count(), "interpolator", i)) return false;
            if (ip->spins() != nullptr && ip->spins()->size() != ip->key_count()) {
                return fail("I3: interpolator %zu has spins for a different number of keys", i);
            }
            // I5 says "present exactly for", but the compiler leaves the defaults
            // (axis 0 0 1, direction 0 1 0) unwritten: absent is accepted and means the default.
            if ((ip->axis() != nullptr && kind != fb::InterpolatorKind::AxisRot) ||
                (ip->direction() != nullptr && kind != fb::InterpolatorKind::Pos)) {
                return fail("I5: interpolator %zu has an axis or direction that its kind does not have", i);
            }
            if (!finite(ip->axis()) || !finite(ip->direction()) || !unit(ip->axis()) || !unit(ip->direction())) {
                return fail("I5: interpolator %zu has an axis or direction that is not a finite unit vector", i);
            }
            if (!in_enum(ip->color_component(), fb::ColorComponent::MAX) || !in_enum(ip->trail_type(), fb::TrailType::MAX)) {
                return fail("E1: interpolator %zu has an unknown colour component or trail type", i);
            }
        }
        return true;
    }

    bool animations() {
        const std::size_t n = len(d_.animations());
        // C1's segment-switch keys: a SegSwitch channel sets the visibility of
        // every segment its keys name, on every frame.
        std::uint64_t switch_keys = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const fb::Animation* a = table_at(d_.animations(), i);
            if (std::uint64_t{i} + a->descendant_count() >= n) return fail("A1: animation %zu has a subtree past the end", i);
            if (a->parent() >= 0) {
                const auto p = static_cast<std::size_t>(a->parent());
                if (p >= i) return fail("A1: animation %zu does not come after its parent", i);
                const fb::Animation* pa = d_.animations()->Get(u(p));
                if (std::uint64_t{i} + a->descendant_count() > std::uint64_t{p} + pa->descendant_count()) {
                    return fail("A1: animation %zu lies outside its parent's subtree", i);
                }
            } else if (a->parent() != -1) {
                return fail("A1: animation %zu has a negative parent", i);
            }
            if (a->target() < -1 || (a->target() >= 0 && static_cast<std::size_t>(a->target()) >= len(d_.targets()))) {
                return fail("A2: animation %zu names a target that does not exist", i);
            }
            if (a->timeline() < -1 || (a->timeline() >= 0 && static_cast<std::size_t>(a->timeline()) >= len(d_.timelines()))) {
                return fail("A2: animation %zu names a timeline that does not exist", i);
            }
            if (std::uint64_t{a->first_interpolator()} + a->interpolator_count() > len(d_.interpolators())) {
                return fail("A2: animation %zu names interpolators that do not exist", i);
            }
            if (a->interpolator_count() > 0 && a->timeline() < 0) return fail("A2: animation %zu has interpolators but no timeline", i);
            if (a->loop() > max_time || a->delay() > max_time || a->current_tick() > max_time ||
                a->accel_time() > max_time || a->decel_time() > max_time) {
                return fail("animation %zu has a time of 2^31 ticks or more", i);
            }
            if (a->timeline() >= 0) {
                const std::uint64_t ticks = Ticks(*d_.timelines()->Get(u(static_cast<std::size_t>(a->timeline())))).size();
                for (std::uint32_t k = 0; k < a->interpolator_count(); ++k) {
                    const fb::Interpolator* ip = d_.interpolators()->Get(a->first_interpolator() + k);
                    const bool ok = ip->keys_per_tick() == 1 ? ip->key_count() <= ticks
                                                             : ip->key_count() == ticks * ip->keys_per_tick();
                    if (!ok) return fail("I4: animation %zu has an interpolator whose keys do not fit its timeline", i);
                    if (ip->kind() == fb::InterpolatorKind::SegSwitch) switch_keys += ip->key_count();
                }
            }
            if (a->instance_of() >= 0) {
                const auto src = static_cast<std::size_t>(a->instance_of());
                if (src >= n || src == i) return fail("A3: animation %zu is an instance of an animation that does not exist", i);
                const fb::Animation* s = d_.animations()->Get(u(src));
                if (s->instance_of() != -1) return fail("A3: animation %zu is an instance of an instance", i);
                if (s->timeline() != a->timeline() || s->first_interpolator() != a->first_interpolator() ||
                    s->interpolator_count() != a->interpolator_count()) {
                    return fail("A3: animation %zu is an instance that does not share its source's keys", i);
                }
            } else if (a->instance_of() < -1) {
                return fail("A3: animation %zu has a negative instance_of", i);
            }
        }
        if (above(switch_keys, "segment-switch keys (of SegSwitch channels)", max_frame_count)) return false;
        // child_count, counted by walking each node's children (A1) without allocating:
        // children of i start at i + 1, each skipping its own subtree.
        for (std::size_t i = 0; i < n; ++i) {
            const fb::Animation* a = table_at(d_.animations(), i);
            std::size_t c = i + 1;
            const std::size_t end = i + 1 + a->descendant_count();
            std::uint32_t count = 0;
            while (c < end) {
                const fb::Animation* ch = d_.animations()->Get(u(c));
                if (ch->parent() != static_cast<std::int32_t>(i)) return fail("A1: animation %zu is not a child of %zu", c, i);
                ++count;
                c += 1 + ch->descendant_count();
            }
            if (c != end || count != a->child_count()) return fail("A1: animation %zu has a wrong child count", i);
            if (a->parent() == -1) {
                // Top-level subtrees tile [0, n): checked by the walk over roots below.
            }
        }
        std::size_t r = 0;
        while (r < n) {
            const fb::Animation* a = d_.animations()->Get(u(r));
            if (a->parent() != -1) return fail("A1: animation %zu is not top-level where a subtree ends", r);
            r += 1 + a->descendant_count();
        }
        return true;
    }

    bool reference(fb::RefKind kind, std::int32_t target, const char* what, std::size_t s, std::size_t i) {
        std::size_t size = 0;
        switch (kind) {
            case fb::RefKind::None:
                return target == -1 || fail("S1: sensor %zu %s %zu has a target index but no target kind", s, what, i);
            case fb::RefKind::Animation: size = len(d_.animations()); break;
            case fb::RefKind::Sensor: size = len(d_.sensors()); break;
            case fb::RefKind::Target: size = len(d_.targets()); break;
            default: return fail("E1: sensor %zu %s %zu has an unknown target kind", s, what, i);
        }
        if (target < 0 || static_cast<std::size_t>(target) >= size) {
            return fail("S1: sensor %zu %s %zu names a target that does not exist", s, what, i);
        }
        return true;
    }

    bool sensors() {
        for (std::size_t i = 0; i < len(d_.sensors()); ++i) {
            const fb::Sensor* s = table_at(d_.sensors(), i);
            if (s->delay() > max_time) return fail("sensor %zu has a delay of 2^31 ticks or more", i);
            for (std::size_t c = 0; c < len(s->conditions()); ++c) {
                const fb::Condition* x = s->conditions()->Get(u(c));
                if (!in_enum(x->event(), fb::Event::MAX)) return fail("E1: sensor %zu condition %zu has an unknown event", i, c);
                if (!reference(x->target_kind(), x->target(), "condition", i, c)) return false;
            }
            for (std::size_t a = 0; a < len(s->actions()); ++a) {
                const fb::Action* x = s->actions()->Get(u(a));
                // An unknown action type is allowed: players ignore it (E1).
                if (x->delay() > max_time || x->value_delay() > max_time) {
                    return fail("sensor %zu action %zu has a delay of 2^31 ticks or more", i, a);
                }
                if (!reference(x->target_kind(), x->target(), "action", i, a)) return false;
            }
        }
        return true;
    }

    const fb::Document& d_;
    Error* e_;
};

bool set(Error* e, ErrorCode code, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
bool set(Error* e, ErrorCode code, const char* fmt, ...) {
    if (e != nullptr) {
        e->code = code;
        va_list args;
        va_start(args, fmt);
        std::vsnprintf(e->message, sizeof e->message, fmt, args);
        va_end(args);
    }
    return false;
}

}  // namespace

const char* to_string(ErrorCode code) {
    switch (code) {
        case ErrorCode::ok: return "ok";
        case ErrorCode::too_small: return "too_small";
        case ErrorCode::too_large: return "too_large";
        case ErrorCode::bad_identifier: return "bad_identifier";
        case ErrorCode::truncated: return "truncated";
        case ErrorCode::damaged: return "damaged";
        case ErrorCode::unsupported_version: return "unsupported_version";
        case ErrorCode::malformed: return "malformed";
        case ErrorCode::invariant: return "invariant";
        case ErrorCode::out_of_memory: return "out_of_memory";
    }
    return "unknown";
}

std::optional<Program> Program::open(const std::uint8_t* data, std::size_t size, Error* error) {
    using flatbuffers::soffset_t;  // FLATBUFFERS_MIN_BUFFER_SIZE names them unqualified
    using flatbuffers::uoffset_t;
    if (error != nullptr) *error = Error{};
    if (data == nullptr || size < FLATBUFFERS_MIN_BUFFER_SIZE + trailer_size) {
        set(error, ErrorCode::too_small, "not an .hsfa file: %zu bytes", data == nullptr ? std::size_t{0} : size);
        return std::nullopt;
    }
    if (size >= FLATBUFFERS_MAX_BUFFER_SIZE) {
        set(error, ErrorCode::too_large, "not playable: %zu bytes (the limit is 2 GiB)", size);
        return std::nullopt;
    }
    if (!fb::DocumentBufferHasIdentifier(data)) {
        set(error, ErrorCode::bad_identifier, "not an .hsfa file: its identifier is not 'HSFA'");
        return std::nullopt;
    }
    switch (check_trailer(data, size)) {
        case TrailerCheck::ok: break;
        case TrailerCheck::missing:
            set(error, ErrorCode::truncated,
                "not a complete .hsfa file: its integrity trailer is missing (the file was cut short, "
                "extended, or written by something other than hsfanim compile)");
            return std::nullopt;
        case TrailerCheck::damaged:
            set(error, ErrorCode::damaged, "the .hsfa file is damaged: its checksum does not match its bytes");
            return std::nullopt;
    }
    size -= trailer_size;  // from here on, the FlatBuffer only
    Program p;
    if (reinterpret_cast<std::uintptr_t>(data) % 8 != 0) {
        p.copy_.reset(new (std::nothrow) std::uint8_t[size]);
        if (!p.copy_) {
            set(error, ErrorCode::out_of_memory, "out of memory copying %zu bytes to aligned storage", size);
            return std::nullopt;
        }
        std::memcpy(p.copy_.get(), data, size);
        data = p.copy_.get();
    }
    // The version is read before the full verification so that a newer major
    // gets its own message: the root table and its first field are checked by
    // hand here (the verifier would refuse a file whose layout changed).
    {
        fbs::Verifier::Options shallow;
        shallow.max_depth = 2;
        shallow.max_tables = 2;
        fbs::Verifier v(data, size, shallow);
        std::uint32_t root_offset = 0;
        std::memcpy(&root_offset, data, sizeof root_offset);
        if (root_offset >= 8 && root_offset <= size - 4) {
            const auto* root = reinterpret_cast<const fbs::Table*>(data + root_offset);
            if (root->VerifyTableStart(v) &&
                root->VerifyField<fb::FormatVersion>(v, fb::Document::VT_FORMAT_VERSION, 2)) {
                const auto* fv = root->GetStruct<const fb::FormatVersion*>(fb::Document::VT_FORMAT_VERSION);
                if (fv != nullptr && fv->major() != known_major) {
                    set(error, ErrorCode::unsupported_version,
                        "format version %u.%u is not playable: this runtime plays %u.x (the file is %s)", fv->major(),
                        fv->minor(), known_major, fv->major() > known_major ? "newer" : "older");
                    return std::nullopt;
                }
            }
        }
    }
    fbs::Verifier::Options limits;
    limits.max_depth = 16;  // the schema nests 4 deep
    limits.max_tables = static_cast<fbs::uoffset_t>(size / 4 + 1);
    fbs::Verifier verifier(data, size, limits);
    if (!fb::VerifyDocumentBuffer(verifier)) {
        set(error, ErrorCode::malformed, "not a valid .hsfa file: the FlatBuffers verifier refuses it");
        return std::nullopt;
    }
    const fb::Document* doc = fb::GetDocument(data);
    const fb::FormatVersion* fv = doc->format_version();
    if (fv->major() != known_major) {
        set(error, ErrorCode::unsupported_version, "format version %u.%u is not playable: this runtime plays %u.x",
            fv->major(), fv->minor(), known_major);
        return std::nullopt;
    }
    if (!Invariants(*doc, error).check()) return std::nullopt;
    p.doc_ = doc;
    p.minor_ = fv->minor();
    return p;
}

std::uint32_t Program::ticks_per_second() const { return doc_->ticks_per_second(); }
std::uint32_t Program::target_count() const { return static_cast<std::uint32_t>(len(doc_->targets())); }
std::uint32_t Program::animation_count() const { return static_cast<std::uint32_t>(len(doc_->animations())); }
std::uint32_t Program::sensor_count() const { return static_cast<std::uint32_t>(len(doc_->sensors())); }

std::size_t Program::target_path(std::uint32_t target, char* out, std::size_t capacity) const {
    if (target >= target_count()) {
        if (capacity > 0) out[0] = '\0';
        return 0;
    }
    const fb::Target* t = doc_->targets()->Get(target);
    const char* prefix = "";
    switch (t->kind()) {
        case fb::TargetKind::Spath: prefix = "SPATH:"; break;
        case fb::TargetKind::Tid: prefix = "TID:"; break;
        case fb::TargetKind::Hkey: prefix = "HKEY:"; break;
        case fb::TargetKind::None: prefix = "TOB:"; break;
    }
    const char* body = t->kind() == fb::TargetKind::None ? (t->name() != nullptr ? t->name()->c_str() : "")
                                                         : (t->descriptor() != nullptr ? t->descriptor()->c_str() : "");
    const char* role = "";
    switch (t->camera()) {
        case fb::CameraRole::None: break;
        case fb::CameraRole::Position: role = "/POSITION"; break;
        case fb::CameraRole::Target: role = "/TARGET"; break;
        case fb::CameraRole::TargetFree: role = "/TARGETFREE"; break;
        case fb::CameraRole::PositionFree: role = "/POSITIONFREE"; break;
        case fb::CameraRole::PositionTarget: role = "/POSITIONTARGET"; break;
        case fb::CameraRole::Camera: role = "/CAMERA"; break;
    }
    const int n = std::snprintf(out, capacity, "%s%s%s", prefix, body, role);
    return n < 0 ? 0 : static_cast<std::size_t>(n);
}

std::string_view Program::animation_name(std::uint32_t animation) const {
    if (animation >= animation_count()) return {};
    const fbs::String* s = doc_->animations()->Get(animation)->name();
    return s == nullptr ? std::string_view() : std::string_view(s->c_str(), s->size());
}

std::int32_t Program::find_animation(std::string_view name) const {
    for (std::uint32_t i = 0; i < animation_count(); ++i) {
        if (animation_name(i) == name) return static_cast<std::int32_t>(i);
    }
    return -1;
}

std::string_view Program::string(std::uint32_t index) const {
    if (index >= len(doc_->strings())) return {};
    const fbs::String* s = doc_->strings()->Get(index);
    return std::string_view(s->c_str(), s->size());
}

}  // namespace hsfanim::rt
