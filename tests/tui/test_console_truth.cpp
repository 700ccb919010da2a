// The console tells the truth: one applied strain and one box strain, named so everywhere;
// checkpoints that always exist and carry their physics; bad input refused with a message that
// names what is wrong, never turned into NaN or an unreadable file. Each test drives the real
// executable, as a user would.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "batch_util.hpp"
#include "json_reader.hpp"

#if JAM_TUI_TEST_IO
#include "storage/checkpoint.hpp"
#include "storage/run_reader.hpp"
#endif
#if JAM_TUI_TEST_VIZ
#include "viz/image.hpp"
#endif

namespace jam::tui {
namespace {

namespace fs = std::filesystem;
using test::jamscope;
using test::last_json;
using test::Result;
using test::slurp;
using test::temp_dir;

bool contains(const std::string& s, const std::string& what) {
    return s.find(what) != std::string::npos;
}

// Every JSON report of `text`, in order.
std::vector<test::Json> all_json(const std::string& text) {
    std::vector<test::Json> js;
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);)
        if (!l.empty() && l[0] == '{') js.push_back(test::parse_json(l));
    return js;
}

// A trained, shear-stabilised state: its box strain is not zero, so every place that confuses
// the box strain with the applied strain shows it.
const char* kStabilisedState =
    "packing random n=100 seed=2\ntrain phimax=0.86\nprepare dphi=1e-2\n";

#if JAM_TUI_TEST_IO
TEST(ConsoleTruth, AppliedStrainAgreesLiveInHistoryInRunFileAndAfterLoad) {
    const fs::path d = temp_dir("truth_strain");
    std::ofstream(d / "a.jam") << kStabilisedState
                               << "show --json\ndump r.h5\nshear to=0.01 dgamma=1e-3\n"
                                  "dump stop\nshow --json\nshow history --json\n";
    const Result a = jamscope("--no-progress a.jam", d);
    ASSERT_EQ(a.code, 0) << a.err;
    // Every JSON line in order: the prepared state, the sheared state, the history.
    const std::vector<test::Json> js = all_json(a.out);
    ASSERT_EQ(js.size(), 3u) << a.out;
    const double gamma0 = js[0]["gamma"].number;
    EXPECT_GT(std::fabs(gamma0), 1e-6) << "the prepared state should carry a box strain";
    EXPECT_EQ(js[0]["strain"].number, 0.0);  // a new state: nothing applied yet
    const test::Json& live = js[1];
    EXPECT_NEAR(live["strain"].number, 0.01, 1e-12);
    EXPECT_NEAR(live["gamma"].number, gamma0 + 0.01, 1e-12);
    EXPECT_EQ(live["protocol"].string, "shear");
    EXPECT_EQ(live["step"].number, 10);
    const auto& rows = js[2]["history"].array;
    ASSERT_EQ(rows.size(), 11u);  // strain 0, 0.001, ..., 0.01: the run, starting at 0
    for (size_t k = 0; k < rows.size(); ++k) {
        EXPECT_NEAR(rows[k]["strain"].number, 1e-3 * k, 1e-12) << "row " << k;
        EXPECT_NEAR(rows[k]["gamma"].number, gamma0 + 1e-3 * k, 1e-12) << "row " << k;
    }
    // The run file holds the box strain and the run's origin; after load + frame last the
    // console reports exactly what the live session did.
    io::RunReader run((d / "r.h5").string());
    const auto g = run.series("gamma"), o = run.series("strain_origin");
    ASSERT_FALSE(g.empty());
    EXPECT_NEAR(g.back() - o.back(), 0.01, 1e-12);
    std::ofstream(d / "b.jam") << "load r.h5\nframe last\nshow --json\nshow history --json\n";
    const Result b = jamscope("--no-progress b.jam", d);
    ASSERT_EQ(b.code, 0) << b.err;
    const std::vector<test::Json> jb = all_json(b.out);
    ASSERT_EQ(jb.size(), 2u) << b.out;
    for (const char* k : {"strain", "gamma", "sigma_xy", "pressure", "step"})
        EXPECT_EQ(jb[0][k].number, live[k].number) << k;
    EXPECT_EQ(jb[0]["protocol"].string, "shear");
    const auto& loaded_rows = jb[1]["history"].array;
    ASSERT_EQ(loaded_rows.size(), rows.size()) << "the loaded history is the file's last run";
    for (size_t k = 0; k < rows.size(); ++k)
        EXPECT_EQ(loaded_rows[k]["strain"].number, rows[k]["strain"].number) << "row " << k;
}

