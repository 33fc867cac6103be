#include "refusal.h"

#include <utility>

namespace hsfanim::lower {

void Refusal::refuse(diag::Code code, model::Offset at, std::vector<std::string> args, std::string path) {
    // One refusal is enough to stop; later ones would mostly repeat what the
    // checker already said about the same document.
    if (!refused_) sink_.report(code, diag::Location::at(doc_.source, at), std::move(args), std::move(path));
    refused_ = true;
}

}  // namespace hsfanim::lower
