// Linting and compiling in process (issue 7, targets 1 and 4) against the
// peer both are measured by: libxml2's streaming XSD validation of the same
// bytes, as `xmllint --stream --noout --schema schema/hsfanim.xsd` runs it
// (an xmlTextReader validating against the XSD, read to the end).
//   - lint/LABEL: model::load (well-formedness, the XSD and the model in one
//     pass, the keys judged and freed as they are read: check::StreamedKeys)
//     then check::check, what `hsfanim lint` does per file.
//   - compile/LABEL: the same, then check::resolve and lower::lower, what
//     `hsfanim compile` does per file, short of writing it.
//   - lint_peer_xmlreader/LABEL: the peer.
//   - schema_compile: compiling the embedded XSD, what model::initialize
//     does once at start-up (reliability.md §7 E.2: under 50 ms), with the
//     same libxml2 calls.
// Each iteration starts from the bytes in memory; bytes_per_second compares them.
#include <benchmark/benchmark.h>
#include <libxml/xmlreader.h>
#include <libxml/xmlschemas.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "failure.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/check/streamed_keys.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/schema/xsd.h"
#include "inputs.h"

namespace hsfanim::bench {
namespace {

std::string read_text(const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    return std::string(bytes.begin(), bytes.end());
}

void finish(benchmark::State& state, std::size_t bytes) {
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
    state.counters["file_bytes"] = static_cast<double>(bytes);
}

// What lint does per file (with `streamed`, as `hsfanim lint` does; without,
// as compile does): the document, when it lints without an error; otherwise
// fails the benchmark.
std::optional<model::Document> lint_clean(benchmark::State& state, const std::string& text, const std::string& path,
                                          diag::DiagnosticSink& sink, check::StreamedKeys* streamed = nullptr) {
    model::LoadOptions load;
    load.key_consumer = streamed;
    check::CheckOptions options;
    options.streamed = streamed;
    auto doc = model::load(text, path, load, sink);
    if (!doc || !check::check(*doc, options, sink) || sink.has_errors()) {
        fail(state, "the input does not lint clean");
        return std::nullopt;
    }
    return doc;
}

void lint(benchmark::State& state, const std::string& path) {
    const std::string text = read_text(path);
    for (auto _ : state) {
        diag::DiagnosticSink sink;
        check::StreamedKeys streamed;
        auto doc = lint_clean(state, text, path, sink, &streamed);
        if (!doc) break;
        benchmark::DoNotOptimize(doc);
    }
    finish(state, text.size());
}

void compile(benchmark::State& state, const std::string& path) {
    const std::string text = read_text(path);
    for (auto _ : state) {
        diag::DiagnosticSink sink;
        auto doc = lint_clean(state, text, path, sink);
        if (!doc) break;
        auto bytes = lower::lower(*doc, check::resolve(*doc), lower::LowerOptions{}, sink);
        if (!bytes) {
            fail(state, "the input does not lower");
            break;
        }
        benchmark::DoNotOptimize(bytes->data());
    }
    finish(state, text.size());
}

// xmllint's streamFile() with --stream --noout --schema: its default parser
// options, and the schema parsed anew for each document, as there. The
// schema is parsed from memory (and set with xmlTextReaderSetSchema rather
// than xmlTextReaderSchemaValidate, which takes a path) because
// model::initialize has turned libxml2's loading of files off for good.
void xmlreader_xsd(benchmark::State& state, const std::string& path) {
    const std::string text = read_text(path);
    const std::string xsd = read_text(HSFANIM_BENCH_XSD);
    for (auto _ : state) {
        xmlSchemaParserCtxtPtr parser = xmlSchemaNewMemParserCtxt(xsd.data(), static_cast<int>(xsd.size()));
        xmlSchemaPtr schema = parser != nullptr ? xmlSchemaParse(parser) : nullptr;
        xmlSchemaFreeParserCtxt(parser);
        xmlTextReaderPtr reader = xmlReaderForMemory(text.data(), static_cast<int>(text.size()), path.c_str(),
                                                     nullptr, XML_PARSE_COMPACT | XML_PARSE_BIG_LINES);
        if (schema == nullptr || reader == nullptr || xmlTextReaderSetSchema(reader, schema) != 0) {
            xmlFreeTextReader(reader);
            xmlSchemaFree(schema);
            fail(state, "libxml2 cannot validate against " HSFANIM_BENCH_XSD);
            break;
        }
        int ret = 0;
        while ((ret = xmlTextReaderRead(reader)) == 1) {
        }
        const bool valid = ret == 0 && xmlTextReaderIsValid(reader) == 1;
        xmlFreeTextReader(reader);
        xmlSchemaFree(schema);
        if (!valid) {
            fail(state, "libxml2 finds the input invalid");
            break;
        }
    }
    finish(state, text.size());
}

void schema_compile(benchmark::State& state) {
    const std::string_view xsd = schema::xsd();
    for (auto _ : state) {
        xmlSchemaParserCtxtPtr parser = xmlSchemaNewMemParserCtxt(xsd.data(), static_cast<int>(xsd.size()));
        xmlSchemaPtr schema = parser != nullptr ? xmlSchemaParse(parser) : nullptr;
        xmlSchemaFreeParserCtxt(parser);
        if (schema == nullptr) {
            fail(state, "the embedded schema does not compile");
            break;
        }
        xmlSchemaFree(schema);
    }
    state.counters["xsd_bytes"] = static_cast<double>(xsd.size());
}

}  // namespace

void register_lint_benchmarks(const Inputs& inputs) {
    if (inputs.xml.empty()) return;
    diag::DiagnosticSink sink;
    if (!model::initialize(model::LoadOptions{}, sink)) throw std::runtime_error("the embedded schema does not compile");
    benchmark::RegisterBenchmark("schema_compile", schema_compile)->Unit(benchmark::kMillisecond)->UseRealTime();
    for (const Inputs::Xml& x : inputs.xml) {
        benchmark::RegisterBenchmark(("lint/" + x.label).c_str(), lint, x.path)->Unit(benchmark::kMillisecond)->UseRealTime();
        benchmark::RegisterBenchmark(("compile/" + x.label).c_str(), compile, x.path)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("lint_peer_xmlreader/" + x.label).c_str(), xmlreader_xsd, x.path)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

}  // namespace hsfanim::bench
