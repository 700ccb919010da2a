// FireStep::Lammps against LAMMPS itself: minima that LAMMPS' `min_style fire` (all defaults,
// Debian 12's 20220106 build) reached from jamscope starts, kept in tests/data/lammps_minima by
// bench/lammps_reference/run.sh. From the same start, jamscope's LAMMPS step must reach the same
// minimum: positions up to a common translation (and periodic images), energy and virial stress.
// The two codes add forces in different orders and LAMMPS re-wraps positions, so agreement is to
// a state tolerance, not bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/energy_model.hpp"
#include "engine/fire.hpp"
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
        else if (key == "atoms") {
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

std::vector<LammpsMinimum> references() {
    std::vector<std::filesystem::path> files;
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(JAM_TEST_DATA_DIR) + "/lammps_minima"))
        if (e.path().extension() == ".txt") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<LammpsMinimum> out;
    for (const auto& f : files) out.push_back(read_reference(f));
    return out;
}

// Largest distance between the two packings' disks after removing their mean displacement
// (FIRE keeps the centre of mass, but the two codes may differ by a drift), minimum image.
double max_deviation(const Configuration& c, const Positions& other) {
    std::vector<Vec2> d(c.size());
    Vec2 mean = Vec2::Zero();
    for (int j = 0; j < c.size(); ++j) {
        d[j] = c.box.minimum_image(Vec2(c.positions.col(j) - other.col(j)));
        mean += d[j] / c.size();
    }
    double worst = 0;
    for (int j = 0; j < c.size(); ++j)
        worst = std::max(worst, c.box.minimum_image(Vec2(d[j] - mean)).norm());
    return worst;
}

// State tolerances. Two minima of the same basin found to |F|_2 ~ 1e-13 differ by about |F|
// over the softest stiffness; different basins of a phi = 0.90 packing differ by 1e-3 or more.
constexpr double kPositionTol = 1e-8;    // sigma_S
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

TEST(FireLammps, ReachesTheMinimumLammpsReaches) {
    for (const LammpsMinimum& ref : references()) {
        SCOPED_TRACE(ref.name);
        Configuration c = ref.start;
        EnergyModel model;
        FireParams p = FireParams::lammps();
        p.ftol_norm = ForceNorm::Two;
        p.ftol = ref.ftol_two;
        const FireResult r = minimize_fire(c, model, p);
        ASSERT_EQ(r.reason, StopReason::Converged);
        const double dev = max_deviation(c, ref.minimum);
        const double pressure = 0.5 * (ref.pxx + ref.pyy);
        std::printf(
            "  %s: jamscope-LAMMPS %ld iterations, LAMMPS %ld; U %.17g vs %.17g; max "
            "|dx| %.3g\n",
            ref.name.c_str(), r.iterations, ref.iterations, r.energy, ref.energy, dev);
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
        Configuration c = ref.start;
        EnergyModel model;
        FireParams p;
        p.ftol_norm = ForceNorm::Two;
        p.ftol = ref.ftol_two;
        const FireResult r = minimize_fire(c, model, p);
        const double dev = max_deviation(c, ref.minimum);
        std::printf(
            "  %s: jamscope step %ld iterations, LAMMPS %ld; U %.17g vs %.17g; max "
            "|dx| %.3g\n",
            ref.name.c_str(), r.iterations, ref.iterations, r.energy, ref.energy, dev);
        if (dev > kPositionTol) ++differ;
    }
    EXPECT_GE(differ, 1);
}

TEST(FireLammps, ReachesPaperToleranceFromRandomStart) {
    Configuration c = test::random_config(128, 0.9, 3);
    EnergyModel m;
    const double e0 = test::total_energy(c);
    const FireResult r = minimize_fire(c, m, FireParams::lammps());
    EXPECT_EQ(r.reason, StopReason::Converged);
    EXPECT_LT(r.mean_force, 1e-14);
    EXPECT_LT(r.energy, e0);
    Positions f(2, c.size());
    EnergyModel fresh;
    fresh.compute(c, f);
    EXPECT_LT(mean_force(f), 1e-14);
}

TEST(FireLammps, TwoNormStopRule) {
    Configuration c = test::random_config(128, 0.9, 3);
    EnergyModel m;
    FireParams p;
    p.ftol_norm = ForceNorm::Two;
    p.ftol = 1e-10;
    const FireResult r = minimize_fire(c, m, p);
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
