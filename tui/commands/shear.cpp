// AQS shear and the jamming density of a sheared state: shear (the paper's schedule, cyclic,
// constant pressure; checkpoints and exact continuation), phij (phi_J(gamma) at fixed strain).
#include "engine/measure.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/phi_j_gamma.hpp"
#include "engine/protocols/stress_strain.hpp"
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

void run_shear(CommandContext& ctx, const Command& c, const ShearParams& p, bool cyclic);
void shear_continue(CommandContext& ctx, const Command& c);

bool is_cyclic(const Command& c) {
    return c.flag("cyclic") || (!c.args.empty() && c.args[0].text == "cyclic");
}
void check_shear(const Command& c, std::vector<std::string>& p) {
    if (c.has("continue")) return;  // a continued run takes all from its checkpoint
    const bool cyclic = is_cyclic(c);
    if (cyclic && !c.has("amplitude")) p.push_back("cyclic shear needs amplitude=A");
    if (cyclic && c.has("to")) p.push_back("cyclic: `to` does not apply (use cycles=)");
    if (!cyclic && !c.has("to"))
        p.push_back("needs to=STRAIN (the applied strain of the run), or `cyclic amplitude=A`");
    if (!cyclic && c.has("amplitude")) p.push_back("amplitude= needs the word cyclic");
}

void run_shear_command(CommandContext& ctx, const Command& c) {
    if (c.has("continue")) return shear_continue(ctx, c);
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
        p.checkpoint_every = c.integer("checkpoint_every");
        p.on_checkpoint = shear_checkpointer(p, ckpt_path, checkpoint_stamp(ctx));
    }
    run_shear(ctx, c, p, cyclic);
}

void shear_continue(CommandContext& ctx, const Command& c) {
    const std::string path = c.str("continue");
    const RunCheckpoint ck = read_continue_checkpoint(ctx, c, "shear", "a shear run",
                                                      {"to", "dgamma", "amplitude", "pressure"});
    ShearParams p = ck.shear;
    throw_if_problems(p.problems(), "shear continue (" + path + ")");
    restore_checkpoint(ctx, ck, "shear");
    if (c.has("checkpoint")) {
        p.checkpoint_every = c.integer("checkpoint_every");
        p.on_checkpoint = shear_checkpointer(p, c.str("checkpoint"), checkpoint_stamp(ctx));
    }
    ctx.print("shear continue: from step " + std::to_string(p.start_step) + " of " + path);
    run_shear(ctx, c, p, p.schedule.amplitude > 0);
}

void run_shear(CommandContext& ctx, const Command& c, const ShearParams& p, bool cyclic) {
    // A movie with a frame budget spreads it over this run's schedule.
    ctx.outputs().plan_run(cyclic ? "cyclic" : (p.pressure ? "npshear" : "shear"),
                           p.schedule.increments(),
                           cyclic || p.schedule.fixed_dgamma ? 0.0 : p.schedule.gamma_switch);
    ctx.launch(c, [c, p, cyclic](Job& job) {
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
        // A modulus and a yield stress are numbers of a jammed solid: for a start that is not
        // jammed, or a window after strain 0.2 that is mostly not, the report says so instead
        // of printing round-off (is_jammed: P above kJammedFloor).
        const bool wants_g = !cyclic && !p.schedule.fixed_dgamma && r.records.size() > 1;
        const bool wants_y = !cyclic && span > 0.2;
        const bool jammed_start = !r.records.empty() && is_jammed(r.records.front().pressure);
        long window = 0, jammed_in_window = 0;
        for (const ShearRecord& rec : r.records)
            if (rec.gamma - r.records.front().gamma > 0.2) {
                ++window;
                jammed_in_window += is_jammed(rec.pressure);
            }
        const bool has_g = wants_g && jammed_start;
        const bool has_y = wants_y && 2 * jammed_in_window >= window;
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
            else if (wants_g) t.text("; G(slope): none, the start is not jammed (P = 0)");
            if (has_y) {
                t.text("; sigma_Y = {yield_stress}");
            } else if (wants_y) {
                t.note("unjammed_steps", std::to_string(window - jammed_in_window) + " of " +
                                             std::to_string(window));
                t.text("; sigma_Y: none, unjammed in {unjammed_steps} steps after strain 0.2");
            }
            t.text("\n");
        }
        put_report(job.report, t, c.flag("json"));
        if (!r.failure.empty()) job.report << "shear: warning: " << r.failure << "\n";
    });
}

void run_phij(CommandContext& ctx, const Command& c) {
    PhiJParams p;
    p.dphi = c.number("dphi");
    p.dphi_fine = c.number("dphi_fine");
    p.u_fine = c.number("u_fine");
    p.u_jam = c.number("u_jam");
    throw_if_problems(p.problems(), c.name);
    ctx.launch(c, [c, p](Job& job) {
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

}  // namespace

CommandSpec shear_command() {
    CommandSpec s{.name = "shear",
                  .summary = "athermal quasi-static simple shear",
                  .args = {word("MODE", ValueType::Enum, "", "cyclic: oscillatory shear",
                                {"cyclic"})},
                  .long_running = true,
                  .details = "Default schedule (paper): strain points log-spaced from "
                             "dgamma_first up to gamma_switch,\nthen steps of dgamma_max. "
                             "`to` is the applied strain of the run (the paper's gamma), counted\n"
                             "from the state the run starts at; reports, plots and the HUD call "
                             "it `strain`.\n`gamma` is the box strain (the Lees-Edwards offset "
                             "over L_y), which shear-stabilised\nrelaxations also move.",
                  .example = "shear to=1 checkpoint=run.ckpt"};
    s.keys = to_value_specs(shear_keys());
    for (ValueSpec& k : checkpoint_keys("100", "shear run")) s.keys.push_back(std::move(k));
    s.flags = {json_flag(), {"cyclic", "same as the MODE word cyclic"}};
    s.run = &run_shear_command;
    s.check = &check_shear;
    s.results = {"g_slope", "yield_stress", "sigma_xy", "pressure", "gamma", "strain"};
    return s;
}

CommandSpec phij_command() {
    return {.name = "phij",
            .summary = "phi_J(gamma) of the current sheared state at fixed strain (Fig. 5a)",
            .keys = to_value_specs(phij_keys()),
            .flags = {json_flag()},
            .long_running = true,
            .run = &run_phij,
            .results = {"phi_j_gamma"}};
}

}  // namespace jam::tui
