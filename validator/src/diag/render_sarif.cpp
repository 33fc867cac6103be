#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <string_view>

#include "hsfanim/diag/render.h"

#include "json_writer.h"

namespace hsfanim::diag {
namespace {

constexpr std::string_view kSarifSchema = "https://json.schemastore.org/sarif-2.1.0.json";

std::string_view level(Severity s) {
    // SARIF's result.level and defaultConfiguration.level: none, note, warning, error.
    switch (s) {
        case Severity::note: return "note";
        case Severity::warning: return "warning";
        case Severity::error: return "error";
    }
    return "error";
}

// artifactLocation.uri must be a URI reference (RFC 3986), so the display
// name is percent-encoded: spaces, '%', '#', '?', non-ASCII bytes and ':'
// (which would read as a scheme in a relative reference) cannot stay as they
// are. An absolute path becomes a file: URI; anything else stays relative, as
// the user gave it, which is what code-scanning services resolve against the
// checkout.
std::string to_uri(std::string_view name) {
    constexpr std::string_view kKeep =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-._~!$&'()*+,;=@/";
    constexpr std::string_view kDigits = "0123456789ABCDEF";
    std::string uri;
    if (name.starts_with('/')) uri = "file://";
    for (const char c : name) {
        if (kKeep.find(c) != std::string_view::npos) {
            uri += c;
        } else {
            const auto byte = static_cast<unsigned char>(c);
            uri += '%';
            uri += kDigits[byte >> 4U];
            uri += kDigits[byte & 0xFU];
        }
    }
    return uri;
}

// Whether `where` names an artifact: the SARIF location is left out when it
// does not. `fallback` is the input's name, used for diagnostics about a file
// that could not be read into a SourceFile.
std::string_view artifact_of(const Location& where, std::string_view fallback) {
    return where.source ? std::string_view(where.source->name()) : fallback;
}

// The members of a SARIF physicalLocation for `where`, in an object opened
// by the caller; `name` is artifact_of(where), not empty.
void put_physical(JsonWriter& w, const Location& where, std::string_view name) {
    w.key("physicalLocation").begin_object();
    w.key("artifactLocation").begin_object();
    w.key("uri").value(to_uri(name));
    w.end_object();
    if (where.source && where.known) {
        const LineCol lc = where.source->line_col(where.offset);
        w.key("region").begin_object();
        w.key("startLine").value(lc.line);
        if (where.has_column) w.key("startColumn").value(lc.col);
        w.end_object();
    }
    w.end_object();
}

// The structural path as a logical location, with the XML kinds that the
// SARIF 2.1.0 schema lists for logicalLocation.kind ("element", "attribute",
// "text").
void put_logical_location(JsonWriter& w, std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::string_view last = slash == std::string_view::npos ? path : path.substr(slash + 1);
    std::string_view kind = "element";
    if (last.starts_with('@')) {
        kind = "attribute";
    } else if (last.starts_with("text()")) {
        kind = "text";
    }
    w.begin_object();
    w.key("fullyQualifiedName").value(path);
    w.key("kind").value(kind);
    w.end_object();
}

void put_text(JsonWriter& w, std::string_view key, std::string_view text) {
    w.key(key).begin_object();
    w.key("text").value(text);
    w.end_object();
}

void put_result(JsonWriter& w, const Diagnostic& d, std::size_t rule_index, std::string_view file_name) {
    w.begin_object();
    w.key("ruleId").value(d.id());
    w.key("ruleIndex").value(std::uint64_t{rule_index});
    w.key("level").value(level(d.severity));
    put_text(w, "message", d.message);
    w.key("locations").begin_array();
    if (const std::string_view name = artifact_of(d.location, file_name); !name.empty()) {
        w.begin_object();
        put_physical(w, d.location, name);
        if (!d.path.empty()) {
            w.key("logicalLocations").begin_array();
            put_logical_location(w, d.path);
            w.end_array();
        }
        w.end_object();
    }
    w.end_array();
    if (!d.notes.empty()) {
        // relatedLocations must hold distinct items (uniqueItems); an id per
        // note keeps two notes with the same text and place apart.
        w.key("relatedLocations").begin_array();
        int id = 0;
        for (const Note& n : d.notes) {
            w.begin_object();
            w.key("id").value(++id);
            if (const std::string_view name = artifact_of(n.location, file_name); !name.empty()) {
                put_physical(w, n.location, name);
            }
            put_text(w, "message", n.message);
            w.end_object();
        }
        w.end_array();
    }
    if (d.repeats > 1) {
        // occurrenceCount is SARIF's own field for folded identical results;
        // properties.repeats mirrors the JSON report for our own tools.
        w.key("occurrenceCount").value(d.repeats);
        w.key("properties").begin_object();
        w.key("repeats").value(d.repeats);
        w.end_object();
    }
    w.end_object();
}

}  // namespace

std::string render_sarif(std::span<const FileReport> files, std::string_view tool_version) {
    // Rules are the codes that occur, in catalogue order, so the log does not
    // depend on the order in which inputs were given.
    std::map<Code, std::size_t> rule_index;
    for (const FileReport& f : files) {
        for (const Diagnostic& d : f.diagnostics) rule_index.emplace(d.code, 0);
    }
    JsonWriter w;
    w.begin_object();
    w.key("$schema").value(kSarifSchema);
    w.key("version").value("2.1.0");
    w.key("runs").begin_array();
    w.begin_object();

    w.key("tool").begin_object();
    w.key("driver").begin_object();
    w.key("name").value("hsfanim");
    w.key("version").value(tool_version);
    w.key("rules").begin_array();
    std::size_t next_index = 0;
    for (auto& [code, index] : rule_index) {
        const CodeInfo& ci = info(code);
        index = next_index++;
        w.begin_object();
        w.key("id").value(ci.id);
        put_text(w, "shortDescription", ci.summary);
        put_text(w, "fullDescription", ci.explanation);
        w.key("defaultConfiguration").begin_object();
        w.key("level").value(level(ci.severity));
        w.end_object();
        w.key("properties").begin_object();
        w.key("phase").value(to_string(ci.phase));
        w.end_object();
        w.end_object();
    }
    w.end_array();
    w.end_object();
    w.end_object();

    // Our columns count code points; SARIF's default unit is UTF-16 code units.
    w.key("columnKind").value("unicodeCodePoints");

    // run.artifacts must hold distinct items: an input named twice is listed
    // once, with the counts of its first report.
    w.key("artifacts").begin_array();
    std::set<std::string> listed;
    for (const FileReport& f : files) {
        std::string uri = to_uri(f.name);
        if (f.name.empty() || !listed.insert(uri).second) continue;
        w.begin_object();
        w.key("location").begin_object();
        w.key("uri").value(uri);
        w.end_object();
        w.key("roles").begin_array();
        w.value("analysisTarget");
        w.end_array();
        w.key("properties").begin_object();
        w.key("errors").value(f.errors);
        w.key("warnings").value(f.warnings);
        w.key("notes").value(f.notes);
        w.key("dropped").value(f.dropped);
        w.end_object();
        w.end_object();
    }
    w.end_array();

    w.key("results").begin_array();
    for (const FileReport& f : files) {
        for (const Diagnostic& d : f.diagnostics) put_result(w, d, rule_index.at(d.code), f.name);
    }
    w.end_array();

    w.end_object();
    w.end_array();
    w.end_object();
    return std::move(w).finish();
}

}  // namespace hsfanim::diag
