#include "refusal.h"

#include <utility>

#include "hsfanim/check/limits.h"
#include "hsfanim/rt/program.h"

// The format's limits are defined twice, for documents
// (hsfanim/check/limits.h, which the checker and lowering use) and for
// compiled files (hsfanim/rt/program.h, which runtime-min's verifier uses;
// the runtime cannot depend on the validator). Lowering sees both: they must
// agree, or a document that lints could compile to a file the runtime
// refuses (or the runtime accept what no document can say).
static_assert(hsfanim::check::kMaxKeyValue == double{hsfanim::rt::max_key_value},
              "check::kMaxKeyValue and rt::max_key_value must be equal");
static_assert(hsfanim::check::kMaxTcb == double{hsfanim::rt::max_tcb}, "check::kMaxTcb and rt::max_tcb must be equal");
static_assert(hsfanim::check::kMaxTime == hsfanim::rt::max_time && hsfanim::check::kMaxLoop == hsfanim::rt::max_time,
              "check::kMaxTime and kMaxLoop must be rt::max_time, the largest time and Loop runtime-min opens");
static_assert(hsfanim::check::kMaxPlayerCount == hsfanim::rt::max_count,
              "check::kMaxPlayerCount and rt::max_count must be equal");
static_assert(hsfanim::check::kMaxFrameCount == hsfanim::rt::max_frame_count,
              "check::kMaxFrameCount and rt::max_frame_count must be equal");

namespace hsfanim::lower {

void Refusal::refuse(diag::Code code, model::Offset at, std::vector<std::string> args, std::string path) {
    // One refusal is enough to stop; later ones would mostly repeat what the
    // checker already said about the same document.
    if (!refused_) sink_.report(code, diag::Location::at(doc_.source, at), std::move(args), std::move(path));
    refused_ = true;
}

}  // namespace hsfanim::lower
