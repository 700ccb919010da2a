// Minimiser postconditions (not trajectories): tolerances reached, energy decreased, stop reasons.
#include <gtest/gtest.h>

#include <string>

#include "engine/errors.hpp"
#include "engine/fire.hpp"
#include "engine/measure.hpp"
#include "engine/protocols/linear_response.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

TEST(Fire, ReachesPaperToleranceFromRandomStart) {
    for (const std::string& name : FireParams::algorithms()) {  // fire2, lammps, bitzek
        SCOPED_TRACE(name);
        Configuration c = test::random_config(128, 0.9, 3);
        EnergyModel m;
        const double e0 = test::total_energy(c);
        FireParams p;
        ASSERT_TRUE(p.set_algorithm(name));
        const MinimizeResult r = minimize_fire(c, m, {.fire = p});
        EXPECT_EQ(r.reason, StopReason::Converged);
        EXPECT_LT(r.mean_force, 1e-14);
        EXPECT_LT(r.energy, e0);
        Positions f(2, c.size());
        EnergyModel fresh;
        fresh.compute(c, f);
        EXPECT_LT(mean_force(f), 1e-14);  // an independent evaluation agrees
    }
}

TEST(Fire, MaxIterationsIsReported) {
    Configuration c = test::random_config(128, 0.9, 3);
    EnergyModel m;
    FireParams p;
    p.max_iterations = 10;
    const MinimizeResult r = minimize_fire(c, m, {.fire = p});
    EXPECT_EQ(r.reason, StopReason::MaxIterations);
    EXPECT_EQ(r.iterations, 10);
}

TEST(Fire, NonFiniteStopsWithReason) {
    Configuration c = test::random_config(32, 0.9, 3);
    c.diameters[0] = 1e300;  // absurd overlap energy -> inf
    EnergyModel m;
    FireParams p;
    EXPECT_THROW(minimize_fire(c, m, {.fire = p}),
                 InputError);  // the box is smaller than the cut-off
    Configuration d = test::random_config(32, 0.9, 3);
    EnergyModel m2(PowerLaw{1e308, 2.5});
    const MinimizeResult r = minimize_fire(d, m2, {.fire = p});
    EXPECT_EQ(r.reason, StopReason::NonFinite);
}

TEST(Fire, StopRequestIsHonoured) {
    Configuration c = test::random_config(500, 0.9, 3);
    EnergyModel m;
    RunControl ctl;
    ctl.request_stop();
    const MinimizeResult r = minimize_fire(c, m, {.control = &ctl});
    EXPECT_EQ(r.reason, StopReason::Stopped);
}

TEST(Fire, RejectsBadParameters) {
    Configuration c = test::random_config(32, 0.9, 3);
    EnergyModel m;
    FireParams p;
    p.dt = -1;
    p.f_dec = 2;
    try {
        minimize_fire(c, m, {.fire = p});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("dt must be positive"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("f_dec"), std::string::npos);
    }
}

TEST(Fire, ShearStabilisedRemovesResidualStress) {
    Configuration c = test::random_config(200, 0.88, 5);
    EnergyModel m;
    BoxDofs dofs;
    dofs.shear = true;
    const MinimizeResult r = minimize_fire(c, m, {.box = dofs});
    ASSERT_EQ(r.reason, StopReason::Converged);
    const Observables o = measure(c, m);
    EXPECT_LT(std::abs(o.sigma_xy), 1e-14);
    EXPECT_LT(o.mean_force, 1e-14);
    EXPECT_NE(c.box.strain(), 0.0);  // the box strain moved to relax the stress
    const LinearResponse lr = linear_response(c, m);
    EXPECT_GT(lr.g, 0.0);
}

TEST(Fire, ConstantPressureHitsTarget) {
    for (double p0 : {1e-2, 1e-4}) {
        Configuration c = test::random_config(200, 0.88, 9);
        EnergyModel m;
        BoxDofs dofs;
        dofs.pressure = p0;
        FireParams fp;
        fp.box_tol = 1e-12 * std::max(1.0, p0 * 1e4);
        const MinimizeResult r = minimize_fire(c, m, {.fire = fp, .box = dofs});
        ASSERT_EQ(r.reason, StopReason::Converged) << to_string(r.reason);
        const Observables o = measure(c, m);
        EXPECT_NEAR(o.pressure, p0, fp.box_tol * 1.01);
        EXPECT_LT(o.mean_force, 1e-14);
    }
}

std::uint64_t fnv_hash(const Positions& p) {
    std::uint64_t h = 1469598103934665603ull;
    const auto* bytes = reinterpret_cast<const unsigned char*>(p.data());
    for (size_t k = 0; k < sizeof(double) * p.size(); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
    return h;
}

TEST(Determinism, SameSeedSameBits) {
    auto run = [] {
        Configuration c = test::random_config(150, 0.9, 42);
        EnergyModel m;
        minimize_fire(c, m, {});
        return fnv_hash(c.positions);
    };
    EXPECT_EQ(run(), run());
    Configuration other = test::random_config(150, 0.9, 43);
    EnergyModel m;
    minimize_fire(other, m, {});
    EXPECT_NE(run(), fnv_hash(other.positions));
}

}  // namespace
