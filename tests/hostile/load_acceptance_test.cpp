// What model::load accepts, from the hostile side (reliability.md §7 A.8 and
// A.9), through the public API only: a schema that does not compile is an
// internal error and never leads to validation with a NULL schema (which
// would follow the instance's own xsi:*SchemaLocation hints); a stopped parse
// is not a document; a request libxml2 made to the external-entity loader
// and that was refused is a failure of its own, whatever libxml2 makes of
// the refusal (for a refused entity it reports nothing, reliability.md §1.2).
//
// Loader requests are counted by wrapping libxml2's process-wide loader
// (model::initialize installs the refusing one first), so a request shows
// here whether or not the product notices it.
#include <doctest/doctest.h>
#include <libxml/parserInternals.h>

#include <string>

#include "hsfanim/model/load.h"

namespace hsfanim {
namespace {

int g_requests = 0;
std::string g_last_url;
xmlExternalEntityLoader g_product_loader = nullptr;

xmlParserInputPtr counting_loader(const char* url, const char* id, xmlParserCtxtPtr ctxt) {
    ++g_requests;
    g_last_url = url != nullptr ? url : "";
    return g_product_loader(url, id, ctxt);
}

// Counts the loader requests made while it lives; the product's loader still answers them.
class LoaderCount {
public:
    LoaderCount() {
        diag::DiagnosticSink sink;
        REQUIRE(model::initialize(model::LoadOptions{}, sink));  // installs the product's loader
        g_product_loader = xmlGetExternalEntityLoader();
        REQUIRE((g_product_loader != nullptr && g_product_loader != &counting_loader));
        g_requests = 0;
        g_last_url.clear();
        xmlSetExternalEntityLoader(&counting_loader);
    }
    LoaderCount(const LoaderCount&) = delete;
    LoaderCount& operator=(const LoaderCount&) = delete;
    ~LoaderCount() { xmlSetExternalEntityLoader(g_product_loader); }
    [[nodiscard]] int requests() const { return g_requests; }
};

bool only_internal_errors(const diag::DiagnosticSink& sink) {
    if (sink.diagnostics().empty()) return false;
    for (const diag::Diagnostic& d : sink.diagnostics())
        if (d.code != diag::Code::INTERNAL_ERROR) return false;
    return true;
}

constexpr const char* kXsi = "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"";

// A schema that does not compile: a type of an undeclared namespace prefix.
constexpr const char* kBrokenXsd =
    "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\"><xs:element name=\"Animdef\" "
    "type=\"nope:Type\"/></xs:schema>";

TEST_CASE("load: a schema that does not compile never validates, not even with the instance's hints") {
    LoaderCount count;
    model::LoadOptions options;
    options.schema_override = kBrokenXsd;
    const std::string hints[] = {
        std::string("<Animdef ") + kXsi + " xsi:noNamespaceSchemaLocation=\"http://127.0.0.1:9/s.xsd\"/>",
        std::string("<Animdef ") + kXsi + " xsi:schemaLocation=\"urn:x file:///etc/hostname\"/>",
        "<Animdef/>",
    };
    for (const std::string& xml : hints) {
        CAPTURE(xml);
        diag::DiagnosticSink sink;
        CHECK_FALSE(model::load(xml, "t.xml", options, sink));
        CHECK(only_internal_errors(sink));
        // With a NULL schema libxml2 would have asked the loader for the hint (§1.2).
        CHECK(count.requests() == 0);
    }
    diag::DiagnosticSink init;
    CHECK_FALSE(model::initialize(options, init));
    CHECK(only_internal_errors(init));
}

TEST_CASE("load: with the embedded schema the instance's schema hints are ignored") {
    LoaderCount count;
    diag::DiagnosticSink sink;
    const std::string xml =
        std::string("<Animdef ") + kXsi +
        " xsi:schemaLocation=\"urn:x http://127.0.0.1:9/a.xsd\" xsi:noNamespaceSchemaLocation=\"file:///etc/hostname\"/>";
    CHECK(model::load(xml, "t.xml", model::LoadOptions{}, sink));
    CHECK_FALSE(sink.has_errors());
    CHECK(count.requests() == 0);
}

TEST_CASE("load: a stopped parse is not a document") {
    // A DOCTYPE stops the parse before the root: libxml2 then has a document
    // with no root, wellFormed 1 and errNo 111 (XML_ERR_USER_STOP), which
    // "doc && wellFormed" would accept.
    LoaderCount count;
    for (const char* xml : {"<!DOCTYPE Animdef><Animdef/>",
                            "<!DOCTYPE Animdef SYSTEM \"http://127.0.0.1:9/a.dtd\"><Animdef/>",
                            "<?xml version=\"1.0\"?>\n<!DOCTYPE a [<!ENTITY e SYSTEM \"file:///etc/hostname\">]><a>&e;</a>"}) {
        CAPTURE(xml);
        diag::DiagnosticSink sink;
        CHECK_FALSE(model::load(xml, "t.xml", model::LoadOptions{}, sink));
        REQUIRE(sink.diagnostics().size() == 1);
        CHECK(sink.diagnostics()[0].code == diag::Code::XML_DOCTYPE);
    }
    // A depth limit stops it inside the root, after the root was seen.
    diag::DiagnosticSink sink;
    model::LoadOptions shallow;
    shallow.max_depth = 2;
    CHECK_FALSE(model::load("<Animdef><Animation><Animation/></Animation></Animdef>", "t.xml", shallow, sink));
    CHECK(sink.has_errors());
    CHECK(count.requests() == 0);
}

TEST_CASE("load: a refused loader request fails the schema, whatever libxml2 says of it") {
    // The verdict comes from the loader's own count (the message names the
    // refused URL), not from libxml2's error for it: libxml2 is silent about
    // some refusals (a refused entity, §1.2), and an XSD compiled without a
    // part it names is not the schema written. Documents cannot ask at all:
    // a DOCTYPE stops the parse first (above), and the instance's schema
    // hints are ignored (the first two cases).
    LoaderCount count;
    for (const char* location : {"file:///etc/hostname", "http://127.0.0.1:9/other.xsd"}) {
        CAPTURE(location);
        model::LoadOptions options;
        options.schema_override =
            std::string("<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">"
                        "<xs:import namespace=\"urn:other\" schemaLocation=\"") +
            location + "\"/><xs:element name=\"Animdef\"/></xs:schema>";
        const int before = count.requests();
        diag::DiagnosticSink init;
        CHECK_FALSE(model::initialize(options, init));
        CHECK(count.requests() == before + 1);
        CHECK(g_last_url == location);
        CHECK(only_internal_errors(init));
        CHECK(init.diagnostics()[0].message ==
              std::string("internal error: the schema does not compile: it asks to load '") + location +
                  "', which is refused");
        diag::DiagnosticSink sink;
        CHECK_FALSE(model::load("<Animdef/>", "t.xml", options, sink));
        CHECK(only_internal_errors(sink));
    }
}

}  // namespace
}  // namespace hsfanim
