// Fuzz target: bytes -> rt::Program::open -> play (fuzz_play.h). What a host
// does with an .hsfa file it did not build.
//
// The integrity trailer would stop nearly every mutant at the checksum, so
// the target reseals its input first, the way libpng's fuzzer ignores CRCs:
// an input that ends in a valid trailer is taken as it is (the corpus
// binaries are seeds), anything else is taken as the FlatBuffer and gets a
// trailer. Both the checksum and the code behind it are thus reached.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_play.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/program.h"

namespace rt = hsfanim::rt;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> file(data, data + size);
    if (rt::check_trailer(data, size) != rt::TrailerCheck::ok) {
        file.resize(size + rt::trailer_size);
        rt::write_trailer(file.data(), size, file.data() + size);
    }
    rt::Error error;
    const auto program = rt::Program::open(file.data(), file.size(), &error);
    if (!program) {
        HSFANIM_FUZZ_CHECK(error.code != rt::ErrorCode::ok);
        HSFANIM_FUZZ_CHECK(std::memchr(error.message, '\0', sizeof error.message) != nullptr);
        return 0;
    }
    // Opening the same bytes at an odd address must give the same verdict
    // (the misaligned path copies them): checked on accepted inputs only,
    // which are rare enough not to halve the speed.
    std::vector<std::uint8_t> shifted(file.size() + 1);
    std::memcpy(shifted.data() + 1, file.data(), file.size());
    HSFANIM_FUZZ_CHECK(rt::Program::open(shifted.data() + 1, file.size(), nullptr).has_value());
    hsfanim::fuzz::play_and_check(*program);
    return 0;
}
