// Sensor rules E1-E4 (check.h):
//   E1 Condition events are known (EVENT_UNKNOWN); accepted alternative
//      spellings are noted (EVENT_ALIAS);
//   E2 Invert only on level events (INVERT_ON_EDGE); IdleOnly only on object
//      targets (IDLE_ONLY_TARGET);
//   E3 Action types are known (ACTION_UNKNOWN), Conditions and Actions name
//      the kind of target their event or type needs (TARGET_KIND), and
//      ACTIVATE's Value is a delay in ticks (VALUE_NOT_NUMBER), within the
//      format's times (TICK_RANGE, hsfanim/check/limits.h);
//   E4 a sensor can fire: it has a Condition (SENSOR_NO_CONDITION) and at most
//      one edge event (SENSOR_TWO_EDGES).
//
// Whether a target's prefix is known and whether its name resolves is
// rules_references.cpp's; here a target with an unknown prefix is left
// alone, so that one mistake gives one diagnostic.
//
// Decisions beyond check.h:
// - Events and action types are case-sensitive (DECISIONS §1.3); a
//   different case is suggested ("onlclick" -> "ONLCLICK").
// - A missing or empty Event or Type is unknown (arg ""); an empty Target is
//   no target.
// - ONSENSORACTION, LOADFILE, LOADURL and DOACTION use no target; one that is
//   written anyway is not an error (the specification lets parsers skip what
//   they do not use), but it is still checked as a descriptor.
// - CONTINUE is ACTIVATE here (DECISIONS §5.7), so its Value is a delay too.
// - IdleOnly is judged only on a written target: without one, the event
//   either needs a target (TARGET_KIND says so) or uses none.
// - SENSOR_TWO_EDGES pairs every further edge condition with the first.
#include <array>
#include <cctype>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/limits.h"
#include "hsfanim/model/item_parser.h"
#include "hsfanim/check/sensor_vocabulary.h"
#include "rules.h"
#include "suggest.h"

namespace hsfanim::check {
namespace {

using diag::Code;

using Need = TargetNeed;

std::string_view describe(Need n) {
    switch (n) {
        case Need::object: return "an object (SPATH:, TOB:, TID: or HKEY:)";
        case Need::anim: return "an animation (ANIM:)";
        case Need::ssr: return "a sensor (SSR:)";
        case Need::anim_or_ssr: return "an animation (ANIM:) or a sensor (SSR:)";
        case Need::object_or_none: return "an object (SPATH:, TOB:, TID: or HKEY:) or no target";
        case Need::none: return "no target";
    }
    return "";
}

bool satisfies(TargetType t, Need n) {
    switch (n) {
        case Need::object:
        case Need::object_or_none: return is_object(t);
        case Need::anim: return t == TargetType::anim;
        case Need::ssr: return t == TargetType::ssr;
        case Need::anim_or_ssr: return t == TargetType::anim || t == TargetType::ssr;
        case Need::none: return true;
    }
    return true;
}

bool needs_target(Need n) { return n != Need::object_or_none && n != Need::none; }

std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

bool iequal(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::toupper(static_cast<unsigned char>(a[i])) !=
            std::toupper(static_cast<unsigned char>(b[i]))) {
            return false;
        }
    }
    return true;
}

// did_you_mean(), preferring a candidate that differs only in case: the edit
// distance alone finds "onlclick" too far from "ONLCLICK".
template <class T>
std::string suggestion(std::string_view name, std::span<const T> known) {
    std::vector<std::string> names;
    for (const T& k : known) {
        if (iequal(name, k.name)) return "; did you mean '" + std::string(k.name) + "'?";
        names.emplace_back(k.name);
    }
    return did_you_mean(name, names);
}

std::string sensor_label(const Context& ctx, const model::Sensor& s) {
    if (!s.name.text.empty()) return "'" + s.name.text + "'";
    return "at line " + std::to_string(ctx.doc.source->line_col(s.at).line);
}

// Where to point at an attribute: its value when written, else its element.
template <class T>
model::Offset where(const model::Attr<T>& a, const model::Node& n) {
    return a.present ? a.value_at : n.at;
}

