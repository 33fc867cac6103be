#include "read_bytes.h"

#include <flatbuffers/base.h>

#include <algorithm>

#include "options.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

namespace hsfanim::tool {

std::optional<std::size_t> binary_size_cap(const Options& o) {
    const auto m = o.value("max-file-size");
    if (!m) return std::size_t{256} << 20;
    const auto n = parse_count(*m);
    if (!n) return std::nullopt;
    return std::min<std::size_t>(*n, FLATBUFFERS_MAX_BUFFER_SIZE - 1);
}

std::optional<std::vector<std::uint8_t>> read_bytes(const std::string& path, std::size_t max,
                                                    std::string& err) {
    std::ifstream file;
    std::istream* in = &std::cin;
    if (path != "-") {
        file.open(path, std::ios::binary);
        if (!file) {
            err = std::strerror(errno);
            return std::nullopt;
        }
        in = &file;
    }
    std::vector<std::uint8_t> out;
    std::array<char, 65536> chunk{};
    while (*in) {
        in->read(chunk.data(), chunk.size());
        const auto n = static_cast<std::size_t>(in->gcount());
        if (out.size() + n > max) {
            err = "larger than the limit of " + std::to_string(max) + " bytes";
            return std::nullopt;
        }
        out.insert(out.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(n));
    }
    if (in->bad()) {
        err = "read error";
        return std::nullopt;
    }
    return out;
}

}  // namespace hsfanim::tool
