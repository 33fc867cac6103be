#include <nlohmann/json.hpp>

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <string_view>

#include "hsfanim/diag/render.h"

#include "json_text.h"

namespace hsfanim::diag {
namespace {

using Json = nlohmann::ordered_json;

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

// A SARIF location for `where`, or null when it names no artifact at all.
// `fallback` is the input's name, used for diagnostics about a file that
// could not be read into a SourceFile.
Json location_json(const Location& where, std::string_view fallback) {
    const std::string_view name = where.source ? std::string_view(where.source->name()) : fallback;
    if (name.empty()) return nullptr;
    Json physical = Json::object();
    physical["artifactLocation"] = Json{{"uri", to_uri(name)}};
    if (where.source && where.known) {
        const LineCol lc = where.source->line_col(where.offset);
        Json region = Json::object();
        region["startLine"] = lc.line;
        if (where.has_column) region["startColumn"] = lc.col;
        physical["region"] = std::move(region);
    }
    Json loc = Json::object();
    loc["physicalLocation"] = std::move(physical);
    return loc;
}

// The structural path as a logical location, with the XML kinds that the
// SARIF 2.1.0 schema lists for logicalLocation.kind ("element", "attribute",
// "text").
Json logical_location_json(std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::string_view last = slash == std::string_view::npos ? path : path.substr(slash + 1);
    std::string_view kind = "element";
    if (last.starts_with('@')) {
        kind = "attribute";
    } else if (last.starts_with("text()")) {
        kind = "text";
    }
    return Json{{"fullyQualifiedName", path}, {"kind", kind}};
}

Json result_json(const Diagnostic& d, std::size_t rule_index, std::string_view file_name) {
    Json result = Json::object();
    result["ruleId"] = d.id();
    result["ruleIndex"] = rule_index;
    result["level"] = level(d.severity);
    result["message"] = Json{{"text", d.message}};
    Json locations = Json::array();
    Json primary = location_json(d.location, file_name);
    if (!primary.is_null()) {
        if (!d.path.empty()) {
            primary["logicalLocations"] = Json::array({logical_location_json(d.path)});
        }
        locations.push_back(std::move(primary));
    }
    result["locations"] = std::move(locations);
    if (!d.notes.empty()) {
        // relatedLocations must hold distinct items (uniqueItems); an id per
        // note keeps two notes with the same text and place apart.
        Json related = Json::array();
        int id = 0;
        for (const Note& n : d.notes) {
            Json loc = Json::object();
            loc["id"] = ++id;
            Json where = location_json(n.location, file_name);
            if (!where.is_null()) loc["physicalLocation"] = std::move(where["physicalLocation"]);
            loc["message"] = Json{{"text", n.message}};
            related.push_back(std::move(loc));
        }
        result["relatedLocations"] = std::move(related);
    }
    if (d.repeats > 1) {
        // occurrenceCount is SARIF's own field for folded identical results;
        // properties.repeats mirrors the JSON report for our own tools.
        result["occurrenceCount"] = d.repeats;
        result["properties"] = Json{{"repeats", d.repeats}};
    }
    return result;
}

}  // namespace

std::string render_sarif(std::span<const FileReport> files, std::string_view tool_version) {
    // Rules are the codes that occur, in catalogue order, so the log does not
    // depend on the order in which inputs were given.
    std::map<Code, std::size_t> rule_index;
    for (const FileReport& f : files) {
        for (const Diagnostic& d : f.diagnostics) rule_index.emplace(d.code, 0);
    }
    Json rules = Json::array();
    for (auto& [code, index] : rule_index) {
        const CodeInfo& ci = info(code);
        index = rules.size();
        Json rule = Json::object();
        rule["id"] = ci.id;
        rule["shortDescription"] = Json{{"text", ci.summary}};
        rule["fullDescription"] = Json{{"text", ci.explanation}};
        rule["defaultConfiguration"] = Json{{"level", level(ci.severity)}};
        rule["properties"] = Json{{"phase", to_string(ci.phase)}};
        rules.push_back(std::move(rule));
    }

    Json driver = Json::object();
    driver["name"] = "hsfanim";
    driver["version"] = tool_version;
    driver["rules"] = std::move(rules);

    Json artifacts = Json::array();
    std::set<std::string> listed;
    Json results = Json::array();
    for (const FileReport& f : files) {
        // run.artifacts must hold distinct items: an input named twice is
        // listed once, with the counts of its first report.
        std::string uri = to_uri(f.name);
        if (!f.name.empty() && listed.insert(uri).second) {
            Json artifact = Json::object();
            artifact["location"] = Json{{"uri", std::move(uri)}};
            artifact["roles"] = Json::array({"analysisTarget"});
            artifact["properties"] = Json{{"errors", f.errors},
                                          {"warnings", f.warnings},
                                          {"notes", f.notes},
                                          {"dropped", f.dropped}};
            artifacts.push_back(std::move(artifact));
        }
        for (const Diagnostic& d : f.diagnostics) {
            results.push_back(result_json(d, rule_index.at(d.code), f.name));
        }
    }

    Json run = Json::object();
    run["tool"] = Json{{"driver", std::move(driver)}};
    // Our columns count code points; SARIF's default unit is UTF-16 code units.
    run["columnKind"] = "unicodeCodePoints";
    run["artifacts"] = std::move(artifacts);
    run["results"] = std::move(results);

    Json log = Json::object();
    log["$schema"] = kSarifSchema;
    log["version"] = "2.1.0";
    log["runs"] = Json::array({std::move(run)});
    std::string out = escape_c1(log.dump(2, ' ', false, Json::error_handler_t::replace));
    out += '\n';
    return out;
}

}  // namespace hsfanim::diag
