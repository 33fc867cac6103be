// load(): the checks that come before any parsing (size, binary data,
// encoding), the one-time libxml2 set-up, and file reading with a size cap.
// See reliability.md §1.9 for why each step is here.
#include "hsfanim/model/load.h"

#include <fcntl.h>
#include <libxml/catalog.h>
#include <libxml/parser.h>
#include <libxml/xmlschemas.h>
#include <libxml/xmlschemastypes.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "hsfanim/schema/xsd.h"
#include "xml_reader.h"

namespace hsfanim::model {
namespace {

using diag::Code;
using diag::Location;

// libxml2 must never open anything: no DTD, entity, schema or catalog file,
// no URL. DOCTYPE is refused before any of these could be asked for; this
// loader is the second wall. A refusal is counted, per thread, because
// libxml2 carries on without a word for some of them (a refused entity,
// reliability.md §1.2): whatever it built after a refused request is not
// what the input says. The URL is kept for the message in a fixed buffer:
// this runs inside libxml2, where nothing may throw (bad_alloc).
thread_local unsigned long t_loader_requests = 0;
thread_local char t_last_request[256];
xmlParserInputPtr refuse_external(const char* url, const char*, xmlParserCtxtPtr) {
    ++t_loader_requests;
    std::snprintf(t_last_request, sizeof t_last_request, "%s", url != nullptr ? url : "");
    return nullptr;
}

struct SchemaCache {
    SchemaCache() = default;
    SchemaCache(const SchemaCache&) = delete;
    SchemaCache& operator=(const SchemaCache&) = delete;
    ~SchemaCache() {
        for (auto& [text, schema] : compiled) xmlSchemaFree(schema);  // null-safe
    }

