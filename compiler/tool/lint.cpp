// hsfanim lint: read, validate and check animation files; report findings.
#include <unistd.h>

#include <iostream>

#include "commands.h"
#include "hsfanim/check/check.h"
#include "hsfanim/model/load.h"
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
    std::vector<OptionSpec> s = {
        {"help", 'h', false, "", "show this help and exit"},
        {"jobs", 'j', true, "N", "check N files at once (default: the number of cores)"},
        {"hoops", 0, false, "", "also warn where HOOPS would play the file differently"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
        {"schema", 0, true, "FILE", "validate against FILE instead of the embedded XSD"},
        {"quiet", 'q', false, "", "print nothing; only the exit status tells"},
    };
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

    unsigned jobs = default_jobs();
    if (auto j = o.value("jobs")) {
        const auto n = parse_count(*j);
        if (!n || *n == 0 || *n > 256) return usage_error("lint", "--jobs needs a number from 1 to 256");
        jobs = static_cast<unsigned>(*n);
    }
    model::LoadOptions load;
    if (auto m = o.value("max-file-size")) {
        const auto n = parse_count(*m);
        if (!n) return usage_error("lint", "--max-file-size needs a number of bytes");
        load.max_file_size = *n;
    }
    std::vector<FileResult> results;
    if (auto schema = o.value("schema")) {
        FileResult r(*schema, report.sink);
        model::LoadOptions raw;
        raw.validate_schema = false;  // the schema file itself is read, not validated
        auto doc = model::load_file(*schema, raw, r.sink, &r.io_error);
        if (r.io_error) {
            results.push_back(std::move(r));
            print_report(std::cerr, results, report);
            return exit_io;
        }
        load.schema_override = std::string(doc ? doc->source->text() : std::string_view());
    }
    check::CheckOptions check_options;
    check_options.hoops = o.has("hoops");

    // Compile the schema once, on this thread, before any worker starts.
    {
        FileResult init("hsfanim", report.sink);
        if (!model::initialize(load, init.sink)) {
            results.push_back(std::move(init));
            print_report(std::cerr, results, report);
            return exit_internal;
        }
    }

    const std::vector<std::string> files = expand_inputs(o.positional(), ".xml");
    results.reserve(files.size());
    for (const std::string& f : files) results.emplace_back(f, report.sink);

    const bool progress = files.size() > 20 && isatty(STDERR_FILENO) != 0 && !o.has("quiet");
    std::atomic<std::size_t> done{0};
    for_each_parallel(files.size(), jobs, [&](std::size_t i) {
        FileResult& r = results[i];
        try {
            if (auto doc = model::load_file(files[i], load, r.sink, &r.io_error)) {
                (void)check::check(*doc, check_options, r.sink);
            }
        } catch (const std::exception& e) {
            r.sink.report(diag::Code::INTERNAL_ERROR, {}, {e.what()});
        }
        r.sink.finish();
        const std::size_t n = ++done;
        if (progress && (n % 16 == 0 || n == files.size())) {
            std::cerr << "\r[" << n << "/" << files.size() << "] linting" << std::flush;
        }
    });
    if (progress) std::cerr << "\r\033[K" << std::flush;

    if (!o.has("quiet")) print_report(std::cout, results, report);
    return exit_status(results);
}

}  // namespace hsfanim::tool
