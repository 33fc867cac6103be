#include <string>

#include "hsfanim/diag/render.h"

#include "json_writer.h"

namespace hsfanim::diag {
namespace {

// Writes "line", "column" and, when asked, "offset" of `where`; each is null
// when unknown so that every object has the same keys.
void put_position(JsonWriter& w, const Location& where, bool with_offset) {
    if (where.source && where.known) {
        const LineCol lc = where.source->line_col(where.offset);
        w.key("line").value(lc.line);
        if (where.has_column) {
            w.key("column").value(lc.col);
        } else {
            w.key("column").null();
        }
        if (with_offset) w.key("offset").value(std::uint64_t{where.offset});
    } else {
        w.key("line").null();
        w.key("column").null();
        if (with_offset) w.key("offset").null();
    }
}

void put_diagnostic(JsonWriter& w, const Diagnostic& d) {
    w.begin_object();
    w.key("code").value(d.id());
    w.key("severity").value(to_string(d.severity));
    w.key("phase").value(to_string(info(d.code).phase));
    w.key("message").value(d.message);
    put_position(w, d.location, true);
    if (d.path.empty()) {
        w.key("path").null();
    } else {
        w.key("path").value(d.path);
    }
    w.key("repeats").value(d.repeats);
    w.key("notes").begin_array();
    for (const Note& n : d.notes) {
        w.begin_object();
        w.key("message").value(n.message);
        put_position(w, n.location, false);
        w.end_object();
    }
    w.end_array();
    w.end_object();
}

}  // namespace

// The keys come in the order documented in validator/report.schema.json.
// File names and messages quote the input, which may not be UTF-8: such
// bytes become U+FFFD (JsonWriter).
std::string render_json(std::span<const FileReport> files) {
    JsonWriter w;
    w.begin_object();
    w.key("version").value(1);
    w.key("files").begin_array();
    for (const FileReport& f : files) {
        w.begin_object();
        w.key("name").value(f.name);
        w.key("errors").value(f.errors);
        w.key("warnings").value(f.warnings);
        w.key("notes").value(f.notes);
        w.key("dropped").value(f.dropped);
        w.key("diagnostics").begin_array();
        for (const Diagnostic& d : f.diagnostics) put_diagnostic(w, d);
        w.end_array();
        w.end_object();
    }
    w.end_array();
    w.end_object();
    return std::move(w).finish();
}

}  // namespace hsfanim::diag
