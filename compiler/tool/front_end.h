// The front end every command that reads animation XML shares with lint:
// its options (--jobs, --hoops, --max-file-size, --schema, --quiet), the
// one-time schema set-up, checking one file, and the progress line. A file
// compiles or plays exactly when lint finds no error in it, because all of
// them go through here.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/model/document.h"
#include "hsfanim/model/load.h"
#include "options.h"
#include "report.h"

namespace hsfanim::tool {

struct FrontEnd {
    unsigned jobs = 1;
    model::LoadOptions load;
    check::CheckOptions check;
    bool quiet = false;
    // lint_file judges keys as they are read and frees them (check::StreamedKeys),
    // unless check.hoops: a command that only reports sets it (lint). The
    // document lint_file returns then lacks those keys.
    bool stream_keys = false;
};

/// The front-end options; `jobs_help` is --jobs's help text (a literal).
[[nodiscard]] std::vector<OptionSpec> front_end_option_specs(const char* jobs_help);

/// Reads the front-end options, reads --schema, and compiles the schema once
/// on this thread (before any worker starts: libxml2 2.9.14 initialises its
/// schema types racily). Returns an exit status when the command must stop:
/// 2 on a usage error, 3 when --schema cannot be read, 4 when the schema does
/// not compile (diagnostics are printed to stderr).
[[nodiscard]] std::optional<int> start_front_end(const char* command, const Options& options,
                                                 const ReportOptions& report, FrontEnd& out);

/// Prepares the process's heap for building the model of `files` on this
/// thread: when there is one input, a regular file of at least 32 MiB, the
/// heap is grown once for it and advised into transparent huge pages, so
/// that building the model takes a page fault per 2 MiB rather than per
/// 4 KiB. Call on the main thread before anything large is allocated, and
/// before lint_file. Advice only: it changes no result, and does nothing
/// where the system does not follow it.
void prepare_heap(const std::vector<std::string>& files);

/// Loads and checks one file, reporting into `result`; returns the document
/// when it could be read and was well-formed (it may still have errors).
/// Never throws: an exception becomes INTERNAL_ERROR.
[[nodiscard]] std::optional<model::Document> lint_file(const std::string& path, const FrontEnd& front,
                                                       FileResult& result);

/// For commands that also take an .xml where they expect a .hsfa (dump,
/// play): lint's pipeline with default options on `bytes`, then lowering.
/// Returns the compiled bytes; otherwise prints the diagnostics to stderr and
/// sets `status` to the exit status (1 when nothing else applies).
[[nodiscard]] std::optional<std::vector<std::uint8_t>> compile_xml(const std::string& file,
                                                                   std::vector<std::uint8_t>&& bytes, int& status);

/// The program that `command` (dump, play, plot) is given as `file`: a .hsfa
/// as it is (Program::open judges it), animation XML (named .xml, or whose
/// first non-space byte is '<' and that has no .hsfa identifier) compiled in
/// memory by compile_xml. Otherwise prints why to stderr and sets `status`
/// (exit_io when the file cannot be read, at most `max` bytes).
[[nodiscard]] std::optional<std::vector<std::uint8_t>> program_bytes(const char* command, const std::string& file,
                                                                     std::size_t max, int& status);

/// "[n/total] VERBing" on stderr, when stderr is a terminal and there are more
/// than 20 files; thread-safe.
class Progress {
public:
    Progress(std::size_t total, const char* verb, bool quiet);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void tick();

private:
    std::size_t total_;
    const char* verb_;
    bool on_;
    std::atomic<std::size_t> done_{0};
};

}  // namespace hsfanim::tool
