// What a picture's key says and where: categorical keys (rigid clusters, the zoomed particle),
// colour bars that would label minimiser noise said in words instead, a clipped colour bar that
// knows its maximum, and the overlay laid out for a small frame. Checks on the legend the
// scene reports and on pixels of known colour, not on golden images.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "engine/analysis/rigidity.hpp"
#include "engine/math.hpp"
#include "viz/colormap.hpp"
#include "viz/scene.hpp"
#include "viz_fixtures.hpp"

namespace jam::viz {
namespace {

using test::shared_renderer;

SceneLegend legend_of(const Frame& f, const RenderStyle& s, const Frame* ref = nullptr) {
    Painter& p = shared_renderer().painter();
    p.begin(s.width, s.height, s.background);
    SceneRenderer scene(p);
    return scene.draw(f, ref, s, 0, 0, s.width, s.height);
}

Contact bond(const Frame& f, int i, int j, double force = 1.0) {
    Contact c;
    c.i = std::min(i, j);
    c.j = std::max(i, j);
    c.rij = f.config.box.minimum_image(
        Vec2(f.config.positions.col(c.j) - f.config.positions.col(c.i)));
    c.force = force;
    c.overlap = 0.01;
    return c;
}

// `wheels` rigid wheels (a hub and 6 rim disks, each rim disk bonded to the hub and to both
// rim neighbours), far apart: `wheels` rigid clusters of 7 disks, no rattler.
Frame wheels_frame(int wheels, double force = 1.0) {
    const double l = 12.0 * wheels;
    std::vector<Vec2> pos;
    for (int w = 0; w < wheels; ++w) {
        const Vec2 c(6 + 12 * w, 0.5 * l);
        pos.push_back(c);
        for (int k = 0; k < 6; ++k)
            pos.push_back(c + 1.6 * Vec2(std::cos(k * kPi / 3), std::sin(k * kPi / 3)));
    }
    Frame f = test::manual_frame(l, pos, std::vector<double>(pos.size(), 1.0));
    f.contacts.clear();
    for (int w = 0; w < wheels; ++w)
        for (int k = 0; k < 6; ++k) {
            f.contacts.push_back(bond(f, 7 * w, 7 * w + 1 + k, force));
            f.contacts.push_back(bond(f, 7 * w + 1 + k, 7 * w + 1 + (k + 1) % 6, force));
        }
    return f;
}

RenderStyle plain(int w, int h) {
    RenderStyle s;
    s.width = w;
    s.height = h;
    s.overlay.enabled = false;
    s.draw_box = false;
    s.outline_width = 0;
    return s;
}

TEST(Legend, RigidKeyNamesTheClustersAndNoColourStandsForTwo) {
    const Frame f = wheels_frame(8);
    RenderStyle s = plain(1200, 1200);  // a hub is 6 pixels across
    s.color_by = ColorBy::Rigid;
    const SceneLegend lg = legend_of(f, s);
    EXPECT_EQ(lg.key_title, "rigid clusters: 8");
    ASSERT_EQ(lg.key.size(), 7u);  // six clusters of their own, one entry for the rest
    EXPECT_EQ(lg.key[0].text, "cluster 1: 7 disks");
    EXPECT_EQ(lg.key[6].text, "2 smaller: 14 disks");
    std::set<std::tuple<int, int, int>> colours;
    for (const KeyEntry& e : lg.key) colours.insert({e.color.r, e.color.g, e.color.b});
    EXPECT_EQ(colours.size(), lg.key.size());
    // Every hub is drawn in the colour its key entry names.
    s.zoom_region = {0, 0, f.config.box.lx(), f.config.box.ly()};
    const Image img = shared_renderer().render(f, s);
    const View v = scene_view(f, s, 0, 0, s.width, s.height);
    const RigidityResult r = rigid_clusters(f);
    for (int w = 0; w < 8; ++w) {
        const Vec2 p = f.config.positions.col(7 * w);
        const Rgba got = img.at(int(v.to_px_x(p.x())), int(v.to_px_y(p.y())));
        const Rgba want = lg.key[std::min(r.cluster_of[7 * w], 6)].color;
        EXPECT_NEAR(got.r, want.r, 6) << "wheel " << w;
        EXPECT_NEAR(got.g, want.g, 6) << "wheel " << w;
        EXPECT_NEAR(got.b, want.b, 6) << "wheel " << w;
    }
}

TEST(Legend, NoiseIsSaidToBeZeroInsteadOfABar) {
    // Overlaps the minimiser leaves in a fluid: forces of 1e-15.
    const Frame f = wheels_frame(2, 1e-15);
    RenderStyle s = plain(400, 400);
    s.color_by = ColorBy::Pressure;
    s.contacts = ContactMode::ForceChains;
    const SceneLegend lg = legend_of(f, s);
    EXPECT_FALSE(lg.has_color_bar);
    EXPECT_NE(lg.color_note.find("p_i = 0"), std::string::npos) << lg.color_note;
    EXPECT_FALSE(lg.has_force_bar);
    EXPECT_NE(lg.force_note.find("no contact carries force"), std::string::npos);
    // With real forces the bars are back.
    const SceneLegend jammed = legend_of(wheels_frame(2, 1e-3), s);
    EXPECT_TRUE(jammed.has_color_bar);
    EXPECT_TRUE(jammed.has_force_bar);
    EXPECT_TRUE(jammed.color_note.empty());
}

TEST(Legend, ColourBarKnowsTheMaximumItClips) {
    const Frame ref = test::relaxed_frame(300, 0.86, 0.0);
    Frame f = ref;
    f.config.positions.col(17) += Vec2(0.1, 0.05);
    RenderStyle s = plain(400, 400);
    s.color_by = ColorBy::D2min;
    const SceneLegend lg = legend_of(f, s, &ref);
    ASSERT_TRUE(lg.has_color_bar);
    // The automatic range ends at the 98th percentile: the moved disk's neighbourhood is above.
    EXPECT_GT(lg.value_max, lg.range.hi);
    s.arrows = true;
    EXPECT_NE(legend_of(f, s, &ref).arrow_note.find("arrows: non-affine u"), std::string::npos);
}

TEST(Legend, ZoomMarksTheParticle) {
    const Frame f = test::relaxed_frame(300, 0.86, 0.0);
    RenderStyle s = plain(600, 600);
    s.zoom_particle = 17;
    const SceneLegend lg = legend_of(f, s);
    ASSERT_FALSE(lg.key.empty());
    EXPECT_EQ(lg.key.back().text, "particle 17");
    // The ring, just outside the disk: its colour at four points around it.
    const Image img = shared_renderer().render(f, s);
    const View v = scene_view(f, s, 0, 0, 600, 600);
    const Vec2 c = f.config.positions.col(17);
    const double rr = 0.5 * f.config.diameters[17] + 0.25;
    int on_ring = 0;
    for (int k = 0; k < 4; ++k) {
        const Vec2 p = c + rr * Vec2(std::cos(k * kPi / 2 + 0.3), std::sin(k * kPi / 2 + 0.3));
        const Rgba got = img.at(int(v.to_px_x(p.x())), int(v.to_px_y(p.y())));
        on_ring += std::abs(got.r - lg.key.back().color.r) < 30 &&
                   std::abs(got.g - lg.key.back().color.g) < 30 &&
                   std::abs(got.b - lg.key.back().color.b) < 30;
    }
    EXPECT_EQ(on_ring, 4);
}

// The quick look (320 x 180): the side panel holds the short HUD, the force bar and the
// stress-strain panel (its curve drawn in the panel's blue).
TEST(Legend, SmallFrameKeepsTheStressStrainPanel) {
    Frame f = test::relaxed_frame(300, 0.86, 0.0);
    f.obs.plastic = true;  // the HUD's extra "plastic event" row must not push the panel out
    StressStrainHistory h;
    for (int k = 0; k <= 50; ++k) h.push_back({1e-3 * k, 1e-4 * std::sin(0.2 * k), k % 7 == 3});
    RenderStyle s;
    s.width = 320;
    s.height = 180;
    s.contacts = ContactMode::ForceChains;
    const Image img = shared_renderer().render(f, s, &h);
    long blue = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = img.height; x < img.width; ++x) {
            const Rgba c = img.at(x, y);
            blue += std::abs(c.r - 0) < 40 && std::abs(c.g - 90) < 40 && std::abs(c.b - 170) < 40;
        }
    EXPECT_GT(blue, 20);
}

}  // namespace
}  // namespace jam::viz
