// HOOPS portability rules H1 (check.h), run only with CheckOptions::hoops
// (`hsfanim lint --hoops`). This toolchain implements the specification
// (DECISIONS.md §6); these warnings say where HOOPS/MVO, the original player,
// would read or play the same file differently. Sections (§) are those of
// hoops-mvo-reference.md.
//
// HOOPS_IGNORED: what HOOPS reads past without acting on it.
//   I1  SubTarget elements (§3.3).
//   I2  Animdef File (§3.1).
//   I3  Animdef Delay other than 0 (§3.1, §6.2: stored, never used).
//   I4  HKEY: targets (§7.1: documented, not implemented).
//   I5  RLoop other than 0 (§6.3, §13.5: no ping-pong looping).
//   I6  CurrentTick other than 0 (§6.1, §13.6: a runtime notion only).
//   I7  AccelTime and DecelTime other than 0 (§3.4: not attributes there).
//   I8  Condition IdleOnly other than 0 (§8.2: no idle-only flag).
//   I9  TargetObject Rotation and Scale other than the identity (§3.2, §13.8).
//   I10 the actions RESET, RESTART, INFOTEXT, LOADURL (§8.3).
//   I11 Animation with InstanceOf: HOOPS skips it and its children (§3.4,
//       §7.5). The other checks skip that subtree too: HOOPS never sees it.
//   I12 the camera words CAMERAPOS and CAMERATARGET as the last component of
//       a segment path (§7.2: it knows POSITION, TARGET, ...).
//   I13 the Timeline's Modifiers attribute, unless only 'l' (§5: HOOPS has no
//       velocity curves and plays ticks linearly).
//   I14 key modifiers HOOPS does not have for the interpolator, TCB ('t',
//       '[t T C B]') above all: HOOPS plays such keys as its default (§4.1,
//       §4.3-§4.5, §13.10). Scale and colour keys: see U16.
//   I15 a delayed ACTIVATE (a Value) of a sensor with Active="0": the delay
//       is serviced only for sensors active by default, so it never fires
//       (§8.1).
//   I16 an interpolator's Modifiers attribute: HOOPS reads modifiers from
//       each key only, and from AxisRot's Modifiers only the axis (§3.6).
//       Not reported when it asks for what HOOPS plays anyway: 'l' where
//       HOOPS is linear, 'd' on step interpolators, 'b' (squad) on QuatRot.
//   I17 PosInterpolator FollowPath and Direction: HOOPS follows the path only
//       on 'f'/'fl' keys, always turning the local y axis (§4.1, §6.10).
//   I18 Sensor and Action Delay other than 0 (§3.7, §3.9: no such attributes).
//   I19 the events ONCLICK and ONANINIMRUNNING, which HOOPS's reader does not
//       know and drops with their condition (§8.2).
//
// HOOPS_PLAYS_DIFFERENTLY: what HOOPS plays, but not as here.
//   P1  Loop of 2 or more: HOOPS repeats forever (§6.3; DECISIONS §5.1).
//   P2  QuatRot segments whose curve differs: a key without 'l' is squad in
//       HOOPS, SLERP here unless marked 'b' (DECISIONS §3.4); a 'd' key holds
//       here. Once per interpolator (§4.2, §6.9).
//   P3  ACTIVATE of an animation restarts it in HOOPS and continues it here;
//       CONTINUE restarts, in HOOPS, an animation that is active by default
//       (§6.2, §8.3; DECISIONS §5.7).
//   P4  nested animations that inherit Target or Loop: HOOPS inherits
//       nothing (§3.4, §6.2; DECISIONS §5.5).
//   P5  nested animations with their own Delay or Active="0": ignored for
//       nested animations in HOOPS (§3.4, §6.2).
//   P6  nested animations with spline keys ('b', 'f': tangents are computed
//       only for top-level animations) or with quaternion keys in opposite
//       hemispheres (no sign fix for nested animations) (§6.6, §6.9). Other
//       quaternion keys are not reported: the sign fix is the only quaternion
//       preparation the reference names, and without a flip it changes nothing.
//   P7  nested animations that end after their top-level animation, which
//       stops updating them when it finishes (§6.2, §6.4).
//   P8  looping animations (their own Loop: HOOPS inherits none, P4) whose
//       first tick is above 0: HOOPS's period runs from tick 0, so each cycle
//       starts with dead time (§6.3 [Q]); runtime-min starts every cycle at
//       the first tick (DECISIONS §6). The first pass waits until the first
//       tick in both.
//   P9  '*' on a key other than the first: HOOPS reads a zero value (§6.7).
//   P10 animations inside a TargetObject without a Target of their own: HOOPS
//       does not apply the enclosing alias (§2, §3.4, §13.7).
//   P11 a non-zero Pivot of a target that is rotated, scaled or trailed: the
//       XSD makes Pivot the centre, HOOPS uses its negation (§6.8, §6.14).
//       §13.11 notes that MVO's own recorder writes the negated centre, so
//       HOOPS-written files are consistent with -Pivot; files written for
//       this toolchain are not, hence the warning whatever the origin.
//   P12 m = k*n keys for n ticks (k >= 2): HOOPS pairs key i with tick i
//       (§5; DECISIONS §4).
//   P13 top-level quaternion keys that HOOPS's sign fix negates: it replaces
//       the key and so loses its 'l' or '[es N]' (§6.9).
//   P14 delayed top-level animations that end after the longest Timeline,
//       in a document without sensors: HOOPS stops playing at the longest
//       Timeline without counting delays (§6.4).
//   P15 TrailInterpolator Type backward or full: HOOPS draws every trail
//       forward (§6.14).
//
// HOOPS_UNREADABLE: what HOOPS misreads, loses or crashes on.
//   U1  ANIM: naming a nested animation (HOOPS finds only top-level ones,
//       §7.4) or an animation that HOOPS skips (InstanceOf, I11).
//   U2  TOB: before its TargetObject in document order (§7.3).
//   U3  a TargetObject whose Path an earlier animation already targets and
//       that is referenced by TOB: HOOPS keeps the earlier unnamed object,
//       so the name never resolves (§7.3).
//   U4  segment paths that begin with the letters MODEL or SCENE but not
//       with the reserved word (SPATH:MODELS/x): HOOPS expands them (§7.2).
//   U5  bracketed timeline entries ([d 20], [20]): HOOPS reads them as
//       tick 0 (§5). (The brief lists timeline-entry modifiers as ignored;
//       the tick itself is lost, which is worse, so it is reported here.)
//   U6  bracketed switch keys: HOOPS strips only surrounding quotes and reads
//       the brackets into the path (§4.7).
//   U7  morph ids in brackets without quotes: HOOPS reads them as 0 (§4.9).
//   U8  bare string keys that end at a carriage return: HOOPS does not
//       separate at CR and reads it into the key (§1.3).
//   U9  a discrete ColorMorph key with UseFIndex="0": HOOPS crashes (§6.13).
//   U10 animations without a Timeline (grouping animations): HOOPS crashes
//       when it plays one (§3.4).
//   U11 numbers written with a leading '.' (.5): HOOPS skips the '.' and
//       reads 5 (§1.4).
//   U12 a tab or line break between two numbers of a bracketed key: HOOPS
//       separates them only at spaces and reads one number (§1.4).
//   U13 names of 256 bytes or more: HOOPS's name buffers hold 255 (§1.5).
//   U14 a comment or processing instruction whose '>' characters do not
//       balance: HOOPS ends it at the first unbalanced '>' (§1.2).
//   U15 markup HOOPS's tokenizer does not have: single-quoted attribute
//       values (§1.1), a tab or line break after a tag name (§1.2),
//       character and entity references (§1.1, not decoded), and comments,
//       processing instructions and CDATA inside list content (§1.3: items
//       end at the first '<').
//   U16 scale and colour keys with more than one single-letter modifier:
//       HOOPS tolerates one leading letter and misreads the rest (§4.4, §4.5).
//
// Considered and not reported, because HOOPS and this toolchain agree:
//   - m < n keys: both pair key i with tick i and hold the last key after
//     its tick; the unused ticks are TIMELINE_UNUSED's note.
//   - interpolators with zero keys: INTERPOLATOR_EMPTY is already an error,
//     and its explanation names the HOOPS crash.
//   - bare (unquoted) switch keys: HOOPS strips quotes only when present and
//     resolves the same text, and a bare word cannot hold a space in either
//     reader; only the CR case (U8) differs.
//   - defaults that agree: TicksPerSecond 10, Loop 0 and 1, Active 1, Delay
//     0, the AxisRot axis z, linear Pos keys, Direction 0 1 0.
//   - BehaviorManager for Animdef; targets without a known prefix (R1's).
//   - step interpolators (Matrix, switches) that HOOPS still shows key k at
//     exactly tick t(k+1): the two agree at every other instant.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rules.h"

