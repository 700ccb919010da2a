// Force statistics (engine/analysis/force_stats.hpp) worked by hand on small contact lists.
#include <gtest/gtest.h>

#include "engine/analysis/force_stats.hpp"
#include "engine/errors.hpp"

using namespace jam;

namespace {

Contact contact(double f, Vec2 rij) {
    Contact c;
    c.i = 0;
    c.j = 1;
    c.force = f;
    c.rij = rij;
    return c;
}

}  // namespace

TEST(ForceStats, HandWorkedFourContacts) {
    Frame fr;
    // Forces 1, 1, 2, 4 (mean 2): two along x, two along y.
    fr.contacts = {contact(1, {1, 0}), contact(1, {-1, 0}), contact(2, {0, 1}), contact(4, {0, 2})};
    ForceStatsParams p;
    p.bins = 4;
    p.max_ratio = 2.0;  // bins of width 0.5 in f/<f>: [0,.5) [.5,1) [1,1.5) [1.5,2]
    p.tail_thresholds = {0.75, 1.5};
    const ForceStats s = force_stats(fr, p);
    EXPECT_EQ(s.n_contacts, 4);
    EXPECT_DOUBLE_EQ(s.mean, 2.0);
    EXPECT_DOUBLE_EQ(s.max, 4.0);
    EXPECT_DOUBLE_EQ(s.max_ratio, 2.0);
    EXPECT_EQ(s.count, (std::vector<int>{0, 2, 1, 1}));  // x = .5, .5, 1, 2
    EXPECT_DOUBLE_EQ(s.density[1], 2 / (4 * 0.5));
    EXPECT_DOUBLE_EQ(s.tail_fraction[0], 0.5);   // x = 1, 2 above 0.75
    EXPECT_DOUBLE_EQ(s.tail_fraction[1], 0.25);  // x = 2
    // Strong: f > <f> only the 4 (f = <f> is weak).
    EXPECT_EQ(s.n_strong, 1);
    EXPECT_EQ(s.n_weak, 3);
    EXPECT_DOUBLE_EQ(s.strong_force_share, 4.0 / 8.0);
    EXPECT_DOUBLE_EQ(s.strong_pressure_share, 8.0 / (1 + 1 + 2 + 8));  // |r| f
    EXPECT_DOUBLE_EQ(s.tail_beta, 1.0);                                // one x above 1, x - 1 = 1
    // Fabric: all contacts: half along x, half along y: isotropic.
    EXPECT_NEAR(s.all.anisotropy, 0.0, 1e-15);
    EXPECT_NEAR(s.all.tensor(0, 0), 0.5, 1e-15);
    EXPECT_EQ(s.all.contacts, 4);
    // Strong: one contact along y: fully anisotropic, axis at 90 degrees.
    EXPECT_EQ(s.strong.contacts, 1);
    EXPECT_NEAR(s.strong.anisotropy, 1.0, 1e-15);
    EXPECT_NEAR(s.strong.angle_deg, 90.0, 1e-12);
    // Weak: x, x, y: R = diag(2/3, 1/3), a = 1/3 along x.
    EXPECT_EQ(s.weak.contacts, 3);
    EXPECT_NEAR(s.weak.anisotropy, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(s.weak.angle_deg, 0.0, 1e-12);
}

TEST(ForceStats, FabricOfAnOrientedNetwork) {
    // Contacts at -45 degrees (the compressive axis of x += gamma y) and a few at +45.
    ContactList cl;
    for (int k = 0; k < 3; ++k) cl.push_back(contact(1, {1, -1}));
    cl.push_back(contact(1, {-2, -2}));
    const Fabric f = fabric_tensor(cl);
    // R = 3/4 (.5, -.5; -.5, .5) + 1/4 (.5, .5; .5, .5) = (.5, -.25; -.25, .5).
    EXPECT_NEAR(f.tensor(0, 1), -0.25, 1e-15);
    EXPECT_NEAR(f.anisotropy, 0.5, 1e-15);
    EXPECT_NEAR(f.angle_deg, -45.0, 1e-12);
}

TEST(ForceStats, HistogramIsADensityAndKeepsEveryContact) {
    Frame fr;
    for (int k = 1; k <= 100; ++k) fr.contacts.push_back(contact(0.01 * k * k, {1, 0.1 * k}));
    fr.contacts.push_back(contact(0.0, {1, 0}));  // not a force-bearing contact
    const ForceStats s = force_stats(fr, {.bins = 13});
    EXPECT_EQ(s.n_contacts, 100);
    int total = 0;
    double integral = 0;
    for (int k = 0; k < 13; ++k) {
        total += s.count[k];
        integral += s.density[k] * (s.edges[k + 1] - s.edges[k]);
    }
    EXPECT_EQ(total, 100);  // the largest lands in the last bin
    EXPECT_NEAR(integral, 1.0, 1e-12);
    EXPECT_NEAR(s.edges.back(), s.max_ratio, 1e-12);
    EXPECT_EQ(s.n_strong + s.n_weak, 100);
}

TEST(ForceStats, EmptyAndBadParams) {
    const ForceStats s = force_stats(Frame{});
    EXPECT_EQ(s.n_contacts, 0);
    EXPECT_EQ(s.mean, 0.0);
    EXPECT_THROW(force_stats(Frame{}, {.bins = 0}), InputError);
}
