// hsfanim decompile: a compiled .hsfa file back to animation XML
// (hsfanim::raise), so that a shipped file can always be read and edited.
//
// The input is trusted in nothing: after a size cap it is opened exactly as a
// player opens it (rt::Program::open), and a bad file is refused with the
// runtime's reason (exit 1). The XML is then proven rather than hoped right:
// it is checked and lowered in memory as `hsfanim compile` would with
// default options, and written only when that gives the input's bytes
// exactly. raise.h lists what it refuses itself; what it cannot see (a
// buffer laid out otherwise than lowering lays it out) fails here, with the
// first byte that differs. So decompiling, editing nothing and compiling
// again never changes a file, and a successful decompile is always lint
// clean of errors. The one exception is a quantized file (1.1): XML holds
// its tracks' decoded values, which compile to exact tracks, so the proof
// there is that the file the XML compiles to decompiles to the same XML, and
// a note says so.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <vector>

#include "atomic_file.h"
#include "commands.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/raise/raise.h"
#include "hsfanim/rt/program.h"
#include "options.h"
#include "read_bytes.h"
#include "report.h"

namespace hsfanim::tool {
namespace {

constexpr const char* kUsage =
    "Usage: hsfanim decompile [OPTIONS] FILE.hsfa|- [-o OUT.xml|-]\n"
    "\n"
    "Writes a compiled animation file back as animation XML, which compiles to the\n"
    "identical file. The file is verified first, as a player opens it; the XML is\n"
    "then compiled in memory and compared byte for byte with the file, and written\n"
    "only when the two are identical (else the reason is printed and nothing is\n"
    "written). Quantized tracks (compile --quantize) are written with the values\n"
    "they decode to: that XML compiles to exact tracks, and it is written when the\n"
    "file it compiles to decompiles to the same XML. Without -o, or with -o -, the\n"
    "XML goes to standard output; a file is written to a temporary file and renamed\n"
    "into place.\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 written, 1 not a valid .hsfa file, or one that XML cannot\n"
    "reproduce exactly, 2 usage error, 3 the file could not be read or the output\n"
    "written, 4 internal error.\n";

std::vector<OptionSpec> specs() {
    return {
        {"help", 'h', false, "", "show this help and exit"},
        {"output", 'o', true, "PATH", "write the XML to PATH ('-': standard output, the default)"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
    };
}

int refuse(const std::string& file, const std::string& why) {
    std::cerr << "hsfanim decompile: " << diag::printable(file) << ": " << diag::printable(why) << '\n';
    return exit_input;
}

// What lint's first error says, "message [CODE]".
std::string first_error(const diag::DiagnosticSink& sink) {
    for (const diag::Diagnostic& d : sink.diagnostics()) {
        if (d.severity == diag::Severity::error) return d.message + " [" + std::string(d.id()) + "]";
    }
    return "an error";
}

// Compiles `xml` as `hsfanim compile` does with default options (the size cap
// raised to the XML's own size: text is larger than the binary it came from).
// Returns the bytes, or nullopt with why not.
std::optional<std::vector<std::uint8_t>> recompile(const std::string& xml, std::string& why) {
    model::LoadOptions load;
    load.max_file_size = std::max(load.max_file_size, xml.size());
    diag::DiagnosticSink sink;
    if (!model::initialize(load, sink)) {
        why = "the embedded XSD does not compile [INTERNAL_ERROR]";
        return std::nullopt;
    }
    auto doc = model::load(xml, "<decompiled>", load, sink);
    if (doc) (void)check::check(*doc, check::CheckOptions{}, sink);
    std::optional<std::vector<std::uint8_t>> out;
    if (doc && !sink.has_errors())
        out = lower::lower(*doc, check::resolve(*doc), lower::LowerOptions{}, sink);
    sink.finish();
    if (!out) why = "the XML it gives does not compile: " + first_error(sink);
    return out;
}

// Why `raised` (the XML of `bytes`) does not reproduce them, or nullopt. With
// no decoded tracks the XML must compile to the same bytes. Quantized tracks
// cannot come back (XML holds their decoded values exactly, which compile to
// exact tracks), so then the file it compiles to must decompile to the same
// XML: everything else came back, and the tracks hold what played.
std::optional<std::string> differs(const raise::Raised& raised, const std::vector<std::uint8_t>& bytes) {
    std::string why;
    const auto again = recompile(raised.xml, why);
    if (!again) return why;
    if (raised.decoded_tracks == 0) {
        if (*again == bytes) return std::nullopt;
        const auto diff = std::mismatch(again->begin(), again->end(), bytes.begin(), bytes.end());
        return "the XML it gives compiles to other bytes, which differ from byte " +
               std::to_string(diff.first - again->begin()) + " (" + std::to_string(again->size()) +
               " bytes against " + std::to_string(bytes.size()) + ")";
    }
    rt::Error error;
    const auto program = rt::Program::open(again->data(), again->size(), &error);
    const auto xml = program ? raise::raise_xml(*program, &why) : std::nullopt;
    if (!xml || xml->xml != raised.xml) return "the XML it gives compiles to a file with other values";
    return std::nullopt;
}

}  // namespace

int run_decompile(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("decompile", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    if (o.positional().size() != 1) return usage_error("decompile", "needs exactly one input file");
    const auto cap = binary_size_cap(o);
    if (!cap) return usage_error("decompile", "--max-file-size needs a number of bytes");
    const std::size_t max = *cap;
    const std::string file = o.positional().front();
    const std::string output = o.value("output").value_or("-");
    std::error_code ec;
    if (output != "-" && file != "-" && std::filesystem::equivalent(file, output, ec)) {
        return usage_error("decompile",
                           "output '" + output + "' is the input itself; refusing to overwrite it");
    }
    const mode_t mode = default_file_mode();

    std::string err;
    const auto bytes = read_bytes(file, max, err);
    if (!bytes) {
        std::cerr << "hsfanim decompile: cannot read '" << diag::printable(file) << "': " << err << '\n';
        return exit_io;
    }
    rt::Error error;
    const auto program = rt::Program::open(bytes->data(), bytes->size(), &error);
    if (!program) return refuse(file, std::string(error.message) + " [" + rt::to_string(error.code) + "]");
    std::string why;
    const auto raised = raise::raise_xml(*program, &why);
    if (!raised) return refuse(file, "XML cannot reproduce it exactly: " + why);
    if (auto bad = differs(*raised, *bytes)) return refuse(file, "XML cannot reproduce it exactly: " + *bad);
    if (raised->decoded_tracks != 0) {
        std::cerr << "hsfanim decompile: " << diag::printable(file) << ": note: " << raised->decoded_tracks
                  << (raised->decoded_tracks == 1 ? " quantized track is written with its"
                                                  : " quantized tracks are written with their")
                  << " decoded values; the XML compiles to exact tracks (compile it with --quantize to "
                     "quantize them again)\n";
    }
    const std::string& xml = raised->xml;

    if (output == "-") {
        std::cout << xml << std::flush;
        if (!std::cout) {
            std::cerr << "hsfanim decompile: cannot write to standard output\n";
            return exit_io;
        }
        return exit_ok;
    }
    const std::span<const std::uint8_t> text(reinterpret_cast<const std::uint8_t*>(xml.data()), xml.size());
    if (auto failed = write_file_atomically(output, text, mode)) {
        std::cerr << "hsfanim decompile: cannot write '" << diag::printable(output) << "': " << *failed
                  << '\n';
        return exit_io;
    }
    return exit_ok;
}

}  // namespace hsfanim::tool
