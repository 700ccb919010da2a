// The explorer experience, end to end through the jamscope executable: the REPL's
// pause and background output (tmux), the dashboard's State panel, log, small layout and
// preview (tmux), movies with a frame budget (ffprobe), and the demos' outcomes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "batch_util.hpp"
#include "json_reader.hpp"
#include "tui/frontends/dashboard_text.hpp"

namespace jam::tui {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) { return test::temp_dir(name, "jamscope_explorer_"); }
using test::slurp;

// Runs a shell command; returns its exit code and stdout.
std::pair<int, std::string> sh(const std::string& cmd) {
    // One file per process: ctest runs tests in parallel processes, which must not share it.
    const fs::path out = fs::temp_directory_path() /
                         ("jamscope_explorer_sh_" + std::to_string(getpid()) + ".txt");
    const int st = std::system((cmd + " > '" + out.string() + "' 2>&1").c_str());
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out)};
}

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " > /dev/null 2>&1").c_str()) == 0;
}

// ---- tmux ----

struct Tmux {
    std::string name;
    Tmux(const std::string& n, const std::string& command, int cols = 150, int rows = 45)
        : name(n + "_" + test::checkout_tag()) {
        std::system(("tmux kill-session -t " + name + " 2>/dev/null").c_str());
        const fs::path home = temp_dir("home_" + n);
        std::system(("tmux new-session -d -s " + name + " -x " + std::to_string(cols) + " -y " +
                     std::to_string(rows) + " \"cd '" + home.string() + "' && env HOME='" +
                     home.string() + "' COLORTERM=truecolor " + command + "\"")
                        .c_str());
    }
    ~Tmux() { std::system(("tmux kill-session -t " + name + " 2>/dev/null").c_str()); }
    void keys(const std::string& k) const {
        std::system(("tmux send-keys -t " + name + " " + k).c_str());
    }
    // The screen as text (escapes = true: with colours, -e).
    std::string screen(bool escapes = false) const {
        const fs::path f = fs::temp_directory_path() / ("jamscope_explorer_" + name + ".txt");
        std::system(("tmux capture-pane -p " + std::string(escapes ? "-e " : "") + "-t " + name +
                     " > '" + f.string() + "'")
                        .c_str());
        return slurp(f);
    }
    bool wait_for(const std::string& text, double seconds) const {
        const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < end) {
            if (screen().find(text) != std::string::npos) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return false;
    }
    // The line of the screen containing `text` (empty if none).
    std::string line_with(const std::string& text) const {
        std::istringstream is(screen());
        for (std::string l; std::getline(is, l);)
            if (l.find(text) != std::string::npos) return l;
        return "";
    }
};

// The value after `key` in `text` (e.g. "step 120" -> 120), or -1.
long number_after(const std::string& text, const std::string& key) {
    const auto p = text.rfind(key);
    if (p == std::string::npos) return -1;
    return std::atol(text.c_str() + p + key.size());
}

TEST(Explorer, ReplPauseHoldsAcrossTypedLinesUntilResume) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_pause", JAMSCOPE_EXE);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=300 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("packing: 300 disks", 5)) << t.screen();
    t.keys("'train phimax=1.2 &' Enter");
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    t.keys("'pause' Enter");
    ASSERT_TRUE(t.wait_for("paused", 3)) << t.screen();
    // The acknowledgement has its own line: not written over a prompt drawn too early.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(t.line_with("paused").find("pe>"), std::string::npos) << t.screen();
    // Lines typed while paused must not resume the job.
    t.keys("'echo hi' Enter");
    ASSERT_TRUE(t.wait_for("hi", 3)) << t.screen();
    t.keys("'status' Enter");
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const std::string first = t.line_with("PAUSED");
    ASSERT_FALSE(first.empty()) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    t.keys("C-l 'status' Enter");  // clear the screen so only the new status line shows
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const std::string second = t.line_with("PAUSED");
    ASSERT_FALSE(second.empty()) << t.screen();
    EXPECT_EQ(number_after(first, "step "), number_after(second, "step ")) << first << "\n"
                                                                           << second;
    // Elapsed running time (and so the ETA) holds still while paused.
    const auto elapsed = [](const std::string& l) {
        const auto p = l.find("[");
        return p == std::string::npos ? std::string() : l.substr(p, l.find(" elapsed") - p);
    };
    EXPECT_EQ(elapsed(first), elapsed(second)) << first << "\n" << second;
    t.keys("'status --json' Enter");
    ASSERT_TRUE(t.wait_for("\"paused\":true", 3)) << t.screen();
    t.keys("'resume' Enter");
    ASSERT_TRUE(t.wait_for("resumed", 3)) << t.screen();
    t.keys("'stop' Enter");
    ASSERT_TRUE(t.wait_for("train: stopped", 5)) << t.screen();
    t.keys("'quit' Enter");
}

