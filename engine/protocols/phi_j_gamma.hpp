// The jamming density of a sheared state, phi_J(gamma) (paper, Fig. 5a).
// - find_phi_j_fixed_strain: starting from a state at fixed box strain, change phi in dphi steps
//   (decompress if jammed, compress first if not), refining with fine steps near the
//   transition, until the energy per particle falls below u_jam (decompression.hpp, the rule
//   training uses for phi_J0). Relaxations keep the strain fixed (no shear stabilisation: that
//   would erase the shear history being measured).
// - phi_j_along_shear: the paper's protocol: AQS shear of one state (by shear(), on its
//   schedule), probing phi_J at each requested applied strain on a copy of the sheared state.
#pragma once

#include <string>
#include <vector>

#include "engine/protocols/aqs_shear.hpp"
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

struct PhiJGammaParams {
    std::vector<double> strains;  // applied strains to probe at (any order; 0 allowed)
    ShearSchedule schedule;       // the shear between them (gamma_max and amplitude are set)
    PhiJParams probe;
    std::vector<std::string> problems() const;
};

struct PhiJGammaPoint {
    double strain = 0;  // applied strain of the probed state
    double phi_j = 0;   // NaN where the probe found no transition inside its window
    long steps = 0;     // relaxations of the probe
};

struct PhiJGammaResult {
    std::vector<PhiJGammaPoint> points;  // in increasing strain
    bool stopped = false;
    std::string failure;  // the shear's first non-converged step, if any
};

// Shears c (relaxed first, as shear() does) to the largest strain, probing on the way; c ends
// as the sheared state. Frames go to ctx's sinks as shear() emits them (frame_every = 0: none).
PhiJGammaResult phi_j_along_shear(Configuration& c, const PhiJGammaParams& p,
                                  ProtocolContext& ctx);

}  // namespace jam
