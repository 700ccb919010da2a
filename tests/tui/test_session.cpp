// The session and interpreter in-process: commands against the real engine at small N, JSON
// reports parsed, errors with file:line, check mode, job control (pause, stop) on the worker.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <thread>

#include "console_util.hpp"
#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"
#include "engine/fire.hpp"
#include "engine/observables.hpp"
#include "sweep/ensemble.hpp"
#include "json_reader.hpp"
#include "sweep/progress_store.hpp"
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

fs::path temp_dir(const std::string& name) { return test::temp_dir(name, "jamscope_tui_"); }

TEST(Session, ShowJsonHasTheContractKeys) {
    Console c;
    c.run("packing random n=64 phi=0.85 seed=3");
    c.run("minimize");
    const auto j = c.json("show --json");
    for (const char* k : {"n", "phi", "gamma", "energy", "pressure", "sigma_xy", "stress", "z",
                          "n_rattlers", "n_contacts", "mean_force", "iterations", "stop_reason"})
        EXPECT_TRUE(j.has(k)) << k;
    // Every `show` observable of the one table is a JSON field and a row of the text form.
    const std::string text = c.run("show");
    for (const ObservableField& o : observable_fields())
        if (o.views & ObservableField::kShow) {
            EXPECT_TRUE(j.has(o.name)) << o.name;
            EXPECT_NE(text.find("  " + std::string(o.name) + " "), std::string::npos) << o.name;
        }
    EXPECT_EQ(j["n"].number, 64);
    EXPECT_NEAR(j["phi"].number, 0.85, 1e-12);
    EXPECT_EQ(j["stress"].array.size(), 2u);
    EXPECT_EQ(j["stress"][0].array.size(), 2u);
    EXPECT_EQ(j["stop_reason"].string, "converged");
    EXPECT_LT(j["mean_force"].number, 1e-14);
    EXPECT_GT(j["iterations"].number, 0);
    // P = -(sxx + syy)/2 as the engine defines it.
    EXPECT_NEAR(j["pressure"].number, -0.5 * (j["stress"][0][0].number + j["stress"][1][1].number),
                1e-15);
}

TEST(Session, ErrorsNameCommandFileAndLine) {
    Console c;
    try {
        c.interp.run_text("# comment\nset ftol 1e-12\nshow\n", "script.jam");
        FAIL() << "show without a configuration must fail";
    } catch (const ScriptError& e) {
        EXPECT_EQ(e.where().line, 3);
        EXPECT_EQ(std::string(e.what()),
                  "script.jam:3: show: no configuration yet (start with `packing random` or "
                  "`load`)\n    show");
    }
    c.run("packing random n=16 seed=1");
    try {
        c.run("inspect particle 99");
        FAIL();
    } catch (const ScriptError& e) {
        EXPECT_EQ(e.reason(), "inspect particle: particle 99 does not exist (0..15)");
    }
}

TEST(Session, CheckReportsEveryMistakeOnce) {
    Console c;
    const std::string script =
        "packing random n=64\n"
        "shaer to=1\n"             // unknown command
        "shear to=1 dgama=1e-3\n"  // unknown key
        "phimax = 1.2\n"
        "train phimax=${phimax}\n"  // fine
        "train phimax=${phimx}\n"   // undefined variable
        "shear\n"                   // missing to=
        "echo ${phi_j0}\n"          // a result variable: fine
        "inspect particle x\n";     // not an integer
    const auto msgs = c.interp.check_text(script, "bad.jam");
    ASSERT_EQ(msgs.size(), 5u);
    EXPECT_EQ(msgs[0].rfind("bad.jam:2: unknown command 'shaer'", 0), 0u) << msgs[0];
    EXPECT_EQ(msgs[1].rfind("bad.jam:3: shear: unknown key 'dgama'", 0), 0u) << msgs[1];
    EXPECT_EQ(msgs[2].rfind("bad.jam:6: undefined variable 'phimx'", 0), 0u) << msgs[2];
    EXPECT_EQ(msgs[3].rfind("bad.jam:7: shear: needs to=STRAIN", 0), 0u) << msgs[3];
    EXPECT_EQ(msgs[4].rfind("bad.jam:9: inspect particle: argument I expects an integer", 0), 0u)
        << msgs[4];
    EXPECT_TRUE(c.interp.check_text("packing random n=64\nshow --json\n", "ok.jam").empty());
}

