// hsfanim lint: read, validate and check animation files; report findings.
#include <iostream>

#include "commands.h"
#include "front_end.h"
#include "inputs.h"
#include "parallel.h"
#include "report.h"

namespace hsfanim::tool {
namespace {

constexpr const char* kUsage =
    "Usage: hsfanim lint [OPTIONS] FILE|DIR|- ...\n"
    "\n"
    "Checks animation XML files: well-formedness, the XSD, and the semantic rules\n"
    "of the format. Directories are searched recursively for *.xml; '-' reads\n"
    "standard input. Each diagnostic has a stable code; 'hsfanim explain CODE'\n"
    "tells what it means and how to fix it.\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 no errors, 1 errors in the input, 2 usage error,\n"
    "3 an input could not be read, 4 internal error.\n";

std::vector<OptionSpec> specs() {
    std::vector<OptionSpec> s = {{"help", 'h', false, "", "show this help and exit"}};
    for (OptionSpec& f : front_end_option_specs("check N files at once (default: the number of cores)")) {
        s.push_back(f);
    }
    for (OptionSpec& d : diagnostic_option_specs()) s.push_back(d);
    return s;
}

}  // namespace

int run_lint(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("lint", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    ReportOptions report;
    if (auto err = read_diagnostic_options(o, report)) return usage_error("lint", *err);
    if (o.positional().empty()) return usage_error("lint", "no input files");
    FrontEnd front;
    if (auto status = start_front_end("lint", o, report, front)) return *status;
    front.stream_keys = true;  // lint keeps no model: keys are judged as they are read

    const std::vector<std::string> files = expand_inputs(o.positional(), ".xml");
    prepare_heap(files);
    std::vector<FileResult> results;
    results.reserve(files.size());
    for (const std::string& f : files) results.emplace_back(f, report.sink);
    {
        Progress progress(files.size(), "linting", front.quiet);
        for_each_parallel(files.size(), front.jobs, [&](std::size_t i) {
            (void)lint_file(files[i], front, results[i]);
            results[i].sink.finish();
            progress.tick();
        });
    }
    if (!front.quiet) print_report(std::cout, results, report);
    return exit_status(results);
}

}  // namespace hsfanim::tool
