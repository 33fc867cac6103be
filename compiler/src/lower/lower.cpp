#include "hsfanim/lower/lower.h"

#include "plan.h"
#include "refusal.h"

namespace hsfanim::lower {

std::optional<std::vector<std::uint8_t>> lower(const model::Document& doc, const check::Resolved& resolved,
                                               const LowerOptions& options, diag::DiagnosticSink& sink) {
    (void)options;
    Refusal refusal(doc, sink);
    const Plan plan = make_plan(doc, resolved, refusal);
    if (refusal.refused()) return std::nullopt;
    return emit(plan);
}

}  // namespace hsfanim::lower
