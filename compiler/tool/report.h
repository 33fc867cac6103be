// What every diagnosing subcommand shares: the diagnostic options
// (--format, --max-issues, --ignore, --severity, -Werror, --color), the
// per-file results, how they are printed, and the exit status they give.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hsfanim/diag/render.h"
#include "hsfanim/diag/sink.h"
#include "options.h"

namespace hsfanim::tool {

enum class Format { text, json, sarif };

struct ReportOptions {
    Format format = Format::text;
    diag::SinkOptions sink;
    diag::TextStyle style;
};

/// The findings of one input.
struct FileResult {
    std::string name;
    diag::DiagnosticSink sink;
    bool io_error = false;  // the input could not be read (exit 3)

    explicit FileResult(std::string n, const diag::SinkOptions& o) : name(std::move(n)), sink(o) {}
};

/// Option specs of the diagnostic options, to append to a subcommand's own.
[[nodiscard]] std::vector<OptionSpec> diagnostic_option_specs();

/// Reads the diagnostic options; returns a usage error message on bad values.
[[nodiscard]] std::optional<std::string> read_diagnostic_options(const Options& options, ReportOptions& out);

/// Prints every file's findings in the chosen format, then (text) a summary.
void print_report(std::ostream& out, const std::vector<FileResult>& files, const ReportOptions& options);

/// 3 when any input could not be read, 4 after an internal error, 1 when any
/// file has errors, else 0.
[[nodiscard]] int exit_status(const std::vector<FileResult>& files);

/// Prints "hsfanim SUBCOMMAND: MESSAGE" and a pointer to --help; returns 2.
int usage_error(const char* subcommand, const std::string& message);

}  // namespace hsfanim::tool
