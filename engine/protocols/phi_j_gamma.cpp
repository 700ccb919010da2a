#include "engine/protocols/phi_j_gamma.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"
#include "engine/measure.hpp"
#include "engine/protocols/decompression.hpp"

namespace jam {

std::vector<std::string> PhiJParams::problems() const {
    std::vector<std::string> out;
    if (!(dphi > 0)) out.push_back("dphi must be positive");
    if (!(dphi_fine > 0 && dphi_fine <= dphi)) out.push_back("dphi_fine must be in (0, dphi]");
    if (!(u_jam > 0 && u_fine >= u_jam)) out.push_back("need 0 < u_jam <= u_fine");
    if (!(phi_min < phi_max)) out.push_back("phi_min must be below phi_max");
    return out;
}

PhiJResult find_phi_j_fixed_strain(Configuration& c, const PhiJParams& p, ProtocolContext& ctx) {
    throw_if_problems(p.problems(), "phij");
    c.validate();
    PhiJResult res;
    // Relaxes at phi with the strain fixed; U per particle, or nullopt when stopped.
    auto relax = [&](double phi) -> std::optional<double> {
        c.set_packing_fraction(phi);
        const MinimizeResult r = minimize(c, ctx.model, ctx.minimizer());
        ++res.steps;
        if (r.reason == StopReason::NonFinite)
            throw ProtocolError("phij: non-finite forces at phi = " + std::to_string(phi));
        if (r.reason == StopReason::Stopped) {
            res.stopped = true;
            return std::nullopt;
        }
        if (res.steps % 20 == 0)
            ctx.report({"phij", res.steps, -1, "phi = " + std::to_string(phi)});
        return r.energy / c.size();
    };
    double phi = c.packing_fraction();
    std::optional<double> u = relax(phi);
    if (!u) return res;
    if (*u < p.u_jam) {
        // Unjammed: compress in coarse steps until jammed, then approach from above with the
        // decompression rule, so phi_J is always defined the same way.
        while (*u < p.u_jam) {
            phi += p.dphi;
            if (phi > p.phi_max) return res;
            u = relax(phi);
            if (!u) return res;
        }
    }
    DecompressionRule rule;
    rule.dphi = p.dphi;
    rule.dphi_fine = p.dphi_fine;
    rule.u_fine = p.u_fine;
    rule.u_jam = p.u_jam;
    rule.phi_floor = p.phi_min;
    const DecompressionEnd end = decompress_until_unjammed(phi, *u, rule, relax);
    if (end.how != Decompression::Unjammed) return res;
    res.phi_j = end.phi;
    res.found = true;
    return res;
}

std::vector<std::string> PhiJGammaParams::problems() const {
    std::vector<std::string> out = probe.problems();
    if (strains.empty()) out.push_back("at least one strain is needed");
    for (double g : strains)
        if (!(g >= 0 && std::isfinite(g))) out.push_back("strains must be finite and >= 0");
    return out;
}

PhiJGammaResult phi_j_along_shear(Configuration& c, const PhiJGammaParams& p,
                                  ProtocolContext& ctx) {
    throw_if_problems(p.problems(), "phi_J(gamma)");
    std::vector<double> targets = p.strains;
    std::sort(targets.begin(), targets.end());
    PhiJGammaResult res;
    size_t next = 0;
    // Probes every target the run has reached (a copy of the state: the run goes on from it).
    auto probe_reached = [&](const Configuration& at, double strain) {
        while (next < targets.size() && strain >= targets[next] * (1 - 1e-9)) {
            Configuration probe = at;
            const PhiJResult pj = find_phi_j_fixed_strain(probe, p.probe, ctx);
            if (pj.stopped) {
                res.stopped = true;
                return;
            }
            res.points.push_back({strain, pj.found ? pj.phi_j : NAN, pj.steps});
            ++next;
        }
    };
    ShearParams sp;
    sp.schedule = p.schedule;
    sp.schedule.amplitude = 0;
    sp.schedule.gamma_max = targets.back();
    sp.frame_every = 0;
    if (targets.back() > 0) {
        sp.on_step = [&](const Configuration& at, long, double strain) {
            if (!res.stopped) probe_reached(at, strain);
        };
        const ShearResult sr = shear(c, sp, ctx);
        res.stopped = res.stopped || sr.stopped;
        res.failure = sr.failure;
    } else {
        probe_reached(c, 0.0);  // only gamma = 0: no shear
    }
    return res;
}

}  // namespace jam
