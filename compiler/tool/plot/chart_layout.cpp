#include "plot/chart_layout.h"

#include <algorithm>
#include <cmath>

namespace hsfanim::tool::plot {

std::vector<double> nice_ticks(double lo, double hi, int count) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
    if (lo > hi) std::swap(lo, hi);
    if (lo == hi) return {lo};
    count = std::max(count, 1);
    const double raw = (hi - lo) / count;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10 * power;
    for (const double m : {1.0, 2.0, 5.0}) {
        if (m * power >= raw * (1 - 1e-9)) {
            step = m * power;
            break;
        }
    }
    std::vector<double> out;
    // k / 20 rather than k * 0.05: a step below 1 divides 1 a whole number of
    // times, and the quotient is the double nearest the decimal (0.15, not
    // 0.15000000000000002).
    const double per_unit = step < 1 ? std::round(1 / step) : 0;
    const double first = std::ceil(lo / step - 1e-9);
    for (double k = first; k * step <= hi + step * 1e-9; ++k) {
        const double v = per_unit > 0 ? k / per_unit : k * step;
        out.push_back(v == 0 ? 0.0 : v);
    }
    return out;
}

Range padded_range(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1e-9 * std::max(1.0, std::fabs(lo))) return {lo - 1, hi + 1};
    const double pad = (hi - lo) * 0.05;
    return {lo - pad, hi + pad};
}

double Scale::operator()(double v) const {
    if (d1 == d0) return (p0 + p1) / 2;
    return p0 + (v - d0) * (p1 - p0) / (d1 - d0);
}

PageLayout stack_panels(const PageMetrics& m, std::span<const double> heights, std::size_t lane_rows) {
    PageLayout out;
    out.width = m.width;
    out.plot_left = m.left;
    out.plot_right = m.width - m.right;
    out.lane_top = m.title;
    double y = m.title + static_cast<double>(lane_rows) * m.lane_row + (lane_rows > 0 ? m.gap : 0);
    for (const double h : heights) {
        y += m.heading;
        out.panels.push_back({y, h});
        y += h + m.axis + m.gap;
    }
    out.height = std::ceil(y + m.bottom);
    return out;
}

std::vector<std::size_t> label_rows(std::span<const Extent> labels, double gap) {
    std::vector<double> row_end;  // where each row's last label ends
    std::vector<std::size_t> out;
    for (const Extent& e : labels) {
        std::size_t r = 0;
        while (r < row_end.size() && row_end[r] + gap > e.start) ++r;
        if (r == row_end.size()) row_end.push_back(e.end);
        row_end[r] = e.end;
        out.push_back(r);
    }
    return out;
}

double text_width(std::string_view text, double size) {
    std::size_t chars = 0;
    for (const char c : text) {
        if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U) ++chars;
    }
    return static_cast<double>(chars) * 0.6 * size;
}

std::string shorten(std::string_view text, double width, double size) {
    if (text_width(text, size) <= width) return std::string(text);
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        // Whole UTF-8 sequences only: stop before a lead byte once the room is used.
        const bool lead = (static_cast<unsigned char>(text[i]) & 0xC0U) != 0x80U;
        if (lead && text_width(out, size) + 2 * 0.6 * size > width) break;
        out += text[i];
    }
    return out + "\u2026";
}

std::vector<Point> thin(std::span<const Point> points, double tolerance) {
    if (points.size() <= 2) return {points.begin(), points.end()};
    std::vector<Point> out{points.front()};
    // Points between the last kept one and points[i + 1]: each must lie near the chord.
    std::size_t anchor = 0;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
        const Point a = points[anchor], b = points[i + 1];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double len = std::hypot(dx, dy);
        bool straight = true;
        for (std::size_t j = anchor + 1; j <= i && straight; ++j) {
            const double d = len == 0 ? std::hypot(points[j].x - a.x, points[j].y - a.y)
                                      : std::fabs(dy * (points[j].x - a.x) - dx * (points[j].y - a.y)) / len;
            straight = d <= tolerance;
        }
        if (!straight) {
            out.push_back(points[i]);
            anchor = i;
        }
    }
    out.push_back(points.back());
    return out;
}

}  // namespace hsfanim::tool::plot
