#include "plot/render_svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "plot/svg_writer.h"

namespace hsfanim::tool::plot {
namespace {

constexpr double kLabel = 10;     // tick and level labels, px
constexpr double kText = 11;      // headings, legend, lane
constexpr double kKeyRadius = 3;

const char* stroke_of(AnnotationKind k) {
    switch (k) {
        case AnnotationKind::event: return "#d62728";
        case AnnotationKind::start: return "#2ca02c";
        case AnnotationKind::action: return "#ff7f0e";
    }
    return "#000000";
}

const char* kind_name(AnnotationKind k) {
    switch (k) {
        case AnnotationKind::event: return "event";
        case AnnotationKind::start: return "start";
        case AnnotationKind::action: return "action";
    }
    return "?";
}

std::string hex(const Rgb& c) {
    const auto byte = [](double v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
    std::array<char, 8> buf{};
    std::snprintf(buf.data(), buf.size(), "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
    return buf.data();
}

std::string points_text(const std::vector<Point>& pts) {
    std::string out;
    for (const Point& p : pts) {
        if (!out.empty()) out += ' ';
        out += svg_number(p.x) + "," + svg_number(p.y);
    }
    return out;
}

// A marker of an annotation kind centred at (x, y).
void marker(SvgWriter& w, AnnotationKind k, double x, double y) {
    const std::string fill = stroke_of(k);
    switch (k) {
        case AnnotationKind::event:
            w.element("polygon", {{"points", points_text({{x, y - 5}, {x + 5, y}, {x, y + 5}, {x - 5, y}})}, {"fill", fill}});
            break;
        case AnnotationKind::start:
            w.element("polygon", {{"points", points_text({{x - 4, y - 5}, {x + 5, y}, {x - 4, y + 5}})}, {"fill", fill}});
            break;
        case AnnotationKind::action:
            w.element("circle", {{"cx", x}, {"cy", y}, {"r", 4.0}, {"fill", fill}});
            break;
    }
}

// The sample nearest to `tick` (ticks increasing, not empty).
std::size_t sample_at(const std::vector<double>& ticks, double tick) {
    const auto it = std::lower_bound(ticks.begin(), ticks.end(), tick - 1e-6);
    if (it == ticks.end()) return ticks.size() - 1;
    const auto i = static_cast<std::size_t>(it - ticks.begin());
    if (i > 0 && std::fabs(ticks[i - 1] - tick) < std::fabs(ticks[i] - tick)) return i - 1;
    return i;
}

struct Frame {
    Scale x;
    Scale y;
    double left = 0, right = 0, top = 0, bottom = 0;
};

void x_axis(SvgWriter& w, const Chart& c, const Frame& f, bool last) {
    w.open("g", {{"class", "axis x"}, {"font-size", kLabel}, {"text-anchor", "middle"}, {"fill", "#333333"}});
    for (const double t : nice_ticks(c.from, c.to, 10)) {
        const double x = f.x(t);
        w.element("line", {{"x1", x}, {"y1", f.top}, {"x2", x}, {"y2", f.bottom}, {"stroke", "#e8e8e8"}});
        w.element("line", {{"x1", x}, {"y1", f.bottom}, {"x2", x}, {"y2", f.bottom + 4}, {"stroke", "#666666"}});
        w.element("text", {{"x", x}, {"y", f.bottom + 14}}, svg_number(t, 3));
        if (last) w.element("text", {{"x", x}, {"y", f.bottom + 28}, {"fill", "#777777"}}, svg_number(t / c.ticks_per_second, 3) + " s");
    }
    w.element("text", {{"x", f.left - 18}, {"y", f.bottom + 14}, {"text-anchor", "end"}}, "tick");
    if (last) w.element("text", {{"x", f.left - 18}, {"y", f.bottom + 28}, {"text-anchor", "end"}, {"fill", "#777777"}}, "seconds");
    w.close();
}

// Curves: the y range of every finite value, gridlines at round numbers.
Scale curve_scale(const Panel& p, double top, double bottom) {
    double lo = INFINITY, hi = -INFINITY;
    for (const Series& s : p.series) {
        for (const double v : s.values) {
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
    }
    if (!std::isfinite(lo)) lo = hi = 0;
    const Range r = padded_range(lo, hi);
    return {r.lo, r.hi, bottom, top};
}

void y_axis(SvgWriter& w, const Panel& p, const Frame& f) {
    w.open("g", {{"class", "axis y"}, {"font-size", kLabel}, {"text-anchor", "end"}, {"fill", "#333333"}});
    if (p.kind == PanelKind::curves) {
        for (const double v : nice_ticks(f.y.d0, f.y.d1, 5)) {
            const double y = f.y(v);
            w.element("line", {{"x1", f.left}, {"y1", y}, {"x2", f.right}, {"y2", y}, {"stroke", "#e8e8e8"}});
            w.element("text", {{"x", f.left - 6}, {"y", y + 3.5}}, svg_number(v, 3));
        }
    } else if (p.kind == PanelKind::steps) {
        for (std::size_t i = 0; i < p.levels.size(); ++i) {
            const double y = f.y(static_cast<double>(i));
            w.element("line", {{"x1", f.left}, {"y1", y}, {"x2", f.right}, {"y2", y}, {"stroke", "#e8e8e8"}});
            w.element("text", {{"x", f.left - 6}, {"y", y + 3.5}}, shorten(p.levels[i], f.left - 12, kLabel));
        }
    } else {
        for (std::size_t i = 0; i < p.series.size(); ++i) {
            w.element("text", {{"x", f.left - 6}, {"y", f.top + 6 + 26 * static_cast<double>(i) + 13 + 3.5}},
                      shorten(p.series[i].name, f.left - 12, kLabel));
        }
    }
    w.close();
}

void cycles(SvgWriter& w, const Panel& p, const Frame& f) {
    for (const Span& s : p.shaded) {
        const double x0 = std::max(f.left, f.x(s.from)), x1 = std::min(f.right, f.x(s.to));
        if (x1 <= x0) continue;
        w.element("rect", {{"class", "cycle"}, {"x", x0}, {"y", f.top}, {"width", x1 - x0}, {"height", f.bottom - f.top},
                           {"fill", "#4a6fa5"}, {"fill-opacity", "0.09"}});
    }
    for (const double b : p.boundaries) {
        const double x = f.x(b);
        if (x < f.left || x > f.right) continue;
        w.element("line", {{"class", "cycle-boundary"}, {"x1", x}, {"y1", f.top}, {"x2", x}, {"y2", f.bottom},
                           {"stroke", "#4a6fa5"}, {"stroke-dasharray", "2 3"}});
    }
}

// The polyline of a series, split where it has no value; steps hold each
// value until the next sample's.
void series_lines(SvgWriter& w, const Chart& c, const Series& s, const Frame& f, bool steps) {
    std::vector<Point> run;
    const auto flush = [&] {
        if (run.size() == 1) run.push_back({run.front().x + 0.5, run.front().y});
        if (run.size() >= 2) {
            w.element("polyline", {{"class", "series"}, {"points", points_text(thin(run, 0.1))}, {"fill", "none"},
                                   {"stroke", s.stroke}, {"stroke-width", "1.6"}, {"stroke-linejoin", "round"}});
        }
        run.clear();
    };
    for (std::size_t i = 0; i < s.values.size() && i < c.ticks.size(); ++i) {
        if (!std::isfinite(s.values[i])) {
            flush();
            continue;
        }
        const Point p{f.x(c.ticks[i]), f.y(s.values[i])};
        if (steps && !run.empty() && run.back().y != p.y) run.push_back({p.x, run.back().y});
        run.push_back(p);
    }
    flush();
}

void bands(SvgWriter& w, const Chart& c, const Panel& p, const Frame& f) {
    for (std::size_t b = 0; b < p.series.size(); ++b) {
        const Series& s = p.series[b];
        const double y = f.top + 6 + 26 * static_cast<double>(b);
        w.open("g", {{"class", "band"}, {"data-name", s.name}});
        std::size_t i = 0;
        while (i + 1 < c.ticks.size() && i < s.colors.size()) {
            const std::string fill = s.set[i] ? hex(s.colors[i]) : "none";
            std::size_t j = i + 1;
            while (j + 1 < c.ticks.size() && j < s.colors.size() && (s.set[j] ? hex(s.colors[j]) : "none") == fill) ++j;
            const double x0 = f.x(c.ticks[i]), x1 = f.x(c.ticks[j]);
            if (fill != "none" && x1 > x0) {
                w.element("rect", {{"x", x0}, {"y", y}, {"width", x1 - x0}, {"height", 20.0}, {"fill", fill}});
            }
            i = j;
        }
        w.element("rect", {{"x", f.left}, {"y", y}, {"width", f.right - f.left}, {"height", 20.0}, {"fill", "none"},
                           {"stroke", "#999999"}});
        w.close();
    }
}

void keys(SvgWriter& w, const Chart& c, const Panel& p, const Frame& f) {
    if (c.ticks.empty()) return;
    w.open("g", {{"class", "keys"}});
    for (const double k : p.keys) {
        const std::size_t i = sample_at(c.ticks, k);
        const double x = f.x(k);
        if (p.kind == PanelKind::bands) {
            w.element("polygon", {{"class", "key"}, {"points", points_text({{x - 4, f.top - 1}, {x + 4, f.top - 1}, {x, f.top + 5}})},
                                  {"fill", "#333333"}});
            continue;
        }
        for (const Series& s : p.series) {
            if (i >= s.values.size() || !std::isfinite(s.values[i])) continue;
            w.element("circle", {{"class", "key"}, {"cx", x}, {"cy", f.y(s.values[i])}, {"r", kKeyRadius}, {"fill", "#ffffff"},
                                 {"stroke", s.stroke.empty() ? "#333333" : s.stroke}, {"stroke-width", "1.4"}});
        }
    }
    w.close();
}

void notes(SvgWriter& w, const Panel& p, const Frame& f) {
    if (p.notes.empty()) return;
    // A note starts at its tick, or ends there when it would leave the plot area.
    std::vector<Extent> ext;
    for (const Note& n : p.notes) {
        const double x = f.x(n.tick), width = text_width(n.text, kLabel);
        ext.push_back(x + 3 + width <= f.right ? Extent{x, x + 3 + width} : Extent{x - 3 - width, x});
    }
    const std::vector<std::size_t> rows = label_rows(ext, 6);
    w.open("g", {{"class", "notes"}, {"font-size", kLabel}, {"fill", "#555555"}});
    for (std::size_t i = 0; i < p.notes.size(); ++i) {
        const double x = f.x(p.notes[i].tick);
        const bool left = ext[i].end == x;
        w.element("line", {{"x1", x}, {"y1", f.top}, {"x2", x}, {"y2", f.bottom}, {"stroke", "#bbbbbb"}, {"stroke-dasharray", "1 2"}});
        w.element("text", {{"x", left ? x - 3 : x + 3}, {"y", f.top + 12 + 12 * static_cast<double>(rows[i])},
                           {"text-anchor", left ? "end" : "start"}},
                  p.notes[i].text);
    }
    w.close();
}

void legend(SvgWriter& w, const Panel& p, const Frame& f) {
    const double x = f.right + 16;
    double y = f.top + 8;
    w.open("g", {{"class", "legend"}, {"font-size", kText}, {"fill", "#333333"}});
    const double room = 200 - 16 - 28;
    if (p.kind != PanelKind::bands) {
        for (const Series& s : p.series) {
            w.element("line", {{"x1", x}, {"y1", y}, {"x2", x + 20}, {"y2", y}, {"stroke", s.stroke}, {"stroke-width", "2"}});
            w.element("text", {{"x", x + 26}, {"y", y + 4}}, shorten(s.name, room, kText));
            y += 16;
        }
    }
    if (!p.keys.empty()) {
        if (p.kind == PanelKind::bands) {
            w.element("polygon", {{"points", points_text({{x + 6, y - 4}, {x + 14, y - 4}, {x + 10, y + 2}})}, {"fill", "#333333"}});
        } else {
            w.element("circle", {{"cx", x + 10}, {"cy", y}, {"r", kKeyRadius}, {"fill", "#ffffff"}, {"stroke", "#333333"}, {"stroke-width", "1.4"}});
        }
        w.element("text", {{"x", x + 26}, {"y", y + 4}}, "keyframe");
        y += 16;
    }
    if (!p.shading.empty()) {
        w.element("rect", {{"x", x}, {"y", y - 6}, {"width", 20.0}, {"height", 12.0}, {"fill", "#4a6fa5"}, {"fill-opacity", "0.18"}});
        w.element("text", {{"x", x + 26}, {"y", y + 4}}, shorten(p.shading, room, kText));
        y += 14;
        w.element("text", {{"x", x + 26}, {"y", y + 4}, {"fill", "#777777"}}, shorten("of " + p.cycling, room, kText));
    }
    w.close();
}

void panel(SvgWriter& w, const Chart& c, const Panel& p, const PanelBox& box, const PageLayout& page, bool last) {
    Frame f;
    f.left = page.plot_left;
    f.right = page.plot_right;
    f.top = box.top;
    f.bottom = box.bottom();
    f.x = {c.from, c.to, f.left, f.right};
    if (p.kind == PanelKind::curves) {
        f.y = curve_scale(p, f.top, f.bottom);
    } else if (p.kind == PanelKind::steps) {
        const double n = static_cast<double>(std::max<std::size_t>(p.levels.size(), 1));
        f.y = {-0.5, n - 0.5, f.bottom, f.top};
    } else {
        f.y = {0, 1, f.bottom, f.top};
    }
    w.open("g", {{"class", "panel"}, {"data-target", p.target}, {"data-channel", p.channel}});
    std::string heading = p.target + " \u00b7 " + p.channel;
    if (!p.unit.empty()) heading += " (" + p.unit + ")";
    if (!p.animations.empty()) heading += " \u00b7 " + p.animations;
    w.element("text", {{"class", "heading"}, {"x", f.left}, {"y", f.top - 7}, {"font-size", kText}, {"font-weight", "bold"},
                       {"fill", "#222222"}},
              shorten(heading, page.width - f.left - 10, kText));
    w.element("rect", {{"x", f.left}, {"y", f.top}, {"width", f.right - f.left}, {"height", f.bottom - f.top}, {"fill", "#ffffff"},
                       {"stroke", "#999999"}});
    x_axis(w, c, f, last);
    y_axis(w, p, f);
    cycles(w, p, f);
    if (p.kind == PanelKind::bands) {
        bands(w, c, p, f);
    } else {
        for (const Series& s : p.series) series_lines(w, c, s, f, p.kind == PanelKind::steps);
    }
    notes(w, p, f);
    keys(w, c, p, f);
    legend(w, p, f);
    w.close();
}

// The lane: each annotation's marker and label, in rows that do not overlap,
// and a guide line down through the panels.
void lane(SvgWriter& w, const Chart& c, const PageLayout& page, const std::vector<std::size_t>& rows,
          const PageMetrics& m) {
    if (c.annotations.empty()) return;
    const Scale x{c.from, c.to, page.plot_left, page.plot_right};
    const double bottom = page.panels.empty() ? page.height : page.panels.back().bottom();
    w.open("g", {{"class", "lane"}, {"font-size", kText}});
    w.element("text", {{"x", page.plot_left - 8}, {"y", page.lane_top + 12}, {"text-anchor", "end"}, {"fill", "#333333"}},
              "events");
    for (std::size_t i = 0; i < c.annotations.size(); ++i) {
        const Annotation& a = c.annotations[i];
        const double ax = x(a.tick);
        const double y = page.lane_top + 8 + m.lane_row * static_cast<double>(rows[i]);
        w.open("g", {{"class", "annotation"}, {"data-kind", kind_name(a.kind)}, {"data-tick", svg_number(a.tick, 3)}});
        w.element("line", {{"x1", ax}, {"y1", y + 6}, {"x2", ax}, {"y2", bottom}, {"stroke", stroke_of(a.kind)},
                           {"stroke-opacity", "0.55"}, {"stroke-dasharray", "4 3"}});
        marker(w, a.kind, ax, y);
        w.element("text", {{"x", ax + 8}, {"y", y + 4}, {"fill", "#222222"}}, a.text + " @ " + svg_number(a.tick, 3));
        w.close();
    }
    w.close();
}

}  // namespace

double panel_height(const Panel& panel) {
    switch (panel.kind) {
        case PanelKind::curves: return 150;
        case PanelKind::steps: return std::max(60.0, 22.0 * static_cast<double>(panel.levels.size()) + 12);
        case PanelKind::bands: return 26.0 * static_cast<double>(std::max<std::size_t>(panel.series.size(), 1)) + 6;
    }
    return 150;
}

std::string render_svg(const Chart& chart, const PageMetrics& metrics) {
    std::vector<double> heights;
    for (const Panel& p : chart.panels) heights.push_back(panel_height(p));
    // Lane rows depend on the labels' widths, which do not depend on the rows.
    const Scale x{chart.from, chart.to, metrics.left, metrics.width - metrics.right};
    std::vector<Extent> ext;
    for (const Annotation& a : chart.annotations) {
        const std::string label = a.text + " @ " + svg_number(a.tick, 3);
        ext.push_back({x(a.tick) - 6, x(a.tick) + 8 + text_width(label, kText)});
    }
    const std::vector<std::size_t> rows = label_rows(ext, 8);
    // At least the three rows of the lane's legend.
    const std::size_t lane_rows = rows.empty() ? 0 : std::max<std::size_t>(3, *std::max_element(rows.begin(), rows.end()) + 1);
    const PageLayout page = stack_panels(metrics, heights, lane_rows);

    SvgWriter w(page.width, page.height);
    w.element("rect", {{"width", page.width}, {"height", page.height}, {"fill", "#ffffff"}});
    w.element("text", {{"class", "title"}, {"x", page.plot_left}, {"y", 24.0}, {"font-size", 18.0}, {"font-weight", "bold"},
                       {"fill", "#111111"}},
              chart.title);
    w.element("text", {{"class", "subtitle"}, {"x", page.plot_left}, {"y", 42.0}, {"font-size", kText}, {"fill", "#555555"}},
              chart.subtitle);
    if (!chart.annotations.empty()) {
        w.open("g", {{"class", "legend lane-legend"}, {"font-size", kLabel}, {"fill", "#333333"}});
        double lx = page.plot_right + 16;
        double ly = page.lane_top + 8;
        for (const AnnotationKind k : {AnnotationKind::event, AnnotationKind::start, AnnotationKind::action}) {
            marker(w, k, lx + 5, ly);
            w.element("text", {{"x", lx + 16}, {"y", ly + 3.5}},
                      k == AnnotationKind::event ? "input event" : k == AnnotationKind::start ? "sensor start" : "host action");
            ly += 14;
        }
        w.close();
    }
    for (std::size_t i = 0; i < chart.panels.size(); ++i) {
        panel(w, chart, chart.panels[i], page.panels[i], page, i + 1 == chart.panels.size());
    }
    lane(w, chart, page, rows, metrics);
    return w.finish();
}

}  // namespace hsfanim::tool::plot
