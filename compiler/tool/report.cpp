#include "report.h"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "commands.h"
#include "hsfanim/version.h"

namespace hsfanim::tool {
namespace {

bool want_color(const std::string& mode) {
    if (mode == "always") return true;
    if (mode == "never") return false;
    const char* term = std::getenv("TERM");
    return std::getenv("NO_COLOR") == nullptr && isatty(STDOUT_FILENO) != 0 && term != nullptr &&
           std::string_view(term) != "dumb";
}

std::optional<diag::Severity> parse_severity(std::string_view s) {
    if (s == "error") return diag::Severity::error;
    if (s == "warning") return diag::Severity::warning;
    if (s == "note") return diag::Severity::note;
    return std::nullopt;
}

std::string plural(std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

std::vector<OptionSpec> diagnostic_option_specs() {
    return {
        {"format", 0, true, "FORMAT", "output format: text (default), json or sarif"},
        {"max-issues", 0, true, "N", "report at most N diagnostics per file (0: all)"},
        {"ignore", 0, true, "CODE", "do not report CODE (repeatable, or comma-separated)"},
        {"severity", 0, true, "CODE=LEVEL", "report CODE as error, warning or note (repeatable)"},
        {"Werror", 0, false, "", "treat warnings as errors"},
        {"color", 0, true, "WHEN", "colour the text output: auto (default), always, never"},
        {"no-source", 0, false, "", "do not print source lines and carets"},
    };
}

std::optional<std::string> read_diagnostic_options(const Options& o, ReportOptions& out) {
    if (auto f = o.value("format")) {
        if (*f == "text") out.format = Format::text;
        else if (*f == "json") out.format = Format::json;
        else if (*f == "sarif") out.format = Format::sarif;
        else return "unknown format '" + *f + "' (expected text, json or sarif)";
    }
    if (auto m = o.value("max-issues")) {
        const auto n = parse_count(*m);
        if (!n) return "--max-issues needs a number, not '" + *m + "'";
        out.sink.max_issues = *n;
    }
    for (const std::string& id : o.values("ignore")) {
        const diag::CodeInfo* ci = diag::find_code(id);
        if (ci == nullptr) return "unknown diagnostic code '" + id + "' (see 'hsfanim explain --list')";
        out.sink.ignore.push_back(ci->code);
    }
    for (const std::string& kv : o.values("severity")) {
        const auto eq = kv.find('=');
        const diag::CodeInfo* ci = eq == std::string::npos ? nullptr : diag::find_code(kv.substr(0, eq));
        const auto level = eq == std::string::npos ? std::nullopt : parse_severity(kv.substr(eq + 1));
        if (ci == nullptr || !level) return "--severity needs CODE=error|warning|note, not '" + kv + "'";
        out.sink.overrides.emplace_back(ci->code, *level);
    }
    out.sink.werror = o.has("Werror");
    const std::string color = o.value("color").value_or("auto");
    if (color != "auto" && color != "always" && color != "never") {
        return "--color needs auto, always or never, not '" + color + "'";
    }
    out.style.color = out.format == Format::text && want_color(color);
    out.style.show_source = !o.has("no-source");
    return std::nullopt;
}

void print_report(std::ostream& out, const std::vector<FileResult>& files, const ReportOptions& options) {
    if (options.format != Format::text) {
        std::vector<diag::FileReport> reports;
        reports.reserve(files.size());
        for (const FileResult& f : files) {
            reports.push_back({f.name, f.sink.diagnostics(), f.sink.dropped(), f.sink.errors(),
                               f.sink.warnings(), f.sink.notes()});
        }
        out << (options.format == Format::json ? diag::render_json(reports)
                                               : diag::render_sarif(reports, HSFANIM_VERSION))
            << '\n';
        return;
    }
    std::size_t errors = 0, warnings = 0, notes = 0, dropped = 0, with_findings = 0;
    for (const FileResult& f : files) {
        for (const diag::Diagnostic& d : f.sink.diagnostics()) diag::render_text(out, d, options.style);
        errors += f.sink.errors();
        warnings += f.sink.warnings();
        notes += f.sink.notes();
        dropped += f.sink.dropped();
        if (f.sink.errors() + f.sink.warnings() + f.sink.notes() > 0) ++with_findings;
    }
    if (dropped > 0) out << dropped << " more not shown (--max-issues)\n";
    if (errors + warnings + notes > 0) {
        out << plural(errors, "error") << ", " << plural(warnings, "warning") << ", " << plural(notes, "note")
            << " in " << plural(with_findings, "file") << " (" << files.size() << " checked)\n";
    }
}

int exit_status(const std::vector<FileResult>& files) {
    bool errors = false, internal = false;
    for (const FileResult& f : files) {
        if (f.io_error) return exit_io;
        internal = internal || f.sink.saw_phase(diag::Phase::internal);
        errors = errors || f.sink.has_errors();
    }
    if (internal) return exit_internal;
    return errors ? exit_input : exit_ok;
}

int usage_error(const char* subcommand, const std::string& message) {
    std::cerr << "hsfanim " << subcommand << ": " << message << "\n"
              << "Try 'hsfanim " << subcommand << " --help'.\n";
    return exit_usage;
}

}  // namespace hsfanim::tool