TEST(Session, IncludeAndVariables) {
    Console c;
    const fs::path d = temp_dir("include");
    {
        std::ofstream(d / "inner.jam") << "n = 32\n";
        std::ofstream(d / "outer.jam") << "include inner.jam\npacking random n=${n}\n";
        std::ofstream(d / "loop.jam") << "include loop.jam\n";
    }
    c.interp.run_file((d / "outer.jam").string());
    EXPECT_EQ(c.json("show --json")["n"].number, 32);
    EXPECT_THROW(c.interp.run_file((d / "loop.jam").string()), ScriptError);
    EXPECT_NE(c.run("show vars").find("n = 32"), std::string::npos);
}

TEST(Session, TrainPrepareShearAndFrames) {
    Console c;
    c.run("packing random n=64 seed=3");
    c.run("train phimax=0.86");
    const auto vars = c.session.results();
    ASSERT_TRUE(vars.count("phi_j0"));
    const double phi_j0 = std::stod(vars.at("phi_j0"));
    EXPECT_GT(phi_j0, 0.80);
    EXPECT_LT(phi_j0, 0.86);
    c.run("prepare dphi=1e-2");
    EXPECT_NEAR(c.json("show --json")["phi"].number, phi_j0 + 1e-2, 1e-9);
    const auto s = c.json("shear to=0.005 dgamma=1e-3 --json");
    EXPECT_EQ(s["steps"].number, 5);
    EXPECT_GT(s["pressure"].number, 0);
    const auto h = c.session.history();
    ASSERT_EQ(h.size(), 6u);
    // The history (plots, the movie panel) holds the applied strain, not the box strain that
    // the shear-stabilised relaxations left behind.
    const double box_gamma = c.json("show --json")["gamma"].number;
    EXPECT_EQ(h.front().strain, 0.0);
    EXPECT_NEAR(h.back().strain, 0.005, 1e-12);
    EXPECT_GT(std::abs(box_gamma - 0.005), 1e-9);  // the check means something: they differ
    EXPECT_EQ(h.back().gamma, box_gamma);          // and the box strain beside it
    // Frames of the last run: 6 (start + 5 steps).
    EXPECT_EQ(c.json("frame first --json")["frame"].number, 0);
    EXPECT_EQ(c.json("frame next --json")["frame"].number, 1);
    EXPECT_THROW(c.run("frame 99"), ScriptError);
    const auto last = c.json("frame last --json");
    EXPECT_EQ(last["frame"].number, 5);
    EXPECT_NEAR(last["pressure"].number, s["pressure"].number, 1e-15);
    const auto p = c.json("inspect particle 0 --json");
    EXPECT_TRUE(p.has("contacts"));
    if (!p["contacts"].array.empty()) {
        const int j = static_cast<int>(p["contacts"][0]["with"].number);
        const auto k = c.json("inspect contact 0 " + std::to_string(j) + " --json");
        EXPECT_TRUE(k["in_contact"].boolean);
        EXPECT_GT(k["force"].number, 0);
    }
}

TEST(Session, StopAndPauseActWithinASecond) {
    Console c;
    c.run("packing random n=256 seed=5");
    c.session.set_async(true);
    c.run("train phimax=1.2");  // minutes of work
    ASSERT_TRUE(c.session.busy());
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    c.run("pause");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the pause take hold
    const long step = c.session.progress().step;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_TRUE(c.session.progress().paused);
    EXPECT_EQ(c.session.progress().step, step);
    c.run("resume");
    const auto t0 = std::chrono::steady_clock::now();
    c.run("stop");
    c.run("wait");
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(dt, 1.0);
    EXPECT_FALSE(c.session.busy());
    EXPECT_TRUE(c.session.last_job_stopped());
    EXPECT_NE(c.out.str().find("train: stopped"), std::string::npos);
    c.session.set_async(false);
    EXPECT_EQ(c.json("show --json")["n"].number, 256);  // the state is usable after a stop
}

