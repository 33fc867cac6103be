// hsfanim_bench: the in-process benchmarks of issue 7 (Google Benchmark).
//
//   hsfanim_bench [--benchmark_...] [--xml=LABEL=FILE.xml ...] [--hsfa=FILE.hsfa] [--rig=RIG.hsfa]
//                 [--rig-limit=RIG.hsfa] [--rig-ends=ENDS.hsfa]
//
// Each group runs for the inputs given: --xml lint, compile and their libxml2
// peer (lint_bench.cpp), --hsfa open against memcpy (open_bench.cpp), --rig
// playback against streaming the keys (play_bench.cpp; RIG.hsfa is
// hsfanim_rig's output, compiled), --rig-limit one frame of a rig at the
// count limit and --rig-ends one call over the ends of as many animations
// (hsfanim_rig --ends; reliability.md §7 B.7). tests/bench/run gives all of them and
// turns the JSON into the table of docs/bench.md; CI runs each once on tiny
// inputs (smoke_test.cmake). Figures are ratios to the peer in the same run,
// never assertions.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "failure.h"
#include "inputs.h"

namespace {

constexpr const char* kUsage =
    "Usage: hsfanim_bench [--benchmark_...] [--xml=LABEL=FILE.xml ...] [--hsfa=FILE.hsfa] [--rig=RIG.hsfa]\n"
    "                     [--rig-limit=RIG.hsfa] [--rig-ends=ENDS.hsfa]\n";

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);  // takes the --benchmark_ flags out
    hsfanim::bench::Inputs inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const auto value = [&](std::string_view flag) { return std::string(a.substr(flag.size())); };
        if (a.starts_with("--xml=") && a.find('=', 6) != std::string_view::npos && a.find('=', 6) > 6) {
            const std::string v = value("--xml=");
            const std::size_t eq = v.find('=');
            inputs.xml.push_back({v.substr(0, eq), v.substr(eq + 1)});
        } else if (a.starts_with("--hsfa=")) {
            inputs.hsfa = value("--hsfa=");
        } else if (a.starts_with("--rig=")) {
            inputs.rig = value("--rig=");
        } else if (a.starts_with("--rig-limit=")) {
            inputs.rig_limit = value("--rig-limit=");
        } else if (a.starts_with("--rig-ends=")) {
            inputs.rig_ends = value("--rig-ends=");
        } else {
            std::fprintf(stderr, "hsfanim_bench: unexpected argument '%s'\n%s", argv[i], kUsage);
            return 2;
        }
    }
    try {
        hsfanim::bench::register_lint_benchmarks(inputs);
        hsfanim::bench::register_open_benchmarks(inputs);
        hsfanim::bench::register_play_benchmarks(inputs);
        if (benchmark::RunSpecifiedBenchmarks() == 0) {
            const bool given = !inputs.xml.empty() || !inputs.hsfa.empty() || !inputs.rig.empty() ||
                               !inputs.rig_limit.empty() || !inputs.rig_ends.empty();
            if (given) {
                std::fprintf(stderr, "hsfanim_bench: no benchmark of the inputs given matches --benchmark_filter\n");
            } else {
                std::fprintf(stderr, "hsfanim_bench: no benchmark ran (give inputs)\n%s", kUsage);
            }
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hsfanim_bench: %s\n", e.what());
        return 3;
    }
    benchmark::Shutdown();
    return hsfanim::bench::failed() ? 1 : 0;
}
