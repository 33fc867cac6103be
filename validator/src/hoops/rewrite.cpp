// The changes, in the order they are made on each element (sections are
// hoops-mvo-reference.md's):
//   R1  repeated attributes: the last is kept (MIGRATE_DUPLICATE_ATTRIBUTE).
//   R2  references and single quotes are kept as the characters HOOPS reads
//       (MIGRATE_LITERAL_TEXT; the writer escapes them).
//   R3  end tags closing an element of another name (MIGRATE_END_TAG, §1.2).
//   R4  integer and flag attributes are written as the number HOOPS's atoi
//       reads, flags as 0 or 1 (MIGRATE_INTEGER_VALUE, §1.1).
//   R5  Loop other than 0 and 1 becomes 1 (MIGRATE_LOOP_FOREVER, §6.3).
//   R6  the Animdef's Delay becomes 0; nested animations get Delay 0,
//       Active 1, and an explicit Loop 0 where the format would inherit a
//       looping parent's (MIGRATE_NOT_USED, §3.1, §6.2).
//   R7  Pivot is negated (MIGRATE_PIVOT_NEGATED, §6.8).
//   R8  quaternion keys that start a segment and have no 'l', '*', '[es N]'
//       or other interpolation letter get 'b', squad (MIGRATE_QUAT_SQUAD,
//       §4.2, §6.9; DECISIONS §3.4).
//   R9  ACTIVATE of an animation becomes RESTART, a delay in Value moving
//       to Delay (MIGRATE_ACTIVATE_RESTART, §8.3; DECISIONS §5.7).
//   R9b CONTINUE of a top-level animation that is active by default becomes
//       RESTART: HOOPS restarts it (MIGRATE_CONTINUE_RESTART, §8.3).
//   R9c neither applies to a looping animation: HOOPS re-schedules one at
//       the phase it has reached (§6.2), which is what the format's
//       ACTIVATE and CONTINUE do; they stay as written. (Not exact with a
//       delay D in Value: HOOPS's start S = now + D - r replays the last D
//       ticks, where the format waits D ticks.)
//   R10 ONANINIMRUNNING becomes ONANIMRUNNING (MIGRATE_EVENT_SPELLING, §8.2).
//   R11 an Animation with InstanceOf is kept, noted, and its subtree left
//       as written apart from R1-R3: HOOPS never reads it (§3.4 [Q]).
//   R11b keys beyond the Timeline's entries are dropped: HOOPS pairs key i
//       with entry i and never reaches them (MIGRATE_EXTRA_KEYS, §5).
//   R12 a number of a key or timeline entry (not of a modifier group such
//       as [t T C B]) that starts with '+' or '.' is written as HOOPS reads
//       it, without them: '.5' is 5, '+1' is 1 (MIGRATE_INTEGER_VALUE, §1.4).
//   R13 a Timeline that is not strictly increasing is written as HOOPS
//       reads it: each tick inserted in sorted place, an equal one replacing
//       the earlier; the keys keep their order, so key i pairs with the i-th
//       smallest tick, and R11b drops those left over (MIGRATE_TIMELINE_ORDER,
//       §5).
//   R14 an Animation with an interpolator that needs a target, and no Target
//       of its own (or an HKEY: one, which HOOPS does not implement, §7.1),
//       gets "TOB:" of a TargetObject alias without a Path, added
//       first in the root: HOOPS inherits no target (neither the parent
//       animation's nor the enclosing TargetObject's) and so applies it to
//       nothing (MIGRATE_NO_TARGET, §3.4, §7.4, §13.7; DECISIONS §2, §5.5).
//   R15 quaternion keys of a top-level animation that HOOPS's sign fix
//       negates are written negated, without the modifiers the replacement
//       key loses ('l', '[es N]'), so R8 then marks them squad
//       (MIGRATE_QUAT_SIGN_FIX, §6.9).
//   R16 a looping animation whose Timeline starts at t0 > 0 gets one more
//       tick, its last L plus t0, and every interpolator one more key
//       holding what HOOPS shows in the dead stretch of each cycle after the
//       first: the last key, or for step interpolators the key before it,
//       which they show through L (MIGRATE_LOOP_DEAD_TIME, §6.3, §6.12).
//       The format then cycles over [t0, L + t0], L ticks like HOOPS's
//       [0, L], the hold standing where HOOPS's [0, t0) comes round again.
//   R17 comments are kept; '--' in one, which XML forbids, gets a space
//       (MIGRATE_LITERAL_TEXT).
//   R18 attributes HOOPS does not have or reads past (RLoop, CurrentTick,
//       AccelTime, DecelTime, IdleOnly, Sensor and Action Delay,
//       TargetObject Rotation and Scale, FollowPath, the Modifiers of the
//       Timeline and of interpolators other than AxisRot) get the value
//       under which the format plays as HOOPS; the action types RESET,
//       RESTART, INFOTEXT and LOADURL, which HOOPS ignores, get a '$' (a
//       user-defined type, which the runtime ignores too) (MIGRATE_NOT_USED,
//       §3, §8.3).
//   R19 a leading letter other than 'l' on a scale or colour key ('[d 1 0 0]'), which HOOPS
//       ignores, is dropped (MIGRATE_NOT_USED, §4.4, §4.5).
// Refused (HOOPS_SYNTAX): a second top-level element, a tab or line break
// between two numbers of a key (HOOPS reads one number, §1.4), list items in a known
// element that holds none, and a bracketed key without a number, on which
// HOOPS's reader loops forever (§4).
// Not changed: unknown elements and attributes (HOOPS skips them; lint
// reports them), CONTINUE of a dormant animation (HOOPS restarts it once an
// ACTIVATE has run on it), and quaternion keys of nested animations (HOOPS
// fixes no signs there, and the format always takes the short way; lint
// --hoops P6 reports them). Not exact: R16 gives a spline ('b', 'f') ending
// at the last key a neighbour where HOOPS has none, which changes the
// timing correction of its last segment (§6.6); and in the hold the
// animation is running here, while HOOPS's is not (ONANIMRUNNING).
#include "rewrite.h"

