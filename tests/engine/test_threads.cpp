// Threads inside one replica (EnergyModel::set_threads): the force pass, FIRE, the Newton
// finish and whole protocols give the same bits on 1, 2 and 3 threads. One thread is the serial
// pass, so these also pin the threaded pass to the serial one's results.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <vector>

#include "engine/model_params.hpp"
#include "engine/newton.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/training.hpp"
#include "engine/thread_pool.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

bool same_bits(const Eigen::Ref<const Eigen::MatrixXd>& a,
               const Eigen::Ref<const Eigen::MatrixXd>& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Pass {
    Positions forces;
    ForceResult result;
};

// One force pass on threads `t` (every size threaded: min_particles 0).
Pass force_pass(Configuration c, const Potential& pot, int t) {
    EnergyModel m(pot);
    m.set_threads(t, 0);
    Pass p;
    p.forces.resize(2, c.size());
    p.result = m.compute(c, p.forces);
    return p;
}

// Index-ordered and cell-ordered lists (above kSpatialOrderMin), harmonic (the vectorised
// kernel) and Hertzian (the generic one), on a sheared box.
TEST(Threads, ForcePassSameBitsOnAnyThreadCount) {
    for (int n : {300, NeighborList::kSpatialOrderMin + 100})
        for (double alpha : {2.0, 2.5}) {
            SCOPED_TRACE(testing::Message() << "N = " << n << ", alpha = " << alpha);
            const Configuration c = test::random_config(n, 0.88, 7, 0.3);
            const Potential pot = make_potential(alpha, 1.0);
            const Pass one = force_pass(c, pot, 1);
            ASSERT_GT(one.result.n_contacts, n / 2);
            for (int t : {2, 3, 8}) {
                const Pass p = force_pass(c, pot, t);
                EXPECT_TRUE(same_bits(p.forces, one.forces)) << t << " threads";
                EXPECT_TRUE(same_bits(p.result.energy, one.result.energy)) << t << " threads";
                EXPECT_TRUE(same_bits(p.result.virial, one.result.virial)) << t << " threads";
                EXPECT_EQ(p.result.n_contacts, one.result.n_contacts);
            }
        }
}

// The list a threaded build makes is the serial one, entry for entry (the force pass's bits
// depend on its order), in index and in cell order; the rebuild test decides alike.
TEST(Threads, NeighborListSameOnAnyThreadCount) {
    for (int n : {300, NeighborList::kSpatialOrderMin + 100}) {
        SCOPED_TRACE(testing::Message() << "N = " << n);
        const Configuration start = test::random_config(n, 0.88, 9, 0.3);
        Configuration c1 = start;
        NeighborList one(0.2);
        one.build(c1);
        for (int t : {2, 3}) {
            Configuration c = start;
            NeighborList l(0.2);
            l.set_threads(t, 0);
            l.build(c);
            ASSERT_EQ(l.pairs().size(), one.pairs().size());
            EXPECT_EQ(l.starts(), one.starts());
            EXPECT_EQ(l.order(), one.order());
            EXPECT_EQ(l.most_pairs(), one.most_pairs());
            bool same = true;
            for (size_t k = 0; k < l.pairs().size(); ++k) {
                const NeighborPair &a = l.pairs()[k], &b = one.pairs()[k];
                same = same && a.i == b.i && a.j == b.j && a.nx == b.nx && a.ny == b.ny &&
                       a.image == b.image && same_bits(a.s, b.s) && same_bits(a.inv_s, b.inv_s);
            }
            EXPECT_TRUE(same) << t << " threads";
            // Moved by just under and just over what the skin allows.
            for (double d : {0.049, 0.051}) {
                Configuration moved = c;
                moved.positions.col(n / 2).x() += d * 2;
                EXPECT_EQ(l.needs_rebuild(moved), one.needs_rebuild(moved)) << d;
            }
        }
    }
}

// Every task of every run exactly once, runs back to back (a worker late from one run must not
// take a task of the next), with more tasks than threads and fewer.
TEST(Threads, PoolRunsEveryTaskOnce) {
    for (int threads : {2, 3, 5}) {
        ThreadPool pool(threads);
        EXPECT_EQ(pool.threads(), threads);
        std::vector<std::atomic<int>> hits(97);
        long expected = 0;
        for (int run = 0; run < 2000; ++run) {
            const int tasks = run % 97 + 1;
            pool.run(tasks, [&](int k) { hits[static_cast<size_t>(k)].fetch_add(1); });
            expected += tasks;
        }
        long total = 0;
        for (int k = 0; k < 97; ++k) {
            const int runs_with_k = [&] {
                int r = 0;
                for (int run = 0; run < 2000; ++run) r += run % 97 + 1 > k;
                return r;
            }();
            EXPECT_EQ(hits[static_cast<size_t>(k)].load(), runs_with_k) << "task " << k;
            total += hits[static_cast<size_t>(k)].load();
        }
        EXPECT_EQ(total, expected);
    }
}

// The threshold keeps small systems serial; a system at or above it is threaded.
TEST(Threads, SmallSystemsRunSerially) {
    EnergyModel m;
    EXPECT_FALSE(m.threaded(100000));  // one thread by default
    m.set_threads(4);
    EXPECT_FALSE(m.threaded(EnergyModel::kThreadMinParticles - 1));
    EXPECT_TRUE(m.threaded(EnergyModel::kThreadMinParticles));
    ModelParams mp;
    mp.threads = 0;
    EXPECT_FALSE(mp.problems().empty());
    mp.threads = 3;
    EXPECT_EQ(make_energy_model(mp).threads(), 3);
}

// An AQS run at N = 1156 (the default threshold threads it) from a relaxed start: a few steps
// of FIRE and the Newton finish; every record and the final positions bit for bit.
TEST(Threads, AqsRunN1156SameBitsOn1To3Threads) {
    Configuration start = random_packing({.n = 1156, .phi = 0.90, .seed = 3});
    ASSERT_GE(start.size(), EnergyModel::kThreadMinParticles);
    {  // relaxed once (the run relaxes its start again: a few iterations)
        EnergyModel m;
        ASSERT_TRUE(minimize(start, m, {.newton = NewtonParams::on()}).converged());
    }
    auto run = [&](int t) {
        Configuration c = start;
        ProtocolContext ctx;
        ctx.model.set_threads(t);
        ShearParams sp;
        sp.schedule.gamma_max = 4e-4;
        sp.schedule.fixed_dgamma = 1e-4;
        ShearResult r = shear(c, sp, ctx);
        return std::pair{c, r};
    };
    const auto [c1, r1] = run(1);
    ASSERT_TRUE(r1.failure.empty()) << r1.failure;
    ASSERT_EQ(r1.records.size(), 5u);
    for (int t : {2, 3}) {
        SCOPED_TRACE(testing::Message() << t << " threads");
        const auto [c, r] = run(t);
        EXPECT_TRUE(same_bits(c.positions, c1.positions));
        EXPECT_TRUE(same_bits(c.box.strain(), c1.box.strain()));
        ASSERT_EQ(r.records.size(), r1.records.size());
        for (size_t k = 0; k < r.records.size(); ++k) {
            EXPECT_TRUE(same_bits(r.records[k].energy, r1.records[k].energy)) << "step " << k;
            EXPECT_TRUE(same_bits(r.records[k].sigma_xy, r1.records[k].sigma_xy)) << "step " << k;
            EXPECT_TRUE(same_bits(r.records[k].pressure, r1.records[k].pressure)) << "step " << k;
            EXPECT_EQ(r.records[k].iterations, r1.records[k].iterations) << "step " << k;
        }
    }
}

// A short training at N = 256 (threaded below the default threshold: min_particles 0),
// shear-stabilised relaxations with the Newton finish: the whole U(phi) curve and phi_J0.
TEST(Threads, TrainingN256SameBitsOn1To3Threads) {
    const Configuration start = random_packing({.n = 256, .phi = 0.8395, .seed = 5});
    auto run = [&](int t) {
        Configuration c = start;
        ProtocolContext ctx;
        ctx.model.set_threads(t, 0);
        TrainingParams tp;
        tp.phi_max = 0.8425;
        tp.dphi_up = 1e-3;
        tp.dphi_down = 1e-3;
        TrainingResult r = train(c, tp, ctx);
        return std::pair{c, r};
    };
    const auto [c1, r1] = run(1);
    ASSERT_TRUE(r1.failure.empty()) << r1.failure;
    ASSERT_GE(r1.curve.size(), 4u);
    for (int t : {2, 3}) {
        SCOPED_TRACE(testing::Message() << t << " threads");
        const auto [c, r] = run(t);
        EXPECT_TRUE(same_bits(c.positions, c1.positions));
        EXPECT_TRUE(same_bits(r.phi_j0, r1.phi_j0));
        EXPECT_EQ(r.iterations, r1.iterations);
        ASSERT_EQ(r.curve.size(), r1.curve.size());
        for (size_t k = 0; k < r.curve.size(); ++k) {
            EXPECT_TRUE(same_bits(r.curve[k].energy, r1.curve[k].energy)) << "point " << k;
            EXPECT_TRUE(same_bits(r.curve[k].pressure, r1.curve[k].pressure)) << "point " << k;
            EXPECT_TRUE(same_bits(r.curve[k].sigma_xy, r1.curve[k].sigma_xy)) << "point " << k;
        }
    }
}

}  // namespace
