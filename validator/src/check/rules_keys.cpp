// Key rules K1-K4 (check.h): the values of each keyframe item against its
// interpolator (arity, unit quaternions, colours in 0..1, affine matrices),
// which modifiers each interpolator and the Timeline understand, and the
// InstanceCreate fields, the AxisRot axis, the Pos Direction and the Trail
// Weight.
//
// K3, what accepts which modifier (keys; the interpolator's Modifiers attribute
// is the same list unless said otherwise):
//
//   Pos ................ l t b d f fl ea *
//   Trail .............. l t b d ea *          (f, fl: a trail has no orientation)
//   QuatRot ............ l b d [es N] * r ea
//   AxisRot ............ l t b d ea            (+ v x y z, in Modifiers only)
//   Scale, Color ....... l t b d ea c
//   VertexMorph, ColorMorph  l d
//   Matrix, SegSwitch, AttSwitch, SegMove, InstanceCreate  d
//   Timeline entries and Modifiers  l t b d ea
//
// Decisions where DECISIONS.md and the HOOPS reference are silent:
// - '*' is accepted on keys only, never in a Modifiers attribute: "keep the
//   previous value" as a default for every key would turn every key into a
//   copy of the first, and HOOPS reads '*' per key (reference §6.7).
// - 'ea' is accepted on QuatRot keys. Easing remaps time within a segment,
//   whatever the curve, and it is accepted on AxisRot, Scale and Color; there
//   is no reason a rotation given as a quaternion should not ease when one
//   given as an angle does.
// - 't' is refused on QuatRot: Kochanek-Bartels is defined on vectors, and
//   the quaternion curves of the format are SLERP and squad (DECISIONS §3.4).
// - 'c' (HOOPS's "constant", which it tolerates and ignores on scale and
//   colour keys) stays accepted there, where it is documented as harmless,
//   and is refused elsewhere.
// - '[es N]' and 'r' are accepted in QuatRot's Modifiers as defaults for all
//   its keys; 'v' (the axis) only in AxisRot's Modifiers, never on a key.
//
// K1 further: a '*' key without numbers is complete on Pos, Trail and
// QuatRot; a key that holds a string where numbers are expected is a
// KEY_ARITY ("0 numbers and a string"), so that a bare misspelt word is not
// silently read as nothing. Values are judged (K2) only on keys of the right
// arity, so one mistake gives one diagnostic.
// K2 also covers TargetObject Rotation, the other quaternion of the format,
// and the magnitudes the format holds (limits.h: kMaxKeyValue for key values
// and a TargetObject's Pivot and Scale, kMaxTcb for [t T C B] wherever it is
// written), as NUMBER_INVALID.
// K2 and K4: a quaternion, axis or direction is zero when it has no length
// to normalise (check::zero_length), also when its tiny components only
// underflow to it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/interpolator_traits.h"
#include "hsfanim/check/limits.h"
#include "hsfanim/check/streamed_keys.h"
#include "rules.h"

