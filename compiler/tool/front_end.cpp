#include "front_end.h"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <iostream>

#include "commands.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/check/streamed_keys.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/lower/lower.h"
#include "parallel.h"
#include "read_bytes.h"

namespace hsfanim::tool {

std::vector<OptionSpec> front_end_option_specs(const char* jobs_help) {
    return {
        {"jobs", 'j', true, "N", jobs_help},
        {"hoops", 0, false, "", "also warn where HOOPS would play the file differently"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
        {"schema", 0, true, "FILE", "validate against FILE instead of the embedded XSD"},
        {"quiet", 'q', false, "", "print nothing; only the exit status tells"},
    };
}

std::optional<int> start_front_end(const char* command, const Options& o, const ReportOptions& report,
                                   FrontEnd& out) {
    out.jobs = default_jobs();
    if (auto j = o.value("jobs")) {
        const auto n = parse_count(*j);
        if (!n || *n == 0 || *n > 256) return usage_error(command, "--jobs needs a number from 1 to 256");
        out.jobs = static_cast<unsigned>(*n);
    }
    if (auto m = o.value("max-file-size")) {
        const auto n = parse_count(*m);
        if (!n) return usage_error(command, "--max-file-size needs a number of bytes");
        out.load.max_file_size = *n;
    }
    out.check.hoops = o.has("hoops");
    out.quiet = o.has("quiet");

    std::vector<FileResult> failed;
    if (auto schema = o.value("schema")) {
        FileResult r(*schema, report.sink);
        model::LoadOptions raw;
        raw.validate_schema = false;  // the schema file itself is read, not validated
        auto doc = model::load_file(*schema, raw, r.sink, &r.io_error);
        if (r.io_error) {
            failed.push_back(std::move(r));
            print_report(std::cerr, failed, report);
            return exit_io;
        }
        out.load.schema_override = std::string(doc ? doc->source->text() : std::string_view());
    }
    FileResult init("hsfanim", report.sink);
    if (!model::initialize(out.load, init.sink)) {
        failed.push_back(std::move(init));
        print_report(std::cerr, failed, report);
        return exit_internal;
    }
    return std::nullopt;
}

// Page faults were the largest cost of linting a large file: the model is
// several times the file's size, written once into fresh memory, and each
// 4 KiB page of it faulted on first touch (perf: a quarter of the time in
// the kernel's fault path, and most of malloc's and the item parser's own
// time on the stores that touch a new page). The system leaves transparent
// huge pages to madvise, and glibc's malloc asks for them only under a
// tunable read at start-up (glibc.malloc.hugetlb), so the heap is prepared
// here: malloc is made to grow the heap once by a pad of the expected model
// size, the grown range is advised, and free() is told not to give it back
// (it is returned at exit; untouched, it is only address space). Blocks
// above the mmap threshold would be mapped apart from the heap, out of the
// advice: the threshold is raised to its maximum.
void prepare_heap(const std::vector<std::string>& files) {
    constexpr std::size_t kMin = std::size_t{32} << 20;
    constexpr int kMmapMax = 32 << 20;       // glibc's ceiling for M_MMAP_THRESHOLD
    constexpr int kDefaultTopPad = 128 << 10;  // mallopt(3)
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    constexpr std::size_t kModelPerByte = 12;  // a markup-dense model is about 11 times its file, keyframes 5
    constexpr std::size_t kMaxPad = std::size_t{1} << 30;
    if (files.size() != 1 || files[0] == "-") return;
    struct stat st {};
    if (::stat(files[0].c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size < kMin) return;
    // At most 1 GiB: free() trims a top chunk of INT32_MAX bytes or more (mallopt's
    // largest threshold), which would give the whole pad back at the first free.
    const std::size_t pad = std::min(size * kModelPerByte, kMaxPad);
    if (mallopt(M_MMAP_THRESHOLD, kMmapMax) == 0) return;
    // A block larger than the top chunk makes malloc grow the heap, by the block and the pad.
    // The pad is for this growth only: were it kept, every later growth would ask for as
    // much again, which a limit on address space (ulimit -v) could refuse.
    const auto before = reinterpret_cast<std::uintptr_t>(::sbrk(0));
    if (mallopt(M_TOP_PAD, static_cast<int>(pad)) == 0) return;
    void* probe = std::malloc(mallinfo2().keepcost + 4096);
    (void)mallopt(M_TOP_PAD, kDefaultTopPad);
    const auto after = reinterpret_cast<std::uintptr_t>(::sbrk(0));
    if (probe != nullptr && after > before) {
        (void)mallopt(M_TRIM_THRESHOLD, INT32_MAX);  // free() keeps the grown heap
        const std::uintptr_t begin = (before + kHuge - 1) & ~(kHuge - 1);
        const std::uintptr_t end = after & ~(kHuge - 1);
        if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    }
    std::free(probe);
}

std::optional<model::Document> lint_file(const std::string& path, const FrontEnd& front, FileResult& r) {
    try {
        model::LoadOptions load = front.load;
        check::CheckOptions options = front.check;
        // The model of a large file is mostly its keys: judged and freed one
        // interpolator at a time, lint holds little more than the file.
        check::StreamedKeys streamed;
        if (front.stream_keys && !front.check.hoops) {
            load.key_consumer = &streamed;
            options.streamed = &streamed;
        }
        auto doc = model::load_file(path, load, r.sink, &r.io_error);
        if (doc) (void)check::check(*doc, options, r.sink);
        return doc;
    } catch (const std::exception& e) {
        r.sink.report(diag::Code::INTERNAL_ERROR, {}, {e.what()});
        return std::nullopt;
    }
}

std::optional<std::vector<std::uint8_t>> compile_xml(const std::string& file,
                                                     std::vector<std::uint8_t>&& bytes, int& status) {
    ReportOptions report;
    std::vector<FileResult> results;
    results.emplace_back(file, report.sink);
    FileResult& r = results.back();
    std::optional<std::vector<std::uint8_t>> out;
    const model::LoadOptions load;
    if (model::initialize(load, r.sink)) {
        std::string text(bytes.begin(), bytes.end());
        std::vector<std::uint8_t>().swap(bytes);  // held once: the document's source has them now
        if (auto doc = model::load_owned(std::move(text), file == "-" ? "<stdin>" : file, load, r.sink)) {
            (void)check::check(*doc, check::CheckOptions{}, r.sink);
            if (!r.sink.has_errors()) {
                out = lower::lower(*doc, check::resolve(*doc), lower::LowerOptions{}, r.sink);
            }
        }
    }
    r.sink.finish();
    status = exit_status(results);
    if (!out) {
        print_report(std::cerr, results, report);
        if (status == exit_ok) status = exit_input;
    }
    return out;
}

std::optional<std::vector<std::uint8_t>> program_bytes(const char* command, const std::string& file,
                                                       std::size_t max, int& status) {
    std::string err;
    auto bytes = read_bytes(file, max, err);
    if (!bytes) {
        std::cerr << "hsfanim " << command << ": cannot read '" << diag::printable(file) << "': " << err << '\n';
        status = exit_io;
        return std::nullopt;
    }
    const bool binary = bytes->size() >= 8 && std::memcmp(bytes->data() + 4, "HSFA", 4) == 0;
    const auto text = std::find_if(bytes->begin(), bytes->end(), [](std::uint8_t c) { return std::isspace(c) == 0; });
    if (!binary && (file.ends_with(".xml") || (text != bytes->end() && *text == '<'))) {
        return compile_xml(file, std::move(*bytes), status);
    }
    return bytes;
}

Progress::Progress(std::size_t total, const char* verb, bool quiet)
    : total_(total), verb_(verb), on_(total > 20 && !quiet && isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() {
    if (on_) std::cerr << "\r\033[K" << std::flush;
}

void Progress::tick() {
    const std::size_t n = ++done_;
    if (on_ && (n % 16 == 0 || n == total_)) {
        std::cerr << "\r[" << n << "/" << total_ << "] " << verb_ << std::flush;
    }
}

}  // namespace hsfanim::tool