namespace hsfanim::check {
namespace {

using diag::Code;
using model::InterpKind;
using model::ModKind;
using model::Offset;

// ---- shared ---------------------------------------------------------------------------------

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string num(double v) { return fmt::format("{:g}", v == 0 ? 0.0 : v); }

std::string attr_text(std::string_view name, std::string_view text) {
    return fmt::format("{}=\"{}\"", name, text);
}

std::string quoted(std::string_view s) { return fmt::format("'{}'", s); }

// The offset of `pos` within a text that starts at `at` in the source. A decoded text maps onto
// the source byte for byte only when no reference was expanded; otherwise `at` itself serves.
Offset at_in(const Context& ctx, std::string_view text, Offset at, std::size_t pos) {
    const std::string_view src = ctx.doc.source->text();
    if (at <= src.size() && src.size() - at >= text.size() && src.substr(at, text.size()) == text) {
        return at + static_cast<Offset>(pos);
    }
    return at;
}

char byte_at(const Context& ctx, std::size_t at) {
    const std::string_view src = ctx.doc.source->text();
    return at < src.size() ? src[at] : '\0';
}

// The item or modifier written at `at` (a bracketed group, a quoted string or a word), on one
// line and of bounded length, for messages.
std::string written_at(const Context& ctx, Offset at) {
    constexpr std::size_t max_len = 40;
    const std::string_view src = ctx.doc.source->text();
    std::size_t end = at;
    if (byte_at(ctx, at) == '[') {
        int depth = 0;
        for (; end < src.size(); ++end) {
            if (src[end] == '[') ++depth;
            if (src[end] == ']' && --depth == 0) break;
        }
        end = std::min(end + 1, src.size());
    } else if (byte_at(ctx, at) == '"') {
        end = src.find('"', at + 1);
        end = end == std::string_view::npos ? src.size() : end + 1;
    } else {
        while (end < src.size() && !is_space(src[end]) && src[end] != '<' && src[end] != ']') ++end;
    }
    std::string out;
    bool space = false;
    for (const char c : src.substr(at, end - at)) {
        if (is_space(c)) {
            space = true;
            continue;
        }
        if (space && !out.empty() && out.back() != '[') out += ' ';
        space = false;
        out += c;
    }
    if (out.size() > max_len) out = out.substr(0, max_len - 3) + "...";
    return out;
}

// HOOPS skips an Animation with InstanceOf together with everything inside it (I11).
bool hoops_skips(const Context& ctx, const ResolvedAnimation& a) {
    for (const ResolvedAnimation* p = &a;;) {
        if (p->is_instance()) return true;
        if (p->parent < 0) return false;
        p = &ctx.resolved.animations[static_cast<std::size_t>(p->parent)];
    }
}

std::string animation_phrase(const Context& ctx, const ResolvedAnimation& a) {
    if (a.name.empty()) return "the animation " + animation_label(ctx, a);
    return "animation " + quoted(a.name);
}

const ResolvedAnimation& top_level_of(const Context& ctx, const ResolvedAnimation& a) {
    const ResolvedAnimation* p = &a;
    while (p->parent >= 0) p = &ctx.resolved.animations[static_cast<std::size_t>(p->parent)];
    return *p;
}

const model::Timeline* first_timeline(const model::Animation& a) {
    if (a.timelines.empty() || a.timelines[0].entries.empty()) return nullptr;
    return &a.timelines[0];
}

// HOOPS reads Loop, Delay and Active as integers of the element itself: nothing is inherited.
std::int64_t own(const model::Attr<std::int64_t>& attr, std::int64_t fallback) {
    return attr.present ? attr.value_or(fallback) : fallback;
}

bool uses_target(InterpKind kind) {
    // SegSwitch and InstanceCreate act on the segments their keys name (§6.12).
    return kind != InterpKind::seg_switch && kind != InterpKind::instance_create;
}

bool uses_target(const model::Animation& a) {
    return std::any_of(a.interpolators.begin(), a.interpolators.end(),
                       [](const model::Interpolator& ip) { return uses_target(ip.kind); });
}

std::string ordinal_key(std::size_t index) { return "key " + std::to_string(index + 1); }

// Every target descriptor HOOPS would resolve, where it is written.
struct TargetUse {
    std::string_view text;
    Offset at = 0;
    std::string path;
};

void add_key_targets(const model::Interpolator& ip, std::vector<TargetUse>& out) {
    for (const model::Key& key : ip.keys) {
        if (!key.has_text) continue;
        const std::string_view text = ip.text_of(key);
        if (ip.kind == InterpKind::seg_switch || ip.kind == InterpKind::att_switch ||
            ip.kind == InterpKind::seg_move) {
            out.push_back({text, ip.text_at_of(key), ip.path});
        } else if (ip.kind == InterpKind::instance_create) {
            // "<create>$$<include>$$<colour>": the first two fields are targets (§4.8).
            const std::size_t a = text.find("$$");
            if (a == std::string_view::npos) continue;
            out.push_back({text.substr(0, a), ip.text_at_of(key), ip.path});
            const std::size_t b = text.find("$$", a + 2);
            const std::string_view second =
                text.substr(a + 2, b == std::string_view::npos ? b : b - a - 2);
            out.push_back({second, ip.text_at_of(key) + static_cast<Offset>(a + 2), ip.path});
        }
    }
}

std::vector<TargetUse> target_uses(const Context& ctx) {
    std::vector<TargetUse> out;
    const model::Animdef& root = ctx.doc.animdef;
    for (const model::TargetObject& t : root.target_objects) {
        if (t.path_attr.present) {
            out.push_back({t.path_attr.text, t.path_attr.value_at, t.path + "/@Path"});
        }
    }
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        if (hoops_skips(ctx, a)) continue;
        const model::Animation& n = *a.node;
        if (n.target.present) {
            out.push_back({n.target.text, n.target.value_at, n.path + "/@Target"});
        }
        for (const model::Interpolator& ip : n.interpolators) add_key_targets(ip, out);
    }
    for (const model::Sensor& s : root.sensors) {
        for (const model::Condition& c : s.conditions) {
            if (c.target.present) {
                out.push_back({c.target.text, c.target.value_at, c.path + "/@Target"});
            }
        }
        for (const model::Action& x : s.actions) {
            if (x.target.present) {
                out.push_back({x.target.text, x.target.value_at, x.path + "/@Target"});
            }
        }
    }
    std::sort(out.begin(), out.end(),
              [](const TargetUse& x, const TargetUse& y) { return x.at < y.at; });
    return out;
}

// ---- HOOPS_IGNORED ---------------------------------------------------------------------------

// I1
void sub_targets(const Context& ctx) {
    for (const model::TargetObject& t : ctx.doc.animdef.target_objects) {
        for (const model::SubTarget& s : t.sub_targets) {
            std::string what = "SubTarget";
            if (s.name.present && !s.name.text.empty()) what += " " + quoted(s.name.text);
            ctx.report(Code::HOOPS_IGNORED, s.at,
                       {what + " (it skips the element and animates the whole target)"}, s.path);
        }
    }
}

// I2, I3
void animdef_attributes(const Context& ctx) {
    const model::Animdef& root = ctx.doc.animdef;
    if (root.file.present) {
        ctx.report(Code::HOOPS_IGNORED, root.file.value_at,
                   {attr_text("File", root.file.text) + " (it loads no stage)"},
                   root.path + "/@File");
    }
    if (root.delay.value_or(0) != 0) {
        ctx.report(Code::HOOPS_IGNORED, root.delay.value_at,
                   {"the Animdef's " + attr_text("Delay", root.delay.text) +
                    " (it starts the animations without that delay)"},
                   root.path + "/@Delay");
    }
}

// I4
void hkey_target(const Context& ctx, const TargetUse& use) {
    if (parse_target(use.text).type != TargetType::hkey) return;
    ctx.report(
        Code::HOOPS_IGNORED, use.at,
        {"the target " + quoted(use.text) + " (HKEY: is documented but not implemented there)"},
        use.path);
}

// I5-I7: attributes of the specification's playback model that HOOPS does not have.
void playback_attribute(const Context& ctx, const model::Animation& n,
                        const model::Attr<std::int64_t>& attr, std::string_view name,
                        std::string_view consequence) {
    if (attr.value_or(0) == 0) return;
    ctx.report(Code::HOOPS_IGNORED, attr.value_at,
               {attr_text(name, attr.text) + " (" + std::string(consequence) + ")"},
               n.path + "/@" + std::string(name));
}

void playback_attributes(const Context& ctx, const model::Animation& n) {
    playback_attribute(ctx, n, n.rloop, "RLoop",
                       "it has no ping-pong loop and always plays forwards");
    playback_attribute(ctx, n, n.current_tick, "CurrentTick",
                       "it starts every animation at its beginning");
    playback_attribute(ctx, n, n.accel_time, "AccelTime",
                       "it does not ease the start of the animation");
    playback_attribute(ctx, n, n.decel_time, "DecelTime",
                       "it does not ease the end of the animation");
}

// I8
void idle_only(const Context& ctx, const model::Condition& c) {
    if (c.idle_only.value_or(0) == 0) return;
    ctx.report(Code::HOOPS_IGNORED, c.idle_only.value_at,
               {attr_text("IdleOnly", c.idle_only.text) +
                " (the event counts even while the target is animated)"},
               c.path + "/@IdleOnly");
}

// I9
void target_object_transform(const Context& ctx, const model::TargetObject& t) {
    if (const auto& q = t.rotation.value;
        q && !((*q)[0] == 0 && (*q)[1] == 0 && (*q)[2] == 0 && std::fabs((*q)[3]) == 1)) {
        ctx.report(
            Code::HOOPS_IGNORED, t.rotation.value_at,
            {attr_text("Rotation", t.rotation.text) + " (it keeps the segment's own rotation)"},
            t.path + "/@Rotation");
    }
    if (const auto& s = t.scale.value; s && !((*s)[0] == 1 && (*s)[1] == 1 && (*s)[2] == 1)) {
        ctx.report(Code::HOOPS_IGNORED, t.scale.value_at,
                   {attr_text("Scale", t.scale.text) + " (it keeps the segment's own scale)"},
                   t.path + "/@Scale");
    }
}

// I10
void spec_only_action(const Context& ctx, const model::Action& x) {
    constexpr std::array<std::string_view, 4> kSpecOnly = {"RESET", "RESTART", "INFOTEXT",
                                                           "LOADURL"};
    if (std::find(kSpecOnly.begin(), kSpecOnly.end(), x.type.text) == kSpecOnly.end()) return;
    ctx.report(Code::HOOPS_IGNORED, x.type.value_at,
               {"the action " + x.type.text +
                " (it implements only ACTIVATE, CONTINUE, DEACTIVATE, DOACTION and LOADFILE)"},
               x.path + "/@Type");
}

// I11
void instance_of(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    if (!a.is_instance()) return;
    ctx.report(Code::HOOPS_IGNORED, n.instance_of.value_at,
               {animation_phrase(ctx, a) + " with " + attr_text("InstanceOf", n.instance_of.text) +
                " (it skips the element and its children)"},
               n.path + "/@InstanceOf");
}

// I12
void camera_word(const Context& ctx, const TargetUse& use) {
    const TargetRef ref = parse_target(use.text);
    if (ref.type != TargetType::spath) return;
    const std::size_t slash = ref.descriptor.rfind('/');
    const std::size_t begin = slash == std::string_view::npos ? 0 : slash + 1;
    const std::string_view last = ref.descriptor.substr(begin);
    if (last != "CAMERAPOS" && last != "CAMERATARGET") return;
    ctx.report(
        Code::HOOPS_IGNORED, at_in(ctx, use.text, use.at, ref.descriptor_pos + begin),
        {"the camera word " + std::string(last) + " in " + quoted(use.text) +
         " (it knows POSITION and TARGET, and reads " + std::string(last) + " as a segment name)"},
        use.path);
}

// I13
void timeline_modifiers(const Context& ctx, const model::Timeline& t) {
    if (!t.modifiers_attr.present) return;
    bool linear = true;  // a linear velocity curve is what HOOPS plays anyway
    for (std::uint8_t i = 0; i < t.modifiers.token_count; ++i) {
        linear = linear && t.modifiers.tokens[i].kind == ModKind::linear;
    }
    if (linear) return;
    ctx.report(Code::HOOPS_IGNORED, t.modifiers_attr.value_at,
               {"the Timeline's " + attr_text("Modifiers", t.modifiers_attr.text) +
                " (it has no velocity curves)"},
               t.path + "/@Modifiers");
}

// What HOOPS plays instead of a key modifier it does not have for the interpolator (I14);
// nullptr when it has the modifier, or when K3 already refuses it here.
const char* hoops_lacks(InterpKind kind, ModKind m) {
    switch (kind) {
        case InterpKind::pos:
        case InterpKind::trail:
            if (m == ModKind::tcb) {
                return "it has no Kochanek-Bartels spline and plays the key linear";
            }
            return nullptr;
        case InterpKind::quat_rot:
            if (m == ModKind::ease) return "it eases only position keys";
            return nullptr;  // 'd' changes the curve: P2
        case InterpKind::axis_rot:
            if (m == ModKind::tcb || m == ModKind::hermite || m == ModKind::discrete ||
                m == ModKind::ease) {
                return "it reads no modifiers on AxisRotInterpolator keys and turns linearly";
            }
            return nullptr;
        case InterpKind::scale:
        case InterpKind::color:
            if (m == ModKind::tcb || m == ModKind::hermite || m == ModKind::discrete) {
                return "it tolerates one letter there but always interpolates linearly";
            }
            return nullptr;  // several letters or a group: U16
        default: return nullptr;
    }
}

// Scale and colour keys: HOOPS tolerates exactly one leading single-letter modifier (§4.4).
bool one_letter(const Context& ctx, const model::Modifiers& m) {
    if (m.token_count != 1) return false;
    const Offset at = m.tokens[0].at;
    return byte_at(ctx, at) != '[' && is_space(byte_at(ctx, at + 1));
}

void key_modifiers_lacking(const Context& ctx, const model::Interpolator& ip) {
    const bool scale_like = ip.kind == InterpKind::scale || ip.kind == InterpKind::color;
    for (const model::Key& key : ip.keys) {
        const model::Modifiers& m = ip.modifiers_of(key);
        if (scale_like && !one_letter(ctx, m)) continue;  // U16 says it
        for (std::uint8_t i = 0; i < m.token_count; ++i) {
            const char* instead = hoops_lacks(ip.kind, m.tokens[i].kind);
            if (instead == nullptr) continue;
            ctx.report(Code::HOOPS_IGNORED, m.tokens[i].at,
                       {"the modifier " + quoted(written_at(ctx, m.tokens[i].at)) + " on " +
                        interpolator_label(ip) + " keys (" + instead + ")"},
                       ip.path);
        }
    }
}

// I15
void delayed_sensor_activation(const Context& ctx, const model::Action& x) {
    if (x.type.text != "ACTIVATE") return;
    const TargetRef ref = parse_target(x.target.text);
    if (ref.type != TargetType::ssr || !x.value.present) return;
    // HOOPS reads the delay with atoi: "5 ticks" is 5, "soon" is 0 (no delay).
    const long long delay = std::atoll(x.value.text.c_str());
    if (delay <= 0) return;
    const auto it = ctx.resolved.sensors.find(ref.descriptor);
    if (it == ctx.resolved.sensors.end() || it->second->active.value_or(1) != 0) return;
    ctx.report(Code::HOOPS_IGNORED, x.value.value_at,
               {"ACTIVATE of " + quoted(x.target.text) + " with " +
                attr_text("Value", x.value.text) +
                " (it fires a delayed activation only for a sensor active by default, and " +
                quoted(ref.descriptor) + " has Active=\"0\")"},
               x.path + "/@Value")
        .note(ctx.at(it->second->active.value_at), "Active=\"0\" is here");
}

// Does a default modifier ask for what HOOPS plays anyway when it ignores the attribute (I16)?
bool hoops_plays_anyway(InterpKind kind, ModKind m) {
    switch (m) {
        case ModKind::linear:  // HOOPS's default everywhere but on quaternions (squad)
            return kind != InterpKind::quat_rot;
        case ModKind::hermite: return kind == InterpKind::quat_rot;  // 'b' asks for squad here
        case ModKind::discrete:
            return kind == InterpKind::matrix || kind == InterpKind::seg_switch ||
                   kind == InterpKind::att_switch || kind == InterpKind::seg_move ||
                   kind == InterpKind::instance_create;  // step interpolators (§6.12)
        case ModKind::constant:
        case ModKind::relative: return true;  // no effect in either
        case ModKind::axis: return kind == InterpKind::axis_rot;  // the one thing HOOPS reads
        default: return false;
    }
}

// I16
void interpolator_modifiers(const Context& ctx, const model::Interpolator& ip) {
    const model::Modifiers& m = ip.modifiers;
    if (!ip.modifiers_attr.present) return;
    bool agrees = true;
    for (std::uint8_t i = 0; i < m.token_count; ++i) {
        agrees = agrees && hoops_plays_anyway(ip.kind, m.tokens[i].kind);
    }
    if (agrees) return;
    const char* why = ip.kind == InterpKind::axis_rot ? "it reads only the axis [v x y z] there"
                                                      : "it reads modifiers only from each key";
    ctx.report(Code::HOOPS_IGNORED, ip.modifiers_attr.value_at,
               {attr_text("Modifiers", ip.modifiers_attr.text) + " on " + interpolator_label(ip) +
                " (" + why + ")"},
               ip.path + "/@Modifiers");
}

// I17
void follow_path_attributes(const Context& ctx, const model::Interpolator& ip) {
    if (ip.kind != InterpKind::pos) return;
    const bool follows = ip.follow_path.value_or(0) != 0;
    if (follows) {
        ctx.report(Code::HOOPS_IGNORED, ip.follow_path.value_at,
                   {attr_text("FollowPath", ip.follow_path.text) +
                    " (it follows the path only on keys marked f or fl)"},
                   ip.path + "/@FollowPath");
    }
    const bool f_keys = std::any_of(ip.keys.begin(), ip.keys.end(), [&ip](const model::Key& k) {
        return ip.modifiers_of(k).curve == model::Curve::follow ||
               ip.modifiers_of(k).curve == model::Curve::follow_linear;
    });
    const auto& d = ip.direction.value;
    if (d && (follows || f_keys) && !((*d)[0] == 0 && (*d)[1] == 1 && (*d)[2] == 0)) {
        ctx.report(Code::HOOPS_IGNORED, ip.direction.value_at,
                   {attr_text("Direction", ip.direction.text) +
                    " (it always turns the local y axis along the path)"},
                   ip.path + "/@Direction");
    }
}

// I18
void sensor_delays(const Context& ctx, const model::Sensor& s) {
    if (s.delay.value_or(0) != 0) {
        ctx.report(Code::HOOPS_IGNORED, s.delay.value_at,
                   {"the Sensor's " + attr_text("Delay", s.delay.text) +
                    " (it arms the sensor without delay)"},
                   s.path + "/@Delay");
    }
    for (const model::Action& x : s.actions) {
        if (x.delay.value_or(0) == 0) continue;
        ctx.report(Code::HOOPS_IGNORED, x.delay.value_at,
                   {"the Action's " + attr_text("Delay", x.delay.text) +
                    " (it runs the action without delay)"},
                   x.path + "/@Delay");
    }
}

// I19
void event_alias(const Context& ctx, const model::Condition& c) {
    const char* known = c.event.text == "ONCLICK"           ? "ONLCLICK"
                        : c.event.text == "ONANINIMRUNNING" ? "ONANIMRUNNING"
                                                            : nullptr;
    if (known == nullptr) return;
    ctx.report(Code::HOOPS_IGNORED, c.event.value_at,
               {"the condition with " + attr_text("Event", c.event.text) +
                " (its reader knows only " + known + " and drops the condition)"},
               c.path + "/@Event");
}

// ---- HOOPS_PLAYS_DIFFERENTLY -----------------------------------------------------------------

// P1
void loop_count(const Context& ctx, const model::Animation& n) {
    if (n.loop.value_or(0) < 2) return;
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.loop.value_at,
               {attr_text("Loop", n.loop.text) + ": HOOPS repeats forever for any Loop > 0"},
               n.path + "/@Loop");
}

