// FIRE energy minimisation.
// - FIRE 2.0 (default): Guenole et al., Comput. Mater. Sci. 175, 109584 (2020): semi-implicit
//   Euler, velocity mixing after the velocity update, N_delay steps before dt grows, dt_min, a
//   half step back when the power P = F.v turns non-positive, and a per-step displacement cap.
// - Bitzek FIRE: Bitzek et al., PRL 97, 170201 (2006): mixing before the step, no half step
//   back, no dt_min.
// Optional box degrees of freedom take part like particles (unit mass, their velocity mixed,
// their power added, zeroed on a reset):
// - shear stabilisation (Dagois-Bohy et al., PRL 109, 095703 (2012)): coordinate u = gamma L_y
//   (the displacement of the top edge, a length), force -dU/du = -L_x sigma_xy; a change of u
//   moves particles affinely. Removes residual shear stress.
// - constant pressure P0: coordinate L_x (isotropic scaling), minimising H = U + P0 A; force
//   -dH/dL_x = (2A/L_x)(P - P0).
// Convergence: mean |f_j| < ftol (paper: 1e-14; or |F|_2 < ftol, see ForceNorm) and, per box
// dof, |sigma_xy| < box_tol and |P - P0| < box_tol.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"
#include "engine/newton_params.hpp"
#include "engine/run_control.hpp"

namespace jam {

enum class StopReason { Converged, MaxIterations, Stalled, NonFinite, Stopped };
const char* to_string(StopReason r);

enum class FireVariant { Fire2, Bitzek };

// How a FIRE 2.0 step is taken.
// - Jamscope (default; the project's tests and stored reproduction data depend on its bits):
//   mixing with |v| after the velocity update, alpha shrunk before it is used, dt = max(dt f_dec,
//   dt_min), forces after a half step back taken from before it, the displacement cap scales the
//   step dt v to a Euclidean length max_step per particle, mixing guarded by |F|^2 > 1e-300.
// - Lammps: LAMMPS `min_style fire` (src/min_fire.cpp, Guenole and Bitzek's FIRE 2.0 in LAMMPS
//   29 Sep 2021, Debian 12's 20220106) with integrator eulerimplicit, halfstepback yes:
//   * mixing v <- (1 - alpha) v + alpha |v| F/|F| with |v| and alpha from before this step's
//     velocity update and dt growth (scale1, scale2), no mixing term when |F|^2 <= 1e-20
//     (the (1 - alpha) damping stays), no mixing on a reset step;
//   * on P = F.v <= 0: dt *= f_dec only if the result stays >= dt_min (else dt is kept), no
//     shrink during the first n_delay - 1 steps (initial_delay), half step back by dt/2 v with
//     the new dt, then v = 0 and the forces evaluated afresh at the stepped-back positions;
//   * dmax (= max_step): this step's dt_v = min(dt, max_step / v_max), v_max the largest
//     |component| of the velocity before the update (of dt F after a reset), and dt_v is used
//     for both the velocity and the position update (x += dt_v v); dt itself is not changed.
// Neither is a bug: both are FIRE 2.0, and they reach different minima from the same start
// (tests/engine/test_fire_lammps.cpp). Measured one at a time on LAMMPS' references, the mixing
// magnitude, the order of alpha's shrink and the dmax rule each change the minimum; the fresh
// forces after a half step back change the path (not the minimum there); LAMMPS' 1e-20 guard
// costs iterations at the end (bench/bench_fire --style lammps prints them); the dt_min and
// initial-delay rules did not act.
enum class FireStep { Jamscope, Lammps };

// The force measure `ftol` bounds. Mean: mean per-particle |f_j| (the paper's, 1e-14); Two: the
// 2-norm of the whole force vector (box forces included), LAMMPS' `min_modify norm two` default.
enum class ForceNorm { Mean, Two };

struct FireParams {
    FireVariant variant = FireVariant::Fire2;
    FireStep step = FireStep::Jamscope;  // FIRE 2.0 only (see FireStep)
    ForceNorm ftol_norm = ForceNorm::Mean;
    double ftol = 1e-14;     // force (eps/sigma_S, in ftol_norm) to stop at
    double box_tol = 1e-14;  // |sigma_xy| and |P - P0| (eps/sigma_S^2) with box dofs
    long max_iterations = 20'000'000;
    double dt = 0.05;             // initial time step (tuned, see bench/bench_fire)
    double dt_max_factor = 10.0;  // dt_max = factor * dt
    double dt_min_factor = 0.02;  // dt_min = factor * dt (FIRE 2.0 only)
    int n_delay = 20;             // steps with P > 0 before dt may grow
    double f_inc = 1.1;
    double f_dec = 0.5;
    double alpha0 = 0.25;
    double f_alpha = 0.99;
    int n_neg_max = 2000;         // consecutive P <= 0 steps before giving up (Stalled)
    bool initial_delay = true;    // FIRE 2.0: no dt shrink during the first n_delay steps
    double max_step = 0.1;        // displacement cap per particle and step (sigma_S)
    long stall_window = 500'000;  // iterations without a 1% improvement of |F| -> Stalled
    std::vector<std::string> problems() const;
    // The minimiser as the console names it and run files and checkpoints record it: "fire2"
    // (FIRE 2.0, jamscope's step), "lammps" (FIRE 2.0, LAMMPS' step) or "bitzek".
    std::string algorithm() const;
    // Sets variant and step from such a name; false (and no change) for another word.
    bool set_algorithm(const std::string& name);
    static const std::vector<std::string>& algorithms();

