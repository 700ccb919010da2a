// The minimiser every protocol uses: FIRE, then a Newton finish (DESIGN.md, "Newton finish").
//
// FIRE (fire.hpp) runs until the hand-over test (minimize_fire_handover: mean |f_j| below
// switch_tol times the mean contact force, box residuals below switch_tol times P), so FIRE's
// dynamics choose the basin; Newton then lands on that basin's minimum in a few solves, where
// FIRE would spend most of its iterations on the last decades of force. A Newton iteration
// assembles the Hessian on the current contact network (hessian.hpp: rattlers out, one disk
// pinned, the box dofs as a bordered block; rattlers still in contact enter with the normal
// Gauss-Newton block of their contacts), factorises the particle block with Eigen's
// SimplicialLDLT (dofs in a minimum-degree order of the contact graph, computed once per finish;
// the symbolic analysis is kept while the pattern is unchanged), solves the bordered system
// through the Schur complement of the box block, removes the net translation (FIRE keeps the
// centre of mass), and takes the step with a backtracking line search.
//
// Back to FIRE when the particle block or the Schur complement is not positive definite, no
// trial of the line search lowers the energy (within round-off) together with |F| (a trial that
// makes or breaks a contact may raise |F|: the next iteration solves on the new network), a
// particle would move by more than max_step or the box by more than max_box_step, or max_solves
// is reached. Going back restores FIRE's state at the hand-over exactly (velocities, time step,
// counters, configuration and neighbour list), so FIRE continues as if never interrupted, with
// a 100x tighter hand-over; after max_fallbacks returns FIRE alone finishes. The stop rule is
// FIRE's (mean |f_j| < ftol and the box tolerances, on a fresh force evaluation) plus a
// positive-definite Hessian (without the rattler blocks) factorised at the final state; if that
// fails, FIRE's hand-over state is restored and FIRE alone finishes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/fire.hpp"

namespace jam {

// What the Newton finish may keep from one minimisation of a system to the next (an AQS run's
// steps): the fill-reducing dof order of the last contact graph and the symbolic analyses of the
// last matrix patterns. Reusing them does not change a result by a bit (the order is a function
// of the contact graph, the numeric factorisation of the matrix and the order), so a run that
// keeps a cache and one resumed with an empty cache end on the same bits. A copy is empty.
class NewtonCache {
  public:
    NewtonCache();
    ~NewtonCache();
    NewtonCache(const NewtonCache&);
    NewtonCache& operator=(const NewtonCache&);
    NewtonCache(NewtonCache&&) noexcept;
    NewtonCache& operator=(NewtonCache&&) noexcept;
    struct Impl;
    Impl& impl() { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

// "fire+newton" or "fire": what run files and checkpoints record.
std::string minimizer_name(const NewtonParams& p);

// Minimises c (positions and the box dofs of settings.box) with FIRE alone
// (settings.newton.enabled false: exactly minimize_fire) or FIRE then Newton. The result's
// iterations are FIRE iterations; newton_stats counts the Newton work.
MinimizeResult minimize(Configuration& c, EnergyModel& model, const MinimizeSettings& settings);

// Is the Hessian of c (rattlers out, one disk pinned, with the box dofs of `box`) positive
// definite? Empty backbone: false.
bool hessian_positive_definite(const Configuration& c, EnergyModel& model, const BoxDofs& box = {});

}  // namespace jam
