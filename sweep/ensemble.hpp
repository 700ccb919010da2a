// Ensembles: the paper's pipeline (random start -> training to phi_MAX -> phi_J0 -> states at
// phi_J0 + dphi -> static moduli -> optional AQS shear -> optional phi_J(gamma)) over
// seeds x phi_MAX x dphi, on a pool of threads. A replica's seed derives from (base seed, seed
// index) only, so a replica gives the same bits alone, threaded or under MPI, and every training
// depth starts from the same random configurations.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sweep/mean_error.hpp"
#include "sweep/paper.hpp"
#include "engine/model_params.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/phi_j_gamma.hpp"
#include "engine/protocols/training.hpp"

namespace jam::sweep {

struct ReplicaSpec;
struct ReplicaProgress;

struct SweepParams {
    RandomPackingParams packing;  // n, start phi (0.8395), composition; seed = base seed
    TrainingParams training;      // phi_max is overwritten per point
    FireParams fire;
    NewtonParams newton;  // the Newton finish of every relaxation (enabled: FIRE+Newton)
    ModelParams model;    // the pair model every replica uses (potential, eps, skin)
    std::vector<double> phi_maxes{1.2};
    std::vector<double> dphis{1e-3};  // states at phi_J0 + dphi (negative allowed)
    int seeds = 1;
    int first_seed = 0;           // seed indices first_seed .. first_seed + seeds - 1
    bool linear_response = true;  // G and K from the Hessian at each state
    bool do_shear = false;        // AQS shear of each state
    ShearParams shear;
    bool keep_shear_records = true;
    std::vector<double> phij_gammas;  // phi_J(gamma): shear the phi = phij_phi state to each
    double phij_phi = paper::kPhiJGammaPhi;  // gamma, then decompress (paper Fig. 5a)
    PhiJParams phij;
    // Constant-pressure AQS (paper Fig. 5b): the trained state relaxed at pressure np_pressure,
    // then sheared at that pressure with the `shear` schedule, recording phi(gamma, P).
    std::optional<double> np_pressure;
    // Called with each replica's phi_J0 state right after its training (on the replica's worker
    // thread, so it must be thread-safe), e.g. to save the trained states for later runs.
    std::function<void(const ReplicaSpec&, const Configuration& at_phi_j0, double phi_j0)>
        on_trained;
    // Replicas that start from a phi_J0 state trained earlier (e.g. another sweep's saved
    // states) instead of training: it returns the replica's state and phi_J0 (nullopt: the
    // replica fails, saying so). No training curve is recorded then. `trained_from` names the
    // source for the resume signature (attach_trained_states, progress_store.hpp, sets both).
    struct TrainedState {
        Configuration at_phi_j0;
        double phi_j0 = NAN;
    };
    std::function<std::optional<TrainedState>(const ReplicaSpec&)> load_trained;
    std::string trained_from;
    // Resuming replicas cut short (repro_sweep --resume). A replica runs in stages: its training
    // (stage 0), each state point of `dphis` in turn (stages 1..D), the constant-pressure run
    // (D + 1), the phi_J(gamma) leg (D + 2, the last). save_progress gets the result after
    // each stage with the phi_J0 state; a replica for which load_progress returns a saved
    // progress continues after its stage. Every stage after the training starts from the
    // phi_J0 state alone (each state point is prepared from it afresh), so a resumed replica
    // ends on the uninterrupted one's bits. Both are called on the replica's worker thread.
    std::function<void(const ReplicaSpec&, const ReplicaProgress&)> save_progress;
    std::function<std::optional<ReplicaProgress>(const ReplicaSpec&)> load_progress;
    std::vector<std::string> problems() const;
};

// One state point of a replica (phi_J0 + dphi): its members are declared once more, with their
// CSV columns, wire types and the observables they come from, in state_point_fields()
// (records.hpp), which every table, reader, codec and report goes through.
struct StatePoint {
    double dphi = 0, phi = 0;
    double energy = 0, pressure = 0, sigma_xy = 0, z = 0;
    int n_rattlers = 0;
    double g_hessian = 0, bulk_hessian = 0;
    double g_slope = 0, yield_stress = 0;
    double gamma_s = NAN;  // elastic-to-softening crossover strain (stress_strain.hpp)
    std::vector<ShearRecord> shear;
};

// phi_J at one strain of the phi_J(gamma) leg (phij.csv; phij_record_fields()).
struct PhiJRecord {
    double gamma = 0, phi_j = 0;
    bool operator==(const PhiJRecord&) const = default;
};

// One replica's results; its scalar members are listed in replica_fields() (records.hpp).
struct ReplicaResult {
    int replica = 0;  // global index: phi_max index * seeds + (seed index - first_seed)
    int seed_index = 0;
    std::uint64_t seed = 0;
    double phi_max = 0;
    double phi_j0 = 0;
    std::vector<TrainingPoint> training_curve;
    std::vector<StatePoint> points;
    std::vector<PhiJRecord> phij_gamma;                 // phi_J(gamma) at each strain
    std::vector<ShearRecord> np_shear;                  // constant-pressure AQS records
    double seconds = 0;
    bool stopped = false;
    std::string failure;
};

// A replica's stages in the order they run, by the number ReplicaProgress::stage saves them
// under (progress stores keep it): the training 0, the state point of dphis[k] k + 1, the
// constant-pressure run D + 1 and the phi_J(gamma) leg D + 2, the last (D = dphis.size()).
class ReplicaStages {
  public:
    explicit ReplicaStages(const SweepParams& p) : n_dphi_(static_cast<int>(p.dphis.size())) {}
    static constexpr int training() { return 0; }
    int state_point(size_t k) const { return static_cast<int>(k) + 1; }
    int constant_pressure() const { return n_dphi_ + 1; }
    int phi_j_gamma() const { return n_dphi_ + 2; }
    int last() const { return phi_j_gamma(); }

