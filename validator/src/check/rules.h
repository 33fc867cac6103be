// What every rule family shares: the document, its resolution, the options
// and the sink, and a few ways of naming things in messages. Internal to
// hsfanim::check; the rules themselves are listed in hsfanim/check/check.h.
#pragma once

#include <string>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/labels.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/check/streamed_keys.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::check {

struct Context {
    const model::Document& doc;
    const Resolved& resolved;
    const CheckOptions& options;
    diag::DiagnosticSink& sink;
    // Set while StreamedKeys judges keys during the read: the key rules'
    // findings go here instead of to the sink (rules_keys.cpp).
    std::vector<StreamedKeys::Finding>* record = nullptr;

    [[nodiscard]] diag::Location at(model::Offset offset) const {
        return diag::Location::at(doc.source, offset);
    }
    diag::Reported report(diag::Code code, model::Offset offset, std::vector<std::string> args,
                          std::string path) const {
        return sink.report(code, at(offset), std::move(args), std::move(path));
    }
    // report() for the rules StreamedKeys runs while the document is read:
    // with `record`, the finding is kept there instead.
    void emit(StreamedKeys::Finding f) const {
        if (record != nullptr) {
            record->push_back(std::move(f));
            return;
        }
        diag::Reported r = report(f.code, f.at, std::move(f.args), std::move(f.path));
        if (f.has_note) r.note(at(f.note_at), std::move(f.note));
    }
    // Reports what StreamedKeys recorded, in order.
    void replay(const std::vector<StreamedKeys::Finding>& findings) const {
        for (const StreamedKeys::Finding& f : findings) emit(f);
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

// The parts of the rules that read keys and ticks, which StreamedKeys runs
// as the document is read: K1-K4 on each key of `ip` (check_keys), K3 on
// each entry of `t` (check_keys) and T2 on `t` (check_timing).
void check_key_items(const Context& ctx, const model::Interpolator& ip);
void check_entry_modifiers(const Context& ctx, const model::Timeline& t);
void check_ticks(const Context& ctx, const model::Timeline& t);

}  // namespace hsfanim::check
