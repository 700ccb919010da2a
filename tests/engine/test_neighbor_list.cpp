// The Verlet list built from the Lees-Edwards cell list equals the O(N^2) search.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "engine/energy_model.hpp"
#include "engine/neighbor_list.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

std::set<std::tuple<int, int, int, int>> as_set(std::span<const NeighborPair> v) {
    std::set<std::tuple<int, int, int, int>> s;
    for (const auto& p : v) s.insert({p.i, p.j, p.nx, p.ny});
    return s;
}

TEST(NeighborList, CellListEqualsBruteForce) {
    for (double g : {0.0, 0.3, 1.7, -2.2, 0.5, 1e-9}) {
        for (int n : {16, 64, 500}) {
            for (double phi : {0.5, 0.9, 1.3}) {
                Configuration c = test::random_config(n, phi, 17 + n, g);
                NeighborList list(0.3);
                list.build(c);
                const auto ref = NeighborList::brute_force(c, 0.3);
                EXPECT_EQ(as_set(list.pairs()), as_set(ref))
                    << "n " << n << " phi " << phi << " gamma " << g;
                EXPECT_GT(ref.size(), 0u);
            }
        }
    }
}

// Above kSpatialOrderMin particles the list visits particles cell by cell: the same pairs, each
// group's j increasing, every particle once; forces, energy and contacts as the O(N^2) sum
// gives them (to round-off: the summation order differs), contacts in (i, j) order.
TEST(NeighborList, SpatialOrderOfLargeSystemsKeepsPairsAndForces) {
    const int n = NeighborList::kSpatialOrderMin + 500;
    Configuration c = test::random_config(n, 0.9, 5, 0.37);
    EnergyModel model;
    Positions f(2, n);
    const ForceResult res = model.compute(c, f);
    const NeighborList& list = model.neighbor_list();
    ASSERT_TRUE(list.spatially_ordered());
    std::vector<int> seen(n, 0);
    bool by_index = true;
    for (int t = 0; t < n; ++t) {
        ++seen[list.order()[t]];
        by_index = by_index && list.order()[t] == t;
        for (int k = list.starts()[t]; k < list.starts()[t + 1]; ++k) {
            EXPECT_EQ(list.pairs()[k].i, list.order()[t]);
            if (k > list.starts()[t]) {
                EXPECT_LT(list.pairs()[k - 1].j, list.pairs()[k].j);
            }
        }
    }
    EXPECT_FALSE(by_index);
    for (int j = 0; j < n; ++j) ASSERT_EQ(seen[j], 1) << j;
    EXPECT_EQ(as_set(list.pairs()), as_set(NeighborList::brute_force(c, list.skin())));
    // The O(N^2) sums.
    Positions ref = Positions::Zero(2, n);
    double energy = 0;
    double fmax = 0;
    for (const NeighborPair& p : NeighborList::brute_force(c, 0.0)) {
        const Vec2 d = c.box.minimum_image(Vec2(c.positions.col(p.j) - c.positions.col(p.i)));
        const double r = d.norm(), x = 1.0 - r / p.s;
        energy += 0.5 * x * x;
        const Vec2 fj = (x / p.s) * d / r;  // -dU/dr_j
        ref.col(p.j) += fj;
        ref.col(p.i) -= fj;
    }
    for (int j = 0; j < n; ++j) fmax = std::max(fmax, ref.col(j).norm());
    EXPECT_NEAR(res.energy, energy, 1e-12 * energy);
    EXPECT_LT((f - ref).cwiseAbs().maxCoeff(), 1e-12 * fmax);
    const ContactList contacts = model.contacts(c);
    EXPECT_EQ(static_cast<int>(contacts.size()), res.n_contacts);
    for (size_t k = 1; k < contacts.size(); ++k)
        ASSERT_TRUE(contacts[k - 1].i < contacts[k].i ||
                    (contacts[k - 1].i == contacts[k].i && contacts[k - 1].j < contacts[k].j))
            << k;
}

