// Commands as units: the executors of the table (shear, train, load, render, analyze, ...)
// called directly against a context of the test's own, with no session, interpreter or
// worker thread in between. A failure here points at one command, not at a script.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "batch_util.hpp"
#include "engine/analysis/rigidity.hpp"
#include "engine/energy_model.hpp"
#include "engine/measure.hpp"
#include "engine/observables.hpp"
#include "json_reader.hpp"
#include "tui/commands/context.hpp"
#include "tui/language/command_table.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {
namespace {

namespace fs = std::filesystem;

// Frames of a run, in memory.
class VectorFrames : public FrameSource {
public:
    std::vector<FramePtr> frames;
    long count() const override { return static_cast<long>(frames.size()); }
    FramePtr get(long i) const override {
        if (i < 0 || i >= count()) throw InputError("frame " + std::to_string(i) + " out of range");
        return frames[static_cast<size_t>(i)];
    }
    std::string describe() const override { return std::to_string(count()) + " test frames"; }
};

class CollectSink : public FrameSink {
public:
    std::vector<FramePtr> frames;
    void consume(const FramePtr& f) override { frames.push_back(f); }
};

// A context that keeps its state in plain members and runs a job's body at once, on the
// calling thread; what a command did is read back from the members.
class TestContext : public CommandContext {
public:
    SessionParams settings;
    std::set<std::string> explicit_names;
    std::optional<Configuration> config;
    FramePtr frame;  // the measured state (null: measure on demand)
    std::optional<PhiJ0> j0;
    std::vector<HistoryPoint> hist;
    std::unique_ptr<VectorFrames> run;
    long position = -1;
    bool at_position = false;  // as the session: the state is frame `position` of the run
    long counter = 0;
    std::string printed;
    std::map<std::string, double> results;
    std::string last_protocol;
    Outputs outs;
    std::shared_ptr<Renderer> drawer;
    RunControl run_control;

    Command parse(const std::string& line) { return parse_statement(line).command; }
    // Runs `line` through its table entry's check and executor: the unit under test.
    std::string exec(const std::string& line) {
        const Command c = parse(line);
        std::vector<std::string> problems;
        if (c.spec->check) c.spec->check(c, problems);
        throw_if_problems(problems, c.name);
        printed.clear();
        c.spec->executor(c)(*this, c);
        return printed;
    }
    test::Json json(const std::string& line) { return test::last_json(exec(line)); }

