// The paper's decompression rule, shared by training (phi_J0) and phi_J(gamma): from a jammed
// state, step phi down by dphi while U > u_fine and by dphi_fine below, relaxing at every step,
// until the energy per particle falls below u_jam; that phi is the jamming density.
#pragma once

#include <optional>

namespace jam {

struct DecompressionRule {
    double dphi = 1e-4;       // coarse step while U > u_fine
    double dphi_fine = 1e-6;  // fine step once U < u_fine
    double u_fine = 1e-8;     // energy per particle (eps) that starts the fine steps
    double u_jam = 1e-16;     // jammed while U >= u_jam
    double phi_floor = 0.05;  // give up below this packing fraction
};

enum class Decompression { Unjammed, Stopped, BelowFloor };

struct DecompressionEnd {
    Decompression how = Decompression::Unjammed;
    double phi = 0;  // where it ended (Unjammed: the first phi with U < u_jam)
};

// `phi` and `u` (energy per particle) describe the current, relaxed state. relax(phi) rescales
// to phi, relaxes and returns U per particle there, or nullopt when the user stopped it.
template <class Relax>
DecompressionEnd decompress_until_unjammed(double phi, double u, const DecompressionRule& rule,
                                           Relax&& relax) {
    while (u >= rule.u_jam) {
        phi -= u > rule.u_fine ? rule.dphi : rule.dphi_fine;
        if (phi <= rule.phi_floor) return {Decompression::BelowFloor, phi};
        const std::optional<double> next = relax(phi);
        if (!next) return {Decompression::Stopped, phi};
        u = *next;
    }
    return {Decompression::Unjammed, phi};
}

}  // namespace jam