TEST(NeighborList, StaysCompleteUnderShearUntilRebuild) {
    // Between rebuilds the list must contain every pair within the contact distance.
    Configuration c = test::random_config(300, 0.85, 23);
    NeighborList list(0.2);
    list.build(c);
    for (int k = 0; k < 400; ++k) {
        c.box.shear_affine(c.positions, 3e-3);
        c.positions.row(1).array() += 1e-3 * std::sin(k);  // a non-affine drift
        list.update(c);
        std::set<std::pair<int, int>> have;
        for (const auto& p : list.pairs()) have.insert({p.i, p.j});
        for (const auto& p : NeighborList::brute_force(c, 0.0)) {
            ASSERT_TRUE(have.count({p.i, p.j}))
                << "missing pair " << p.i << "," << p.j << " at step " << k;
        }
    }
    EXPECT_GT(list.builds(), 1);    // it did rebuild
    EXPECT_LT(list.builds(), 400);  // but not every step
}

// With move tracking on and every step's largest displacement reported, needs_rebuild answers
// as the full scan does at every step (so FIRE's rebuilds, and its bits, do not change), while
// scanning on only some steps; a change of the box forces a scan. A tracker told less than the
// particles moved answers differently: the reports are what it relies on.
TEST(NeighborList, MoveTrackingAnswersAsTheScanAndSkipsIt) {
    for (const double under : {1.0, 0.1}) {  // 0.1: reports a tenth of each step (the control)
        Configuration a = test::random_config(400, 0.88, 5);
        Configuration b = a;
        NeighborList tracked(0.2), plain(0.2);
        tracked.build(a);
        plain.build(b);
        const NeighborList::MoveTracking scope(tracked);
        // Each particle drifts along its own direction (as in a relaxation) with some noise.
        std::mt19937_64 rng(9);
        std::normal_distribution<double> step(0.0, 1.0);
        Positions drift(2, a.size());
        for (Eigen::Index i = 0; i < a.size(); ++i) {
            const double angle = 6.283185307179586 * std::uniform_real_distribution<>(0, 1)(rng);
            drift.col(i) << std::cos(angle), std::sin(angle);
        }
        int differ = 0, rebuilds = 0;
        const long scans0 = tracked.scans();
        const int kSteps = 600;
        for (int k = 0; k < kSteps; ++k) {
            Positions dx(2, a.size());
            for (Eigen::Index q = 0; q < dx.size(); ++q)
                dx.data()[q] = 1e-3 * drift.data()[q] + 1e-4 * step(rng);
            if (k % 97 == 50) {  // now and then a box change too
                a.box.shear_affine(a.positions, 1e-4);
                b.box.shear_affine(b.positions, 1e-4);
            }
            a.positions += dx;
            b.positions += dx;
            tracked.moved(under * dx.colwise().norm().maxCoeff());
            const bool t = tracked.needs_rebuild(a), p = plain.needs_rebuild(b);
            differ += t != p;
            if (p) {  // both rebuild when the scan says so, from the same positions
                ++rebuilds;
                tracked.build(a);
                plain.build(b);
                ASSERT_EQ(a.positions, b.positions);
            }
        }
        EXPECT_GT(rebuilds, 3);
        if (under == 1.0) {
            EXPECT_EQ(differ, 0);
            EXPECT_LT(tracked.scans() - scans0, kSteps / 2);  // skipped most scans
            EXPECT_GT(tracked.scans() - scans0, rebuilds);    // and scanned before each rebuild
        } else {
            EXPECT_GT(differ, 0);
        }
    }
}

}  // namespace

namespace {

TEST(CoincidentPairs, FindsDisksAtOnePositionAcrossTheEdgeAndNothingElse) {
    jam::Configuration c = jam::random_packing({.n = 64, .phi = 0.84, .seed = 3});
    EXPECT_TRUE(jam::coincident_pairs(c).empty());
    c.positions.col(9) = c.positions.col(4);  // a copied line
    // 17 one box length away from 30: the same point of the periodic box.
    c.positions.col(30) = c.positions.col(17) + jam::Vec2(c.box.lx(), 0);
    const auto same = jam::coincident_pairs(c);
    ASSERT_EQ(same.size(), 2u);
    EXPECT_EQ(same[0], std::make_pair(4, 9));
    EXPECT_EQ(same[1], std::make_pair(17, 30));
}

}  // namespace