#include "writer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string_view>
#include <unordered_map>

namespace hsfanim::hoops {
namespace {

using diag::Code;
using diag::Location;
using diag::Offset;

constexpr std::array<std::string_view, 14> kListElements = {
    "Timeline",          "PosInterpolator",          "QuatRotInterpolator",
    "MatrixInterpolator",                  "ColorInterpolator",        "AxisRotInterpolator",
    "ScaleInterpolator",                   "AttSwitchInterpolator",    "VertexMorphInterpolator",
    "ColorMorphInterpolator",              "SegSwitchInterpolator",    "SegMoveInterpolator",
    "InstanceCreateInterpolator",          "TrailInterpolator",
};
constexpr std::array<std::string_view, 8> kContainers = {
    "Animdef", "BehaviorManager", "Animation", "TargetObject",
    "SubTarget",                 "Sensor",          "Condition", "Action",
};

bool one_of(std::string_view s, const auto& set) { return std::find(set.begin(), set.end(), s) != set.end(); }

// Lists of numbers (the others hold strings).
constexpr std::array<std::string_view, 8> kNumeric = {
    "Timeline",          "PosInterpolator",     "QuatRotInterpolator", "MatrixInterpolator",
    "ColorInterpolator", "AxisRotInterpolator", "ScaleInterpolator",   "TrailInterpolator",
};

// Interpolators that show key k through t_{k+1} (§6.12).
constexpr std::array<std::string_view, 5> kStepElements = {
    "MatrixInterpolator", "SegSwitchInterpolator", "AttSwitchInterpolator", "SegMoveInterpolator",
    "InstanceCreateInterpolator",
};
// Interpolators that act on segments their keys name, not on the target (§6.12).
constexpr std::array<std::string_view, 3> kNoTarget = {"Timeline", "SegSwitchInterpolator",
                                                       "InstanceCreateInterpolator"};

enum class Kind { integer, flag };
struct IntegerAttribute {
    std::string_view element, attribute;
    Kind kind;
};
constexpr std::array kIntegers = {
    IntegerAttribute{"Animdef", "TicksPerSecond", Kind::integer},
    IntegerAttribute{"Animdef", "Delay", Kind::integer},
    IntegerAttribute{"BehaviorManager", "TicksPerSecond", Kind::integer},
    IntegerAttribute{"BehaviorManager", "Delay", Kind::integer},
    IntegerAttribute{"Animation", "Loop", Kind::integer},
    IntegerAttribute{"Animation", "Delay", Kind::integer},
    IntegerAttribute{"Animation", "Active", Kind::flag},
    IntegerAttribute{"TargetObject", "Collision", Kind::flag},
    IntegerAttribute{"Sensor", "Active", Kind::flag},
    IntegerAttribute{"Condition", "Invert", Kind::flag},
    IntegerAttribute{"ColorMorphInterpolator", "UseFIndex", Kind::flag},
    IntegerAttribute{"TrailInterpolator", "Weight", Kind::integer},
};

// R18: attributes of the format that HOOPS does not have, or reads past, and
// the value under which the format plays as HOOPS does (§3, lint --hoops I5-I9,
// I13, I16-I18).
struct NotUsed {
    std::string_view element, attribute, value, why;
};
constexpr std::string_view kNoSuchAttribute = "HOOPS has no such attribute";
constexpr std::string_view kKeysOnly = "HOOPS reads modifiers from each key only";
constexpr std::array kNotUsed = {
    NotUsed{"Animation", "RLoop", "0", "HOOPS has no ping-pong looping"},
    NotUsed{"Animation", "CurrentTick", "0", "HOOPS starts every animation at its beginning"},
    NotUsed{"Animation", "AccelTime", "0", kNoSuchAttribute},
    NotUsed{"Animation", "DecelTime", "0", kNoSuchAttribute},
    NotUsed{"Condition", "IdleOnly", "0", "HOOPS has no idle-only flag"},
    NotUsed{"Sensor", "Delay", "0", kNoSuchAttribute},
    NotUsed{"Action", "Delay", "0", kNoSuchAttribute},
    NotUsed{"TargetObject", "Rotation", "0 0 0 1", "HOOPS reads no initial rotation"},
    NotUsed{"TargetObject", "Scale", "1 1 1", "HOOPS reads no initial scale"},
    NotUsed{"Timeline", "Modifiers", "l", "HOOPS plays ticks linearly"},
    NotUsed{"PosInterpolator", "FollowPath", "0", "HOOPS follows the path only on 'f' and 'fl' keys"},
    NotUsed{"PosInterpolator", "Modifiers", "l", kKeysOnly},
    NotUsed{"TrailInterpolator", "Modifiers", "l", kKeysOnly},
    NotUsed{"ScaleInterpolator", "Modifiers", "l", kKeysOnly},
    NotUsed{"ColorInterpolator", "Modifiers", "l", kKeysOnly},
    NotUsed{"VertexMorphInterpolator", "Modifiers", "l", kKeysOnly},
    NotUsed{"ColorMorphInterpolator", "Modifiers", "l", kKeysOnly},
    NotUsed{"QuatRotInterpolator", "Modifiers", "b", kKeysOnly},
    NotUsed{"MatrixInterpolator", "Modifiers", "d", kKeysOnly},
    NotUsed{"SegSwitchInterpolator", "Modifiers", "d", kKeysOnly},
    NotUsed{"AttSwitchInterpolator", "Modifiers", "d", kKeysOnly},
    NotUsed{"SegMoveInterpolator", "Modifiers", "d", kKeysOnly},
    NotUsed{"InstanceCreateInterpolator", "Modifiers", "d", kKeysOnly},
};
// Action types of the specification that HOOPS silently ignores (§8.3).
constexpr std::array<std::string_view, 4> kIgnoredActions = {"RESET", "RESTART", "INFOTEXT", "LOADURL"};

// C's atoi, without its undefined behaviour on overflow (clamped).
long long c_atoi(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || (s[i] >= '\t' && s[i] <= '\r'))) ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    long long v = 0;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
        v = std::min<long long>(v * 10 + (s[i] - '0'), static_cast<long long>(INT_MAX) + 1);
    }
    v = negative ? -v : v;
    return std::clamp<long long>(v, INT_MIN, INT_MAX);
}

