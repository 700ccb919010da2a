#include <gtest/gtest.h>

#include "engine/box.hpp"
#include "engine/errors.hpp"

using namespace jam;

TEST(Box, MinimumImageIsAntisymmetricAndShort) {
    for (double g : {0.0, 1e-9, 0.3, 1.7, -2.2, 5.0}) {
        Box b(10.0, 10.0, g);
        for (int k = 0; k < 50; ++k) {
            Vec2 d(std::sin(k * 1.3) * 17, std::cos(k * 0.7) * 23);
            Vec2 m = b.minimum_image(d), mm = b.minimum_image(-d);
            EXPECT_NEAR((m + mm).norm(), 0.0, 1e-12) << "gamma " << g;
            EXPECT_LE(std::abs(m.y()), 5.0 + 1e-12);
            EXPECT_LE(std::abs(m.x()), 5.0 + 1e-12);
        }
    }
}

TEST(Box, ZeroStrainIsPlainPeriodic) {
    Box b(4.0, 6.0);
    Vec2 m = b.minimum_image({3.5, -5.0});
    EXPECT_DOUBLE_EQ(m.x(), -0.5);
    EXPECT_DOUBLE_EQ(m.y(), 1.0);
}

TEST(Box, ImageOneCellUpIsShiftedByGammaLy) {
    Box b(10.0, 8.0, 0.25);  // shift = 0.25 * 8 = 2
    EXPECT_DOUBLE_EQ(b.shift(), 2.0);
    // A point just below the top and its neighbour just above the bottom, 2 to the right:
    Vec2 d = b.minimum_image(Vec2(0.0, 0.2) + b.image_offset(0, 1) - Vec2(0.0, 7.9));
    EXPECT_NEAR(d.x(), 2.0, 1e-12);
    EXPECT_NEAR(d.y(), 0.3, 1e-12);
}

TEST(Box, LargeStrainEqualsReducedStrain) {
    // Geometry depends on gamma L_y mod L_x only: gamma = 5.3 looks like 0.3 in a square box.
    Box a(10, 10, 5.3), b(10, 10, 0.3);
    EXPECT_NEAR(a.shift(), b.shift(), 1e-12);
    EXPECT_DOUBLE_EQ(a.strain(), 5.3);
}

TEST(Box, WrapIsIdempotentAndCountsImages) {
    Box b(10, 10, 0.4);
    Vec2 r(-3.0, 25.0);
    Eigen::Vector2i im(0, 0);
    b.wrap(r, &im);
    EXPECT_GE(r.x(), 0);
    EXPECT_LT(r.x(), 10);
    EXPECT_GE(r.y(), 0);
    EXPECT_LT(r.y(), 10);
    Vec2 back = r + b.image_offset(im(0), im(1));
    EXPECT_NEAR(back.x(), -3.0, 1e-12);
    EXPECT_NEAR(back.y(), 25.0, 1e-12);
    Vec2 r2 = r;
    b.wrap(r2);
    EXPECT_EQ(r, r2);
}

TEST(Box, AffineShearMovesXByDgammaY) {
    Box b(10, 10);
    Positions r(2, 2);
    r << 1, 2, 0, 5;
    b.shear_affine(r, 0.01);
    EXPECT_DOUBLE_EQ(r(0, 0), 1.0);
    EXPECT_DOUBLE_EQ(r(0, 1), 2.05);
    EXPECT_DOUBLE_EQ(b.strain(), 0.01);
}

TEST(Box, RejectsBadEdges) {
    EXPECT_THROW(Box(-1, 1), InputError);
    EXPECT_THROW(Box(1, 0), InputError);
}
