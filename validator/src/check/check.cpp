#include "hsfanim/check/check.h"

#include "rules.h"

namespace hsfanim::check {

std::string animation_label(const Context& ctx, const ResolvedAnimation& a) {
    if (!a.name.empty()) return a.name;
    return "at line " + std::to_string(ctx.doc.source->line_col(a.node->at).line);
}

std::string animation_ref(const Context& ctx, const ResolvedAnimation& a) {
    return a.name.empty() ? animation_label(ctx, a) : "'" + a.name + "'";
}

std::string interpolator_label(const model::Interpolator& ip) {
    std::string s = model::element_name(ip.kind);
    if (ip.name.present && !ip.name.text.empty()) s += " '" + ip.name.text + "'";
    return s;
}

bool check(const model::Document& doc, const CheckOptions& options, diag::DiagnosticSink& sink) {
    const std::size_t errors_before = sink.errors();
    const Resolved resolved = resolve(doc);
    const Context ctx{doc, resolved, options, sink};
    check_structure(ctx);
    if (doc.root_name == "Animdef" || doc.root_name == "BehaviorManager") {
        check_timing(ctx);
        check_keys(ctx);
        check_animations(ctx);
        check_references(ctx);
        check_instancing(ctx);
        check_sensors(ctx);
        if (options.hoops) check_hoops(ctx);
    }
    return sink.errors() == errors_before;
}

}  // namespace hsfanim::check
