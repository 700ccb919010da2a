// The reductions of sweep tables that the Fig. 8 figure and the reproduction report share
// (sweep/fits.hpp), on tables whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <utility>

#include "engine/errors.hpp"
#include "sweep/fits.hpp"
#include "support/sweep_rows.hpp"

using namespace jam;
using namespace jam::sweep;

namespace {

using test::add_run;
using test::kShearHeader;
using test::table;

TEST(SweepFits, StrainExponentsArePerSeedFitsInTheWindow) {
    std::ostringstream os;
    os << kShearHeader;
    add_run(os, 0, 1.2, 1e-3, 0.847, 2.0, 5.0, 0.0);
    add_run(os, 1, 1.2, 1e-3, 0.848, 3.0, 7.0, 0.25);  // a start strain: gamma is relative to it
    add_run(os, 0, 0.8415, 1e-3, 0.842, 1.0, 1.0, 0.0);
    const CsvTable t = table(os.str(), "shear.csv");
    const auto p = strain_exponents(t, 1.2, "pressure", 0.01, 0.1);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].runs, 2);
    EXPECT_EQ(p[0].exponent.count(), 2);
    EXPECT_NEAR(p[0].exponent.mean(), 1.5, 1e-9);
    const auto u = strain_exponents(t, 1.2, "energy", 0.01, 0.1);
    EXPECT_NEAR(u[0].exponent.mean(), 3.0, 1e-9);
    // A window with fewer than 3 records fits nothing.
    const auto none = strain_exponents(t, 1.2, "pressure", 0.01, 0.012);
    EXPECT_EQ(none[0].runs, 2);
    EXPECT_EQ(none[0].exponent.count(), 0);
    // mu = sigma_xy / P = 0.1 here: exponent 0; in a window of gamma / dphi (dphi = 1e-3:
    // gamma from 1e-4 to 1e-3).
    const auto mu = strain_exponents(t, 1.2, "mu", 0.1, 1.0, true);
    ASSERT_EQ(mu.size(), 1u);
    EXPECT_EQ(mu[0].exponent.count(), 2);
    EXPECT_NEAR(mu[0].exponent.mean(), 0.0, 1e-9);
    const auto pw = strain_exponents(t, 1.2, "pressure", 0.1, 1.0, true);
    EXPECT_NEAR(pw[0].exponent.mean(), 1.5, 1e-9);
    EXPECT_EQ(pw[0].exponent.count(), 2);
}

// Which records are jammed is judged by P for every column: kJammedFloor is a stress. U ~ P^2 is
// far below it while P is above (here U = 1e-6 gamma^3 < 1e-9 in the whole window), and those
// records count; a run with P = 0 throughout is unjammed, whatever its U.
TEST(SweepFits, StrainExponentsTakeTheJammedRecordsByPressure) {
    std::ostringstream small, unjammed;
    small << kShearHeader;
    add_run(small, 0, 1.2, 1e-4, 0.847, 2.0, 1e-6, 0.0);
    unjammed << kShearHeader;
    add_run(unjammed, 1, 1.2, 1e-4, 0.846, 0.0, 5.0, 0.0);  // P = 0
    const auto u = strain_exponents(table(small.str(), "shear.csv"), 1.2, "energy", 0.01, 0.1);
    ASSERT_EQ(u.size(), 1u);
    ASSERT_EQ(u[0].exponent.count(), 1);
    EXPECT_NEAR(u[0].exponent.mean(), 3.0, 1e-9);
    const auto none =
        strain_exponents(table(unjammed.str(), "shear.csv"), 1.2, "energy", 0.01, 0.1);
    ASSERT_EQ(none.size(), 1u);
    EXPECT_EQ(none[0].runs, 1);
    EXPECT_EQ(none[0].exponent.count(), 0);
}