// While a command runs in the foreground the REPL reads whole typed lines: the words mean
// what they say (the 's' of `status` or `pause` does not stop the run), the typed text is
// shown as it is typed, and commands that need the state are refused with the reason.
TEST(Explorer, ReplTypedWordsDuringAForegroundRun) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_words", JAMSCOPE_EXE);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=400 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("packing: 400 disks", 5)) << t.screen();
    t.keys("'train phimax=1.2' Enter");
    ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
    t.keys("'sta'");  // half-typed: shown after the progress line, nothing happens
    ASSERT_TRUE(t.wait_for("> sta", 3)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    EXPECT_EQ(t.screen().find("stopp"), std::string::npos) << t.screen();
    t.keys("'tus' Enter");
    ASSERT_TRUE(t.wait_for("jamscope (train)> status", 3)) << t.screen();
    t.keys("'pause' Enter");
    ASSERT_TRUE(t.wait_for("paused", 3)) << t.screen();
    t.keys("'status' Enter");
    ASSERT_TRUE(t.wait_for("PAUSED]", 3)) << t.screen();
    t.keys("'show --json' Enter");  // the latest frame of the job, or the state it started from
    ASSERT_TRUE(t.wait_for("\"phi\":", 3)) << t.screen();
    EXPECT_NE(t.screen().find("\"busy\":true"), std::string::npos) << t.screen();
    t.keys("'minimize' Enter");
    ASSERT_TRUE(t.wait_for("is running in the foreground", 3)) << t.screen();
    t.keys("'wait' Enter");
    ASSERT_TRUE(t.wait_for("already waiting", 3)) << t.screen();
    t.keys("'resume' Enter");
    ASSERT_TRUE(t.wait_for("resumed", 3)) << t.screen();
    EXPECT_EQ(t.screen().find("stopped"), std::string::npos) << t.screen();
    t.keys("'stop' Enter");
    ASSERT_TRUE(t.wait_for("train: stopped", 5)) << t.screen();
    // The report starts its own line: not glued to the progress line it replaced.
    EXPECT_EQ(t.line_with("train: stopped").find("elapsed"), std::string::npos) << t.screen();
    t.keys("'show' Enter");  // the console is idle again: a normal prompt and command
    ASSERT_TRUE(t.wait_for("phi", 3)) << t.screen();
    t.keys("'quit' Enter");
}

// A foreground result is printed on a line of its own, never after the last progress line.
TEST(Explorer, ReplResultIsNotGluedToTheProgressLine) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_glue", JAMSCOPE_EXE);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=300 phi=0.86 seed=1; minimize' Enter");
    ASSERT_TRUE(t.wait_for("minimize:", 20)) << t.screen();
    t.keys("'shear to=0.2 dgamma=1e-3' Enter");
    ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
    ASSERT_TRUE(t.wait_for("shear:", 60)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::string line = t.line_with("shear:");
    EXPECT_EQ(line.rfind("shear:", 0), 0u) << t.screen();
    EXPECT_EQ(line.find("ETA"), std::string::npos) << t.screen();
    t.keys("'quit' Enter");
}

// The pids of running jamscope processes whose command line holds `tag`.
std::vector<int> jamscope_pids(const std::string& tag) {
    std::vector<int> pids;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string cmdline = slurp(e.path() / "cmdline"), comm = slurp(e.path() / "comm");
        if (comm.rfind("jamscope", 0) == 0 && cmdline.find(tag) != std::string::npos)
            pids.push_back(std::stoi(name));
    }
    return pids;
}

