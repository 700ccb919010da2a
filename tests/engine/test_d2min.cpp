// D2_min (Falk & Langer 1998) and the non-affine field between two frames
// (engine/analysis/d2min.hpp): zero for any affine map, local for a single displaced disk,
// right across the Lees-Edwards boundary.
#include <gtest/gtest.h>

#include "engine/analysis/d2min.hpp"
#include "engine/errors.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

Frame frame_of(const Configuration& c) {
    Frame f;
    f.config = c;
    return f;
}

}  // namespace

TEST(D2min, AffineDeformationGivesZero) {
    for (double g0 : {0.0, 0.3, 2.7}) {
        const Configuration c0 = test::random_config(300, 0.85, 11, g0);
        Configuration c1 = c0;
        c1.box.shear_affine(c1.positions, 0.04);
        c1.box.scale_affine(c1.positions, 1.01);
        c1.wrap();  // wrapping must not matter
        const D2minResult r = d2min(frame_of(c0), frame_of(c1), {.radius = 2.5});
        ASSERT_EQ(r.d2min.size(), 300u);
        double worst = 0, worst_u = 0;
        for (int i = 0; i < 300; ++i) {
            EXPECT_TRUE(r.defined[i]);
            EXPECT_GE(r.neighbours[i], 3);
            worst = std::max(worst, r.d2min[i]);
            worst_u = std::max(worst_u, r.nonaffine.col(i).norm());
        }
        EXPECT_LT(worst, 1e-24) << g0;
        EXPECT_LT(worst_u, 1e-12) << g0;
        EXPECT_NEAR(r.affine(0, 1), 0.04 * 1.01, 1e-12);  // x += dgamma y, then the rescale
        EXPECT_NEAR(r.affine(0, 0), 1.01, 1e-14);
    }
}

TEST(D2min, OneDisplacedDiskLightsUpItselfAndItsNeighboursOnly) {
    for (double g : {0.0, 0.45}) {
        const Configuration c0 = test::random_config(300, 0.85, 12, g);
        // Pick a disk right at the top edge, so half its neighbours are across the sheared
        // boundary.
        int k = 0;
        for (int i = 0; i < c0.size(); ++i)
            if (c0.positions(1, i) > c0.positions(1, k)) k = i;
        Configuration c1 = c0;
        c1.positions.col(k) += Vec2(0.08, -0.05);
        const double radius = 2.5;
        const D2minResult r = d2min(frame_of(c0), frame_of(c1), {.radius = radius});
        int lit = 0, across = 0;
        for (int i = 0; i < c0.size(); ++i) {
            const Vec2 d = c0.box.minimum_image(Vec2(c0.positions.col(i) - c0.positions.col(k)));
            const bool near = i == k || d.norm() < radius;
            if (near) {
                EXPECT_GT(r.d2min[i], 1e-6) << "disk " << i << " at " << d.norm();
                ++lit;
                across += i != k && c0.positions(1, i) < 0.5 * c0.box.ly();
            } else {
                EXPECT_LT(r.d2min[i], 1e-24) << "disk " << i << " at " << d.norm();
            }
            const double u = r.nonaffine.col(i).norm();
            if (i == k)
                EXPECT_NEAR(u, Vec2(0.08, -0.05).norm(), 1e-12);
            else
                EXPECT_LT(u, 1e-12);
        }
        EXPECT_GT(lit, 10);
        EXPECT_GT(across, 2) << "neighbours across the Lees-Edwards boundary";
        EXPECT_EQ(r.argmax >= 0, true);
    }
}

TEST(D2min, NeighbourCountsEqualBruteForceMinimumImages) {
    const Configuration c0 = test::random_config(200, 0.8, 13, 1.3);
    const D2minResult r = d2min(frame_of(c0), frame_of(c0), {.radius = 3.0});
    for (int i = 0; i < c0.size(); ++i) {
        int count = 0;
        for (int j = 0; j < c0.size(); ++j)
            if (j != i &&
                c0.box.minimum_image(Vec2(c0.positions.col(j) - c0.positions.col(i))).norm() < 3.0)
                ++count;
        EXPECT_EQ(r.neighbours[i], count) << i;
    }
}

TEST(D2min, ContactsMadeAndBroken) {
    Frame a = frame_of(test::random_config(10, 0.5, 1)), b = a;
    auto contact = [](int i, int j) {
        Contact c;
        c.i = i;
        c.j = j;
        c.rij = Vec2::Zero();
        return c;
    };
    a.contacts = {contact(0, 1), contact(1, 2), contact(3, 4)};
    b.contacts = {contact(0, 1), contact(3, 4), contact(5, 6), contact(2, 7)};
    const D2minResult r = d2min(a, b, {.radius = 1.0});
    EXPECT_EQ(r.made, (std::vector<std::pair<int, int>>{{2, 7}, {5, 6}}));
    EXPECT_EQ(r.broken, (std::vector<std::pair<int, int>>{{1, 2}}));
}

TEST(D2min, LargestAndNonaffineSummary) {
    D2minResult r;
    r.d2min = {0.5, 3.0, 0.0, 2.0};
    r.nonaffine = Positions::Zero(2, 4);
    r.nonaffine.col(1) << 3.0, 4.0;  // |u| = 5
    r.nonaffine.col(3) << 0.0, 1.0;
    EXPECT_EQ(largest_d2min(r, 2), (std::vector<int>{1, 3}));
    EXPECT_EQ(largest_d2min(r, 10), (std::vector<int>{1, 3, 0, 2}));  // at most N
    EXPECT_TRUE(largest_d2min(r, 0).empty());
    // d2min() fills the |nonaffine| mean and maximum over all particles: one disk moved by
    // (0.03, 0.04) in a box that did not deform.
    const Frame a = frame_of(test::random_config(10, 0.5, 1));
    Frame b = a;
    b.config.positions(0, 4) += 0.03;
    b.config.positions(1, 4) += 0.04;
    const D2minResult m = d2min(a, b, {.radius = 2.0});
    EXPECT_NEAR(m.nonaffine_max, 0.05, 1e-12);
    EXPECT_NEAR(m.nonaffine_mean, 0.05 / 10, 1e-12);
}

TEST(D2min, BadInputIsRejected) {
    const Frame a = frame_of(test::random_config(10, 0.5, 1));
    const Frame b = frame_of(test::random_config(12, 0.5, 1));
    EXPECT_THROW(d2min(a, b), InputError);
    EXPECT_THROW(d2min(a, a, {.radius = -1}), InputError);
    EXPECT_THROW(d2min(a, a, {.radius = 100}), InputError);  // beyond half the box
}
