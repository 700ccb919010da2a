// The jamscope executable end to end: scripts, -c, stdin, --check, exit codes, Ctrl-C (SIGINT)
// during a run, and the console driven in tmux (prompt, progress line, dashboard preview).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "batch_util.hpp"
#include "json_reader.hpp"

#if JAM_TUI_TEST_IO
#include "storage/run_reader.hpp"
#endif

namespace jam::tui {
namespace {

namespace fs = std::filesystem;
using test::jamscope;
using test::last_json;
using test::Result;
using test::slurp;
using test::temp_dir;

TEST(Batch, ScriptRunsAndWritesJson) {
    const fs::path d = temp_dir("script");
    std::ofstream(d / "ok.jam") << "# a comment\nn = 48\npacking random n=${n} seed=4\n"
                                   "minimize ; show --json\n";
    const Result r = jamscope("ok.jam", d);
    EXPECT_EQ(r.code, 0) << r.err;
    const auto j = last_json(r.out);
    EXPECT_EQ(j["n"].number, 48);
    EXPECT_EQ(j["stop_reason"].string, "converged");
}

TEST(Batch, FirstErrorStopsWithFileLineAndCommand) {
    const fs::path d = temp_dir("error");
    std::ofstream(d / "bad.jam") << "packing random n=32\nshear to=abc\necho not reached\n";
    const Result r = jamscope("bad.jam", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "bad.jam:2: shear: key 'to' expects a number, got 'abc'\n    shear to=abc\n");
    EXPECT_EQ(r.out.find("not reached"), std::string::npos);
    const Result missing = jamscope("nosuch.jam", d);
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.err.find("cannot open 'nosuch.jam'"), std::string::npos) << missing.err;
}

TEST(Batch, DashCAndStdinAndUsage) {
    const fs::path d = temp_dir("modes");
    Result r = jamscope("-c 'packing random n=20 seed=1; show --json'", d);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(last_json(r.out)["n"].number, 20);
    r = jamscope("", d, "packing random n=24\nshow --json\n");  // stdin is not a terminal
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(last_json(r.out)["n"].number, 24);
    r = jamscope("", d, "packing random n=24\nbogus\n");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err.rfind("<stdin>:2: unknown command 'bogus'", 0), 0u) << r.err;
    r = jamscope("--frobnicate", d);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unknown option --frobnicate"), std::string::npos);
}

TEST(Batch, CheckModeListsEveryMistake) {
    const fs::path d = temp_dir("check");
    std::ofstream(d / "mistakes.jam") << "packing random n=0\nshaer to=1\nminimize algorithm=x\n"
                                         "show\nrender out.png color=rainbow\n";
    const Result r = jamscope("--check mistakes.jam", d);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("mistakes.jam:1: packing random: key 'n' must be"), std::string::npos);
    EXPECT_NE(r.err.find("mistakes.jam:2: unknown command 'shaer'"), std::string::npos);
    EXPECT_NE(r.err.find("mistakes.jam:3: minimize: key 'algorithm' must be one of"),
              std::string::npos);
    EXPECT_NE(r.err.find("mistakes.jam:5: render: key 'color' must be one of"), std::string::npos);
    EXPECT_NE(r.err.find("4 problems found"), std::string::npos) << r.err;
    // Nothing ran: no files.
    EXPECT_FALSE(fs::exists(d / "out.png"));
    // Every shipped script parses.
    for (const auto& dir : {"/assets/demos", "/assets/examples"})
        for (const auto& e : fs::directory_iterator(std::string(JAM_SOURCE_DIR) + dir))
            if (e.path().extension() == ".jam") {
                const Result c = jamscope("--check '" + e.path().string() + "'", d);
                EXPECT_EQ(c.code, 0) << e.path() << ": " << c.err;
            }
}

