// Mechanical training by quasi-static cyclic volume deformation, and the jamming density phi_J0
// (paper, Sec. III A and Fig. 1): from a random start at phi_start, compress in dphi_up steps up
// to phi_max, then decompress in dphi_down steps while U > u_fine and dphi_fine steps below;
// phi_J0 is the first phi with U < u_jam. Every step is an affine rescale followed by a
// (by default shear-stabilised) FIRE minimisation. U is the energy per particle.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/protocols/protocol.hpp"

namespace jam {

struct TrainingPoint {  // one relaxed state along the cycle
    double phi, energy, pressure, sigma_xy;
    long iterations;
    bool compressing;
};

// Where a training run is, for checkpoints: with the configuration at that point, enough to
// continue exactly (every step starts from a freshly built neighbour list, so the continuation
// is bit-for-bit the uninterrupted run).
struct TrainingState {
    long step = 0;  // relaxations done
    bool compressing = true;
    long k = 0;          // compression steps done: phi = phi0 + k dphi_up
    double phi0 = 0;     // the start packing fraction
    double phi = 0;      // packing fraction of the configuration
    double phi_top = 0;  // where the compression ended (decompressing)
    long iterations = 0;     // FIRE iterations so far
    long newton_solves = 0;  // Newton solves so far
    std::vector<TrainingPoint> curve;  // U(phi) so far
};

struct TrainingParams {
    double phi_max = 1.2;  // training depth
    double dphi_up = 1e-4;
    double dphi_down = 1e-4;
    double dphi_fine = 1e-6;
    double u_fine = 1e-8;                 // switch to fine steps below this energy per particle
    double u_jam = 1e-16;                 // phi_J0: first phi on the way down with U below this
    bool stabilize = true;                // shear-stabilised relaxations (Dagois-Bohy et al. 2012)
    int frame_every = 0;                  // emit a frame every k steps (0: only the end points)
    std::optional<TrainingState> resume;  // continue from a checkpoint (c is its configuration)
    long checkpoint_every = 0;            // call on_checkpoint every k steps (0: never)
    std::function<void(const Configuration&, const TrainingState&)> on_checkpoint;
    std::vector<std::string> problems() const;
};

struct TrainingResult {
    double phi_j0 = 0;                 // NaN if the packing never jammed up to phi_max
    Configuration at_phi_j0;           // the first unjammed state (U < u_jam)
    Configuration last_jammed;         // the last state with U >= u_jam, just above phi_J0
    std::vector<TrainingPoint> curve;  // U(phi) along the cycle (Fig. 1a)
    long steps = 0;
    long iterations = 0;     // FIRE iterations
    long newton_solves = 0;  // Newton solves (a resumed run: since the original start)
    bool stopped = false;    // the user stopped it; phi_j0 is then 0
    std::string failure;     // a minimisation that did not converge (empty if none)
};

// c: the start configuration (typically random_packing at phi = 0.8395); ends at phi_J0.
TrainingResult train(Configuration& c, const TrainingParams& p, ProtocolContext& ctx);

// The jamming density of an already trained (or any) state by the same decompression rule,
// without the compression leg (the console's `jam`). c must be jammed (U >= u_jam) at start.
TrainingResult find_phi_j(Configuration& c, const TrainingParams& p, ProtocolContext& ctx);

// Brings c affinely to phi and relaxes it (shear-stabilised if `stabilize`): the state at
// phi_J0 + dphi of the paper. Returns the minimiser result.
MinimizeResult prepare_at_phi(Configuration& c, double phi, bool stabilize, ProtocolContext& ctx);

}  // namespace jam
