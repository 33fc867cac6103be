// Drawing a chart (chart.h) as an SVG document: the title, the event lane,
// then each panel with its axes, grid, cycle shading, series, keyframe
// markers and legend.
//
// The output is a function of the chart alone: same chart, same bytes.
// Elements carry classes that tests and style sheets can find: g.panel
// (data-target, data-channel), .series, .key, .cycle, .cycle-boundary,
// .band, .annotation (data-kind event|start|action), .legend, .axis.
#pragma once

#include <string>

#include "plot/chart.h"
#include "plot/chart_layout.h"

namespace hsfanim::tool::plot {

/// The plot-area height of a panel: curves get a fixed height, steps a row
/// per level, bands a row per band.
[[nodiscard]] double panel_height(const Panel& panel);

[[nodiscard]] std::string render_svg(const Chart& chart, const PageMetrics& metrics = {});

}  // namespace hsfanim::tool::plot
