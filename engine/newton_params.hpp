// The Newton finish's parameters (engine/newton.hpp), apart so that the minimiser's settings
// (MinimizeSettings, engine/fire.hpp) can hold them.
#pragma once

#include <string>
#include <vector>

namespace jam {

struct NewtonParams {
    // On by default (every protocol, the console's `set minimizer`, sweeps): near jamming it
    // reaches FIRE alone's minimum from the same AQS step starts in less CPU time
    // (bench/bench_aqs_budget prints both, and on how many steps each parts from FIRE alone's
    // minimum beside a control of FIRE alone from a start perturbed at round-off). false: FIRE
    // alone, exactly minimize_fire (console: `set minimizer fire`).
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
    // Hand-over: mean |f_j| < switch_tol * mean contact force. The loosest power of ten at
    // which AQS at phi = 0.90, N = 1156, dgamma = 1e-3 ends on FIRE alone's minimum at every step
    // (Newton.SlowSameAqsStressSeriesN1156 in tests/engine/test_newton.cpp checks it; looser
    // tolerances part from it at some steps: bench/bench_aqs_budget --switch counts them).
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
