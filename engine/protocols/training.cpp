#include "engine/protocols/training.hpp"

#include <cmath>

#include "engine/errors.hpp"
#include "engine/measure.hpp"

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

FireResult prepare_at_phi(Configuration& c, double phi, bool stabilize, ProtocolContext& ctx) {
    ctx.model.neighbor_list().build(c);  // each step a pure function of its start state
    c.set_packing_fraction(phi);
    BoxDofs dofs;
    dofs.shear = stabilize;
    FireResult r = minimize(c, ctx.model, ctx.fire, ctx.newton, dofs, ctx.control);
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

    // Returns false when stopped.
    bool go(Configuration& c, double phi, bool compressing, double planned_fraction) {
        const FireResult r = prepare_at_phi(c, phi, p.stabilize, ctx);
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
        if (p.checkpoint_every > 0 && p.on_checkpoint && step % p.checkpoint_every == 0) {
            state.iterations = res.iterations;
            state.curve = res.curve;
            ctx.model.neighbor_list().build(c);  // wraps c: the checkpoint holds the exact state
            p.on_checkpoint(c, state);
        }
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
};

// Decompression leg shared by train() and find_phi_j(): from c (jammed) down until U < u_jam.
void decompress(Configuration& c, const TrainingParams& p, Stepper& st, double phi_top,
                TrainingResult& res) {
    double phi = st.state.phi > 0 ? st.state.phi : c.packing_fraction();
    double energy = res.curve.empty() ? INFINITY : res.curve.back().energy;
    st.state.phi_top = phi_top;
    const double total = phi_top - 0.84;
    while (true) {
        if (energy < p.u_jam) break;
        res.last_jammed = c;
        const double dphi = energy > p.u_fine ? p.dphi_down : p.dphi_fine;
        phi -= dphi;
        if (phi <= 0.05) throw ProtocolError("decompression reached phi = 0.05 without unjamming");
        const double frac =
            total > 0 ? std::clamp(0.5 + 0.5 * (phi_top - phi) / total, 0.0, 1.0) : -1;
        if (!st.go(c, phi, false, frac)) {
            res.stopped = true;
            return;
        }
        energy = res.curve.back().energy;
    }
    res.phi_j0 = c.packing_fraction();
    res.at_phi_j0 = c;
}

}  // namespace

TrainingResult train(Configuration& c, const TrainingParams& p, ProtocolContext& ctx) {
    throw_if_problems(p.problems(), "train");
    c.validate();
    TrainingResult res;
    Stepper st{p, ctx, res, p.resume.value_or(TrainingState{})};
    double phi = c.packing_fraction();
    if (p.resume) {
        res.curve = p.resume->curve;
        res.iterations = p.resume->iterations;
        if (res.curve.empty()) throw InputError("train: the resume state has no recorded steps");
        phi = p.resume->phi;
    } else {
        // Relax the start state first (the random start is full of overlaps).
        st.state.phi0 = phi;
        if (!st.go(c, phi, true, 0.0)) {
            res.stopped = true;
            return res;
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
                return res;
            }
        }
    } else {
        phi = st.state.phi_top;
    }
    if (res.curve.back().energy < p.u_jam) {
        // Never jammed: phi_J0 lies above phi_max and the decompression rule cannot find it.
        res.phi_j0 = NAN;
        res.at_phi_j0 = c;
        res.failure = "not jammed at phi_max = " + std::to_string(p.phi_max) +
                      " (U < u_jam): phi_J0 is above the training depth; train deeper";
        res.steps = st.state.step;
        return res;
    }
    decompress(c, p, st, phi, res);
    res.steps = st.state.step;
    if (!res.stopped)
        ctx.emit(make_frame(c, ctx.model, "train", ctx.frame_counter++, st.state.step));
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
