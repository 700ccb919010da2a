// Athermal quasi-static simple shear (paper, Sec. III B, Eq. 2): each step applies the affine
// strain x += dgamma*y (through Box::shear_affine), relaxes with FIRE at fixed box strain (or at
// fixed pressure), and records the observables.
//
// The paper's schedule: while gamma < gamma_switch (1e-3) the strain points are log-spaced,
// gamma_n = dgamma_first * 10^(n / per_decade) (dgamma_first = 1e-7 or 1e-9), so dgamma grows
// log-spaced; then dgamma = dgamma_max (1e-3) up to gamma_max. G = sigma_xy/gamma at the first
// point (gamma = dgamma_first) is the paper's slope measurement.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/protocols/protocol.hpp"
#include "engine/protocols/shear_record.hpp"

namespace jam {

struct ShearSchedule {
    double gamma_max = 1.0;              // final accumulated strain (relative to the start)
    double dgamma_first = 1e-7;          // first strain point (paper: 1e-7 or 1e-9)
    double gamma_switch = 1e-3;          // end of the log-spaced part
    double dgamma_max = 1e-3;            // constant step afterwards
    int per_decade = 10;                 // log-spaced points per decade
    std::optional<double> fixed_dgamma;  // if set: constant steps of this size throughout
    // Cyclic (oscillatory) AQS: 0 -> +amplitude -> -amplitude -> 0, `cycles` times, in steps of
    // fixed_dgamma (or dgamma_max). amplitude > 0 selects cyclic shear.
    double amplitude = 0;
    int cycles = 1;
    std::vector<std::string> problems() const;
    // The strain increments of the whole run, in order (sign included for cyclic).
    std::vector<double> increments() const;
};

struct ShearParams {
    ShearSchedule schedule;
    std::optional<double> pressure;  // constant-pressure AQS at P0 (box area relaxed)
    double plastic_drop = 1e-3;      // a step is plastic if sigma_xy drops by more than this
                                     // fraction of max(P, |sigma_xy|)
    double plastic_floor = 1e-8;     // no events while max(P, |sigma_xy|) is below this (unjammed)
    int frame_every = 1;             // emit a frame every k steps (observables always recorded)
    // Resume: continue with increment number start_step (0 = a fresh run). The configuration
    // passed in must be the one checkpointed after step start_step; the start state is then not
    // re-relaxed and record 0 is that state.
    long start_step = 0;
    // Called after every `checkpoint_every` steps (0 = never) with the configuration, the
    // number of steps done and the index the next emitted frame will get (run files need
    // increasing indices across a resume); the console writes a checkpoint file from it.
    long checkpoint_every = 0;
    std::function<void(const Configuration&, long steps_done, long next_frame)> on_checkpoint;
    // Called after every completed step (and, for a fresh run, on the relaxed start state as
    // step 0) with the relaxed configuration and the applied strain of the run (what
    // phi_J(gamma) probes). May be empty.
    std::function<void(const Configuration&, long step, double strain)> on_step;
    std::vector<std::string> problems() const;
};

struct ShearResult {
    std::vector<ShearRecord> records;  // record 0 is the start state (gamma = gamma0)
    bool stopped = false;
    std::string failure;     // first non-converged step, if any
    double strain_origin = 0;  // box strain the run started from: applied = gamma - origin
    double g_slope() const;  // sigma_xy(first point) - sigma_xy(0) over dgamma_first
    double yield_stress(double gamma_from = 0.2) const;  // mean sigma_xy over gamma - gamma0 > from
};

// Shears c in place. Every step starts from a freshly built neighbour list, so a step is a pure
// function of the configuration at its start: a run resumed from a checkpoint ends bit for bit
// where the uninterrupted run ends.
ShearResult shear(Configuration& c, const ShearParams& p, ProtocolContext& ctx);

}  // namespace jam
