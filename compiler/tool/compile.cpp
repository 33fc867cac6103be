// hsfanim compile: lint, then lower each animation file to a .hsfa binary.
//
// The front end is lint's, option for option (the diagnostic options, --hoops,
// --max-file-size, --schema), and its findings are printed by the same
// report.h, so a file compiles exactly when lint finds no error in it, and
// says so in the same words. Each input is compiled on its own: one with
// errors gets no output (an old output stays as it was), the others are
// written. Outputs are written atomically (atomic_file.h).
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string_view>
#include <system_error>

#include "atomic_file.h"
#include "commands.h"
#include "front_end.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/lower/lower.h"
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
    "Keys are stored as exact floats unless --quantize is given: then position,\n"
    "trail, scale, colour and axis-rotation tracks are stored as integers of at\n"
    "most BITS bits (1-16, default 16) per component over each track's own range,\n"
    "and quaternions in smallest-three form (at most 15 bits per component, a\n"
    "48-bit key). Each track gets the fewest bits that are as accurate as BITS\n"
    "bits, or with --max-error=E the fewest that keep every key within E (the\n"
    "largest difference of any component, in the track's units; for quaternions\n"
    "the angle in degrees between the decoded and the exact rotation); a track\n"
    "that cannot meet E, or whose quantized keys would not be smaller, stays exact,\n"
    "and so do position tracks that orient their target along the path and\n"
    "quaternion tracks with [es N] spins, whose playback amplifies key errors.\n"
    "--stats prints, per output, its bytes by section and each track's bits and\n"
    "largest error, measured by decoding every key as the player does.\n"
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
        {"quantize", 0, false, "",
         "(or --quantize=BITS) store keys lossily in at most BITS bits (1-16, default 16)"},
        {"max-error", 0, true, "E",
         "with --quantize: keep every key within E (units; degrees for quaternions)"},
        {"stats", 0, false, "",
         "print each output's bytes by section and each track's bits and largest error"},
    };
    for (OptionSpec& f : front_end_option_specs("compile N files at once (default: the number of cores)")) {
        s.push_back(f);
    }
    for (OptionSpec& d : diagnostic_option_specs()) s.push_back(d);
    return s;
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

constexpr unsigned kMinBits = 1;
constexpr unsigned kMaxBits = 16;

// --quantize takes an optional value, which the option parser does not know:
// "--quantize=BITS" is taken out of argv here (before any "--") and left as
// a plain "--quantize". Returns the value given, if any.
std::optional<std::string> take_quantize_value(std::vector<char*>& args) {
    static constexpr std::string_view prefix = "--quantize=";
    static char plain[] = "--quantize";
    std::optional<std::string> value;
    for (char*& a : args) {
        const std::string_view arg = a;
        if (arg == "--") break;
        if (arg.starts_with(prefix)) {
            value = std::string(arg.substr(prefix.size()));
            a = plain;
        }
    }
    return value;
}

std::optional<double> parse_error_bound(std::string_view text) {
    double v = 0;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || p != text.data() + text.size() || text.empty() || !std::isfinite(v) || v < 0) {
        return std::nullopt;
    }
    return v;
}

// ---- --stats -----------------------------------------------------------------------------------

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string padded(std::string s, std::size_t width, bool right) {
    if (s.size() >= width) return s;
    const std::string pad(width - s.size(), ' ');
    return right ? pad + s : s + pad;
}

const char* unit(std::string_view kind) {
    return kind == "QuatRot" || kind == "AxisRot" ? " deg" : "";
}

const char* outcome_text(lower::TrackReport::Outcome o) {
    switch (o) {
        case lower::TrackReport::Outcome::quantized:
            return "";
        case lower::TrackReport::Outcome::over_error:
            return "exact (max error not met)";
        case lower::TrackReport::Outcome::not_smaller:
            return "exact (not smaller)";
        case lower::TrackReport::Outcome::unrepresentable:
            return "exact (range too large)";
        case lower::TrackReport::Outcome::follows_path:
            return "exact (follows its path)";
        case lower::TrackReport::Outcome::spins:
            return "exact (spins, [es N])";
    }
    return "";
}

