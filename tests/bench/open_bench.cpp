// Opening a compiled program (issue 7, target 6): Program::open checks the
// integrity trailer (a CRC-32C of every byte), runs the FlatBuffers verifier
// and the schema's invariants; its peer is a memcpy of the same bytes, the
// least a loader that trusts nothing and copies could do.
#include <benchmark/benchmark.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "failure.h"
#include "hsfanim/rt/program.h"
#include "inputs.h"

namespace hsfanim::bench {
namespace {

void open_program(benchmark::State& state, const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    rt::Error error;
    for (auto _ : state) {
        auto program = rt::Program::open(bytes.data(), bytes.size(), &error);
        if (!program) {
            fail(state, error.message);
            break;
        }
        benchmark::DoNotOptimize(program->animation_count());
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["file_bytes"] = static_cast<double>(bytes.size());
}

void copy_bytes(benchmark::State& state, const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    std::vector<std::uint8_t> copy(bytes.size(), 1);  // touched: no page faults while timed
    for (auto _ : state) {
        std::memcpy(copy.data(), bytes.data(), bytes.size());
        benchmark::DoNotOptimize(copy.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["file_bytes"] = static_cast<double>(bytes.size());
}

}  // namespace

void register_open_benchmarks(const Inputs& inputs) {
    if (inputs.hsfa.empty()) return;
    benchmark::RegisterBenchmark("open", open_program, inputs.hsfa)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark("open_peer_memcpy", copy_bytes, inputs.hsfa)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace hsfanim::bench