TEST(SweepFits, JammingDistancePointsPairEachReplicasPhiJWithItsStressAtThatStrain) {
    std::ostringstream os;
    os << kShearHeader;
    add_run(os, 0, 1.2, 1e-3, 0.847, 2.0, 5.0, 0.0);
    add_run(os, 1, 1.2, 1e-3, 0.849, 4.0, 5.0, 0.0);
    add_run(os, 2, 1.2, 1e-3, 0.850, 4.0, 5.0, 0.0);  // no phi_J(gamma): left out
    const CsvTable shear = table(os.str(), "shear.csv");
    const CsvTable phij = table(
        "replica,phi_max,gamma,phi_j\n0,1.2,0,0.846\n0,1.2,0.10000000000000003,0.845\n"
        "1,1.2,0,0.846\n1,1.2,0.099999999999999978,0.844\n",  // two round-offs of 0.1
        "phij.csv");
    const auto pts = jamming_distance_points(shear, phij, 1.2, false);
    ASSERT_EQ(pts.size(), 2u);  // gamma 0 and 0.1 at the one dphi
    const JammingDistancePoint& q = pts[1];
    EXPECT_NEAR(q.gamma, 0.1, 1e-15);
    EXPECT_EQ(q.x.count(), 2);
    EXPECT_NEAR(q.x.mean(), 0.5 * ((0.847 - 0.845) + (0.849 - 0.844)), 1e-12);
    // P at gamma = 0.1, a record of the schedule (log interpolation is exact on a power law).
    EXPECT_NEAR(q.y.mean(), 0.5 * (2.0 + 4.0) * std::pow(0.1, 1.5), 1e-12);
    EXPECT_TRUE(in_jamming_distance_fit(q, false));
    EXPECT_TRUE(in_jamming_distance_fit(q, true));
    // At gamma = 0 the stress is P(step 0) = 0: unjammed, not in a fit.
    EXPECT_FALSE(in_jamming_distance_fit(pts[0], false));
    // sigma_xy takes gamma >= 0.01 only.
    JammingDistancePoint early = q;
    early.gamma = 0.005;
    EXPECT_FALSE(in_jamming_distance_fit(early, true));
    EXPECT_TRUE(in_jamming_distance_fit(early, false));
}

// Both legs end at gamma = 1, but not to the last bit: a probe strain a round-off past the run's
// last record takes that record. A strain the run never reached is no point: before, its
// distance entered x while the NaN stress was skipped, so x and y averaged different seeds.
TEST(SweepFits, JammingDistancePointsTakeTheLastRecordAndSkipStrainsARunNeverReached) {
    std::ostringstream os;
    os << kShearHeader;
    add_run(os, 0, 1.2, 1e-3, 0.847, 2.0, 5.0, 0.0);  // records to gamma = 1
    add_run(os, 1, 1.2, 1e-3, 0.849, 4.0, 5.0, 0.0);
    const CsvTable shear = table(os.str(), "shear.csv");
    const CsvTable phij = table(
        "replica,phi_max,gamma,phi_j\n0,1.2,1.0000000000000022,0.845\n1,1.2,0.99999999999999722,"
        "0.844\n1,1.2,2,0.843\n",
        "phij.csv");
    const auto pts = jamming_distance_points(shear, phij, 1.2, false);
    ASSERT_EQ(pts.size(), 1u);  // gamma = 1; gamma = 2 lies beyond replica 1's run
    EXPECT_NEAR(pts[0].gamma, 1.0, 1e-12);
    ASSERT_EQ(pts[0].x.count(), 2);
    ASSERT_EQ(pts[0].y.count(), 2);
    EXPECT_NEAR(pts[0].x.mean(), 0.5 * ((0.847 - 0.845) + (0.849 - 0.844)), 1e-12);
    EXPECT_NEAR(pts[0].y.mean(), 0.5 * (2.0 + 4.0), 1e-12);  // P = a_p gamma^1.5 at gamma = 1
}

