// Fuzz target: the keyframe item parser on raw bytes, as if they were the
// content of an interpolator, of a Timeline and of a Modifiers attribute;
// plus the stand-alone number parsers.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.h"
#include "hsfanim/model/item_parser.h"

namespace {

namespace model = hsfanim::model;
namespace diag = hsfanim::diag;

constexpr int kInterpKinds = 13;  // InterpKind::pos .. instance_create

void check_modifiers(const model::Modifiers& m, std::size_t size) {
    HSFANIM_FUZZ_CHECK(m.token_count <= model::Modifiers::max_tokens);
    for (std::size_t i = 0; i < m.token_count; ++i) HSFANIM_FUZZ_CHECK(m.tokens[i].at < size);
    HSFANIM_FUZZ_CHECK(std::isfinite(m.tension) && std::isfinite(m.continuity) && std::isfinite(m.bias));
    if (m.axis) {
        for (double v : *m.axis) HSFANIM_FUZZ_CHECK(std::isfinite(v));
    }
}

void parse_items(const diag::SourcePtr& source, std::size_t size, model::InterpKind kind) {
    diag::DiagnosticSink sink;
    model::ItemParser parser(source, sink);
    const auto end = static_cast<diag::Offset>(size);

    model::Interpolator ip;
    ip.kind = kind;
    parser.keys(0, end, "/fuzz", ip);
    for (double v : ip.numbers) HSFANIM_FUZZ_CHECK(std::isfinite(v));
    diag::Offset previous_end = 0;
    for (const model::Key& k : ip.keys) {
        HSFANIM_FUZZ_CHECK(k.at < k.end);
        HSFANIM_FUZZ_CHECK(k.end <= size);
        HSFANIM_FUZZ_CHECK(k.at >= previous_end);  // items do not overlap, in order
        previous_end = k.end;
        HSFANIM_FUZZ_CHECK(std::size_t{k.first} + k.count <= ip.numbers.size());
        if (k.has_text) HSFANIM_FUZZ_CHECK(ip.text_at_of(k) <= size);
        check_modifiers(ip.modifiers_of(k), size);
    }

    model::Timeline t;
    parser.timeline(0, end, "/fuzz", t);
    for (const model::TimelineEntry& e : t.entries) {
        HSFANIM_FUZZ_CHECK(e.at < size);
        check_modifiers(t.modifiers_of(e), size);
    }

    model::Modifiers m;
    parser.modifiers(0, end, "/fuzz/@Modifiers", m);
    check_modifiers(m, size);

    sink.finish();
    hsfanim::fuzz::check_diagnostics(sink, size);
}

void parse_numbers(std::string_view text) {
    if (const auto v = model::parse_number(text)) HSFANIM_FUZZ_CHECK(std::isfinite(*v));
    if (const auto i = model::parse_integer(text)) {
        // An integer is also a number, with the same value when it is exact in a double.
        HSFANIM_FUZZ_CHECK(!text.empty());
        if (*i > -(std::int64_t{1} << 53) && *i < (std::int64_t{1} << 53)) {
            const auto v = model::parse_number(text);
            HSFANIM_FUZZ_CHECK(v && *v == static_cast<double>(*i));
        }
    }
    std::vector<double> list;
    if (model::parse_number_list(text, list)) {
        for (double v : list) HSFANIM_FUZZ_CHECK(std::isfinite(v));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    parse_numbers(bytes);
    // The first byte picks the interpolator kind, so every kind sees every shape of content;
    // the whole input is still parsed as the source text.
    const auto kind = static_cast<model::InterpKind>(size > 0 ? data[0] % kInterpKinds : 0);
    auto source = std::make_shared<const diag::SourceFile>("fuzz.xml", std::string(bytes));
    parse_items(source, size, kind);
    return 0;
}