std::string shortened(std::string s) { return s.size() > 60 ? s.substr(0, 57) + "..." : s; }

class Rewriter {
public:
    Rewriter(DialectDocument& doc, diag::DiagnosticSink& sink) : doc_(doc), sink_(sink) {}

    bool run() {
        if (doc_.roots.size() > 1) {
            return fail(doc_.roots[1].at, "a second top-level element '<" + doc_.roots[1].name +
                                              ">': XML has one root element; enclose both in one Animdef");
        }
        for (const Element& root : doc_.roots) {
            for (const Element& c : root.children) {
                if (c.name != "Animation") continue;
                const Attribute* name = c.attribute("Name");
                const Attribute* active = c.attribute("Active");
                const Attribute* loop = c.attribute("Loop");
                if (name != nullptr) {
                    top_level_.emplace(name->value, TopLevel{active == nullptr || c_atoi(active->value) > 0,
                                                             loop != nullptr && c_atoi(loop->value) != 0});
                }
            }
        }
        comments(doc_.comments, "/");
        for (Element& root : doc_.roots) {
            if (!element(root, "/" + root.name, nullptr, 0, false)) return false;
        }
        add_no_target_alias();
        return true;
    }

private:
    Location at(Offset o) const { return Location::at(doc_.source, o); }
    bool fail(Offset o, std::string message) {
        sink_.report(Code::HOOPS_SYNTAX, at(o), {std::move(message)});
        return false;
    }
    void note(Code c, Offset o, std::vector<std::string> args, const std::string& path) {
        sink_.report(c, at(o), std::move(args), path);
    }

    bool element(Element& e, const std::string& path, const Element* parent, long long parent_loop, bool instance);
    void deduplicate(Element& e, const std::string& path);
    void literal_text(const Element& e, const std::string& path);
    void integers(Element& e, const std::string& path);
    void not_used(Element& e, const std::string& path);
    void linear_letters(Element& e, const std::string& path);
    void animation(Element& e, const std::string& path, const Element* parent, long long parent_loop);
    void pivot(Element& e, const std::string& path);
    void quaternion_keys(Element& e, const std::string& path);
    void leading_signs(Element& e, const std::string& path);
    void extra_keys(Element& e, const std::string& path, const Element* parent);
    void action(Element& e, const std::string& path);
    bool keys_have_numbers(const Element& e);
    void comments(std::vector<Comment>& list, const std::string& path);
    void timeline_order(Element& e, const std::string& path);
    void no_target(Element& e, const std::string& path, const Element* parent);
    void sign_fix(Element& e, const std::string& path);
    void loop_dead_time(Element& e, const std::string& path);
    void add_no_target_alias();

    DialectDocument& doc_;
    diag::DiagnosticSink& sink_;
    // Top-level animations by Name (the first of a name, as HOOPS finds
    // them): whether each is active by default (R9b) and loops (R9c).
    struct TopLevel {
        bool active = true;
        bool loops = false;
    };
    std::unordered_map<std::string, TopLevel> top_level_;
    // R14: the alias of no object, once an animation needs it.
    std::string no_target_alias_;
    bool no_target_used_ = false;
    // While the children of an Animation are rewritten: whether it is nested (R15).
    bool parent_is_nested_ = false;
};

void Rewriter::deduplicate(Element& e, const std::string& path) {
    std::vector<Attribute> kept;
    for (std::size_t i = 0; i < e.attributes.size(); ++i) {
        const Attribute& a = e.attributes[i];
        const Attribute* last = e.attribute(a.name);
        if (last != &a) {
            note(Code::MIGRATE_DUPLICATE_ATTRIBUTE, a.name_at, {a.name, last->value}, path + "/@" + a.name);
            continue;
        }
        kept.push_back(a);
    }
    e.attributes = std::move(kept);
}

// The first character or entity reference in `s`, or empty.
std::string_view reference_in(std::string_view s) {
    for (std::size_t i = s.find('&'); i != std::string_view::npos; i = s.find('&', i + 1)) {
        std::size_t j = i + 1;
        if (j < s.size() && s[j] == '#') ++j;
        const std::size_t name = j;
        while (j < s.size() && std::isalnum(static_cast<unsigned char>(s[j])) != 0) ++j;
        if (j > name && j < s.size() && s[j] == ';') return s.substr(i, j + 1 - i);
    }
    return {};
}

