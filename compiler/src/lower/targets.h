// The target table: every object the document animates or senses, once.
//
// Every TargetObject is a target of its own, in document order. A descriptor
// written anywhere else (an Animation's Target, a Condition's or Action's)
// resolves to the target with the same key — its kind, camera role and
// descriptor as compiled, so "SPATH: MODEL/a" and "SPATH:MODEL/a" are one
// target, and so are SCENE/CAMERAPOS and SCENE/POSITION — and, when there is
// none yet, adds an unnamed one. TOB:name follows
// the alias (through TargetObjects whose Path is itself a TOB:). A trailing
// camera word of an SPATH (POSITION, TARGET, ...; reference §7.2) becomes the
// target's camera role and is stripped from its descriptor. Internal to
// hsfanim::lower.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/resolve.h"
#include "plan.h"

namespace hsfanim::lower {

class TargetTable {
public:
    /// Adds every TargetObject of `doc`; refuses values the format cannot
    /// hold (a zero Rotation, SubTarget indices outside 0..2^32-1).
    TargetTable(const model::Document& doc, const check::Resolved& resolved, Refusal& refusal);

    /// The target an object descriptor (SPATH:, TOB:, TID:, HKEY:) names,
    /// added when new; -1 for any other text, or a TOB: that does not resolve.
    [[nodiscard]] std::int32_t resolve(std::string_view text);

    [[nodiscard]] std::vector<PlanTarget> take() { return std::move(targets_); }

private:
    [[nodiscard]] std::int32_t of_object(const model::TargetObject* t) const;
    [[nodiscard]] const model::TargetObject* alias(std::string_view name) const;

    const check::Resolved& resolved_;
    std::vector<PlanTarget> targets_;
    std::map<std::string, std::int32_t, std::less<>> by_key_;
    std::vector<const model::TargetObject*> objects_;  // index i: the TargetObject of target i, if any
};

}  // namespace hsfanim::lower
