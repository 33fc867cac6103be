// Random corruption behind the checksum (reliability.md §7 B.3): for every
// .hsfa file given, MUTANTS random overwrites of 1 to 8 consecutive bytes of
// the FlatBuffer (a fixed seed per file, so a failure reproduces), each
// resealed with a fresh integrity trailer, as a writer with a bug or an
// attacker would produce them. Each mutant must be refused with an error
// code and message, or open and play finite values through every host entry
// point (fuzz_play.h) and at 16 more ticks by seek. A broken invariant or a
// sanitizer report aborts, naming the file and the mutant. First, each file
// unmutated must open and play at offsets +1, +2 and +3 of a larger buffer.
//
//   corruption_sweep MUTANTS FILE.hsfa...
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_play.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/program.h"

namespace {

namespace rt = hsfanim::rt;

// splitmix64: a small, fixed generator, so every platform sweeps the same mutants.
struct Random {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

// Which mutant runs, for the fatal-signal handler: a crash names it.
const char* g_file = "";
long g_mutant = -1;

void on_fatal_signal(int sig) {
    char line[512];
    const int n = std::snprintf(line, sizeof line, "corruption_sweep: died on %s, mutant %ld\n", g_file, g_mutant);
    if (n > 0) (void)!::write(STDERR_FILENO, line, static_cast<std::size_t>(n));
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// Opens one mutant (the payload plus a fresh trailer); true when it opened and played.
bool run(const std::vector<std::uint8_t>& payload) {
    std::vector<std::uint8_t> file(payload);
    file.resize(payload.size() + rt::trailer_size);
    rt::write_trailer(payload.data(), payload.size(), file.data() + payload.size());
    rt::Error error;
    const auto program = rt::Program::open(file.data(), file.size(), &error);
    if (!program) {
        HSFANIM_FUZZ_CHECK(error.code != rt::ErrorCode::ok);
        HSFANIM_FUZZ_CHECK(std::memchr(error.message, '\0', sizeof error.message) != nullptr);
        return false;
    }
    hsfanim::fuzz::play_and_check(*program);
    auto player = rt::Player::create(*program);
    HSFANIM_FUZZ_CHECK(player.has_value());
    for (int i = 0; i < 16; ++i) {
        player->seek(i * 7.5);
        hsfanim::fuzz::check_state(*program, *player);
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: corruption_sweep MUTANTS FILE.hsfa...\n");
        return 2;
    }
    const long mutants = std::atol(argv[1]);
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGABRT, SIGFPE}) std::signal(sig, on_fatal_signal);
    for (int f = 2; f < argc; ++f) {
        std::ifstream in(argv[f], std::ios::binary);
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (!in || rt::check_trailer(bytes.data(), bytes.size()) != rt::TrailerCheck::ok) {
            std::fprintf(stderr, "%s: not a sealed .hsfa file\n", argv[f]);
            return 2;
        }
        const std::vector<std::uint8_t> original(bytes.begin(), bytes.end() - rt::trailer_size);
        HSFANIM_FUZZ_CHECK(run(original));
        // The same bytes at offsets +1, +2 and +3 of a larger buffer open and
        // play alike (reliability.md §7 B.5; UBSan watches the reads).
        for (std::size_t shift = 1; shift <= 3; ++shift) {
            std::vector<std::uint8_t> larger(bytes.size() + shift);
            std::memcpy(larger.data() + shift, bytes.data(), bytes.size());
            const auto program = rt::Program::open(larger.data() + shift, bytes.size(), nullptr);
            HSFANIM_FUZZ_CHECK(program.has_value());
            hsfanim::fuzz::play_and_check(*program);
        }
        Random random{static_cast<std::uint64_t>(f)};
        long opened = 0;
        std::vector<std::uint8_t> mutant;
        for (long m = 0; m < mutants; ++m) {
            mutant = original;
            const std::size_t length = 1 + random.below(8);
            const std::size_t at = random.below(mutant.size());
            for (std::size_t i = at; i < at + length && i < mutant.size(); ++i)
                mutant[i] = static_cast<std::uint8_t>(random.next());
            g_file = argv[f];
            g_mutant = m;
            if (run(mutant)) ++opened;
        }
        std::printf("%-60s %ld mutants: %ld opened and played, %ld refused\n", argv[f], mutants, opened,
                    mutants - opened);
        std::fflush(stdout);
    }
    return 0;
}
