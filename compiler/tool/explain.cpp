// hsfanim explain: what a diagnostic code means, why, and how to fix it.
#include <iostream>

#include "commands.h"
#include "hsfanim/diag/diagnostic.h"
#include "report.h"

namespace hsfanim::tool {

int run_explain(int argc, char** argv) {
    Options o({{"help", 'h', false, "", "show this help and exit"},
               {"list", 0, false, "", "list every code with its severity and summary"},
               {"roff", 0, false, "", "print the catalogue as man-page source (for man/hsfanim-lint.1)"}},
              argc, argv, 2);
    if (!o.error().empty()) return usage_error("explain", o.error());
    if (o.has("help")) {
        std::cout << "Usage: hsfanim explain CODE...\n"
                     "       hsfanim explain --list\n"
                     "\n"
                     "Prints what a diagnostic code means, why it matters and how to fix it.\n"
                     "\n"
                     "Options:\n"
                  << o.help()
                  << "\nExit status: 0 ok, 2 usage error or unknown code.\n";
        return exit_ok;
    }
    if (o.has("roff")) {
        // The DIAGNOSTICS section of hsfanim-lint(1) is generated from this.
        const auto esc = [](std::string_view t) {
            std::string out;
            for (char ch : t) {
                if (ch == '\\') out += "\\e";
                else if (ch == '-') out += "\\-";
                else out += ch;
            }
            if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out.insert(0, "\\&");
            return out;
        };
        for (const diag::CodeInfo& c : diag::catalogue()) {
            std::cout << ".TP\n.B " << c.id << "\n(" << diag::to_string(c.severity) << ", "
                      << diag::to_string(c.phase) << ") " << esc(c.summary) << "\n" << esc(c.explanation) << "\n";
        }
        return exit_ok;
    }
    if (o.has("list")) {
        for (const diag::CodeInfo& c : diag::catalogue()) {
            std::cout << c.id << std::string(c.id.size() < 26 ? 26 - c.id.size() : 1, ' ')
                      << diag::to_string(c.severity) << std::string(9 - diag::to_string(c.severity).size(), ' ')
                      << c.summary << '\n';
        }
        return exit_ok;
    }
    if (o.positional().empty()) return usage_error("explain", "which code? (try --list)");
    bool first = true;
    for (const std::string& id : o.positional()) {
        const diag::CodeInfo* c = diag::find_code(id);
        if (c == nullptr) return usage_error("explain", "unknown code '" + id + "' (try --list)");
        if (!first) std::cout << '\n';
        first = false;
        std::cout << c->id << " (" << diag::to_string(c->severity) << ", " << diag::to_string(c->phase)
                  << ")\n\n  " << c->summary << "\n\n  " << c->explanation << "\n\n  Message: " << c->message
                  << '\n';
    }
    return exit_ok;
}

}  // namespace hsfanim::tool
