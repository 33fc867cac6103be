// Finding the animation XML that HOOPS embeds in an HSF file
// (hoops-mvo-reference.md §9.3): HOOPS treats an XML block as animation
// data only when it contains the substring "<Animdef", and its writer embeds
// exactly its serializer's output, from "<?xml" to "</Animdef>".
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace hsfanim::hoops {

/// Whether `bytes` is a container (an HSF stream or other binary data) rather
/// than animation text: it begins with HSF's ";; HSF" header, or holds a NUL
/// byte in its first 4 KiB.
[[nodiscard]] bool is_container(std::string_view bytes);

struct Block {
    std::size_t offset = 0;
    std::size_t size = 0;
};

/// The first embedded animation block: from the "<?xml" that directly
/// precedes the first "<Animdef" (within the same run of text bytes), or
/// from "<Animdef" itself, through the '>' of the first "</Animdef" after it
/// (or to the end of that run of text when there is none, so that the
/// migration reports what is missing). nullopt when there is no "<Animdef".
[[nodiscard]] std::optional<Block> find_animation_block(std::string_view bytes);

}  // namespace hsfanim::hoops