// measure() takes forces and contacts from one pass of the pair loop: the same bits as the
// force pass and the contact pass apart, by index (small) and in the spatial order (large).
TEST(EnergyModel, ForcesWithContactsInOnePassEqualTheTwoPasses) {
    for (int n : {300, NeighborList::kSpatialOrderMin + 100}) {
        Configuration c = test::random_config(n, 0.9, 11, 0.2);
        EnergyModel model;
        Positions f1(2, n), f2(2, n);
        const ForceResult r1 = model.compute(c, f1);
        const ContactList k1 = model.contacts(c);
        ContactList k2;
        const ForceResult r2 = model.evaluate(c, f2, k2);
        EXPECT_EQ(r1.energy, r2.energy) << n;
        EXPECT_EQ(r1.virial, r2.virial) << n;
        EXPECT_EQ(r1.n_contacts, r2.n_contacts) << n;
        EXPECT_TRUE((f1.array() == f2.array()).all()) << n;
        ASSERT_EQ(k1.size(), k2.size()) << n;
        ASSERT_GT(k1.size(), 0u);
        for (size_t k = 0; k < k1.size(); ++k) {
            EXPECT_EQ(k1[k].i, k2[k].i);
            EXPECT_EQ(k1[k].j, k2[k].j);
            EXPECT_EQ(k1[k].rij, k2[k].rij);
            EXPECT_EQ(k1[k].overlap, k2[k].overlap);
            EXPECT_EQ(k1[k].force, k2[k].force);
        }
    }
}

// Measurement only reads: a configuration stored partly outside the box (as a minimiser leaves
// it between rebuilds, or a loaded file gives it) is measured on a wrapped copy; its positions
// and images stay as they were, the results equal those of the wrapped configuration, and a
// later minimiser evaluation of it is still right (the list built on the copy is not reused
// for the unwrapped positions).
TEST(EnergyModel, MeasurementLeavesTheConfigurationUnchanged) {
    for (int n : {300, NeighborList::kSpatialOrderMin + 100}) {
        Configuration c = test::random_config(n, 0.9, 12, 0.2);
        for (int j = 0; j < n; j += 7) c.positions(0, j) += 2.0 * c.box.lx();
        for (int j = 3; j < n; j += 11) c.positions(1, j) -= c.box.ly();
        const Configuration before = c;
        Configuration wrapped = c;
        wrapped.wrap();
        ASSERT_FALSE(wrapped.positions == c.positions);

        EnergyModel model, reference;
        Positions f(2, n), fw(2, n);
        ContactList k, kw;
        const ForceResult r = model.evaluate(c, f, k);
        const ForceResult rw = reference.evaluate(wrapped, fw, kw);
        EXPECT_TRUE(c == before) << n;
        EXPECT_EQ(r.energy, rw.energy) << n;
        EXPECT_EQ(r.virial, rw.virial) << n;
        EXPECT_TRUE((f.array() == fw.array()).all()) << n;
        ASSERT_EQ(k.size(), kw.size()) << n;
        EXPECT_EQ(model.energy(c).energy, rw.energy) << n;
        EXPECT_EQ(model.contacts(c).size(), kw.size()) << n;
        EXPECT_TRUE(c == before) << n;

        // The minimiser's side wraps c and evaluates it on its own list: the same forces.
        Positions fm(2, n);
        const ForceResult rm = model.compute(c, fm);
        EXPECT_TRUE(c.positions == wrapped.positions) << n;
        EXPECT_EQ(rm.energy, rw.energy) << n;
        EXPECT_TRUE((fm.array() == fw.array()).all()) << n;
    }
}