bool ended_within(const std::string& tag, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (jamscope_pids(tag).empty()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

TEST(Explorer, DashboardWithoutATerminalRefuses) {
    const fs::path dir = temp_dir("dash_noterm");
    // `timeout` ends it if it hangs: 124 would be the failure.
    const auto [code, out] = sh("cd '" + dir.string() + "' && timeout 20 " JAMSCOPE_EXE
                                " --dashboard < /dev/null");
    EXPECT_EQ(code, 2) << out;
    EXPECT_NE(out.find("--dashboard needs an interactive terminal"), std::string::npos) << out;
}

TEST(Explorer, DashboardEndsOnSigtermAndOnCtrlCWhenIdle) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    {
        const std::string tag = "tag=jx_dash_term_" + std::to_string(getpid());
        Tmux t("jx_dash_term", std::string(JAMSCOPE_EXE) + " --dashboard -D " + tag, 100, 30);
        ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
        t.keys("'packing random n=400 seed=1' Enter");
        ASSERT_TRUE(t.wait_for("400 disks", 5)) << t.screen();
        t.keys("'train phimax=1.2' Enter");  // SIGTERM while a job runs: stopped, then out
        ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
        const auto pids = jamscope_pids(tag);
        ASSERT_EQ(pids.size(), 1u);
        kill(pids[0], SIGTERM);
        EXPECT_TRUE(ended_within(tag, 5)) << t.screen();
    }
    {
        const std::string tag = "tag=jx_dash_int_" + std::to_string(getpid());
        Tmux t("jx_dash_int", std::string(JAMSCOPE_EXE) + " --dashboard -D " + tag, 100, 30);
        ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
        t.keys("'packing random n=400 seed=1' Enter");
        ASSERT_TRUE(t.wait_for("400 disks", 5)) << t.screen();
        t.keys("'train phimax=1.2' Enter");
        ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
        t.keys("C-c");  // the first stops the job, and the dashboard stays
        ASSERT_TRUE(t.wait_for("train: stopped", 5)) << t.screen();
        EXPECT_FALSE(jamscope_pids(tag).empty());
        t.keys("C-c");  // nothing to stop: leave
        EXPECT_TRUE(ended_within(tag, 5)) << t.screen();
    }
}

// SIGTERM during a foreground run in the REPL: the run stops, its run file is closed valid,
// and jamscope ends (exit 143).
TEST(Explorer, ReplSigtermStopsTheRunKeepsItsFileAndEnds) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    const fs::path dir = temp_dir("repl_term");
    const std::string tag = "tag=jx_repl_term_" + std::to_string(getpid());
    const fs::path status = dir / "status.txt";
    {
        Tmux t("jx_repl_term", std::string(JAMSCOPE_EXE) + " -D " + tag + "; echo \\$? > '" +
                                   status.string() + "'");
        ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
        t.keys("'packing random n=300 phi=0.86 seed=1; minimize; dump " + (dir / "run.h5").string() +
               "' Enter");
        ASSERT_TRUE(t.wait_for("dump:", 20)) << t.screen();
        t.keys("'shear to=1 dgamma=1e-3' Enter");
        ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
        const auto pids = jamscope_pids(tag);
        ASSERT_EQ(pids.size(), 1u);
        kill(pids[0], SIGTERM);
        ASSERT_TRUE(ended_within(tag, 5)) << t.screen();
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    EXPECT_EQ(slurp(status), "143\n");
#ifdef JAM_TUI_TEST_IO
    const auto [code, out] = sh(std::string(JAMSCOPE_EXE) + " -c 'load " + (dir / "run.h5").string() +
                                "; frame last'");
    EXPECT_EQ(code, 0) << out;
#endif
}

TEST(Explorer, ReplBackgroundResultRedrawsThePromptAndTheHalfTypedLine) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_prompt", JAMSCOPE_EXE);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=100 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("packing: 100 disks", 5)) << t.screen();
    t.keys("'minimize &' Enter");
    t.keys("'show pa'");  // half-typed, not entered
    ASSERT_TRUE(t.wait_for("minimize:", 10)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    // The result is on its own line(s) and the prompt with the half-typed text is redrawn
    // below it, as the last non-empty line.
    std::istringstream is(t.screen());
    std::string l, last;
    while (std::getline(is, l))
        if (l.find_first_not_of(' ') != std::string::npos) last = l;
    EXPECT_EQ(last.substr(0, 17), "jamscope> show pa") << t.screen();
    EXPECT_EQ(t.line_with("minimize:").find("jamscope>"), std::string::npos) << t.screen();
    t.keys("'rams' Enter");  // the line typed before the message is still there
    ASSERT_TRUE(t.wait_for("ftol", 3)) << t.screen();
    t.keys("'quit' Enter");
}

TEST(Explorer, ReplLargePackingShowsProgressAndStops) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_pack", JAMSCOPE_EXE);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=10000000' Enter");
    ASSERT_TRUE(t.wait_for("placing 10000000 disks", 10)) << t.screen();  // the progress line
    t.keys("C-c");
    ASSERT_TRUE(t.wait_for("stopped before the packing was made", 60)) << t.screen();
    t.keys("'show' Enter");
    ASSERT_TRUE(t.wait_for("no configuration", 5)) << t.screen();
    // Not stopped, it is made without measuring contacts (a minute and 4.5 GB before).
    t.keys("'packing random n=10000000 seed=2' Enter");
    ASSERT_TRUE(t.wait_for("packing: 10000000 disks", 60)) << t.screen();
    t.keys("'quit' Enter");
}

