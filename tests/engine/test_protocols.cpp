// The paper's protocols at small N: schedule exactness, training gives a sensible, (nearly)
// isostatic jammed state, G from the slope equals G from the Hessian (the ensembles: tests/sweep).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <optional>

#include "engine/measure.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/linear_response.hpp"
#include "engine/protocols/phi_j_gamma.hpp"
#include "engine/protocols/training.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

TEST(ShearSchedule, IsExactlyThePapers) {
    ShearSchedule s;  // 1e-7 .. 1e-3 log-spaced (10 per decade), then 1e-3 to gamma = 1
    const std::vector<double> inc = s.increments();
    double g = 0;
    size_t k = 0;
    for (; k <= 40; ++k) {
        g += inc[k];
        EXPECT_NEAR(g, 1e-7 * std::pow(10.0, k / 10.0), 1e-12 * g) << "point " << k;
    }
    EXPECT_NEAR(inc[0], 1e-7, 1e-22);
    EXPECT_NEAR(g, 1e-3, 1e-15);
    for (; k < inc.size(); ++k) {
        EXPECT_NEAR(inc[k], 1e-3, 1e-15) << "step " << k;
        g += inc[k];
    }
    EXPECT_NEAR(g, 1.0, 1e-12);
    EXPECT_EQ(inc.size(), 41u + 999u);
    // Increments grow monotonically through the log part.
    // (The first increment reaches the first point from 0, so growth starts at the second.)
    for (size_t q = 2; q <= 40; ++q) EXPECT_GT(inc[q], inc[q - 1]);
    ShearSchedule fine;
    fine.dgamma_first = 1e-9;
    EXPECT_NEAR(fine.increments()[0], 1e-9, 1e-24);
}

TEST(ShearSchedule, CyclicReturnsToZero) {
    ShearSchedule s;
    s.amplitude = 0.01;
    s.fixed_dgamma = 1e-3;
    s.cycles = 2;
    const auto inc = s.increments();
    EXPECT_EQ(inc.size(), 2u * 40u);
    EXPECT_NEAR(std::accumulate(inc.begin(), inc.end(), 0.0), 0.0, 1e-15);
    double g = 0, gmax = 0, gmin = 0;
    for (double d : inc) g += d, gmax = std::max(gmax, g), gmin = std::min(gmin, g);
    EXPECT_NEAR(gmax, 0.01, 1e-15);
    EXPECT_NEAR(gmin, -0.01, 1e-15);
}

TEST(ShearSchedule, RejectsBadInput) {
    ShearSchedule s;
    s.gamma_max = -1;
    EXPECT_FALSE(s.problems().empty());
    ShearParams p;
    p.pressure = -1.0;
    EXPECT_FALSE(p.problems().empty());
}

TEST(Training, GivesSensiblePhiJ0AndIsostaticState) {
    Configuration c = random_packing({.n = 128, .phi = 0.8395, .seed = 4});
    ProtocolContext ctx;
    TrainingParams tp;
    tp.phi_max = 0.9;
    const TrainingResult r = train(c, tp, ctx);
    ASSERT_TRUE(std::isfinite(r.phi_j0));
    EXPECT_GT(r.phi_j0, 0.82);
    EXPECT_LT(r.phi_j0, 0.87);
    EXPECT_TRUE(r.failure.empty()) << r.failure;
    // The curve: compression to phi_max, then decompression to phi_J0 with U < 1e-16 only at the
    // end.
    EXPECT_NEAR(r.curve.front().phi, 0.8395, 1e-12);
    double top = 0;
    for (const auto& p : r.curve) top = std::max(top, p.phi);
    EXPECT_NEAR(top, 0.9, 1e-9);
    EXPECT_LT(r.curve.back().energy, 1e-16);
    EXPECT_GE(r.curve[r.curve.size() - 2].energy, 1e-16);
    // Just above phi_J0 the non-rattler network is (nearly) isostatic: N_c >= 2 (N - N_r) - 1.
    Configuration j = r.last_jammed;
    EnergyModel m;
    const Observables o = measure(j, m);
    EXPECT_GE(o.n_contacts_nr, 2 * (o.n - o.n_rattlers) - 1);
    EXPECT_LE(o.n_contacts_nr, 2 * (o.n - o.n_rattlers) + 4);
    EXPECT_NEAR(o.z, 4.0, 0.2);
}

