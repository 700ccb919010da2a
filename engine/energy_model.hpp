// EnergyModel: configuration -> energy, forces, virial stress, contacts, in one pass over the
// Verlet pairs. It owns the neighbour list and its rebuild policy; the potential is a value.
#pragma once

#include <optional>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/contact.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/potentials.hpp"
#include "engine/thread_pool.hpp"

namespace jam {

struct ForceResult {
    double energy = 0;           // total potential energy U_tot
    Mat2 virial = Mat2::Zero();  // sum over contacts r^a r^b U'(r)/r  (= A sigma_ab)
    int n_contacts = 0;
};

class EnergyModel {
  public:
    explicit EnergyModel(Potential pot = Harmonic{}, double skin = 0.2) : pot_(pot), list_(skin) {}

    const Potential& potential() const { return pot_; }

    // Threads for the force pass of compute() and for the minimiser's per-dof loops (fire.cpp).
    // The work is cut into blocks that do not depend on the thread count, and every sum runs in
    // the serial pass's order, so the results are the same bits on any number of threads (and
    // the same as with one). Systems of fewer than min_particles particles run serially, where
    // starting the threads costs more than they give.
    static constexpr int kThreadMinParticles = 1024;
    void set_threads(int threads, int min_particles = kThreadMinParticles);
    int threads() const { return threads_; }
    // Whether a system of n particles is worked on by more than one thread.
    bool threaded(int n) const { return threads_ > 1 && n >= thread_min_; }
    // The model's threads (started on first use; a copied model starts its own).
    ThreadPool& pool() { return pool_.get(threads_); }
    NeighborList& neighbor_list() { return list_; }
    const NeighborList& neighbor_list() const { return list_; }

    // Two sides. The minimiser owns the configuration it moves: compute() updates the
    // neighbour list first, which may wrap c's positions (and so its images). Measurement only
    // reads: evaluate(), energy() and contacts() use the list as it is when it is fresh for c,
    // and otherwise rebuild it from a wrapped copy of c (forces, energy, stress and contacts do
    // not depend on which image a particle is stored at); c itself is never changed.

    // Energy, virial and forces (2 x N, written to `forces`; may be a Map into a larger vector).
    ForceResult compute(Configuration& c, Eigen::Ref<Positions> forces);
    // The same for a configuration that is only read, and the contact list (as contacts()
    // gives it) from the same pass.
    ForceResult evaluate(const Configuration& c, Eigen::Ref<Positions> forces,
                         ContactList& contacts);
    // Energy and virial only.
    ForceResult energy(const Configuration& c);
    // The contact list (i < j, ordered) with forces and overlaps.
    ContactList contacts(const Configuration& c);

  private:
    // c itself when the list is fresh for it; otherwise `copy`, wrapped, with the list built
    // on it.
    const Configuration& readable(const Configuration& c, std::optional<Configuration>& copy);
    ForceResult force_pass(const Configuration& c, Eigen::Ref<Positions> forces,
                           ContactList* contacts);
    template <class Pot, bool kForces>
    ForceResult pair_loop(const Pot& pot, const Configuration& c, double* f, ContactList* out);
    template <class Pot>
    ForceResult pair_loop_threaded(const Pot& pot, const Configuration& c, double* f);

    // Per-call work arrays of the pair loop (kept to avoid reallocation; not state).
    struct Scratch {
        std::vector<double> dx, dy, r2, inv_s, energy, fr;
        std::vector<int> j;
        std::vector<int> seg;  // contacts of particle i: [seg[i], seg[i + 1])
        void resize(size_t k, size_t n) {
            if (dx.size() < k) {
                for (auto* v : {&dx, &dy, &r2, &inv_s, &energy, &fr}) v->resize(k);
                j.resize(k);
            }
            if (seg.size() < n + 1) seg.resize(n + 1);
        }
    };

    // The threaded pass's arrays: per contact (stored from the first pair of its block on)
    // the separation, r^2, 1/s, energy and U'(r)/r; per pair the index of its contact (-1:
    // none); per particle the sum over its own pairs; per block its number of contacts and the
    // contact segments of its particles.
    struct Shared {
        std::vector<double> dx, dy, r2, inv_s, energy, fr, own;
        std::vector<int> contact_of, count, seg;
    };

    Potential pot_;
    NeighborList list_;
    Scratch scratch_;
    int threads_ = 1;
    int thread_min_ = kThreadMinParticles;
    Shared shared_;
    PoolSlot pool_;
};

// Stress tensor sigma = virial / A and the derived scalars.
inline Mat2 stress_from_virial(const Mat2& virial, double area) { return virial / area; }
inline double pressure_from_stress(const Mat2& s) { return -0.5 * (s(0, 0) + s(1, 1)); }

// Per-particle force magnitudes' mean (the paper's convergence measure).
double mean_force(const Eigen::Ref<const Positions>& forces);

}  // namespace jam