TEST(Explorer, DashboardStatePanelStaysLiveAfterWorkerCommands) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_state", std::string(JAMSCOPE_EXE) + " --dashboard", 160, 48);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=200 phi=0.86 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("200 disks", 5)) << t.screen();
    t.keys("'minimize' Enter");
    ASSERT_TRUE(t.wait_for("minimize:", 20)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    EXPECT_EQ(t.screen().find("no configuration"), std::string::npos) << t.screen();
    EXPECT_NE(t.screen().find("n          200 "), std::string::npos) << t.screen();
    EXPECT_NE(t.screen().find("stop       converged"), std::string::npos) << t.screen();
    t.keys("'shear to=0.02 dgamma=1e-3' Enter");
    ASSERT_TRUE(t.wait_for("shear:", 60)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const std::string s = t.screen();
    EXPECT_EQ(s.find("no configuration"), std::string::npos) << s;
    EXPECT_NE(s.find("strain     0.02 "), std::string::npos) << s;  // applied, of the run
    EXPECT_NE(s.find("step       shear 20 "), std::string::npos) << s;
    // A second run: plotted alone (its applied strain from 0), the first one dimmed behind;
    // F3 goes back to the first.
    t.keys("'shear to=0.01 dgamma=1e-3' Enter");
    ASSERT_TRUE(t.wait_for("run 2/2 (dim: run 1)", 60)) << t.screen();
    t.keys("F3");
    ASSERT_TRUE(t.wait_for("run 1/2 F3/F4", 3)) << t.screen();
    t.keys("F4");
    ASSERT_TRUE(t.wait_for("run 2/2 (dim: run 1)", 3)) << t.screen();
    t.keys("'quit' Enter");
}

// At 80 x 24: the empty State panel's hints are whole commands, the State panel keeps its
// last row, and a paused run's status line names the step the State panel shows, with ETA and
// PAUSED in sight.
TEST(Explorer, DashboardAt80x24KeepsTheStatePanelAndTheStatus) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_small", std::string(JAMSCOPE_EXE) + " --dashboard", 80, 24);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    EXPECT_NE(t.screen().find("\n packing random n=256\n"), std::string::npos) << t.screen();
    t.keys("'packing random n=600 phi=0.86 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("600 disks", 5)) << t.screen();
    t.keys("'minimize' Enter");
    ASSERT_TRUE(t.wait_for("stop       converged", 20)) << t.screen();
    t.keys("'shear to=1' Enter");
    ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    t.keys("'pause' Enter");
    ASSERT_TRUE(t.wait_for("PAUSED]", 3)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::string status = t.line_with("PAUSED]");
    const std::string frame = t.line_with("step       shear ");
    ASSERT_FALSE(frame.empty()) << t.screen();
    EXPECT_EQ(number_after(status, "step "), number_after(frame, "step       shear "))
        << status << "\n" << frame;
    EXPECT_NE(status.find("ETA"), std::string::npos) << status;
    EXPECT_NE(t.screen().find("stop       "), std::string::npos) << t.screen();  // the last row
    t.keys("'stop' Enter");
    ASSERT_TRUE(t.wait_for("shear: stopped", 5)) << t.screen();
    t.keys("'quit' Enter");
}

TEST(Explorer, DashboardLogScrollsAndWrapsAt80x24) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_log", std::string(JAMSCOPE_EXE) + " --dashboard", 80, 24);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    // The compact layout: the State panel and one of plots/preview, with the switch shown
    // (short names below 100 columns).
    EXPECT_TRUE(t.wait_for("[sxy] P view F2", 3)) << t.screen();
    t.keys("'help shear' Enter");
    ASSERT_TRUE(t.wait_for("checkpoint", 5)) << t.screen();
    // `help shear` is longer than the log pane: its first line is scrolled off ...
    const std::string head = "athermal quasi-static simple shear";
    EXPECT_EQ(t.screen().find(head), std::string::npos) << t.screen();
    // ... and PgUp brings it back, with a note of what is below.
    for (int i = 0; i < 12 && t.screen().find(head) == std::string::npos; ++i) {
        t.keys("PPage");
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    EXPECT_NE(t.screen().find(head), std::string::npos) << t.screen();
    EXPECT_NE(t.screen().find("more lines below"), std::string::npos) << t.screen();
    t.keys("End");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(t.screen().find("more lines below"), std::string::npos) << t.screen();
    // No line is cut at 80 columns mid-number: a long line wraps at a space.
    t.keys(
        "'echo aaaa bbbb cccc dddd eeee ffff gggg hhhh iiii jjjj kkkk llll mmmm nnnn oooo "
        "pppp 0.0031415926' Enter");
    ASSERT_TRUE(t.wait_for("0.0031415926", 3)) << t.screen();
    // F2 cycles the shared panel: P, then the preview.
    t.keys("'packing random n=100 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("100 disks", 5)) << t.screen();
    t.keys("F2");
    EXPECT_TRUE(t.wait_for("sxy [P] view F2", 3)) << t.screen();
    t.keys("F2");
    EXPECT_TRUE(t.wait_for("sxy P [view] F2", 3)) << t.screen();
    EXPECT_TRUE(t.wait_for("\u2580\u2580\u2580", 3)) << t.screen();
    t.keys("'quit' Enter");
}

// Distinct 24-bit background colours in the screen's escapes (the preview's half blocks).
size_t distinct_colours(const std::string& s) {
    std::set<std::string> c;
    const std::regex re("48;2;[0-9]+;[0-9]+;[0-9]+");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
        c.insert(it->str());
    return c.size();
}

TEST(Explorer, DashboardPreviewIsTheRendererWithZoomAndColourings) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_prev", std::string(JAMSCOPE_EXE) + " --dashboard", 160, 48);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=200 phi=0.86 seed=1' Enter");
    ASSERT_TRUE(t.wait_for("200 disks", 5)) << t.screen();
    t.keys("'minimize' Enter");
    ASSERT_TRUE(t.wait_for("minimize:", 20)) << t.screen();
    ASSERT_TRUE(t.wait_for("\u2580\u2580\u2580", 5)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::string whole = t.screen(true);
    // The renderer's anti-aliased disks give many shades; the old rasteriser gave 4 colours.
    EXPECT_GT(distinct_colours(whole), 20u);
    t.keys("F5");
    ASSERT_TRUE(t.wait_for("zoom 2x", 3)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::string zoomed = t.screen(true);
    EXPECT_NE(zoomed, whole);
    t.keys("F7");  // pressure
    ASSERT_TRUE(t.wait_for("Preview  pressure", 3)) << t.screen();
    // Then the other single-frame colourings of `render`, in its table's order, and force
    // chains; each redraws the preview.
    std::string before = t.screen(true);
    for (const char* mode : {"z", "fixed", "rigid", "forces"}) {
        t.keys("F7");
        ASSERT_TRUE(t.wait_for(std::string("Preview  ") + mode, 3)) << t.screen();
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        const std::string now = t.screen(true);
        EXPECT_NE(now, before) << mode;
        before = now;
    }
    t.keys("F7");  // back to the first
    ASSERT_TRUE(t.wait_for("Preview  species", 3)) << t.screen();
    t.keys("F8");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(t.screen().find("zoom 2x"), std::string::npos);
    t.keys("'quit' Enter");
}

// ---- dashboard text layout ----

TEST(Explorer, LogLinesWrapAtSpacesWithinTheWidth) {
    const std::string l = "shear: 20 steps to gamma = 0.02; sigma_xy = -5.889105782e-05, P = "
                          "0.005400242302, z = 4.462311558, 7 plastic events";
    const auto w = wrap_line(l, 40);
    ASSERT_GT(w.size(), 2u);
    std::string joined;
    for (size_t i = 0; i < w.size(); ++i) {
        EXPECT_LE(display_width(w[i]), 40u) << w[i];
        if (i > 0) {
            EXPECT_EQ(w[i].substr(0, 2), "  ");
        }
        joined += (i ? " " + w[i].substr(2) : w[i]);
    }
    EXPECT_EQ(joined, l);  // nothing lost, every number whole
    // UTF-8 (braille) counts one column per character; a word longer than the width is cut.
    const std::string braille = "\u2800\u2801\u2802\u2803\u2804\u2805\u2806\u2807\u2808\u2809";
    EXPECT_EQ(display_width(braille), 10u);
    EXPECT_EQ(byte_at_column(braille, 3), 9u);
    EXPECT_EQ(wrap_line(std::string(20, 'x'), 8).size(), 3u);  // 8, then 6 + 6
}

TEST(Explorer, HistorySplitsIntoRunsAtEachStartRecord) {
    std::vector<HistoryPoint> h(7);
    const double g[] = {0, 1e-3, 2e-3, 0, 1e-3, 0, 0};  // the last two: a run, then a start
    for (size_t i = 0; i < 7; ++i) h[i].strain = g[i];
    const auto runs = split_runs(h);
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0], std::make_pair(size_t{0}, size_t{3}));
    EXPECT_EQ(runs[1], std::make_pair(size_t{3}, size_t{5}));
    EXPECT_EQ(runs[2], std::make_pair(size_t{5}, size_t{7}));
    EXPECT_TRUE(split_runs({}).empty());
}

// ---- movies with a frame budget ----

long ffprobe_frames(const fs::path& movie) {
    const auto [code, out] =
        sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
           "stream=nb_read_frames -of csv=p=0 '" +
           movie.string() + "'");
    return code == 0 ? std::atol(out.c_str()) : -1;
}

