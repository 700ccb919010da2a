// The Newton finish's parameters (engine/newton.hpp), apart so that the minimiser's settings
// (MinimizeSettings, engine/fire.hpp) can hold them.
#pragma once

#include <string>
#include <vector>

namespace jam {

struct NewtonParams {
    // On by default (every protocol, the console's `set minimizer`, sweeps). Measured step by
    // step from FIRE alone's own step starts (bench/bench_aqs_budget, N = 1156, phi_MAX = 1.2):
    // at phi_J0 + 1e-3 the finish reaches FIRE alone's minimum on 150 of 150 AQS steps (sigma_xy
    // within 1e-9 of max(P, |sigma_xy|)) in 0.76x its CPU time, at phi_J0 + 1e-4 within 1e-6 on
    // 150 of 150 in 0.84x; FIRE alone itself lands on another minimum at one of those steps when
    // its start is perturbed at round-off. false: FIRE alone, exactly minimize_fire (console:
    // `set minimizer fire`).
    bool enabled = true;
    static NewtonParams on() {
        NewtonParams p;
        p.enabled = true;
        return p;
    }
    static NewtonParams off() {
        NewtonParams p;
        p.enabled = false;
        return p;
    }
    // Hand-over: mean |f_j| < switch_tol * mean contact force. Chosen on AQS at phi = 0.90,
    // N = 1156, dgamma = 1e-3 against FIRE alone (test_newton's slow test): 1e-4 parted from
    // FIRE's minimum at 5 of 200 steps, 1e-5 at 1 of 600, 1e-6 at none of 600 (issue 10).
    double switch_tol = 1e-6;
    int max_solves = 30;         // Newton iterations per finish before going back to FIRE
    double max_step = 0.05;      // largest particle displacement of a Newton step (sigma_S)
    double max_box_step = 1e-2;  // largest box strain or relative box-length change of a step
    int line_search = 4;         // trials of the backtracking line search (1, 1/2, 1/4, ...)
    // Chord steps: later Newton iterations of a finish reuse the factorisation of its first
    // (the Hessian changes little over a finish) while each cuts |F| by at least this factor;
    // a slower one, a changed contact count or a failed line search refactorises at the current
    // state.
    double chord_rate = 0.25;
    int max_fallbacks = 2;  // Newton finishes abandoned before FIRE alone finishes
    std::vector<std::string> problems() const;
};

}  // namespace jam