void Rewriter::literal_text(const Element& e, const std::string& path) {
    for (const Attribute& a : e.attributes) {
        if (const std::string_view r = reference_in(a.value); !r.empty()) {
            note(Code::MIGRATE_LITERAL_TEXT, a.value_at,
                 {"'" + std::string(r) + "' in " + a.name + " is kept as written: HOOPS decodes no references"},
                 path + "/@" + a.name);
        } else if (!a.quoted && a.value.starts_with('\'')) {
            note(Code::MIGRATE_LITERAL_TEXT, a.value_at,
                 {"the single quotes are part of the value of " + a.name + ": HOOPS does not read them as quotes"},
                 path + "/@" + a.name);
        }
    }
    for (const Item& it : e.items) {
        if (const std::string_view r = reference_in(it.text); !r.empty()) {
            note(Code::MIGRATE_LITERAL_TEXT, it.at,
                 {"'" + std::string(r) + "' in a key is kept as written: HOOPS decodes no references"}, path);
        }
    }
}

void Rewriter::integers(Element& e, const std::string& path) {
    for (Attribute& a : e.attributes) {
        for (const IntegerAttribute& spec : kIntegers) {
            if (spec.element != e.name || spec.attribute != a.name) continue;
            long long v = c_atoi(a.value);
            if (spec.kind == Kind::flag) v = v > 0 ? 1 : 0;
            const std::string read = std::to_string(v);
            if (read != a.value) {
                note(Code::MIGRATE_INTEGER_VALUE, a.value_at, {a.name, a.value, read}, path + "/@" + a.name);
                a.value = read;
            }
        }
    }
}

// R18
void Rewriter::not_used(Element& e, const std::string& path) {
    for (Attribute& a : e.attributes) {
        for (const NotUsed& n : kNotUsed) {
            if (n.element != e.name || n.attribute != a.name || a.value == n.value) continue;
            note(Code::MIGRATE_NOT_USED, a.value_at, {a.name + " '" + a.value + "'", std::string(n.value), std::string(n.why)},
                 path + "/@" + a.name);
            a.value = n.value;
        }
    }
    if (e.name != "Action") return;
    if (Attribute* type = e.attribute("Type"); type != nullptr && one_of(type->value, kIgnoredActions)) {
        note(Code::MIGRATE_NOT_USED, type->value_at,
             {"action type '" + type->value + "'", "$" + type->value,
              "HOOPS ignores it; a '$' type is user-defined, which the format hands to the host and does not act on"},
             path + "/@Type");
        type->value = "$" + type->value;
    }
}

// R19: HOOPS tolerates one leading letter on a scale or colour key and
// ignores it (§4.4, §4.5); here 'd', 'b' and 't' would change the curve
// ('l' is kept: it says what both play).
void Rewriter::linear_letters(Element& e, const std::string& path) {
    if (e.name != "ScaleInterpolator" && e.name != "ColorInterpolator") return;
    for (Item& it : e.items) {
        const std::string_view t = it.text;
        const std::size_t letter = t.find_first_not_of(' ', 1);
        if (!t.starts_with('[') || letter == std::string_view::npos || letter + 1 >= t.size() || t[letter + 1] != ' ' ||
            std::string_view("tbdc").find(t[letter]) == std::string_view::npos) {
            continue;
        }
        std::string out = "[" + std::string(t.substr(t.find_first_not_of(' ', letter + 1)));
        note(Code::MIGRATE_NOT_USED, it.at,
             {"the key '" + shortened(it.text) + "'", shortened(out),
              "HOOPS ignores one leading letter on scale and colour keys, which it always plays linearly"},
             path);
        it.text = std::move(out);
    }
}

void set_attribute(Element& e, const std::string& name, std::string value) {
    if (Attribute* a = e.attribute(name)) {
        a->value = std::move(value);
        return;
    }
    Attribute a;
    a.name = name;
    a.value = std::move(value);
    a.name_at = a.value_at = e.at;
    e.attributes.push_back(std::move(a));
}

std::string animation_label(const Element& e) {
    const Attribute* n = e.attribute("Name");
    return n != nullptr ? "'" + n->value + "'" : "(unnamed)";
}

void Rewriter::animation(Element& e, const std::string& path, const Element* parent, long long parent_loop) {
    if (Attribute* loop = e.attribute("Loop"); loop != nullptr && loop->value != "0" && loop->value != "1") {
        note(Code::MIGRATE_LOOP_FOREVER, loop->value_at, {loop->value}, path + "/@Loop");
        loop->value = "1";
    }
    if (parent == nullptr || parent->name != "Animation") return;
    if (Attribute* d = e.attribute("Delay"); d != nullptr && d->value != "0") {
        note(Code::MIGRATE_NOT_USED, d->value_at,
             {"Delay " + d->value + " of nested animation " + animation_label(e), "0",
              "HOOPS ignores Delay on nested animations"},
             path + "/@Delay");
        d->value = "0";
    }
    if (Attribute* a = e.attribute("Active"); a != nullptr && a->value != "1") {
        note(Code::MIGRATE_NOT_USED, a->value_at,
             {"Active " + a->value + " of nested animation " + animation_label(e), "1",
              "HOOPS ignores Active on nested animations"},
             path + "/@Active");
        a->value = "1";
    }
    if (e.attribute("Loop") == nullptr && parent_loop != 0) {
        note(Code::MIGRATE_NOT_USED, e.at,
             {"Loop of nested animation " + animation_label(e), "0",
              "HOOPS does not inherit the parent's Loop; the animation plays once"},
             path + "/@Loop");
        set_attribute(e, "Loop", "0");
    }
}

