// The overlay writes text where it should; plots draw their data and heat maps.
#include <gtest/gtest.h>

#include <cmath>

#include "viz/plot.hpp"
#include "viz_fixtures.hpp"

namespace jam::viz {
namespace {

using test::shared_renderer;

TEST(Overlay, HudWritesTextInItsRegionOnly) {
    const Frame f = test::relaxed_frame(200, 0.86);
    RenderStyle s;
    s.width = 1280;
    s.height = 720;
    s.overlay.color_bar = false;
    s.overlay.stress_strain = false;
    s.overlay.scale_bar = false;
    // Side panel: scene in [0, 720), panel beyond; the HUD is at the panel's top-left.
    const Rgba panel_bg{248, 248, 248, 255};
    const Image with = shared_renderer().render(f, s);
    const long ink = test::count_different(with, panel_bg, 730, 5, 1000, 150, 40);
    EXPECT_GT(ink, 500);
    const long empty_below = test::count_different(with, panel_bg, 730, 400, 1270, 710, 8);
    EXPECT_EQ(empty_below, 0);
    s.overlay.hud = false;
    const Image without = shared_renderer().render(f, s);
    EXPECT_EQ(test::count_different(without, panel_bg, 730, 5, 1000, 150, 8), 0);
}

TEST(Overlay, StressStrainPanelAndColourBarDraw) {
    const Frame f = test::relaxed_frame(200, 0.86);
    RenderStyle s;
    s.width = 1280;
    s.height = 720;
    s.color_by = ColorBy::Coordination;
    StressStrainHistory h;
    for (int k = 1; k <= 400; ++k) h.push_back({1e-4 * k, 1e-3 * std::sqrt(k), k % 50 == 0});
    const Image img = shared_renderer().render(f, s, &h);
    const Rgba panel_bg{248, 248, 248, 255};
    // Lower half of the panel holds the stress-strain plot.
    EXPECT_GT(test::count_different(img, panel_bg, 730, 450, 1270, 700, 20), 2000);
    s.overlay.log_gamma = s.overlay.log_sigma = true;
    EXPECT_NO_THROW(shared_renderer().render(f, s, &h));
}

TEST(Plot, LineSeriesLandWhereTheAxesSay) {
    Plot p;
    p.width = 800;
    p.height = 600;
    p.x = {"γ", true};
    p.y = {"σ_xy", true};
    Series a{"slope 1", {}, {}};
    for (int k = 0; k <= 60; ++k) {
        const double g = std::pow(10.0, -6 + 0.1 * k);
        a.x.push_back(g);
        a.y.push_back(g);
    }
    a.color = {200, 0, 0, 255};
    p.series.push_back(a);
    const Image img = render_plot(p, shared_renderer());
    ASSERT_EQ(img.width, 800);
    long red = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Rgba c = img.at(x, y);
            red += c.r > 180 && c.g < 60 && c.b < 60;
        }
    EXPECT_GT(red, 1000);  // a diagonal line ~600 px long, ~2.5 px wide
}

TEST(Plot, HeatMapCellsTakeTheColourMap) {
    Plot p;
    p.width = 600;
    p.height = 500;
    p.x = {"φ"};
    p.y = {"γ"};
    HeatMap h;
    h.nx = 2;
    h.ny = 2;
    h.x0 = 0.84;
    h.x1 = 0.86;
    h.y0 = 0;
    h.y1 = 1;
    h.z = {0, 1, 2, 3};  // bottom-left, bottom-right, top-left, top-right
    h.range = {0, 3};
    h.label = "σ_xy";
    p.heat_maps.push_back(h);
    const Image img = render_plot(p, shared_renderer());
    // The plot frame spans most of the image; sample near the four quadrant centres.
    const Rgba tl = img.at(int(0.3 * 600), int(0.3 * 500)),
               br = img.at(int(0.6 * 600), int(0.7 * 500));
    const Rgba want_tl = sample(ColorMap::Viridis, 2.0 / 3),
               want_br = sample(ColorMap::Viridis, 1.0 / 3);
    EXPECT_NEAR(tl.g, want_tl.g, 3);
    EXPECT_NEAR(br.g, want_br.g, 3);
    EXPECT_NEAR(tl.r, want_tl.r, 3);
}

// LegendPos::Auto puts the legend in the corner its box would hide the fewest data in: here
// the points fill every quadrant but the bottom left, so it draws exactly what an explicit
// bottom-left legend draws, and not what the default top-right one does.
TEST(Plot, AutoLegendTakesTheEmptiestCorner) {
    Plot p;
    p.width = 480;
    p.height = 360;
    p.x = {"x"};
    p.y = {"y"};
    p.x.min = p.y.min = 0;
    p.x.max = p.y.max = 1;
    Series s;
    s.name = "data";
    s.style = SeriesStyle::Scatter;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
            const double x = (i + 0.5) / 40, y = (j + 0.5) / 40;
            if (x < 0.5 && y < 0.5) continue;  // the bottom-left quadrant stays empty
            s.x.push_back(x);
            s.y.push_back(y);
        }
    p.series.push_back(s);
    auto render = [&](LegendPos pos) {
        Plot q = p;
        q.legend = pos;
        return render_plot(q, shared_renderer());
    };
    const Image automatic = render(LegendPos::Auto);
    EXPECT_TRUE(automatic == render(LegendPos::BottomLeft));
    EXPECT_FALSE(automatic == render(LegendPos::TopRight));
}

}  // namespace
}  // namespace jam::viz
