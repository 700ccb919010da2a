#include "engine/protocols/aqs_shear.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "engine/errors.hpp"
#include "engine/measure.hpp"

namespace jam {

std::vector<std::string> ShearSchedule::problems() const {
    std::vector<std::string> out;
    if (amplitude > 0) {
        if (cycles < 1) out.push_back("cycles must be >= 1");
        const double d = fixed_dgamma.value_or(dgamma_max);
        if (!(d > 0 && d <= amplitude)) out.push_back("dgamma must be in (0, amplitude]");
        return out;
    }
    if (!(gamma_max > 0))
        out.push_back("shear target strain must be positive (got " + std::to_string(gamma_max) +
                      ")");
    if (fixed_dgamma) {
        if (!(*fixed_dgamma > 0))
            out.push_back("dgamma must be positive");
        else if (gamma_max / *fixed_dgamma > 1e8)
            out.push_back("more than 1e8 steps: increase dgamma");
        return out;
    }
    if (!(dgamma_first > 0)) out.push_back("dgamma_first must be positive");
    if (!(gamma_switch >= dgamma_first)) out.push_back("gamma_switch must be >= dgamma_first");
    if (!(dgamma_max > 0)) out.push_back("dgamma_max must be positive");
    if (per_decade < 1) out.push_back("per_decade must be >= 1");
    if (gamma_max / std::max(dgamma_max, 1e-300) > 1e8) out.push_back("more than 1e8 steps");
    return out;
}

std::vector<double> ShearSchedule::increments() const {
    std::vector<double> inc;
    if (amplitude > 0) {
        const double d = fixed_dgamma.value_or(dgamma_max);
        const long quarter = std::max(1L, std::lround(amplitude / d));
        const double step = amplitude / quarter;
        for (int c = 0; c < cycles; ++c) {
            for (long k = 0; k < quarter; ++k) inc.push_back(step);
            for (long k = 0; k < 2 * quarter; ++k) inc.push_back(-step);
            for (long k = 0; k < quarter; ++k) inc.push_back(step);
        }
        return inc;
    }
    double g = 0;
    if (fixed_dgamma) {
        const long n = std::lround(std::ceil(gamma_max / *fixed_dgamma - 1e-9));
        for (long k = 1; k <= n; ++k) {
            const double next = std::min(gamma_max, k * *fixed_dgamma);
            inc.push_back(next - g);
            g = next;
        }
        return inc;
    }
    // Log-spaced strain points dgamma_first * 10^(k/per_decade) up to gamma_switch.
    for (long k = 0;; ++k) {
        const double next = dgamma_first * std::pow(10.0, double(k) / per_decade);
        if (next > gamma_switch * (1 + 1e-12) || next > gamma_max * (1 + 1e-12)) break;
        inc.push_back(next - g);
        g = next;
    }
    // Then constant steps, landing exactly on multiples of dgamma_max.
    const long k0 = std::lround(std::floor(g / dgamma_max + 1e-9)) + 1;
    const long k1 = std::lround(std::ceil(gamma_max / dgamma_max - 1e-9));
    for (long k = k0; k <= k1; ++k) {
        const double next = std::min(gamma_max, k * dgamma_max);
        if (next > g) inc.push_back(next - g);
        g = next;
    }
    return inc;
}

std::vector<std::string> ShearParams::problems() const {
    std::vector<std::string> out = schedule.problems();
    if (pressure && !(*pressure > 0)) out.push_back("pressure must be positive");
    if (frame_every < 0) out.push_back("frame_every must be >= 0");
    if (start_step < 0) out.push_back("start_step must be >= 0");
    if (checkpoint_every < 0) out.push_back("checkpoint_every must be >= 0");
    return out;
}

double ShearResult::g_slope() const {
    if (records.size() < 2 || records[1].dgamma == 0) return 0;
    return (records[1].sigma_xy - records[0].sigma_xy) / records[1].dgamma;
}

double ShearResult::yield_stress(double gamma_from) const {
    if (records.empty()) return 0;
    const double g0 = records.front().gamma;
    double sum = 0;
    long n = 0;
    for (const ShearRecord& r : records)
        if (r.gamma - g0 > gamma_from) {
            sum += r.sigma_xy;
            ++n;
        }
    return n ? sum / n : 0;
}

namespace {

std::set<std::pair<int, int>> contact_set(const ContactList& cl) {
    std::set<std::pair<int, int>> s;
    for (const Contact& k : cl) s.insert({k.i, k.j});
    return s;
}

}  // namespace

ShearResult shear(Configuration& c, const ShearParams& p, ProtocolContext& ctx) {
    throw_if_problems(p.problems(), "shear");
    c.validate();
    ShearResult res;
    BoxDofs dofs;
    dofs.pressure = p.pressure;
    const std::vector<double> inc = p.schedule.increments();
    const std::string name =
        p.pressure ? "npshear" : (p.schedule.amplitude > 0 ? "cyclic" : "shear");

    if (p.start_step > static_cast<long>(inc.size()))
        throw InputError("shear: resume step " + std::to_string(p.start_step) +
                         " is past the end (" + std::to_string(inc.size()) + " steps)");
    // The start state, relaxed at the current strain so record 0 is a true minimum (a resumed
    // run starts from a checkpointed minimum and is not touched).
    ctx.model.neighbor_list().build(c);
    MinimizeResult r0;
    if (p.start_step == 0) {
        r0 = minimize(c, ctx.model, ctx.minimizer(dofs));
    } else {
        r0.reason = StopReason::Converged;
    }
    auto first = build_frame(c, ctx.model, name, ctx.frame_counter++, p.start_step, &r0);
    // The applied strain counts from the state the (fresh) run started at; a resumed run's
    // checkpointed state is already start_step increments past it.
    double applied_before = 0;
    for (long k = 0; k < p.start_step; ++k) applied_before += inc[static_cast<size_t>(k)];
    const double origin = c.box.strain() - applied_before;
    first->strain_origin = origin;
    res.strain_origin = origin;
    FramePtr prev = first;
    res.records.push_back(record_of(*prev, 0.0, p.start_step));
    if (p.start_step == 0) ctx.emit(prev);
    auto prev_set = contact_set(prev->contacts);
    // The last completed step, for the checkpoint written when the run ends or is stopped (a
    // stop lands mid-relaxation: the live configuration is not a resumable state). A fresh run
    // counts its relaxed start state as step 0.
    std::optional<Configuration> done;
    long done_step = p.start_step, done_frames = ctx.frame_counter;
    long checkpointed = p.start_step > 0 ? p.start_step : -1;
    if (p.on_checkpoint && p.start_step == 0) done = c;
    if (p.on_step && p.start_step == 0) p.on_step(c, 0, 0.0);
    auto write_checkpoint = [&] {
        if (!done || done_step == checkpointed) return;
        ctx.model.neighbor_list().build(*done);  // wraps: the checkpoint holds the exact state
        p.on_checkpoint(*done, done_step, done_frames);
        checkpointed = done_step;
    };

    for (size_t k = static_cast<size_t>(p.start_step); k < inc.size(); ++k) {
        if (ctx.stop_requested()) {
            res.stopped = true;
            break;
        }
        const long step = static_cast<long>(k) + 1;
        ctx.model.neighbor_list().build(c);  // each step a pure function of its start state
        c.box.shear_affine(c.positions, inc[k]);
        const MinimizeResult r = minimize(c, ctx.model, ctx.minimizer(dofs));
        if (r.reason == StopReason::Stopped) {
            res.stopped = true;
            break;
        }
        if (r.reason == StopReason::NonFinite)
            throw ProtocolError("shear step " + std::to_string(step) +
                                " produced non-finite forces");
        if (!r.converged() && res.failure.empty())
            res.failure = "step " + std::to_string(step) + ": " + to_string(r.reason);
        auto fr = build_frame(c, ctx.model, name, 0, step, &r);
        fr->obs.dgamma = inc[k];
        fr->strain_origin = origin;
        const auto now = contact_set(fr->contacts);
        for (const auto& pr : now) fr->obs.contacts_made += !prev_set.count(pr);
        for (const auto& pr : prev_set) fr->obs.contacts_broken += !now.count(pr);
        // Plastic event: the stress moves against the strain increment by more than the
        // tolerance (an elastic branch has d sigma_xy / d gamma > 0). Below p_floor the packing
        // is unjammed and the stress is noise, not a yielding event.
        const double scale = std::max(fr->obs.pressure, std::abs(fr->obs.sigma_xy));
        const double dsig = (fr->obs.sigma_xy - prev->obs.sigma_xy) * (inc[k] > 0 ? 1 : -1);
        fr->obs.plastic = scale > p.plastic_floor && dsig < -p.plastic_drop * scale;
        res.records.push_back(record_of(*fr, inc[k], step));
        const bool emit = p.frame_every > 0 && (step % p.frame_every == 0 || k + 1 == inc.size());
        if (emit) {
            fr->index = ctx.frame_counter++;
            ctx.emit(fr);
        }
        prev_set = now;
        prev = fr;
        if (p.on_checkpoint) {
            done = c;
            done_step = step;
            done_frames = ctx.frame_counter;
        }
        if (p.on_step) p.on_step(c, step, fr->obs.gamma - origin);
        if (p.checkpoint_every > 0 && p.on_checkpoint && step % p.checkpoint_every == 0)
            write_checkpoint();
        {  // every step: a paused run's status names the step its last frame shows
            char buf[200];
            // The stresses first: a narrow status line cuts the message from its end.
            std::snprintf(buf, sizeof buf, "sigma_xy = %.3e  P = %.3e  strain = %.4e  Z = %.2f",
                          fr->obs.sigma_xy, fr->obs.pressure, fr->obs.gamma - origin, fr->obs.z);
            ctx.report({name, step, double(step) / inc.size(), buf});
        }
    }
    // However the run ended (finished or stopped), its last completed step is checkpointed, so
    // a run shorter than checkpoint_every, or one stopped by `stop` or Ctrl-C, can be continued.
    write_checkpoint();
    return res;
}

}  // namespace jam
