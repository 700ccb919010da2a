// The one mean / standard-error helper (sweep/mean_error.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/mean_error.hpp"

namespace jam::sweep {
namespace {

TEST(MeanError, IsTheUnbiasedStandardErrorAndSkipsNonFinite) {
    const MeanError m = mean_error({1.0, 2.0, 3.0, NAN, INFINITY});
    EXPECT_EQ(m.count(), 3);
    EXPECT_DOUBLE_EQ(m.mean(), 2.0);
    EXPECT_DOUBLE_EQ(m.err(), 1.0 / std::sqrt(3.0));  // s = 1
    EXPECT_TRUE(std::isnan(mean_error({5.0}).err()));
    EXPECT_TRUE(std::isnan(mean_error({}).mean()));
}

}  // namespace
}  // namespace jam::sweep
