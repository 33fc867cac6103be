// The golden corpus runner.
//
//   corpus_runner HSFANIM CORPUS_DIR [--update] [--only GROUP]... [--xmllint XMLLINT XSD]
//                 [--flatc FLATC FBS]
//
// For every case CORPUS_DIR/{valid,invalid}/<group>/<case>.xml it runs
// `hsfanim lint --no-source --color=never [ARGS] <case>.xml` in the case's
// directory (ARGS: the lines of <case>.args, if present) and compares the
// output, followed by a line "exit: N", with <case>.diag. --update rewrites
// the goldens instead; --only limits the run to the named groups (folders
// such as TICK_NEGATIVE or position). It also checks that:
//   - valid cases exit 0, invalid cases exit non-zero and report the code
//     their folder is named after (corpus/invalid/<CODE>/);
//   - every case has its golden and every golden its case;
//   - every catalogue code has a folder in corpus/invalid/, unless
//     corpus/invalid/EXEMPT lists it with a reason;
//   - with --xmllint: `xmllint --noout --schema XSD` agrees with lint on
//     every well-formed case: valid for xmllint exactly when lint reports
//     no SCHEMA_INVALID.
// And for `hsfanim compile` (run with the same options into a temporary
// directory):
//   - it prints exactly what lint printed, and exits with lint's status;
//   - an invalid case writes no output file;
//   - lowering, which runs only when lint finds no error, refuses nothing
//     that lint does not report: compiled with each error code lint reports
//     for an invalid case downgraded to a warning (--severity CODE=warning),
//     every diagnostic compile prints is one that lint prints with the same
//     options (same place, code and words), except for the cases that
//     corpus/invalid/LOWERING_DISAGREES lists, each with the compiler bug that
//     makes it disagree (a listed case that agrees fails, so that its line is
//     removed once the bug is fixed);
//   - a valid case compiles, twice to identical bytes, and `hsfanim dump` of
//     the result is compared with <case>.json (rewritten by --update; a
//     missing one fails);
//   - with --flatc: `flatc --json --raw-binary FBS -- <case>.hsfa` decodes it;
//   - `hsfanim decompile` of the compiled file writes XML that lints with no
//     error and no warning and compiles (default options) back to the
//     identical bytes; a failure names the first byte that differs.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "'\\''";
        else out += c;
    }
    return out + "'";
}

// Runs a shell command, returning its output (stdout and stderr) and status.
std::pair<std::string, int> run(const std::string& command) {
    std::string out;
    FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    if (p == nullptr) return {"popen failed", -1};
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    const int status = ::pclose(p);
    return {out, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
        if (!l.empty()) out.push_back(l);
    }
    return out;
}

// The code a diagnostic line ends with ("... [TICK_RANGE]"); empty for other lines.
std::string code_of(const std::string& line) {
    const std::size_t open = line.rfind(" [");
    if (open == std::string::npos || line.back() != ']' || open + 3 >= line.size()) return {};
    std::string code = line.substr(open + 2, line.size() - open - 3);
    const auto upper = [](char c) { return (c >= 'A' && c <= 'Z') || c == '_'; };
    return std::all_of(code.begin(), code.end(), upper) ? code : std::string();
}

// The codes an output reports as errors, as --severity options downgrading them to warnings.
std::string downgrade_errors(const std::string& out) {
    std::set<std::string> codes;
    for (const std::string& l : lines(out)) {
        if (l.find(": error: ") != std::string::npos && !code_of(l).empty()) codes.insert(code_of(l));
    }
    std::string options;
    for (const std::string& c : codes) options += " --severity " + c + "=warning";
    return options;
}