TEST(Training, NotJammedAtDepthIsReported) {
    Configuration c = random_packing({.n = 64, .phi = 0.70, .seed = 1});
    ProtocolContext ctx;
    TrainingParams tp;
    tp.phi_max = 0.7005;
    tp.dphi_up = 1e-4;
    const TrainingResult r = train(c, tp, ctx);
    EXPECT_TRUE(std::isnan(r.phi_j0));
    EXPECT_NE(r.failure.find("not jammed"), std::string::npos);
}

TEST(LinearResponse, SlopeEqualsHessian) {
    Configuration c = random_packing({.n = 128, .phi = 0.87, .seed = 8});
    ProtocolContext ctx;
    minimize_fire(c, ctx.model, {.fire = ctx.fire, .box = {.shear = true}});
    const LinearResponse lr = linear_response(c, ctx.model);
    ShearParams sp;
    sp.schedule.gamma_max = 1e-6;
    const ShearResult sr = shear(c, sp, ctx);
    ASSERT_GE(sr.records.size(), 2u);
    EXPECT_NEAR(sr.g_slope(), lr.g, 1e-4 * lr.g);
    EXPECT_GT(lr.g_affine, lr.g);  // non-affine relaxation softens
    EXPECT_GT(lr.bulk, lr.g);
}

}  // namespace

namespace {

TEST(ShearResume, EndsBitForBitWhereUninterruptedRunEnds) {
    Configuration start = random_packing({.n = 96, .phi = 0.87, .seed = 21});
    ProtocolContext c0;
    minimize_fire(start, c0.model, {.fire = c0.fire, .box = {.shear = true}});
    ShearParams p;
    p.schedule.fixed_dgamma = 2e-3;
    p.schedule.gamma_max = 0.04;  // 20 steps
    // Uninterrupted.
    Configuration a = start;
    ProtocolContext ca;
    const ShearResult ra = shear(a, p, ca);
    // Interrupted after 9 steps (checkpoint copy), then resumed in a fresh context.
    Configuration b = start, saved;
    long saved_step = -1;
    ShearParams pb = p;
    pb.checkpoint_every = 9;
    pb.on_checkpoint = [&](const Configuration& c, long k, long) {
        if (saved_step < 0) saved = c, saved_step = k;
    };
    ProtocolContext cb;
    shear(b, pb, cb);
    ASSERT_EQ(saved_step, 9);
    ShearParams pr = p;
    pr.start_step = saved_step;
    ProtocolContext cr;
    Configuration resumed = saved;
    const ShearResult rr = shear(resumed, pr, cr);
    a.wrap();
    resumed.wrap();
    EXPECT_EQ(a.positions, resumed.positions);  // exact, not approximate
    EXPECT_EQ(a.box.strain(), resumed.box.strain());
    EXPECT_EQ(ra.records.back().sigma_xy, rr.records.back().sigma_xy);
    EXPECT_EQ(rr.records.front().step, 9);
    EXPECT_EQ(rr.records.size(), 12u);  // record 0 (the checkpointed state) + 11 steps
}

}  // namespace

#include "engine/protocols/stress_strain.hpp"

namespace {

TEST(Analysis, CrossoverStrainOfElasticToSofteningCurve) {
    // mu = gamma / (1 + sqrt(gamma/a)): slope 1 below a, 1/2 above, exactly 3/4 at gamma = a.
    for (double a : {1e-5, 3e-4}) {
        ShearSchedule s;
        s.gamma_max = 1e-3;
        std::vector<ShearRecord> rec(1);
        rec[0].pressure = 1e-3;
        double g = 0;
        for (double d : s.increments()) {
            g += d;
            ShearRecord r{};
            r.gamma = g;
            r.pressure = 1e-3;
            r.sigma_xy = 1e-3 * g / (1 + std::sqrt(g / a));
            rec.push_back(r);
        }
        EXPECT_NEAR(crossover_strain(rec), a, 0.02 * a);
    }
    std::vector<ShearRecord> elastic(10);
    for (int k = 0; k < 10; ++k)
        elastic[k].gamma = 1e-6 * k, elastic[k].pressure = 1, elastic[k].sigma_xy = 1e-6 * k;
    EXPECT_TRUE(std::isnan(crossover_strain(elastic)));
}

TEST(Analysis, JammingChangeClassifies) {
    std::vector<ShearRecord> rec(100);
    for (int k = 0; k < 100; ++k) rec[k].gamma = 0.01 * k, rec[k].pressure = k < 50 ? 0.0 : 1e-4;
    EXPECT_TRUE(jamming_change(rec).shear_jamming());
    EXPECT_FALSE(jamming_change(rec).shear_melting());
    for (auto& r : rec) r.pressure = r.pressure > 0 ? 0.0 : 1e-4;
    EXPECT_TRUE(jamming_change(rec).shear_melting());
}

}  // namespace

