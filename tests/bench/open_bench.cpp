// Opening a compiled program (issue 7, target 6): Program::open checks the
// integrity trailer (a CRC-32C of every byte), runs the FlatBuffers verifier
// and the schema's invariants; its peer is a memcpy of the same bytes, the
// least a loader that trusts nothing and copies could do.
#include <benchmark/benchmark.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "failure.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/integrity.h"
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

// The stages of open on their own, so that a profile's split can be checked
// against them: the trailer's CRC-32C, then the FlatBuffers verifier with the
// options Program::open gives it (open minus both is the invariant passes).
void checksum(benchmark::State& state, const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    for (auto _ : state) benchmark::DoNotOptimize(rt::crc32c(bytes.data(), bytes.size() - rt::trailer_size));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}

void verify(benchmark::State& state, const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::size_t size = bytes.size() - rt::trailer_size;
    flatbuffers::Verifier::Options limits;
    limits.max_depth = 16;
    limits.max_tables = static_cast<flatbuffers::uoffset_t>(size / 4 + 1);
    for (auto _ : state) {
        flatbuffers::Verifier verifier(bytes.data(), size, limits);
        if (!fb::VerifyDocumentBuffer(verifier)) {
            fail(state, "the FlatBuffers verifier refuses the file");
            break;
        }
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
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
    benchmark::RegisterBenchmark("open_stage_crc", checksum, inputs.hsfa)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark("open_stage_verifier", verify, inputs.hsfa)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark("open_peer_memcpy", copy_bytes, inputs.hsfa)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

}  // namespace hsfanim::bench