// The curve of a quaternion segment: here, and in HOOPS, where only a key's own 'l' counts.
enum class QuatCurve : std::uint8_t { slerp, squad, hold };

QuatCurve our_quat_curve(const model::Interpolator& ip, const model::Key& key) {
    model::Curve c = ip.modifiers_of(key).curve;
    if (c == model::Curve::unset) c = ip.modifiers.curve;
    if (c == model::Curve::hermite) return QuatCurve::squad;
    if (c == model::Curve::discrete) return QuatCurve::hold;
    return QuatCurve::slerp;
}

// P2: once per interpolator and kind of difference, at the first key concerned.
void quaternion_curves(const Context& ctx, const model::Interpolator& ip) {
    if (ip.kind != InterpKind::quat_rot || ip.keys.size() < 2) return;
    bool told_slerp = false, told_hold = false;
    for (std::size_t i = 0; i + 1 < ip.keys.size(); ++i) {
        const model::Key& key = ip.keys[i];
        if (ip.modifiers_of(key).spins || ip.modifiers.spins) continue;  // spins take precedence in both
        const QuatCurve hoops =
            ip.modifiers_of(key).curve == model::Curve::linear ? QuatCurve::slerp : QuatCurve::squad;
        const QuatCurve ours = our_quat_curve(ip, key);
        if (ours == hoops) continue;
        if (ours == QuatCurve::slerp && !told_slerp) {
            told_slerp = true;
            ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, key.at,
                       {interpolator_label(ip) +
                        ": HOOPS interpolates keys without 'l' with squad, this "
                        "toolchain with SLERP; write 'l' for SLERP or 'b' for squad in both"},
                       ip.path);
        } else if (ours == QuatCurve::hold && !told_hold) {
            told_hold = true;
            ctx.report(
                Code::HOOPS_PLAYS_DIFFERENTLY, key.at,
                {interpolator_label(ip) + ": 'd' holds the key here, but HOOPS has no discrete "
                                          "quaternion keys and interpolates it with squad"},
                ip.path);
        }
    }
}

