// Executors of the long commands. Each maps typed keys onto the engine's Params, runs the
// protocol on the worker (launch), and reports. No physics here: the protocols do the work.
#include <cmath>

#include "engine/measure.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/linear_response.hpp"
#include "engine/protocols/phi_j_gamma.hpp"
#include "engine/protocols/training.hpp"
#include "tui/outputs.hpp"
#include "tui/session_internal.hpp"
#if JAM_TUI_HAVE_IO
#include "storage/checkpoint.hpp"
#endif

namespace jam::tui {

namespace {

#if JAM_TUI_HAVE_IO
// The shear parameters a checkpoint needs to continue the same run (the schedule fixes every
// increment, so the step number says where the run is).
void put_shear_params(const ShearParams& p, io::Checkpoint& ck) {
    const ShearSchedule& s = p.schedule;
    ck.numbers["gamma_max"] = s.gamma_max;
    ck.numbers["dgamma_first"] = s.dgamma_first;
    ck.numbers["gamma_switch"] = s.gamma_switch;
    ck.numbers["dgamma_max"] = s.dgamma_max;
    ck.integers["per_decade"] = s.per_decade;
    if (s.fixed_dgamma) ck.numbers["fixed_dgamma"] = *s.fixed_dgamma;
    ck.numbers["amplitude"] = s.amplitude;
    ck.integers["cycles"] = s.cycles;
    if (p.pressure) ck.numbers["pressure"] = *p.pressure;
    ck.integers["frame_every"] = p.frame_every;
}

// Where the open run file is (path, cadence, rows written), so a continue can cut it back to
// the checkpoint and append to it.
void stamp_run_position(const Outputs* outputs, io::Checkpoint& ck) {
    if (const auto pos = outputs->run_position()) {
        ck.texts["run_path"] = pos->path;
        ck.integers["run_every"] = pos->every;
        ck.run_frames = pos->frames;
    }
}

// The session parameters that change a protocol's result (ParameterSpec::physics). A checkpoint
// carries them ("setting.NAME"), so a continued run has the physics it started with.
void put_physics_settings(const SessionParams& s, io::Checkpoint& ck) {
    for (const ParameterSpec& p : parameter_table())
        if (p.physics()) ck.numbers["setting." + p.name] = p.number(s);
    ck.texts["minimizer"] = minimizer_name(s.newton);  // for a reader of the file
}

// Typed reads of a checkpoint's fields; a missing one is an InputError naming the file.
struct CheckpointFields {
    const io::Checkpoint& ck;
    std::string where;  // "shear continue: checkpoint FILE"
    double number(const char* k) const { return get(ck.numbers, k); }
    std::int64_t integer(const char* k) const { return get(ck.integers, k); }
    const std::vector<double>& array(const char* k) const { return get(ck.arrays, k); }

