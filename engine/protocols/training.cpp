#include "engine/protocols/training.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/errors.hpp"
#include "engine/measure.hpp"
#include "engine/protocols/decompression.hpp"

namespace jam {

std::vector<std::string> TrainingParams::problems() const {
    std::vector<std::string> out;
    if (!(phi_max > 0 && phi_max < 5)) out.push_back("phimax must be in (0, 5)");
    if (!(dphi_up > 0)) out.push_back("dphi_up must be positive");
    if (!(dphi_down > 0)) out.push_back("dphi_down must be positive");
    if (!(dphi_fine > 0 && dphi_fine <= dphi_down))
        out.push_back("dphi_fine must be in (0, dphi_down]");
    if (!(u_jam > 0)) out.push_back("u_jam must be positive");
    if (!(u_fine >= u_jam)) out.push_back("u_fine must be >= u_jam");
    if (frame_every < 0) out.push_back("frame_every must be >= 0");
    return out;
}

MinimizeResult prepare_at_phi(Configuration& c, double phi, bool stabilize, ProtocolContext& ctx) {
    ctx.model.neighbor_list().build(c);  // each step a pure function of its start state
    c.set_packing_fraction(phi);
    BoxDofs dofs;
    dofs.shear = stabilize;
    MinimizeResult r = minimize(c, ctx.model, ctx.minimizer(dofs));
    if (r.reason == StopReason::NonFinite)
        throw ProtocolError("relaxation at phi = " + std::to_string(phi) +
                            " produced non-finite forces");
    return r;
}

namespace {

// One affine step to phi and relaxation, recorded on the curve.
struct Stepper {
    const TrainingParams& p;
    ProtocolContext& ctx;
    TrainingResult& res;
    TrainingState state;
    // The last completed step, kept for the checkpoint written when the run ends or is stopped
    // (a stop lands mid-relaxation, so the live configuration is not a resumable state).
    std::optional<Configuration> done_config{};
    TrainingState done_state{};
    long done_iterations = 0, done_newton_solves = 0;
    long checkpointed_step = -1;

    // Returns false when stopped.
    bool go(Configuration& c, double phi, bool compressing, double planned_fraction) {
        const MinimizeResult r = prepare_at_phi(c, phi, p.stabilize, ctx);
        const long step = ++state.step;
        res.iterations += r.iterations;
        res.newton_solves += r.newton_stats.solves;
        if (r.reason == StopReason::Stopped) return false;
        if (!r.converged() && res.failure.empty())
            res.failure = std::string("step ") + std::to_string(step) +
                          " at phi = " + std::to_string(phi) + ": " + to_string(r.reason) +
                          " (mean |f| = " + std::to_string(r.mean_force) + ")";
        const double e = r.energy / c.size();
        const Mat2& s = r.stress;
        res.curve.push_back({phi, e, pressure_from_stress(s), s(0, 1), r.iterations, compressing});
        state.phi = phi;
        state.compressing = compressing;
        if (p.on_checkpoint) {
            done_config = c;
            done_state = state;
            done_iterations = res.iterations;
            done_newton_solves = res.newton_solves;
        }
        if (p.checkpoint_every > 0 && p.on_checkpoint && step % p.checkpoint_every == 0)
            write_checkpoint();
        if (p.frame_every > 0 && step % p.frame_every == 0)
            ctx.emit(make_frame(c, ctx.model, "train", ctx.frame_counter++, step, &r));
        if (step % 20 == 0) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%s phi = %.6f  U = %.3e  P = %.3e",
                          compressing ? "compress" : "decompress", phi, e, pressure_from_stress(s));
            ctx.report({"train", step, planned_fraction, buf});
        }
        return !ctx.stop_requested();
    }

    void write_checkpoint() {
        if (!done_config || done_state.step == checkpointed_step) return;
        TrainingState s = done_state;
        s.iterations = done_iterations;
        s.newton_solves = done_newton_solves;
        s.curve = res.curve;  // one point per completed step (a stopped step adds none)
        ctx.model.neighbor_list().build(*done_config);  // wraps: the checkpoint holds the state
        p.on_checkpoint(*done_config, s);
        checkpointed_step = s.step;
    }
};

// For the progress fraction only: a typical phi_J0, where the decompression is expected to end.
constexpr double kExpectedPhiJ0 = 0.84;

