// What every rule family shares: the document, its resolution, the options
// and the sink, and a few ways of naming things in messages. Internal to
// hsfanim::check; the rules themselves are listed in hsfanim/check/check.h.
#pragma once

#include <string>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/labels.h"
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

// Names for messages (hsfanim/check/labels.h), with the context's document.
[[nodiscard]] inline std::string animation_label(const Context& ctx, const ResolvedAnimation& a) {
    return animation_label(ctx.doc, a);
}
[[nodiscard]] inline std::string animation_ref(const Context& ctx, const ResolvedAnimation& a) {
    return animation_ref(ctx.doc, a);
}
[[nodiscard]] inline std::string item_text(const Context& ctx, const model::Key& key) {
    return item_text(ctx.doc, key);
}

// The rule families, one file each (rules_<family>.cpp).
void check_structure(const Context& ctx);
void check_timing(const Context& ctx);
void check_keys(const Context& ctx);
void check_animations(const Context& ctx);
void check_references(const Context& ctx);
void check_instancing(const Context& ctx);
void check_sensors(const Context& ctx);
void check_limits(const Context& ctx);
void check_hoops(const Context& ctx);

}  // namespace hsfanim::check
