// The events a Condition can wait for and the action types an Action can
// have (DECISIONS.md §5.7-§5.8, hoops-mvo-reference.md §8): their names,
// accepted aliases, whether an event is an edge or a level, and the kind of
// target each needs. The checker judges sensors by these tables and the
// compiler lowers them by them.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace hsfanim::check {

/// The kind of target an event or action type needs.
enum class TargetNeed : std::uint8_t { object, anim, ssr, anim_or_ssr, object_or_none, none };

struct EventInfo {
    std::string_view name;  // canonical: "ONLCLICK"
    bool edge;              // happens at an instant (else a state: a level condition)
    TargetNeed need;
};

/// The canonical events, in the order of hsfanim.fbs's `Event` enum.
[[nodiscard]] std::span<const EventInfo> events();

/// The event a written name means, accepting the aliases ONCLICK and
/// ONANINIMRUNNING (`*alias` is then set to true); nullptr when unknown.
[[nodiscard]] const EventInfo* find_event(std::string_view written, bool* alias = nullptr);

struct ActionInfo {
    std::string_view name;  // "ACTIVATE"
    TargetNeed need;
    bool delay_value;       // its Value is a delay in ticks
};

/// The known action types, in the order of hsfanim.fbs's `ActionType` enum
/// (whose last value, User, stands for every '$'-prefixed type).
[[nodiscard]] std::span<const ActionInfo> actions();

/// The action type of a name; nullptr when unknown (and for '$' types).
[[nodiscard]] const ActionInfo* find_action(std::string_view name);

}  // namespace hsfanim::check