  private:
    int n_dphi_;
};

// A replica's result after `stage` (see SweepParams::save_progress) and its phi_J0 state.
struct ReplicaProgress {
    int stage = 0;
    ReplicaResult result;
    Configuration at_phi_j0;
    static int last_stage(const SweepParams& p) { return ReplicaStages(p).last(); }
};

// The replicas of a sweep in a fixed order (what each would run).
struct ReplicaSpec {
    int replica, seed_index;
    std::uint64_t seed;
    double phi_max;
};
std::vector<ReplicaSpec> sweep_replicas(const SweepParams& p);

// Runs one replica (single-threaded, self-contained).
ReplicaResult run_replica(const SweepParams& p, const ReplicaSpec& spec, const RunControl* control,
                          const std::function<void(const Progress&)>& progress = {});

// Runs the given replicas (default: all, deepest training first) on `threads` workers; on_done
// is called (serialised) as each finishes. Results come back in replica order.
std::vector<ReplicaResult> run_sweep(const SweepParams& p, int threads, const RunControl* control,
                                     const std::function<void(const ReplicaResult&)>& on_done = {},
                                     std::vector<ReplicaSpec> which = {});

// Means and standard errors over seeds, per (phi_max, dphi): the samples of each estimate and
// its column in aggregate.csv are declared in aggregate_fields() (records.hpp).
struct Aggregate {
    double phi_max = 0, dphi = 0;
    int count = 0;  // replicas with a state at this point (and a phi_J0)
    Estimate phi_j0, phi, pressure, g_hessian, g_slope, energy, z, yield_stress, gamma_s;
};
std::vector<Aggregate> aggregate(const std::vector<ReplicaResult>& results);

// Power-law fit y = A x^b by least squares in log-log (points with x, y > 0), with standard
// errors of b and ln A.
struct PowerFit {
    double prefactor = 0, exponent = 0, exponent_err = 0, prefactor_rel_err = 0;
    int points = 0;
};
PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

// The CSV tables of a sweep, their readers and the wire codec: records.hpp.

}  // namespace jam::sweep
