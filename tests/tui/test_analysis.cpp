// `analyze rigidity|d2min|forces` in-process: JSON contract keys, the live state, frames of
// the last run and of a loaded run file, errors that name what was wrong, the rigidity series
// of `dump ... rigidity=on`, and the analysis colourings of `render`.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "console_util.hpp"
#include "json_reader.hpp"
#include "tui/language/interpreter.hpp"
#include "tui/session/session.hpp"

#if JAM_TUI_TEST_IO
#include "storage/run_reader.hpp"
#endif

namespace jam::tui {
namespace {

namespace fs = std::filesystem;
using test::parse_json;

using test::Console;

fs::path temp_dir(const std::string& name) { return test::temp_dir(name, "jamscope_analysis_"); }

TEST(Analyze, RigidityJsonOfAJammedState) {
    Console c;
    EXPECT_EQ(c.error("analyze rigidity"),
              "analyze rigidity: no configuration yet (start with `packing random` or `load`)");
    c.run("packing random n=64 phi=0.87 seed=3");
    c.run("minimize");
    const auto j = c.json("analyze rigidity --json");
    for (const char* k : {"n", "n_clusters", "largest_cluster", "largest_cluster_fraction",
                          "percolates", "floppy_modes", "n_rattlers", "redundant_bonds"})
        EXPECT_TRUE(j.has(k)) << k;
    EXPECT_EQ(j["n"].number, 64);
    EXPECT_TRUE(j["percolates"].boolean);
    EXPECT_EQ(j["floppy_modes"].number, 0);
    EXPECT_EQ(j["n_clusters"].number, 1);
    EXPECT_EQ(j["largest_cluster"].number, 64 - c.json("show --json")["n_rattlers"].number);
    EXPECT_NEAR(j["largest_cluster_fraction"].number, j["largest_cluster"].number / 64, 1e-15);
    const std::string text = c.run("analyze rigidity");
    EXPECT_NE(text.find("percolates   yes"), std::string::npos) << text;
    EXPECT_NE(text.find("floppy modes 0"), std::string::npos) << text;
    // Below jamming (a dilute random packing, minimised): no spanning cluster.
    c.run("packing random n=64 phi=0.5 seed=3");
    c.run("minimize");
    const auto f = c.json("analyze rigidity --json");
    EXPECT_FALSE(f["percolates"].boolean);
    EXPECT_EQ(f["largest_cluster"].number, 0);
}

TEST(Analyze, ForcesReportAndTerminalPlot) {
    Console c;
    c.run("packing random n=64 phi=0.88 seed=4");
    c.run("minimize");
    const auto j = c.json("analyze forces bins=10 --json");
    EXPECT_EQ(j["count"].array.size(), 10u);
    EXPECT_EQ(j["edges"].array.size(), 11u);
    EXPECT_EQ(j["n_strong"].number + j["n_weak"].number, j["n_contacts"].number);
    EXPECT_GT(j["n_contacts"].number, 64);
    double total = 0;
    for (const auto& k : j["count"].array) total += k.number;
    EXPECT_EQ(total, j["n_contacts"].number);
    EXPECT_TRUE(j["fabric_strong"].has("anisotropy"));
    const std::string text = c.run("analyze forces");
    EXPECT_NE(text.find("P(f/<f>)"), std::string::npos);
    EXPECT_NE(text.find("fabric strong"), std::string::npos);
    EXPECT_NE(c.error("analyze forces bins=0").find("bins"), std::string::npos);
}

TEST(Analyze, D2minOverTheFramesOfTheLastRun) {
    Console c;
    c.run("packing random n=64 phi=0.87 seed=5");
    EXPECT_NE(c.error("analyze d2min").find("no frames to compare"), std::string::npos);
    c.run("minimize");
    c.run("shear to=0.004 dgamma=1e-3");  // 5 frames: start + 4 steps
    // The current frame is the last (4); by default compared with the one before.
    const auto j = c.json("analyze d2min --json");
    EXPECT_EQ(j["to"].number, 4);
    EXPECT_EQ(j["from"].number, 3);
    EXPECT_GT(j["d2min_max"].number, 0);
    EXPECT_EQ(j["n"].number, 64);
    EXPECT_TRUE(j.has("contacts_made") && j.has("contacts_broken") && j.has("top"));
    c.run("frame 1");
    const auto k = c.json("analyze d2min radius=3 --json");
    EXPECT_EQ(k["to"].number, 1);
    EXPECT_EQ(k["from"].number, 0);
    const auto wide = c.json("analyze d2min from=0 to=4 --json");
    EXPECT_GT(wide["nonaffine_max"].number, k["nonaffine_max"].number);
    EXPECT_NE(c.error("analyze d2min from=0 to=9").find("to=9 is outside the frames 0..4"),
              std::string::npos);
    c.run("frame 0");
    EXPECT_NE(c.error("analyze d2min").find("frame 0 is the first frame of the run"),
              std::string::npos);
    EXPECT_NE(c.error("analyze d2min from=0 to=1 radius=1000").find("half the box"),
              std::string::npos);
    EXPECT_NE(c.error("analyze rigidity from=1").find("from"), std::string::npos);
    // The chosen analysis follows a frame walk.
    c.run("set follow d2min");
    EXPECT_NE(c.run("frame next").find("d2min: frames 0 -> 1"), std::string::npos);
    EXPECT_NE(c.run("frame first").find("no frame before it"), std::string::npos);
    c.run("set follow rigidity");
    const std::string walk = c.run("frame next");
    EXPECT_NE(walk.find("frame 1/4"), std::string::npos) << walk;
    EXPECT_NE(walk.find("rigidity (pebble game"), std::string::npos) << walk;
    c.run("set follow none");
    EXPECT_EQ(c.run("frame next").find("rigidity"), std::string::npos);
}

#if JAM_TUI_TEST_IO
TEST(Analyze, LoadedRunFileFramesAndTheRigiditySeries) {
    const fs::path d = temp_dir("run");
    const std::string run = (d / "run.h5").string();
    {
        Console c;
        c.run("packing random n=64 phi=0.87 seed=6");
        c.run("minimize");
        c.run("dump " + run + " rigidity=on");
        c.run("shear to=0.003 dgamma=1e-3");
        c.run("dump stop");
    }
    {
        io::RunReader r(run);
        const auto frac = r.series("rigid_largest_cluster_fraction");
        ASSERT_EQ(static_cast<long>(frac.size()), r.frame_count());
        ASSERT_GE(frac.size(), 4u);
        for (double v : frac) EXPECT_GT(v, 0.5);
        for (double v : r.series("rigid_percolates")) EXPECT_EQ(v, 1.0);
    }
    Console c;
    c.run("load " + run);
    c.run("frame 2");
    const auto j = c.json("analyze d2min from=1 to=2 --json");
    EXPECT_EQ(j["from"].number, 1);
    const auto rig = c.json("analyze rigidity --json");
    {
        io::RunReader r(run);
        EXPECT_NEAR(rig["largest_cluster_fraction"].number,
                    r.series("rigid_largest_cluster_fraction")[2], 1e-15);
    }
#if JAM_TUI_TEST_VIZ
    const std::string png = (d / "rigid.png").string();
    c.run("render " + png + " color=rigid width=200 height=200");
    EXPECT_TRUE(fs::exists(png));
    c.run("render " + (d / "d2min.png").string() + " color=d2min width=200 height=200");
    EXPECT_TRUE(fs::exists(d / "d2min.png"));
    c.run("analyze forces plot=" + (d / "forces.png").string());
    EXPECT_TRUE(fs::exists(d / "forces.png"));
    c.run("frame 0");
    EXPECT_NE(c.error("render " + (d / "x.png").string() + " color=d2min")
                  .find("previous frame of a run"),
              std::string::npos);
#endif
}
#endif

}  // namespace
}  // namespace jam::tui
