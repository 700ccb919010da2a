// Relaxations and the linear response: minimize, set phi, prepare, modulus. Each maps typed
// keys onto the engine's Params, runs the protocol on the worker, and reports.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/measure.hpp"
#include "engine/newton.hpp"
#include "engine/protocols/linear_response.hpp"
#include "engine/protocols/training.hpp"
#include "tui/commands/common.hpp"
#include "tui/commands/keys.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace {

// Emits the final state as one frame (so run files and movies get it) and records the
// relaxation's statistics on the job.
void finish_relaxation(Job& job, const MinimizeResult& r, const std::string& protocol) {
    job.protocol = protocol;
    job.iterations = r.iterations;
    job.stop_reason = to_string(r.reason);
    job.stopped = r.reason == StopReason::Stopped;
    // A relaxation that may move the box strain makes a new state: its applied strain is 0.
    if (protocol != "minimize" || job.config.box.strain() != job.start_gamma)
        job.strain_origin = job.config.box.strain();
    job.ctx.emit(make_frame(job.config, job.ctx.model, protocol, job.ctx.frame_counter++, 0, &r));
}

void report_fire(Job& job, const Command& c, const MinimizeResult& r) {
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

void run_minimize(CommandContext& ctx, const Command& c) {
    FireParams fp = ctx.params().fire;
    if (c.given("tolerance")) fp.ftol = c.number("tolerance");
    if (c.has("algorithm")) fp.set_algorithm(c.str("algorithm"));
    if (c.given("max_iterations")) fp.max_iterations = c.integer("max_iterations");
    throw_if_problems(fp.problems(), c.name);
    NewtonParams np = ctx.params().newton;
    if (c.has("minimizer")) np.enabled = c.str("minimizer") == "fire+newton";
    BoxDofs dofs;
    dofs.shear = c.str("stabilize") == "shear";
    if (c.has("pressure")) dofs.pressure = c.number("pressure");
    ctx.launch(c, [c, fp, np, dofs](Job& job) {
        job.ctx.fire = fp;
        job.ctx.newton = np;
        auto prog = std::make_shared<FireProgress>();
        ProtocolContext* pc = &job.ctx;
        const FireObserver obs = [prog, pc, fp](long it, double f, double u) {
            return (*prog)(*pc, it, f, u / 1.0, fp.ftol);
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

void run_set_phi(CommandContext& ctx, const Command& c) {
    const double phi = c.args[0].number;
    const bool stab = c.str("stabilize") == "shear";
    ctx.launch(c, [c, phi, stab](Job& job) {
        job.ctx.report({"set phi", 0, -1, "relaxing at phi = " + num(phi)});
        const MinimizeResult r = prepare_at_phi(job.config, phi, stab, job.ctx);
        finish_relaxation(job, r, "set_phi");
        report_fire(job, c, r);
    });
}

void run_prepare(CommandContext& ctx, const Command& c) {
    const std::optional<PhiJ0> j0 = ctx.phi_j0();
    if (!j0) throw InputError("prepare: phi_J0 unknown (run `train` or `jam` first)");
    if (!j0->state)
        throw InputError("prepare: the loaded file records phi_J0 = " + num(j0->phi_j0) +
                         ", but its state is not the phi_J0 state; prepare starts from that "
                         "state: load a file saved right after train or jam, or run `jam`");
    const std::optional<Configuration> start = j0->state;
    const double phi_j0 = j0->phi_j0;
    const double dphi = c.number("dphi");
    const bool stab = c.str("stabilize") == "shear";
    ctx.launch(c, [c, start, phi_j0, dphi, stab](Job& job) {
        job.config = *start;
        job.ctx.report({"prepare", 0, -1, "relaxing at phi_J0 + " + num(dphi)});
        const MinimizeResult r = prepare_at_phi(job.config, phi_j0 + dphi, stab, job.ctx);
        finish_relaxation(job, r, "prepare");
        report_fire(job, c, r);
    });
}

void run_modulus(CommandContext& ctx, const Command& c) {
    ctx.launch(c, [c](Job& job) {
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

}  // namespace

CommandSpec minimize_command() {
    return {.name = "minimize",
            .aliases = {"minimise", "relax"},
            .summary = "relax the current state with FIRE",
            .keys = fire_keys(),
            .flags = {json_flag()},
            .long_running = true,
            .example = "minimize stabilize=shear",
            .run = &run_minimize};
}

CommandSpec set_phi_command() {
    return {.name = "set phi",
            .summary = "affinely rescale to packing fraction VALUE, then minimise",
            .args = {required(num("VALUE", "", "target packing fraction", 0, 4, true))},
            .keys = {enumeration("stabilize", "shear", "shear-stabilised relaxation",
                                 {"shear", "none"})},
            .long_running = true,
            .example = "set phi 0.85",
            .run = &run_set_phi};
}

CommandSpec prepare_command() {
    return {.name = "prepare",
            .summary = "the state at phi_J0 + dphi (phi_J0 of the last train or jam), relaxed",
            .keys = to_value_specs(prepare_keys()),
            .flags = {json_flag()},
            .long_running = true,
            .details = "Starts from the configuration that train/jam found at phi_J0, so "
                       "repeated prepares with\ndifferent dphi all start from the same state.",
            .example = "prepare dphi=1e-3",
            .run = &run_prepare};
}

CommandSpec modulus_command() {
    return {.name = "modulus",
            .summary = "linear-response shear and bulk moduli from the Hessian",
            .flags = {json_flag()},
            .long_running = true,
            .run = &run_modulus,
            .results = {"g", "bulk"}};
}

}  // namespace jam::tui
