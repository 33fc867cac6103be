// What every rule family shares: the document, its resolution, the options
// and the sink, and a few ways of naming things in messages. Internal to
// hsfanim::check; the rules themselves are listed in hsfanim/check/check.h.
#pragma once

#include <string>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::check {

struct Context {
    const model::Document& doc;
    const Resolved& resolved;
    const CheckOptions& options;
    diag::DiagnosticSink& sink;

    [[nodiscard]] diag::Location at(model::Offset offset) const {
        return diag::Location::at(doc.source, offset);
    }
    diag::Reported report(diag::Code code, model::Offset offset, std::vector<std::string> args,
                          std::string path) const {
        return sink.report(code, at(offset), std::move(args), std::move(path));
    }
};

/// "animation 'door/hinge'" style names for messages; unnamed things are
/// named by position ("the animation at line 12").
[[nodiscard]] std::string animation_label(const Context& ctx, const ResolvedAnimation& a);
/// The same, ready to follow the word "animation": "'door/hinge'" or "at line 12".
[[nodiscard]] std::string animation_ref(const Context& ctx, const ResolvedAnimation& a);
/// "PosInterpolator 'p'" or "PosInterpolator".
[[nodiscard]] std::string interpolator_label(const model::Interpolator& ip);

// The rule families, one file each (rules_<family>.cpp).
void check_structure(const Context& ctx);
void check_timing(const Context& ctx);
void check_keys(const Context& ctx);
void check_animations(const Context& ctx);
void check_references(const Context& ctx);
void check_instancing(const Context& ctx);
void check_sensors(const Context& ctx);
void check_hoops(const Context& ctx);

}  // namespace hsfanim::check
