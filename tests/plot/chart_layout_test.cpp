// Chart geometry (compiler/tool/plot/chart_layout.h).
#include "plot/chart_layout.h"

#include <doctest/doctest.h>

#include <array>
#include <vector>

using namespace hsfanim::tool::plot;

TEST_CASE("nice_ticks: round steps covering the range") {
    CHECK(nice_ticks(0, 40, 10) == std::vector<double>{0, 5, 10, 15, 20, 25, 30, 35, 40});
    CHECK(nice_ticks(0, 30, 10) == std::vector<double>{0, 5, 10, 15, 20, 25, 30});
    CHECK(nice_ticks(-4.5, 94.5, 5) == std::vector<double>{0, 20, 40, 60, 80});
    CHECK(nice_ticks(0, 1, 4) == std::vector<double>{0, 0.5, 1});
    CHECK(nice_ticks(0.1, 0.35, 5) == std::vector<double>{0.1, 0.15, 0.2, 0.25, 0.3, 0.35});
    CHECK(nice_ticks(-0.021, 0.001, 5) == std::vector<double>{-0.02, -0.015, -0.01, -0.005, 0});
    CHECK(nice_ticks(5, 5, 4) == std::vector<double>{5});
    CHECK(nice_ticks(10, 0, 2) == std::vector<double>{0, 5, 10});
}

TEST_CASE("padded_range: 5% each way, a flat value centred") {
    const Range r = padded_range(0, 100);
    CHECK(r.lo == doctest::Approx(-5));
    CHECK(r.hi == doctest::Approx(105));
    const Range flat = padded_range(3, 3);
    CHECK(flat.lo == 2);
    CHECK(flat.hi == 4);
}

TEST_CASE("Scale maps data to pixels, reversed axes included") {
    const Scale x{0, 40, 110, 760};
    CHECK(x(0) == 110);
    CHECK(x(10) == doctest::Approx(272.5));
    const Scale y{0, 1, 200, 100};  // up is smaller y in SVG
    CHECK(y(1) == 100);
    CHECK(y(0.5) == 150);
    CHECK(Scale{2, 2, 0, 10}(7) == 5);
}

TEST_CASE("stack_panels: headings, plot areas, gaps and the lane") {
    PageMetrics m;
    const std::array<double, 2> heights{150, 60};
    const PageLayout page = stack_panels(m, heights, 0);
    REQUIRE(page.panels.size() == 2);
    CHECK(page.plot_left == m.left);
    CHECK(page.plot_right == m.width - m.right);
    CHECK(page.panels[0].top == m.title + m.heading);
    CHECK(page.panels[1].top == page.panels[0].bottom() + m.axis + m.gap + m.heading);
    CHECK(page.height == page.panels[1].bottom() + m.axis + m.gap + m.bottom);
    const PageLayout laned = stack_panels(m, heights, 3);
    CHECK(laned.panels[0].top == page.panels[0].top + 3 * m.lane_row + m.gap);
}

TEST_CASE("label_rows: overlapping labels go to the next free row") {
    const std::vector<Extent> labels{{0, 50}, {40, 90}, {60, 100}, {95, 120}, {200, 210}};
    CHECK(label_rows(labels, 8) == std::vector<std::size_t>{0, 1, 0, 2, 0});
}

TEST_CASE("text_width counts UTF-8 characters; shorten cuts with an ellipsis") {
    CHECK(text_width("abc", 10) == doctest::Approx(18));
    CHECK(text_width("a\u2192b", 10) == doctest::Approx(18));
    CHECK(shorten("short", 100, 10) == "short");
    const std::string cut = shorten("SPATH:MODEL/a/very/long/segment/path", 60, 10);
    CHECK(cut.ends_with("\u2026"));
    CHECK(text_width(cut, 10) <= 60);
}

TEST_CASE("thin keeps corners and drops points on straight runs") {
    const std::vector<Point> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 2}, {5, 1}, {6, 0}};
    const std::vector<Point> kept = thin(line, 0.1);
    REQUIRE(kept.size() == 3);
    CHECK(kept[1].x == 3);
    CHECK(kept[1].y == 3);
    const std::vector<Point> step{{0, 0}, {5, 0}, {5, 1}, {10, 1}};
    CHECK(thin(step, 0.1).size() == 4);
    const std::vector<Point> two{{0, 0}, {1, 5}};
    CHECK(thin(two, 0.1).size() == 2);
}
