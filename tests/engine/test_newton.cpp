// FIRE then Newton (engine/newton.hpp) against FIRE alone: the same minimum (positions of the
// non-rattlers to 1e-10, energy and stress to 1e-12 relative) on plain, shear-stabilised and
// constant-pressure relaxations; the same AQS stress series and plastic events; the same
// phi_J0 from training. Rattlers are not compared: with no contacts at a minimum, where each
// stops is the minimiser's doing, not the energy's; and positions are compared up to a common
// translation (a zero mode; both minimisers keep the centre of mass of all disks, rattlers
// included, so the backbone's differs by the rattlers' different stops over N).
//
// For the same-minimum tests FIRE alone runs to mean |f| < 1e-15: at the default 1e-14 its own
// distance from the minimum along the soft modes is ~1e-12 in stress (measured: 1.1e-12 between
// FIRE at 1e-14 and FIRE at 1e-15 on seed 2), the size of the tolerance, while Newton's finish
// ends near 1e-15 (quadratic convergence).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/newton.hpp"
#include "engine/observables.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/training.hpp"

using namespace jam;

namespace {

struct Pair {
    Configuration fire, newton;
    MinimizeResult rf, rn;
};

Pair relax_both(const Configuration& start, const BoxDofs& dofs) {
    Pair p{start, start, {}, {}};
    EnergyModel mf, mn;
    FireParams tight;
    tight.ftol = 1e-15;
    tight.box_tol = 1e-15;
    p.rf = minimize_fire(p.fire, mf, {.fire = tight, .box = dofs});
    p.rn = minimize(p.newton, mn, {.newton = NewtonParams::on(), .box = dofs});
    return p;
}

void expect_same_minimum(const Pair& p) {
    ASSERT_TRUE(p.rf.converged());
    ASSERT_TRUE(p.rn.converged());
    // The finish must have been Newton's, or this compares FIRE with itself.
    EXPECT_TRUE(p.rn.newton);
    EXPECT_GT(p.rn.newton_stats.solves, 0);
    EXPECT_LT(p.rn.iterations, p.rf.iterations);
    EXPECT_NEAR(p.rn.energy, p.rf.energy, 1e-12 * std::abs(p.rf.energy));
    EXPECT_LT((p.rn.stress - p.rf.stress).norm(), 1e-12 * p.rf.stress.norm());
    const Box& bf = p.fire.box;
    const Box& bn = p.newton.box;
    EXPECT_NEAR(bn.lx(), bf.lx(), 1e-12 * bf.lx());
    EXPECT_NEAR(bn.strain(), bf.strain(), 1e-10);
    Configuration probe = p.fire;
    EnergyModel m;
    const std::vector<bool> rattler = find_rattlers(probe.size(), m.contacts(probe));
    auto diff = [&](int j) {
        return Vec2(bf.minimum_image(p.newton.positions.col(j) - p.fire.positions.col(j)));
    };
    Vec2 shift = Vec2::Zero();
    int compared = 0;
    for (int j = 0; j < p.fire.size(); ++j)
        if (!rattler[j]) shift += diff(j), ++compared;
    shift /= std::max(compared, 1);
    EXPECT_LT(shift.norm(), 1e-6);  // a translation by the rattlers' share, no more
    double worst = 0;
    for (int j = 0; j < p.fire.size(); ++j)
        if (!rattler[j]) worst = std::max(worst, (diff(j) - shift).norm());
    EXPECT_GT(compared, p.fire.size() / 2);
    EXPECT_LT(worst, 1e-10) << "largest non-rattler displacement between the two minima";
}

Configuration start(int n, double phi, std::uint64_t seed) {
    return random_packing({.n = n, .phi = phi, .seed = seed});
}

TEST(Newton, SameMinimumAsFirePlain) {
    for (std::uint64_t seed : {1, 2}) expect_same_minimum(relax_both(start(256, 0.90, seed), {}));
}

TEST(Newton, SameMinimumAsFireShearStabilised) {
    for (std::uint64_t seed : {3, 4})
        expect_same_minimum(relax_both(start(256, 0.88, seed), {.shear = true, .pressure = {}}));
}

TEST(Newton, SameMinimumAsFireConstantPressure) {
    expect_same_minimum(relax_both(start(256, 0.88, 5), {.shear = false, .pressure = 1e-2}));
    expect_same_minimum(relax_both(start(256, 0.88, 6), {.shear = true, .pressure = 2e-3}));
}

TEST(Newton, FinalHessianIsPositiveDefinite) {
    Configuration c = start(256, 0.90, 7);
    EnergyModel m;
    const MinimizeResult r = minimize(c, m, {.newton = NewtonParams::on()});
    ASSERT_TRUE(r.newton);
    EXPECT_TRUE(hessian_positive_definite(c, m));
    // One factorisation of the Newton model at the hand-over at least, and the final check.
    EXPECT_GE(r.newton_stats.factorizations, 2);
    EXPECT_GE(r.newton_stats.solves, 1);
}

TEST(Newton, DisabledIsExactlyFire) {
    Configuration a = start(128, 0.9, 8), b = a;
    EnergyModel ma, mb;
    NewtonParams off;
    off.enabled = false;
    const MinimizeResult ra = minimize_fire(a, ma, {});
    const MinimizeResult rb = minimize(b, mb, {.newton = off});
    EXPECT_EQ(a, b);
    EXPECT_EQ(ra.iterations, rb.iterations);
    EXPECT_EQ(rb.newton_stats.solves, 0);
    EXPECT_EQ(minimizer_name(off), "fire");
    EXPECT_EQ(minimizer_name(NewtonParams{}), "fire+newton");  // the default
    EXPECT_EQ(minimizer_name(NewtonParams::off()), "fire");
    EXPECT_EQ(minimizer_name(NewtonParams::on()), "fire+newton");
}

// FIRE on b (from the same start as `a`) handed over at 1e-4 and resumed with its FireState and
// model ends where the uninterrupted run `ra` left `a`, bit for bit, in as many iterations.
void expect_handover_resumes_exactly(Configuration& b, EnergyModel& mb, const Configuration& a,
                                     const MinimizeResult& ra) {
    FireState st;
    const MinimizeResult h = minimize_fire_handover(b, mb, {}, 1e-4, &st);
    ASSERT_TRUE(h.handed_over);
    const MinimizeResult rb = minimize_fire_handover(b, mb, {}, 0.0, &st);
    EXPECT_FALSE(rb.handed_over);
    EXPECT_EQ(h.iterations + rb.iterations, ra.iterations);
    EXPECT_EQ(a, b);
}

TEST(Newton, HandoverDoesNotChangeFiresPath) {
    // A FIRE run handed over and resumed (FireState, same configuration and model) continues
    // exactly as the uninterrupted run: the fallback path is FIRE's own.
    Configuration a = start(128, 0.9, 9), b = a;
    EnergyModel ma, mb;
    const MinimizeResult ra = minimize_fire(a, ma, {});
    expect_handover_resumes_exactly(b, mb, a, ra);
}

// A large system (N >= kSpatialOrderMin) is minimised with its particles stored in cell order
// (fire.cpp): the particles keep their order outside, the result is a minimum of c as it is
// (a fresh model finds the forces and energy FIRE reported), the model's list is not left
// naming the reordered particles, and a run handed over and resumed continues exactly.
TEST(Newton, LargeSystemInCellOrderKeepsParticlesAndResumesExactly) {
    const int n = NeighborList::kSpatialOrderMin + 500;
    Configuration a = start(n, 0.9, 10), b = a;
    const Configuration before = a;
    EnergyModel ma, mb;
    const MinimizeResult ra = minimize_fire(a, ma, {});
    ASSERT_EQ(ra.reason, StopReason::Converged);
    EXPECT_EQ(a.diameters, before.diameters);
    EXPECT_EQ(a.species, before.species);
    // Particles keep their places: nudged off the minimum by 1e-3, each relaxes back by about
    // that much (a particle put in another's place would move by a diameter).
    Configuration nudged = a;
    for (int j = 0; j < n; ++j)
        nudged.positions.col(j) += 1e-3 * Vec2(std::cos(0.7 * j), std::sin(1.3 * j));
    const Configuration start_nudged = nudged;
    EnergyModel mn;
    minimize_fire(nudged, mn, {});
    double moved = 0;
    for (int j = 0; j < n; ++j)
        moved = std::max(
            moved,
            nudged.box.minimum_image(Vec2(nudged.positions.col(j) - start_nudged.positions.col(j)))
                .norm());
    EXPECT_LT(moved, 0.05);
    EXPECT_TRUE(ma.neighbor_list().needs_rebuild(a));
    EnergyModel fresh;
    Positions f(2, n);
    ContactList contacts;
    const ForceResult r = fresh.evaluate(a, f, contacts);
    EXPECT_LT(mean_force(f), 1.01 * FireParams{}.ftol);
    EXPECT_NEAR(r.energy, ra.energy, 1e-12 * ra.energy);
    EXPECT_GT(contacts.size(), static_cast<size_t>(n));

    expect_handover_resumes_exactly(b, mb, a, ra);
}

// AQS at phi = 0.90 with dgamma = 1e-3: the stress series and the plastic events both ways.
void expect_same_shear_series(int n, std::uint64_t seed, int steps) {
    Configuration c = start(n, 0.90, seed);
    ProtocolContext ctx;
    ctx.newton.enabled = false;
    minimize(c, ctx.model, {.fire = ctx.fire, .newton = ctx.newton});
    ShearParams sp;
    sp.schedule.fixed_dgamma = 1e-3;
    sp.schedule.gamma_max = steps * 1e-3;
    sp.frame_every = 0;
    Configuration a = c, b = c;
    const ShearResult ra = shear(a, sp, ctx);
    ProtocolContext cn;
    cn.newton.enabled = true;
    const ShearResult rb = shear(b, sp, cn);
    ASSERT_EQ(ra.records.size(), rb.records.size());
    ASSERT_EQ(static_cast<int>(ra.records.size()), steps + 1);
    int plastic = 0, finished = 0;
    for (size_t k = 0; k < ra.records.size(); ++k) {
        const ShearRecord &x = ra.records[k], &y = rb.records[k];
        // 1e-9 of the stress scale (sigma_xy itself crosses zero).
        const double scale = std::max(std::abs(x.sigma_xy), x.pressure);
        EXPECT_NEAR(y.sigma_xy, x.sigma_xy, 1e-9 * scale) << "step " << k;
        EXPECT_EQ(y.plastic, x.plastic) << "step " << k;
        plastic += x.plastic;
        finished += y.newton_solves > 0;
    }
    EXPECT_GT(plastic, 0) << "no plastic event: the run tests too little";
    EXPECT_GT(finished, steps / 2) << "Newton finished too few steps";
}

TEST(Newton, SameAqsStressSeriesN256) { expect_same_shear_series(256, 1, 100); }

// Near jamming, step by step (what bench/bench_aqs_budget measures at N = 1156): a trained
// packing at phi_J0 + 1e-3 on the paper's schedule; at every step FIRE then Newton starts from
// FIRE alone's own start (the list built before the increment, as aqs_shear does) and must land
// on FIRE alone's minimum. A whole run is not compared: near jamming FIRE alone branches under
// round-off perturbations of its start too (the benchmark's control), so a run's later steps
// would compare two samples, not two minimisers. (Measured with mutants: a finish that stops at
// mean |f| < 1e-10 fails here on 3 of the 100 steps; at this depth and N even a hand-over at
// once, or a fallback that keeps Newton's state, still lands on FIRE's minima, so the test
// guards the finish's accuracy rather than its choice of the moment to hand over.)
TEST(Newton, SameMinimaStepByStepNearJamming) {
    Configuration c = start(256, 0.8395, 101);
    ProtocolContext ctx;
    ctx.newton = NewtonParams::off();
    TrainingParams tp;
    tp.phi_max = 0.86;
    const TrainingResult tr = train(c, tp, ctx);
    ASSERT_TRUE(tr.failure.empty()) << tr.failure;
    prepare_at_phi(c, tr.phi_j0 + 1e-3, true, ctx);
    const std::vector<double> inc = ShearSchedule{}.increments();
    NewtonCache cache;
    int plastic = 0, finished = 0, steps = 0;
    double prev = 0;
    for (size_t k = 0; k < 100 && k < inc.size(); ++k, ++steps) {
        ctx.model.neighbor_list().build(c);
        EnergyModel mb = ctx.model;
        c.box.shear_affine(c.positions, inc[k]);
        Configuration b = c;
        const MinimizeResult ra = minimize_fire(c, ctx.model, {.fire = ctx.fire});
        const MinimizeResult rb =
            minimize(b, mb, {.fire = ctx.fire, .newton = NewtonParams::on(), .cache = &cache});
        ASSERT_TRUE(ra.converged() && rb.converged()) << "step " << k;
        const double sxy = ra.stress(0, 1);
        const double scale = std::max(std::abs(sxy), pressure_from_stress(ra.stress));
        EXPECT_NEAR(rb.stress(0, 1), sxy, 1e-9 * scale) << "step " << k;
        EXPECT_NEAR(rb.energy, ra.energy, 1e-9 * ra.energy) << "step " << k;
        plastic += k > 0 && sxy - prev < -1e-3 * scale;
        finished += rb.newton;
        prev = sxy;
    }
    EXPECT_GT(plastic, 0) << "no plastic event: the run tests too little";
    EXPECT_GT(finished, steps / 2) << "Newton finished too few steps";
}

// The cache a protocol keeps from step to step (dof order, symbolic analyses) changes no bit:
// 40 AQS steps with one cache end on the same configuration as the same steps each with a
// fresh one (what a run resumed from a checkpoint has), and the chord steps do run (fewer
// model factorisations than Newton solves).
TEST(Newton, KeptCacheChangesNoBit) {
    Configuration c = start(256, 0.90, 4);
    {
        EnergyModel m;
        minimize_fire(c, m, {});
    }
    Configuration a = c, b = c;
    EnergyModel ma, mb;
    NewtonCache kept;
    long solves = 0, factorizations = 0, analyses_kept = 0, analyses_fresh = 0;
    for (int k = 0; k < 40; ++k) {
        ma.neighbor_list().build(a);
        mb.neighbor_list().build(b);
        a.box.shear_affine(a.positions, 1e-3);
        b.box.shear_affine(b.positions, 1e-3);
        const MinimizeResult ra = minimize(a, ma, {.newton = NewtonParams::on(), .cache = &kept});
        NewtonCache fresh;
        const MinimizeResult rb = minimize(b, mb, {.newton = NewtonParams::on(), .cache = &fresh});
        ASSERT_EQ(a, b) << "step " << k;
        EXPECT_EQ(ra.iterations, rb.iterations);
        EXPECT_EQ(ra.newton_stats.solves, rb.newton_stats.solves);
        solves += ra.newton_stats.solves;
        factorizations += ra.newton_stats.factorizations;
        analyses_kept += ra.newton_stats.analyses;
        analyses_fresh += rb.newton_stats.analyses;
    }
    EXPECT_GT(solves, 0);
    // Each finish factorises the model at least once and checks the end once: chord steps
    // make the model factorisations fewer than the solves.
    EXPECT_LT(factorizations - 40, solves);
    EXPECT_LE(analyses_kept, analyses_fresh);
}

TEST(Newton, SlowSameAqsStressSeriesN1156) {
    for (std::uint64_t seed : {1, 2, 3}) expect_same_shear_series(1156, seed, 200);
}

// Training both ways: phi_J0 on the 1e-6 grid. A training path is chaotic: a difference at
// round-off in one state (the two minimisers' minima agree to ~1e-12, not bit for bit) can make
// a later plastic step branch, after which the two are different samples of the same
// distribution. Returns how many seeds branched and fills the phi_J0 of both ways.
int branched_trainings(int n, double phi_max, int seeds, std::vector<double>* fire_phi = nullptr,
                       std::vector<double>* newton_phi = nullptr) {
    int branched = 0;
    for (int s = 0; s < seeds; ++s) {
        TrainingParams tp;
        tp.phi_max = phi_max;
        double phi_j[2];
        for (int way = 0; way < 2; ++way) {
            Configuration c = start(n, 0.8395, 100 + s);
            ProtocolContext ctx;
            ctx.newton.enabled = way == 1;
            const TrainingResult r = train(c, tp, ctx);
            EXPECT_TRUE(r.failure.empty()) << r.failure;
            if (way == 1) {
                EXPECT_GT(r.newton_solves, 0);
            }
            phi_j[way] = r.phi_j0;
        }
        if (fire_phi) fire_phi->push_back(phi_j[0]);
        if (newton_phi) newton_phi->push_back(phi_j[1]);
        if (std::abs(phi_j[0] - phi_j[1]) > 1e-9) {
            ++branched;
            std::printf("seed %d: phi_J0 %.7f (FIRE) vs %.7f (FIRE+Newton)\n", 100 + s, phi_j[0],
                        phi_j[1]);
        }
    }
    return branched;
}

TEST(Newton, SameTrainedPhiJ0N128) { EXPECT_EQ(branched_trainings(128, 0.86, 2), 0); }

// Eight seeds at N = 256: where paths branch, the two phi_J0 samples must agree within errors
// (means within three combined standard errors).
TEST(Newton, SlowSameTrainedPhiJ0DistributionN256) {
    std::vector<double> a, b;
    const int branched = branched_trainings(256, 0.9, 8, &a, &b);
    std::printf("%d of 8 training paths branched\n", branched);
    auto mean_err = [](const std::vector<double>& v) {
        double m = 0, q = 0;
        for (double x : v) m += x;
        m /= v.size();
        for (double x : v) q += (x - m) * (x - m);
        return std::pair<double, double>{m, std::sqrt(q / (v.size() - 1) / v.size())};
    };
    const auto [ma, ea] = mean_err(a);
    const auto [mb, eb] = mean_err(b);
    EXPECT_LT(std::abs(ma - mb), 3 * std::hypot(ea, eb) + 1e-9)
        << "FIRE " << ma << " +- " << ea << ", FIRE+Newton " << mb << " +- " << eb;
}

}  // namespace