  private:
    template <class Map>
    const typename Map::mapped_type& get(const Map& m, const char* k) const {
        const auto it = m.find(k);
        if (it == m.end()) throw InputError(where + " lacks '" + k + "'");
        return it->second;
    }
};

// The shear protocol's checkpoint hook. It runs on the worker right after the step's frame went
// to the sinks, so the open run file's row count matches the checkpointed state.
std::function<void(const Configuration&, long, long)> checkpoint_writer(
    ShearParams p, std::string path, Outputs* outputs, const SessionParams& settings) {
    p.on_checkpoint = nullptr;
    return [p, path, outputs, settings](const Configuration& conf, long steps, long next_frame) {
        io::Checkpoint ck;
        ck.config = conf;
        ck.protocol = "shear";
        put_shear_params(p, ck);
        put_physics_settings(settings, ck);
        ck.integers["step"] = steps;
        ck.integers["frame_counter"] = next_frame;
        stamp_run_position(outputs, ck);
        io::write_checkpoint(path, ck);
    };
}

ShearParams get_shear_params(const io::Checkpoint& ck, const std::string& path) {
    const CheckpointFields f{ck, "shear continue: checkpoint " + path};
    ShearParams p;
    ShearSchedule& s = p.schedule;
    s.gamma_max = f.number("gamma_max");
    s.dgamma_first = f.number("dgamma_first");
    s.gamma_switch = f.number("gamma_switch");
    s.dgamma_max = f.number("dgamma_max");
    s.per_decade = static_cast<int>(f.integer("per_decade"));
    if (ck.numbers.count("fixed_dgamma")) s.fixed_dgamma = f.number("fixed_dgamma");
    s.amplitude = f.number("amplitude");
    s.cycles = static_cast<int>(f.integer("cycles"));
    if (ck.numbers.count("pressure")) p.pressure = f.number("pressure");
    p.frame_every = static_cast<int>(f.integer("frame_every"));
    p.start_step = f.integer("step");
    return p;
}

// Training checkpoints: the parameters, the protocol's TrainingState (with its U(phi) curve as
// arrays) and the configuration, so `train continue=` ends bit for bit where the uninterrupted
// run ends.
void put_training(const TrainingParams& p, const TrainingState& st, io::Checkpoint& ck) {
    ck.protocol = "train";
    ck.numbers["phi_max"] = p.phi_max;
    ck.numbers["dphi_up"] = p.dphi_up;
    ck.numbers["dphi_down"] = p.dphi_down;
    ck.numbers["dphi_fine"] = p.dphi_fine;
    ck.numbers["u_fine"] = p.u_fine;
    ck.numbers["u_jam"] = p.u_jam;
    ck.integers["stabilize"] = p.stabilize;
    ck.integers["frame_every"] = p.frame_every;
    ck.integers["step"] = st.step;
    ck.integers["compressing"] = st.compressing;
    ck.integers["k"] = st.k;
    ck.numbers["phi0"] = st.phi0;
    ck.numbers["phi"] = st.phi;
    ck.numbers["phi_top"] = st.phi_top;
    ck.integers["iterations"] = st.iterations;
    auto& a = ck.arrays;
    for (const char* k : {"curve_phi", "curve_energy", "curve_pressure", "curve_sigma_xy",
                          "curve_iterations", "curve_compressing"})
        a[k].clear();
    for (const TrainingPoint& q : st.curve) {
        a["curve_phi"].push_back(q.phi);
        a["curve_energy"].push_back(q.energy);
        a["curve_pressure"].push_back(q.pressure);
        a["curve_sigma_xy"].push_back(q.sigma_xy);
        a["curve_iterations"].push_back(static_cast<double>(q.iterations));
        a["curve_compressing"].push_back(q.compressing ? 1.0 : 0.0);
    }
}

TrainingParams get_training(const io::Checkpoint& ck, const std::string& path) {
    const CheckpointFields f{ck, "train continue: checkpoint " + path};
    const std::string& where = f.where;
    TrainingParams p;
    p.phi_max = f.number("phi_max");
    p.dphi_up = f.number("dphi_up");
    p.dphi_down = f.number("dphi_down");
    p.dphi_fine = f.number("dphi_fine");
    p.u_fine = f.number("u_fine");
    p.u_jam = f.number("u_jam");
    p.stabilize = f.integer("stabilize") != 0;
    p.frame_every = static_cast<int>(f.integer("frame_every"));
    TrainingState st;
    st.step = f.integer("step");
    st.compressing = f.integer("compressing") != 0;
    st.k = f.integer("k");
    st.phi0 = f.number("phi0");
    st.phi = f.number("phi");
    st.phi_top = f.number("phi_top");
    st.iterations = f.integer("iterations");
    const auto& phi = f.array("curve_phi");
    const auto& e = f.array("curve_energy");
    const auto& pr = f.array("curve_pressure");
    const auto& sxy = f.array("curve_sigma_xy");
    const auto& its = f.array("curve_iterations");
    const auto& comp = f.array("curve_compressing");
    const std::size_t n = phi.size();
    if (e.size() != n || pr.size() != n || sxy.size() != n || its.size() != n || comp.size() != n)
        throw InputError(where + ": the curve arrays differ in length");
    if (n == 0 || static_cast<long>(n) != st.step)
        throw InputError(where + ": the curve has " + std::to_string(n) + " points for " +
                         std::to_string(st.step) + " steps");
    for (std::size_t i = 0; i < n; ++i)
        st.curve.push_back(
            {phi[i], e[i], pr[i], sxy[i], static_cast<long>(its[i]), comp[i] != 0.0});
    p.resume = std::move(st);
    return p;
}

// The training's checkpoint hook (runs on the worker between relaxations).
std::function<void(const Configuration&, const TrainingState&)> training_checkpoint_writer(
    TrainingParams p, std::string path, Outputs* outputs, const ProtocolContext* ctx,
    const SessionParams& settings) {
    p.on_checkpoint = nullptr;
    p.resume.reset();
    return [p, path, outputs, ctx, settings](const Configuration& conf, const TrainingState& st) {
        io::Checkpoint ck;
        ck.config = conf;
        put_training(p, st, ck);
        put_physics_settings(settings, ck);
        ck.integers["frame_counter"] = ctx->frame_counter;
        stamp_run_position(outputs, ck);
        io::write_checkpoint(path, ck);
    };
}
#endif

std::string num(double v) { return format_number(v); }

// Emits the final state as one frame (so run files and movies get it) and records the
// relaxation's statistics on the job.
void finish_relaxation(Session::Job& job, const MinimizeResult& r, const std::string& protocol) {
    job.protocol = protocol;
    job.iterations = r.iterations;
    job.stop_reason = to_string(r.reason);
    job.stopped = r.reason == StopReason::Stopped;
    // A relaxation that may move the box strain makes a new state: its applied strain is 0.
    if (protocol != "minimize" || job.config.box.strain() != job.start_gamma)
        job.strain_origin = job.config.box.strain();
    job.ctx.emit(make_frame(job.config, job.ctx.model, protocol, job.ctx.frame_counter++, 0, &r));
}

void report_fire(Session::Job& job, const Command& c, const MinimizeResult& r) {
    const Observables o = measure(job.config, job.ctx.model);
    Report t;
    t.add("command", c.name).add("stop_reason", to_string(r.reason));
    t.add("iterations", r.iterations).add("newton_solves", r.newton_stats.solves);
    t.add("minimizer", minimizer_name(job.ctx.newton)).add("newton_finish", r.newton);
    t.add("mean_force", r.mean_force);
    t.add("energy", o.energy).add("pressure", o.pressure).add("sigma_xy", o.sigma_xy);
    t.add("phi", o.phi).add("gamma", o.gamma);
    t.text("{command}: {stop_reason} after {iterations} FIRE iterations");
    if (r.newton_stats.solves > 0)
        t.text(std::string(" and {newton_solves} Newton solves") +
               (r.newton ? "" : " (FIRE finished)"));
    t.text("; mean |f| = {mean_force}, U/N = {energy}, P = {pressure}, phi = {phi}\n");
    put_report(job.report, t, c.flag("json"));
}

// FIRE's progress has no planned length: measure it on the log scale from the first force to
// the tolerance, fraction = log(f0/f) / log(f0/ftol).
struct FireProgress {
    double f0 = -1;
    double log_span = 1;
    bool operator()(ProtocolContext& ctx, long it, double f, double u, double ftol) {
        if (f0 < 0 && f > 0) {
            f0 = f;
            log_span = std::max(1e-12, std::log(f0 / ftol));
        }
        const double frac = f0 > 0 && f > 0 ? std::log(f0 / f) / log_span : -1;
        char buf[96];
        std::snprintf(buf, sizeof buf, "mean|f| = %.3g  U/N = %.6g", f, u);
        ctx.report({"minimize", it, std::clamp(frac, 0.0, 0.999), buf});
        return true;
    }
};

}  // namespace

void Session::cmd_minimize(const Command& c) {
    FireParams fp = params_.fire;
    if (c.given("tolerance")) fp.ftol = c.number("tolerance");
    if (c.has("algorithm")) fp.set_algorithm(c.str("algorithm"));
    if (c.given("max_iterations")) fp.max_iterations = c.integer("max_iterations");
    throw_if_problems(fp.problems(), c.name);
    NewtonParams np = params_.newton;
    if (c.has("minimizer")) np.enabled = c.str("minimizer") == "fire+newton";
    BoxDofs dofs;
    dofs.shear = c.str("stabilize") == "shear";
    if (c.has("pressure")) dofs.pressure = c.number("pressure");
    launch(c, [c, fp, np, dofs](Job& job) {
        job.ctx.fire = fp;
        job.ctx.newton = np;
        auto prog = std::make_shared<FireProgress>();
        ProtocolContext* ctx = &job.ctx;
        const FireObserver obs = [prog, ctx, fp](long it, double f, double u) {
            return (*prog)(*ctx, it, f, u / 1.0, fp.ftol);
        };
        const MinimizeResult r = minimize(job.config, job.ctx.model,
                                          {.fire = fp,
                                           .newton = np,
                                           .box = dofs,
                                           .control = job.ctx.control,
                                           .observer = obs,
                                           .observe_every = 2000});
        if (r.reason == StopReason::NonFinite)
            throw InputError("minimize: non-finite forces (is the packing valid?)");
        finish_relaxation(job, r, "minimize");
        report_fire(job, c, r);
    });
}

void Session::cmd_set_phi(const Command& c) {
    const double phi = c.args[0].number;
    const bool stab = c.str("stabilize") == "shear";
    launch(c, [c, phi, stab](Job& job) {
        job.ctx.report({"set phi", 0, -1, "relaxing at phi = " + num(phi)});
        const MinimizeResult r = prepare_at_phi(job.config, phi, stab, job.ctx);
        finish_relaxation(job, r, "set_phi");
        report_fire(job, c, r);
    });
}

#if JAM_TUI_HAVE_IO
io::Checkpoint Session::read_continue_checkpoint(const Command& c, const std::string& protocol,
                                                 const std::string& run_kind,
                                                 std::initializer_list<const char*> from_file) {
    const std::string path = c.str("continue");
    for (const char* k : from_file)
        if (c.given(k))
            throw InputError(protocol + " continue: " + k + "= comes from the checkpoint; drop it");
    io::Checkpoint ck = io::read_checkpoint(path);
    if (ck.protocol != protocol)
        throw InputError(protocol + " continue: " + path + " is a checkpoint of '" + ck.protocol +
                         "', not of " + run_kind);
    // The continued run uses the settings it started with. One the user set explicitly in this
    // session to something else is a conflict, not something to override silently.
    SessionParams adopted = params_;
    std::string changed;
    bool recorded = false;
    for (const ParameterSpec& s : parameter_table()) {
        if (!s.physics()) continue;
        const auto it = ck.numbers.find("setting." + s.name);
        if (it == ck.numbers.end()) continue;
        recorded = true;
        if (it->second == s.number(params_)) continue;
        if (explicit_params_.count(s.name))
            throw InputError(protocol + " continue: " + path + " was run with " + s.name + " = " +
                             s.text(it->second) + ", but `set " + s.name + " " +
                             s.text(s.number(params_)) + "` is in force; `set " + s.name + " " +
                             s.text(it->second) + "` to continue it, or start a new run");
        try {
            s.set_number(adopted, it->second);
        } catch (const InputError& e) {
            throw InputError(protocol + " continue: " + path + ": " + e.what());
        }
        changed += std::string(changed.empty() ? "" : ", ") + s.name + " = " + s.text(it->second);
    }
    if (!recorded)
        print(protocol + " continue: " + path +
              " does not record its pair potential and minimiser settings (an older "
              "jamscope wrote it); continuing with this session's");
    if (!changed.empty()) {
        params_ = adopted;
        std::lock_guard lock(state_mutex_);
        current_.reset();
        print(protocol + " continue: using the checkpoint's settings: " + changed);
    }
    return ck;
}

void Session::restore_checkpoint(const io::Checkpoint& ck, const std::string& protocol) {
    const auto run = ck.texts.find("run_path");
    if (run != ck.texts.end()) {
        const auto every = ck.integers.find("run_every");
        outputs_->append_run(run->second, ck.run_frames,
                             every == ck.integers.end() ? 1 : every->second);
        print(protocol + " continue: " + run->second + " cut back to " +
              std::to_string(ck.run_frames) + " rows and continued");
    }
    std::lock_guard lock(state_mutex_);
    config_ = ck.config;
    current_.reset();
    const auto fc = ck.integers.find("frame_counter");
    if (fc != ck.integers.end()) frame_counter_ = fc->second;
}
#endif

void Session::train_or_jam(const Command& c, bool jam_only) {
    TrainingParams p;
    if (!jam_only && c.has("continue")) {
#if JAM_TUI_HAVE_IO
        const std::string path = c.str("continue");
        const io::Checkpoint ck =
            read_continue_checkpoint(c, "train", "a training run",
                                     {"phimax", "dphi_up", "dphi_down", "dphi_fine", "u_fine",
                                      "u_jam", "stabilize", "frame_every"});
        p = get_training(ck, path);
        throw_if_problems(p.problems(), "train continue (" + path + ")");
        restore_checkpoint(ck, "train");
        print("train continue: from step " + std::to_string(p.resume->step) + " of " + path +
              " (phi = " + num(p.resume->phi) + ", " +
              (p.resume->compressing ? "compressing" : "decompressing") + ")");
#else
        throw InputError("train continue: needs the storage library (built without HDF5)");
#endif
    } else {
        if (!jam_only) p.phi_max = c.number("phimax");
        if (!jam_only) p.dphi_up = c.number("dphi_up");
        p.dphi_down = c.number("dphi_down");
        p.dphi_fine = c.number("dphi_fine");
        p.u_fine = c.number("u_fine");
        p.u_jam = c.number("u_jam");
        p.stabilize = c.str("stabilize") == "shear";
        p.frame_every = static_cast<int>(c.integer("frame_every"));
        throw_if_problems(p.problems(), c.name);
        if (!jam_only) {
            const double phi0 = require_config(c.name).packing_fraction();
            if (p.phi_max <= phi0)
                throw InputError("train: phimax = " + num(p.phi_max) +
                                 " must be above the current phi = " + num(phi0));
        }
    }
    const std::string ckpt_path = !jam_only && c.has("checkpoint") ? c.str("checkpoint") : "";
#if !JAM_TUI_HAVE_IO
    if (!ckpt_path.empty())
        throw InputError("train: checkpoint= needs the storage library (built without HDF5)");
#endif
    const long ckpt_every = ckpt_path.empty() ? 0 : c.integer("checkpoint_every");
    Outputs* outputs = outputs_.get();
    launch(c, [c, p, jam_only, ckpt_path, ckpt_every, outputs,
               settings = params_](Job& job) mutable {
#if JAM_TUI_HAVE_IO
        if (!ckpt_path.empty()) {
            p.checkpoint_every = ckpt_every;
            p.on_checkpoint = training_checkpoint_writer(p, ckpt_path, outputs, &job.ctx, settings);
        }
#else
        (void)outputs, (void)ckpt_every;
#endif
        const TrainingResult r =
            jam_only ? find_phi_j(job.config, p, job.ctx) : train(job.config, p, job.ctx);
        job.protocol = jam_only ? "jam" : "train";
        job.stopped = r.stopped;
        job.iterations = r.iterations;
        job.strain_origin = job.config.box.strain();  // a new state: applied strain 0
        if (!r.stopped && r.phi_j0 > 0) {
            job.phi_j0 = r.phi_j0;
            job.at_phi_j0 = r.at_phi_j0;
            job.results["phi_j0"] = r.phi_j0;
        }
        job.results["train_steps"] = static_cast<double>(r.steps);
        job.ctx.emit(
            make_frame(job.config, job.ctx.model, job.protocol, job.ctx.frame_counter++, r.steps));
        Report t;
        t.add("command", c.name).add("phi_j0", r.phi_j0);
        t.add("steps", r.steps).add("iterations", r.iterations);
        t.add("newton_solves", r.newton_solves);
        t.add("stopped", r.stopped).add("failure", r.failure);
        t.add("curve_points", static_cast<long>(r.curve.size()));
        if (!r.stopped)
            t.text("{command}: phi_J0 = {phi_j0} after {steps} steps ({iterations} FIRE "
                   "iterations, {newton_solves} Newton solves)\n");
        put_report(job.report, t, c.flag("json"));
        if (!r.failure.empty()) job.report << c.name << ": warning: " << r.failure << "\n";
    });
}

void Session::cmd_prepare(const Command& c) {
    std::optional<Configuration> start;
    double phi_j0 = 0;
    {
        std::lock_guard lock(state_mutex_);
        if (!phi_j0_ || !at_phi_j0_)
            throw InputError("prepare: phi_J0 unknown (run `train` or `jam` first)");
        start = at_phi_j0_;
        phi_j0 = *phi_j0_;
    }
    const double dphi = c.number("dphi");
    const bool stab = c.str("stabilize") == "shear";
    launch(c, [c, start, phi_j0, dphi, stab](Job& job) {
        job.config = *start;
        job.ctx.report({"prepare", 0, -1, "relaxing at phi_J0 + " + num(dphi)});
        const MinimizeResult r = prepare_at_phi(job.config, phi_j0 + dphi, stab, job.ctx);
        finish_relaxation(job, r, "prepare");
        report_fire(job, c, r);
    });
}

namespace {
bool is_cyclic(const Command& c) {
    return c.flag("cyclic") || (!c.args.empty() && c.args[0].text == "cyclic");
}
}  // namespace

void Session::check_shear(const Command& c, std::vector<std::string>& p) {
    if (c.has("continue")) return;  // a continued run takes all from its checkpoint
    const bool cyclic = is_cyclic(c);
    if (cyclic && !c.has("amplitude")) p.push_back("cyclic shear needs amplitude=A");
    if (cyclic && c.has("to")) p.push_back("cyclic: `to` does not apply (use cycles=)");
    if (!cyclic && !c.has("to"))
        p.push_back("needs to=STRAIN (the applied strain of the run), or `cyclic amplitude=A`");
    if (!cyclic && c.has("amplitude")) p.push_back("amplitude= needs the word cyclic");
}

void Session::cmd_shear(const Command& c) {
    if (c.has("continue")) return shear_continue(c);
    ShearParams p;
    const bool cyclic = is_cyclic(c);
    auto& s = p.schedule;
    if (c.has("dgamma")) s.fixed_dgamma = c.number("dgamma");
    s.dgamma_first = c.number("dgamma_first");
    s.gamma_switch = c.number("gamma_switch");
    s.dgamma_max = c.number("dgamma_max");
    s.per_decade = static_cast<int>(c.integer("per_decade"));
    if (cyclic) {  // check_shear: amplitude given, to not
        s.amplitude = c.number("amplitude");
        s.cycles = static_cast<int>(c.integer("cycles"));
    } else {  // check_shear: to given, amplitude not
        s.gamma_max = c.number("to");
    }
    if (c.has("pressure")) p.pressure = c.number("pressure");
    p.frame_every = static_cast<int>(c.integer("frame_every"));
    throw_if_problems(p.problems(), c.name);
    const std::string ckpt_path = c.has("checkpoint") ? c.str("checkpoint") : "";
    if (!ckpt_path.empty()) {
#if JAM_TUI_HAVE_IO
        p.checkpoint_every = c.integer("checkpoint_every");
        p.on_checkpoint = checkpoint_writer(p, ckpt_path, outputs_.get(), params_);
#else
        throw InputError("shear: checkpoint= needs the storage library (built without HDF5)");
#endif
    }
    run_shear(c, p, cyclic);
}

void Session::shear_continue(const Command& c) {
#if JAM_TUI_HAVE_IO
    const std::string path = c.str("continue");
    const io::Checkpoint ck = read_continue_checkpoint(c, "shear", "a shear run",
                                                       {"to", "dgamma", "amplitude", "pressure"});
    ShearParams p = get_shear_params(ck, path);
    throw_if_problems(p.problems(), "shear continue (" + path + ")");
    restore_checkpoint(ck, "shear");
    if (c.has("checkpoint")) {
        p.checkpoint_every = c.integer("checkpoint_every");
        p.on_checkpoint = checkpoint_writer(p, c.str("checkpoint"), outputs_.get(), params_);
    }
    print("shear continue: from step " + std::to_string(p.start_step) + " of " + path);
    run_shear(c, p, p.schedule.amplitude > 0);
#else
    (void)c;
    throw InputError("shear continue: needs the storage library (built without HDF5)");
#endif
}

void Session::run_shear(const Command& c, const ShearParams& p, bool cyclic) {
    // A movie with a frame budget spreads it over this run's schedule.
    outputs_->plan_run(cyclic ? "cyclic" : (p.pressure ? "npshear" : "shear"),
                       p.schedule.increments(),
                       cyclic || p.schedule.fixed_dgamma ? 0.0 : p.schedule.gamma_switch);
    launch(c, [c, p, cyclic](Job& job) {
        const ShearResult r = shear(job.config, p, job.ctx);
        job.protocol = cyclic ? "cyclic" : (p.pressure ? "npshear" : "shear");
        job.stopped = r.stopped;
        const double origin = r.strain_origin;
        job.strain_origin = origin;
        for (const ShearRecord& rec : r.records) job.history.emplace_back(rec, origin);
        int plastic = 0;
        long fire_iterations = 0, newton_solves = 0;  // the relaxation of the start included
        for (size_t k = 0; k < r.records.size(); ++k) {
            plastic += r.records[k].plastic;
            fire_iterations += r.records[k].iterations;
            newton_solves += r.records[k].newton_solves;
        }
        const ShearRecord* last = r.records.empty() ? nullptr : &r.records.back();
        if (last) {
            job.iterations = last->iterations;
            job.stop_reason = last->stop_reason;
        }
        const double span = last ? last->gamma - r.records.front().gamma : 0;
        const bool has_g = !cyclic && !p.schedule.fixed_dgamma && r.records.size() > 1;
        const bool has_y = !cyclic && span > 0.2;
        if (has_g) job.results["g_slope"] = r.g_slope();
        if (has_y) job.results["yield_stress"] = r.yield_stress();
        if (last) {
            job.results["sigma_xy"] = last->sigma_xy;
            job.results["pressure"] = last->pressure;
            job.results["gamma"] = last->gamma;
            job.results["strain"] = last->gamma - origin;
        }
        Report t;
        t.add("command", c.name).add("mode", job.protocol);
        t.add("steps", static_cast<long>(r.records.empty() ? 0 : r.records.size() - 1));
        if (last) {
            t.add("strain", last->gamma - origin).add("gamma", last->gamma);
            t.add("sigma_xy", last->sigma_xy);
            t.add("pressure", last->pressure).add("energy", last->energy);
            t.add("z", last->z).add("phi", last->phi);
        }
        t.add("plastic_events", plastic);
        t.add("iterations", fire_iterations).add("newton_solves", newton_solves);
        if (has_g) t.add("g_slope", r.g_slope());
        if (has_y) t.add("yield_stress", r.yield_stress());
        t.add("stopped", r.stopped).add("failure", r.failure);
        if (last) {
            t.text("{mode}: {steps} steps to strain = {strain} (box gamma = {gamma}); sigma_xy = "
                   "{sigma_xy}, P = {pressure}, z = {z}, {plastic_events} plastic events "
                   "({iterations} FIRE iterations, {newton_solves} Newton solves)");
            if (has_g) t.text("; G(slope) = {g_slope}");
            if (has_y) t.text("; sigma_Y = {yield_stress}");
            t.text("\n");
        }
        put_report(job.report, t, c.flag("json"));
        if (!r.failure.empty()) job.report << "shear: warning: " << r.failure << "\n";
    });
}

void Session::cmd_phij(const Command& c) {
    PhiJParams p;
    p.dphi = c.number("dphi");
    p.dphi_fine = c.number("dphi_fine");
    p.u_fine = c.number("u_fine");
    p.u_jam = c.number("u_jam");
    throw_if_problems(p.problems(), c.name);
    launch(c, [c, p](Job& job) {
        const PhiJResult r = find_phi_j_fixed_strain(job.config, p, job.ctx);
        job.protocol = "phij";
        job.stopped = r.stopped;
        if (r.found) job.results["phi_j_gamma"] = r.phi_j;
        job.ctx.emit(
            make_frame(job.config, job.ctx.model, "phij", job.ctx.frame_counter++, r.steps));
        Report t;
        t.add("command", c.name).add("found", r.found);
        t.add("phi_j", r.phi_j).add("gamma", job.config.box.strain());
        t.add("steps", r.steps).add("stopped", r.stopped);
        if (r.found)
            t.text("phij: phi_J(gamma = {gamma}) = {phi_j} after {steps} steps\n");
        else if (!r.stopped)
            t.text("phij: no transition found inside the search window\n");
        put_report(job.report, t, c.flag("json"));
    });
}

void Session::cmd_modulus(const Command& c) {
    launch(c, [c](Job& job) {
        job.ctx.report({"modulus", 0, -1, "solving the Hessian"});
        const LinearResponse r = linear_response(job.config, job.ctx.model);
        job.protocol = "modulus";
        job.results["g"] = r.g;
        job.results["bulk"] = r.bulk;
        Report t;
        t.add("command", c.name).add("g", r.g);
        t.add("g_affine", r.g_affine).add("bulk", r.bulk);
        t.add("n_rattlers", r.n_rattlers).add("cg_iterations", r.cg_iterations);
        t.add("cg_error", r.cg_error);
        t.text("modulus: G = {g} (affine {g_affine}), K = {bulk}; {n_rattlers} rattlers, "
               "{cg_iterations} CG iterations\n");
        put_report(job.report, t, c.flag("json"));
    });
}

}  // namespace jam::tui