    void print(const std::string& text) override {
        printed += text;
        if (!text.empty() && text.back() != '\n') printed += '\n';
    }
    const SessionParams& params() const override { return settings; }
    void set_param(const ParameterSpec& p, const Value& v) override {
        p.assign(settings, v);
        explicit_names.insert(p.name);
    }
    bool set_explicitly(const std::string& name) const override {
        return explicit_names.count(name) != 0;
    }
    void adopt_params(const SessionParams& p) override { settings = p; }
    FramePtr current_frame() override {
        if (!config) return nullptr;
        if (!frame) {
            EnergyModel model = make_energy_model(settings.model);
            frame = make_frame(*config, model, "state", counter, 0);
        }
        return frame;
    }
    FramePtr job_frame() override { return nullptr; }
    const Configuration& require_config(const std::string& what) override {
        if (!config) throw InputError(what + ": no configuration");
        return *config;
    }
    std::optional<PhiJ0> phi_j0() const override { return j0; }
    void replace_state(NewState s) override {
        config = s.config;
        frame = s.frame;
        at_position = s.frames != nullptr;
        hist = std::move(s.history);
        j0 = s.phi_j0;
    }
    void continue_from(const Configuration& c, std::optional<long> fc) override {
        config = c;
        frame.reset();
        at_position = false;
        if (fc) counter = *fc;
    }
    long take_frame_index() override { return counter++; }
    RunInfo run_info() const override {
        RunInfo r;
        if (run) {
            r.source = run->describe();
            r.frames = run->count();
        }
        r.position = position;
        r.at_position = at_position && run && position >= 0;
        return r;
    }
    const FrameSource* run_frames() const override { return run.get(); }
    FramePtr run_frame(long i) const override {
        if (!run) throw InputError("no run");
        return run->get(i);
    }
    FramePtr go_to_frame(long i) override {
        position = i;
        at_position = true;
        frame = run->get(i);
        config = frame->config;
        return frame;
    }
    std::vector<HistoryPoint> history() const override { return hist; }
    void launch(const Command& c, std::function<void(Job&)> body, bool needs_config) override {
        if (needs_config) require_config(c.name);
        Job job;
        if (config) job.config = *config;
        job.start_gamma = job.config.box.strain();
        job.ctx.model = make_energy_model(settings.model);
        job.ctx.fire = settings.fire;
        job.ctx.newton = settings.newton;
        job.ctx.control = &run_control;
        job.ctx.frame_counter = counter;
        CollectSink sink;
        job.ctx.sinks.push_back(&sink);
        body(job);
        config = job.config;
        frame.reset();
        at_position = false;
        counter = job.ctx.frame_counter;
        last_protocol = job.protocol;
        if (job.phi_j0) j0 = PhiJ0{*job.phi_j0, job.at_phi_j0};
        for (const auto& [k, v] : job.results) results[k] = v;
        if (!sink.frames.empty()) {
            run = std::make_unique<VectorFrames>();
            run->frames = sink.frames;
            position = run->count() - 1;
            at_position = !job.stopped;
        }
        print(job.report.str());
    }
    bool busy() const override { return false; }
    RunControl& control() override { return run_control; }
    ProgressInfo progress() const override { return {}; }
    void wait() override {}
    Outputs& outputs() override { return outs; }
    Renderer& renderer() override {
        if (!drawer) drawer = make_renderer();
        return *drawer;
    }
    std::string script() const override { return "(test)"; }
};

// A small jammed state: 40 disks at phi = 0.88, relaxed.
void jammed(TestContext& t) {
    t.exec("packing random n=40 phi=0.88 seed=5");
    t.exec("minimize");
}

TEST(Commands, PackingMakesANewStoryAndMinimizeRelaxesIt) {
    TestContext t;
    EXPECT_NE(t.exec("packing random n=40 phi=0.86 seed=5").find("packing: 40 disks"),
              std::string::npos);
    ASSERT_TRUE(t.config);
    EXPECT_EQ(t.config->size(), 40);
    EXPECT_EQ(t.last_protocol, "random");
    const auto j = t.json("minimize --json");
    EXPECT_EQ(j["stop_reason"].string, "converged");
    EXPECT_LT(j["mean_force"].number, 1e-14);
    ASSERT_TRUE(t.run);  // the relaxed state went to the sinks as one frame
    EXPECT_EQ(t.run->count(), 1);
}

TEST(Commands, ShearRunsItsScheduleAndDefinesItsResults) {
    TestContext t;
    jammed(t);
    // The entry's check refuses what the executor could not run.
    EXPECT_THROW(t.exec("shear"), InputError);
    EXPECT_THROW(t.exec("shear cyclic"), InputError);
    const double gamma0 = t.config->box.strain();
    const auto j = t.json("shear to=0.003 dgamma=1e-3 --json");
    EXPECT_EQ(j["command"].string, "shear");
    EXPECT_EQ(j["mode"].string, "shear");
    EXPECT_EQ(j["steps"].number, 3);
    EXPECT_NEAR(j["strain"].number, 0.003, 1e-15);
    EXPECT_FALSE(j["stopped"].boolean);
    // The committed state is the sheared one, and the frames are the start and every step.
    EXPECT_NEAR(t.config->box.strain(), j["gamma"].number, 1e-15);
    EXPECT_GT(std::abs(t.config->box.strain() - gamma0), 1e-3);
    ASSERT_TRUE(t.run);
    EXPECT_EQ(t.run->count(), 4);
    EXPECT_EQ(t.results.at("strain"), j["strain"].number);
    EXPECT_EQ(t.results.at("sigma_xy"), j["sigma_xy"].number);
    EXPECT_EQ(t.results.count("g_slope"), 0u);  // a constant step has no G(slope)
    // Every result it defines is declared in its entry (`check` and ${var} know them).
    const auto& declared = find_command("shear")->results;
    for (const auto& [k, v] : t.results) {
        EXPECT_NE(std::find(declared.begin(), declared.end(), k), declared.end()) << k;
    }
}

TEST(Commands, TrainFindsPhiJ0AndPrepareStartsThere) {
    TestContext t;
    t.exec("packing random n=40 phi=0.86 seed=5");
    EXPECT_THROW(t.exec("prepare dphi=1e-2"), InputError);  // no phi_J0 yet
    EXPECT_THROW(t.exec("train phimax=0.8"), InputError);   // below the current phi
    const auto j = t.json("train phimax=0.9 dphi_up=1e-3 dphi_down=1e-3 dphi_fine=1e-5 --json");
    ASSERT_TRUE(t.j0);
    ASSERT_TRUE(t.j0->state);
    EXPECT_EQ(j["phi_j0"].number, t.j0->phi_j0);
    EXPECT_EQ(t.results.at("phi_j0"), t.j0->phi_j0);
    EXPECT_GT(t.j0->phi_j0, 0.8);
    EXPECT_LT(t.j0->phi_j0, 0.9);
    EXPECT_NEAR(t.config->packing_fraction(), t.j0->phi_j0, 1e-12);
    t.exec("prepare dphi=1e-2");
    EXPECT_NEAR(t.config->packing_fraction(), t.j0->phi_j0 + 1e-2, 1e-12);
}

TEST(Commands, AnalyzeReportsWhatTheEngineComputes) {
    TestContext t;
    EXPECT_THROW(t.exec("analyze rigidity"), InputError);  // nothing to analyse
    jammed(t);
    const auto j = t.json("analyze rigidity --json");
    const RigidityResult r = rigid_clusters(*t.current_frame(), RigidityParams{});
    EXPECT_EQ(j["n"].number, 40);
    EXPECT_EQ(j["n_clusters"].number, r.n_clusters);
    EXPECT_EQ(j["floppy_modes"].number, r.floppy_modes);
    EXPECT_EQ(j["percolates"].boolean, r.percolates);
    EXPECT_EQ(j["frame"].number, 0);  // the one frame of minimize's run
    EXPECT_NE(t.exec("analyze rigidity").find("frame 0, gamma"), std::string::npos);
    const auto f = t.json("analyze forces bins=5 --json");
    EXPECT_EQ(f["count"].array.size(), 5u);
    EXPECT_EQ(f["n_contacts"].number, t.current_frame()->obs.n_contacts);
    // d2min compares two frames of the run: the context's, picked by from= and to=.
    t.run = std::make_unique<VectorFrames>();
    t.position = -1;
    EXPECT_THROW(t.exec("analyze d2min"), InputError);  // no frames
    t.exec("shear to=0.002 dgamma=1e-3");
    ASSERT_EQ(t.run->count(), 3);
    const auto d = t.json("analyze d2min from=0 to=2 --json");
    EXPECT_EQ(d["from"].number, 0);
    EXPECT_EQ(d["to"].number, 2);
    EXPECT_EQ(d["gamma_from"].number, t.run->get(0)->obs.gamma);
    EXPECT_EQ(d["gamma_to"].number, t.run->get(2)->obs.gamma);
    EXPECT_GT(d["d2min_max"].number, 0);
    const auto dflt = t.json("analyze d2min --json");  // to: the position, from: the one before
    EXPECT_EQ(dflt["to"].number, 2);
    EXPECT_EQ(dflt["from"].number, 1);
    EXPECT_EQ(t.json("analyze rigidity --json")["frame"].number, 2);  // the run's last frame
    t.exec("frame 1");
    EXPECT_EQ(t.json("analyze forces --json")["frame"].number, 1);
    EXPECT_NE(t.exec("analyze forces").find("contact forces, frame 1, gamma"), std::string::npos);
}

TEST(Commands, FrameMovesTheStateAndFollowRunsTheAnalysis) {
    TestContext t;
    jammed(t);
    t.exec("shear to=0.002 dgamma=1e-3");
    const auto j = t.json("frame first --json");
    EXPECT_EQ(j["frame"].number, 0);
    EXPECT_EQ(t.position, 0);
    EXPECT_EQ(t.frame, t.run->get(0));
    t.exec("set follow rigidity");
    EXPECT_TRUE(t.set_explicitly("follow"));
    const std::string text = t.exec("frame next");
    EXPECT_NE(text.find("frame 1/2"), std::string::npos) << text;
    EXPECT_NE(text.find("rigidity (pebble game"), std::string::npos) << text;
    EXPECT_THROW(t.exec("frame 7"), InputError);
}

TEST(Commands, ShowFormsEachHaveTheirOwnExecutor) {
    TestContext t;
    jammed(t);
    EXPECT_EQ(t.json("show --json")["n"].number, 40);
    EXPECT_EQ(t.json("show params --json")["ftol"].string, "1e-14");
    EXPECT_EQ(t.json("show run --json")["frames"].number, 1);
    EXPECT_TRUE(t.json("show history --json")["history"].array.empty());
    const Command vars = t.parse("show vars");
    EXPECT_EQ(vars.spec->executor(vars), nullptr);  // the interpreter's
    EXPECT_NE(vars.spec->builtin_executor(vars), nullptr);
}

TEST(Commands, InspectRattlersListsTheShowCount) {
    TestContext t;
    EXPECT_THROW(t.exec("inspect rattlers"), InputError);  // no state
    t.exec("packing random n=40 phi=0.86 seed=5");  // a random packing: some disks rattle
    const auto j = t.json("inspect rattlers --json");
    const Frame& f = *t.current_frame();
    EXPECT_EQ(j["n"].number, 40);
    EXPECT_EQ(j["n_rattlers"].number, f.obs.n_rattlers);
    EXPECT_GT(f.obs.n_rattlers, 0);
    ASSERT_EQ(j["rattlers"].array.size(), static_cast<size_t>(f.obs.n_rattlers));
    const std::vector<bool> mask = find_rattlers(40, f.contacts);
    for (const test::Json& i : j["rattlers"].array) EXPECT_TRUE(mask[static_cast<int>(i.number)]);
    const std::string text = t.exec("inspect rattlers");
    EXPECT_EQ(text.rfind("rattlers: " + std::to_string(f.obs.n_rattlers) + " of 40 disks", 0), 0u)
        << text;
}

#if JAM_TUI_TEST_IO
TEST(Commands, LoadReplacesTheStateWithTheFilesAndSaveWritesIt) {
    const fs::path d = test::temp_dir("load", "jamscope_commands_");
    TestContext a;
    jammed(a);
    const std::string xyz = (d / "state.xyz").string();
    EXPECT_NE(a.exec("save " + xyz).find("save: wrote"), std::string::npos);
    EXPECT_THROW(a.exec("save " + xyz), InputError);  // exists, no --force
    TestContext b;
    b.hist.resize(3);  // a history of an earlier run: load replaces it
    const std::string text = b.exec("load " + xyz);
    EXPECT_NE(text.find("load: "), std::string::npos) << text;
    ASSERT_TRUE(b.config);
    EXPECT_EQ(b.config->size(), 40);
    EXPECT_TRUE(b.hist.empty());
    for (int i = 0; i < 40; ++i) {  // the same disks (a text file may wrap them into the box)
        const Vec2 dr = a.config->box.minimum_image(
            Vec2(b.config->positions.col(i) - a.config->positions.col(i)));
        EXPECT_LT(dr.norm(), 1e-9) << i;
    }
    EXPECT_NEAR(b.config->box.lx(), a.config->box.lx(), 1e-9);
    // A phi_J0 state saved as a checkpoint comes back as the state `prepare` starts from.
    TestContext c;
    c.exec("packing random n=40 phi=0.86 seed=5");
    c.exec("train phimax=0.9 dphi_up=1e-3 dphi_down=1e-3 dphi_fine=1e-5");
    const std::string ck = (d / "j0.ckpt").string();
    c.exec("save " + ck);
    TestContext e;
    e.exec("load " + ck);
    ASSERT_TRUE(e.j0);
    EXPECT_EQ(e.j0->phi_j0, c.j0->phi_j0);
    ASSERT_TRUE(e.j0->state);
}
#endif

#if JAM_TUI_TEST_VIZ
TEST(Commands, RenderWritesAPictureOfTheCurrentFrame) {
    const fs::path d = test::temp_dir("render", "jamscope_commands_");
    TestContext t;
    EXPECT_THROW(t.exec("render " + (d / "none.png").string()), InputError);  // no state
    jammed(t);
    EXPECT_THROW(t.exec("render " + (d / "x.txt").string()), InputError);  // the entry's check
    const std::string png = (d / "state.png").string();
    EXPECT_EQ(t.exec("render " + png + " width=64 height=64"), "render: wrote " + png + "\n");
    EXPECT_GT(fs::file_size(png), 100u);
    EXPECT_THROW(t.exec("render " + png), InputError);  // exists
    // A colouring against the previous frame needs a run with one.
    t.run.reset();
    EXPECT_THROW(t.exec("render " + (d / "d.png").string() + " color=d2min"), InputError);
    t.exec("shear to=0.002 dgamma=1e-3");
    t.exec("frame last");
    t.exec("render " + (d / "d.png").string() + " color=d2min width=64 height=64");
    EXPECT_TRUE(fs::exists(d / "d.png"));
}
#endif

}  // namespace
}  // namespace jam::tui