#if JAM_TUI_TEST_IO
TEST(Session, SavedPhiJ0StateIsReusedByPrepareInANewSession) {
    const fs::path d = temp_dir("phi_j0_reuse");
    const std::string ck = (d / "pj.ckpt").string(), h5 = (d / "pj.h5").string(),
                      other = (d / "prep.h5").string();
    test::Json direct;
    {
        Console c;
        c.run("packing random n=64 seed=3");
        c.run("train phimax=0.86");
        c.run("save " + ck);
        c.run("save " + h5);
        c.run("prepare dphi=1e-3");
        direct = c.json("show --json");
        c.run("save " + other);
    }
    for (const std::string& file : {ck, h5}) {
        Console c;
        EXPECT_NE(c.run("load " + file).find("this is the phi_J0 state"), std::string::npos);
        c.run("prepare dphi=1e-3");
        const auto j = c.json("show --json");
        for (const char* k : {"phi", "energy", "pressure", "sigma_xy", "n_contacts"})
            EXPECT_EQ(j[k].number, direct[k].number) << k << " after loading " << file;
    }
    Console c;  // a state away from phi_J0: load is silent about it, prepare says why not
    EXPECT_EQ(c.run("load " + other).find("prepare"), std::string::npos);
    EXPECT_NE(c.error("prepare dphi=1e-3").find("records phi_J0"), std::string::npos);
    EXPECT_TRUE(c.json("show --json").has("phi_j0"));  // show still tells the recorded value
}

// A sweep deals its cores to replicas first, and the cores beyond the replica count to each
// replica's force pass, and says how.
TEST(Session, SweepDividesItsCoresBetweenReplicasAndThreads) {
    Console c;
    struct Case {
        int seeds, threads, workers, per_replica;
    };
    for (const Case& k : std::vector<Case>{{1, 3, 1, 3}, {2, 3, 2, 1}, {2, 5, 2, 2}}) {
        const std::string cmd = "sweep seeds=" + std::to_string(k.seeds) +
                                " n=32 phimax=0.86 dphi=1e-3 to=0 threads=" +
                                std::to_string(k.threads);
        const auto j = c.json(cmd + " --json");
        EXPECT_EQ(j["workers"].number, k.workers) << cmd;
        EXPECT_EQ(j["threads_per_replica"].number, k.per_replica) << cmd;
        const std::string text = c.run(cmd);
        EXPECT_NE(text.find(std::to_string(k.workers) + (k.workers == 1 ? " worker x " : " workers x ") +
                            std::to_string(k.per_replica)),
                  std::string::npos)
            << text;
    }
}

// A replica that fails is reported before the table (whose counts leave it out), and a point
// of one replica prints its value without an error it cannot have.
TEST(Session, SweepReportsAFailedReplicaBeforeTheTable) {
    Console c;
    // At N = 256 seed index 0 does not jam by phi_MAX = 0.8396; seed index 1 does.
    const std::string text = c.run("sweep seeds=2 n=256 phimax=0.8396 threads=1");
    const auto failed = text.find("sweep: replica 0: training: not jammed at phi_max");
    ASSERT_NE(failed, std::string::npos) << text;
    EXPECT_LT(failed, text.find("phimax     dphi")) << text;
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
    EXPECT_NE(text.find(" 1      0.83"), std::string::npos) << text;  // count 1, phi_J0 alone
}

// Replicas that do not jam at phi_MAX = 0.8397 (N = 256 mostly jams higher) fail: the console
// says so before its table, replicas.csv keeps a row with each failure, and the one replica
// that jammed is reported without an error estimate instead of "+-nan".
TEST(Session, SweepReportsFailedReplicasBeforeItsTableAndKeepsTheirRows) {
    const fs::path d = temp_dir("sweep_failures");
    Console c;
    const std::string out =
        c.run("sweep seeds=3 n=256 phimax=0.8397 dphi=1e-3 threads=2 out=" + d.string());
    const std::size_t failure = out.find("sweep: replica 0: training: not jammed at phi_max");
    const std::size_t table = out.find("  phimax     dphi");
    ASSERT_NE(failure, std::string::npos) << out;
    ASSERT_NE(table, std::string::npos) << out;
    EXPECT_LT(failure, table) << out;
    EXPECT_EQ(out.find("nan"), std::string::npos) << out;
    EXPECT_NE(out.find("(n=1)"), std::string::npos) << out;
    std::ifstream f(d / "replicas.csv");
    std::vector<std::string> rows;
    for (std::string line; std::getline(f, line);) rows.push_back(line);
    ASSERT_EQ(rows.size(), 4u);  // the header and one row per replica, in replica order
    EXPECT_EQ(rows[1].rfind("0,0,", 0), 0u) << rows[1];
    EXPECT_NE(rows[1].find(",\"training: not jammed at phi_max"), std::string::npos) << rows[1];
    EXPECT_NE(rows[3].find(",\"training: not jammed at phi_max"), std::string::npos) << rows[3];
    EXPECT_NE(rows[2].find(",\"\""), std::string::npos) << rows[2];  // the one that jammed
}

