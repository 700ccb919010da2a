// Mechanical training and the jamming point: train (compress to phi_MAX, decompress to
// phi_J0), jam (decompress only), with checkpoints and exact continuation of a training.
#include "engine/measure.hpp"
#include "engine/protocols/training.hpp"
#include "tui/commands/checkpoints.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace {

void train_or_jam(CommandContext& ctx, const Command& c, bool jam_only) {
    TrainingParams p;
    if (!jam_only && c.has("continue")) {
        const std::string path = c.str("continue");
        const RunCheckpoint ck =
            read_continue_checkpoint(ctx, c, "train", "a training run",
                                     {"phimax", "dphi_up", "dphi_down", "dphi_fine", "u_fine",
                                      "u_jam", "stabilize", "frame_every"});
        p = ck.training;
        throw_if_problems(p.problems(), "train continue (" + path + ")");
        restore_checkpoint(ctx, ck, "train");
        ctx.print("train continue: from step " + std::to_string(p.resume->step) + " of " + path +
                  " (phi = " + num(p.resume->phi) + ", " +
                  (p.resume->compressing ? "compressing" : "decompressing") + ")");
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
    if (!ckpt_path.empty() && !have_storage())
        throw InputError("train: checkpoint= needs the storage library (built without HDF5)");
    const long ckpt_every = ckpt_path.empty() ? 0 : c.integer("checkpoint_every");
    ctx.launch(c, [c, p, jam_only, ckpt_path, ckpt_every,
                   stamp = checkpoint_stamp(ctx)](Job& job) mutable {
        if (!ckpt_path.empty()) {
            p.checkpoint_every = ckpt_every;
            p.on_checkpoint = training_checkpointer(p, ckpt_path, stamp, &job.ctx.frame_counter);
        }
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
    s.keys = to_value_specs(train_keys());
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
    s.keys = to_value_specs(jam_keys());  // no compression leg: no phimax, no dphi_up
    s.flags = {json_flag()};
    s.run = &run_jam;
    s.results = {"phi_j0", "train_steps"};
    return s;
}

}  // namespace jam::tui
