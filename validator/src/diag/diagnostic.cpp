#include "hsfanim/diag/diagnostic.h"

#include <fmt/args.h>
#include <fmt/format.h>

#include <array>

namespace hsfanim::diag {
namespace {

constexpr std::array kCatalogue = {
#define HSFANIM_DIAG(id, phase, severity, message, summary, explanation) \
    CodeInfo{Code::id, #id, Phase::phase, Severity::severity, message, summary, explanation},
#include "hsfanim/diag/catalogue.def"
#undef HSFANIM_DIAG
};

}  // namespace

std::span<const CodeInfo> catalogue() { return kCatalogue; }

const CodeInfo& info(Code code) { return kCatalogue[static_cast<std::size_t>(code)]; }

const CodeInfo* find_code(std::string_view id) {
    for (const CodeInfo& c : kCatalogue) {
        if (c.id == id) return &c;
    }
    return nullptr;
}

std::string_view to_string(Severity s) {
    switch (s) {
        case Severity::note: return "note";
        case Severity::warning: return "warning";
        case Severity::error: return "error";
    }
    return "error";
}

std::string_view to_string(Phase p) {
    switch (p) {
        case Phase::io: return "io";
        case Phase::xml: return "xml";
        case Phase::schema: return "schema";
        case Phase::semantic: return "semantic";
        case Phase::limit: return "limit";
        case Phase::hoops: return "hoops";
        case Phase::internal: return "internal";
    }
    return "internal";
}

std::string format_message(std::string_view templ, std::span<const std::string> args) {
    fmt::dynamic_format_arg_store<fmt::format_context> store;
    for (const std::string& a : args) store.push_back(a);
    try {
        return fmt::vformat(templ, store);
    } catch (const fmt::format_error&) {
        // A template/argument mismatch is a bug in a check; keep the text visible.
        std::string out(templ);
        out += " <?>";
        return out;
    }
}

}  // namespace hsfanim::diag
