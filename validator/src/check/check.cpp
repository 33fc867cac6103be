#include "hsfanim/check/check.h"

#include "rules.h"

namespace hsfanim::check {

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
        check_limits(ctx);
        if (options.hoops) check_hoops(ctx);
    }
    return sink.errors() == errors_before;
}

}  // namespace hsfanim::check
