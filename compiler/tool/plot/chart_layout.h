// The geometry of a chart, apart from what is drawn: axis ticks at round
// numbers, linear scales from data to pixels, panels stacked down the page,
// labels stacked in rows so that they do not overlap, and polylines thinned
// to the points a viewer can see. Pure functions of their arguments.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::tool::plot {

/// Tick values at a round step (1, 2 or 5 times a power of ten) covering
/// [lo, hi]: the multiples of the step within it, at most about `count` + 1
/// of them (count >= 1). lo == hi gives {lo}; lo > hi is swapped.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int count);

/// A data range to draw: [lo, hi] widened by 5% each way, and to +-1 around
/// a single value, so that a flat curve sits mid-panel. Non-finite inputs
/// give [0, 1].
struct Range {
    double lo = 0;
    double hi = 1;
};
[[nodiscard]] Range padded_range(double lo, double hi);

/// The linear map taking data [d0, d1] to pixels [p0, p1] (d0 == d1 maps
/// everything to the middle).
struct Scale {
    double d0 = 0, d1 = 1, p0 = 0, p1 = 1;
    [[nodiscard]] double operator()(double v) const;
};

/// The page: a title block, a lane for event labels, the panels one under
/// another (each a heading line over its plot area), and the x axis's
/// seconds row at the bottom. Every length is in pixels.
struct PageMetrics {
    double width = 960;
    double left = 110;          // y labels
    double right = 200;         // legend
    double title = 56;          // title and subtitle
    double lane_row = 16;       // one row of event labels
    double heading = 22;        // a panel's heading, above its plot area
    double axis = 20;           // a panel's x tick labels, below its plot area
    double gap = 14;            // between panels
    double bottom = 30;         // the seconds row and the axis name
};

struct PanelBox {
    double top = 0;     // the plot area
    double height = 0;
    double bottom() const { return top + height; }
};

struct PageLayout {
    double width = 0;
    double height = 0;
    double plot_left = 0, plot_right = 0;
    double lane_top = 0;  // the event lane (lane_rows rows)
    std::vector<PanelBox> panels;
};

/// Stacks panels whose plot areas are `heights` tall under a lane of
/// `lane_rows` rows (0: no lane).
[[nodiscard]] PageLayout stack_panels(const PageMetrics& m, std::span<const double> heights, std::size_t lane_rows);

/// Rows for labels spanning [start, end) pixels, in the given order: each
/// goes to the lowest row whose last label ends at least `gap` before it
/// starts. Returns each label's row (0 is the first).
struct Extent {
    double start = 0;
    double end = 0;
};
[[nodiscard]] std::vector<std::size_t> label_rows(std::span<const Extent> labels, double gap);

/// The width of `text` in a sans-serif font of `size` px, estimated (0.6 em
/// a character, UTF-8 sequences counted once), for placing labels.
[[nodiscard]] double text_width(std::string_view text, double size);

/// `text` cut to fit `width` px at `size` (text_width), ending in "…" when cut.
[[nodiscard]] std::string shorten(std::string_view text, double width, double size);

/// Drops points of a polyline that lie within `tolerance` of the straight
/// line between the last kept point and the next one (so straight runs
/// become two points); the first and last points are kept.
struct Point {
    double x = 0;
    double y = 0;
};
[[nodiscard]] std::vector<Point> thin(std::span<const Point> points, double tolerance);

}  // namespace hsfanim::tool::plot