// P3
void animation_activation(const Context& ctx, const model::Action& x) {
    const bool activate = x.type.text == "ACTIVATE";
    if (!activate && x.type.text != "CONTINUE") return;
    const TargetRef ref = parse_target(x.target.text);
    if (ref.type != TargetType::anim) return;
    const int idx = ctx.resolved.find_animation(ref.descriptor);
    if (idx < 0) return;
    const ResolvedAnimation& a = ctx.resolved.animations[static_cast<std::size_t>(idx)];
    if (a.depth > 0 || hoops_skips(ctx, a)) return;  // U1
    const bool dormant = own(a.node->active, 1) == 0;
    std::string what;
    if (activate) {
        what = "ACTIVATE of " + quoted(x.target.text) +
               " restarts the animation in HOOPS but continues it here; " +
               (dormant ? "write CONTINUE to continue it in both"
                        : "HOOPS cannot continue an animation that is active by default, and "
                          "ignores RESTART");
    } else if (!dormant) {
        what = "CONTINUE of " + quoted(x.target.text) +
               " continues the animation here, but HOOPS restarts an animation that is active by "
               "default";
    } else {
        return;
    }
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, x.type.value_at, {what}, x.path + "/@Type");
}

// The animation or TargetObject an inherited value comes from, for messages.
std::string enclosing_phrase(const ResolvedAnimation& a) {
    if (a.enclosing == nullptr || !a.enclosing->name.present || a.enclosing->name.text.empty()) {
        return "TargetObject";
    }
    return "TargetObject " + quoted(a.enclosing->name.text);
}

std::string source_phrase(const Context& ctx, const ResolvedAnimation& a, int from) {
    if (from >= 0) {
        return animation_phrase(ctx, ctx.resolved.animations[static_cast<std::size_t>(from)]);
    }
    return "the enclosing " + enclosing_phrase(a);
}