// TARGET_KIND for a Condition or Action. Returns false when it reported.
bool check_kind(const Context& ctx, std::string_view what, Need need,
                const model::Attr<std::string>& target, const model::Node& node) {
    const std::string path = node.path + "/@Target";
    if (target.text.empty()) {
        if (!needs_target(need)) return true;
        ctx.report(Code::TARGET_KIND, where(target, node),
                   {std::string(what), std::string(describe(need)), " as its Target"}, path);
        return false;
    }
    const TargetRef ref = parse_target(target.text);
    // An unknown prefix is TARGET_PREFIX's.
    if (ref.type == TargetType::unknown || satisfies(ref.type, need)) return true;
    ctx.report(Code::TARGET_KIND, target.value_at,
               {std::string(what), std::string(describe(need)), ", not '" + target.text + "'"},
               path);
    return false;
}

// E1-E3 for one Condition; returns its event when known (aliases resolved).
const EventInfo* check_condition(const Context& ctx, const model::Condition& c) {
    const std::string& written = c.event.text;
    const std::string path = c.path + "/@Event";
    bool alias = false;
    const EventInfo* event = find_event(written, &alias);
    if (alias) ctx.report(Code::EVENT_ALIAS, c.event.value_at, {written, std::string(event->name)}, path);
    if (event == nullptr) {
        ctx.report(Code::EVENT_UNKNOWN, where(c.event, c),
                   {written, written.empty() ? std::string() : suggestion(written, events())}, path);
    }
    if (event != nullptr && event->edge && c.invert.value_or(0) != 0) {
        ctx.report(Code::INVERT_ON_EDGE, c.invert.value_at, {written}, c.path + "/@Invert");
    }
    const bool kind_ok = event == nullptr || check_kind(ctx, written, event->need, c.target, c);
    if (kind_ok && c.idle_only.value_or(0) != 0 && !c.target.text.empty()) {
        const TargetType t = parse_target(c.target.text).type;
        if (t != TargetType::unknown && !is_object(t)) {
            ctx.report(Code::IDLE_ONLY_TARGET, c.idle_only.value_at, {c.target.text},
                       c.path + "/@IdleOnly");
        }
    }
    return event;
}

void check_action(const Context& ctx, const model::Action& a) {
    const std::string& type = a.type.text;
    if (!type.empty() && type.front() == '$') return;  // user-defined: the host's business
    const ActionInfo* info = find_action(type);
    if (info == nullptr) {
        ctx.report(Code::ACTION_UNKNOWN, where(a.type, a),
                   {type, type.empty() ? std::string() : suggestion(type, actions())},
                   a.path + "/@Type");
        return;
    }
    (void)check_kind(ctx, type, info->need, a.target, a);
    const std::string_view value = trim(a.value.text);
    if (info->delay_value && !value.empty()) {
        const std::optional<std::int64_t> ticks = model::parse_integer(value);
        if (!ticks || *ticks < 0) {
            ctx.report(Code::VALUE_NOT_NUMBER, a.value.value_at,
                       {type, a.value.text, "a delay in ticks (an integer >= 0)"},
                       a.path + "/@Value");
        } else if (*ticks > kMaxTime) {
            ctx.report(Code::TICK_RANGE, a.value.value_at, {std::to_string(*ticks), std::to_string(kMaxTime)},
                       a.path + "/@Value");
        }
    }
}

void check_sensor(const Context& ctx, const model::Sensor& s) {
    const std::string label = sensor_label(ctx, s);
    if (s.conditions.empty()) ctx.report(Code::SENSOR_NO_CONDITION, s.at, {label}, s.path);
    const model::Condition* first_edge = nullptr;
    for (const model::Condition& c : s.conditions) {
        const EventInfo* event = check_condition(ctx, c);
        if (event == nullptr || !event->edge) continue;
        if (first_edge == nullptr) {
            first_edge = &c;
            continue;
        }
        ctx.report(Code::SENSOR_TWO_EDGES, c.event.value_at,
                   {label, first_edge->event.text, c.event.text}, c.path + "/@Event")
            .note(ctx.at(first_edge->event.value_at), "first edge condition here");
    }
    for (const model::Action& a : s.actions) check_action(ctx, a);
}

}  // namespace

void check_sensors(const Context& ctx) {
    for (const model::Sensor& s : ctx.doc.animdef.sensors) check_sensor(ctx, s);
}

}  // namespace hsfanim::check
