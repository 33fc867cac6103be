#include "hsfanim/check/sensor_vocabulary.h"

#include <array>

namespace hsfanim::check {
namespace {

constexpr std::array<EventInfo, 8> kEvents = {{
    {"ONLCLICK", true, TargetNeed::object},
    {"ONMOUSEENTER", true, TargetNeed::object},
    {"ONMOUSELEAVE", true, TargetNeed::object},
    {"ONANIMFINISHED", true, TargetNeed::anim},
    {"ONANIMRUNNING", false, TargetNeed::anim},
    {"ONSENSORACTIVATED", true, TargetNeed::ssr},
    {"ONSENSORACTIVE", false, TargetNeed::ssr},
    {"ONSENSORACTION", true, TargetNeed::none},
}};

struct Alias {
    std::string_view alias;
    std::size_t event;  // index into kEvents
};
constexpr std::array<Alias, 2> kAliases = {{
    {"ONCLICK", 0},          // the specification's brief name for ONLCLICK
    {"ONANINIMRUNNING", 4},  // what HOOPS writes for ONANIMRUNNING, and cannot read back
}};

constexpr std::array<ActionInfo, 9> kActions = {{
    {"ACTIVATE", TargetNeed::anim_or_ssr, true},
    {"DEACTIVATE", TargetNeed::anim_or_ssr, false},
    {"RESET", TargetNeed::anim, false},
    {"RESTART", TargetNeed::anim, false},
    {"CONTINUE", TargetNeed::anim, true},  // ACTIVATE here (DECISIONS §5.7), so a delay too
    {"INFOTEXT", TargetNeed::object_or_none, false},
    {"LOADFILE", TargetNeed::none, false},
    {"LOADURL", TargetNeed::none, false},
    {"DOACTION", TargetNeed::none, false},
}};

}  // namespace

std::span<const EventInfo> events() { return kEvents; }

const EventInfo* find_event(std::string_view written, bool* alias) {
    if (alias != nullptr) *alias = false;
    for (const EventInfo& e : kEvents) {
        if (e.name == written) return &e;
    }
    for (const Alias& a : kAliases) {
        if (a.alias == written) {
            if (alias != nullptr) *alias = true;
            return &kEvents[a.event];
        }
    }
    return nullptr;
}

std::span<const ActionInfo> actions() { return kActions; }

const ActionInfo* find_action(std::string_view name) {
    for (const ActionInfo& a : kActions) {
        if (a.name == name) return &a;
    }
    return nullptr;
}

}  // namespace hsfanim::check