// Decompression leg of train() and find_phi_j(): from c (jammed) down until U < u_jam, by the
// rule phi_J(gamma) uses too (decompression.hpp).
void decompress(Configuration& c, const TrainingParams& p, Stepper& st, double phi_top,
                TrainingResult& res) {
    const double phi = st.state.phi > 0 ? st.state.phi : c.packing_fraction();
    const double energy = res.curve.empty() ? INFINITY : res.curve.back().energy;
    st.state.phi_top = phi_top;
    const double total = phi_top - kExpectedPhiJ0;
    DecompressionRule rule;
    rule.dphi = p.dphi_down;
    rule.dphi_fine = p.dphi_fine;
    rule.u_fine = p.u_fine;
    rule.u_jam = p.u_jam;
    const DecompressionEnd end =
        decompress_until_unjammed(phi, energy, rule, [&](double to) -> std::optional<double> {
            res.last_jammed = c;
            const double frac =
                total > 0 ? std::clamp(0.5 + 0.5 * (phi_top - to) / total, 0.0, 1.0) : -1;
            if (!st.go(c, to, false, frac)) return std::nullopt;
            return res.curve.back().energy;
        });
    if (end.how == Decompression::BelowFloor)
        throw ProtocolError("decompression reached phi = " + std::to_string(rule.phi_floor) +
                            " without unjamming");
    if (end.how == Decompression::Stopped) {
        res.stopped = true;
        return;
    }
    res.phi_j0 = c.packing_fraction();
    res.at_phi_j0 = c;
}

void run_training(Configuration& c, const TrainingParams& p, ProtocolContext& ctx, Stepper& st,
                  TrainingResult& res) {
    double phi = c.packing_fraction();
    if (p.resume) {
        res.curve = p.resume->curve;
        res.iterations = p.resume->iterations;
        res.newton_solves = p.resume->newton_solves;
        if (res.curve.empty()) throw InputError("train: the resume state has no recorded steps");
        phi = p.resume->phi;
    } else {
        // Relax the start state first (the random start is full of overlaps).
        st.state.phi0 = phi;
        if (!st.go(c, phi, true, 0.0)) {
            res.stopped = true;
            return;
        }
    }
    const double phi0 = st.state.phi0;
    const long n_up = std::max(0L, std::lround(std::floor((p.phi_max - phi0) / p.dphi_up + 1e-9)));
    if (st.state.compressing) {
        for (long k = st.state.k + 1; k <= n_up; ++k) {
            phi = phi0 + k * p.dphi_up;  // no accumulated rounding
            st.state.k = k;
            if (!st.go(c, phi, true, 0.5 * k / double(n_up))) {
                res.stopped = true;
                return;
            }
        }
    } else {
        phi = st.state.phi_top;
    }
    // (A run continued in its decompression leg has passed this check; a finished training's
    // final checkpoint is below u_jam by construction.)
    if (st.state.compressing && res.curve.back().energy < p.u_jam) {
        // Never jammed: phi_J0 lies above phi_max and the decompression rule cannot find it.
        res.phi_j0 = NAN;
        res.at_phi_j0 = c;
        res.failure = "not jammed at phi_max = " + std::to_string(p.phi_max) +
                      " (U < u_jam): phi_J0 is above the training depth; train deeper";
        res.steps = st.state.step;
        return;
    }
    decompress(c, p, st, phi, res);
    res.steps = st.state.step;
    if (!res.stopped)
        ctx.emit(make_frame(c, ctx.model, "train", ctx.frame_counter++, st.state.step));
}

}  // namespace

TrainingResult train(Configuration& c, const TrainingParams& p, ProtocolContext& ctx) {
    throw_if_problems(p.problems(), "train");
    c.validate();
    TrainingResult res;
    Stepper st{p, ctx, res, p.resume.value_or(TrainingState{})};
    if (p.resume) st.checkpointed_step = p.resume->step;  // it is the checkpoint already
    run_training(c, p, ctx, st, res);
    // However the training ended (finished, stopped, never jammed), the last completed step is
    // checkpointed: a run shorter than checkpoint_every, or one stopped by `stop` or Ctrl-C,
    // still leaves a checkpoint to continue from.
    st.write_checkpoint();
    return res;
}

TrainingResult find_phi_j(Configuration& c, const TrainingParams& p, ProtocolContext& ctx) {
    throw_if_problems(p.problems(), "jam");
    c.validate();
    TrainingResult res;
    Stepper st{p, ctx, res, {}};
    const double phi = c.packing_fraction();
    if (!st.go(c, phi, false, 0.0)) {
        res.stopped = true;
        return res;
    }
    if (res.curve.back().energy < p.u_jam)
        throw InputError("jam: the state at phi = " + std::to_string(phi) +
                         " is not jammed (U < u_jam); compress it first (set phi VALUE)");
    decompress(c, p, st, phi, res);
    res.steps = st.state.step;
    return res;
}

}  // namespace jam
