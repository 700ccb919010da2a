// Ensembles (sweep/ensemble.hpp) at small N: static scaling P ~ dphi and G ~ dphi^0.5 over
// seeds, serial and threaded sweeps bit-identical, a replica resumed after any stage equal to the
// uninterrupted one, a replica equal to the protocols run one by one, with the whole pair model.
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
#include "sweep/ensemble.hpp"

using namespace jam;
using namespace jam::sweep;

namespace {

double exponent_of(const std::vector<Aggregate>& agg, Estimate Aggregate::*field) {
    std::vector<double> x, y;
    for (const Aggregate& a : agg) x.push_back(a.dphi), y.push_back((a.*field).mean);
    return fit_power_law(x, y).exponent;
}

TEST(StaticScaling, PressureLinearAndShearModulusSquareRoot) {
    SweepParams p;
    p.packing.n = 128;
    p.packing.seed = 11;
    p.seeds = 4;
    p.phi_maxes = {0.86};
    // Far enough above phi_J0 that N = 128 is out of the finite-size regime (dphi N^2 >> 1).
    p.dphis = {1e-3, 1e-2, 1e-1};
    const auto res = run_sweep(p, 2, nullptr);
    const auto agg = aggregate(res);
    ASSERT_EQ(agg.size(), 3u);
    for (const Aggregate& a : agg) EXPECT_GE(a.count, 3);  // at most one replica may not jam
    const double bp = exponent_of(agg, &Aggregate::pressure);
    const double bg = exponent_of(agg, &Aggregate::g_hessian);
    EXPECT_NEAR(bp, 1.0, 0.1) << "P ~ dphi^" << bp;
    // Small N with 4 seeds: G is noisy and lifted at the low end by finite size; the bound
    // still separates the square root from a constant (0) or a linear law (1).
    EXPECT_GT(bg, 0.25) << "G ~ dphi^" << bg;
    EXPECT_LT(bg, 0.7) << "G ~ dphi^" << bg;
}

TEST(Ensemble, SerialAndThreadedAreBitIdentical) {
    SweepParams p;
    p.packing.n = 64;
    p.seeds = 3;
    p.phi_maxes = {0.86};
    p.dphis = {1e-3};
    p.do_shear = true;
    p.shear.schedule.gamma_max = 0.01;
    const auto a = run_sweep(p, 1, nullptr);
    const auto b = run_sweep(p, 2, nullptr);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].seed, b[k].seed);
        EXPECT_EQ(std::isnan(a[k].phi_j0), std::isnan(b[k].phi_j0));
        if (std::isnan(a[k].phi_j0)) continue;
        EXPECT_EQ(a[k].phi_j0, b[k].phi_j0);
        ASSERT_EQ(a[k].points.size(), b[k].points.size());
        for (size_t q = 0; q < a[k].points.size(); ++q) {
            EXPECT_EQ(a[k].points[q].pressure, b[k].points[q].pressure);
            ASSERT_EQ(a[k].points[q].shear.size(), b[k].points[q].shear.size());
            for (size_t s = 0; s < a[k].points[q].shear.size(); ++s)
                EXPECT_EQ(a[k].points[q].shear[s].sigma_xy, b[k].points[q].shear[s].sigma_xy);
        }
    }
    // A replica run alone equals the same replica inside the sweep.
    const auto specs = sweep_replicas(p);
    const ReplicaResult alone = run_replica(p, specs[1], nullptr);
    EXPECT_EQ(alone.phi_j0, a[1].phi_j0);
}

// A replica resumed from the progress saved after any of its stages (training, each state
// point, the phi_J(gamma) leg) ends on the uninterrupted replica's bits, and saves only the
// stages after the one it resumed from.
TEST(Ensemble, ReplicaResumedAfterAnyStageEqualsTheUninterruptedOne) {
    SweepParams p;
    p.packing.n = 64;
    p.seeds = 1;
    p.phi_maxes = {0.86};
    p.dphis = {1e-3, 1e-2};
    p.do_shear = true;
    p.shear.schedule.gamma_max = 0.01;
    p.phij_gammas = {0, 0.005};
    std::vector<ReplicaProgress> saved;
    p.save_progress = [&](const ReplicaSpec&, const ReplicaProgress& g) { saved.push_back(g); };
    const ReplicaSpec spec = sweep_replicas(p)[0];
    const ReplicaResult whole = run_replica(p, spec, nullptr);
    ASSERT_TRUE(std::isfinite(whole.phi_j0));
    const int last = ReplicaProgress::last_stage(p);
    ASSERT_EQ(saved.size(), 4u);  // training, two states, phi_J(gamma) (no constant-pressure run)
    EXPECT_EQ(saved.back().stage, last);
    ASSERT_EQ(whole.points.size(), 2u);
    ASSERT_FALSE(whole.phij_gamma.empty());
    const std::vector<ReplicaProgress> stages = saved;
    for (size_t i = 0; i < stages.size(); ++i) {
        const ReplicaProgress& from = stages[i];
        saved.clear();
        SweepParams q = p;
        q.load_progress = [&](const ReplicaSpec&) { return std::optional<ReplicaProgress>(from); };
        const ReplicaResult r = run_replica(q, spec, nullptr);
        SCOPED_TRACE("resumed after stage " + std::to_string(from.stage));
        EXPECT_TRUE(r.failure.empty()) << r.failure;
        EXPECT_EQ(r.phi_j0, whole.phi_j0);
        EXPECT_EQ(r.training_curve.size(), whole.training_curve.size());
        ASSERT_EQ(r.points.size(), whole.points.size());
        for (size_t k = 0; k < r.points.size(); ++k) {
            EXPECT_EQ(r.points[k].pressure, whole.points[k].pressure);
            EXPECT_EQ(r.points[k].g_hessian, whole.points[k].g_hessian);
            ASSERT_EQ(r.points[k].shear.size(), whole.points[k].shear.size());
            for (size_t s = 0; s < r.points[k].shear.size(); ++s)
                EXPECT_EQ(r.points[k].shear[s].sigma_xy, whole.points[k].shear[s].sigma_xy);
        }
        EXPECT_EQ(r.phij_gamma, whole.phij_gamma);
        // Only the later stages ran (and were saved); a finished replica runs nothing.
        EXPECT_EQ(saved.size(), stages.size() - 1 - i);
    }
}

