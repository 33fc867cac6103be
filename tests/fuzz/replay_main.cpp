// The main of a fuzz target built without libFuzzer: runs the target once on
// every file named on the command line, descending into directories, so the
// seeds and past crashers replay as an ordinary test (GCC builds included).
//
//   fuzz_lint [--suffix=.xml] PATH... [--suffix=] PATH...
//
// --suffix limits the files taken from the directories that follow it (files
// named directly always run). Exit 0 when every input ran; a broken invariant
// or a sanitizer report aborts on that input, after its name was printed.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace {

namespace fs = std::filesystem;

bool read_file(const fs::path& path, std::vector<char>& out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

}  // namespace

int main(int argc, char** argv) {
    if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);
    std::vector<fs::path> inputs;
    std::string suffix;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg.starts_with("--suffix=")) {
            suffix = arg.substr(9);
            continue;
        }
        std::error_code ec;
        if (fs::is_directory(arg, ec)) {
            std::vector<fs::path> found;
            for (const auto& e : fs::recursive_directory_iterator(arg, ec)) {
                if (!e.is_regular_file()) continue;
                if (!suffix.empty() && !e.path().string().ends_with(suffix)) continue;
                found.push_back(e.path());
            }
            if (ec) {
                std::fprintf(stderr, "cannot list %s: %s\n", argv[i], ec.message().c_str());
                return 2;
            }
            std::sort(found.begin(), found.end());  // a stable order makes failures reproducible
            inputs.insert(inputs.end(), found.begin(), found.end());
        } else {
            inputs.emplace_back(arg);
        }
    }
    std::vector<char> bytes;
    for (const fs::path& p : inputs) {
        if (!read_file(p, bytes)) {
            std::fprintf(stderr, "cannot read %s\n", p.c_str());
            return 2;
        }
        // Named before the run, so a crash on it says which input it was.
        std::fprintf(stderr, "running %s (%zu bytes)\n", p.c_str(), bytes.size());
        // A copy of exactly the input's size, so ASan sees any read past its end.
        // An empty input still gets a valid pointer, as libFuzzer gives it.
        std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
        static const std::uint8_t empty = 0;
        (void)LLVMFuzzerTestOneInput(exact.empty() ? &empty : exact.data(), exact.size());
    }
    std::fprintf(stderr, "%zu inputs ran\n", inputs.size());
    return 0;
}