// P4
void nested_inheritance(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    if (a.depth == 0) return;
    if ((!n.target.present || n.target.text.empty()) && !a.target.value.empty() && uses_target(n)) {
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.at,
                   {"nested " + animation_phrase(ctx, a) +
                    " has no Target of its own, and HOOPS does not inherit " +
                    quoted(a.target.value) + " from " + source_phrase(ctx, a, a.target.from) +
                    ", so it animates nothing there; write Target=\"" + a.target.value + "\""},
                   n.path);
    }
    if (!n.loop.present && a.loop.value > 0 && !n.timelines.empty()) {
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.at,
                   {"nested " + animation_phrase(ctx, a) + " inherits Loop=\"" +
                    std::to_string(a.loop.value) + "\" from " + source_phrase(ctx, a, a.loop.from) +
                    ", but HOOPS inherits no Loop and plays it once"},
                   n.path);
    }
}

// P5
void nested_delay_active(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    if (a.depth == 0) return;
    if (n.delay.value_or(0) != 0) {
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.delay.value_at,
                   {attr_text("Delay", n.delay.text) + " on nested " + animation_phrase(ctx, a) +
                    ": HOOPS ignores Delay on nested animations and starts it with its parent"},
                   n.path + "/@Delay");
    }
    if (n.active.present && n.active.value_or(1) == 0) {
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.active.value_at,
                   {attr_text("Active", n.active.text) + " on nested " + animation_phrase(ctx, a) +
                    ": HOOPS ignores Active on nested animations and plays it with its parent"},
                   n.path + "/@Active");
    }
}

double quat_dot(const model::Interpolator& ip, const model::Key& p, const model::Key& q) {
    const double* a = ip.numbers.data() + p.first;
    const double* b = ip.numbers.data() + q.first;
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

bool is_quat(const model::Key& k) { return k.count == 4 && !k.has_text; }

// P6
void nested_curves(const Context& ctx, const ResolvedAnimation& a, const model::Interpolator& ip) {
    if (a.depth == 0) return;
    if (ip.kind == InterpKind::pos || ip.kind == InterpKind::trail) {
        for (std::size_t i = 0; i + 1 < ip.keys.size(); ++i) {
            const model::Curve c = ip.modifiers_of(ip.keys[i]).curve;
            if (c != model::Curve::hermite && c != model::Curve::follow) continue;
            ctx.report(
                Code::HOOPS_PLAYS_DIFFERENTLY, ip.keys[i].at,
                {interpolator_label(ip) + " of nested " + animation_phrase(ctx, a) +
                 " has spline keys ('" + (c == model::Curve::hermite ? "b" : "f") +
                 "'), whose tangents HOOPS computes only in top-level animations, so it plays them "
                 "unpredictably"},
                ip.path);
            return;
        }
    }
    if (ip.kind == InterpKind::quat_rot) {
        for (std::size_t i = 0; i + 1 < ip.keys.size(); ++i) {
            const model::Key& p = ip.keys[i];
            const model::Key& q = ip.keys[i + 1];
            if (!is_quat(p) || !is_quat(q) || quat_dot(ip, p, q) >= 0) continue;
            ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, q.at,
                       {ordinal_key(i) + " and " + ordinal_key(i + 1) + " of " +
                        interpolator_label(ip) + " in nested " + animation_phrase(ctx, a) +
                        " lie in opposite hemispheres: HOOPS fixes signs only in top-level "
                        "animations and turns the long way"},
                       ip.path);
            return;
        }
    }
}

// P7
void nested_past_parent(const Context& ctx, const ResolvedAnimation& a) {
    if (a.depth == 0) return;
    const ResolvedAnimation& top = top_level_of(ctx, a);
    const model::Timeline* mine = first_timeline(*a.node);
    const model::Timeline* theirs = first_timeline(*top.node);
    // A looping child has no end of its own to compare; a looping top level never finishes.
    if (mine == nullptr || theirs == nullptr || own(top.node->loop, 0) > 0 ||
        own(a.node->loop, 0) > 0) {
        return;
    }
    const std::int64_t end = mine->entries.back().tick;
    const std::int64_t top_end = theirs->entries.back().tick;
    if (end <= top_end) return;
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, mine->entries.back().at,
               {"nested " + animation_phrase(ctx, a) + " ends at tick " + std::to_string(end) +
                ", after " + animation_phrase(ctx, top) + " at tick " + std::to_string(top_end) +
                ": HOOPS stops updating nested animations when their top-level animation finishes"},
               mine->path)
        .note(ctx.at(theirs->entries.back().at), "the top-level animation ends here");
}

// P8
void loop_dead_time(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    const model::Timeline* t = first_timeline(n);
    if (t == nullptr || own(n.loop, 0) <= 0) return;
    const std::int64_t first = t->entries.front().tick;
    const std::int64_t last = t->entries.back().tick;
    if (first <= 0 || last <= first) return;
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, t->entries.front().at,
               {"a looping Timeline that starts at tick " + std::to_string(first) +
                ": HOOPS repeats the span from tick 0 to " + std::to_string(last) +
                ", so each cycle begins with " + std::to_string(first) +
                " ticks in which nothing moves; here every cycle after the first starts at tick " +
                std::to_string(first)},
               t->path);
}

// P9
void hold_after_first(const Context& ctx, const model::Interpolator& ip) {
    if (ip.kind != InterpKind::pos && ip.kind != InterpKind::trail &&
        ip.kind != InterpKind::quat_rot) {
        return;
    }
    const char* zero = ip.kind == InterpKind::quat_rot ? "the zero quaternion" : "(0, 0, 0)";
    for (std::size_t i = 1; i < ip.keys.size(); ++i) {
        const model::Key& key = ip.keys[i];
        if (!ip.modifiers_of(key).hold) continue;
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, key.at,
                   {"'*' on " + ordinal_key(i) + " of " + interpolator_label(ip) +
                    " keeps the previous value here, but HOOPS honours '*' only on the first "
                    "key and reads " + zero},
                   ip.path);
    }
}

// P10
void enclosed_without_target(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    if (a.depth > 0 || a.enclosing == nullptr || (n.target.present && !n.target.text.empty())) {
        return;
    }
    if (a.target.value.empty() || !uses_target(n)) return;
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.at,
               {animation_phrase(ctx, a) +
                " has no Target of its own, and HOOPS does not apply the enclosing " +
                enclosing_phrase(a) + ", so it animates nothing there; write Target=\"" +
                a.target.value + "\""},
               n.path);
}

bool rotates_or_scales(const model::Animation& n) {
    for (const model::Interpolator& ip : n.interpolators) {
        switch (ip.kind) {
            case InterpKind::quat_rot:
            case InterpKind::axis_rot:
            case InterpKind::scale:
            case InterpKind::trail: return true;
            case InterpKind::pos:
                for (const model::Key& k : ip.keys) {
                    if (ip.modifiers_of(k).curve == model::Curve::follow ||
                        ip.modifiers_of(k).curve == model::Curve::follow_linear) {
                        return true;
                    }
                }
                break;
            default: break;
        }
    }
    return false;
}

bool same_spath(std::string_view a, std::string_view b) {
    const TargetRef x = parse_target(a);
    const TargetRef y = parse_target(b);
    return x.type == TargetType::spath && y.type == TargetType::spath &&
           x.descriptor == y.descriptor;
}

// Does HOOPS apply `t` to an animation that rotates, scales or trails it? HOOPS reads each
// animation's own Target only (P4, P10), and shares one object per path (§3.2).
bool pivot_used(const Context& ctx, const model::TargetObject& t) {
    const std::string tob = t.name.present ? "TOB:" + t.name.text : std::string();
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        const model::Animation& n = *a.node;
        if (hoops_skips(ctx, a) || !n.target.present || !rotates_or_scales(n)) continue;
        const TargetRef ref = parse_target(n.target.text);
        if ((ref.type == TargetType::tob && !tob.empty() &&
             "TOB:" + std::string(ref.descriptor) == tob) ||
            (t.path_attr.present && same_spath(n.target.text, t.path_attr.text))) {
            return true;
        }
    }
    return false;
}

// P11
void pivot_sign(const Context& ctx, const model::TargetObject& t) {
    const auto& p = t.pivot.value;
    if (!p || ((*p)[0] == 0 && (*p)[1] == 0 && (*p)[2] == 0) || !pivot_used(ctx, t)) return;
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, t.pivot.value_at,
               {attr_text("Pivot", t.pivot.text) +
                " is the centre of rotation and scaling here, but HOOPS rotates and scales "
                "about its negation (" + num(-(*p)[0]) + ", " + num(-(*p)[1]) + ", " +
                num(-(*p)[2]) + ")"},
               t.path + "/@Pivot");
}