namespace hsfanim::check {
namespace {

using diag::Code;
using model::InterpKind;
using model::Modifiers;
using model::ModKind;

// Every finding of these rules goes through here: to the sink, or, while
// StreamedKeys judges keys as the document is read, to its record.
void emit(const Context& ctx, Code code, model::Offset at, std::vector<std::string> args,
          const std::string& path) {
    ctx.emit({code, at, std::move(args), path});
}

// ---- modifier applicability (K3) --------------------------------------------------------

const char* canonical_name(ModKind k) {
    switch (k) {
        case ModKind::linear: return "l";
        case ModKind::tcb: return "t";
        case ModKind::hermite: return "b";
        case ModKind::discrete: return "d";
        case ModKind::follow: return "f";
        case ModKind::follow_linear: return "fl";
        case ModKind::ease: return "ea";
        case ModKind::hold: return "*";
        case ModKind::spins: return "es";
        case ModKind::relative: return "r";
        case ModKind::axis: return "v";
        case ModKind::constant: return "c";
    }
    return "?";
}

constexpr bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// The modifier's name as written at `at`: "fl", "*", or "es" for "[es 2]". A token that came
// out of a character reference has no letters at its offset; its canonical name serves then.
std::string written_name(const Context& ctx, const Modifiers::Token& token) {
    const std::string_view src = ctx.doc.source->text();
    std::size_t i = token.at;
    if (i < src.size() && src[i] == '*') return "*";
    if (i < src.size() && src[i] == '[') {
        ++i;
        while (i < src.size() &&
               (src[i] == ' ' || src[i] == '\t' || src[i] == '\n' || src[i] == '\r')) {
            ++i;
        }
    }
    const std::size_t begin = i;
    while (i < src.size() && is_letter(src[i])) ++i;
    if (i == begin) return canonical_name(token.kind);
    return std::string(src.substr(begin, i - begin));
}

const char* article(std::string_view noun) {
    return !noun.empty() && std::string_view("AEIOU").find(noun.front()) != std::string_view::npos
               ? "an "
               : "a ";
}

void check_modifiers(const Context& ctx, const Modifiers& m, ModSet accepted,
                     const std::string& what, const std::string& path) {
    for (std::uint8_t i = 0; i < m.token_count; ++i) {
        const Modifiers::Token& token = m.tokens[i];
        if ((accepted & mod_bit(token.kind)) != 0) continue;
        emit(ctx, Code::MODIFIER_NOT_APPLICABLE, token.at, {written_name(ctx, token), what}, path);
    }
}

// ---- arity (K1) -------------------------------------------------------------------------

// True when the key has the numbers K2 can judge.
bool check_arity(const Context& ctx, const model::Interpolator& ip, const model::Key& key) {
    const InterpolatorTraits& a = traits(ip.kind);
    if (a.numbers == 0) {
        if (!key.has_text || key.count != 0) {
            emit(ctx, Code::KEY_STRING_EXPECTED, key.at, {interpolator_label(ip), item_text(ctx, key)},
                 ip.path);
        }
        return false;
    }
    const bool hold = ip.modifiers_of(key).hold;
    if (a.hold_may_be_empty && hold && key.count == 0 && !key.has_text) return false;
    if (key.count == a.numbers && !key.has_text) return true;
    std::string noun = key.count == 1 ? "number" : "numbers";
    if (key.has_text) noun += " and a string";
    std::string expected = a.expected;
    if (a.hold_may_be_empty && hold) expected += ", or none after '*'";
    emit(ctx, Code::KEY_ARITY, key.at, {interpolator_label(ip), std::to_string(key.count), noun, expected},
         ip.path);
    return false;
}

// ---- values (K2) ------------------------------------------------------------------------

std::string compact(double v) { return fmt::format("{:g}", v); }

void check_quaternion(const Context& ctx, const double* q, model::Offset at,
                      const std::string& path) {
    if (zero_length(q, 4)) {
        emit(ctx, Code::KEY_QUAT_ZERO, at, {}, path);
        return;
    }
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    // 0.01 accepts the six decimals HOOPS writes (0.707107) and hand-typed
    // values such as 0.7071, while catching swapped or mistyped components.
    if (std::fabs(len - 1) > 0.01) {
        emit(ctx, Code::KEY_QUAT_NOT_UNIT, at, {fmt::format("{:.4g}", len)}, path);
    }
}

// A key's numbers against the format's range (limits.h): the first one
// outside it, once per key. QuatRot keys are normalised, so any finite one fits.
void check_magnitudes(const Context& ctx, const model::Interpolator& ip, const model::Key& key) {
    if (ip.kind == InterpKind::quat_rot) return;
    const double* v = ip.numbers.data() + key.first;
    for (std::size_t i = 0; i < key.count; ++i) {
        if (key_value_in_range(v[i])) continue;
        emit(ctx, Code::NUMBER_INVALID, key.at, {number_text(v[i]), kKeyValueRange}, ip.path);
        return;
    }
}

// The [t T C B] parameters of `m` against kMaxTcb: the first one outside it,
// at the 't' that carries it.
void check_tcb(const Context& ctx, const Modifiers& m, const std::string& path) {
    for (std::uint8_t i = 0; i < m.token_count; ++i) {
        if (m.tokens[i].kind != ModKind::tcb) continue;
        for (const double p : {m.tension, m.continuity, m.bias}) {
            if (tcb_in_range(p)) continue;
            emit(ctx, Code::NUMBER_INVALID, m.tokens[i].at, {number_text(p), kTcbRange}, path);
            return;
        }
        return;
    }
}

// A TargetObject's Pivot or Scale against kMaxKeyValue.
void check_vector(const Context& ctx, const model::Attr<model::Vec3>& attr, const std::string& path) {
    if (!attr.value) return;
    for (const double v : *attr.value) {
        if (key_value_in_range(v)) continue;
        emit(ctx, Code::NUMBER_INVALID, attr.value_at, {number_text(v), kKeyValueRange}, path);
        return;
    }
}

void check_values(const Context& ctx, const model::Interpolator& ip, const model::Key& key) {
    check_magnitudes(ctx, ip, key);
    const double* v = ip.numbers.data() + key.first;
    switch (ip.kind) {
        case InterpKind::quat_rot: check_quaternion(ctx, v, key.at, ip.path); break;
        case InterpKind::color:
            for (std::size_t i = 0; i < 3; ++i) {
                if (v[i] < 0 || v[i] > 1) {
                    emit(ctx, Code::KEY_COLOR_RANGE, key.at, {compact(v[i])}, ip.path);
                }
            }
            break;
        case InterpKind::matrix: {
            // HOOPS order, row vectors: the last column is (0 0 0 1).
            constexpr double tolerance = 1e-6;
            for (const std::size_t i :
                 {std::size_t{3}, std::size_t{7}, std::size_t{11}, std::size_t{15}}) {
                const double expected = i == 15 ? 1.0 : 0.0;
                if (std::fabs(v[i] - expected) > tolerance) {
                    emit(ctx, Code::KEY_MATRIX_NOT_AFFINE, key.at,
                         {std::to_string(i), compact(v[i]), compact(expected)}, ip.path);
                }
            }
            break;
        }
        default: break;
    }
}

// ---- instance keys, axis, direction, weight (K4) ----------------------------------------

bool three_fields(std::string_view text) {
    const std::size_t a = text.find("$$");
    if (a == std::string_view::npos) return false;
    const std::size_t b = text.find("$$", a + 2);
    if (b == std::string_view::npos) return false;
    // The segment to create and the one to include are targets and cannot be empty; the colour
    // may be, meaning none is set.
    return a != 0 && b != a + 2 && text.find("$$", b + 2) == std::string_view::npos;
}

bool is_zero(const model::Vec3& v) { return zero_length(v.data(), v.size()); }

void check_interpolator(const Context& ctx, const model::Interpolator& ip) {
    const std::string element = model::element_name(ip.kind);

    check_modifiers(ctx, ip.modifiers, traits(ip.kind).default_modifiers,
                    std::string("the Modifiers of ") + article(element) + element,
                    ip.path + "/@Modifiers");
    check_tcb(ctx, ip.modifiers, ip.path + "/@Modifiers");
    if (ip.kind == InterpKind::axis_rot && ip.modifiers.axis && is_zero(*ip.modifiers.axis)) {
        emit(ctx, Code::AXIS_ZERO, ip.modifiers_attr.value_at, {}, ip.path + "/@Modifiers");
    }
    if (ip.kind == InterpKind::pos && ip.direction.value && is_zero(*ip.direction.value)) {
        emit(ctx, Code::DIRECTION_ZERO, ip.direction.value_at, {}, ip.path + "/@Direction");
    }
    if (ip.kind == InterpKind::trail && ip.weight.value &&
        (*ip.weight.value < kMinWeight || *ip.weight.value > kMaxWeight)) {
        emit(ctx, Code::NUMBER_INVALID, ip.weight.value_at, {ip.weight.text, "; Weight must fit in 32 bits"},
             ip.path + "/@Weight");
    }

    // Keys judged as they were read (StreamedKeys) are gone: their findings come back here.
    const StreamedKeys::Judged* judged =
        ctx.options.streamed != nullptr ? ctx.options.streamed->find(ip) : nullptr;
    if (judged == nullptr) {
        check_key_items(ctx, ip);
        return;
    }
    ctx.replay(judged->findings);
}

void check_timeline(const Context& ctx, const model::Timeline& t) {
    check_modifiers(ctx, t.modifiers, kTimelineModifiers, "the Modifiers of a Timeline",
                    t.path + "/@Modifiers");
    check_tcb(ctx, t.modifiers, t.path + "/@Modifiers");
    if (t.dropped_entries == 0) {
        check_entry_modifiers(ctx, t);
    } else if (const auto* judged = ctx.options.streamed->find(t)) {
        ctx.replay(judged->modifiers);
    }
}

}  // namespace

void check_entry_modifiers(const Context& ctx, const model::Timeline& t) {
    for (const model::TimelineEntry& e : t.entries) {
        check_modifiers(ctx, t.modifiers_of(e), kTimelineModifiers, "a Timeline entry", t.path);
        check_tcb(ctx, t.modifiers_of(e), t.path);
    }
}

void check_key_items(const Context& ctx, const model::Interpolator& ip) {
    const std::string element = model::element_name(ip.kind);
    const std::string key_what = article(element) + element + " key";
    const ModSet key_mods = traits(ip.kind).key_modifiers;
    for (const model::Key& key : ip.keys) {
        // A key the parser refused has partial values; judging them would repeat its error.
        if (!key.refused) {
            if (check_arity(ctx, ip, key)) check_values(ctx, ip, key);
            if (ip.kind == InterpKind::instance_create && key.has_text && key.count == 0 &&
                !three_fields(ip.text_of(key))) {
                emit(ctx, Code::KEY_INSTANCE_FIELDS, key.at, {std::string(ip.text_of(key))}, ip.path);
            }
        }
        check_modifiers(ctx, ip.modifiers_of(key), key_mods, key_what, ip.path);
        check_tcb(ctx, ip.modifiers_of(key), ip.path);
    }
}

void check_keys(const Context& ctx) {
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        // An instance's own Timeline and interpolators are ignored (rules_instancing says so);
        // judging their contents would only add noise.
        if (a.is_instance()) continue;
        for (const model::Timeline& t : a.node->timelines) check_timeline(ctx, t);
        for (const model::Interpolator& ip : a.node->interpolators)
            check_interpolator(ctx, ip);
    }
    for (const model::TargetObject& t : ctx.doc.animdef.target_objects) {
        check_vector(ctx, t.pivot, t.path + "/@Pivot");
        check_vector(ctx, t.scale, t.path + "/@Scale");
        if (t.rotation.value) {
            check_quaternion(ctx, t.rotation.value->data(), t.rotation.value_at,
                             t.path + "/@Rotation");
        }
    }
}

}  // namespace hsfanim::check
