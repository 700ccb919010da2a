// FireStep::Lammps against LAMMPS itself: minima that LAMMPS' `min_style fire` (all defaults,
// Debian 12's 20220106 build) reached from jamscope starts, kept in tests/data/lammps_minima by
// bench/lammps_reference/run.sh. From the same start, jamscope's LAMMPS step must reach the same
// minimum: positions up to a common translation (and periodic images), energy and virial stress.
// The two codes add forces in different orders and LAMMPS re-wraps positions, so agreement is to
// a state tolerance, not bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/energy_model.hpp"
#include "engine/fire.hpp"
#include "engine/measure.hpp"
#include "engine/observables.hpp"
#include "support/fixtures.hpp"

using namespace jam;

namespace {

struct LammpsMinimum {
    std::string name;
    int n = 0;
    double lx = 0, ly = 0;
    double ftol_two = 0;  // LAMMPS `minimize 0 ftol_two ...`: |F|_2 < ftol_two
    std::string stop;
    long iterations = 0, force_evaluations = 0;
    double energy = 0, fnorm = 0;
    double pxx = 0, pyy = 0, pxy = 0;  // virial pressure tensor (LAMMPS sign: positive = pushing)
    Configuration start;
    Positions minimum;
    struct TracePoint {
        long step;
        double energy, fnorm;
    };
    std::vector<TracePoint> trace;  // every 25 steps (LAMMPS thermo) and the last
};

LammpsMinimum read_reference(const std::filesystem::path& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << path;
    LammpsMinimum r;
    r.name = path.stem().string();
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::string key;
        s >> key;
        if (key == "box")
            s >> r.lx >> r.ly;
        else if (key == "ftol_two")
            s >> r.ftol_two;
        else if (key == "stop")
            s >> r.stop;
        else if (key == "iterations")
            s >> r.iterations;
        else if (key == "force_evaluations")
            s >> r.force_evaluations;
        else if (key == "energy")
            s >> r.energy;
        else if (key == "fnorm")
            s >> r.fnorm;
        else if (key == "pressure_virial")
            s >> r.pxx >> r.pyy >> r.pxy;
        else if (key == "trace") {
            LammpsMinimum::TracePoint t{};
            s >> t.step >> t.energy >> t.fnorm;
            r.trace.push_back(t);
        } else if (key == "atoms") {
            s >> r.n;
            Configuration& c = r.start;
            c.box = Box(r.lx, r.ly);
            c.positions.resize(2, r.n);
            c.images = Images::Zero(2, r.n);
            c.diameters.resize(r.n);
            c.species.resize(r.n);
            r.minimum.resize(2, r.n);
            for (int k = 0; k < r.n; ++k) {
                int id = 0;
                in >> id;
                const int j = id - 1;
                EXPECT_TRUE(j >= 0 && j < r.n) << path << ": atom id " << id;
                if (!(j >= 0 && j < r.n)) return r;
                in >> c.species[j] >> c.diameters[j] >> c.positions(0, j) >> c.positions(1, j) >>
                    r.minimum(0, j) >> r.minimum(1, j);
            }
            EXPECT_TRUE(in) << path << ": " << r.n << " atom lines";
        }
    }
    return r;
}

// JAM_LAMMPS_MINIMA (a directory run.sh wrote) replaces the committed references, e.g. for
// the N = 1156 comparison: STARTS="1156:0.90:1" bench/lammps_reference/run.sh /tmp/m.
std::vector<LammpsMinimum> references() {
    const char* dir = std::getenv("JAM_LAMMPS_MINIMA");
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(
             dir ? std::string(dir) : std::string(JAM_TEST_DATA_DIR) + "/lammps_minima"))
        if (e.path().extension() == ".txt") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<LammpsMinimum> out;
    for (const auto& f : files) out.push_back(read_reference(f));
    return out;
}

// Largest distance between the two packings' disks (those with skip[j] false) after removing
// their mean displacement (FIRE keeps the centre of mass, but the two codes may differ by a
// drift), minimum image.
double max_deviation(const Configuration& c, const Positions& other,
                     const std::vector<bool>& skip = {}) {
    std::vector<Vec2> d(c.size());
    Vec2 mean = Vec2::Zero();
    int m = 0;
    for (int j = 0; j < c.size(); ++j) {
        d[j] = c.box.minimum_image(Vec2(c.positions.col(j) - other.col(j)));
        if (skip.empty() || !skip[j]) {
            mean += d[j];
            ++m;
        }
    }
    mean /= std::max(m, 1);
    double worst = 0;
    for (int j = 0; j < c.size(); ++j)
        if (skip.empty() || !skip[j])
            worst = std::max(worst, c.box.minimum_image(Vec2(d[j] - mean)).norm());
    return worst;
}