namespace {

// shear.csv and phij.csv of three identical replicas: runs at dphi = 1e-3 and 1e-2 (P = 2 and
// 9 gamma^1.5), phi_J = 0.8455 at each of `strains`.
std::pair<CsvTable, CsvTable> three_replicas(std::initializer_list<const char*> strains) {
    std::ostringstream os, pj;
    os << kShearHeader;
    pj << "replica,phi_max,gamma,phi_j\n";
    for (int r = 0; r < 3; ++r) {
        add_run(os, r, 1.2, 1e-3, 0.847, 2.0, 5.0, 0.0);
        add_run(os, r, 1.2, 1e-2, 0.856, 9.0, 5.0, 0.0);
        for (const char* g : strains) pj << r << ",1.2," << g << ",0.8455\n";
    }
    return {table(os.str(), "shear.csv"), table(pj.str(), "phij.csv")};
}

}  // namespace

// The jackknife over replicas of the Fig. 8 fit: replicas that are copies of one another leave
// every leave-one-out fit equal to the whole fit (no spread); fewer than 3 replicas give none.
TEST(SweepFits, JammingDistanceFitJackknifesOverReplicas) {
    const auto [shear, phij] = three_replicas({"0.01", "0.1", "0.3"});
    const JammingDistanceFit f = jamming_distance_fit(shear, phij, 1.2, false);
    EXPECT_EQ(f.replicas, 3);
    EXPECT_EQ(f.fit.points, 6);
    EXPECT_NEAR(f.exponent_jackknife, 0.0, 1e-9);
    EXPECT_NEAR(f.prefactor_rel_jackknife, 0.0, 1e-9);
    // Two replicas: no jackknife.
    const CsvTable two = table("replica,phi_max,gamma,phi_j\n0,1.2,0.1,0.8455\n1,1.2,0.1,0.8455\n"
                               "0,1.2,0.3,0.8455\n1,1.2,0.3,0.8455\n", "phij.csv");
    EXPECT_TRUE(std::isnan(jamming_distance_fit(shear, two, 1.2, false).exponent_jackknife));
}

// A strain window fits only the points at those strains; its ends hold probe strains up to
// round-off. At one strain the two dphi give P ratio 9/2 at distances 0.0105 and 0.0015.
TEST(SweepFits, JammingDistanceFitInAStrainWindow) {
    const auto [shear, phij] = three_replicas({"0.010000000000000012", "0.1", "0.3"});
    const JammingDistanceFit early = jamming_distance_fit(shear, phij, 1.2, false, 0, 0.01);
    EXPECT_EQ(early.fit.points, 2);
    EXPECT_EQ(early.strains, 1);
    EXPECT_NEAR(early.fit.exponent, std::log(4.5) / std::log(7.0), 1e-9);
    const JammingDistanceFit late = jamming_distance_fit(shear, phij, 1.2, false, 0.1);
    EXPECT_EQ(late.fit.points, 4);
    EXPECT_EQ(late.strains, 2);
    EXPECT_EQ(jamming_distance_fit(shear, phij, 1.2, false, 0.5).fit.points, 0);
}

TEST(SweepFits, InterpolateIsLogLogInsideAndNaNOutside) {
    const std::vector<double> x{1e-3, 1e-2, 1e-1}, y{1.0, 10.0, 100.0};
    EXPECT_NEAR(interpolate(x, y, std::sqrt(1e-3 * 1e-2)), 1.0 + 0.5 * 9.0, 1e-12);
    EXPECT_TRUE(std::isnan(interpolate(x, y, 0.5)));
    EXPECT_TRUE(same_value(1.2, 1.2 * (1 + 1e-12)));
    EXPECT_FALSE(same_value(1.2, 1.2001));
    std::vector<double> seen;
    EXPECT_EQ(snap_to(seen, 0.010000000000000009), 0.010000000000000009);
    EXPECT_EQ(snap_to(seen, 0.010000000000000012), 0.010000000000000009);
    EXPECT_EQ(snap_to(seen, 0.3), 0.3);
    EXPECT_EQ(seen.size(), 2u);
}

}  // namespace

