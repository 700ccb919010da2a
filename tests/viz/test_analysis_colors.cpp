// The analysis colourings of the scene: color by rigid cluster (each cluster of >= 3 disks its
// categorical colour, largest first, floppy disks grey) and by D2_min against a reference
// frame (only the rearranged neighbourhood lit). Pixel checks at disk centres.
#include <gtest/gtest.h>

#include "engine/analysis/rigidity.hpp"
#include "engine/errors.hpp"
#include "viz/colormap.hpp"
#include "viz/scene.hpp"
#include "viz_fixtures.hpp"

#include <cmath>

namespace jam::viz {
namespace {

using test::shared_renderer;

RenderStyle flat_style(double l, int px) {
    RenderStyle s;
    s.width = s.height = px;
    s.outline_width = 0;
    s.draw_box = false;
    s.overlay.enabled = false;
    s.contacts = ContactMode::None;
    s.arrows = false;
    s.zoom_region = {0, 0, l, l};
    return s;
}

Contact bond(const Frame& f, int i, int j) {
    Contact c;
    c.i = i;
    c.j = j;
    c.rij = f.config.box.minimum_image(Vec2(f.config.positions.col(j) - f.config.positions.col(i)));
    c.force = 1;
    c.overlap = 0.01;
    return c;
}

bool near(Rgba a, Rgba b) {
    return std::abs(a.r - b.r) < 6 && std::abs(a.g - b.g) < 6 && std::abs(a.b - b.b) < 6;
}

TEST(AnalysisColors, RigidClustersGetTheirOwnColourFloppyGrey) {
    // Two wheels (a hub and 6 rim disks, every rim disk bonded to the hub and both rim
    // neighbours: rigid) joined through two disks x, y that each hold one bond to each wheel
    // (to different rim disks) and one to each other: a linkage, so x and y are in no rigid
    // cluster. Every disk has >= 3 bonds, so none is a rattler.
    const double l = 30;
    std::vector<Vec2> pos;
    for (Vec2 c : {Vec2(6, 10), Vec2(18, 10)}) {
        pos.push_back(c);
        for (int k = 0; k < 6; ++k)
            pos.push_back(c + 1.6 * Vec2(std::cos(k * kPi / 3), std::sin(k * kPi / 3)));
    }
    pos.push_back({12, 9.3});   // x: 14
    pos.push_back({12, 10.7});  // y: 15
    Frame f = test::manual_frame(l, pos, std::vector<double>(pos.size(), 1.0));
    f.contacts.clear();
    for (int w : {0, 7})
        for (int k = 0; k < 6; ++k) {
            f.contacts.push_back(bond(f, w, w + 1 + k));
            f.contacts.push_back(bond(f, w + 1 + k, w + 1 + (k + 1) % 6));
        }
    // x to rim disks 1 (A) and 11 (B), y to rim disks 2 (A) and 12 (B): no triangle, a
    // four-bar linkage between the wheels.
    f.contacts.push_back(bond(f, 1, 14));
    f.contacts.push_back(bond(f, 11, 14));
    f.contacts.push_back(bond(f, 2, 15));
    f.contacts.push_back(bond(f, 12, 15));
    f.contacts.push_back(bond(f, 14, 15));
    for (Contact& c : f.contacts)
        if (c.i > c.j) std::swap(c.i, c.j), c.rij = -c.rij;
    const RigidityResult r = rigid_clusters(f);
    ASSERT_EQ(r.n_rattlers, 0);
    ASSERT_EQ(r.n_clusters, 2);
    EXPECT_EQ(r.largest_cluster, 7);
    EXPECT_EQ(r.cluster_of[14], -1);
    EXPECT_EQ(r.cluster_of[15], -1);
    EXPECT_NE(r.cluster_of[0], r.cluster_of[7]);

    RenderStyle s = flat_style(l, 600);
    s.color_by = ColorBy::Rigid;
    const Image img = shared_renderer().render(f, s);
    const View v = scene_view(f, s, 0, 0, 600, 600);
    for (int i = 0; i < f.config.size(); ++i) {
        const Vec2 p = f.config.positions.col(i);
        const Rgba got = img.at(int(v.to_px_x(p.x())), int(v.to_px_y(p.y())));
        const Rgba want = r.cluster_of[i] >= 0 ? categorical(r.cluster_of[i]) : s.floppy_color;
        EXPECT_TRUE(near(got, want)) << "disk " << i << " cluster " << r.cluster_of[i] << ": "
                                     << int(got.r) << "," << int(got.g) << "," << int(got.b);
    }
}

TEST(AnalysisColors, D2minLightsTheRearrangedNeighbourhood) {
    const Frame ref = test::relaxed_frame(300, 0.86, 0.0);
    Frame f = ref;
    const int k = 17;
    f.config.positions.col(k) += Vec2(0.1, 0.05);
    RenderStyle s = flat_style(f.config.box.lx(), 600);
    s.color_by = ColorBy::D2min;
    s.rattlers = RattlerStyle::AsOthers;
    EXPECT_THROW(shared_renderer().render(f, s), InputError);  // needs a reference
    const Image img = shared_renderer().render(f, s, nullptr, &ref);
    const View v = scene_view(f, s, 0, 0, 600, 600);
    auto at = [&](int i) {
        const Vec2 p = f.config.positions.col(i);
        return img.at(int(v.to_px_x(p.x())), int(v.to_px_y(p.y())));
    };
    EXPECT_TRUE(near(at(k), sample(s.color_map, 1.0)));
    int dark = 0;
    for (int i = 0; i < f.config.size(); ++i) {
        const Vec2 d = f.config.box.minimum_image(
            Vec2(ref.config.positions.col(i) - ref.config.positions.col(k)));
        if (d.norm() > 3.5) dark += near(at(i), sample(s.color_map, 0.0));
    }
    EXPECT_GT(dark, 200);
}

}  // namespace
}  // namespace jam::viz