TEST(ConsoleTruth, ShortShearRunLeavesACheckpointWithItsSettings) {
    const fs::path d = temp_dir("truth_ckpt");
    // 20 steps, fewer than checkpoint_every = 100: the checkpoint is written at the end.
    std::ofstream(d / "a.jam") << "packing random n=64 seed=3\nset phi 0.88\n"
                                  "shear to=0.02 dgamma=1e-3 checkpoint=s.ckpt\n";
    const Result a = jamscope("--no-progress a.jam", d);
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_TRUE(fs::exists(d / "s.ckpt"));
    const io::Checkpoint ck = io::read_checkpoint((d / "s.ckpt").string());
    EXPECT_EQ(ck.integers.at("step"), 20);
    // The physics it ran with travels with it.
    EXPECT_EQ(ck.numbers.at("setting.alpha"), 2.0);
    EXPECT_EQ(ck.numbers.at("setting.ftol"), 1e-14);
    // Continuing a finished run is a run of zero further steps, not an error.
    std::ofstream(d / "b.jam") << "shear continue=s.ckpt\nshow --json\n";
    const Result b = jamscope("--no-progress b.jam", d);
    EXPECT_EQ(b.code, 0) << b.err;
    EXPECT_NEAR(last_json(b.out)["strain"].number, 0.02, 1e-12) << b.out;
}

TEST(ConsoleTruth, ContinueRefusesAnExplicitlyConflictingSettingAndAdoptsTheRest) {
    const fs::path d = temp_dir("truth_settings");
    std::ofstream(d / "a.jam") << "packing random n=64 seed=3\nset phi 0.88\n"
                                  "shear to=0.005 dgamma=1e-3 checkpoint=s.ckpt\n";
    ASSERT_EQ(jamscope("--no-progress a.jam", d).code, 0);
    std::ofstream(d / "b.jam") << "set alpha 2.5\nshear continue=s.ckpt\n";
    const Result b = jamscope("--no-progress b.jam", d);
    EXPECT_EQ(b.code, 1);
    EXPECT_TRUE(contains(b.err, "was run with alpha = 2, but `set alpha 2.5` is in force"))
        << b.err;
    // A checkpoint written with alpha = 2.5 continues with 2.5 in a fresh session (default 2).
    std::ofstream(d / "c.jam") << "set alpha 2.5\npacking random n=64 seed=3\nset phi 0.88\n"
                                  "shear to=0.005 dgamma=1e-3 checkpoint=h.ckpt\n";
    ASSERT_EQ(jamscope("--no-progress c.jam", d).code, 0);
    std::ofstream(d / "e.jam") << "shear continue=h.ckpt\nshow params\n";
    const Result e = jamscope("--no-progress e.jam", d);
    EXPECT_EQ(e.code, 0) << e.err;
    EXPECT_TRUE(contains(e.out, "using the checkpoint's settings: alpha = 2.5")) << e.out;
}

TEST(ConsoleTruth, CoincidentDisksAreRefusedAtLoadNamingThem) {
    const fs::path d = temp_dir("truth_coincident");
    std::ofstream(d / "a.jam") << "packing random n=12 seed=1 phi=0.5\nexport p.data\n";
    ASSERT_EQ(jamscope("--no-progress a.jam", d).code, 0);
    // Copy atom 3's line onto atom 5 (same position, id kept).
    std::ifstream in(d / "p.data");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    size_t atoms = 0;
    while (atoms < lines.size() && lines[atoms].rfind("Atoms", 0) != 0) ++atoms;
    ASSERT_LT(atoms + 6, lines.size());
    const size_t l3 = atoms + 4, l5 = atoms + 6;  // a blank line follows the section header
    std::istringstream s3(lines[l3]);
    std::string id3, rest;
    s3 >> id3;
    std::getline(s3, rest);
    std::istringstream s5(lines[l5]);
    std::string id5;
    s5 >> id5;
    lines[l5] = id5 + rest;
    std::ofstream out(d / "bad.data");
    for (const auto& l : lines) out << l << "\n";
    out.close();
    std::ofstream(d / "b.jam") << "load bad.data\nshow\n";
    const Result b = jamscope("--no-progress b.jam", d);
    EXPECT_EQ(b.code, 1);
    const std::string want = "particles " + std::to_string(std::stoi(id3) - 1) + " and " +
                             std::to_string(std::stoi(id5) - 1);
    EXPECT_TRUE(contains(b.err, want)) << b.err;
    EXPECT_TRUE(contains(b.err, "same position")) << b.err;
    EXPECT_FALSE(contains(b.out + b.err, "nan")) << b.out << b.err;
}

TEST(ConsoleTruth, ExportedDumpIsReadBackAndEveryFileIsNamed) {
    const fs::path d = temp_dir("truth_dump");
    std::ofstream(d / "a.jam") << "packing random n=40 seed=5 phi=0.86\nminimize\nshear to=0.3 "
                                  "dgamma=0.05\nshow --json\nexport b.dump\n";
    const Result a = jamscope("--no-progress a.jam", d);
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_TRUE(contains(a.out, "b.dump (LAMMPS dump of the disks")) << a.out;
    EXPECT_TRUE(contains(a.out, "b.contacts.dump (LAMMPS `dump local` of the contacts")) << a.out;
    ASSERT_TRUE(fs::exists(d / "b.contacts.dump"));
    const test::Json live = last_json(a.out);
    std::ofstream(d / "b.jam") << "load b.dump\nshow --json\n";
    const Result b = jamscope("--no-progress b.jam", d);
    ASSERT_EQ(b.code, 0) << b.err;
    const test::Json loaded = last_json(b.out);
    EXPECT_EQ(loaded["n"].number, 40);
    EXPECT_NEAR(loaded["phi"].number, live["phi"].number, 1e-12);
    // The dump keeps positions to 17 digits: the same energy and stress to round-off.
    EXPECT_NEAR(loaded["energy"].number, live["energy"].number,
                1e-9 * std::fabs(live["energy"].number));
    EXPECT_NEAR(loaded["sigma_xy"].number, live["sigma_xy"].number,
                1e-9 * std::fabs(live["pressure"].number));
    std::ofstream(d / "c.jam") << "load b.dump frame=100\n";
    const Result c = jamscope("--no-progress c.jam", d);
    EXPECT_EQ(c.code, 1);
    EXPECT_TRUE(contains(c.err, "frame 100 does not exist")) << c.err;
}

