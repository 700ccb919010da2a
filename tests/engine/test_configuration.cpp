#include <gtest/gtest.h>

#include "engine/configuration.hpp"
#include "engine/errors.hpp"
#include "engine/rng.hpp"

using namespace jam;

namespace {

std::string error_of(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(RandomPacking, HasExactCompositionAndPhi) {
    const Configuration c = random_packing({.n = 1156, .phi = 0.8395, .seed = 5});
    EXPECT_EQ(c.size(), 1156);
    EXPECT_EQ(c.species.sum(), 578);
    EXPECT_NEAR(c.packing_fraction(), 0.8395, 1e-14);
    // phi = N * 1.16239 / L^2 for the 50:50 mixture (DESIGN.md).
    EXPECT_NEAR(c.box.area(), 1156 * kPi / 4 * (1 + 1.96) / 2 / 0.8395, 1e-9);
    EXPECT_TRUE(c.problems().empty());
    const Configuration d = random_packing({.n = 1156, .phi = 0.8395, .seed = 5});
    EXPECT_EQ(c, d);  // same seed, same packing
    const Configuration e = random_packing({.n = 1156, .phi = 0.8395, .seed = 6});
    EXPECT_FALSE(c == e);
}

TEST(RandomPacking, OtherRatiosAndFractions) {
    const Configuration c =
        random_packing({.n = 100, .phi = 0.8, .size_ratio = 2.0, .large_fraction = 0.3, .seed = 1});
    EXPECT_EQ(c.species.sum(), 30);
    EXPECT_DOUBLE_EQ(c.diameters.maxCoeff(), 2.0);
    Rng rng(3);
    const Configuration d = random_packing(std::vector<double>{1.0, 1.1, 1.2, 1.3}, 0.5, rng);
    EXPECT_EQ(d.size(), 4);
    EXPECT_NEAR(d.packing_fraction(), 0.5, 1e-14);
}

TEST(RandomPacking, RejectsImpossibleInputWithAllReasons) {
    const std::string m = error_of([] { random_packing({.n = 1, .phi = -0.2}); });
    EXPECT_NE(m.find("n must be at least 2"), std::string::npos) << m;
    EXPECT_NE(m.find("phi must be in"), std::string::npos) << m;
    // Too few particles for the box to hold the contact cut-off.
    EXPECT_NE(error_of([] { random_packing({.n = 2, .phi = 0.9}); }).find("smaller than twice"),
              std::string::npos);
}

TEST(Configuration, ValidateNamesTheProblem) {
    Configuration c = random_packing({.n = 50, .phi = 0.8, .seed = 1});
    c.positions(0, 3) = NAN;
    EXPECT_NE(error_of([&] { c.validate(); }).find("non-finite"), std::string::npos);
    c.positions(0, 3) = 1.0;
    c.diameters[7] = -1;
    EXPECT_NE(error_of([&] { c.validate(); }).find("particle 7"), std::string::npos);
    c.diameters[7] = 1;
    c.species.resize(3);
    EXPECT_NE(error_of([&] { c.validate(); }).find("species"), std::string::npos);
}

TEST(Configuration, SetPackingFractionIsAffine) {
    Configuration c = random_packing({.n = 50, .phi = 0.8, .seed = 1});
    const Positions before = c.positions;
    const double l = c.box.lx();
    c.set_packing_fraction(0.9);
    EXPECT_NEAR(c.packing_fraction(), 0.9, 1e-14);
    const double s = c.box.lx() / l;
    EXPECT_NEAR((c.positions - s * before).norm(), 0.0, 1e-12);
    EXPECT_THROW(c.set_packing_fraction(-1), InputError);
}

TEST(ReplicaSeed, DependsOnBaseAndIndexOnly) {
    EXPECT_EQ(replica_seed(1, 2), replica_seed(1, 2));
    EXPECT_NE(replica_seed(1, 2), replica_seed(1, 3));
    EXPECT_NE(replica_seed(1, 2), replica_seed(2, 2));
    Rng a(7), b(7);
    a.uniform();
    const std::string st = a.state();
    const double next = a.uniform();
    b.set_state(st);
    EXPECT_EQ(b.uniform(), next);
}

}  // namespace
