// Animation names: the binary holds hierarchical names ("door/hinge"); the
// XML writes each level's own name and refers to animations by names that
// the checker's resolution (check::Resolved::find_animation) takes back to
// the same animation. Internal to hsfanim::raise.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "hsfanim/check/resolve.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "why.h"

namespace hsfanim::raise {

class AnimationNames {
public:
    /// Precondition: `doc` is verified (rt::Program::open): parents in range, pre-order.
    explicit AnimationNames(const fb::Document& doc);

    /// The hierarchical name of animation `i`, "" when unnamed.
    [[nodiscard]] const std::string& name(std::size_t i) const { return resolved_.animations[i].name; }

    /// The Name attribute that gives animation `i` its hierarchical name: the
    /// name less its nearest named ancestor's and the '/' after it ("" when
    /// unnamed). Fails when no Name attribute can give it that name.
    [[nodiscard]] bool written_name(std::size_t i, std::string& out, Why& why) const;

    /// An InstanceOf value that, resolved from instance `i`'s scope, names
    /// `source`: its full name, else a name relative to an enclosing
    /// animation; nullopt when none does (an unnamed or shadowed source).
    [[nodiscard]] std::optional<std::string> instance_of(std::size_t i, std::size_t source) const;

    /// A Condition's or Action's Target naming animation `a` ("ANIM:door/hinge"),
    /// nullopt when none resolves to it (unnamed, or a duplicate name).
    [[nodiscard]] std::optional<std::string> reference(std::size_t a) const;

private:
    check::Resolved resolved_;  // names, parents and the name index only
};

}  // namespace hsfanim::raise