TEST(ConsoleTruth, LoadFrameBelowMinusOneIsRefused) {
    const fs::path d = temp_dir("truth_frame");
    std::ofstream(d / "a.jam") << "packing random n=30 seed=1\nminimize\nsave s.h5\n";
    ASSERT_EQ(jamscope("--no-progress a.jam", d).code, 0);
    const Result b = jamscope("--no-progress -c 'load s.h5 frame=-5'", d);
    EXPECT_EQ(b.code, 1);
    EXPECT_TRUE(contains(b.err, "key 'frame' must be")) << b.err;
}
#endif

TEST(ConsoleTruth, SweepRefusesWhatTheSingleCommandsRefuse) {
    const fs::path d = temp_dir("truth_sweep");
    Result r = jamscope("--no-progress -c 'sweep seeds=1 n=30 phimax=0.5'", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "must be above the start density")) << r.err;
    r = jamscope("--no-progress -c 'sweep seeds=1 n=30 phimax=0.86 dphi=0.9'", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "as for prepare")) << r.err;
    EXPECT_FALSE(contains(r.out, "nan")) << r.out;
}

TEST(ConsoleTruth, CheckAppliesTheValueChecksOfExecution) {
    const fs::path d = temp_dir("truth_check");
    std::ofstream(d / "s.jam") << "packing random n=40\nrender x.png width=7680 height=4320\n"
                                  "record m.avi\nrender r.tiff\npacking random n=2\n";
    const Result r = jamscope("--check s.jam", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "s.jam:2: render: key 'width' must be [16, 4096]")) << r.err;
    EXPECT_TRUE(contains(r.err, "s.jam:3: record: 'm.avi' is not a movie file name")) << r.err;
    EXPECT_FALSE(contains(r.err, "format=")) << r.err;  // record has no format key
    EXPECT_TRUE(contains(r.err, "s.jam:4: render: 'r.tiff' is not a picture file name")) << r.err;
    EXPECT_TRUE(contains(r.err, "s.jam:5: packing random: key 'n' must be")) << r.err;
    EXPECT_TRUE(contains(r.err, "4 problems found")) << r.err;
}

TEST(ConsoleTruth, MessagesNameTheStatementOnceAndCutLongLines) {
    const fs::path d = temp_dir("truth_messages");
    Result r = jamscope("-c 'packing random n=30; echo hi; shear'", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err.rfind("-c:3: shear: needs to=", 0), 0u) << r.err;
    EXPECT_FALSE(contains(r.err, "shear: shear:")) << r.err;
    r = jamscope("-c 'packing random seed=99999999999999999999'", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "out of range")) << r.err;
    const std::string huge(100000, 'x');
    std::ofstream(d / "long.jam") << huge << "\n";
    r = jamscope("long.jam", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_LT(r.err.size(), 2000u) << "a 100 kB bad line is echoed cut, once";
    EXPECT_TRUE(contains(r.err, "100000 characters in all")) << r.err.substr(0, 500);
    // -0 prints as 0.
    r = jamscope("--no-progress -c 'packing random n=30 phi=0.3 seed=1; minimize'", d);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(contains(r.out, "-0,")) << r.out;
    EXPECT_FALSE(contains(r.out, "= -0 ")) << r.out;
}

#if JAM_TUI_TEST_VIZ
TEST(ConsoleTruth, RenderWritesRealJpegAndRefusesUnknownExtensions) {
    const fs::path d = temp_dir("truth_jpeg");
    const Result r = jamscope(
        "--no-progress -c 'packing random n=40 seed=1; render r.jpg width=64 height=64; "
        "render r.png width=64 height=64'",
        d);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string jpg = slurp(d / "r.jpg");
    ASSERT_GE(jpg.size(), 4u);
    EXPECT_EQ(static_cast<unsigned char>(jpg[0]), 0xFF);  // JPEG SOI marker
    EXPECT_EQ(static_cast<unsigned char>(jpg[1]), 0xD8);
    EXPECT_NE(jpg.substr(1, 3), "PNG");
    const Result bad = jamscope("--no-progress -c 'packing random n=40; render r.bmp'", d);
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(contains(bad.err, "not a picture file name (.png, or .jpg / .jpeg)")) << bad.err;
    EXPECT_FALSE(fs::exists(d / "r.bmp"));
}
#endif

}  // namespace
}  // namespace jam::tui
