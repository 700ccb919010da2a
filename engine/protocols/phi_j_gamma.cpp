#include "engine/protocols/phi_j_gamma.hpp"

#include "engine/errors.hpp"
#include "engine/measure.hpp"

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
    auto relax = [&](double phi) -> double {
        c.set_packing_fraction(phi);
        const FireResult r = minimize(c, ctx.model, ctx.fire, ctx.newton, {}, ctx.control);
        ++res.steps;
        if (r.reason == StopReason::NonFinite)
            throw ProtocolError("phij: non-finite forces at phi = " + std::to_string(phi));
        if (r.reason == StopReason::Stopped) res.stopped = true;
        return r.energy / c.size();
    };
    double phi = c.packing_fraction();
    double u = relax(phi);
    if (res.stopped) return res;
    if (u >= p.u_jam) {
        // Jammed: decompress (coarse, then fine below u_fine) until U < u_jam.
        while (u >= p.u_jam) {
            phi -= u > p.u_fine ? p.dphi : p.dphi_fine;
            if (phi < p.phi_min) return res;
            u = relax(phi);
            if (res.stopped) return res;
            if (res.steps % 20 == 0)
                ctx.report({"phij", res.steps, -1, "phi = " + std::to_string(phi)});
        }
    } else {
        // Unjammed: compress in coarse steps until jammed, then step back and approach from
        // above with the decompression rule, so phi_J is always defined the same way.
        Configuration last_unjammed = c;
        while (u < p.u_jam) {
            last_unjammed = c;
            phi += p.dphi;
            if (phi > p.phi_max) return res;
            u = relax(phi);
            if (res.stopped) return res;
        }
        while (u >= p.u_jam) {
            phi -= u > p.u_fine ? p.dphi : p.dphi_fine;
            u = relax(phi);
            if (res.stopped) return res;
        }
    }
    res.phi_j = phi;
    res.found = true;
    return res;
}

}  // namespace jam
