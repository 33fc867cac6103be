// Limit rule C1 (check.h): no more animations, channels, targets,
// sub-targets, sensors, conditions or actions than a player holds
// (kMaxFrameCount, 2^17, for animations, channels and segment-switch keys;
// kMaxPlayerCount, 2^20, for the others), LIMIT_COUNT. The counts, and what each
// counts, are in player_counts.cpp: the compiler's lowering refuses the same.
#include "hsfanim/check/player_counts.h"
#include "rules.h"

namespace hsfanim::check {

void check_limits(const Context& ctx) {
    for (const CountExcess& e : player_count_excesses(ctx.doc, ctx.resolved)) {
        ctx.report(diag::Code::LIMIT_COUNT, e.at, e.args(), e.path);
    }
}

}  // namespace hsfanim::check