// P12
void keys_spread(const Context& ctx, const model::Animation& n, const model::Interpolator& ip) {
    const model::Timeline* t = first_timeline(n);
    if (t == nullptr) return;
    const std::size_t ticks = t->entries.size();
    const std::size_t keys = ip.keys.size();
    if (keys <= ticks || keys % ticks != 0) return;
    ctx.report(
        Code::HOOPS_PLAYS_DIFFERENTLY, ip.at,
        {interpolator_label(ip) + " has " + std::to_string(keys) + " keys for " +
         std::to_string(ticks) + " ticks: HOOPS pairs key i with tick i and never reaches keys " +
         std::to_string(ticks + 1) + " to " + std::to_string(keys) +
         " in time; here key j sits at timeline position j/" + std::to_string(keys / ticks)},
        ip.path);
}

// P13
void sign_fix_drops_modifiers(const Context& ctx, const ResolvedAnimation& a,
                              const model::Interpolator& ip) {
    if (a.depth > 0 || ip.kind != InterpKind::quat_rot) return;
    bool negated = false;  // is key i negated by the fix so far?
    for (std::size_t i = 0; i + 1 < ip.keys.size(); ++i) {
        const model::Key& p = ip.keys[i];
        const model::Key& q = ip.keys[i + 1];
        if (!is_quat(p) || !is_quat(q)) {
            negated = false;
            continue;
        }
        const double dot = quat_dot(ip, p, q) * (negated ? -1.0 : 1.0);
        negated = dot < 0;
        const bool segment_start = i + 2 < ip.keys.size();
        const model::Modifiers& m = ip.modifiers_of(q);
        if (!negated || !segment_start || (m.curve != model::Curve::linear && !m.spins)) continue;
        const std::string lost = m.spins && m.curve == model::Curve::linear ? "'l' and '[es N]'"
                                 : m.spins                                  ? "'[es N]'"
                                                                            : "'l'";
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, q.at,
                   {ordinal_key(i + 1) + " of " + interpolator_label(ip) +
                    " lies in the opposite hemisphere of " + ordinal_key(i) +
                    ": HOOPS negates it by replacing the key, which loses its " + lost},
                   ip.path);
    }
}

// P14
void cut_at_playback_end(const Context& ctx) {
    if (!ctx.doc.animdef.sensors.empty()) return;  // with a sensor HOOPS plays without end
    std::int64_t longest = 0;
    std::vector<const ResolvedAnimation*> scheduled;
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        if (a.depth > 0 || hoops_skips(ctx, a) || own(a.node->active, 1) == 0) continue;
        const model::Timeline* t = first_timeline(*a.node);
        if (t == nullptr) continue;
        longest = std::max(longest, t->entries.back().tick);
        scheduled.push_back(&a);
    }
    for (const ResolvedAnimation* a : scheduled) {
        const model::Animation& n = *a->node;
        const std::int64_t delay = own(n.delay, 0);
        const std::int64_t end = delay + first_timeline(n)->entries.back().tick;
        if (delay <= 0 || end <= longest || own(n.loop, 0) > 0) continue;
        ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, n.delay.value_at,
                   {animation_phrase(ctx, *a) + " ends at tick " + std::to_string(end) +
                    " (Delay " + std::to_string(delay) +
                    " included), but HOOPS stops playing at tick " + std::to_string(longest) +
                    ", the end of the longest Timeline, without counting delays"},
                   n.path + "/@Delay");
    }
}

// P15
void trail_type(const Context& ctx, const model::Interpolator& ip) {
    if (ip.kind != InterpKind::trail || (ip.type.text != "backward" && ip.type.text != "full")) {
        return;
    }
    ctx.report(Code::HOOPS_PLAYS_DIFFERENTLY, ip.type.value_at,
               {interpolator_label(ip) + " " + attr_text("Type", ip.type.text) +
                ": HOOPS draws every trail forward, from the first key to the current position"},
               ip.path + "/@Type");
}

// ---- HOOPS_UNREADABLE ------------------------------------------------------------------------

// U1
void anim_reference(const Context& ctx, const TargetUse& use) {
    const TargetRef ref = parse_target(use.text);
    if (ref.type != TargetType::anim) return;
    const int idx = ctx.resolved.find_animation(ref.descriptor);
    if (idx < 0) return;  // ANIM_UNRESOLVED
    const ResolvedAnimation& a = ctx.resolved.animations[static_cast<std::size_t>(idx)];
    if (a.depth > 0) {
        ctx.report(Code::HOOPS_UNREADABLE, use.at,
                   {quoted(use.text) + " names a nested animation, and HOOPS finds only "
                                       "top-level animations by name"},
                   use.path);
    } else if (hoops_skips(ctx, a)) {
        ctx.report(Code::HOOPS_UNREADABLE, use.at,
                   {quoted(use.text) +
                    " names an animation with InstanceOf, which HOOPS skips, so the name "
                    "does not resolve there"},
                   use.path);
    }
}

// U2
void tob_before_definition(const Context& ctx, const TargetUse& use) {
    const TargetRef ref = parse_target(use.text);
    if (ref.type != TargetType::tob) return;
    const auto it = ctx.resolved.target_objects.find(ref.descriptor);
    if (it == ctx.resolved.target_objects.end() || it->second->at < use.at) return;
    ctx.report(Code::HOOPS_UNREADABLE, use.at,
               {quoted(use.text) + " comes before TargetObject " + quoted(ref.descriptor) +
                ", and HOOPS resolves TOB: as it reads, to a dead object; define the TargetObject "
                "first"},
               use.path)
        .note(ctx.at(it->second->at), "the TargetObject is defined here");
}

// U3
void alias_after_path_use(const Context& ctx, const model::TargetObject& t,
                          const std::vector<TargetUse>& uses) {
    if (!t.name.present || t.name.text.empty() || !t.path_attr.present) return;
    const std::string tob = "TOB:" + t.name.text;
    const bool referenced = std::any_of(uses.begin(), uses.end(), [&](const TargetUse& u) {
        const TargetRef r = parse_target(u.text);
        return r.type == TargetType::tob && r.descriptor == t.name.text;
    });
    if (!referenced) return;
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        const model::Animation& n = *a.node;
        if (n.at > t.at) break;  // document order
        if (hoops_skips(ctx, a) || !n.target.present ||
            !same_spath(n.target.text, t.path_attr.text)) {
            continue;
        }
        ctx.report(Code::HOOPS_UNREADABLE, t.path_attr.value_at,
                   {"TargetObject " + quoted(t.name.text) + " comes after " +
                    animation_phrase(ctx, a) +
                    ", which targets the same path; HOOPS keeps the unnamed object it made "
                    "then, so " + quoted(tob) + " does not resolve there"},
                   t.path + "/@Path")
            .note(ctx.at(n.target.value_at), "the earlier target is here");
        return;
    }
}

// U4
void reserved_word_prefix(const Context& ctx, const TargetUse& use) {
    const TargetRef ref = parse_target(use.text);
    if (ref.type != TargetType::spath) return;
    const std::string_view d = ref.descriptor;
    for (const std::string_view word : {std::string_view("MODEL"), std::string_view("SCENE")}) {
        if (d.substr(0, word.size()) != word || d.size() == word.size() || d[word.size()] == '/') {
            continue;
        }
        ctx.report(Code::HOOPS_UNREADABLE, at_in(ctx, use.text, use.at, ref.descriptor_pos),
                   {quoted(use.text) + ": HOOPS expands any path that begins with the letters " +
                    std::string(word) + ", reading " + quoted(d) + " as the " +
                    (word == "MODEL" ? "model" : "scene") + " segment followed by " +
                    quoted(d.substr(word.size()))},
                   use.path);
    }
}

// U5
void bracketed_ticks(const Context& ctx, const model::Timeline& t) {
    for (const model::TimelineEntry& e : t.entries) {
        if (byte_at(ctx, e.at) != '[') continue;
        ctx.report(Code::HOOPS_UNREADABLE, e.at,
                   {"the bracketed tick " + quoted(written_at(ctx, e.at)) +
                    ": HOOPS reads only bare ticks and takes it as tick 0"},
                   t.path);
    }
}