TEST(Explorer, RecordFramesWritesTheBudgetOfEachRun) {
    if (!have("ffprobe")) GTEST_SKIP() << "ffprobe not installed";
    const fs::path d = temp_dir("record");
    // A paper-schedule run to 0.03: 41 log-spaced points and 29 steps of 1e-3 (71 states).
    const std::string script =
        "packing random n=40 phi=0.88 seed=1\nminimize\n"
        "record m.mp4 frames=24 width=160 height=120\nshear to=0.03\nrecord stop\n"
        "record all.mp4 frames=0 width=160 height=120\nshear to=0.005\nrecord stop\n";
    std::ofstream(d / "r.jam") << script;
    const auto [code, out] = sh("cd '" + d.string() + "' && " JAMSCOPE_EXE " r.jam");
    ASSERT_EQ(code, 0) << out;
    EXPECT_NE(out.find("24 frames per shear run"), std::string::npos) << out;
    EXPECT_EQ(ffprobe_frames(d / "m.mp4"), 24);
    // frames=0: every state (41 log points + 4 steps + the start).
    EXPECT_EQ(ffprobe_frames(d / "all.mp4"), 46);
}

// A movie whose writer is killed (SIGKILL: no trailer) still plays up to its last whole
// fragment (one per key frame, every 2 s of movie).
TEST(Explorer, MovieOfAKilledRecordPlays) {
    if (!have("ffprobe")) GTEST_SKIP() << "ffprobe not installed";
    const fs::path d = temp_dir("record_killed");
    std::ofstream(d / "r.jam") << "packing random n=100 phi=0.88 seed=1\nminimize\n"
                                  "record m.mp4 frames=0 width=320 height=180\n"
                                  "shear to=100 dgamma=1e-3\n";
    FILE* p = popen(("sh -c \"cd '" + d.string() + "' && exec " JAMSCOPE_EXE
                     " --no-progress r.jam > out.txt 2>&1\" & echo $!")
                        .c_str(),
                    "r");
    int pid = 0;
    ASSERT_TRUE(p && fscanf(p, "%d", &pid) == 1);
    const fs::path movie = d / "m.mp4";
    std::error_code ec;
    // Three fragments' worth of frames, at most 60 s.
    for (int i = 0; i < 600 && !(fs::exists(movie) && fs::file_size(movie, ec) > 150000); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    kill(pid, SIGKILL);
    for (int i = 0; i < 300 && kill(pid, 0) == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    pclose(p);
    ASSERT_GT(fs::file_size(movie, ec), 150000u) << slurp(d / "out.txt");
    EXPECT_GE(ffprobe_frames(movie), 50);  // at least the first whole fragment
}

TEST(Explorer, RecordRefusesBothABudgetAndEvery) {
    const fs::path d = temp_dir("record_bad");
    const auto [code, out] =
        sh("cd '" + d.string() + "' && " JAMSCOPE_EXE " -c 'record m.mp4 frames=10 every=2'");
    EXPECT_NE(code, 0);
    EXPECT_NE(out.find("not both"), std::string::npos) << out;
}

// A directory where a file is wanted is named as such, with a non-zero exit, instead of a
// run of nothing that succeeds or a hint (--force, format=) that cannot help.
TEST(Explorer, DirectoriesWhereFilesAreWantedAreRefusedByName) {
    const fs::path d = temp_dir("dirs");
    fs::create_directories(d / "scripts");
    fs::create_directories(d / "dir.h5");
    std::ofstream(d / "file.data") << "not a directory\n";
    const std::string j = "cd '" + d.string() + "' && " JAMSCOPE_EXE " ";
    struct Case {
        std::string args, expect;
    };
    for (const Case& k : std::vector<Case>{
             {"scripts", "'scripts' is a directory, not a script"},
             {"--check scripts", "'scripts' is a directory, not a script"},
             {"-c 'include scripts'", "include: 'scripts' is a directory, not a script"},
             {"-c 'load scripts'", "load: 'scripts' is a directory; give a file name"},
             {"-c 'packing random n=10; save dir.h5'", "save: 'dir.h5' is a directory"},
             {"-c 'packing random n=10; render file.data/x.png'",
              "render: 'file.data' is a file, not a directory"}}) {
        const auto [code, out] = sh(j + k.args);
        EXPECT_NE(code, 0) << k.args << "\n" << out;
        EXPECT_NE(out.find(k.expect), std::string::npos) << k.args << "\n" << out;
    }
}

// ---- one frame number; messages that say what is meant ----

// The lines of `text` that contain `key`.
std::vector<std::string> lines_with(const std::string& text, const std::string& key) {
    std::vector<std::string> out;
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);)
        if (l.find(key) != std::string::npos) out.push_back(l);
    return out;
}