// Rattlers of the packing c (no force holds them: where they stop depends on the path, not on
// the minimum).
std::vector<bool> rattlers(Configuration c) {
    EnergyModel m;
    return find_rattlers(c.size(), m.contacts(c));
}

// State tolerances. Two minima of the same basin found to |F|_2 ~ 1e-13 differ by about |F|
// over the softest stiffness; different basins of a phi = 0.90 packing differ by 1e-3 or more.
constexpr long kTraceEvery = 25;         // LAMMPS thermo interval in run.sh
constexpr long kStepForStep = 1000;      // steps over which the energies must agree to 1e-8
constexpr double kPositionTol = 1e-8;    // sigma_S, rattlers left out
constexpr double kEnergyRelTol = 1e-11;  // relative
constexpr double kStressRelTol = 1e-9;   // relative to the pressure

TEST(FireLammps, ReferencesArePresent) {
    const auto refs = references();
    EXPECT_GE(refs.size(), 5u);
    for (const auto& r : refs) {
        EXPECT_EQ(r.stop, "force_tolerance") << r.name;
        EXPECT_GT(r.n, 0) << r.name;
        EXPECT_NO_THROW(r.start.validate()) << r.name;
    }
}

// A minimisation from the reference's start with the reference's stop rule, and how far its
// energy follows LAMMPS' every 25 steps: the first step at which they differ by more than
// 1e-8 (relative), -1 if never.
struct TracedRun {
    Configuration c;
    MinimizeResult result;
    long first_apart = -1;
    double worst = 0;  // largest relative energy difference at a common trace step
};

TracedRun run_traced(const LammpsMinimum& ref, FireParams p) {
    TracedRun out;
    out.c = ref.start;
    EnergyModel model;
    p.ftol_norm = ForceNorm::Two;
    p.ftol = ref.ftol_two;
    std::vector<std::pair<long, double>> energies;  // (iteration, U) every 25 iterations
    const FireObserver trace = [&](long it, double, double u) {
        energies.emplace_back(it, u);
        return true;
    };
    out.result =
        minimize_fire(out.c, model, {.fire = p, .observer = trace, .observe_every = kTraceEvery});
    for (const auto& t : ref.trace) {
        const auto at = std::find_if(energies.begin(), energies.end(),
                                     [&](const auto& e) { return e.first == t.step; });
        if (at == energies.end()) continue;
        const double rel = std::abs(at->second - t.energy) / t.energy;
        out.worst = std::max(out.worst, rel);
        if (out.first_apart < 0 && rel > 1e-8) out.first_apart = t.step;
    }
    return out;
}

TEST(FireLammps, ReachesTheMinimumLammpsReaches) {
    for (const LammpsMinimum& ref : references()) {
        SCOPED_TRACE(ref.name);
        const TracedRun run = run_traced(ref, FireParams::lammps());
        const Configuration& c = run.c;
        const MinimizeResult& r = run.result;
        ASSERT_EQ(r.reason, StopReason::Converged);
        std::printf(
            "  %s: energy every 25 steps agrees to %.2g (relative) worst, first apart by "
            "> 1e-8 at step %ld\n",
            ref.name.c_str(), run.worst, run.first_apart);
        // Step for step: measured, the energies agree to 1e-8 through step 1475 (N = 1156) to
        // 1650 or the end (N <= 256), then the round-off of different summation orders grows
        // (the end point stays the same minimum).
        EXPECT_TRUE(run.first_apart < 0 || run.first_apart > kStepForStep) << run.first_apart;
        const std::vector<bool> ratt = rattlers(c);
        const double dev = max_deviation(c, ref.minimum, ratt);
        const double dev_all = max_deviation(c, ref.minimum);
        const double pressure = 0.5 * (ref.pxx + ref.pyy);
        std::printf(
            "  %s: jamscope-LAMMPS %ld iterations, LAMMPS %ld; U %.17g vs %.17g; max "
            "|dx| %.3g (%d rattlers left out; with them %.3g)\n",
            ref.name.c_str(), r.iterations, ref.iterations, r.energy, ref.energy, dev,
            static_cast<int>(std::count(ratt.begin(), ratt.end(), true)), dev_all);
        EXPECT_LT(dev, kPositionTol);
        EXPECT_NEAR(r.energy, ref.energy, kEnergyRelTol * ref.energy);
        // jamscope's stress is virial / area with U'(r) < 0 for a repulsive contact: the
        // opposite sign of LAMMPS' pressure tensor.
        EXPECT_NEAR(-r.stress(0, 0), ref.pxx, kStressRelTol * pressure);
        EXPECT_NEAR(-r.stress(1, 1), ref.pyy, kStressRelTol * pressure);
        EXPECT_NEAR(-r.stress(0, 1), ref.pxy, kStressRelTol * pressure);
        EXPECT_NEAR(pressure_from_stress(r.stress), pressure, kStressRelTol * pressure);
    }
}