namespace {

// shear.csv rows of one run on the strains 1e-4 .. 1 (10 a decade): P = p_on where jammed(g).
template <class Jammed>
void add_switching_run(std::ostringstream& os, int replica, double phi_max, double dphi, double phi,
                       Jammed jammed) {
    os.precision(17);
    for (int step = 0; step <= 40; ++step) {
        const double g = step == 0 ? 0.0 : 1e-4 * std::pow(10.0, step / 10.0);
        const double p = jammed(step, g) ? 1e-4 : 0.0;
        os << replica << ',' << phi_max << ',' << dphi << ',' << step << ',' << 0.5 + g << ','
           << phi << ',' << p << ',' << 0.1 * p << ',' << p * p << '\n';
    }
}

}  // namespace

TEST(SweepFits, JammingBoundariesFindTheFirstChangeAndTheLateState) {
    std::ostringstream os;
    os << kShearHeader;
    // Shear jamming below phi_J0: unjammed, then jammed from gamma = 1e-2 (seed 0) and 1e-1
    // (seed 1), with one unjammed flicker of seed 1 at large strain.
    add_switching_run(os, 0, 1.2, -1e-3, 0.845, [](int, double g) { return g >= 1e-2 * 0.999; });
    add_switching_run(os, 1, 1.2, -1e-3, 0.846,
                      [](int s, double g) { return g >= 1e-1 * 0.999 && s != 38; });
    // Never jams: no first change, late fraction 0.
    add_switching_run(os, 2, 1.2, -1e-3, 0.844, [](int, double) { return false; });
    // Jammed from the start (dphi > 0) and stays so.
    add_switching_run(os, 0, 1.2, 1e-3, 0.847, [](int, double) { return true; });
    // Shear melting at the other depth: jammed at step 0, unjammed from gamma = 1e-3.
    add_switching_run(os, 0, 0.8415, 1e-4, 0.841, [](int, double g) { return g < 1e-3 * 0.999; });
    // A flicker of 2 records (steps 10, 11) is not a change; the jamming from step 30 on is.
    add_switching_run(os, 3, 1.2, -2e-3, 0.843,
                      [](int s, double) { return s == 10 || s == 11 || s >= 30; });
    // A change in the last 2 records lasts to the run's end: it counts.
    add_switching_run(os, 4, 1.2, -3e-3, 0.842, [](int s, double) { return s >= 39; });
    const CsvTable t = table(os.str(), "shear.csv");

    const auto b4 = jamming_boundaries(t, 1.2);
    ASSERT_EQ(b4.size(), 4u);
    EXPECT_DOUBLE_EQ(b4[0].dphi, -3e-3);
    ASSERT_EQ(b4[0].log10_strain.count(), 1);
    EXPECT_NEAR(b4[0].log10_strain.mean(), -0.1, 1e-9);  // step 39: 1e-4 * 10^3.9
    EXPECT_DOUBLE_EQ(b4[1].dphi, -2e-3);
    ASSERT_EQ(b4[1].log10_strain.count(), 1);
    EXPECT_NEAR(b4[1].log10_strain.mean(), -1.0, 1e-9);  // step 30, not the flicker at 10
    // With persist = 1 every flicker counts: the first is at step 10.
    EXPECT_NEAR(jamming_boundaries(t, 1.2, 0.2, 1)[1].log10_strain.mean(), -3.0, 1e-9);
    const std::vector<JammingBoundary> b(b4.begin() + 2, b4.end());
    ASSERT_EQ(b.size(), 2u);
    EXPECT_DOUBLE_EQ(b[0].dphi, -1e-3);
    EXPECT_FALSE(b[0].starts_jammed);
    EXPECT_EQ(b[0].runs, 3);
    EXPECT_NEAR(b[0].phi.mean(), 0.845, 1e-12);
    ASSERT_EQ(b[0].log10_strain.count(), 2);            // the run that never jams is left out
    EXPECT_NEAR(b[0].log10_strain.mean(), -1.5, 1e-9);  // log-mean of 1e-2 and 1e-1
    // Records at gamma >= 0.2: steps 34..40 (7), jammed 7, 6 (the flicker) and 0.
    ASSERT_EQ(b[0].late_jammed.count(), 3);
    EXPECT_NEAR(b[0].late_jammed.mean(), (1.0 + 6.0 / 7.0 + 0.0) / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(b[1].dphi, 1e-3);
    EXPECT_TRUE(b[1].starts_jammed);
    EXPECT_EQ(b[1].log10_strain.count(), 0);
    EXPECT_NEAR(b[1].late_jammed.mean(), 1.0, 1e-12);

    const auto m = jamming_boundaries(t, 0.8415);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_TRUE(m[0].starts_jammed);
    ASSERT_EQ(m[0].log10_strain.count(), 1);
    EXPECT_NEAR(m[0].log10_strain.mean(), -3.0, 1e-9);
    EXPECT_NEAR(m[0].late_jammed.mean(), 0.0, 1e-12);
    // The late window moves with late_from: from gamma >= 0.5 only steps 37..40.
    const auto late = jamming_boundaries(t, 1.2, 0.5);
    EXPECT_NEAR(late[2].late_jammed.mean(), (1.0 + 3.0 / 4.0 + 0.0) / 3.0, 1e-12);
}

TEST(SweepFits, NpDensityAveragesTheStartAndTheLateRecordsPerRun) {
    // Two runs at phi_MAX = 1.2 dilating from phi0 to phi0 + 0.004 (linear in step), one at
    // 0.8415 that is left out; strains 1e-4 .. 1 (10 a decade) from a start strain of 0.3.
    std::ostringstream os;
    os.precision(17);
    os << "replica,phi_max,phi_j0,step,gamma,phi,pressure\n";
    auto run = [&](int replica, double pm, double phi0) {
        for (int step = 0; step <= 40; ++step) {
            const double g = step == 0 ? 0.0 : 1e-4 * std::pow(10.0, step / 10.0);
            os << replica << ',' << pm << ',' << phi0 << ',' << step << ',' << 0.3 + g << ','
               << phi0 + 1e-4 * step << ",1e-5\n";
        }
    };
    run(0, 1.2, 0.846);
    run(1, 1.2, 0.848);
    run(0, 0.8415, 0.840);
    const CsvTable t = table(os.str(), "np_shear.csv");
    const NpDensity d = np_density(t, 1.2);
    EXPECT_EQ(d.runs, 2);
    EXPECT_NEAR(d.start.mean(), 0.847, 1e-12);
    ASSERT_EQ(d.late.count(), 2);
    // gamma >= 0.2: steps 34..40, mean step 37.
    EXPECT_NEAR(d.late.mean(), 0.847 + 37e-4, 1e-12);
    EXPECT_NEAR(d.late.err(), 0.001, 1e-12);  // two runs 0.002 apart
    EXPECT_EQ(np_density(t, 0.8415).runs, 1);
    EXPECT_EQ(d.phi_j.count(), 0);
    // phi_J(gamma) of replica 0 (same phi_J0: the same packing) and of a replica 1 trained
    // otherwise (another phi_J0: not paired); the runs reach gamma = 1, so 1 is compared, not
    // 0.3 (and not 2, beyond the runs).
    const CsvTable phij = table(
        "replica,phi_max,phi_j0,gamma,phi_j\n0,1.2,0.846,0.3,0.849\n0,1.2,0.846,1,0.8500\n"
        "0,1.2,0.846,2,0.8400\n1,1.2,0.8471,1,0.8520\n",
        "phij.csv");
    const NpDensity q = np_density(t, 1.2, 0.2, &phij);
    EXPECT_DOUBLE_EQ(q.phi_j_gamma, 1.0);
    EXPECT_EQ(q.phi_j.count(), 2);
    EXPECT_NEAR(q.phi_j.mean(), 0.851, 1e-12);
    ASSERT_EQ(q.paired.count(), 1);
    EXPECT_NEAR(q.paired.mean(), (0.846 + 37e-4) - 0.8500, 1e-12);
}
