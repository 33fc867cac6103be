// Drawing a chart (compiler/tool/plot/render_svg.h): a small chart made by
// hand, and the elements its parts become.
#include "plot/render_svg.h"

#include <doctest/doctest.h>

#include <cstddef>
#include <string>

using namespace hsfanim::tool::plot;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

Chart two_panels() {
    Chart c;
    c.title = "door.xml";
    c.subtitle = "target TOB:door";
    c.from = 0;
    c.to = 20;
    c.ticks = {0, 5, 10, 15, 20};
    Panel curves;
    curves.target = "SPATH:MODEL/door";
    curves.channel = "rotation";
    curves.series.push_back(Series{"y (yaw)", "#2ca02c", {0, 45, 90, 45, 0}, {}, {}});
    curves.keys = {0, 10, 20};
    curves.shaded = {{10, 20}};
    curves.boundaries = {10};
    curves.shading = "backward passes";
    curves.cycling = "swing";
    c.panels.push_back(curves);
    Panel bands;
    bands.target = "SPATH:MODEL/lamp";
    bands.channel = "colour";
    bands.kind = PanelKind::bands;
    bands.series.push_back(Series{"diffuse", "", {}, {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                                  {false, true, true, true, true}});
    bands.keys = {5};
    c.panels.push_back(bands);
    c.annotations.push_back({5, AnnotationKind::event, "ONLCLICK TOB:door"});
    c.annotations.push_back({5, AnnotationKind::start, "start swing"});
    return c;
}

}  // namespace

TEST_CASE("render_svg: panels, keys, cycles, bands and the lane") {
    const std::string svg = render_svg(two_panels());
    CHECK(svg.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
    CHECK(svg.ends_with("</svg>\n"));
    CHECK(count(svg, "<g class=\"panel\"") == 2);
    CHECK(count(svg, "data-channel=\"rotation\"") == 1);
    CHECK(count(svg, "class=\"key\"") == 4);  // 3 on the curve, 1 over the band
    CHECK(count(svg, "class=\"cycle\"") == 1);
    CHECK(count(svg, "class=\"cycle-boundary\"") == 1);
    CHECK(count(svg, "data-kind=\"event\"") == 1);
    CHECK(count(svg, "data-kind=\"start\"") == 1);
    // The band: nothing before the colour is set, then one rect per run of a colour.
    CHECK(count(svg, "fill=\"#ff0000\"") == 1);
    CHECK(count(svg, "fill=\"#0000ff\"") == 1);
    CHECK(svg.find(">door.xml</text>") != std::string::npos);
    CHECK(svg.find(">backward passes</text>") != std::string::npos);
    // Ticks on every panel, seconds under the last one only.
    CHECK(count(svg, ">seconds</text>") == 1);
    CHECK(count(svg, ">tick</text>") == 2);
}

TEST_CASE("render_svg: the page grows with the panels and the lane") {
    Chart c = two_panels();
    const std::string both = render_svg(c);
    c.annotations.clear();
    const std::string no_lane = render_svg(c);
    c.panels.pop_back();
    const std::string one = render_svg(c);
    const auto height = [](const std::string& svg) {
        const std::size_t at = svg.find("height=\"") + 8;
        return std::stod(svg.substr(at, svg.find('"', at) - at));
    };
    const PageMetrics m;
    CHECK(height(both) == height(no_lane) + 3 * m.lane_row + m.gap);
    CHECK(height(no_lane) == height(one) + panel_height(two_panels().panels[1]) + m.heading + m.axis + m.gap);
}

TEST_CASE("render_svg is deterministic") {
    CHECK(render_svg(two_panels()) == render_svg(two_panels()));
}

TEST_CASE("panel_height: steps grow with their levels") {
    Panel p;
    p.kind = PanelKind::steps;
    p.levels = {"a", "b"};
    CHECK(panel_height(p) == 60);
    p.levels = {"a", "b", "c", "d"};
    CHECK(panel_height(p) == 22 * 4 + 12);
}
