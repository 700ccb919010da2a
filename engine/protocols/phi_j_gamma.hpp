// The jamming density of a sheared state, phi_J(gamma) (paper, Fig. 5a): starting from a state
// at phi_start (0.843) at fixed box strain, change phi in dphi steps (decompress if jammed,
// compress if not), refining with fine steps near the transition, until the energy per particle
// crosses u_jam. Relaxations keep the strain fixed (no shear stabilisation: that would erase the
// shear history being measured).
#pragma once

#include "engine/protocols/protocol.hpp"

namespace jam {

struct PhiJParams {
    double dphi = 1e-4;
    double dphi_fine = 1e-6;
    double u_fine = 1e-8;
    double u_jam = 1e-16;
    double phi_min = 0.80, phi_max = 0.90;  // give up outside this window
    std::vector<std::string> problems() const;
};

struct PhiJResult {
    double phi_j = 0;
    long steps = 0;
    bool found = false;
    bool stopped = false;
};

PhiJResult find_phi_j_fixed_strain(Configuration& c, const PhiJParams& p, ProtocolContext& ctx);

}  // namespace jam
