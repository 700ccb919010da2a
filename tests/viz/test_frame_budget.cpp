// Frame budgets (record frames=K): which steps of a run a movie draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/protocols/aqs_shear.hpp"
#include "viz/sinks.hpp"

namespace jam::viz {
namespace {

std::vector<double> strains(const std::vector<double>& inc) {
    std::vector<double> s{0};
    for (double d : inc) s.push_back(s.back() + std::fabs(d));
    return s;
}

TEST(FrameBudget, PaperScheduleGetsExactlyTheBudgetEvenInStrainAndLogSpacedBelowTheSwitch) {
    ShearSchedule sch;  // the paper's: 1e-7 .. 1e-3 log-spaced, then steps of 1e-3
    sch.gamma_max = 0.3;
    const auto inc = sch.increments();
    const auto s = strains(inc);
    const long n = static_cast<long>(inc.size());
    ASSERT_GT(n + 1, 300);
    const auto picked = pick_frames(inc, sch.gamma_switch, 300);
    ASSERT_EQ(picked.size(), 300u);
    EXPECT_EQ(picked.front(), 0);
    EXPECT_EQ(picked.back(), n);
    EXPECT_TRUE(std::is_sorted(picked.begin(), picked.end()));
    // The log part: consecutive picked strains have (about) the same ratio.
    std::vector<double> log_part, lin_part;
    for (long k : picked) (s[k] <= 1e-3 * (1 + 1e-9) ? log_part : lin_part).push_back(s[k]);
    ASSERT_GE(log_part.size(), 20u);  // about a tenth of the budget
    ASSERT_LE(log_part.size(), 40u);
    std::vector<double> ratios;
    for (size_t i = 2; i < log_part.size(); ++i) ratios.push_back(log_part[i] / log_part[i - 1]);
    const auto [rmin, rmax] = std::minmax_element(ratios.begin(), ratios.end());
    EXPECT_LT(*rmax / *rmin, 1.4);  // log steps of 10^(1/10) or 10^(2/10): even within one step
    // The linear part: gaps in strain even to within one schedule step (1e-3).
    std::vector<double> gaps;
    for (size_t i = 1; i < lin_part.size(); ++i) gaps.push_back(lin_part[i] - lin_part[i - 1]);
    const auto [gmin, gmax] = std::minmax_element(gaps.begin(), gaps.end());
    EXPECT_LE(*gmax - *gmin, 1e-3 + 1e-12);
    const double mean_gap = (0.3 - 1e-3) / static_cast<double>(lin_part.size());
    EXPECT_NEAR(*gmax, mean_gap, 1e-3 + 1e-12);
}

TEST(FrameBudget, ShortRunGivesTheLinearSurplusToTheLogPart) {
    ShearSchedule sch;
    sch.gamma_max = 0.02;  // 41 log points and 19 steps of 1e-3
    const auto inc = sch.increments();
    const auto picked = pick_frames(inc, sch.gamma_switch, 40);
    EXPECT_EQ(picked.size(), 40u);
    EXPECT_EQ(picked.back(), static_cast<long>(inc.size()));
}

TEST(FrameBudget, EveryStepWhenTheRunFitsAndEvenStepsForConstantIncrements) {
    const std::vector<double> inc(50, 1e-3);
    EXPECT_EQ(pick_frames(inc, 0, 100).size(), 51u);
    EXPECT_EQ(pick_frames(inc, 0, 0).size(), 51u);  // 0: no budget
    const auto p = pick_frames(inc, 0, 11);
    ASSERT_EQ(p.size(), 11u);
    for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], static_cast<long>(5 * i));
    // Cyclic: back and forth, evenly in accumulated |strain|.
    ShearSchedule cyc;
    cyc.amplitude = 0.01;
    cyc.fixed_dgamma = 1e-3;
    cyc.cycles = 2;
    const auto c = pick_frames(cyc.increments(), 0, 21);
    ASSERT_EQ(c.size(), 21u);
    for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i], static_cast<long>(4 * i));
}

struct CollectSink : FrameSink {
    std::vector<long> steps;
    bool finished = false;
    void consume(const FramePtr& f) override { steps.push_back(f->step); }
    void finish() override { finished = true; }
};

FramePtr frame(const std::string& protocol, long step) {
    auto f = std::make_shared<Frame>();
    f->protocol = protocol;
    f->step = step;
    return f;
}

TEST(FrameBudget, SinkPassesThePlannedStepsOfTheRunAndEverythingElse) {
    auto inner = std::make_unique<CollectSink>();
    CollectSink* c = inner.get();
    FrameBudgetSink sink(std::move(inner), 11);
    for (long k = 0; k < 5; ++k) sink.consume(frame("train", k));  // no plan: all pass
    const std::vector<double> inc(50, 1e-3);
    sink.set_plan("shear", inc, 0);
    for (long k = 0; k <= 50; ++k) sink.consume(frame("shear", k));
    for (long k = 0; k < 3; ++k) sink.consume(frame("minimize", k));  // another run: all pass
    sink.finish();
    EXPECT_TRUE(c->finished);
    std::vector<long> want = {0, 1, 2, 3, 4};
    for (long k = 0; k <= 50; k += 5) want.push_back(k);
    for (long k = 0; k < 3; ++k) want.push_back(k);
    EXPECT_EQ(c->steps, want);
}

}  // namespace
}  // namespace jam::viz
