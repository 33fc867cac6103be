// Fuzz target: bytes -> load -> check -> lower (what `hsfanim compile` does,
// minus the file system), and whatever compiles must open in the runtime
// and play (fuzz_play.h): the compiler never writes a file its own runtime
// refuses, and never one that plays non-finite values.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_play.h"
#include "fuzz_support.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"

namespace model = hsfanim::model;
namespace diag = hsfanim::diag;
namespace rt = hsfanim::rt;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    model::LoadOptions options;
    options.max_depth = 24;  // as fuzz_lint: the limit paths within a few KB
    options.max_file_size = std::size_t{1} << 20;
    diag::DiagnosticSink sink;
    const auto doc = model::load(bytes, "fuzz.xml", options, sink);
    if (!doc) return 0;
    (void)hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink);
    if (sink.has_errors()) return 0;
    const auto binary = hsfanim::lower::lower(*doc, hsfanim::check::resolve(*doc), hsfanim::lower::LowerOptions{}, sink);
    // A document the checker passes always lowers (the checker owns every rule).
    HSFANIM_FUZZ_CHECK(binary.has_value());
    rt::Error error;
    const auto program = rt::Program::open(binary->data(), binary->size(), &error);
    if (!program) {
        std::fprintf(stderr, "compiled output refused by the runtime: %s\n", error.message);
        HSFANIM_FUZZ_CHECK(program.has_value());
    }
    hsfanim::fuzz::play_and_check(*program);
    return 0;
}
