#include <nlohmann/json.hpp>

#include <string>

#include "hsfanim/diag/render.h"

#include "json_text.h"

namespace hsfanim::diag {
namespace {

// ordered_json keeps keys in insertion order, so the report's layout is
// stable and matches the order documented in validator/report.schema.json.
using Json = nlohmann::ordered_json;

// Sets "line", "column" and, when asked, "offset" of `where`; each is null
// when unknown so that every object has the same keys.
void put_position(Json& obj, const Location& where, bool with_offset) {
    Json line = nullptr;
    Json column = nullptr;
    Json offset = nullptr;
    if (where.source && where.known) {
        const LineCol lc = where.source->line_col(where.offset);
        line = lc.line;
        if (where.has_column) column = lc.col;
        offset = where.offset;
    }
    obj["line"] = std::move(line);
    obj["column"] = std::move(column);
    if (with_offset) obj["offset"] = std::move(offset);
}

Json diagnostic_json(const Diagnostic& d) {
    Json obj = Json::object();
    obj["code"] = d.id();
    obj["severity"] = to_string(d.severity);
    obj["phase"] = to_string(info(d.code).phase);
    obj["message"] = d.message;
    put_position(obj, d.location, true);
    obj["path"] = d.path.empty() ? Json(nullptr) : Json(d.path);
    obj["repeats"] = d.repeats;
    Json notes = Json::array();
    for (const Note& n : d.notes) {
        Json note = Json::object();
        note["message"] = n.message;
        put_position(note, n.location, false);
        notes.push_back(std::move(note));
    }
    obj["notes"] = std::move(notes);
    return obj;
}

}  // namespace

std::string render_json(std::span<const FileReport> files) {
    Json report = Json::object();
    report["version"] = 1;
    Json list = Json::array();
    for (const FileReport& f : files) {
        Json file = Json::object();
        file["name"] = f.name;
        file["errors"] = f.errors;
        file["warnings"] = f.warnings;
        file["notes"] = f.notes;
        file["dropped"] = f.dropped;
        Json diagnostics = Json::array();
        for (const Diagnostic& d : f.diagnostics) diagnostics.push_back(diagnostic_json(d));
        file["diagnostics"] = std::move(diagnostics);
        list.push_back(std::move(file));
    }
    report["files"] = std::move(list);
    // File names and messages quote the input, which may not be UTF-8; the
    // default handler would throw on such bytes, so they become U+FFFD.
    std::string out = escape_c1(report.dump(2, ' ', false, Json::error_handler_t::replace));
    out += '\n';
    return out;
}

}  // namespace hsfanim::diag