bool is_switch(InterpKind kind) {
    return kind == InterpKind::seg_switch || kind == InterpKind::att_switch ||
           kind == InterpKind::seg_move || kind == InterpKind::instance_create;
}

// U6-U8
void string_key_forms(const Context& ctx, const model::Interpolator& ip) {
    const bool morph = ip.kind == InterpKind::vertex_morph || ip.kind == InterpKind::color_morph;
    for (const model::Key& key : ip.keys) {
        if (!key.has_text) continue;
        const bool bracketed = byte_at(ctx, key.at) == '[';
        const bool quoted_text = ip.text_at_of(key) > 0 && byte_at(ctx, ip.text_at_of(key) - 1) == '"';
        if (bracketed && is_switch(ip.kind)) {
            ctx.report(
                Code::HOOPS_UNREADABLE, key.at,
                {"the bracketed key " + quoted(written_at(ctx, key.at)) + " of " +
                 interpolator_label(ip) +
                 ": HOOPS strips only surrounding quotes and reads the brackets into the path"},
                ip.path);
        } else if (bracketed && morph && !quoted_text) {
            ctx.report(Code::HOOPS_UNREADABLE, ip.text_at_of(key),
                       {"the unquoted id in " + quoted(written_at(ctx, key.at)) +
                        ": HOOPS reads a morph id in brackets only when it is quoted, and takes "
                        "this one as 0"},
                       ip.path);
        } else if (!bracketed && !quoted_text && byte_at(ctx, key.end) == '\r') {
            ctx.report(
                Code::HOOPS_UNREADABLE, key.at,
                {"the bare key " + quoted(ip.text_of(key)) +
                 " ends at a carriage return, which HOOPS reads as part of it; quote the key"},
                ip.path);
        }
    }
}

// U9
void discrete_color_morph(const Context& ctx, const model::Interpolator& ip) {
    if (ip.kind != InterpKind::color_morph || ip.use_findex.value_or(0) != 0) return;
    for (const model::Key& key : ip.keys) {
        if (ip.modifiers_of(key).curve != model::Curve::discrete) continue;
        ctx.report(Code::HOOPS_UNREADABLE, key.at,
                   {"a discrete key of " + interpolator_label(ip) +
                    " without UseFIndex=\"1\": HOOPS crashes on it"},
                   ip.path);
        return;
    }
}

// U10
void grouping_without_timeline(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    // With interpolators, or without children, TIMELINE_MISSING is already an error.
    if (!n.timelines.empty() || !n.interpolators.empty() || n.children.empty()) return;
    ctx.report(Code::HOOPS_UNREADABLE, n.at,
               {animation_phrase(ctx, a) +
                " has no Timeline, and HOOPS crashes when it plays an animation "
                "without one; give it the Timeline of its longest child"},
               n.path);
}

// U11, U12: the numbers of one key, as HOOPS's number tokenizer sees them.
void key_numbers(const Context& ctx, const model::Interpolator& ip, const model::Key& key) {
    const std::string_view src = ctx.doc.source->text();
    const std::size_t end = std::min<std::size_t>(key.end, src.size());
    const bool bracketed = byte_at(ctx, key.at) == '[';
    bool in_string = false;
    int depth = 0;  // numbers inside modifier groups ([t .5 0 0]) are not key values
    for (std::size_t i = key.at; i < end; ++i) {
        const char c = src[i];
        if (c == '"') in_string = !in_string;
        if (in_string) continue;
        if (c == '[') ++depth;
        if (c == ']') --depth;
        if (depth > 1) continue;
        const bool token_start = i == key.at || is_space(src[i - 1]) || src[i - 1] == '[';
        std::size_t j = i;
        if (token_start && c == '+') ++j;
        if (token_start && j + 1 < end && src[j] == '.' && is_digit(src[j + 1])) {
            std::size_t k = j;
            while (k < end && !is_space(src[k]) && src[k] != ']') ++k;
            const std::string_view token = src.substr(i, k - i);
            std::string_view read = token.substr(j - i);
            while (!read.empty() && read.front() == '.') read.remove_prefix(1);
            ctx.report(Code::HOOPS_UNREADABLE, static_cast<Offset>(i),
                       {"the number " + quoted(token) + ": HOOPS skips a leading '.' and reads " +
                        std::string(read) + "; write 0" + std::string(token.substr(j - i))},
                       ip.path);
        }
        if (bracketed && (is_digit(c) || c == '.') && i + 1 < end &&
            (src[i + 1] == '\t' || src[i + 1] == '\n' || src[i + 1] == '\r')) {
            std::size_t k = i + 1;
            while (k < end && is_space(src[k])) ++k;
            if (k < end && (is_digit(src[k]) || src[k] == '-' || src[k] == '+' || src[k] == '.')) {
                ctx.report(
                    Code::HOOPS_UNREADABLE, static_cast<Offset>(i + 1),
                    {std::string(src[i + 1] == '\t' ? "a tab" : "a line break") +
                     " between two numbers of the key " + quoted(written_at(ctx, key.at)) +
                     ": HOOPS separates numbers in brackets only at spaces and reads the two as "
                     "one"},
                    ip.path);
            }
        }
    }
}

// U13
void name_length(const Context& ctx, const model::Attr<std::string>& name,
                 const std::string& path) {
    constexpr std::size_t kMaxName = 255;  // BHV_MAX_NAME_LENGTH is 256, with the terminator
    if (!name.present || name.text.size() <= kMaxName) return;
    ctx.report(Code::HOOPS_UNREADABLE, name.value_at,
               {"a Name of " + std::to_string(name.text.size()) +
                " bytes: HOOPS keeps names in buffers of 256 bytes (255 and the terminator)"},
               path + "/@Name");
}

void name_lengths(const Context& ctx) {
    const model::Animdef& root = ctx.doc.animdef;
    name_length(ctx, root.name, root.path);
    for (const model::TargetObject& t : root.target_objects) name_length(ctx, t.name, t.path);
    for (const model::Sensor& s : root.sensors) name_length(ctx, s.name, s.path);
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        if (hoops_skips(ctx, a)) continue;
        name_length(ctx, a.node->name, a.node->path);
        for (const model::Interpolator& ip : a.node->interpolators) {
            name_length(ctx, ip.name, ip.path);
        }
    }
}

// U16
void scale_color_letters(const Context& ctx, const model::Interpolator& ip) {
    if (ip.kind != InterpKind::scale && ip.kind != InterpKind::color) return;
    for (const model::Key& key : ip.keys) {
        const model::Modifiers& m = ip.modifiers_of(key);
        if (m.empty() || one_letter(ctx, m)) continue;
        ctx.report(Code::HOOPS_UNREADABLE, m.tokens[0].at,
                   {"the modifiers of " + quoted(written_at(ctx, key.at)) +
                    ": HOOPS tolerates one single-letter modifier on " + interpolator_label(ip) +
                    " keys and reads further letters as 0"},
                   ip.path);
    }
}

// ---- U14, U15: the raw text, as HOOPS's own tokenizer reads it --------------------------------

// Walks the source of the (well-formed) document construct by construct, keeping the element
// path, and reports the markup HOOPS's tokenizer reads differently.
class LexicalScan {
public:
    explicit LexicalScan(const Context& ctx) : ctx_(ctx), src_(ctx.doc.source->text()) {}

    void run() {
        std::size_t i = 0;
        while (i < src_.size()) {
            const std::size_t lt = src_.find('<', i);
            text(i, lt == std::string_view::npos ? src_.size() : lt);
            if (lt == std::string_view::npos) break;
            i = construct(lt);
        }
    }

private:
    struct Open {
        std::string name;
        std::string path;
        std::vector<std::pair<std::string, unsigned>> counts;
    };

    [[nodiscard]] bool in_list() const {
        if (stack_.empty()) return false;
        const std::string_view n = stack_.back().name;
        constexpr std::string_view suffix = "Interpolator";
        return n == "Timeline" ||
               (n.size() > suffix.size() && n.substr(n.size() - suffix.size()) == suffix);
    }
    [[nodiscard]] std::string path() const {
        return stack_.empty() ? std::string() : stack_.back().path;
    }

    void report(std::size_t at, std::string what) {
        ctx_.report(Code::HOOPS_UNREADABLE, static_cast<Offset>(at), {std::move(what)}, path());
    }

