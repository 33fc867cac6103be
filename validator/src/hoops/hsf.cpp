// HSF embedding. A "run of text" is a stretch without NUL bytes: the XML
// opcode's length and the neighbouring binary opcodes almost always hold
// one, and the block itself never does (the tokenizer refuses control
// characters anyway). Searching back for "<?xml" is bounded, so a hostile
// file costs linear time.
#include "hsfanim/hoops/hsf.h"

namespace hsfanim::hoops {

bool is_container(std::string_view bytes) {
    if (bytes.substr(0, 6) == ";; HSF") return true;
    return bytes.substr(0, 4096).find('\0') != std::string_view::npos;
}

std::optional<Block> find_animation_block(std::string_view bytes) {
    const std::size_t tag = bytes.find("<Animdef");
    if (tag == std::string_view::npos) return std::nullopt;
    const std::size_t run_start = [&] {
        const std::size_t nul = bytes.rfind('\0', tag);
        return nul == std::string_view::npos ? std::size_t{0} : nul + 1;
    }();
    std::size_t start = tag;
    constexpr std::size_t kDeclarationReach = 512;
    const std::size_t from = tag - std::min(tag - run_start, kDeclarationReach);
    if (const std::size_t decl = bytes.substr(from, tag - from).rfind("<?xml"); decl != std::string_view::npos) {
        start = from + decl;
    }
    std::size_t run_end = bytes.find('\0', tag);
    if (run_end == std::string_view::npos) run_end = bytes.size();
    std::size_t end = run_end;
    if (const std::size_t close = bytes.substr(tag, run_end - tag).find("</Animdef"); close != std::string_view::npos) {
        const std::size_t gt = bytes.find('>', tag + close);
        if (gt != std::string_view::npos && gt < run_end) end = gt + 1;
    }
    return Block{start, end - start};
}

}  // namespace hsfanim::hoops