// Where two byte strings first differ (the shorter one's length when it is a prefix of the other).
std::size_t first_difference(const std::string& a, const std::string& b) {
    const std::size_t n = std::min(a.size(), b.size());
    std::size_t i = 0;
    while (i < n && a[i] == b[i]) ++i;
    return i;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: corpus_runner HSFANIM CORPUS_DIR [--update]\n";
        return 2;
    }
    const std::string hsfanim = fs::absolute(argv[1]).string();
    const fs::path corpus = argv[2];
    bool update = false;
    std::string xmllint, xsd, flatc, fbs;
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--update") update = true;
        if (a == "--xmllint" && i + 2 < argc) {
            xmllint = argv[i + 1];
            xsd = fs::absolute(argv[i + 2]).string();
            i += 2;
        }
        if (a == "--flatc" && i + 2 < argc) {
            flatc = argv[i + 1];
            fbs = fs::absolute(argv[i + 2]).string();
            i += 2;
        }
    }
    std::set<std::string> only;
    for (int i = 3; i + 1 < argc; ++i) {
        if (std::string(argv[i]) == "--only") only.insert(argv[i + 1]);
    }
    int agreements = 0, compiled = 0, decoded = 0, lowered = 0, round_trips = 0;
    std::set<std::string> disagreeing, disagreeing_seen;  // "GROUP/case"
    for (const std::string& l : lines(read_file(corpus / "invalid" / "LOWERING_DISAGREES"))) {
        if (l[0] != '#') disagreeing.insert(l.substr(0, l.find(' ')));
    }

    // Compiled outputs go to a fresh temporary directory, removed at the end.
    std::string temp_template = (fs::temp_directory_path() / "hsfanim-corpus-XXXXXX").string();
    if (::mkdtemp(temp_template.data()) == nullptr) {
        std::cerr << "corpus_runner: cannot create a temporary directory\n";
        return 2;
    }
    const fs::path temp = temp_template;

    int failures = 0, cases = 0, updated = 0;
    const auto fail = [&](const fs::path& p, const std::string& why) {
        ++failures;
        std::cerr << "FAIL " << fs::relative(p, corpus).string() << ": " << why << '\n';
    };

    std::set<std::string> invalid_groups;
    for (const char* kind : {"valid", "invalid"}) {
        const bool valid = std::string(kind) == "valid";
        std::vector<fs::path> files;
        for (const auto& e : fs::recursive_directory_iterator(corpus / kind)) {
            if (e.is_regular_file()) files.push_back(e.path());
        }
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            const std::string ext = f.extension().string();
            if ((ext == ".diag" || ext == ".json") && !fs::exists(fs::path(f).replace_extension(".xml"))) {
                fail(f, "golden without its case");
                continue;
            }
            if (ext != ".xml") continue;
            ++cases;
            const std::string group = f.parent_path().filename().string();
            if (!valid) invalid_groups.insert(group);
            if (!only.empty() && only.count(group) == 0) continue;

            std::string args;
            const fs::path args_file = fs::path(f).replace_extension(".args");
            if (fs::exists(args_file)) {
                for (const std::string& a : lines(read_file(args_file))) args += " " + quote(a);
            }
            const auto lint = [&](const std::string& options) {
                return run("cd " + quote(f.parent_path().string()) + " && " + quote(hsfanim) +
                           " lint --no-source --color=never" + options + " " + quote(f.filename().string()));
            };
            auto [out, status] = lint(args);
            out += "exit: " + std::to_string(status) + "\n";

            if (valid && status != 0) fail(f, "a valid case must lint with exit 0:\n" + out);
            if (!valid && status == 0) fail(f, "an invalid case must fail");
            if (!valid && group != "regress" && out.find("[" + group + "]") == std::string::npos) {
                fail(f, "does not report " + group + ":\n" + out);
            }
            // Cases refused before or while parsing have no XSD verdict to compare.
            const bool parsed = out.find("[XML_") == std::string::npos && out.find("[IO_") == std::string::npos &&
                                out.find("[LIMIT_") == std::string::npos;
            if (!xmllint.empty() && parsed) {
                auto [xo, xstatus] = run(quote(xmllint) + " --noout --schema " + quote(xsd) + " " + quote(f.string()));
                const bool ours = out.find("[SCHEMA_INVALID]") == std::string::npos;
                if ((xstatus == 0) != ours) {
                    fail(f, std::string("xmllint says ") + (xstatus == 0 ? "valid" : "invalid") + ", lint " +
                                (ours ? "valid" : "invalid") + ":\n" + xo + out);
                }
                ++agreements;
            }
            // compile: the same findings as lint, and an output exactly when lint finds no error.
            const std::string stem = group + "." + f.stem().string();
            const fs::path binary = temp / (stem + ".hsfa");
            const auto compile = [&](const fs::path& output, const std::string& options) {
                return run("cd " + quote(f.parent_path().string()) + " && " + quote(hsfanim) +
                           " compile --no-source --color=never" + options + " " + quote(f.filename().string()) +
                           " -o " + quote(output.string()));
            };
            auto [compile_out, cstatus] = compile(binary, args);
            compile_out += "exit: " + std::to_string(cstatus) + "\n";
            if (compile_out != out) {
                fail(f, "compile does not print what lint prints.\n--- lint\n" + out + "--- compile\n" +
                            compile_out);
            }
            if (!valid && fs::exists(binary)) fail(f, "compile of an invalid case wrote " + binary.string());
            // Lowering refuses only what lint reports: with the case's errors downgraded, it runs.
            if (const std::string downgraded = args + downgrade_errors(out); !valid && downgraded != args) {
                const std::string lint_out = lint(downgraded).first;
                const std::string lowered_out = compile(temp / (stem + ".downgraded.hsfa"), downgraded).first;
                const std::vector<std::string> said = lines(lint_out);
                std::string unsaid;
                for (const std::string& l : lines(lowered_out)) {
                    const bool new_finding = !code_of(l).empty() && std::find(said.begin(), said.end(), l) == said.end();
                    if (new_finding) unsaid += l + "\n";
                }
                const std::string name = group + "/" + f.stem().string();
                if (disagreeing.count(name) != 0) {
                    disagreeing_seen.insert(name);
                    if (unsaid.empty()) {
                        fail(f, "compiled with" + downgraded + ", lowering now agrees with lint: "
                                    "remove its line from invalid/LOWERING_DISAGREES");
                    }
                } else if (!unsaid.empty()) {
                    fail(f, "compiled with" + downgraded + ", lowering reports what lint does not:\n" + unsaid +
                                "--- lint\n" + lint_out + "--- compile\n" + lowered_out);
                }
                ++lowered;
            }
            std::string dumped;
            if (valid && status == 0) {
                ++compiled;
                const fs::path again = temp / (stem + ".again.hsfa");
                (void)compile(again, args);
                if (!fs::exists(binary) || !fs::exists(again)) {
                    fail(f, "compile wrote no output");
                } else if (read_file(binary) != read_file(again)) {
                    fail(f, "compiling twice gave different bytes");
                }
                auto [dout, dstatus] = run(quote(hsfanim) + " dump " + quote(binary.string()));
                if (dstatus != 0) fail(f, "dump of the compiled file failed:\n" + dout);
                dumped = dout;
                if (!flatc.empty() && fs::exists(binary)) {
                    const fs::path json_dir = temp / (stem + ".flatc");
                    fs::create_directories(json_dir);
                    auto [fout, fstatus] =
                        run(quote(flatc) + " --json --strict-json --defaults-json --raw-binary -o " +
                            quote(json_dir.string()) + " " + quote(fbs) + " -- " + quote(binary.string()));
                    if (fstatus != 0 || !fs::exists(json_dir / (stem + ".json"))) {
                        fail(f, "flatc --json cannot decode the compiled file:\n" + fout);
                    }
                    ++decoded;
                }
                // Decompiled, the file lints clean and compiles back to itself.
                const fs::path xml = temp / (stem + ".decompiled.xml");
                const fs::path recompiled = temp / (stem + ".recompiled.hsfa");
                auto [xout, xstatus] =
                    run(quote(hsfanim) + " decompile " + quote(binary.string()) + " -o " + quote(xml.string()));
                if (xstatus != 0 || !fs::exists(xml)) {
                    fail(f, "decompile failed (exit " + std::to_string(xstatus) + "):\n" + xout);
                } else {
                    auto [lout, lstatus] = run(quote(hsfanim) + " lint --no-source --color=never " + quote(xml.string()));
                    if (lstatus != 0 || lout.find(": error: ") != std::string::npos ||
                        lout.find(": warning: ") != std::string::npos) {
                        fail(f, "the decompiled XML does not lint clean:\n" + lout + "--- decompiled\n" + read_file(xml));
                    }
                    auto [rout, rstatus] = run(quote(hsfanim) + " compile --no-source --color=never " +
                                               quote(xml.string()) + " -o " + quote(recompiled.string()));
                    const std::string original = read_file(binary), again_bytes = read_file(recompiled);
                    if (rstatus != 0 || !fs::exists(recompiled)) {
                        fail(f, "the decompiled XML does not compile:\n" + rout + "--- decompiled\n" + read_file(xml));
                    } else if (again_bytes != original) {
                        fail(f, "decompiled and recompiled, it differs from the first compile from byte " +
                                    std::to_string(first_difference(original, again_bytes)) + " (" +
                                    std::to_string(again_bytes.size()) + " bytes recompiled, " +
                                    std::to_string(original.size()) + " compiled)\n--- decompiled\n" +
                                    read_file(xml));
                    } else {
                        ++round_trips;
                    }
                }
            }

            const fs::path golden = fs::path(f).replace_extension(".diag");
            const fs::path json_golden = fs::path(f).replace_extension(".json");
            if (update) {
                if (!fs::exists(golden) || read_file(golden) != out) {
                    std::ofstream(golden, std::ios::binary) << out;
                    ++updated;
                }
                if (!dumped.empty() && (!fs::exists(json_golden) || read_file(json_golden) != dumped)) {
                    std::ofstream(json_golden, std::ios::binary) << dumped;
                    ++updated;
                }
                continue;
            }
            if (!fs::exists(golden)) {
                fail(f, "no golden (run the update-goldens target)");
                continue;
            }
            const std::string expected = read_file(golden);
            if (expected != out) fail(f, "output differs from the golden.\n--- expected\n" + expected + "--- got\n" + out);
            if (valid) {
                if (!fs::exists(json_golden)) {
                    fail(f, "no " + json_golden.filename().string() +
                                " golden (run the update-goldens target)");
                } else if (const std::string e = read_file(json_golden); e != dumped) {
                    fail(f, "dump differs from the golden.\n--- expected\n" + e + "--- got\n" + dumped);
                }
            }
        }
    }
    std::error_code ec;
    fs::remove_all(temp, ec);

    // Every code has a case, unless exempt (codes no file can trigger).
    std::set<std::string> exempt;
    for (const std::string& l : lines(read_file(corpus / "invalid" / "EXEMPT"))) {
        if (l[0] != '#') exempt.insert(l.substr(0, l.find(' ')));
    }
    auto [list, status] = run(quote(hsfanim) + " explain --list");
    for (const std::string& l : lines(only.empty() ? list : std::string())) {
        const std::string code = l.substr(0, l.find(' '));
        if (invalid_groups.count(code) == 0 && exempt.count(code) == 0) {
            ++failures;
            std::cerr << "FAIL catalogue: code " << code << " has no case in corpus/invalid/" << code << "/\n";
        }
    }
    if (status != 0) fail(corpus, "hsfanim explain --list failed");
    for (const std::string& name : only.empty() ? disagreeing : std::set<std::string>()) {
        if (disagreeing_seen.count(name) == 0) {
            fail(corpus / "invalid" / "LOWERING_DISAGREES", "'" + name + "' is no invalid case with errors");
        }
    }

    std::cout << cases << " cases, " << failures << " failures, " << compiled << " compiled and dumped, "
              << lowered << " invalid compiled with their errors downgraded";
    if (!xmllint.empty()) std::cout << ", " << agreements << " XSD verdicts compared with xmllint";
    if (!flatc.empty()) std::cout << ", " << decoded << " decoded by flatc";
    std::cout << ", " << round_trips << " decompiled and recompiled to the same bytes";
    if (update) std::cout << ", " << updated << " goldens written";
    std::cout << '\n';
    return failures == 0 ? 0 : 1;
}
