// Analytic image checks of the scene renderer (no golden pixels).
#include <gtest/gtest.h>

#include "engine/errors.hpp"
#include "viz/scene.hpp"
#include "viz_fixtures.hpp"

namespace jam::viz {
namespace {

using test::shared_renderer;

// White disks on black, no outlines, box, overlay or dimming: pixel value = coverage.
RenderStyle coverage_style(double l, int px) {
    RenderStyle s;
    s.width = s.height = px;
    s.background = {0, 0, 0, 255};
    s.color_by = ColorBy::Fixed;
    s.fixed_color = {255, 255, 255, 255};
    s.outline_width = 0;
    s.rattlers = RattlerStyle::AsOthers;
    s.outside_alpha = 1;
    s.draw_box = false;
    s.overlay.enabled = false;
    s.zoom_region = {0, 0, l, l};
    return s;
}

TEST(Scene, CoveredPixelFractionEqualsPackingFraction) {
    // Below jamming FIRE removes every overlap, so covered area / box area = phi exactly.
    for (double gamma : {0.0, 0.37}) {
        const Frame f = test::relaxed_frame(400, 0.70, gamma);
        const double l = f.config.box.lx();
        const Image img = shared_renderer().render(f, coverage_style(l, 1000));
        const double covered = test::mean_channel(img, 0, 0, 0, img.width, img.height);
        EXPECT_NEAR(covered, f.config.packing_fraction(), 0.004) << "gamma " << gamma;
    }
}

TEST(Scene, DiskCrossingTheEdgeAppearsOnBothSides) {
    const double l = 10;
    // Disk 0 crosses the left edge; disk 1 crosses the top edge of a sheared box (strain 0.25:
    // the image one cell down is shifted left by gamma L = 2.5).
    const Frame f = test::manual_frame(l, {Vec2(0.2, 5.0), Vec2(6.0, 9.8)}, {1.4, 1.0}, 0.25);
    RenderStyle s = coverage_style(l, 500);
    const Image img = shared_renderer().render(f, s);
    const View v = scene_view(f, s, 0, 0, 500, 500);
    auto lit = [&](double x, double y) {
        return img.at(int(v.to_px_x(x)), int(v.to_px_y(y))).r > 200;
    };
    EXPECT_TRUE(lit(0.1, 5.0));   // the disk itself
    EXPECT_TRUE(lit(9.85, 5.0));  // its image at +L_x
    EXPECT_TRUE(lit(6.0, 9.9));   // the top disk
    EXPECT_TRUE(lit(3.5, 0.1));   // its Lees-Edwards image below: x - gamma L
    EXPECT_FALSE(lit(6.0, 0.1));  // not where an unsheared image would be
    EXPECT_FALSE(lit(5.0, 5.0));
    // Without images only the primary disks are drawn.
    s.periodic_images = false;
    s.box_frame = BoxFrame::Lab;
    const Image bare = shared_renderer().render(f, s);
    EXPECT_LT(bare.at(int(v.to_px_x(9.85)), int(v.to_px_y(5.0))).r, 50);
}

// A run sheared through box strain 0.5: the drawn cell leans on continuously (Box::shift()
// wraps from +L/2 to -L/2 there), in a window that stays put. The left edge of the outline at
// mid-height sits at x = gamma L / 2.
TEST(Scene, CellOutlineMovesContinuouslyThroughBoxStrainHalf) {
    const double l = 10;
    RenderStyle s;
    s.width = s.height = 400;
    s.overlay.enabled = false;
    s.background = {255, 255, 255, 255};
    s.disk_alpha = 0;
    s.outline_width = 0;
    s.box_color = {255, 0, 0, 255};
    double last_x = -1;
    View first{};
    for (double gamma = 0.40; gamma <= 0.601; gamma += 0.02) {
        const Frame f = test::manual_frame(l, {Vec2(5, 5)}, {0.1}, gamma);  // origin 0
        const Image img = shared_renderer().render(f, s);
        const View v = scene_view(f, s, 0, 0, s.width, s.height);
        if (gamma == 0.40) first = v;
        EXPECT_EQ(v.x0, first.x0);  // the same window in every frame
        EXPECT_EQ(v.x1, first.x1);
        const int row = int(v.to_px_y(0.5 * l));
        int px = -1;
        for (int x = 0; x < img.width && px < 0; ++x) {
            const Rgba c = img.at(x, row);
            if (c.r > 200 && c.g < 80 && c.b < 80) px = x;
        }
        ASSERT_GE(px, 0) << "no outline at mid-height, gamma " << gamma;
        const double x = v.x0 + (px + 0.5) * (v.x1 - v.x0) / s.width;
        EXPECT_NEAR(x, 0.5 * gamma * l, 0.1) << "gamma " << gamma;
        if (last_x >= 0) {
            EXPECT_NEAR(x - last_x, 0.02 * 0.5 * l, 0.08) << "gamma " << gamma;
        }
        last_x = x;
    }
    // A state that is not a run's frame (its origin is its own box strain) keeps the nearest
    // branch: strain 0.9 leans back by 0.1 L.
    Frame f = test::manual_frame(l, {Vec2(5, 5)}, {0.1}, 0.9);
    f.strain_origin = 0.9;
    EXPECT_NEAR(drawn_shift(f, BoxFrame::Sheared), -0.1 * l, 1e-12);
    EXPECT_EQ(drawn_shift(f, BoxFrame::Lab), 0.0);
}

TEST(Scene, ForceChainWidthGrowsWithForce) {
    const double l = 10;
    Frame f = test::manual_frame(l, {Vec2(2, 3), Vec2(6, 3), Vec2(2, 7), Vec2(6, 7)}, {1, 1, 1, 1});
    f.contacts = {{0, 1, Vec2(4, 0), 0.01, 1.0}, {2, 3, Vec2(4, 0), 0.03, 3.0}};
    RenderStyle s;
    s.width = s.height = 600;
    s.overlay.enabled = false;
    s.disk_alpha = 0;
    s.outline_width = 0;
    s.draw_box = false;
    s.contacts = ContactMode::ForceChains;
    s.chain_width = 0.2;
    s.chain_max_width = 5;
    s.chain_reference_force = 1.0;
    s.force_map = ColorMap::Gray;
    s.force_range = {0, 10};  // dark grey bonds on white
    s.zoom_region = {0, 0, l, l};
    const Image img = shared_renderer().render(f, s);
    const View v = scene_view(f, s, 0, 0, 600, 600);
    auto width_px = [&](double y) {
        const int x = int(v.to_px_x(4.0));
        const int yc = int(v.to_px_y(y));
        return test::count_different(img, s.background, x, yc - 60, x + 1, yc + 60);
    };
    const long w1 = width_px(3), w3 = width_px(7);
    const double expect1 = 0.2 / v.pixel_size();  // 0.2 sigma_S at f = <f>
    EXPECT_NEAR(double(w1), expect1, 2.0);
    EXPECT_NEAR(double(w3) / double(w1), 3.0, 0.35);
    // Hiding the weak network removes the f <= <f> bond only.
    s.weak = WeakForces::Hide;
    s.weak_threshold = 1.5;
    const Image strong = shared_renderer().render(f, s);
    const int x = int(v.to_px_x(4.0));
    EXPECT_EQ(test::count_different(strong, s.background, x, int(v.to_px_y(3)) - 30, x + 1,
                                    int(v.to_px_y(3)) + 30),
              0);
    EXPECT_GT(test::count_different(strong, s.background, x, int(v.to_px_y(7)) - 30, x + 1,
                                    int(v.to_px_y(7)) + 30),
              0);
}

TEST(Scene, SameFrameRenderedTwiceGivesSameBytes) {
    const Frame f = test::relaxed_frame(300, 0.86, 0.05);
    RenderStyle s;
    s.width = 960;
    s.height = 540;
    s.contacts = ContactMode::ForceChains;
    s.color_by = ColorBy::Pressure;
    StressStrainHistory h = {{0, 0, false}, {0.02, 1e-4, false}, {0.05, 2e-4, true}};
    const Image a = shared_renderer().render(f, s, &h);
    const Image b = shared_renderer().render(f, s, &h);
    EXPECT_TRUE(a == b);
    // A second renderer (a new context) gives the same bytes too.
    Renderer other;
    EXPECT_TRUE(other.render(f, s, &h) == a);
}

TEST(Scene, NonAffineDisplacementRemovesTheAffinePart) {
    Frame ref = test::manual_frame(10, {Vec2(1, 2), Vec2(5, 9.5)}, {1, 1});
    Frame cur = ref;
    cur.config.box.shear_affine(cur.config.positions, 0.1);
    cur.config.wrap();
    cur.config.positions(0, 0) += 0.05;  // the only non-affine motion
    const Positions d = non_affine_displacement(cur, ref);
    EXPECT_NEAR(d(0, 0), 0.05, 1e-12);
    EXPECT_NEAR(d(1, 0), 0.0, 1e-12);
    EXPECT_NEAR(d.col(1).norm(), 0.0, 1e-12);
}

TEST(Scene, ZoomOnParticleCentresIt) {
    const Frame f = test::relaxed_frame(200, 0.86);
    RenderStyle s;
    s.zoom_particle = 17;
    s.zoom_half_width = 3;
    const View v = scene_view(f, s, 0, 0, 400, 400);
    const Vec2 c = f.config.positions.col(17);
    EXPECT_NEAR(0.5 * (v.x0 + v.x1), c.x(), 1e-9);
    EXPECT_NEAR(0.5 * (v.y0 + v.y1), c.y(), 1e-9);
    EXPECT_NEAR(v.x1 - v.x0, 6.0, 1e-9);
    s.zoom_particle = 5000;
    EXPECT_THROW(scene_view(f, s, 0, 0, 400, 400), InputError);
}

}  // namespace
}  // namespace jam::viz

namespace jam::viz {
namespace {

TEST(Scene, SlowRenders4KUhd) {
    const Frame f = test::relaxed_frame(300, 0.86);
    RenderStyle s;
    s.width = 3840;
    s.height = 2160;
    s.contacts = ContactMode::ForceChains;
    const Image img = test::shared_renderer().render(f, s);
    EXPECT_EQ(img.width, 3840);
    EXPECT_EQ(img.height, 2160);
    EXPECT_GT(test::count_different(img, s.background, 0, 0, 2160, 2160), 2160 * 2160 / 2);
    s.width = 5000;
    EXPECT_THROW(test::shared_renderer().render(f, s), InputError);
}

}  // namespace
}  // namespace jam::viz
