// hsfanim plot: an SVG picture of every channel of the chosen animations over
// time, sampled through runtime-min's Player exactly as `hsfanim play` plays
// (from tick 0, sensors included, the --events posted at their ticks).
//
// The pieces are in plot/: playback_trace (recording the Player), channels
// (what to draw: panels, keyframes, cycles, annotations), chart_layout (the
// geometry), render_svg and svg_writer (the document). This file is the
// command line around them.
//
// Sampling: 1200 equal steps over the range, plus every tick where a
// keyframe, a cycle boundary, a sensor start, a host action or an input
// event falls, read off a first recording, so that curves are smooth at the
// page's resolution and pass exactly through every key. Same input, same
// bytes: nothing depends on the locale, the time or the input's directory
// (the title names the file without it).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "check/suggest.h"
#include "commands.h"
#include "front_end.h"
#include "hsfanim/diag/render.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/program.h"
#include "input_events.h"
#include "inputs.h"
#include "options.h"
#include "plot/channels.h"
#include "plot/playback_trace.h"
#include "plot/render_svg.h"
#include "plot/svg_writer.h"
#include "report.h"
#include "read_bytes.h"

namespace hsfanim::tool {
namespace {

constexpr const char* kUsage =
    "Usage: hsfanim plot [OPTIONS] FILE.hsfa|FILE.xml|- -o OUT.svg\n"
    "\n"
    "Draws every channel of the chosen animations over time as an SVG picture,\n"
    "one panel per target and channel kind: position and scale as x y z curves,\n"
    "rotation as Euler angles in degrees (yaw about y, pitch about x, roll about\n"
    "z; R = Ry Rx Rz), colours as bands of the colour shown, switches as steps,\n"
    "morphs as their blend weight. Keyframes are marked where playback passes\n"
    "them, alternate loop cycles and ping-pong backward passes are shaded, and\n"
    "input events, sensor starts and host actions are annotated at their ticks.\n"
    "Playback is runtime-min's, from tick 0, as 'hsfanim play' plays. An .xml\n"
    "file is checked and compiled in memory first. Without --to, the range ends\n"
    "when nothing moves any more (two full cycles of an endless loop).\n"
    "\n"
    "Options:\n";

constexpr const char* kExit =
    "\n"
    "Exit status: 0 written, 1 not a valid .hsfa file (or the .xml has errors, or\n"
    "it animates nothing to plot), 2 usage error, 3 a file could not be read or the\n"
    "output written, 4 internal error.\n";

constexpr std::size_t kSteps = 1200;
constexpr double kMaxEnd = 100000;

std::vector<OptionSpec> specs() {
    return {
        {"help", 'h', false, "", "show this help and exit"},
        {"output", 'o', true, "OUT.svg", "write the picture to OUT.svg ('-': standard output)"},
        {"target", 0, true, "T", "plot only target T (its path, or TOB:name)"},
        {"animation", 0, true, "NAME", "plot only animation NAME and its children (repeatable)"},
        {"from", 0, true, "A", "start at tick A (default 0)"},
        {"to", 0, true, "B", "end at tick B (default: when nothing moves any more)"},
        {"events", 0, true, "FILE", "post the events of FILE, as play --events does"},
        {"max-file-size", 0, true, "BYTES", "refuse inputs larger than BYTES (default 268435456)"},
    };
}

std::string base_name(const std::string& path) {
    if (path == "-") return "<stdin>";
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The animations chosen by --animation (each with its subtree), or all.
std::optional<std::vector<bool>> choose_animations(const rt::Program& p, const std::vector<std::string>& names,
                                                   const std::string& file, std::string& why) {
    std::vector<bool> out(p.animation_count(), names.empty());
    std::vector<std::string> known;
    for (std::uint32_t a = 0; a < p.animation_count(); ++a) {
        if (!p.animation_name(a).empty()) known.emplace_back(p.animation_name(a));
    }
    for (const std::string& n : names) {
        const std::int32_t a = p.find_animation(n);
        if (a < 0) {
            why = "no animation '" + n + "' in '" + file + "'" + check::did_you_mean(n, known);
            return std::nullopt;
        }
        const auto first = static_cast<std::uint32_t>(a);
        const std::uint32_t end = first + 1 + p.document().animations()->Get(first)->descendant_count();
        for (std::uint32_t i = first; i < end; ++i) out[i] = true;
    }
    return out;
}

std::vector<double> grid(double from, double to, std::span<const double> extra) {
    std::vector<double> ticks;
    for (std::size_t i = 0; i <= kSteps; ++i) {
        ticks.push_back(from + (to - from) * static_cast<double>(i) / static_cast<double>(kSteps));
    }
    for (const double t : extra) {
        if (t >= from && t <= to) ticks.push_back(t);
    }
    std::sort(ticks.begin(), ticks.end());
    ticks.erase(std::unique(ticks.begin(), ticks.end(), [](double a, double b) { return std::fabs(a - b) < 1e-7; }),
                ticks.end());
    return ticks;
}

}  // namespace

int run_plot(int argc, char** argv) {
    Options o(specs(), argc, argv, 2);
    if (!o.error().empty()) return usage_error("plot", o.error());
    if (o.has("help")) {
        std::cout << kUsage << o.help() << kExit;
        return exit_ok;
    }
    if (o.positional().size() != 1) return usage_error("plot", "needs exactly one input file");
    const auto output = o.value("output");
    if (!output) return usage_error("plot", "no output: give -o OUT.svg");
    const auto cap = binary_size_cap(o);
    if (!cap) return usage_error("plot", "--max-file-size needs a number of bytes");
    std::optional<double> from, to;
    for (auto [name, slot] : {std::pair{"from", &from}, std::pair{"to", &to}}) {
        if (auto v = o.value(name)) {
            *slot = parse_tick(*v);
            if (!*slot) return usage_error("plot", std::string("--") + name + " needs a tick (a number >= 0)");
        }
    }
    if (from && to && *to <= *from) return usage_error("plot", "--to must be after --from");
    const std::string file = o.positional().front();
    if (*output != "-" && file != "-" && same_file(file, *output)) {
        return usage_error("plot", "output '" + *output + "' is the input itself; refusing to overwrite it");
    }
    const mode_t mode = default_file_mode();

    int status = exit_input;
    const auto bytes = program_bytes("plot", file, *cap, status);
    if (!bytes) return status;
    rt::Error error;
    const auto program = rt::Program::open(bytes->data(), bytes->size(), &error);
    if (!program) {
        std::cerr << diag::printable(file) << ": " << error.message << " [" << rt::to_string(error.code) << "]\n";
        return exit_input;
    }
    std::vector<InputEventAt> events;
    if (auto e = o.value("events")) {
        if (auto bad = read_events(*e, *program, events)) {
            std::cerr << "hsfanim plot: " << *bad << '\n';
            return exit_io;
        }
    }
    std::string why;
    plot::Selection selection;
    const auto chosen = choose_animations(*program, o.values("animation"), file, why);
    if (!chosen) return usage_error("plot", why);
    selection.animations = *chosen;
    if (auto t = o.value("target")) {
        selection.target = find_target(*program, *t);
        if (!selection.target) {
            return usage_error("plot", "no target '" + *t + "' in '" + file + "'" +
                                           check::did_you_mean(*t, target_names(*program)));
        }
    }

    const double a = from.value_or(0);
    double b = to ? *to : plot::default_end(*program, events, kMaxEnd);
    if (b <= a) b = a + 10;  // nothing moves after A: show a little
    std::vector<double> event_ticks;
    for (const InputEventAt& e : events) event_ticks.push_back(e.tick);
    const auto first = plot::record(*program, grid(a, b, event_ticks), events);
    if (!first) return exit_internal;
    std::vector<double> exact = plot::exact_ticks(*program, *first, selection);
    exact.insert(exact.end(), event_ticks.begin(), event_ticks.end());
    const auto trace = plot::record(*program, grid(a, b, exact), events);
    if (!trace) return exit_internal;

    plot::Chart chart;
    chart.title = base_name(file);
    chart.from = a;
    chart.to = b;
    chart.ticks_per_second = program->ticks_per_second();
    for (const plot::Sample& s : trace->samples) chart.ticks.push_back(s.tick);
    chart.panels = plot::build_panels(*program, *trace, selection, a, b);
    chart.annotations = plot::build_annotations(*program, *trace, selection, events);
    if (chart.panels.empty()) {
        std::cerr << "hsfanim plot: " << diag::printable(file) << ": nothing to plot: "
                  << (selection.target || o.has("animation") ? "the chosen animations animate no channel there"
                                                             : "no animation has a channel")
                  << '\n';
        return exit_input;
    }
    std::vector<std::string> shown;
    for (const plot::Panel& p : chart.panels) {
        if (std::find(shown.begin(), shown.end(), p.target) == shown.end()) shown.push_back(p.target);
    }
    const std::string targets = shown.size() == 1 ? "target " + shown.front() : std::to_string(shown.size()) + " targets";
    chart.subtitle = targets + " \u00b7 ticks " + plot::svg_number(a, 3) + " to " + plot::svg_number(b, 3) + " \u00b7 " +
                     std::to_string(program->ticks_per_second()) + " ticks per second" +
                     (events.empty() ? "" : " \u00b7 events of " + base_name(*o.value("events")));
    const std::string svg = plot::render_svg(chart);

    if (*output == "-") {
        std::cout << svg << std::flush;
        if (!std::cout) {
            std::cerr << "hsfanim plot: cannot write to standard output\n";
            return exit_io;
        }
        return exit_ok;
    }
    const std::span<const std::uint8_t> text(reinterpret_cast<const std::uint8_t*>(svg.data()), svg.size());
    if (auto failed = write_file_atomically(*output, text, mode)) {
        std::cerr << "hsfanim plot: cannot write '" << diag::printable(*output) << "': " << *failed << '\n';
        return exit_io;
    }
    return exit_ok;
}

}  // namespace hsfanim::tool
