// Refusals: what lowering reports when a document breaks an invariant of the
// binary format. That only happens when the user downgraded or ignored the
// checker's error for it (--severity, --ignore); each refusal names the same
// code the checker uses for the rule. Internal to hsfanim::lower.
#pragma once

#include <string>
#include <vector>

#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::lower {

class Refusal {
public:
    Refusal(const model::Document& doc, diag::DiagnosticSink& sink) : doc_(doc), sink_(sink) {}

    /// Reports `code` at `at` (an offset into the document's source) and marks
    /// the document as not lowerable, whatever severity the sink gives it.
    void refuse(diag::Code code, model::Offset at, std::vector<std::string> args, std::string path);

    /// Marks the document as not lowerable without a diagnostic: for what
    /// the model's parser already reported (a model::Key with `refused`).
    void refuse_reported() { refused_ = true; }

    [[nodiscard]] bool refused() const { return refused_; }
    [[nodiscard]] const model::Document& document() const { return doc_; }

private:
    const model::Document& doc_;
    diag::DiagnosticSink& sink_;
    bool refused_ = false;
};

}  // namespace hsfanim::lower