#ifdef JAM_TUI_TEST_IO
// A person types a frame number (`frame N`, load frame=N, d2min from=/to=) and sees that
// number in every title and report; the run file's row index (which counts rows without
// particle data too) appears nowhere.
TEST(Explorer, OneFrameNumberEverywhere) {
    const fs::path d = temp_dir("frame_numbers");
    const std::string j = "cd '" + d.string() + "' && " JAMSCOPE_EXE " --no-progress -c ";
    // every=2: particle frames on every other row, so frame numbers and row indices differ.
    auto [code, out] = sh(j + "'packing random n=40 phi=0.88 seed=1; minimize; dump run.h5 "
                              "every=2; shear to=0.01 dgamma=1e-3; dump stop'");
    ASSERT_EQ(code, 0) << out;
    std::tie(code, out) =
        sh(j + "'load run.h5 frame=2; analyze rigidity; analyze forces plot=f.png; frame 3; "
               "analyze d2min --json; frame 3 --json; analyze rigidity --json; minimize; "
               "analyze rigidity; export s.data; load s.data; analyze rigidity'");
    ASSERT_EQ(code, 0) << out;
    for (const std::string& l : lines_with(out, "index"))  // JSON lists particles by index
        EXPECT_EQ(l.find('{'), 0u) << l;
    const auto rigidity = lines_with(out, "rigidity (pebble game");
    ASSERT_EQ(rigidity.size(), 3u) << out;
    EXPECT_NE(rigidity[0].find("frame 2, gamma"), std::string::npos) << rigidity[0];
    // minimize's run in memory is its one frame, which `frame 0` would show.
    EXPECT_NE(rigidity[1].find("frame 0, gamma"), std::string::npos) << rigidity[1];
    // A state read from a data file is no frame of a run.
    EXPECT_NE(rigidity[2].find("the current state, gamma"), std::string::npos) << rigidity[2];
    EXPECT_EQ(lines_with(out, "contact forces, frame 2, gamma").size(), 1u) << out;
    EXPECT_EQ(lines_with(out, "frame 3/").size(), 1u) << out;
    const auto json = lines_with(out, "{");
    ASSERT_EQ(json.size(), 3u) << out;
    const test::Json d2 = test::parse_json(json[0]);
    EXPECT_EQ(d2["from"].number, 2);
    EXPECT_EQ(d2["to"].number, 3);
    EXPECT_EQ(test::parse_json(json[1])["frame"].number, 3);
    EXPECT_FALSE(test::parse_json(json[1]).has("index"));
    EXPECT_EQ(test::parse_json(json[2])["frame"].number, 3);
    // At frame 0, d2min without from= says there is no frame before; it names no from=-1.
    std::tie(code, out) = sh(j + "'load run.h5 frame=0; analyze d2min'");
    EXPECT_NE(code, 0);
    EXPECT_NE(out.find("frame 0 is the first frame of the run"), std::string::npos) << out;
    EXPECT_EQ(out.find("-1"), std::string::npos) << out;
}