void Rewriter::pivot(Element& e, const std::string& path) {
    Attribute* p = e.attribute("Pivot");
    if (p == nullptr) return;
    std::string_view v = p->value;
    const bool bracketed = v.find('[') != std::string_view::npos;
    std::vector<std::string> parts;
    std::string cur;
    for (const char c : v) {
        if (c == '[' || c == ']' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            if (!cur.empty()) parts.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) parts.push_back(std::move(cur));
    if (parts.size() != 3) return;  // lint reports it
    bool any = false;
    for (std::string& s : parts) {
        char* end = nullptr;
        const double d = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0') return;
        if (d == 0) continue;
        any = true;
        s = s[0] == '-' ? s.substr(1) : s[0] == '+' ? "-" + s.substr(1) : "-" + s;
    }
    if (!any) return;
    std::string out = parts[0] + " " + parts[1] + " " + parts[2];
    if (bracketed) out = "[" + out + "]";
    note(Code::MIGRATE_PIVOT_NEGATED, p->value_at, {p->value, out}, path + "/@Pivot");
    p->value = std::move(out);
}

// Whether a quaternion key already says how its segment is interpolated.
bool quaternion_key_marked(std::string_view item) {
    if (item.empty() || item[0] != '[') return true;  // '*' and the like: not a key with a payload
    std::size_t i = 1;
    while (i < item.size()) {
        while (i < item.size() && item[i] == ' ') ++i;
        if (i >= item.size() || item[i] == ']') return false;
        if (item[i] == '[') return true;  // [es N]: spins take precedence (§6.9)
        std::size_t j = i;
        while (j < item.size() && item[j] != ' ' && item[j] != ']' && item[j] != '[') ++j;
        const std::string_view token = item.substr(i, j - i);
        const char c = token[0];
        if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') return false;
        if (token != "r") return true;  // l, b, d, t, *, ...: as written
        i = j;
    }
    return false;
}

void Rewriter::quaternion_keys(Element& e, const std::string& path) {
    std::size_t changed = 0;
    Offset first = 0;
    for (std::size_t k = 0; k + 1 < e.items.size(); ++k) {
        Item& it = e.items[k];
        if (quaternion_key_marked(it.text)) continue;
        if (changed++ == 0) first = it.at;
        const std::string rest = it.text.substr(1);
        it.text = "[b" + std::string(rest.starts_with(' ') ? "" : " ") + rest;
    }
    if (changed > 0) {
        note(Code::MIGRATE_QUAT_SQUAD, first,
             {std::to_string(changed), "HOOPS plays quaternion keys without 'l' by squad, the format by SLERP"},
             path);
    }
}

// R11b: the first keys, one per entry of the parent Animation's Timeline.
void Rewriter::extra_keys(Element& e, const std::string& path, const Element* parent) {
    if (e.name == "Timeline" || !one_of(e.name, kListElements) || parent == nullptr || parent->name != "Animation") return;
    const auto timeline = std::find_if(parent->children.begin(), parent->children.end(),
                                       [](const Element& c) { return c.name == "Timeline"; });
    if (timeline == parent->children.end() || timeline->items.empty()) return;
    const std::size_t n = timeline->items.size();
    if (e.items.size() <= n) return;
    note(Code::MIGRATE_EXTRA_KEYS, e.items[n].at, {std::to_string(e.items.size() - n), std::to_string(n)}, path);
    e.items.resize(n);
}

// R12: HOOPS's item tokenizer starts a number at a digit or '-' and skips
// any '+' or '.' before it (§1.4); the format reads '.5' as 0.5. Only the
// numeric lists: string keys are quoted, and a quoted '.' is text.
void Rewriter::leading_signs(Element& e, const std::string& path) {
    if (!one_of(e.name, kNumeric)) return;
    for (Item& it : e.items) {
        std::string& t = it.text;  // as written until here (R8, which adds to it, comes after)
        std::size_t removed = 0;
        int depth = 0;  // numbers inside modifier groups ([t .5 0 0]) are not read so (lint's U11 agrees)
        for (std::size_t i = 0; i < t.size();) {
            if (t[i] == ' ' || t[i] == '[' || t[i] == ']') {
                depth += t[i] == '[' ? 1 : t[i] == ']' ? -1 : 0;
                ++i;
                continue;
            }
            if (depth > 1) {
                ++i;
                continue;
            }
            std::size_t end = i;
            while (end < t.size() && t[end] != ' ' && t[end] != '[' && t[end] != ']') ++end;
            std::size_t digit = i;
            while (digit < end && (t[digit] == '+' || t[digit] == '.')) ++digit;
            if (digit > i && digit < end && ((t[digit] >= '0' && t[digit] <= '9') || t[digit] == '-')) {
                const std::string written = t.substr(i, end - i);
                const std::size_t skipped = digit - i;
                t.erase(i, skipped);
                end -= skipped;
                note(Code::MIGRATE_INTEGER_VALUE, it.at + static_cast<Offset>(i + removed),
                     {"the number", written, t.substr(i, end - i)}, path);
                removed += skipped;
            }
            i = end;
        }
    }
}

void Rewriter::action(Element& e, const std::string& path) {
    Attribute* type = e.attribute("Type");
    const Attribute* target = e.attribute("Target");
    if (type == nullptr || target == nullptr || !target->value.starts_with("ANIM:")) return;
    const auto it = top_level_.find(target->value.substr(5));
    if (it != top_level_.end() && it->second.loops) return;  // R9c
    if (type->value == "CONTINUE") {
        if (it != top_level_.end() && it->second.active) {
            note(Code::MIGRATE_CONTINUE_RESTART, type->value_at, {target->value}, path + "/@Type");
            type->value = "RESTART";
        }
        return;
    }
    if (type->value != "ACTIVATE") return;
    std::string suffix;
    if (const Attribute* value = e.attribute("Value"); value != nullptr) {
        const long long delay = c_atoi(value->value);
        suffix = delay != 0 ? " with Delay " + std::to_string(delay) + " (its Value)" : " (its Value is dropped)";
        const std::string delay_text = std::to_string(delay);
        std::erase_if(e.attributes, [](const Attribute& a) { return a.name == "Value"; });
        if (delay != 0) set_attribute(e, "Delay", delay_text);
    }
    note(Code::MIGRATE_ACTIVATE_RESTART, type->value_at, {target->value, suffix}, path + "/@Type");
    if (Attribute* t = e.attribute("Type")) t->value = "RESTART";
}

bool Rewriter::keys_have_numbers(const Element& e) {
    if (one_of(e.name, kNumeric)) {
        // HOOPS ends a number at a space or ']' only (§1.4): "1\t2" is one number to it.
        for (const Item& it : e.items) {
            std::size_t start = 0;
            for (std::size_t i = 0; i <= it.text.size(); ++i) {
                if (i < it.text.size() && it.text[i] != ' ' && it.text[i] != '[' && it.text[i] != ']') continue;
                const std::string_view token = std::string_view(it.text).substr(start, i - start);
                const std::size_t first = token.find_first_not_of("\t\n\r");
                const std::size_t last = token.find_last_not_of("\t\n\r");
                const std::size_t inner = first == std::string_view::npos ? std::string_view::npos
                                                                          : token.find_first_of("\t\n\r", first);
                if (inner != std::string_view::npos && inner < last) {
                    return fail(it.at + static_cast<Offset>(start + inner),
                                "a tab or line break between two numbers of the key '" + shortened(it.text) +
                                    "': HOOPS separates numbers only at spaces and reads them as one; write a space");
                }
                start = i + 1;
            }
        }
    }
    if (e.name == "Timeline") return true;
    for (const Item& it : e.items) {
        if (it.text[0] != '[') continue;
        const bool number = std::any_of(it.text.begin(), it.text.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!number && it.text.find('*') == std::string::npos && it.text.find('"') == std::string::npos) {
            return fail(it.at, "key '" + it.text.substr(0, 40) +
                                   "' has modifiers but no number: HOOPS's reader loops forever on it");
        }
    }
    return true;
}

// R17
void Rewriter::comments(std::vector<Comment>& list, const std::string& path) {
    for (Comment& c : list) {
        std::string text = xml_comment_text(c.text);
        if (text == c.text) continue;
        note(Code::MIGRATE_LITERAL_TEXT, c.at,
             {"'--' inside a comment is written '- -' (and a final '-' gets a space): XML comments cannot hold it"},
             path);
        c.text = std::move(text);
    }
}

Element* timeline_of(Element& animation) {
    const auto t = std::find_if(animation.children.begin(), animation.children.end(),
                                [](const Element& c) { return c.name == "Timeline"; });
    return t == animation.children.end() ? nullptr : &*t;
}

// The tick HOOPS reads from a timeline entry: its number tokenizer skips a
// leading '+' or '.' (§1.4, R12), then atoi (§5). nullopt for a bracketed or
// quoted entry, which HOOPS reads as 0 and lint reports (U5).
std::optional<long long> hoops_tick(std::string_view item) {
    if (item.empty() || item[0] == '[' || item[0] == '"') return std::nullopt;
    std::size_t i = 0;
    while (i < item.size() && (item[i] == '+' || item[i] == '.')) ++i;
    return c_atoi(item.substr(i));
}

std::optional<std::vector<long long>> hoops_ticks(const Element& timeline) {
    std::vector<long long> ticks;
    for (const Item& it : timeline.items) {
        const auto v = hoops_tick(it.text);
        if (!v) return std::nullopt;
        ticks.push_back(*v);
    }
    return ticks;
}


// R13
void Rewriter::timeline_order(Element& e, const std::string& path) {
    Element* t = timeline_of(e);
    if (t == nullptr) return;
    const auto ticks = hoops_ticks(*t);
    if (!ticks || std::adjacent_find(ticks->begin(), ticks->end(), std::greater_equal<>()) == ticks->end()) return;
    // HOOPS inserts each tick in sorted place; an equal one replaces the earlier, so its item stands.
    std::vector<std::pair<long long, std::size_t>> read;  // tick, index of its item
    for (std::size_t i = 0; i < ticks->size(); ++i) {
        const long long v = (*ticks)[i];
        const auto at = std::lower_bound(read.begin(), read.end(), std::pair{v, std::size_t{0}});
        if (at != read.end() && at->first == v) at->second = i;
        else read.insert(at, {v, i});
    }
    std::string written, as_read;
    for (const Item& it : t->items) written += (written.empty() ? "" : " ") + it.text;
    std::vector<Item> items;
    for (const auto& [v, i] : read) {
        items.push_back({std::to_string(v), t->items[i].at});
        as_read += (as_read.empty() ? "" : " ") + items.back().text;
    }
    note(Code::MIGRATE_TIMELINE_ORDER, t->items.front().at, {shortened(written), shortened(as_read)},
         path + "/Timeline");
    t->items = std::move(items);
}

// R14
void Rewriter::no_target(Element& e, const std::string& path, const Element* parent) {
    const Attribute* target = e.attribute("Target");
    // HKEY: is documented, but HOOPS resolves it to nothing (§7.1).
    const bool hkey = target != nullptr && target->value.starts_with("HKEY:");
    if (target != nullptr && !target->value.empty() && !hkey) return;
    const bool needs = std::any_of(e.children.begin(), e.children.end(), [](const Element& c) {
        return one_of(c.name, kListElements) && !one_of(c.name, kNoTarget);
    });
    if (!needs || doc_.roots.size() != 1 || (doc_.roots[0].name != "Animdef" && doc_.roots[0].name != "BehaviorManager")) {
        return;
    }
    if (no_target_alias_.empty()) {
        std::vector<std::string> names;
        const auto collect = [&names](const Element& x, const auto& self) -> void {
            if (x.name == "TargetObject") {
                if (const Attribute* n = x.attribute("Name")) names.push_back(n->value);
            }
            for (const Element& c : x.children) self(c, self);
        };
        collect(doc_.roots[0], collect);
        no_target_alias_ = "hoops-no-target";
        for (int i = 2; std::find(names.begin(), names.end(), no_target_alias_) != names.end(); ++i) {
            no_target_alias_ = "hoops-no-target-" + std::to_string(i);
        }
    }
    no_target_used_ = true;
    const std::string why = hkey ? " that HOOPS resolves ('" + target->value + "': it does not implement HKEY: targets)"
                            : parent != nullptr && parent->name == "Animation"
                                ? " of its own (HOOPS does not inherit the parent animation's)"
                            : parent != nullptr && parent->name == "TargetObject"
                                ? " of its own (HOOPS does not apply the enclosing TargetObject)"
                                : "";
    note(Code::MIGRATE_NO_TARGET, e.at, {animation_label(e), why, "TOB:" + no_target_alias_}, path + "/@Target");
    set_attribute(e, "Target", "TOB:" + no_target_alias_);
}

void Rewriter::add_no_target_alias() {
    if (!no_target_used_) return;
    Element& root = doc_.roots[0];
    Element alias;
    alias.name = "TargetObject";
    alias.at = root.at;
    alias.self_closing = true;
    set_attribute(alias, "Name", no_target_alias_);
    set_attribute(alias, "Path", "");
    root.children.insert(root.children.begin(), std::move(alias));
    for (Comment& c : root.comments) ++c.before;
}

// A bracketed key's numbers at its top level (modifier groups such as
// [es N] skipped), and whether it has modifiers. false for a key that is not
// bracketed.
bool key_numbers(std::string_view item, std::vector<std::string>& numbers, bool& modified, bool& hold) {
    numbers.clear();
    modified = hold = false;
    if (item.size() < 2 || item.front() != '[' || item.back() != ']') return false;
    for (std::size_t i = 1; i + 1 < item.size();) {
        if (item[i] == ' ') {
            ++i;
            continue;
        }
        if (item[i] == '[') {
            int depth = 0;
            for (; i + 1 < item.size(); ++i) {
                if (item[i] == '[') ++depth;
                else if (item[i] == ']' && --depth == 0) break;
            }
            ++i;
            modified = true;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < item.size() && item[j] != ' ' && item[j] != '[') ++j;
        const std::string_view token = item.substr(i, j - i);
        if ((token[0] >= '0' && token[0] <= '9') || token[0] == '-') {
            numbers.emplace_back(token);
        } else {
            modified = true;
            hold = hold || token.find('*') != std::string_view::npos;
        }
        i = j;
    }
    return true;
}

std::string negated(const std::string& number) {
    if (number.starts_with('-')) return number.substr(1);
    if (std::strtod(number.c_str(), nullptr) == 0) return number;
    return "-" + number;
}

// R15: for k = 0 .. n-2, q_{k+1} := -q_{k+1} when q_k . q_{k+1} < 0, in turn
// (§6.9); '*' keys are the zero quaternion then, so they flip nothing.
void Rewriter::sign_fix(Element& e, const std::string& path) {
    std::vector<std::array<double, 4>> q;
    std::vector<bool> holds;
    std::vector<std::string> numbers;
    for (const Item& it : e.items) {
        bool modified = false, hold = false;
        if (!key_numbers(it.text, numbers, modified, hold)) return;
        if (hold) {
            q.push_back({0, 0, 0, 0});
        } else if (numbers.size() == 4) {
            std::array<double, 4> v{};
            for (std::size_t i = 0; i < 4; ++i) v[i] = std::strtod(numbers[i].c_str(), nullptr);
            q.push_back(v);
        } else {
            return;  // lint reports the key
        }
        holds.push_back(hold);
    }
    std::size_t flipped = 0, stripped = 0;
    Offset first = 0;
    for (std::size_t k = 0; k + 1 < q.size(); ++k) {
        double dot = 0;
        for (std::size_t i = 0; i < 4; ++i) dot += q[k][i] * q[k + 1][i];
        if (dot >= 0 || holds[k + 1]) continue;
        for (double& c : q[k + 1]) c = -c;
        Item& it = e.items[k + 1];
        bool modified = false, hold = false;
        (void)key_numbers(it.text, numbers, modified, hold);
        std::string text = "[";
        for (const std::string& n : numbers) text += " " + negated(n);
        it.text = text + "]";
        if (flipped++ == 0) first = it.at;
        if (modified) ++stripped;
    }
    if (flipped == 0) return;
    note(Code::MIGRATE_QUAT_SIGN_FIX, first,
         {std::to_string(flipped),
          stripped == 0 ? std::string()
                        : "; the modifiers of " + std::to_string(stripped) +
                              " of them are dropped, as HOOPS's replacement key has none"},
         path);
}

// R16
void Rewriter::loop_dead_time(Element& e, const std::string& path) {
    const Attribute* loop = e.attribute("Loop");
    Element* t = timeline_of(e);
    if (loop == nullptr || loop->value != "1" || t == nullptr || t->items.size() < 2) return;
    const auto ticks = hoops_ticks(*t);
    if (!ticks || std::adjacent_find(ticks->begin(), ticks->end(), std::greater_equal<>()) != ticks->end()) return;
    const long long t0 = ticks->front(), last = ticks->back();
    if (t0 <= 0 || last + t0 > INT_MAX) return;
    const std::size_t n = ticks->size();
    t->items.push_back({std::to_string(last + t0), t->items.back().at});
    std::size_t held = 0;
    for (Element& c : e.children) {
        if (c.name == "Timeline" || !one_of(c.name, kListElements) || c.items.size() != n) continue;
        if (one_of(c.name, kStepElements)) {
            Item before_last = c.items[n - 2];
            c.items.insert(c.items.end() - 1, std::move(before_last));
        } else {
            Item copy = c.items[n - 1];
            c.items.push_back(std::move(copy));
        }
        ++held;
    }
    note(Code::MIGRATE_LOOP_DEAD_TIME, t->items.front().at,
         {animation_label(e), std::to_string(t0), std::to_string(last), std::to_string(t0),
          std::to_string(last + t0), std::to_string(held)},
         path + "/Timeline");
}

bool Rewriter::element(Element& e, const std::string& path, const Element* parent, long long parent_loop,
                       bool instance) {
    deduplicate(e, path);
    literal_text(e, path);
    if (!e.self_closing && !e.end_name.empty() && e.end_name != e.name) {
        note(Code::MIGRATE_END_TAG, e.end_at, {e.end_name, e.name}, path);
    }
    if (!e.items.empty() && one_of(e.name, kContainers)) {
        return fail(e.items.front().at, "'<" + e.name + ">' holds elements, not list items like '" +
                                            e.items.front().text.substr(0, 40) + "'");
    }
    if (one_of(e.name, kListElements) && !keys_have_numbers(e)) return false;

    comments(e.comments, path);
    long long loop = parent_loop;
    if (e.name == "Animation" && !instance) {
        if (const Attribute* inst = e.attribute("InstanceOf"); inst != nullptr && !inst->value.empty()) {
            note(Code::MIGRATE_INSTANCE_IGNORED, inst->value_at, {animation_label(e), inst->value},
                 path + "/@InstanceOf");
            instance = true;
        }
    }
    if (!instance) {
        integers(e, path);
        not_used(e, path);
        if ((e.name == "Animdef" || e.name == "BehaviorManager") && parent == nullptr) {
            if (Attribute* d = e.attribute("Delay"); d != nullptr && d->value != "0") {
                note(Code::MIGRATE_NOT_USED, d->value_at,
                     {e.name + " Delay " + d->value, "0", "HOOPS stores it but never applies it"}, path + "/@Delay");
                d->value = "0";
            }
        }
        if (e.name == "Animation") {
            timeline_order(e, path);
            no_target(e, path, parent);
            animation(e, path, parent, parent_loop);
            const Attribute* l = e.attribute("Loop");
            loop = l != nullptr ? c_atoi(l->value) : (parent != nullptr && parent->name == "Animation" ? parent_loop : 0);
        }
        if (e.name == "TargetObject") pivot(e, path);
        extra_keys(e, path, parent);
        leading_signs(e, path);
        linear_letters(e, path);
        if (e.name == "QuatRotInterpolator" && parent != nullptr && parent->name == "Animation" &&
            !parent_is_nested_) {
            sign_fix(e, path);
        }
        if (e.name == "QuatRotInterpolator") quaternion_keys(e, path);
        if (e.name == "Action") action(e, path);
        if (e.name == "Condition") {
            if (Attribute* ev = e.attribute("Event"); ev != nullptr && ev->value == "ONANINIMRUNNING") {
                note(Code::MIGRATE_EVENT_SPELLING, ev->value_at, {ev->value, "ONANIMRUNNING"}, path + "/@Event");
                ev->value = "ONANIMRUNNING";
            }
        }
    }
    // Paths index an element among its siblings of the same name, when it has any.
    std::unordered_map<std::string_view, std::size_t> total, seen;
    for (const Element& c : e.children) ++total[c.name];
    const bool nested = e.name == "Animation" && parent != nullptr && parent->name == "Animation";
    for (Element& c : e.children) {
        const std::size_t index = ++seen[c.name];
        const std::string child_path =
            path + "/" + c.name + (total[c.name] > 1 ? "[" + std::to_string(index) + "]" : "");
        const bool outer = parent_is_nested_;
        if (e.name == "Animation") parent_is_nested_ = nested;
        const bool ok = element(c, child_path, &e, e.name == "Animation" ? loop : 0, instance);
        parent_is_nested_ = outer;
        if (!ok) return false;
    }
    if (e.name == "Animation" && !instance) loop_dead_time(e, path);
    return true;
}

}  // namespace

bool rewrite(DialectDocument& doc, diag::DiagnosticSink& sink) { return Rewriter(doc, sink).run(); }

}  // namespace hsfanim::hoops