TEST(Session, SweepSavesTrainedStatesThatPrepareReproduces) {
    const fs::path d = temp_dir("sweep_states");
    Console c;
    c.run("sweep seeds=1 n=64 phimax=0.86 dphi=1e-3 threads=1 states=on out=" + d.string());
    const fs::path state = d / "states" / "phimax-0.86_seed-0.ckpt";
    ASSERT_TRUE(fs::exists(state));
    // replicas.csv: the state at phi_J0 + 1e-3 that the sweep measured.
    std::ifstream f(d / "replicas.csv");
    std::string header, row;
    ASSERT_TRUE(std::getline(f, header) && std::getline(f, row));
    auto column = [&](const std::string& name) {
        std::stringstream hs(header), rs(row);
        std::string h, v;
        while (std::getline(hs, h, ',') && std::getline(rs, v, ','))
            if (h == name) return std::stod(v);
        ADD_FAILURE() << "no column " << name;
        return 0.0;
    };
    Console fresh;
    EXPECT_NE(fresh.run("load " + state.string()).find("this is the phi_J0 state"),
              std::string::npos);
    fresh.run("prepare dphi=1e-3");
    const auto j = fresh.json("show --json");
    EXPECT_EQ(j["phi"].number, column("phi"));
    EXPECT_EQ(j["energy"].number, column("energy"));
    EXPECT_EQ(j["pressure"].number, column("pressure"));
    EXPECT_THROW(c.run("sweep seeds=1 n=64 states=on"), ScriptError);  // needs out=
}

// A sweep keeps each replica's progress in OUT/progress; `resume=on` with the same parameters
// reads finished replicas back (the same tables, byte for byte) and goes on after the last
// finished stage of an unfinished one; other parameters, or no out=, are refused before
// anything is written.
TEST(Session, SweepResumesFromItsProgressAndRefusesOtherParameters) {
    const fs::path d = temp_dir("sweep_resume");
    const std::string command = "sweep seeds=2 n=64 phimax=0.86 dphi=1e-3,1e-2 to=0.01 threads=1 out=";
    auto text = [](const fs::path& p) {
        std::ifstream f(p);
        return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    };
    Console c;
    c.run(command + d.string());
    const std::string replicas = text(d / "replicas.csv"), shear = text(d / "shear.csv");
    ASSERT_FALSE(replicas.empty());
    ASSERT_TRUE(fs::exists(d / "progress" / "phimax-0.86_seed-1.result"));
    // Seed 1 as if cut short after its first state point: its progress rewound to stage 1.
    {
        sweep::SweepParams p;
        p.packing.n = 64;
        p.seeds = 2;
        p.phi_maxes = {0.86};
        p.dphis = {1e-3, 1e-2};
        p.do_shear = true;
        p.shear.schedule.gamma_max = 0.01;
        std::optional<sweep::ReplicaProgress> at1;
        p.save_progress = [&](const sweep::ReplicaSpec&, const sweep::ReplicaProgress& g) {
            if (g.stage == 1) at1 = g;
        };
        run_replica(p, sweep::sweep_replicas(p)[1], nullptr);
        ASSERT_TRUE(at1);
        sweep::SweepParams q = p;
        q.save_progress = {};
        sweep::attach_sweep_progress(q, d / "progress", false, sweep::sweep_replicas(q));
        q.save_progress(sweep::sweep_replicas(q)[1], *at1);
    }
    fs::remove(d / "replicas.csv");
    const auto seed0 = d / "progress" / "phimax-0.86_seed-0.result";
    const auto seed1 = d / "progress" / "phimax-0.86_seed-1.result";
    auto stage_of = [&](const fs::path& f) {
        std::istringstream in(text(f));
        std::string line;
        for (int k = 0; k < 3; ++k) std::getline(in, line);
        return line;
    };
    ASSERT_EQ(stage_of(seed1), "1");
    const auto seed0_written = fs::last_write_time(seed0);
    c.run(command + d.string() + " resume=on");
    EXPECT_EQ(text(d / "replicas.csv"), replicas);
    EXPECT_EQ(text(d / "shear.csv"), shear);
    EXPECT_EQ(fs::last_write_time(seed0), seed0_written);  // finished: read back, not rerun
    EXPECT_EQ(stage_of(seed1), "4");                        // went on to its last stage
    // Other parameters: refused, naming what differs, and the tables stay as they are.
    try {
        c.run("sweep seeds=2 n=64 phimax=0.86 dphi=1e-3 to=0.01 threads=1 resume=on out=" +
              d.string());
        ADD_FAILURE() << "a sweep with other parameters resumed";
    } catch (const ScriptError& e) {
        EXPECT_NE(std::string(e.what()).find("they differ in dphi ("), std::string::npos)
            << e.what();
    }
    c.run("set minimizer fire");
    try {
        c.run(command + d.string() + " resume=on");
        ADD_FAILURE() << "a sweep with another minimiser resumed";
    } catch (const ScriptError& e) {
        EXPECT_NE(std::string(e.what()).find("they differ in minimizer (fire+newton there, fire "
                                             "here)"),
                  std::string::npos)
            << e.what();
    }
    c.run("set minimizer fire+newton");
    EXPECT_EQ(text(d / "replicas.csv"), replicas);
    EXPECT_THROW(c.run("sweep seeds=2 n=64 resume=on"), ScriptError);  // needs out=
}