    std::mutex mutex;
    std::map<std::string, xmlSchemaPtr, std::less<>> compiled;  // XSD text -> schema (null: failed)
    std::map<std::string, std::string, std::less<>> errors;
};

SchemaCache& cache() {
    static SchemaCache c;
    return c;
}

void collect_schema_error(void* ud, xmlErrorPtr e) {
    if (e != nullptr && e->message != nullptr && e->level >= XML_ERR_ERROR) {
        auto* out = static_cast<std::string*>(ud);
        if (out->empty()) *out = e->message;
    }
}

// Every libxml2 allocation goes through these, over whatever allocator was
// installed before (the system's, or a test's): a failed one is counted, per
// thread, so that read_xml() and schema_for() never trust a result that
// libxml2 produced after running out of memory (it does not always say so).
thread_local unsigned long t_allocation_failures = 0;
xmlFreeFunc base_free = nullptr;
xmlMallocFunc base_malloc = nullptr;
xmlMallocFunc base_malloc_atomic = nullptr;
xmlReallocFunc base_realloc = nullptr;
xmlStrdupFunc base_strdup = nullptr;

template <class T>
T* counted(T* p) {
    if (p == nullptr) ++t_allocation_failures;
    return p;
}
void* counted_malloc(std::size_t n) { return counted(base_malloc(n)); }
void* counted_malloc_atomic(std::size_t n) { return counted(base_malloc_atomic(n)); }
void* counted_realloc(void* p, std::size_t n) { return counted(base_realloc(p, n)); }
char* counted_strdup(const char* s) { return counted(base_strdup(s)); }

void init_libxml() {
    static std::once_flag once;
    std::call_once(once, [] {
        // Before xmlInitParser, which allocates with the hooks it finds.
        xmlGcMemGet(&base_free, &base_malloc, &base_malloc_atomic, &base_realloc, &base_strdup);
        xmlGcMemSetup(base_free, &counted_malloc, &counted_malloc_atomic, &counted_realloc, &counted_strdup);
        xmlInitParser();
        xmlSchemaInitTypes();  // lazily and racily initialised by 2.9.14 otherwise
        xmlCatalogSetDefaults(XML_CATA_ALLOW_NONE);
        xmlSetExternalEntityLoader(&refuse_external);
    });
}

// Returns the compiled schema for `xsd`, compiling it on first use.
xmlSchemaPtr schema_for(std::string_view xsd, std::string* error) {
    init_libxml();
    SchemaCache& c = cache();
    std::lock_guard lock(c.mutex);
    if (auto it = c.compiled.find(xsd); it != c.compiled.end()) {
        if (it->second == nullptr) *error = c.errors[std::string(xsd)];
        return it->second;
    }
    std::string message;
    xmlSchemaPtr schema = nullptr;
    const unsigned long failures = libxml_allocation_failures();
    const unsigned long requests = t_loader_requests;
    if (xmlSchemaParserCtxtPtr pc = xmlSchemaNewMemParserCtxt(xsd.data(), static_cast<int>(xsd.size()))) {
        xmlSchemaSetParserStructuredErrors(pc, &collect_schema_error, &message);
        schema = xmlSchemaParse(pc);
        xmlSchemaFreeParserCtxt(pc);
    }
    if (libxml_allocation_failures() != failures) {  // a schema built after one may be incomplete
        xmlSchemaFree(schema);
        schema = nullptr;
        message = "out of memory in libxml2";
    } else if (t_loader_requests != requests) {  // compiled without what it names
        xmlSchemaFree(schema);
        schema = nullptr;
        message = std::string("it asks to load '") + t_last_request + "', which is refused";
    }
    if (schema == nullptr && message.empty()) message = "xmlSchemaParse failed";
    while (!message.empty() && message.back() == '\n') message.pop_back();
    c.compiled.emplace(std::string(xsd), schema);
    if (schema == nullptr) {
        c.errors[std::string(xsd)] = message;
        *error = message;
    }
    return schema;
}

std::string_view schema_text(const LoadOptions& options) {
    return options.schema_override.empty() ? schema::xsd() : std::string_view(options.schema_override);
}

bool istarts_with(std::string_view s, std::string_view prefix) {
    if (s.size() < prefix.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        const char a = static_cast<char>(s[i] | 0x20);
        if (a != prefix[i]) return false;
    }
    return true;
}

// The encoding named by the XML declaration, or empty.
std::string_view declared_encoding(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    if (text.substr(0, 5) != "<?xml") return {};
    const std::size_t close = text.find("?>");
    const std::string_view decl = text.substr(0, close);
    const std::size_t e = decl.find("encoding");
    if (e == std::string_view::npos) return {};
    std::size_t i = decl.find_first_of("\"'", e);
    if (i == std::string_view::npos) return {};
    const char q = decl[i++];
    const std::size_t j = decl.find(q, i);
    if (j == std::string_view::npos) return {};
    return decl.substr(i, j - i);
}

// Refuses what is not UTF-8 XML text before libxml2 sees it.
bool precheck(const diag::SourcePtr& src, const LoadOptions& options, diag::DiagnosticSink& sink) {
    const std::string_view t = src->text();
    if (t.size() > options.max_file_size) {
        sink.report(Code::LIMIT_FILE_SIZE, Location::file(src),
                    {std::to_string(t.size()), std::to_string(options.max_file_size)});
        return false;
    }
    if (t.size() >= 2 && static_cast<unsigned char>(t[0]) == 0x1F && static_cast<unsigned char>(t[1]) == 0x8B) {
        sink.report(Code::IO_NOT_TEXT, Location::file(src), {"gzip-compressed data"});
        return false;
    }
    if (t.size() >= 8 && t.substr(4, 4) == "HSFA") {
        sink.report(Code::IO_NOT_TEXT, Location::file(src), {"a compiled .hsfa file"});
        return false;
    }
    if (t.size() >= 2 && ((t[0] == '\xFE' && t[1] == '\xFF') || (t[0] == '\xFF' && t[1] == '\xFE'))) {
        sink.report(Code::XML_ENCODING, Location::at(src, 0), {"UTF-16"});
        return false;
    }
    const std::string_view head = t.substr(0, 4096);
    if (head.find('\0') != std::string_view::npos) {
        sink.report(Code::IO_NOT_TEXT, Location::file(src), {"binary data"});
        return false;
    }
    const std::string_view enc = declared_encoding(t);
    if (!enc.empty() && !istarts_with(enc, "utf-8") && !istarts_with(enc, "utf8") &&
        !istarts_with(enc, "us-ascii") && !istarts_with(enc, "ascii")) {
        const std::size_t at = t.find(enc);
        sink.report(Code::XML_ENCODING, Location::at(src, static_cast<diag::Offset>(at)), {std::string(enc)});
        return false;
    }
    return true;
}

// On a parse failure: does the text look like HOOPS's own XML dialect
// (reference §1.1: unquoted integer attributes such as `Loop = 0`)? Returns
// the offset of the first unquoted attribute value inside a start tag.
std::optional<diag::Offset> hoops_dialect_hint(std::string_view t) {
    bool in_tag = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (!in_tag) {
            in_tag = c == '<' && i + 1 < t.size() && t[i + 1] != '?' && t[i + 1] != '!' && t[i + 1] != '/';
            continue;
        }
        if (c == '>') {
            in_tag = false;
        } else if (c == '"' || c == '\'') {
            const std::size_t close = t.find(c, i + 1);
            if (close == std::string_view::npos) return std::nullopt;
            i = close;
        } else if (c == '=') {
            std::size_t j = i + 1;
            while (j < t.size() && (t[j] == ' ' || t[j] == '\t')) ++j;
            if (j < t.size() && t[j] != '"' && t[j] != '\'') return static_cast<diag::Offset>(j);
        }
    }
    return std::nullopt;
}

// A large buffer not yet touched: ask for transparent huge pages (where the
// system leaves them to madvise), so that filling it takes one page fault
// per 2 MiB instead of one per 4 KiB. Page faults were a quarter of the
// time of linting a large file (perf). Advice only: failure changes nothing.
void advise_huge_pages(char* data, std::size_t size) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + size) & ~(kHuge - 1);
    if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// Reads all of `fd` up to `cap` + 1 bytes (so that "too large" is detectable),
