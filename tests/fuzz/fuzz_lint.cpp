// Fuzz target: bytes -> model::load (precheck, libxml2 SAX + XSD, model) ->
// check::check -> the text, JSON and SARIF renderers. What lint does to a
// file, minus the file system. The JSON and SARIF reports must be JSON
// (json_wellformed.h: the whole grammar, UTF-8 included, the verdicts of
// nlohmann::json::accept at a fraction of its cost).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "json_wellformed.h"
#include "hsfanim/check/check.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/model/load.h"

namespace {

using hsfanim::diag::Code;
using hsfanim::diag::Offset;
namespace model = hsfanim::model;

model::LoadOptions load_options() {
    model::LoadOptions o;
    // Lower than lint's defaults so that the fuzzer reaches the limit paths
    // with inputs of a few KB (libFuzzer's default -max_len is 4096).
    o.max_depth = 24;
    o.max_file_size = std::size_t{1} << 20;
    return o;
}

void check_offset(Offset at, std::size_t size) {
    HSFANIM_FUZZ_CHECK(at <= size);
}

template <class T>
void check_attr(const model::Attr<T>& a, std::size_t size) {
    if (!a.present) return;
    check_offset(a.name_at, size);
    check_offset(a.value_at, size);
}

void check_modifiers(const model::Modifiers& m, std::size_t size) {
    HSFANIM_FUZZ_CHECK(m.token_count <= model::Modifiers::max_tokens);
    for (std::size_t i = 0; i < m.token_count; ++i) HSFANIM_FUZZ_CHECK(m.tokens[i].at < size);
}

void check_interpolator(const model::Interpolator& ip, std::size_t size) {
    HSFANIM_FUZZ_CHECK(ip.at < size);
    check_attr(ip.modifiers_attr, size);
    check_modifiers(ip.modifiers, size);
    for (const model::Key& k : ip.keys) {
        HSFANIM_FUZZ_CHECK(k.at < k.end);
        HSFANIM_FUZZ_CHECK(k.end <= size);
        HSFANIM_FUZZ_CHECK(std::size_t{k.first} + k.count <= ip.numbers.size());
        if (k.has_text) check_offset(ip.text_at_of(k), size);
        check_modifiers(ip.modifiers_of(k), size);
    }
}

void check_animation(const model::Animation& a, std::size_t size, int depth) {
    HSFANIM_FUZZ_CHECK(a.at < size);
    HSFANIM_FUZZ_CHECK(depth <= 64);
    check_attr(a.name, size);
    check_attr(a.target, size);
    for (const model::Timeline& t : a.timelines) {
        HSFANIM_FUZZ_CHECK(t.at < size);
        check_modifiers(t.modifiers, size);
        for (const model::TimelineEntry& e : t.entries) {
            HSFANIM_FUZZ_CHECK(e.at < size);
            check_modifiers(t.modifiers_of(e), size);
        }
    }
    for (const model::Interpolator& ip : a.interpolators) check_interpolator(ip, size);
    for (const model::Animation& c : a.children) check_animation(c, size, depth + 1);
}

void check_document(const model::Document& doc, std::size_t size) {
    HSFANIM_FUZZ_CHECK(doc.source != nullptr && doc.source->text().size() == size);
    HSFANIM_FUZZ_CHECK(!doc.root_name.empty());
    HSFANIM_FUZZ_CHECK(doc.root_at < size);
    const model::Animdef& d = doc.animdef;
    check_attr(d.name, size);
    check_attr(d.file, size);
    for (const model::TargetObject& t : d.target_objects) {
        HSFANIM_FUZZ_CHECK(t.at < size);
        check_attr(t.pivot, size);
        for (const model::SubTarget& s : t.sub_targets) HSFANIM_FUZZ_CHECK(s.at < size);
        for (const model::Animation& a : t.animations) check_animation(a, size, 1);
    }
    for (const model::Animation& a : d.animations) check_animation(a, size, 1);
    for (const model::Sensor& s : d.sensors) {
        HSFANIM_FUZZ_CHECK(s.at < size);
        for (const model::Condition& c : s.conditions) HSFANIM_FUZZ_CHECK(c.at < size);
        for (const model::Action& c : s.actions) HSFANIM_FUZZ_CHECK(c.at < size);
    }
    for (const model::Stray& s : doc.strays) HSFANIM_FUZZ_CHECK(s.at <= size);
}

bool saw(const hsfanim::diag::DiagnosticSink& sink, Code code) {
    for (const auto& d : sink.diagnostics()) {
        if (d.code == code) return true;
    }
    return false;
}

void render_all(const hsfanim::diag::DiagnosticSink& sink) {
    std::ostringstream text;
    for (const auto& d : sink.diagnostics()) {
        hsfanim::diag::render_text(text, d, {.color = false, .show_source = true});
    }
    HSFANIM_FUZZ_CHECK(hsfanim::fuzz::printable_output(text.str()));
    hsfanim::diag::FileReport report{"fuzz.xml",    sink.diagnostics(), sink.dropped(),
                                     sink.errors(), sink.warnings(),    sink.notes()};
    const std::string json = hsfanim::diag::render_json({&report, 1});
    HSFANIM_FUZZ_CHECK(hsfanim::fuzz::json_wellformed(json));
    const std::string sarif = hsfanim::diag::render_sarif({&report, 1}, "0.0.0-fuzz");
    HSFANIM_FUZZ_CHECK(hsfanim::fuzz::json_wellformed(sarif));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // Compile the embedded schema once, as lint does on its main thread.
    hsfanim::diag::DiagnosticSink sink;
    HSFANIM_FUZZ_CHECK(model::initialize(load_options(), sink));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    static const model::LoadOptions options = load_options();

    // A small cap exercises the folding and dropping paths too.
    hsfanim::diag::SinkOptions sink_options;
    sink_options.max_issues = 50;
    hsfanim::diag::DiagnosticSink sink(sink_options);

    bool checked_ok = false;
    const auto doc = model::load(bytes, "fuzz.xml", options, sink);
    std::size_t errors_before_check = 0;
    if (doc) {
        check_document(*doc, size);
        errors_before_check = sink.errors();
        checked_ok = hsfanim::check::check(*doc, {.hoops = (size & 1U) != 0}, sink);
    } else {
        // A refused document always says why.
        HSFANIM_FUZZ_CHECK(sink.has_errors());
    }
    sink.finish();
    hsfanim::fuzz::check_diagnostics(sink, size);
    // lint's verdict is "valid" exactly when the sink has no error: an
    // internal error must never leave it empty, nor pass the checks.
    if (saw(sink, Code::INTERNAL_ERROR)) {
        HSFANIM_FUZZ_CHECK(sink.has_errors());
    }
    // check() says "no error from the checks" exactly when the sink's error count did not move.
    if (doc) HSFANIM_FUZZ_CHECK(checked_ok == (sink.errors() == errors_before_check));
    render_all(sink);
    return 0;
}
