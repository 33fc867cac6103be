#include "lint_string.h"

#include <sstream>

#include "hsfanim/diag/render.h"
#include "hsfanim/model/load.h"

namespace hsfanim::test {

LintRun lint(std::string_view xml, check::CheckOptions options, diag::SinkOptions sink_options) {
    diag::DiagnosticSink sink(sink_options);
    LintRun run;
    if (auto doc = model::load(xml, "t.xml", model::LoadOptions{}, sink)) {
        run.loaded = true;
        (void)check::check(*doc, options, sink);
    }
    sink.finish();
    std::ostringstream out;
    for (const diag::Diagnostic& d : sink.diagnostics()) {
        diag::render_text(out, d, diag::TextStyle{.color = false, .show_source = false});
    }
    run.text = out.str();
    run.errors = sink.errors();
    run.warnings = sink.warnings();
    run.notes = sink.notes();
    return run;
}

std::string lint_code(std::string_view xml, std::string_view code, check::CheckOptions options) {
    diag::SinkOptions so;
    for (const diag::CodeInfo& c : diag::catalogue()) {
        if (c.id != code) so.ignore.push_back(c.code);
    }
    return lint(xml, options, so).text;
}

std::string one_animation(std::string_view body, std::string_view timeline) {
    std::string s = "<Animdef>\n  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\">\n    ";
    s += timeline;
    s += "\n    ";
    s += body;
    s += "\n  </Animation>\n</Animdef>\n";
    return s;
}

}  // namespace hsfanim::test
