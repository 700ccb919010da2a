// Mechanical training and the jamming point: train (compress to phi_MAX, decompress to
// phi_J0), jam (decompress only), with checkpoints and exact continuation of a training.
#include "engine/measure.hpp"
#include "engine/protocols/training.hpp"
#include "tui/commands/checkpoints.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/outputs.hpp"
#include "tui/session.hpp"
#if JAM_TUI_HAVE_IO
#include "storage/checkpoint.hpp"
#endif

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace {

#if JAM_TUI_HAVE_IO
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

std::vector<ValueSpec> training_keys() {
    return {
        pos("dphi_up", "1e-4", "compression step in phi"),
        pos("dphi_down", "1e-4", "decompression step while U > u_fine"),
        pos("dphi_fine", "1e-6", "decompression step once U < u_fine"),
        pos("u_fine", "1e-8", "energy per particle below which fine steps start (eps)"),
        pos("u_jam", "1e-16", "phi_J0 is the first phi with U below this (eps)"),
        enumeration("stabilize", "shear", "shear-stabilised relaxation at every step",
                    {"shear", "none"}),
        integer("frame_every", "0", "emit a frame every k steps (0: end points only)", 0),
    };
}

void train_or_jam(CommandContext& ctx, const Command& c, bool jam_only) {
    TrainingParams p;
    if (!jam_only && c.has("continue")) {
#if JAM_TUI_HAVE_IO
        const std::string path = c.str("continue");
        const io::Checkpoint ck =
            read_continue_checkpoint(ctx, c, "train", "a training run",
                                     {"phimax", "dphi_up", "dphi_down", "dphi_fine", "u_fine",
                                      "u_jam", "stabilize", "frame_every"});
        p = get_training(ck, path);
        throw_if_problems(p.problems(), "train continue (" + path + ")");
        restore_checkpoint(ctx, ck, "train");
        ctx.print("train continue: from step " + std::to_string(p.resume->step) + " of " + path +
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
            const double phi0 = ctx.require_config(c.name).packing_fraction();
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
    Outputs* outputs = &ctx.outputs();
    ctx.launch(c, [c, p, jam_only, ckpt_path, ckpt_every, outputs,
               settings = ctx.params()](Job& job) mutable {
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

void run_train(CommandContext& ctx, const Command& c) { train_or_jam(ctx, c, false); }
void run_jam(CommandContext& ctx, const Command& c) { train_or_jam(ctx, c, true); }

}  // namespace

CommandSpec train_command() {
    CommandSpec s{.name = "train",
                  .summary = "mechanical training: compress to phimax, decompress to phi_J0",
                  .long_running = true,
                  .details = "Starts from the current state (usually `packing random` at "
                             "phi = 0.8395) and ends at phi_J0,\nthe first phi on the way "
                             "down with U < u_jam.",
                  .example = "train phimax=1.2"};
    s.keys = training_keys();
    s.keys.insert(s.keys.begin(), num("phimax", "1.2", "training depth phi_MAX", 0, 4, true));
    for (ValueSpec& k : checkpoint_keys("200", "training")) s.keys.push_back(std::move(k));
    s.flags = {json_flag()};
    s.run = &run_train;
    s.results = {"phi_j0", "train_steps"};
    return s;
}

CommandSpec jam_command() {
    CommandSpec s{.name = "jam",
                  .summary = "find phi_J0 of the current (jammed) state by decompression",
                  .long_running = true,
                  .example = "jam"};
    s.keys = training_keys();
    s.keys.erase(s.keys.begin());  // no compression leg: dphi_up does not apply
    s.flags = {json_flag()};
    s.run = &run_jam;
    s.results = {"phi_j0", "train_steps"};
    return s;
}

}  // namespace jam::tui
