// hsfanim migrate: files written by HOOPS (its XML dialect, alone or inside
// an HSF file) to well-formed animation XML, with every change as a note.
//
// The library (hsfanim/hoops/migrate.h) does the work; this file reads the
// inputs, names the outputs, writes them atomically (atomic_file.h) and
// prints the notes with report.h, so that they read like lint's. The notes
// go to standard output, except when the XML itself does (no -o, or -o -):
// then to standard error.
#include <sys/stat.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <system_error>

#include "atomic_file.h"
#include "commands.h"
#include "hsfanim/hoops/migrate.h"
#include "inputs.h"
#include "parallel.h"
#include "read_bytes.h"
#include "report.h"

namespace hsfanim::tool {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "Usage: hsfanim migrate [OPTIONS] FILE [-o OUT.xml|-]\n"
    "       hsfanim migrate [OPTIONS] -o OUTDIR/ FILE|DIR ...\n"
    "       hsfanim migrate [OPTIONS] --in-place FILE|DIR ...\n"
    "\n"
    "Rewrites animation files written by HOOPS, which are not well-formed XML\n"
    "(unquoted values such as Loop = 0, raw '&'), into well-formed XML that\n"
    "'hsfanim lint' reads, keeping every element, attribute and key. Where\n"
    "HOOPS plays a construct differently from the format, the file is changed\n"
    "so that it plays as HOOPS plays it (quaternion keys get 'b' for squad,\n"
    "ACTIVATE of an animation becomes RESTART, ONANINIMRUNNING is spelt\n"
    "ONANIMRUNNING, Loop N becomes 1, Pivot is negated, ...), and each change\n"
    "is reported as a note. An HSF file is searched for the animation XML\n"
    "embedded in it. Without -o the XML goes to standard output; with several\n"
    "inputs -o names a directory, where FILE.hoops (.hsf, .xml) becomes FILE.xml.\n"
    "Directories are searched recursively for *.xml, *.hoops and *.hsf. --in-place\n"
    "replaces each FILE after saving it as FILE.bak (an existing FILE.bak is\n"
    "kept, and FILE skipped with an error, unless --force). Outputs are written\n"
    "to a temporary file and renamed into place; an input with errors gets no\n"
    "output. Notes go to standard output, or to standard error when the XML does.\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 all migrated, 1 errors in an input, 2 usage error,\n"
    "3 an input could not be read or an output written, 4 internal error.\n";

std::vector<OptionSpec> specs() {
    std::vector<OptionSpec> s = {
        {"help", 'h', false, "", "show this help and exit"},
        {"output", 'o', true, "PATH", "write to PATH ('-': standard output) or into the directory PATH/"},
        {"in-place", 'i', false, "", "replace each input, saving it first as FILE.bak"},
        {"force", 0, false, "", "with --in-place: overwrite an existing FILE.bak"},
        {"jobs", 'j', true, "N", "migrate N files at once (default: the number of cores)"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
        {"quiet", 'q', false, "", "print no notes; only the exit status tells"},
    };
    for (OptionSpec& d : diagnostic_option_specs()) s.push_back(d);
    return s;
}

std::vector<std::string> expand(const std::vector<std::string>& paths) {
    std::vector<std::string> out;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (p != "-" && fs::is_directory(p, ec)) {
            std::vector<std::string> found = expand_inputs({p}, ".xml");
            for (const char* ext : {".hoops", ".hsf"}) {
                for (std::string& h : expand_inputs({p}, ext)) found.push_back(std::move(h));
            }
            std::sort(found.begin(), found.end());
            for (std::string& f : found) out.push_back(std::move(f));
        } else {
            out.push_back(p);
        }
    }
    return out;
}

// Names the output of every input (empty: standard output); a usage error
// message when they cannot be named.
std::optional<std::string> plan_outputs(const std::vector<std::string>& files, const std::optional<std::string>& out,
                                        bool in_place, std::vector<std::string>& outputs) {
    outputs.clear();
    if (in_place) {
        if (out) return "--in-place and -o exclude each other";
        for (const std::string& f : files) {
            if (f == "-") return "standard input cannot be migrated in place";
            outputs.push_back(f);
        }
        return std::nullopt;
    }
    std::error_code ec;
    const bool dir = out && *out != "-" && (out->ends_with('/') || fs::is_directory(*out, ec));
    if (!dir) {
        if (files.size() > 1) {
            return "several inputs need -o DIR/ (an existing directory, or a path ending in '/') or --in-place";
        }
        outputs.push_back(out && *out != "-" ? *out : std::string());
    } else {
        std::map<std::string, std::string> by_name;
        for (const std::string& f : files) {
            if (f == "-") return "standard input has no name: migrate it with -o FILE";
            const std::string name = fs::path(f).stem().string() + ".xml";
            const auto [it, fresh] = by_name.emplace(name, f);
            if (!fresh) {
                return "inputs '" + it->second + "' and '" + f + "' would both be migrated to '" +
                       (fs::path(*out) / name).string() + "'";
            }
            outputs.push_back((fs::path(*out) / name).string());
        }
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (files[i] != "-" && !outputs[i].empty() && same_file(files[i], outputs[i])) {
            return "output '" + outputs[i] + "' is the input itself; use --in-place to replace it";
        }
    }
    return std::nullopt;
}

std::span<const std::uint8_t> as_bytes(std::string_view s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

struct Job {
    std::string input, output;
    bool in_place = false, force = false;
    std::size_t max_file_size = 0;
    mode_t mode = 0644;
};

void migrate_one(const Job& job, FileResult& r, std::string& to_stdout) {
    using diag::Code;
    std::string err;
    auto bytes = read_bytes(job.input, job.max_file_size, err);
    if (!bytes) {
        r.sink.report(Code::IO_CANNOT_READ, {}, {job.input, err});
        r.io_error = true;
        return;
    }
    hoops::MigrateOptions options;
    options.max_file_size = job.max_file_size;
    // The token cap grows with the size cap: one token per 64 bytes is far
    // more than any real file has.
    options.dialect.max_tokens = std::max<std::size_t>(options.dialect.max_tokens, job.max_file_size / 64);
    const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    auto m = hoops::migrate(text, job.input == "-" ? "<stdin>" : job.input, options, r.sink);
    if (!m || r.sink.has_errors()) return;
    if (job.in_place && m->from_container) {
        r.sink.report(Code::IO_CANNOT_WRITE, {},
                      {job.input, "an HSF file is not replaced by its animation XML; migrate it with -o"});
        r.io_error = true;
        return;
    }
    if (job.output.empty()) {
        to_stdout = std::move(m->xml);
        return;
    }
    if (job.in_place) {
        const std::string backup = job.input + ".bak";
        std::error_code ec;
        if (!job.force && fs::exists(fs::symlink_status(backup, ec))) {
            r.sink.report(Code::IO_CANNOT_WRITE, {}, {backup, "the backup exists (--force overwrites it)"});
            r.io_error = true;
            return;
        }
        struct stat st {};
        const mode_t mode = ::stat(job.input.c_str(), &st) == 0 ? (st.st_mode & 07777) : job.mode;
        if (auto why = write_file_atomically(backup, *bytes, mode)) {
            r.sink.report(Code::IO_CANNOT_WRITE, {}, {backup, *why});
            r.io_error = true;
            return;
        }
        if (auto why = write_file_atomically(job.output, as_bytes(m->xml), mode)) {
            r.sink.report(Code::IO_CANNOT_WRITE, {}, {job.output, *why});
            r.io_error = true;
        }
        return;
    }
    if (auto why = write_file_atomically(job.output, as_bytes(m->xml), job.mode)) {
        r.sink.report(Code::IO_CANNOT_WRITE, {}, {job.output, *why});
        r.io_error = true;
    }
}

}  // namespace

int run_migrate(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("migrate", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    ReportOptions report;
    if (auto err = read_diagnostic_options(o, report)) return usage_error("migrate", *err);
    if (o.positional().empty()) return usage_error("migrate", "no input files");
    unsigned jobs = default_jobs();
    if (auto j = o.value("jobs")) {
        const auto n = parse_count(*j);
        if (!n || *n == 0 || *n > 256) return usage_error("migrate", "--jobs needs a number from 1 to 256");
        jobs = static_cast<unsigned>(*n);
    }
    std::size_t max_file_size = std::size_t{256} << 20;
    if (auto m = o.value("max-file-size")) {
        const auto n = parse_count(*m);
        if (!n) return usage_error("migrate", "--max-file-size needs a number of bytes");
        max_file_size = *n;
    }
    const bool in_place = o.has("in-place");
    if (o.has("force") && !in_place) return usage_error("migrate", "--force needs --in-place");
    const std::vector<std::string> files = expand(o.positional());
    std::vector<std::string> outputs;
    if (auto err = plan_outputs(files, o.value("output"), in_place, outputs)) return usage_error("migrate", *err);
    if (!in_place && o.value("output") && outputs.size() > 1) {
        std::error_code ec;
        fs::create_directories(*o.value("output"), ec);  // a failure shows when writing
    }

    const mode_t mode = default_file_mode();
    std::vector<FileResult> results;
    results.reserve(files.size());
    for (const std::string& f : files) results.emplace_back(f, report.sink);
    std::vector<std::string> printed(files.size());
    for_each_parallel(files.size(), jobs, [&](std::size_t i) {
        const Job job{files[i], outputs[i], in_place, o.has("force"), max_file_size, mode};
        try {
            migrate_one(job, results[i], printed[i]);
        } catch (const std::exception& e) {
            results[i].sink.report(diag::Code::INTERNAL_ERROR, {}, {e.what()});
        }
        results[i].sink.finish();
    });
    const bool xml_to_stdout = outputs.size() == 1 && outputs[0].empty();
    if (xml_to_stdout) std::cout << printed[0] << std::flush;
    if (!o.has("quiet")) print_report(xml_to_stdout ? std::cerr : std::cout, results, report);
    return exit_status(results);
}

}  // namespace hsfanim::tool