TEST(FitPowerLaw, RecoversExponentAndPrefactor) {
    std::vector<double> x{1e-4, 1e-3, 1e-2, 1e-1}, y;
    for (double v : x) y.push_back(0.29 * std::pow(v, 1.03));
    const PowerFit f = fit_power_law(x, y);
    EXPECT_NEAR(f.exponent, 1.03, 1e-12);
    EXPECT_NEAR(f.prefactor, 0.29, 1e-12);
    EXPECT_EQ(f.points, 4);
}

TEST(PhiJ, SweepReplicaEqualsTheProtocolsRunOneByOne) {
    SweepParams sp;
    sp.packing.n = 48;
    sp.training.phi_max = 0.86;
    sp.phi_maxes = {0.86};
    sp.dphis = {};
    sp.linear_response = false;
    sp.phij_gammas = {0.01, 0.0};
    sp.shear.schedule.fixed_dgamma = 2e-3;
    const ReplicaSpec spec = sweep_replicas(sp).front();
    const ReplicaResult rr = run_replica(sp, spec, nullptr);
    ASSERT_TRUE(rr.failure.empty()) << rr.failure;
    ASSERT_EQ(rr.phij_gamma.size(), 2u);
    // The same by hand: train, the state at phij_phi, probe; shear to 0.01, probe.
    RandomPackingParams rp = sp.packing;
    rp.seed = spec.seed;
    Configuration c = random_packing(rp);
    ProtocolContext ctx;
    TrainingParams tp = sp.training;
    const TrainingResult tr = train(c, tp, ctx);
    Configuration s = tr.at_phi_j0;
    prepare_at_phi(s, sp.phij_phi, true, ctx);
    ShearParams shp;
    shp.schedule.fixed_dgamma = 2e-3;
    shp.schedule.gamma_max = 0.01;
    std::vector<double> by_hand;
    shp.on_step = [&](const Configuration& at, long step, double) {
        if (step != 0 && step != 5) return;
        Configuration probe = at;
        ProtocolContext pc;
        by_hand.push_back(find_phi_j_fixed_strain(probe, sp.phij, pc).phi_j);
    };
    shear(s, shp, ctx);
    ASSERT_EQ(by_hand.size(), 2u);
    EXPECT_EQ(rr.phij_gamma[0].gamma, 0.0);
    EXPECT_NEAR(rr.phij_gamma[1].gamma, 0.01, 1e-12);
    EXPECT_EQ(rr.phij_gamma[0].phi_j, by_hand[0]);
    EXPECT_EQ(rr.phij_gamma[1].phi_j, by_hand[1]);
    EXPECT_GT(rr.phij_gamma[0].phi_j, 0.8);
}

TEST(Ensemble, ReplicaUsesTheWholePairModel) {
    // eps and skin reach the replica's model: the replica equals the protocols run by hand with
    // that model, and differs from the default model (so a dropped setting would show).
    SweepParams sp;
    sp.packing.n = 48;
    sp.phi_maxes = {0.86};
    sp.dphis = {1e-2};
    sp.linear_response = false;
    sp.model.eps = 2.0;
    sp.model.skin = 0.3;
    const ReplicaSpec spec = sweep_replicas(sp).front();
    const ReplicaResult rr = run_replica(sp, spec, nullptr);
    ASSERT_EQ(rr.points.size(), 1u);
    RandomPackingParams rp = sp.packing;
    rp.seed = spec.seed;
    Configuration c = random_packing(rp);
    ProtocolContext ctx;
    ctx.model = EnergyModel(make_potential(2.0, 2.0), 0.3);
    TrainingParams tp = sp.training;
    tp.phi_max = 0.86;
    const TrainingResult tr = train(c, tp, ctx);
    EXPECT_EQ(rr.phi_j0, tr.phi_j0);
    Configuration s = tr.at_phi_j0;
    prepare_at_phi(s, tr.phi_j0 + 1e-2, true, ctx);
    EXPECT_EQ(rr.points[0].pressure, measure(s, ctx.model).pressure);
    SweepParams plain = sp;
    plain.model.eps = 1.0;
    plain.model.skin = 0.2;
    const ReplicaResult r1 = run_replica(plain, spec, nullptr);
    ASSERT_EQ(r1.points.size(), 1u);
    EXPECT_GT(rr.points[0].pressure, 1.5 * r1.points[0].pressure);  // P scales with eps
}

}  // namespace
