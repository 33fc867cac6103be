// hsfanim compile: lint, then lower each animation file to a .hsfa binary.
//
// The front end is lint's, option for option (the diagnostic options, --hoops,
// --max-file-size, --schema), and its findings are printed by the same
// report.h, so a file compiles exactly when lint finds no error in it, and
// says so in the same words. Each input is compiled on its own: one with
// errors gets no output (an old output stays as it was), the others are
// written. Outputs are written atomically (atomic_file.h).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <system_error>

#include "atomic_file.h"
#include "commands.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/lower/lower.h"
#include "front_end.h"
#include "inputs.h"
#include "parallel.h"
#include "report.h"

namespace hsfanim::tool {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "Usage: hsfanim compile [OPTIONS] FILE -o OUT.hsfa\n"
    "       hsfanim compile [OPTIONS] -o OUTDIR/ FILE|DIR ...\n"
    "       hsfanim compile --check [OPTIONS] FILE|DIR|- ...\n"
    "\n"
    "Compiles animation XML into the binary .hsfa format (schema/hsfanim.fbs).\n"
    "Each input is first checked exactly as 'hsfanim lint' checks it, and its\n"
    "findings are printed the same way; an input with errors is not compiled and\n"
    "its output is not touched. With several inputs, or when -o names a directory\n"
    "(an existing one, or a path ending in '/'), each FILE.xml becomes\n"
    "OUTDIR/FILE.hsfa; directories are searched recursively for *.xml. Outputs are\n"
    "written to a temporary file and renamed into place, so a failed or interrupted\n"
    "compile never leaves a partial file. The same input always gives the same\n"
    "bytes.\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 all compiled, 1 errors in an input, 2 usage error,\n"
    "3 an input could not be read or an output written, 4 internal error.\n";

std::vector<OptionSpec> specs() {
    std::vector<OptionSpec> s = {
        {"help", 'h', false, "", "show this help and exit"},
        {"output", 'o', true, "PATH", "write to PATH (one input) or into the directory PATH/"},
        {"check", 0, false, "", "run the whole pipeline, lowering included, but write nothing"},
    };
    for (OptionSpec& f : front_end_option_specs("compile N files at once (default: the number of cores)")) {
        s.push_back(f);
    }
    for (OptionSpec& d : diagnostic_option_specs()) s.push_back(d);
    return s;
}

// The same file, whether or not it exists yet.
bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::equivalent(a, b, ec) && !ec) return true;
    const fs::path ca = fs::weakly_canonical(a, ec);
    if (ec) return false;
    const fs::path cb = fs::weakly_canonical(b, ec);
    return !ec && ca == cb;
}

// Works out the output of every input; returns a usage error message when
// they cannot be named.
std::optional<std::string> plan_outputs(const std::vector<std::string>& files, const std::string& out,
                                        bool several, std::vector<std::string>& outputs) {
    std::error_code ec;
    const bool dir = out.ends_with('/') || fs::is_directory(out, ec);
    if (!dir && several) {
        return "-o '" + out + "' must be a directory (an existing one, or ending in '/') for several inputs";
    }
    outputs.clear();
    if (!dir) {
        outputs.push_back(out);
    } else {
        std::map<std::string, std::string> by_name;  // output name -> the input it comes from
        for (const std::string& f : files) {
            if (f == "-") return "standard input has no name: compile it with -o FILE";
            const std::string name = fs::path(f).stem().string() + ".hsfa";
            const auto [it, fresh] = by_name.emplace(name, f);
            if (!fresh) {
                return "inputs '" + it->second + "' and '" + f + "' would both be compiled to '" +
                       (fs::path(out) / name).string() + "'";
            }
            outputs.push_back((fs::path(out) / name).string());
        }
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (files[i] != "-" && same_file(files[i], outputs[i])) {
            return "output '" + outputs[i] + "' is the input itself; refusing to overwrite it";
        }
    }
    return std::nullopt;
}

}  // namespace

int run_compile(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("compile", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    ReportOptions report;
    if (auto err = read_diagnostic_options(o, report)) return usage_error("compile", *err);
    if (o.positional().empty()) return usage_error("compile", "no input files");
    const bool check_only = o.has("check");
    const std::optional<std::string> out = o.value("output");
    if (!check_only && !out) {
        return usage_error("compile",
                           "no output: give -o FILE.hsfa (or -o DIR/), or --check to write nothing");
    }

    FrontEnd front;
    if (auto status = start_front_end("compile", o, report, front)) return *status;

    const std::vector<std::string> files = expand_inputs(o.positional(), ".xml");
    if (files.empty()) return usage_error("compile", "no .xml files in the given directories");
    std::vector<std::string> outputs;
    if (out) {
        bool several = files.size() > 1;
        for (const std::string& p : o.positional()) {
            std::error_code ec;
            several = several || fs::is_directory(p, ec);
        }
        if (auto err = plan_outputs(files, *out, several, outputs)) return usage_error("compile", *err);
        if (out->ends_with('/') && !check_only) {
            std::error_code ec;
            fs::create_directories(*out, ec);  // a failure shows as IO_CANNOT_WRITE for each output
        }
    }

    const mode_t mode = default_file_mode();  // umask(2) is process-wide: before the workers

    std::vector<FileResult> results;
    results.reserve(files.size());
    for (const std::string& f : files) results.emplace_back(f, report.sink);
    // Inputs that lowering refused although the sink may show no error for
    // them (the user ignored or downgraded it): they still fail.
    std::vector<char> refused(files.size(), 0);

    {
        Progress progress(files.size(), "compiling", front.quiet);
        for_each_parallel(files.size(), front.jobs, [&](std::size_t i) {
            FileResult& r = results[i];
            try {
                const auto doc = lint_file(files[i], front, r);
                if (doc && !r.sink.has_errors()) {
                    const check::Resolved resolved = check::resolve(*doc);
                    auto bytes = lower::lower(*doc, resolved, lower::LowerOptions{}, r.sink);
                    if (!bytes) {
                        refused[i] = 1;
                    } else if (!check_only) {
                        if (auto err = write_file_atomically(outputs[i], *bytes, mode)) {
                            r.sink.report(diag::Code::IO_CANNOT_WRITE, diag::Location::file(doc->source),
                                          {outputs[i], *err});
                            r.io_error = true;
                        }
                    }
                }
            } catch (const std::exception& e) {
                r.sink.report(diag::Code::INTERNAL_ERROR, {}, {e.what()});
            }
            r.sink.finish();
            progress.tick();
        });
    }

    if (!front.quiet) print_report(std::cout, results, report);
    int status = exit_status(results);
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (refused[i] == 0) continue;
        if (!results[i].sink.has_errors() && !front.quiet) {
            std::cerr << "hsfanim compile: '" << files[i]
                      << "' not compiled: it breaks a rule of the binary format whose error was ignored or "
                         "downgraded\n";
        }
        if (status == exit_ok) status = exit_input;
    }
    return status;
}

}  // namespace hsfanim::tool
