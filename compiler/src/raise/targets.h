// The target table back as XML: which targets become TargetObject elements,
// and what a Target attribute writes to name each one. Internal to
// hsfanim::raise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "why.h"

namespace hsfanim::raise {

struct TargetPlan {
    std::size_t objects = 0;         // targets [0, objects) are TargetObject elements
    std::vector<std::string> paths;  // each target's descriptor ("SPATH:MODEL/a/POSITION"); "" for kind None
    std::vector<std::string> references;  // what names it in a Target attribute; "" when nothing can
};

/// Plans the targets of verified `doc`. `uses` lists the targets in the order
/// lowering resolves references to them (every animation in pre-order, then
/// each sensor's conditions and then its actions), repeats included. Fails
/// when lowering could not have made this table: a descriptor it would
/// compile differently (untrimmed, a camera word left in an SPATH, a TID or
/// HKEY whose id is not its text), two TargetObjects with one descriptor
/// of which none has a name to alias, or targets after the TargetObjects
/// that are not in order of first use.
[[nodiscard]] bool plan_targets(const fb::Document& doc, const std::vector<std::int32_t>& uses,
                                TargetPlan& out, Why& why);

}  // namespace hsfanim::raise