namespace {

TEST(ConstantPressureShear, HoldsPressureAndLetsDensityMove) {
    Configuration c = random_packing({.n = 96, .phi = 0.86, .seed = 31});
    ProtocolContext ctx;
    ctx.fire.box_tol = 1e-11;
    ShearParams p;
    p.pressure = 1e-3;
    p.schedule.fixed_dgamma = 5e-3;
    p.schedule.gamma_max = 0.05;
    const ShearResult r = shear(c, p, ctx);
    ASSERT_EQ(r.records.size(), 11u);
    EXPECT_TRUE(r.failure.empty()) << r.failure;
    double phimin = 1, phimax = 0;
    for (const ShearRecord& k : r.records) {
        EXPECT_NEAR(k.pressure, 1e-3, 1.01e-11) << "step " << k.step;
        phimin = std::min(phimin, k.phi), phimax = std::max(phimax, k.phi);
    }
    EXPECT_GT(phimax - phimin, 1e-6);  // dilatancy: phi(gamma) changes at fixed P
    EXPECT_GT(phimin, 0.8);
}

}  // namespace

namespace {

TEST(TrainingResume, EndsBitForBitWhereUninterruptedRunEnds) {
    const Configuration start = random_packing({.n = 64, .phi = 0.8395, .seed = 2});
    TrainingParams tp;
    tp.phi_max = 0.865;  // 255 compression steps, then the decompression
    Configuration a = start;
    ProtocolContext ca;
    const TrainingResult ra = train(a, tp, ca);
    ASSERT_TRUE(std::isfinite(ra.phi_j0));
    for (long at : {100L, 300L}) {  // once while compressing, once while decompressing
        std::optional<std::pair<Configuration, TrainingState>> saved;
        TrainingParams tb = tp;
        tb.checkpoint_every = at;
        tb.on_checkpoint = [&](const Configuration& c, const TrainingState& s) {
            if (!saved) saved.emplace(c, s);
        };
        Configuration b = start;
        ProtocolContext cb;
        train(b, tb, cb);
        ASSERT_TRUE(saved);
        EXPECT_EQ(saved->second.compressing, at < 256);
        TrainingParams tr = tp;
        tr.resume = saved->second;
        Configuration r = saved->first;
        ProtocolContext cr;
        const TrainingResult rr = train(r, tr, cr);
        EXPECT_EQ(rr.phi_j0, ra.phi_j0) << "checkpoint at step " << at;
        EXPECT_EQ(rr.steps, ra.steps);
        // The counts run on from the checkpoint: the totals of the uninterrupted run.
        EXPECT_EQ(rr.iterations, ra.iterations) << "checkpoint at step " << at;
        EXPECT_GT(ra.newton_solves, 0);
        EXPECT_EQ(rr.newton_solves, ra.newton_solves) << "checkpoint at step " << at;
        ASSERT_EQ(rr.curve.size(), ra.curve.size());
        EXPECT_EQ(rr.curve.back().energy, ra.curve.back().energy);
        Configuration x = ra.at_phi_j0.wrapped(), y = rr.at_phi_j0.wrapped();
        EXPECT_EQ(x.positions, y.positions);
    }
}

}  // namespace

