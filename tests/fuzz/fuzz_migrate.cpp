// Fuzz target: hsfanim migrate on raw bytes (the HOOPS dialect tokenizer,
// HSF block search, the rewrite and the writer). Checks: no crash or hang,
// output bounded by the input, every diagnostic location inside the text it
// names, and whatever migrates is well-formed XML that the loader reads.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "hsfanim/hoops/migrate.h"
#include "hsfanim/model/load.h"

namespace {

namespace diag = hsfanim::diag;

void check_inside(const diag::Location& where, std::size_t input_size) {
    if (!where.known) return;
    HSFANIM_FUZZ_CHECK(where.source != nullptr);
    HSFANIM_FUZZ_CHECK(where.offset <= where.source->text().size());
    HSFANIM_FUZZ_CHECK(where.source->text().size() <= input_size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    hsfanim::hoops::MigrateOptions options;
    options.dialect.max_depth = 24;  // lowered so that the fuzzer reaches the limit
    options.dialect.max_tokens = 4096;
    diag::DiagnosticSink sink;
    const auto m = hsfanim::hoops::migrate(bytes, "fuzz", options, sink);
    sink.finish();
    for (const diag::Diagnostic& d : sink.diagnostics()) {
        check_inside(d.location, size);
        for (const diag::Note& n : d.notes) check_inside(n.location, size);
    }
    if (!m) {
        HSFANIM_FUZZ_CHECK(sink.has_errors());
        return 0;
    }
    HSFANIM_FUZZ_CHECK(!sink.has_errors());
    // Indentation (2 per level, at most 24 levels) and end tags bound the growth.
    HSFANIM_FUZZ_CHECK(m->xml.size() <= 64 * size + 4096);
    hsfanim::model::LoadOptions load;
    load.validate_schema = false;
    diag::DiagnosticSink xml_sink;
    const auto doc = hsfanim::model::load(m->xml, "migrated", load, xml_sink);
    if (!doc) {
        std::fprintf(stderr, "migrated XML does not load:\n%s\n", m->xml.c_str());
        for (const diag::Diagnostic& d : xml_sink.diagnostics()) std::fprintf(stderr, "%s\n", d.message.c_str());
    }
    HSFANIM_FUZZ_CHECK(doc.has_value() || xml_sink.saw_phase(diag::Phase::limit));
    return 0;
}
