// The optional per-frame rigidity series of run files (RunWriterOptions::rigidity): written
// beside the observables, read back equal to the analysis of the frames read back, kept when
// a run is truncated and continued, absent (with a hint) when not requested.
#include "engine/analysis/rigidity.hpp"
#include "engine/errors.hpp"
#include "engine/fire.hpp"
#include "storage/run_reader.hpp"
#include "storage/run_writer.hpp"
#include "engine/measure.hpp"
#include "io/io_test_util.hpp"

namespace jam::io {
namespace {

using test::TempDir;

// Frames of a short AQS-like sequence of a relaxed packing near jamming, so the series
// changes: rigid (percolating) at first, then decompressed below jamming.
std::vector<Frame> frames(int count) {
    Configuration c = random_packing({.n = 64, .phi = 0.86, .seed = 4});
    EnergyModel model;
    FireParams fp;
    std::vector<Frame> out;
    for (int k = 0; k < count; ++k) {
        minimize_fire(c, model, {.fire = fp});
        Frame f = *jam::make_frame(c, model, "test", k, k);
        out.push_back(f);
        c.set_packing_fraction(c.packing_fraction() - 0.012);  // towards and below jamming
    }
    return out;
}

std::vector<double> column(const std::vector<Frame>& fs, const char* what) {
    std::vector<double> v;
    for (const Frame& f : fs) {
        const RigidityResult r = rigid_clusters(f);
        const std::string w = what;
        v.push_back(w == "fraction"     ? r.largest_cluster_fraction
                    : w == "percolates" ? (r.percolates ? 1.0 : 0.0)
                    : w == "floppy"     ? r.floppy_modes
                                        : r.largest_cluster);
    }
    return v;
}

TEST(RunFileRigidity, SeriesRoundTripsAndMatchesTheFramesReadBack) {
    TempDir dir;
    const std::string path = dir.file("run.h5");
    const auto fs = frames(5);
    {
        RunWriterOptions o;
        o.rigidity = true;
        RunWriter w(path, {}, o);
        for (const Frame& f : fs) w.consume(std::make_shared<const Frame>(f));
        w.finish();
    }
    RunReader r(path);
    ASSERT_EQ(r.frame_count(), 5);
    const auto names = r.observable_names();
    for (const char* n : {"rigid_largest_cluster_fraction", "rigid_percolates", "floppy_modes",
                          "rigid_largest_cluster", "rigid_clusters", "redundant_bonds"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    const auto frac = r.series("rigid_largest_cluster_fraction");
    EXPECT_EQ(frac, column(fs, "fraction"));
    EXPECT_EQ(r.series("rigid_percolates"), column(fs, "percolates"));
    EXPECT_EQ(r.series("floppy_modes"), column(fs, "floppy"));
    EXPECT_EQ(r.series("rigid_largest_cluster"), column(fs, "largest"));
    // And from the frames as read back (positions, box and contacts are exact).
    std::vector<Frame> back;
    for (long k = 0; k < 5; ++k) back.push_back(r.read_frame(k));
    EXPECT_EQ(frac, column(back, "fraction"));
    // The check means something: the sequence goes from rigid to floppy.
    EXPECT_GT(frac.front(), 0.5);
    EXPECT_EQ(r.series("rigid_percolates").front(), 1.0);
    EXPECT_LT(frac.back(), frac.front());
    EXPECT_EQ(r.series("rigid_percolates").back(), 0.0);  // below jamming
}

TEST(RunFileRigidity, AbsentUnlessRequestedAndKeptOnResume) {
    TempDir dir;
    const auto fs = frames(4);
    const std::string plain = dir.file("plain.h5");
    {
        RunWriter w(plain, {}, {});
        w.consume(std::make_shared<const Frame>(fs[0]));
        w.finish();
    }
    {
        RunReader r(plain);
        const auto names = r.observable_names();
        EXPECT_EQ(std::find(names.begin(), names.end(), "floppy_modes"), names.end());
        try {
            r.series("rigid_percolates");
            ADD_FAILURE() << "no rigidity series expected";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("rigidity=on"), std::string::npos) << e.what();
        }
    }
    // Resume: cut back to 2 rows, append 2 more with default options: the series continues.
    const std::string path = dir.file("run.h5");
    {
        RunWriterOptions o;
        o.rigidity = true;
        RunWriter w(path, {}, o);
        for (int k = 0; k < 3; ++k) w.consume(std::make_shared<const Frame>(fs[k]));
        w.finish();
    }
    {
        auto w = RunWriter::append(path, 2, {});
        w->consume(std::make_shared<const Frame>(fs[2]));
        w->consume(std::make_shared<const Frame>(fs[3]));
        w->finish();
    }
    RunReader r(path);
    ASSERT_EQ(r.frame_count(), 4);
    EXPECT_EQ(r.series("rigid_largest_cluster_fraction"), column(fs, "fraction"));
}

}  // namespace
}  // namespace jam::io