// The --stats table of one output: sections, then tracks, worst first.
std::string stats_text(const std::string& input, const std::string& output, const lower::LowerReport& r,
                       const lower::QuantizeOptions& q) {
    std::string out = input + (output.empty() ? " (not written)" : " -> " + output) + ": " +
                      std::to_string(r.sections.total()) + " bytes, format " +
                      std::to_string(lower::format_major) + "." + std::to_string(r.format_minor) + "\n";
    const lower::SectionSizes& z = r.sections;
    const std::pair<const char*, std::size_t> rows[] = {
        {"header", z.header},
        {"strings", z.strings},
        {"targets", z.targets},
        {"timelines", z.timelines},
        {"keys, floats", z.keys_exact},
        {"keys, decimal", z.keys_decimal},
        {"keys, quantized", z.keys_quantized},
        {"interpolators, other", z.interpolators},
        {"animations", z.animations},
        {"sensors", z.sensors},
        {"trailer", z.trailer},
        {"total", z.total()},
    };
    out += "  section                  bytes      %\n";
    for (const auto& [name, bytes] : rows) {
        char pct[16];
        std::snprintf(pct, sizeof pct, "%.1f",
                      z.total() == 0 ? 0.0 : 100.0 * double(bytes) / double(z.total()));
        out += "  " + padded(name, 22, false) + padded(std::to_string(bytes), 8, true) +
               padded(pct, 7, true) + "\n";
    }
    if (!q.enabled) return out;
    std::size_t quantized = 0, exact_bytes = 0, bytes = 0;
    for (const lower::TrackReport& t : r.tracks) {
        quantized += t.outcome == lower::TrackReport::Outcome::quantized ? 1 : 0;
        exact_bytes += t.exact_bytes;
        bytes += t.bytes;
    }
    out += "  tracks: " + std::to_string(quantized) + " of " + std::to_string(r.tracks.size()) +
           " quantized (bits <= " + std::to_string(q.bits) +
           (q.max_error ? ", max error " + number(*q.max_error) : std::string()) + "); their key data " +
           std::to_string(exact_bytes) + " -> " + std::to_string(bytes) + " bytes\n";
    if (r.tracks.empty()) return out;
    // Worst first: quantized tracks by largest error, then the exact ones.
    std::vector<const lower::TrackReport*> order;
    for (const lower::TrackReport& t : r.tracks) order.push_back(&t);
    std::stable_sort(order.begin(), order.end(),
                     [](const lower::TrackReport* a, const lower::TrackReport* b) {
                         const bool qa = a->outcome == lower::TrackReport::Outcome::quantized;
                         const bool qb = b->outcome == lower::TrackReport::Outcome::quantized;
                         if (qa != qb) return qa;
                         return qa && a->max_error > b->max_error;
                     });
    out += "  interpolator  kind      keys  bits  max error       key bytes  animation\n";
    for (const lower::TrackReport* t : order) {
        const bool q_ = t->outcome == lower::TrackReport::Outcome::quantized;
        out += "  " + padded(std::to_string(t->interpolator), 12, true) + "  " + padded(t->kind, 8, false) +
               padded(std::to_string(t->keys), 6, true) +
               padded(q_ ? std::to_string(t->bits) : "-", 6, true) + "  ";
        out += q_ ? padded(number(t->max_error) + unit(t->kind), 14, false) +
                        padded(std::to_string(t->bytes), 11, true)
                  : padded(outcome_text(t->outcome), 25, false);
        out += "  " + (t->animation.empty() ? std::string("(unnamed)") : t->animation) + "\n";
    }
    return out;
}

}  // namespace

int run_compile(int argc, char** argv) {
    std::vector<char*> args(argv, argv + argc);
    const std::optional<std::string> quantize_value = take_quantize_value(args);
    Options o(specs(), argc, args.data(), 2);
    if (!o.error().empty()) return usage_error("compile", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    ReportOptions report;
    if (auto err = read_diagnostic_options(o, report)) return usage_error("compile", *err);
    if (o.positional().empty()) return usage_error("compile", "no input files");
    lower::LowerOptions lowering;
    if (o.has("quantize")) {
        lowering.quantize.enabled = true;
        if (quantize_value) {
            const auto bits = parse_count(*quantize_value);
            if (!bits || *bits < kMinBits || *bits > kMaxBits) {
                return usage_error("compile", "--quantize=BITS needs a number of bits from 1 to 16, not '" +
                                                  *quantize_value + "'");
            }
            lowering.quantize.bits = static_cast<unsigned>(*bits);
        }
    }
    if (auto e = o.value("max-error")) {
        if (!lowering.quantize.enabled) return usage_error("compile", "--max-error needs --quantize");
        const auto bound = parse_error_bound(*e);
        if (!bound) return usage_error("compile", "--max-error needs a finite number >= 0, not '" + *e + "'");
        lowering.quantize.max_error = *bound;
    }
    const bool stats = o.has("stats");
    if (stats && report.format != Format::text) {
        return usage_error(
            "compile", "--stats prints a table to standard output: it cannot go with --format=json or sarif");
    }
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
    prepare_heap(files);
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
    std::vector<std::string> stats_tables(files.size());

    {
        Progress progress(files.size(), "compiling", front.quiet);
        for_each_parallel(files.size(), front.jobs, [&](std::size_t i) {
            FileResult& r = results[i];
            try {
                const auto doc = lint_file(files[i], front, r);
                if (doc && !r.sink.has_errors()) {
                    const check::Resolved resolved = check::resolve(*doc);
                    lower::LowerReport lowered;
                    auto bytes = lower::lower(*doc, resolved, lowering, r.sink, stats ? &lowered : nullptr);
                    if (!bytes) {
                        refused[i] = 1;
                    } else if (!check_only) {
                        if (auto err = write_file_atomically(outputs[i], *bytes, mode)) {
                            r.sink.report(diag::Code::IO_CANNOT_WRITE, diag::Location::file(doc->source),
                                          {outputs[i], *err});
                            r.io_error = true;
                        }
                    }
                    if (bytes && stats && !r.io_error) {
                        stats_tables[i] = stats_text(files[i], check_only ? std::string() : outputs[i],
                                                     lowered, lowering.quantize);
                    }
                }
            } catch (const std::exception& e) {
                r.sink.report(diag::Code::INTERNAL_ERROR, {}, {e.what()});
            }
            r.sink.finish();
            progress.tick();
        });
    }

    if (!front.quiet) {
        print_report(std::cout, results, report);
        for (const std::string& table : stats_tables) std::cout << table;
    }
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
