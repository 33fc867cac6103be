// Resolution: what the document means once names, inheritance and instancing
// are worked out. The checker judges it; the compiler lowers it, so both see
// the same answer.
//
// - Target descriptors (`TYPE:descriptor`, reference §7.1) are split.
// - Animations are listed in document order (pre-order) with their parent,
//   their hierarchical name (`door/hinge`, DECISIONS §5.5) and their
//   parameters after inheritance: a nested Animation inherits every
//   parameter of its parent that it does not set, Target included, and an
//   Animation inside a TargetObject targets that alias (`TOB:<Name>`)
//   unless it names another.
// - InstanceOf is resolved to an index (or left -1).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/target.h"
#include "hsfanim/model/document.h"

namespace hsfanim::check {

/// A value after inheritance, and where it was written (the animation that
/// set it, possibly an ancestor; -1 when it is the default).
template <class T>
struct Inherited {
    T value{};
    int from = -1;
    model::Offset at = 0;  // the attribute's value in the source
};

struct ResolvedAnimation {
    const model::Animation* node = nullptr;
    int parent = -1;           // index into Resolved::animations; -1 at top level
    int depth = 0;             // 0 at top level
    const model::TargetObject* enclosing = nullptr;  // the TargetObject it sits in, if any
    std::string name;          // hierarchical: "door/hinge"; "" when unnamed. Unnamed
                               // levels add no level to the names below them.
    std::vector<int> children; // indices

    Inherited<std::string> target;  // "TOB:alias" when inherited from an enclosing TargetObject
    Inherited<std::int64_t> loop, rloop, delay, active, current_tick, accel_time, decel_time;

    int instance_of = -1;       // resolved InstanceOf source, -1 when none or unresolved
    bool is_instance() const { return node->instance_of.present && !node->instance_of.text.empty(); }
};

struct Resolved {
    std::vector<ResolvedAnimation> animations;
    std::map<std::string, int, std::less<>> animation_by_name;  // hierarchical name -> first index
    std::map<std::string, const model::TargetObject*, std::less<>> target_objects;  // by Name (first)
    std::map<std::string, const model::Sensor*, std::less<>> sensors;               // by Name (first)

    /// Looks an animation up by hierarchical name; relative to `scope` (an
    /// animation index: its children, then its parent's, ...) before the top
    /// level. Returns -1 when not found.
    [[nodiscard]] int find_animation(std::string_view name, int scope = -1) const;
    /// Every hierarchical animation name, for suggestions.
    [[nodiscard]] std::vector<std::string> animation_names() const;
};

[[nodiscard]] Resolved resolve(const model::Document& doc);

}  // namespace hsfanim::check