#if JAM_TUI_TEST_IO
TEST(Batch, QuickDemoWritesARunFile) {
    const fs::path d = temp_dir("demo");
    const Result r = jamscope("demo quick out=demo_out", d);
    EXPECT_EQ(r.code, 0) << r.err;
    ASSERT_TRUE(fs::exists(d / "demo_out" / "quick.h5"));
    io::RunReader run((d / "demo_out" / "quick.h5").string());
    EXPECT_GE(run.frame_count(), 11);  // the start state + 10 shear steps
    EXPECT_NE(run.metadata().script.find("packing random"), std::string::npos);
}

// `set threads` is not physics (no checkpoint conflict) but a run file says what it ran on.
TEST(Batch, RunFileRecordsTheThreads) {
    const fs::path d = temp_dir("threads");
    std::ofstream(d / "a.jam") << "packing random n=64 seed=1\nset threads 2\ndump r.h5\n"
                                  "shear to=0.002 dgamma=1e-3\ndump stop\n";
    const Result r = jamscope("--no-progress a.jam", d);
    ASSERT_EQ(r.code, 0) << r.err;
    io::RunReader run((d / "r.h5").string());
    EXPECT_EQ(run.metadata().numbers.at("threads"), 2.0);
}

// Runs `jamscope SCRIPT > OUT 2> ERR` in d in the background, waits until `appears` exists
// (at most `wait_s` seconds) and `settle_ms` more, sends `sig`, and waits for the process to
// end. Returns the seconds from the signal to the exit, or -1 (and a test failure) if it could
// not start.
double signal_when_file_appears(const fs::path& d, const std::string& script,
                                const std::string& out, const std::string& err,
                                const fs::path& appears, double wait_s, int settle_ms, int sig) {
    const std::string cmd = "cd '" + d.string() + "' && exec " JAMSCOPE_EXE " " + script +
                            " > " + out + " 2> " + err;
    FILE* p = popen(("sh -c \"" + cmd + "\" & echo $!").c_str(), "r");
    int pid = 0;
    if (!p || fscanf(p, "%d", &pid) != 1) {
        ADD_FAILURE() << "cannot start " << cmd;
        if (p) pclose(p);
        return -1;
    }
    for (int i = 0; i < wait_s * 40 && !fs::exists(appears); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    std::this_thread::sleep_for(std::chrono::milliseconds(settle_ms));
    const auto t0 = std::chrono::steady_clock::now();
    kill(pid, sig);
    // Not our child (the shell's), so poll for its disappearance.
    for (int i = 0; i < 300 && kill(pid, 0) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    pclose(p);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(Batch, SigintDuringShearExits130WithValidFiles) {
    const fs::path d = temp_dir("sigint");
    std::ofstream(d / "long.jam") << "packing random n=200 seed=1\nset phi 0.86\n"
                                     "dump run.h5\nshear to=10 dgamma=1e-3\necho not reached\n";
    // Wait until the shear is running (the run file has rows), then interrupt.
    const double dt = signal_when_file_appears(d, "long.jam", "out.txt", "err.txt", d / "run.h5",
                                               5.0, 800, SIGINT);
    ASSERT_GE(dt, 0);
    EXPECT_LT(dt, 3.0);  // a stop acts within a second; the margin is for a loaded 2-core CI box
    const std::string err = slurp(d / "err.txt");
    EXPECT_NE(err.find("long.jam:4: shear: interrupted"), std::string::npos) << err;
    EXPECT_EQ(slurp(d / "out.txt").find("not reached"), std::string::npos);
    io::RunReader r((d / "run.h5").string());
    EXPECT_GT(r.frame_count(), 1);
    EXPECT_EQ(r.particle_count(), 200);
}

TEST(Batch, ShearKilledAndContinuedFromCheckpointEqualsUninterrupted) {
    const fs::path d = temp_dir("resume");
    const std::string head = "packing random n=300 seed=2\nset phi 0.87\n";
    std::ofstream(d / "a.jam") << head << "dump a.h5\nshear to=0.3 dgamma=1e-3\nshow --json\n";
    const Result a = jamscope("a.jam", d);
    ASSERT_EQ(a.code, 0) << a.err;
    std::ofstream(d / "b.jam") << head
                               << "dump b.h5\nshear to=0.3 dgamma=1e-3 checkpoint=b.ckpt "
                                  "checkpoint_every=25\n";
    // SIGKILL: no chance to close anything.
    ASSERT_GE(signal_when_file_appears(d, "b.jam", "bout.txt", "berr.txt", d / "b.ckpt", 10.0,
                                       300, SIGKILL),
              0);
    ASSERT_TRUE(fs::exists(d / "b.ckpt"));
    std::ofstream(d / "c.jam") << "shear continue=b.ckpt\nshow --json\n";
    const Result c = jamscope("c.jam", d);
    ASSERT_EQ(c.code, 0) << c.err << c.out;
    const test::Json ja = last_json(a.out), jc = last_json(c.out);
    for (const char* k : {"gamma", "energy", "sigma_xy", "pressure", "n_contacts"})
        EXPECT_EQ(ja[k].number, jc[k].number) << k << " differs after the resume";
    io::RunReader ra((d / "a.h5").string()), rb((d / "b.h5").string());
    EXPECT_EQ(ra.frame_count(), rb.frame_count());
    EXPECT_EQ(ra.series("sigma_xy"), rb.series("sigma_xy"));  // every row, bit for bit
}

TEST(Batch, TrainingKilledAndContinuedFromCheckpointEqualsUninterrupted) {
    const fs::path d = temp_dir("train_resume");
    const std::string head = "packing random n=200 phi=0.8395 seed=3\n";
    std::ofstream(d / "a.jam") << head << "dump a.h5\ntrain phimax=0.86 frame_every=50\n"
                               << "show --json\n";
    const Result a = jamscope("a.jam", d);
    ASSERT_EQ(a.code, 0) << a.err;
    std::ofstream(d / "b.jam") << head
                               << "dump b.h5\ntrain phimax=0.86 frame_every=50 checkpoint=b.ckpt "
                                  "checkpoint_every=40\n";
    // SIGKILL mid-training (or, on a fast machine, after it: a late checkpoint).
    ASSERT_GE(signal_when_file_appears(d, "b.jam", "bout.txt", "berr.txt", d / "b.ckpt", 10.0, 0,
                                       SIGKILL),
              0);
    ASSERT_TRUE(fs::exists(d / "b.ckpt"));
    std::ofstream(d / "c.jam") << "train continue=b.ckpt\nshow --json\n";
    const Result c = jamscope("c.jam", d);
    ASSERT_EQ(c.code, 0) << c.err << c.out;
    EXPECT_NE(c.out.find("train continue: from step "), std::string::npos) << c.out;
    const test::Json ja = last_json(a.out), jc = last_json(c.out);
    for (const char* k : {"phi_j0", "phi", "energy", "pressure", "sigma_xy", "n_contacts",
                          "iterations"})
        EXPECT_EQ(ja[k].number, jc[k].number) << k << " differs after the resume";
    io::RunReader ra((d / "a.h5").string()), rb((d / "b.h5").string());
    EXPECT_EQ(ra.frame_count(), rb.frame_count());
    EXPECT_EQ(ra.series("energy"), rb.series("energy"));  // every row, bit for bit

    // What comes from the checkpoint can't be given again; a shear checkpoint is not a training.
    std::ofstream(d / "e.jam") << "train continue=b.ckpt phimax=0.9\n";
    const Result e = jamscope("e.jam", d);
    EXPECT_NE(e.code, 0);
    EXPECT_NE(e.err.find("e.jam:1: train continue: phimax= comes from the checkpoint"),
              std::string::npos)
        << e.err;
}
#endif

// ---- tmux ----

bool have_tmux() { return std::system("command -v tmux > /dev/null 2>&1") == 0; }

std::string tmux_capture(const std::string& session) {
    const fs::path f = fs::temp_directory_path() / ("jamscope_tmux_" + session + ".txt");
    std::system(("tmux capture-pane -p -t " + session + " > '" + f.string() + "'").c_str());
    return slurp(f);
}

bool wait_for_text(const std::string& session, const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (tmux_capture(session).find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

struct TmuxSession {
    std::string name;
    TmuxSession(const std::string& n, const std::string& command)
        : name(n + "_" + test::checkout_tag()) {
        std::system(("tmux kill-session -t " + name + " 2>/dev/null").c_str());
        const fs::path home = temp_dir("home_" + n);  // history file goes here
        std::system(("tmux new-session -d -s " + name + " -x 150 -y 45 \"env HOME='" +
                     home.string() + "' COLORTERM=truecolor " + command + "\"")
                        .c_str());
    }
    void keys(const std::string& k) {
        std::system(("tmux send-keys -t " + name + " " + k).c_str());
    }
    ~TmuxSession() { std::system(("tmux kill-session -t " + name + " 2>/dev/null").c_str()); }
};

TEST(Tmux, ReplPromptProgressAndStop) {
    if (!have_tmux()) GTEST_SKIP() << "tmux not installed";
    TmuxSession t("jamscope_repl", JAMSCOPE_EXE);
    ASSERT_TRUE(wait_for_text(t.name, "jamscope>", 5)) << tmux_capture(t.name);
    t.keys("'packing random n=200 seed=1' Enter");
    ASSERT_TRUE(wait_for_text(t.name, "packing: 200 disks", 5)) << tmux_capture(t.name);
    t.keys("'train phimax=1.2' Enter");
    // The live progress line: percentage and ETA.
    ASSERT_TRUE(wait_for_text(t.name, "ETA", 8)) << tmux_capture(t.name);
    EXPECT_NE(tmux_capture(t.name).find("%  step"), std::string::npos);
    // A key alone never stops the run: 's' is the start of a word, which stops it when
    // typed whole.
    t.keys("s");
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    EXPECT_EQ(tmux_capture(t.name).find("stopping"), std::string::npos) << tmux_capture(t.name);
    EXPECT_EQ(tmux_capture(t.name).find("train: stopped"), std::string::npos);
    t.keys("'top' Enter");
    ASSERT_TRUE(wait_for_text(t.name, "train: stopped", 3)) << tmux_capture(t.name);
    t.keys("'sh' Tab Tab");  // completion lists shear and show
    ASSERT_TRUE(wait_for_text(t.name, "shear", 3));
    t.keys("C-u 'quit' Enter");
}

TEST(Tmux, DashboardShowsStatePreviewAndProgress) {
    if (!have_tmux()) GTEST_SKIP() << "tmux not installed";
    TmuxSession t("jamscope_dash", std::string(JAMSCOPE_EXE) + " --dashboard");
    ASSERT_TRUE(wait_for_text(t.name, "jamscope>", 5)) << tmux_capture(t.name);
    t.keys("'packing random n=150 seed=2' Enter");
    ASSERT_TRUE(wait_for_text(t.name, "150 disks", 5)) << tmux_capture(t.name);
    // The half-block colour preview of the packing.
    ASSERT_TRUE(wait_for_text(t.name, "\u2580\u2580\u2580", 3)) << tmux_capture(t.name);
    t.keys("'train phimax=1.2' Enter");
    ASSERT_TRUE(wait_for_text(t.name, "ETA", 8)) << tmux_capture(t.name);
    t.keys("'stop' Enter");
    ASSERT_TRUE(wait_for_text(t.name, "train: stopped", 3)) << tmux_capture(t.name);
    t.keys("'quit' Enter");
}

}  // namespace
}  // namespace jam::tui