TEST(Session, SweepStartsFromAnotherSweepsTrainedStates) {
    const fs::path a = temp_dir("sweep_trained_a"), b = temp_dir("sweep_trained_b"),
                   bad = temp_dir("sweep_trained_bad");
    fs::remove_all(bad);
    auto rows = [](const fs::path& p) {
        std::ifstream f(p);
        std::vector<std::string> out;
        for (std::string line; std::getline(f, line);) out.push_back(line);
        return out;
    };
    Console c;
    c.run("sweep seeds=2 n=64 phimax=0.86 dphi=1e-3 threads=1 states=on out=" + a.string());
    // Another sweep from those states: the shared state point has the same bits, the new one is
    // prepared from the same phi_J0 state, and nothing is trained.
    c.run("sweep seeds=2 n=64 phimax=0.86 dphi=1e-3,1e-2 threads=1 trained=" +
          (a / "states").string() + " out=" + b.string());
    const auto ra = rows(a / "replicas.csv"), rb = rows(b / "replicas.csv");
    ASSERT_EQ(ra.size(), 3u);  // header and one row per seed
    ASSERT_EQ(rb.size(), 5u);  // two rows per seed
    EXPECT_EQ(rb[0], ra[0]);
    EXPECT_EQ(rb[1], ra[1]);                         // seed 0, dphi = 1e-3
    EXPECT_EQ(rb[3], ra[2]);                         // seed 1, dphi = 1e-3
    EXPECT_LE(rows(b / "training.csv").size(), 1u);  // no training curves: at most a header
    EXPECT_GT(rows(a / "training.csv").size(), 10u);
    // Its progress records the source: resuming without trained= is refused.
    try {
        c.run("sweep seeds=2 n=64 phimax=0.86 dphi=1e-3,1e-2 threads=1 resume=on out=" +
              b.string());
        ADD_FAILURE() << "resumed without the trained states it was started from";
    } catch (const ScriptError& e) {
        EXPECT_NE(std::string(e.what()).find("trained"), std::string::npos) << e.what();
    }
    // A replica without a state (seed 2), a state of another N, or of another phi_MAX: refused
    // before anything is written, naming the file.
    auto refused = [&](const std::string& cmd, const std::string& says) {
        try {
            c.run(cmd + " out=" + bad.string());
            ADD_FAILURE() << cmd << ": ran";
        } catch (const ScriptError& e) {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
        EXPECT_FALSE(fs::exists(bad)) << cmd;
    };
    const std::string from = " dphi=1e-3 threads=1 trained=" + (a / "states").string();
    refused("sweep seeds=3 n=64 phimax=0.86" + from, "phimax-0.86_seed-2.ckpt");
    refused("sweep seeds=2 n=128 phimax=0.86" + from, "has 64 particles, the sweep 128");
    refused("sweep seeds=2 n=64 phimax=1.2" + from, "phimax-1.2_seed-0.ckpt");
    refused("sweep seeds=2 n=64 phimax=0.86 seed=7" + from, "another base seed");
    // A sweep's progress holds the same states, and says which seed each is.
    refused("sweep seeds=2 n=64 phimax=0.86 seed=7 dphi=1e-3 trained=" + (a / "progress").string(),
            "another base seed");
    refused("sweep seeds=2 n=64 phimax=0.86 dphi=1e-3 trained=" + (a / "nowhere").string(),
            "is not a directory");
}

TEST(Session, StopDuringShearLeavesAValidRunFile) {
    const fs::path d = temp_dir("stop_shear");
    const std::string run = (d / "run.h5").string();
    {
        Console c;
        c.run("packing random n=128 seed=2");
        c.run("set phi 0.86");
        c.run("dump " + run);
        c.session.set_async(true);
        c.run("shear to=5 dgamma=1e-3");  // far more than a second of work
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        c.run("stop");
        c.run("wait");
        c.session.set_async(false);
        c.run("dump stop");
    }
    io::RunReader r(run);
    EXPECT_GT(r.frame_count(), 2);
    EXPECT_EQ(r.particle_count(), 128);
    EXPECT_NO_THROW(r.last_configuration());
}

TEST(Session, SaveLoadRoundTrips) {
    const fs::path d = temp_dir("roundtrip");
    Console c;
    c.run("packing random n=40 seed=9");
    c.run("minimize");
    const auto before = c.json("show --json");
    for (const char* ext : {"xyz", "data", "h5"}) {
        const std::string f = (d / (std::string("s.") + ext)).string();
        c.run("save " + f);
        EXPECT_THROW(c.run("save " + f), ScriptError) << "must refuse to overwrite " << f;
        c.run("save " + f + " --force");
        c.run("load " + f);
        const auto after = c.json("show --json");
        EXPECT_EQ(after["n"].number, 40) << ext;
        EXPECT_NEAR(after["phi"].number, before["phi"].number, 1e-12) << ext;
        EXPECT_NEAR(after["energy"].number, before["energy"].number, 1e-12) << ext;
    }
    try {
        c.run("load " + (d / "missing.xyz").string());
        FAIL();
    } catch (const ScriptError& e) {
        EXPECT_NE(e.reason().find("no such file"), std::string::npos) << e.what();
    }
}
#endif

// `set algorithm lammps` runs FIRE 2.0 with LAMMPS' step (FireParams::lammps()), the console's
// `minimize algorithm=` picks one for a single relaxation, and each lands where the engine's
// own run of that algorithm lands (FIRE alone: `set minimizer fire`).
TEST(Session, AlgorithmChoosesTheFireStep) {
    RandomPackingParams rp;
    rp.n = 128;
    rp.phi = 0.90;
    rp.seed = 2;
    long engine_its[2];
    double engine_u[2];
    for (int k = 0; k < 2; ++k) {
        Configuration c = random_packing(rp);
        EnergyModel m;
        const MinimizeResult r =
            minimize_fire(c, m, {.fire = k ? FireParams::lammps() : FireParams{}});
        engine_its[k] = r.iterations;
        engine_u[k] = r.energy / c.size();
    }
    ASSERT_NE(engine_its[0], engine_its[1]);  // the two steps take different paths here
    Console con;
    const std::string start = "set minimizer fire; packing random n=128 phi=0.9 seed=2; ";
    const test::Json a = con.json(start + "set algorithm lammps; minimize --json");
    EXPECT_EQ(static_cast<long>(a["iterations"].number), engine_its[1]);
    EXPECT_DOUBLE_EQ(a["energy"].number, engine_u[1]);
    const test::Json b = con.json(start + "minimize algorithm=fire2 --json");
    EXPECT_EQ(static_cast<long>(b["iterations"].number), engine_its[0]);
    EXPECT_DOUBLE_EQ(b["energy"].number, engine_u[0]);
    EXPECT_NE(con.run("show params").find("algorithm = lammps"), std::string::npos);
}

}  // namespace
}  // namespace jam::tui