    // Character and entity references: HOOPS decodes none. `where`: "the value of", "the
    // content of"; `what`: an attribute or element name.
    void references(std::size_t begin, std::size_t end, std::string_view where,
                    std::string_view what) {
        for (std::size_t i = src_.find('&', begin); i < end; i = src_.find('&', i + 1)) {
            const std::size_t semi = src_.find(';', i);
            const std::string_view ref =
                src_.substr(i, semi == std::string_view::npos ? 1 : semi - i + 1);
            report(i, quoted(ref) + " in " + std::string(where) + " " + std::string(what) +
                          ": HOOPS does not decode references and reads it as written");
        }
    }

    void text(std::size_t begin, std::size_t end) {
        if (in_list()) references(begin, end, "the content of", stack_.back().name);
    }

    // HOOPS skips "<!...>" and "<?...>" up to the '>' that balances its '<' (§1.2).
    [[nodiscard]] std::size_t hoops_skip_end(std::size_t lt) const {
        int depth = 0;
        for (std::size_t i = lt; i < src_.size(); ++i) {
            if (src_[i] == '<') ++depth;
            if (src_[i] == '>' && --depth == 0) return i;
        }
        return src_.size();
    }

    std::size_t special(std::size_t lt, std::string_view close, const char* what) {
        const std::size_t c = src_.find(close, lt);
        const std::size_t end = c == std::string_view::npos ? src_.size() : c + close.size();
        if (in_list()) {
            report(lt, std::string(what) + " inside " + stack_.back().name +
                           ": HOOPS stops reading the items at its '<'");
        } else if (close != "]]>" && hoops_skip_end(lt) + 1 != end) {
            report(hoops_skip_end(lt), std::string("a '>' inside ") + what +
                                           ": HOOPS ends it there and reads the rest as markup");
        }
        return end;
    }

    std::size_t construct(std::size_t lt) {
        const std::string_view rest = src_.substr(lt);
        if (rest.substr(0, 4) == "<!--") return special(lt, "-->", "a comment");
        if (rest.substr(0, 9) == "<![CDATA[") return special(lt, "]]>", "a CDATA section");
        if (rest.substr(0, 2) == "<?") return special(lt, "?>", "a processing instruction");
        if (rest.substr(0, 2) == "<!" || rest.substr(0, 2) == "</") {
            if (rest.substr(0, 2) == "</" && !stack_.empty()) stack_.pop_back();
            const std::size_t gt = src_.find('>', lt);
            return gt == std::string_view::npos ? src_.size() : gt + 1;
        }
        return start_tag(lt);
    }

    std::size_t start_tag(std::size_t lt) {
        std::size_t i = lt + 1;
        while (i < src_.size() && !is_space(src_[i]) && src_[i] != '/' && src_[i] != '>') ++i;
        Open open;
        open.name = std::string(src_.substr(lt + 1, i - lt - 1));
        open.path = child_path(open.name);
        if (i < src_.size() && (src_[i] == '\t' || src_[i] == '\n' || src_[i] == '\r')) {
            ctx_.report(Code::HOOPS_UNREADABLE, static_cast<Offset>(i),
                        {std::string(src_[i] == '\t' ? "a tab" : "a line break") +
                         " after the tag name " + quoted(open.name) +
                         ": HOOPS separates a tag name only with a space and skips the element"},
                        open.path);
        }
        while (i < src_.size()) {
            while (i < src_.size() && is_space(src_[i])) ++i;
            if (i >= src_.size() || src_[i] == '>' || src_[i] == '/') break;
            const std::size_t name_at = i;
            while (i < src_.size() && !is_space(src_[i]) && src_[i] != '=') ++i;
            const std::string name(src_.substr(name_at, i - name_at));
            while (i < src_.size() && src_[i] != '"' && src_[i] != '\'') ++i;
            if (i >= src_.size()) break;
            const char q = src_[i];
            const std::size_t close = src_.find(q, i + 1);
            const std::size_t end = close == std::string_view::npos ? src_.size() : close;
            if (q == '\'') {
                ctx_.report(
                    Code::HOOPS_UNREADABLE, static_cast<Offset>(i),
                    {"the single-quoted value of " + name +
                     ": HOOPS knows only double quotes and reads the value up to the next space"},
                    open.path + "/@" + name);
            }
            stack_.push_back(open);  // so that references are reported with the element's path
            references(i + 1, end, "the value of", name);
            stack_.pop_back();
            i = end + 1;
        }
        const std::size_t gt = src_.find('>', i);
        const bool empty = gt != std::string_view::npos && gt > 0 && src_[gt - 1] == '/';
        if (!empty) stack_.push_back(std::move(open));
        return gt == std::string_view::npos ? src_.size() : gt + 1;
    }

    std::string child_path(const std::string& name) {
        if (stack_.empty()) return "/" + name;
        for (auto& [n, c] : stack_.back().counts) {
            if (n == name) return stack_.back().path + "/" + name + "[" + std::to_string(++c) + "]";
        }
        stack_.back().counts.emplace_back(name, 1);
        return stack_.back().path + "/" + name + "[1]";
    }

    const Context& ctx_;
    std::string_view src_;
    std::vector<Open> stack_;
};

// ---- per element ------------------------------------------------------------------------------

void interpolator_checks(const Context& ctx, const ResolvedAnimation& a,
                         const model::Interpolator& ip) {
    key_modifiers_lacking(ctx, ip);                                   // I14
    interpolator_modifiers(ctx, ip);                                  // I16
    follow_path_attributes(ctx, ip);                                  // I17
    quaternion_curves(ctx, ip);                                       // P2
    nested_curves(ctx, a, ip);                                        // P6
    hold_after_first(ctx, ip);                                        // P9
    keys_spread(ctx, *a.node, ip);                                    // P12
    sign_fix_drops_modifiers(ctx, a, ip);                             // P13
    trail_type(ctx, ip);                                              // P15
    string_key_forms(ctx, ip);                                        // U6-U8
    discrete_color_morph(ctx, ip);                                    // U9
    for (const model::Key& key : ip.keys) key_numbers(ctx, ip, key);  // U11, U12
    scale_color_letters(ctx, ip);                                     // U16
}

void animation_checks(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation& n = *a.node;
    playback_attributes(ctx, n);  // I5-I7
    for (const model::Timeline& t : n.timelines) {
        timeline_modifiers(ctx, t);  // I13
        bracketed_ticks(ctx, t);     // U5
    }
    loop_count(ctx, n);                 // P1
    nested_inheritance(ctx, a);         // P4
    nested_delay_active(ctx, a);        // P5
    nested_past_parent(ctx, a);         // P7
    loop_dead_time(ctx, a);             // P8
    enclosed_without_target(ctx, a);    // P10
    grouping_without_timeline(ctx, a);  // U10
    for (const model::Interpolator& ip : n.interpolators) interpolator_checks(ctx, a, ip);
}

}  // namespace

void check_hoops(const Context& ctx) {
    const model::Animdef& root = ctx.doc.animdef;
    sub_targets(ctx);         // I1
    animdef_attributes(ctx);  // I2, I3
    for (const model::TargetObject& t : root.target_objects) {
        target_object_transform(ctx, t);  // I9
        pivot_sign(ctx, t);               // P11
    }
    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        if (a.is_instance()) instance_of(ctx, a);  // I11
        if (!hoops_skips(ctx, a)) animation_checks(ctx, a);
    }
    for (const model::Sensor& s : root.sensors) {
        sensor_delays(ctx, s);  // I18
        for (const model::Condition& c : s.conditions) {
            idle_only(ctx, c);    // I8
            event_alias(ctx, c);  // I19
        }
        for (const model::Action& x : s.actions) {
            spec_only_action(ctx, x);           // I10
            delayed_sensor_activation(ctx, x);  // I15
            animation_activation(ctx, x);       // P3
        }
    }
    const std::vector<TargetUse> uses = target_uses(ctx);
    for (const TargetUse& use : uses) {
        hkey_target(ctx, use);            // I4
        camera_word(ctx, use);            // I12
        anim_reference(ctx, use);         // U1
        tob_before_definition(ctx, use);  // U2
        reserved_word_prefix(ctx, use);   // U4
    }
    for (const model::TargetObject& t : root.target_objects) {
        alias_after_path_use(ctx, t, uses);  // U3
    }
    cut_at_playback_end(ctx);  // P14
    name_lengths(ctx);         // U13
    LexicalScan(ctx).run();    // U14, U15
}

}  // namespace hsfanim::check