    // LAMMPS `min_style fire` with all its defaults (integrator eulerimplicit, dmax 0.1,
    // delaystep 20, dtgrow 1.1, dtshrink 0.5, alpha0 0.25, alphashrink 0.99, tmax 10, tmin 0.02,
    // halfstepback yes, initialdelay yes, vdfmax 2000) and `timestep` dt: the numbers are the
    // defaults above, the step is FireStep::Lammps. The stop rule stays mean |f_j| < ftol; set
    // ftol_norm = Two and ftol to LAMMPS' `minimize` ftol to stop where LAMMPS does (with etol 0;
    // LAMMPS also never stops before its first step, jamscope does on a converged start).
    static FireParams lammps() {
        FireParams p;
        p.step = FireStep::Lammps;
        return p;
    }
};

struct BoxDofs {
    bool shear = false;                // shear-stabilised (residual sigma_xy relaxed)
    std::optional<double> pressure{};  // constant pressure P0
};

// What a Newton finish (engine/newton.hpp) did; all zero for FIRE alone.
struct NewtonStats {
    long solves = 0;          // Newton linear systems solved (one per Newton iteration)
    long factorizations = 0;  // numeric factorisations, the final positive-definite check included
    long analyses = 0;        // symbolic analyses (a new contact network or rattler set)
    int fallbacks = 0;        // Newton finishes abandoned for FIRE (not positive definite, ...)
    double seconds = 0;       // wall time in assembly, factorisation and solves
    double factor_seconds = 0;  // of which numeric factorisation
};

// The result of a minimisation (FIRE alone, or FIRE then Newton).
struct MinimizeResult {
    StopReason reason = StopReason::MaxIterations;
    long iterations = 0;    // FIRE iterations
    double mean_force = 0;  // mean |f_j| at the end
    double energy = 0;      // U_tot at the end
    Mat2 stress = Mat2::Zero();
    long list_builds = 0;
    bool handed_over = false;  // minimize_fire_handover: stopped at the hand-over test
    bool newton = false;       // a Newton finish (newton.hpp) reached the minimum
    NewtonStats newton_stats;
    bool converged() const { return reason == StopReason::Converged; }
};

// Progress callback: (iteration, mean_force estimate, energy). Return false to stop.
using FireObserver = std::function<bool(long, double, double)>;

class NewtonCache;  // newton.hpp

// Everything a minimisation is given besides the configuration and the energy model. An
// aggregate: name what differs from the defaults, e.g. minimize_fire(c, model, {.fire = p,
// .box = {.shear = true}}).
struct MinimizeSettings {
    FireParams fire{};
    NewtonParams newton{};                // the Newton finish of minimize() (minimize_fire: unused)
    BoxDofs box{};                        // box degrees of freedom relaxed with the particles
    const RunControl* control = nullptr;  // pause / stop, polled every 256 iterations (may be null)
    FireObserver observer{};              // called every observe_every iterations (may be empty)
    long observe_every = 10000;
    // minimize(): what the Newton finish keeps from one minimisation to the next (may be null)
    NewtonCache* cache = nullptr;
};

// FIRE alone (settings.newton and settings.cache are not used).
MinimizeResult minimize_fire(Configuration& c, EnergyModel& model,
                             const MinimizeSettings& settings);

// FIRE that hands over to a finishing minimiser (newton.hpp). It runs exactly as minimize_fire
// and also stops, with reason Converged and handed_over set, once mean |f_j| < handover * f_c
// and, per box dof, |sigma_xy| < handover * P and |P - P0| < handover * P0, where
// f_c = 2 A P / (N_c <sigma>) is the virial estimate of the mean contact force (N_c contacts,
// <sigma> the mean diameter). No test while P <= 0 or there are no contacts (an unjammed state
// is left to FIRE). handover = 0 is minimize_fire.
//
// `state` (may be null) carries FIRE's dynamics between calls: a call given the state a previous
// call left, with c and the model (its neighbour list) as that call left them, continues
// exactly as the uninterrupted run would have (a Newton finish that gives up restores those and
// resumes FIRE, so FIRE, not the attempt, keeps choosing the basin).
struct FireState {
    bool started = false;
    VecX v;  // velocities of every dof
    double dt = 0, alpha = 0;
    long n_pos = 0, n_neg = 0;
    double best_f2 = 0;  // stall detection
    long best_at = 0;
    long it = 0;  // iterations so far (max_iterations counts them all)
    // A large system (N >= NeighborList::kSpatialOrderMin) is minimised with its particles
    // stored in cell order: the order (order[t], the particle stored at t) and the neighbour
    // list at the stop, so that a resumed run goes on in the same storage and list, exactly.
    std::vector<int> order;
    std::optional<NeighborList> list;
};
MinimizeResult minimize_fire_handover(Configuration& c, EnergyModel& model,
                                      const MinimizeSettings& settings, double handover,
                                      FireState* state);

}  // namespace jam
