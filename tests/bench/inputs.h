// The files hsfanim_bench measures, named on its command line, and reading
// them. Each benchmark reads its input before its timed loop.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hsfanim::bench {

struct Inputs {
    struct Xml {
        std::string label;  // "keyframes", "markup": the suffix of the benchmarks' names
        std::string path;
    };
    std::vector<Xml> xml;  // --xml=LABEL=FILE.xml, any number: lint, compile and the libxml2 peer
    std::string hsfa;      // --hsfa=FILE.hsfa: open against memcpy
    std::string rig;       // --rig=FILE.hsfa (hsfanim_rig, compiled): playback and the streaming floor
    std::string rig_limit; // --rig-limit=FILE.hsfa: a rig of rt::max_frame_count channels, one frame of it
    std::string rig_ends;  // --rig-ends=FILE.hsfa: hsfanim_rig --ends, one call over every animation's end
};

/// The bytes of `path`; throws std::runtime_error naming it when it cannot be read.
[[nodiscard]] std::vector<std::uint8_t> read_file(const std::string& path);

/// Registers each group's benchmarks for the inputs it needs that were given.
void register_open_benchmarks(const Inputs& inputs);
void register_play_benchmarks(const Inputs& inputs);
void register_lint_benchmarks(const Inputs& inputs);

}  // namespace hsfanim::bench