// The comparison can fail: jamscope's own FIRE 2.0 step (FireStep::Jamscope), with the same
// numbers and stop rule, takes another path and on these phi = 0.90 starts reaches other minima.
TEST(FireLammps, JamscopeStepReachesOtherMinima) {
    int differ = 0;
    for (const LammpsMinimum& ref : references()) {
        const TracedRun run = run_traced(ref, FireParams{});
        const double dev = max_deviation(run.c, ref.minimum, rattlers(run.c));
        std::printf(
            "  %s: jamscope step %ld iterations, LAMMPS %ld; U %.17g vs %.17g; max |dx| %.3g; "
            "energies apart from step %ld\n",
            ref.name.c_str(), run.result.iterations, ref.iterations, run.result.energy, ref.energy,
            dev, run.first_apart);
        if (dev > kPositionTol) ++differ;
    }
    EXPECT_GE(differ, 1);
}

TEST(FireLammps, ShearStabilisedAndConstantPressure) {
    // Box dofs take part in the LAMMPS step like particle components (LAMMPS' fire has none).
    Configuration c = test::random_config(200, 0.88, 5);
    EnergyModel m;
    BoxDofs shear;
    shear.shear = true;
    const MinimizeResult r = minimize_fire(c, m, {.fire = FireParams::lammps(), .box = shear});
    ASSERT_EQ(r.reason, StopReason::Converged);
    const Observables o = measure(c, m);
    EXPECT_LT(std::abs(o.sigma_xy), 1e-14);
    EXPECT_LT(o.mean_force, 1e-14);
    EXPECT_NE(c.box.strain(), 0.0);

    Configuration d = test::random_config(200, 0.88, 9);
    EnergyModel md;
    BoxDofs pressure;
    pressure.pressure = 1e-2;
    const MinimizeResult rp = minimize_fire(d, md, {.fire = FireParams::lammps(), .box = pressure});
    ASSERT_EQ(rp.reason, StopReason::Converged);
    EXPECT_NEAR(pressure_from_stress(rp.stress), 1e-2, 1e-14);
}

TEST(FireLammps, ResumedRunContinuesExactly) {
    // FireState carries the LAMMPS step's dynamics too: stopping at the hand-over test and
    // resuming gives the uninterrupted run's bits.
    Configuration a = test::random_config(128, 0.9, 9), b = a;
    EnergyModel ma, mb;
    const FireParams p = FireParams::lammps();
    const MinimizeResult ra = minimize_fire(a, ma, {.fire = p});
    FireState st;
    const MinimizeResult h = minimize_fire_handover(b, mb, {.fire = p}, 1e-4, &st);
    ASSERT_TRUE(h.handed_over);
    const MinimizeResult rb = minimize_fire_handover(b, mb, {.fire = p}, 0.0, &st);
    EXPECT_EQ(h.iterations + rb.iterations, ra.iterations);
    EXPECT_EQ(a, b);
}

TEST(FireLammps, TwoNormStopRule) {
    Configuration c = test::random_config(128, 0.9, 3);
    EnergyModel m;
    FireParams p;
    p.ftol_norm = ForceNorm::Two;
    p.ftol = 1e-10;
    const MinimizeResult r = minimize_fire(c, m, {.fire = p});
    EXPECT_EQ(r.reason, StopReason::Converged);
    Positions f(2, c.size());
    EnergyModel fresh;
    fresh.compute(c, f);
    EXPECT_LT(f.norm(), 1e-10);
    EXPECT_GT(f.norm(), 1e-13);  // not run on to the mean tolerance
}

TEST(FireLammps, LammpsStepNeedsFire2) {
    FireParams p = FireParams::lammps();
    EXPECT_TRUE(p.problems().empty());
    p.variant = FireVariant::Bitzek;
    EXPECT_FALSE(p.problems().empty());
}

}  // namespace