// Reports that would alarm or mislead: a load that warns about prepare unasked, a modulus and a
// yield stress of round-off for an unjammed packing, "1 rigid clusters", "load: load:", -0,
// and show's rows out of line.
TEST(Explorer, MessagesSayWhatIsMeant) {
    const fs::path d = temp_dir("messages");
    const std::string j = "cd '" + d.string() + "' && " JAMSCOPE_EXE " --no-progress -c ";
    auto [code, out] = sh(j + "'packing random n=40 seed=1; train phimax=0.9 dphi_up=1e-3 "
                              "dphi_down=1e-3 dphi_fine=1e-5; save j0.h5; prepare dphi=1e-2; "
                              "save above.h5; analyze rigidity'");
    ASSERT_EQ(code, 0) << out;
    EXPECT_NE(out.find("1 rigid cluster of"), std::string::npos) << out;
    // Loading a state above phi_J0 says nothing of prepare; prepare then says why it cannot.
    std::tie(code, out) = sh(j + "'load above.h5'");
    EXPECT_EQ(code, 0) << out;
    EXPECT_EQ(out.find("prepare"), std::string::npos) << out;
    std::tie(code, out) = sh(j + "'load above.h5; prepare dphi=1e-3'");
    EXPECT_NE(code, 0);
    EXPECT_NE(out.find("prepare: the loaded file records phi_J0 = "), std::string::npos) << out;
    std::tie(code, out) = sh(j + "'load j0.h5; prepare dphi=1e-3'");
    EXPECT_EQ(code, 0) << out;
    EXPECT_NE(out.find("this is the phi_J0 state"), std::string::npos) << out;
    // The load prefix once, also when the run-file problem comes through the checkpoint probe.
    std::tie(code, out) = sh(j + "'load j0.h5 frame=99'");
    EXPECT_NE(code, 0);
    EXPECT_NE(out.find("frame=99 does not exist"), std::string::npos) << out;
    EXPECT_EQ(out.find("load: load:"), std::string::npos) << out;
    // An unjammed packing sheared past 0.2 on the paper's schedule: no G, no sigma_Y numbers.
    std::tie(code, out) = sh(j + "'packing random n=40 phi=0.6 seed=2; minimize; shear to=0.25; "
                                 "shear to=0.25 --json; show history; show'");
    ASSERT_EQ(code, 0) << out;
    EXPECT_NE(out.find("G(slope): none, the start is not jammed"), std::string::npos) << out;
    EXPECT_NE(out.find("sigma_Y: none, unjammed in"), std::string::npos) << out;
    const auto json = lines_with(out, "{\"command\"");
    ASSERT_EQ(json.size(), 1u) << out;
    EXPECT_FALSE(test::parse_json(json[0]).has("g_slope")) << json[0];
    EXPECT_FALSE(test::parse_json(json[0]).has("yield_stress")) << json[0];
    EXPECT_FALSE(std::regex_search(out, std::regex("(^|\\s)-0(\\s|$)"))) << out;
    EXPECT_FALSE(std::regex_search(out, std::regex(":-0[,}]"))) << out;  // nor in JSON
    // show: every row's value starts in one column (n_contacts_nr is the longest name).
    std::set<size_t> columns;
    for (const char* name : {"box", "strain", "gamma", "n_contacts_nr", "mean_force", "stress"}) {
        std::vector<std::string> rows;  // the rows that start with the name
        for (const std::string& l : lines_with(out, std::string("  ") + name + " "))
            if (l.rfind(std::string("  ") + name + " ", 0) == 0) rows.push_back(l);
        ASSERT_FALSE(rows.empty()) << name << "\n" << out;
        const std::string& row = rows.back();
        columns.insert(row.find_first_not_of(' ', row.find(name) + std::strlen(name)));
    }
    EXPECT_EQ(columns.size(), 1u) << out;
}

// export format=contacts writes the contact forces alone, at the path given; format=dump the
// disks and the contacts beside them.
TEST(Explorer, ExportContactsWritesTheContactsAlone) {
    const fs::path d = temp_dir("export_contacts");
    const auto [code, out] =
        sh("cd '" + d.string() + "' && " JAMSCOPE_EXE " --no-progress -c 'packing random n=40 "
           "phi=0.88 seed=1; minimize; export c.dump format=contacts; export d.dump'");
    ASSERT_EQ(code, 0) << out;
    const std::string c = slurp(d / "c.dump");
    EXPECT_NE(c.find("ITEM: ENTRIES index i j force overlap"), std::string::npos) << c;
    EXPECT_EQ(c.find("ITEM: ATOMS"), std::string::npos);
    EXPECT_FALSE(fs::exists(d / "c.contacts.dump"));
    EXPECT_NE(slurp(d / "d.dump").find("ITEM: ATOMS"), std::string::npos);
    EXPECT_NE(slurp(d / "d.contacts.dump").find("ITEM: ENTRIES"), std::string::npos);
    EXPECT_EQ(out.find("d.dump (LAMMPS dump of the disks"), out.rfind("d.dump (LAMMPS dump of"))
        << out;
}
#endif

// In the dashboard a line "a; b" runs b when a (a job in the background) has ended, as in the
// REPL; `stop` ends a and drops b.
TEST(Explorer, DashboardRunsTheRestOfALineAfterItsJob) {
    if (!have("tmux")) GTEST_SKIP() << "tmux not installed";
    Tmux t("jx_dash_line", std::string(JAMSCOPE_EXE) + " --dashboard", 120, 40);
    ASSERT_TRUE(t.wait_for("jamscope>", 5)) << t.screen();
    t.keys("'packing random n=400 seed=1; train phimax=0.9; echo said-after-train' Enter");
    ASSERT_TRUE(t.wait_for("train: phi_J0", 120)) << t.screen();
    // The typed line shows the word once; echo's output is the second line with it.
    bool echoed = false;
    for (int k = 0; k < 50 && !echoed; ++k, std::this_thread::sleep_for(std::chrono::milliseconds(100)))
        echoed = lines_with(t.screen(), "said-after-train").size() >= 2;
    EXPECT_TRUE(echoed) << t.screen();
    EXPECT_EQ(t.screen().find("busy"), std::string::npos) << t.screen();
    t.keys("'train phimax=1.2; echo never-said' Enter");
    ASSERT_TRUE(t.wait_for("ETA", 10)) << t.screen();
    t.keys("'stop' Enter");
    ASSERT_TRUE(t.wait_for("dropped the rest of the line: echo never-said", 5)) << t.screen();
    ASSERT_TRUE(t.wait_for("train: stopped", 10)) << t.screen();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_EQ(lines_with(t.screen(), "never-said").size(), 2u) << t.screen();  // typed, dropped
}