namespace {

// Stops the run it watches once `at` frames of its protocol's steps arrived.
struct StopAfter : FrameSink {
    RunControl& control;
    long at;
    long seen = 0;
    StopAfter(RunControl& c, long k) : control(c), at(k) {}
    void consume(const FramePtr& f) override {
        if (f->step > 0 && ++seen == at) control.request_stop();
    }
};

TEST(ShearCheckpoint, WrittenWhenTheRunEndsOrIsStoppedAndResumesExactly) {
    Configuration start = random_packing({.n = 96, .phi = 0.87, .seed = 21});
    ProtocolContext c0;
    minimize_fire(start, c0.model, {.fire = c0.fire, .box = {.shear = true}});
    ShearParams p;
    p.schedule.fixed_dgamma = 2e-3;
    p.schedule.gamma_max = 0.04;  // 20 steps
    Configuration a = start;
    ProtocolContext ca;
    shear(a, p, ca);
    // Shorter than checkpoint_every: one checkpoint, of the last step.
    {
        std::vector<long> steps;
        ShearParams pb = p;
        pb.checkpoint_every = 1000;
        pb.on_checkpoint = [&](const Configuration&, long k, long) { steps.push_back(k); };
        Configuration b = start;
        ProtocolContext cb;
        shear(b, pb, cb);
        EXPECT_EQ(steps, std::vector<long>{20});
    }
    // Stopped after 7 steps: the checkpoint holds step 7, and resuming it ends where the
    // uninterrupted run ends, bit for bit.
    RunControl control;
    StopAfter stopper(control, 7);
    std::optional<std::pair<Configuration, long>> saved;
    ShearParams pb = p;
    pb.checkpoint_every = 1000;
    pb.on_checkpoint = [&](const Configuration& c, long k, long) { saved.emplace(c, k); };
    Configuration b = start;
    ProtocolContext cb;
    cb.control = &control;
    cb.sinks.push_back(&stopper);
    const ShearResult rb = shear(b, pb, cb);
    EXPECT_TRUE(rb.stopped);
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->second, 7);
    ShearParams pr = p;
    pr.start_step = saved->second;
    Configuration resumed = saved->first;
    ProtocolContext cr;
    shear(resumed, pr, cr);
    a.wrap();
    resumed.wrap();
    EXPECT_EQ(a.positions, resumed.positions);
    EXPECT_EQ(a.box.strain(), resumed.box.strain());
}

TEST(TrainingCheckpoint, WrittenWhenTheTrainingEndsAndContinuesToTheSamePhiJ0) {
    const Configuration start = random_packing({.n = 64, .phi = 0.8395, .seed = 2});
    TrainingParams tp;
    tp.phi_max = 0.865;
    std::optional<std::pair<Configuration, TrainingState>> saved;
    long calls = 0;
    tp.checkpoint_every = 100000;  // longer than the training
    tp.on_checkpoint = [&](const Configuration& c, const TrainingState& s) {
        saved.emplace(c, s);
        ++calls;
    };
    Configuration a = start;
    ProtocolContext ca;
    const TrainingResult ra = train(a, tp, ca);
    ASSERT_TRUE(std::isfinite(ra.phi_j0));
    ASSERT_EQ(calls, 1);
    EXPECT_EQ(saved->second.step, ra.steps);
    EXPECT_EQ(saved->second.curve.size(), ra.curve.size());
    // Continuing a finished training finds the same phi_J0 at once.
    TrainingParams tr = tp;
    tr.on_checkpoint = nullptr;
    tr.resume = saved->second;
    Configuration r = saved->first;
    ProtocolContext cr;
    const TrainingResult rr = train(r, tr, cr);
    EXPECT_EQ(rr.phi_j0, ra.phi_j0);
    EXPECT_EQ(rr.steps, ra.steps);
    EXPECT_EQ(rr.iterations, ra.iterations);
    EXPECT_EQ(rr.newton_solves, ra.newton_solves);
    EXPECT_FALSE(rr.stopped);
}

}  // namespace

#include "engine/protocols/phi_j_gamma.hpp"

namespace {

TEST(PhiJ, TriangularLatticeUnjamsAtTheCloseContactDensity) {
    // Equal unit disks on a triangular lattice touch at spacing 1: phi_c = pi / (2 sqrt 3). Above
    // it U/N = 3 (1 - a)^2 / 2 with a = sqrt(phi_c / phi), so U/N < u_jam = 1e-16 first within
    // ~2e-8 above phi_c; the fine steps (1e-6) stop at the first one below that.
    const double phi_c = kPi / (2 * std::sqrt(3.0));
    Configuration c = test::triangular_lattice(8, 8, 0.99);
    PhiJParams p;
    p.phi_max = 0.95;
    ProtocolContext ctx;
    const PhiJResult r = find_phi_j_fixed_strain(c, p, ctx);
    ASSERT_TRUE(r.found);
    EXPECT_LE(r.phi_j, phi_c + 3e-8);
    EXPECT_GT(r.phi_j, phi_c - p.dphi_fine);
    // From below (unjammed: compress, then the same decompression rule) it lands on the same.
    c.set_packing_fraction(0.9);
    ProtocolContext ctx2;
    const PhiJResult up = find_phi_j_fixed_strain(c, p, ctx2);
    ASSERT_TRUE(up.found);
    EXPECT_NEAR(up.phi_j, r.phi_j, p.dphi_fine);
}


}  // namespace
