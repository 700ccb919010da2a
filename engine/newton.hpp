// The minimiser every protocol uses: FIRE, then a Newton finish (DESIGN.md, "Newton finish").
//
// FIRE (fire.hpp) runs until the hand-over test (minimize_fire_handover: mean |f_j| below
// switch_tol times the mean contact force, box residuals below switch_tol times P), so FIRE's
// dynamics choose the basin; Newton then lands on that basin's minimum in a few solves, where
// FIRE would spend most of its iterations on the last decades of force. A Newton iteration
// assembles the Hessian on the current contact network (hessian.hpp: rattlers out, one disk
// pinned, the box dofs as a bordered block), factorises the particle block with Eigen's
// SimplicialLDLT (AMD ordering; the symbolic analysis is kept while the network is unchanged),
// solves the bordered system through the Schur complement of the box block, moves rattlers in
// contact by a Gauss-Newton step on their own contacts, and takes the step with a backtracking
// line search. It goes back to FIRE (continuing from the last accepted state, with a 100x
// tighter hand-over) when the particle block or the Schur complement is not positive definite,
// no trial of the line search lowers both the energy (within round-off) and |F|, a particle
// would move by more than max_step, or max_solves is reached; after max_fallbacks such returns
// FIRE alone finishes. The stop rule is FIRE's (mean |f_j| < ftol and the box tolerances, on a
// fresh force evaluation), and the Hessian at the final state must be positive definite; if it
// is not, the state saved at the hand-over is restored and FIRE alone finishes from there.
#pragma once

#include <string>
#include <vector>

#include "engine/fire.hpp"

namespace jam {

struct NewtonParams {
    bool enabled = true;       // false: FIRE alone, exactly minimize_fire (console: minimizer=fire)
    double switch_tol = 1e-5;  // hand-over: mean |f_j| < switch_tol * mean contact force
    int max_solves = 30;       // Newton iterations per finish before going back to FIRE
    double max_step = 0.05;    // largest particle displacement of a Newton step (sigma_S)
    double max_box_step = 1e-2;  // largest box strain or relative box-length change of a step
    int line_search = 4;         // trials of the backtracking line search (1, 1/2, 1/4, ...)
    int max_fallbacks = 2;       // Newton finishes abandoned before FIRE alone finishes
    std::vector<std::string> problems() const;
};

// "fire+newton" or "fire": what run files and checkpoints record.
std::string minimizer_name(const NewtonParams& p);

// Minimises c (positions and the box dofs) with FIRE alone or FIRE then Newton. The result's
// iterations are FIRE iterations; newton_stats counts the Newton work.
FireResult minimize(Configuration& c, EnergyModel& model, const FireParams& fire,
                    const NewtonParams& newton, const BoxDofs& box = {},
                    const RunControl* control = nullptr, const FireObserver& observer = {},
                    long observe_every = 10000);

// Is the Hessian of c (rattlers out, one disk pinned, with the box dofs of `box`) positive
// definite? Empty backbone: false.
bool hessian_positive_definite(Configuration& c, EnergyModel& model, const BoxDofs& box = {});

}  // namespace jam