// ---- demos: each shows what its name says ----

struct RunRows {
    std::vector<double> strain, pressure;
};

// The observables of a run file, through `load` + `show history --json` (applied strain: the
// row's "strain" where the console gives one, else its "gamma").
RunRows run_rows(const fs::path& run) {
    const auto [code, out] =
        sh(JAMSCOPE_EXE " --no-progress -c 'load " + run.string() + "; show history --json'");
    RunRows r;
    if (code != 0) return r;
    const std::string json =
        out.substr(out.rfind("\n{") == std::string::npos ? out.find('{') : out.rfind("\n{") + 1);
    const test::Json j = test::parse_json(json);
    for (const auto& row : j["history"].array) {
        r.strain.push_back(row.has("strain") ? row["strain"].number : row["gamma"].number);
        r.pressure.push_back(row["pressure"].number);
    }
    return r;
}

constexpr double kJammedP = 1e-10;  // the plots' floor: below it P is minimiser noise

// Runs `jamscope [defines] demo NAME out=DIR` and returns the run file's rows.
RunRows run_demo(const std::string& name, const std::string& defines, const fs::path& d) {
    const auto [code, out] = sh("cd '" + d.string() + "' && " JAMSCOPE_EXE " --no-progress " +
                                defines + " demo " + name + " out=demo");
    EXPECT_EQ(code, 0) << out;
    return run_rows(d / "demo" / (name + ".h5"));
}

void expect_shear_jamming(const RunRows& r) {
    ASSERT_GT(r.strain.size(), 10u);
    EXPECT_LT(r.pressure.front(), kJammedP) << "starts unjammed (P = 0)";
    const double last = r.strain.back();
    for (size_t i = 0; i < r.strain.size(); ++i) {
        if (r.strain[i] < 0.8 * last) continue;
        EXPECT_GT(r.pressure[i], kJammedP)
            << "unjammed at strain " << r.strain[i] << " in the last fifth (to " << last << ")";
    }
    EXPECT_GT(r.pressure.back(), kJammedP) << "ends jammed";
}

// Jammed at the start, unjammed in at least 90% of the last fifth of the strain and at the end.
void expect_shear_melting(const RunRows& r) {
    ASSERT_GT(r.strain.size(), 10u);
    EXPECT_GT(r.pressure.front(), kJammedP) << "starts jammed";
    const double last = r.strain.back();
    int tail = 0, unjammed = 0;
    for (size_t i = 0; i < r.strain.size(); ++i)
        if (r.strain[i] >= 0.8 * last) ++tail, unjammed += r.pressure[i] < kJammedP;
    ASSERT_GT(tail, 0);
    EXPECT_GE(unjammed, 0.9 * tail) << unjammed << " of the last fifth's " << tail
                                    << " states unjammed (to strain " << last << ")";
    EXPECT_LT(r.pressure.back(), kJammedP) << "ends unjammed";
}

// The default demos, shortened: the same packing, training and state, sheared to 0.1 (jamming)
// or 0.05 (melting) with a small movie. The trajectory is the full run's up to there.
TEST(Explorer, DemoShearJammingQuick) {
    const fs::path d = temp_dir("demo_jam_quick");
    expect_shear_jamming(run_demo("shear_jamming", "-D strain=0.1 -D width=320 -D height=180", d));
}

TEST(Explorer, DemoShearMeltingQuick) {
    const fs::path d = temp_dir("demo_melt_quick");
    expect_shear_melting(run_demo("shear_melting", "-D strain=0.05 -D width=320 -D height=180", d));
}

// The teaching demo writes the pictures and plots it says it writes, into out=DIR.
TEST(Explorer, DemoTeachingWritesIntoItsFolder) {
    const fs::path d = temp_dir("demo_teaching");
    const auto [code, out] =
        sh("cd '" + d.string() + "' && " JAMSCOPE_EXE " --no-progress demo teaching out=t");
    ASSERT_EQ(code, 0) << out;
    EXPECT_NE(out.find("demo teaching: writing into t/"), std::string::npos) << out;
    for (const char* f : {"teaching_jammed.png", "teaching_sheared.png", "teaching_sigma_xy.png",
                          "teaching_pressure.png"})
        EXPECT_GT(fs::file_size(d / "t" / f), 1000u) << f;
}

// The full defaults, as tools/demo runs them (one to two minutes each on 2 cores).
TEST(Explorer, SlowDemoShearJammingDefault) {
    const fs::path d = temp_dir("demo_jam_full");
    expect_shear_jamming(run_demo("shear_jamming", "", d));
    EXPECT_TRUE(fs::exists(d / "demo" / "shear_jamming.mp4"));
}

TEST(Explorer, SlowDemoShearMeltingDefault) {
    const fs::path d = temp_dir("demo_melt_full");
    expect_shear_melting(run_demo("shear_melting", "", d));
}

}  // namespace
}  // namespace jam::tui