// straight into `out`: its capacity (reserved by the caller when the size is
// known) is filled first, and it grows only when the input is longer.
bool read_all(int fd, std::size_t cap, std::string& out, int& err) {
    constexpr std::size_t kChunk = std::size_t{1} << 16;
    out.clear();
    while (out.size() <= cap) {
        const std::size_t have = out.size();
        const std::size_t room = out.capacity() - have;
        const std::size_t want = room != 0 ? room : kChunk;
        const std::size_t left = cap - have;  // the loop's condition: have <= cap
        out.resize(have + (want <= left ? want : left + 1));
        const ssize_t n = ::read(fd, out.data() + have, out.size() - have);
        if (n < 0) {
            out.resize(have);
            if (errno == EINTR) continue;
            err = errno;
            return false;
        }
        out.resize(have + static_cast<std::size_t>(n));
        if (n == 0) break;
    }
    return true;
}

}  // namespace

unsigned long libxml_allocation_failures() { return t_allocation_failures; }

bool initialize(const LoadOptions& options, diag::DiagnosticSink& sink) {
    std::string error;
    if (schema_for(schema_text(options), &error) == nullptr) {
        sink.report(Code::INTERNAL_ERROR, Location{}, {"the schema does not compile: " + error});
        return false;
    }
    return true;
}

std::optional<Document> load(std::string_view bytes, std::string display_name, const LoadOptions& options,
                             diag::DiagnosticSink& sink) {
    return load_owned(std::string(bytes), std::move(display_name), options, sink);
}

std::optional<Document> load_owned(std::string bytes, std::string display_name, const LoadOptions& options,
                                   diag::DiagnosticSink& sink) {
    auto source = std::make_shared<const diag::SourceFile>(std::move(display_name), std::move(bytes));
    if (!precheck(source, options, sink)) return std::nullopt;
    xmlSchemaPtr schema = nullptr;
    if (options.validate_schema) {
        std::string error;
        schema = schema_for(schema_text(options), &error);
        if (schema == nullptr) {
            sink.report(Code::INTERNAL_ERROR, Location::file(source), {"the schema does not compile: " + error});
            return std::nullopt;
        }
    } else {
        init_libxml();
    }
    const unsigned long requests = t_loader_requests;
    auto doc = read_xml(source, schema, options, sink);
    if (t_loader_requests != requests) {  // DOCTYPE is refused first: this cannot happen, and must not pass
        sink.report(Code::INTERNAL_ERROR, Location::file(source),
                    {std::string("libxml2 asked to load '") + t_last_request + "', which is refused"});
        return std::nullopt;
    }
    if (!doc && sink.saw_phase(diag::Phase::xml)) {
        if (auto at = hoops_dialect_hint(source->text())) {
            const auto line = source->line_col(*at).line;
            sink.report(Code::XML_HOOPS_DIALECT, Location::at(source, *at),
                        {"an unquoted attribute value on line " + std::to_string(line)});
        }
    }
    return doc;
}

std::optional<Document> load_file(const std::string& path, const LoadOptions& options, diag::DiagnosticSink& sink,
                                  bool* io_error) {
    const auto fail_io = [&](std::string why) -> std::optional<Document> {
        sink.report(Code::IO_CANNOT_READ, Location{}, {path, std::move(why)});
        if (io_error != nullptr) *io_error = true;
        return std::nullopt;
    };
    std::string bytes;
    int err = 0;
    const std::string name = path == "-" ? "<stdin>" : path;
    if (path == "-") {
        if (!read_all(STDIN_FILENO, options.max_file_size, bytes, err)) return fail_io(std::strerror(err));
    } else {
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) return fail_io(std::strerror(errno));
        struct stat st {};
        if (::fstat(fd, &st) != 0) {
            err = errno;
            ::close(fd);
            return fail_io(std::strerror(err));
        }
        if (S_ISDIR(st.st_mode)) {
            ::close(fd);
            return fail_io("is a directory");
        }
        // Refuse a large regular file before reading a byte of it.
        if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > options.max_file_size) {
            ::close(fd);
            auto src = std::make_shared<const diag::SourceFile>(name, std::string());
            sink.report(Code::LIMIT_FILE_SIZE, Location::file(src),
                        {std::to_string(st.st_size), std::to_string(options.max_file_size)});
            return std::nullopt;
        }
        // Sized once: appending to a growing string would hold the file twice while it grows.
        if (S_ISREG(st.st_mode)) {
            bytes.reserve(static_cast<std::size_t>(st.st_size) + 1);
            advise_huge_pages(bytes.data(), bytes.capacity());
        }
        const bool ok = read_all(fd, options.max_file_size, bytes, err);
        ::close(fd);
        if (!ok) return fail_io(std::strerror(err));
    }
    return load_owned(std::move(bytes), name, options, sink);
}

}  // namespace hsfanim::model
