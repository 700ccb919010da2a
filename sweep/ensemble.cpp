#include "sweep/ensemble.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <thread>
#include <type_traits>

#include "engine/errors.hpp"
#include "sweep/mean_error.hpp"
#include "engine/measure.hpp"
#include "sweep/records.hpp"
#include "engine/protocols/linear_response.hpp"
#include "engine/protocols/stress_strain.hpp"
#include "engine/rng.hpp"

namespace jam::sweep {

std::vector<std::string> SweepParams::problems() const {
    std::vector<std::string> out = packing.problems();
    for (auto& s : training.problems()) out.push_back(s);
    for (auto& s : fire.problems()) out.push_back(s);
    if (seeds < 1) out.push_back("seeds must be >= 1");
    if (first_seed < 0) out.push_back("first seed must be >= 0");
    if (phi_maxes.empty()) out.push_back("at least one phimax is needed");
    // The same ranges as the single commands: train compresses from the start density, and
    // prepare takes |dphi| < 0.5.
    for (double m : phi_maxes)
        if (!(m > packing.phi))
            out.push_back("phimax " + std::to_string(m) +
                          " must be above the start density phi = " + std::to_string(packing.phi) +
                          " (training compresses from there)");
    for (double d : dphis)
        if (!(std::abs(d) < 0.5))
            out.push_back("dphi " + std::to_string(d) + " must be in (-0.5, 0.5), as for prepare");
    if (do_shear)
        for (auto& s : shear.problems()) out.push_back(s);
    for (double g : phij_gammas)
        if (!(g >= 0)) out.push_back("phi_J(gamma) strains must be >= 0");
    for (auto& s : model.problems()) out.push_back(s);
    if (np_pressure && !(*np_pressure > 0)) out.push_back("np pressure must be positive");
    return out;
}

std::vector<ReplicaSpec> sweep_replicas(const SweepParams& p) {
    std::vector<ReplicaSpec> out;
    for (size_t m = 0; m < p.phi_maxes.size(); ++m)
        for (int s = 0; s < p.seeds; ++s) {
            const int si = p.first_seed + s;
            out.push_back({static_cast<int>(m * p.seeds + s), si,
                           replica_seed(p.packing.seed, static_cast<std::uint64_t>(si)),
                           p.phi_maxes[m]});
        }
    return out;
}

namespace {

// The state point's field that is the observable of the same name, copied from o.
void copy_observable(const Observables& o, const StatePointField& f, StatePoint& sp) {
    for (const ObservableField& of : observable_fields()) {
        if (std::string_view(of.name) != f.name) continue;
        visit_observable(o, of, [&](const auto& from) {
            visit_record(sp, f, [&](auto& to) {
                using From = std::decay_t<decltype(from)>;
                using To = std::decay_t<decltype(to)>;
                if constexpr (std::is_same_v<From, To>)
                    to = from;
                else
                    JAM_ASSERT(false, "state_point_fields(): a measured field's type is not its "
                                      "observable's");
            });
        });
        return;
    }
    JAM_ASSERT(false, "state_point_fields(): a measured field that is no observable");
}

StatePoint measure_point(Configuration& c, ProtocolContext& ctx, double dphi, bool lr) {
    StatePoint sp;
    sp.dphi = dphi;
    const Observables o = measure(c, ctx.model);
    for (const StatePointField& f : state_point_fields())
        if (f.has(StatePointField::kFromObservable)) copy_observable(o, f, sp);
    if (lr) {
        const LinearResponse r = linear_response(c, ctx.model);
        sp.g_hessian = r.g;
        sp.bulk_hessian = r.bulk;
    }
    return sp;
}

}  // namespace

namespace {

// One replica's run (run_replica): its stages (ReplicaStages), each a member function that
// returns false when the replica ends there (stopped, or no phi_J0 to go on from), and what
// they share: the result, the phi_J0 state every later stage starts from, and the saving of
// progress after each stage.
class ReplicaRun {
  public:
    ReplicaRun(const SweepParams& p, const ReplicaSpec& spec, const RunControl* control,
               const std::function<void(const Progress&)>& progress)
        : p_(p), spec_(spec), stages_(p), t0_(std::chrono::steady_clock::now()) {
        name_result();
        ctx_.model = make_energy_model(p.model);
        ctx_.fire = p.fire;
        ctx_.newton = p.newton;
        ctx_.control = control;
        ctx_.progress = progress;
    }

    ReplicaResult run() {
        int first = ReplicaStages::training();  // the first stage still to run
        try {
            if (p_.load_progress) first = resume();
        } catch (const std::exception& e) {
            res_.failure = std::string("resuming: ") + e.what();
            return finish();
        }
        struct Stage {
            int number;
            std::function<bool()> run;
        };
        std::vector<Stage> stages;
        stages.push_back({ReplicaStages::training(), [this] { return train(); }});
        for (size_t k = 0; k < p_.dphis.size(); ++k)
            stages.push_back({stages_.state_point(k), [this, k] { return state_point(k); }});
        if (p_.np_pressure)
            stages.push_back({stages_.constant_pressure(), [this] { return constant_pressure(); }});
        stages.push_back({stages_.phi_j_gamma(), [this] { return phi_j_gamma(); }});
        try {
            for (const Stage& stage : stages) {
                if (stage.number < first) continue;
                if (!stage.run()) break;
                save(stage.number);
            }
        } catch (const std::exception& e) {
            res_.failure = e.what();
        }
        return finish();
    }

  private:
    void name_result() {
        res_.replica = spec_.replica;
        res_.seed_index = spec_.seed_index;
        res_.seed = spec_.seed;
        res_.phi_max = spec_.phi_max;
    }

    // A replica cut short: its saved result and phi_J0 state; returns the stage to go on with.
    int resume() {
        std::optional<ReplicaProgress> saved = p_.load_progress(spec_);
        if (!saved) return ReplicaStages::training();
        seconds_before_ = saved->result.seconds;
        res_ = std::move(saved->result);
        name_result();
        res_.stopped = false;
        kept_.at_phi_j0 = std::move(saved->at_phi_j0);
        return saved->stage + 1;
    }

    double seconds() const {
        return seconds_before_ +
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }
    ReplicaResult finish() {
        res_.seconds = seconds();
        return res_;
    }
    bool stop() {
        res_.stopped = true;
        return false;
    }
    void save(int stage) {
        if (!p_.save_progress) return;
        kept_.stage = stage;
        kept_.result = res_;
        kept_.result.seconds = seconds();
        p_.save_progress(spec_, kept_);
    }

    // The phi_J0 state: trained from the replica's random start, or one trained earlier.
    bool train() {
        if (p_.load_trained) {
            std::optional<SweepParams::TrainedState> t = p_.load_trained(spec_);
            if (!t) {
                res_.failure = "no trained state from " + p_.trained_from;
                return false;
            }
            res_.phi_j0 = t->phi_j0;
            if (p_.on_trained) p_.on_trained(spec_, t->at_phi_j0, t->phi_j0);
            kept_.at_phi_j0 = std::move(t->at_phi_j0);
            return true;
        }
        RandomPackingParams rp = p_.packing;
        rp.seed = spec_.seed;
        Configuration c = random_packing(rp);
        TrainingParams tp = p_.training;
        tp.phi_max = spec_.phi_max;
        const TrainingResult tr = jam::train(c, tp, ctx_);
        res_.training_curve = tr.curve;
        if (tr.stopped) return stop();
        if (!tr.failure.empty()) res_.failure = "training: " + tr.failure;
        res_.phi_j0 = tr.phi_j0;
        if (!std::isfinite(tr.phi_j0)) return false;
        if (p_.on_trained) p_.on_trained(spec_, tr.at_phi_j0, tr.phi_j0);
        kept_.at_phi_j0 = tr.at_phi_j0;
        return true;
    }

    // The state at phi_J0 + dphis[k]: its static measurements, then its AQS shear.
    bool state_point(size_t k) {
        const double dphi = p_.dphis[k];
        Configuration s = kept_.at_phi_j0;
        const MinimizeResult fr = prepare_at_phi(s, res_.phi_j0 + dphi, true, ctx_);
        if (fr.reason == StopReason::Stopped) return stop();
        StatePoint sp = measure_point(s, ctx_, dphi, p_.linear_response);
        if (p_.do_shear) {
            ShearResult sr = shear(s, p_.shear, ctx_);
            if (sr.stopped) return stop();
            sp.g_slope = sr.g_slope();
            sp.yield_stress = sr.yield_stress();
            sp.gamma_s = crossover_strain(sr.records);
            if (p_.keep_shear_records) sp.shear = std::move(sr.records);
        }
        res_.points.push_back(std::move(sp));
        return true;
    }

    // Constant-pressure AQS of the phi_J0 state (relaxed at P0 first: record 0).
    bool constant_pressure() {
        Configuration s = kept_.at_phi_j0;
        ShearParams sp = p_.shear;
        sp.pressure = p_.np_pressure;
        ShearResult sr = shear(s, sp, ctx_);
        if (sr.stopped) return stop();
        res_.np_shear = std::move(sr.records);
        return true;
    }

    // phi_J(gamma): the state at phij_phi sheared to each strain, then decompressed (the last
    // stage; saved even when there are no strains, so that a finished replica says so).
    bool phi_j_gamma() {
        if (p_.phij_gammas.empty()) return true;
        Configuration s = kept_.at_phi_j0;
        const MinimizeResult fr = prepare_at_phi(s, p_.phij_phi, true, ctx_);
        if (fr.reason == StopReason::Stopped) return stop();
        if (!fr.converged() && res_.failure.empty())
            res_.failure = "phi_J(gamma): the state at phi = " + std::to_string(p_.phij_phi) +
                           " did not converge (" + to_string(fr.reason) + ")";
        PhiJGammaParams pg;
        pg.strains = p_.phij_gammas;
        pg.schedule = p_.shear.schedule;
        pg.probe = p_.phij;
        const PhiJGammaResult pr = phi_j_along_shear(s, pg, ctx_);
        if (pr.stopped) return stop();
        if (!pr.failure.empty() && res_.failure.empty())
            res_.failure = "phi_J(gamma) shear: " + pr.failure;
        for (const PhiJGammaPoint& q : pr.points) res_.phij_gamma.push_back({q.strain, q.phi_j});
        return true;
    }

    const SweepParams& p_;
    const ReplicaSpec& spec_;
    const ReplicaStages stages_;
    const std::chrono::steady_clock::time_point t0_;
    double seconds_before_ = 0;  // a resumed replica's time before it was cut short
    ProtocolContext ctx_;
    ReplicaResult res_;
    ReplicaProgress kept_;  // what save_progress gets after each stage
};

}  // namespace

ReplicaResult run_replica(const SweepParams& p, const ReplicaSpec& spec, const RunControl* control,
                          const std::function<void(const Progress&)>& progress) {
    return ReplicaRun(p, spec, control, progress).run();
}

std::vector<ReplicaResult> run_sweep(const SweepParams& p, int threads, const RunControl* control,
                                     const std::function<void(const ReplicaResult&)>& on_done,
                                     std::vector<ReplicaSpec> which) {
    throw_if_problems(p.problems(), "sweep");
    // Execution order: the caller's, or for the whole sweep the deepest training first (a
    // longest-job-first schedule, so no long replica starts last while the other threads
    // idle). Results stay in `which` order either way.
    const bool whole_sweep = which.empty();
    if (whole_sweep) which = sweep_replicas(p);
    std::vector<size_t> order(which.size());
    std::iota(order.begin(), order.end(), size_t{0});
    if (whole_sweep)
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t a, size_t b) { return which[a].phi_max > which[b].phi_max; });
    threads = std::max(1, std::min<int>(threads, static_cast<int>(which.size())));
    std::vector<ReplicaResult> out(which.size());
    std::atomic<size_t> next{0};
    std::mutex mu;
    auto worker = [&] {
        for (;;) {
            const size_t slot = next.fetch_add(1);
            if (slot >= which.size()) return;
            const size_t k = order[slot];
            if (control && control->stop_requested()) {
                out[k].replica = which[k].replica;
                out[k].stopped = true;
                continue;
            }
            out[k] = run_replica(p, which[k], control);
            if (on_done) {
                std::lock_guard<std::mutex> lock(mu);
                on_done(out[k]);
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    return out;
}

std::vector<Aggregate> aggregate(const std::vector<ReplicaResult>& results) {
    // Each point's replica and state, grouped by (phi_max, dphi).
    using Sample = std::pair<const ReplicaResult*, const StatePoint*>;
    std::map<std::pair<double, double>, std::vector<Sample>> groups;
    for (const ReplicaResult& r : results) {
        if (r.stopped || !(r.phi_j0 > 0)) continue;
        for (const StatePoint& s : r.points) groups[{r.phi_max, s.dphi}].push_back({&r, &s});
    }
    std::vector<Aggregate> out;
    for (const auto& [key, samples] : groups) {
        Aggregate a;
        a.phi_max = key.first;
        a.dphi = key.second;
        a.count = static_cast<int>(samples.size());
        for (const AggregateField& f : aggregate_fields()) {
            MeanError m;
            for (const Sample& sample : samples)
                std::visit(
                    [&](auto member) {
                        if constexpr (std::is_same_v<decltype(member), double ReplicaResult::*>)
                            m.add(sample.first->*member);
                        else
                            m.add(sample.second->*member);
                    },
                    f.sample);
            a.*f.member = m.estimate();
        }
        out.push_back(a);
    }
    return out;
}

PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
    PowerFit f;
    std::vector<double> lx, ly;
    for (size_t k = 0; k < std::min(x.size(), y.size()); ++k)
        if (x[k] > 0 && y[k] > 0 && std::isfinite(x[k]) && std::isfinite(y[k])) {
            lx.push_back(std::log(x[k]));
            ly.push_back(std::log(y[k]));
        }
    const int n = static_cast<int>(lx.size());
    f.points = n;
    if (n < 2) return f;
    double mx = 0, my = 0;
    for (int k = 0; k < n; ++k) mx += lx[k], my += ly[k];
    mx /= n, my /= n;
    double sxx = 0, sxy = 0;
    for (int k = 0; k < n; ++k)
        sxx += (lx[k] - mx) * (lx[k] - mx), sxy += (lx[k] - mx) * (ly[k] - my);
    if (sxx == 0) return f;
    f.exponent = sxy / sxx;
    const double lna = my - f.exponent * mx;
    f.prefactor = std::exp(lna);
    if (n > 2) {
        double ss = 0;
        for (int k = 0; k < n; ++k) {
            const double e = ly[k] - (lna + f.exponent * lx[k]);
            ss += e * e;
        }
        const double s2 = ss / (n - 2);
        f.exponent_err = std::sqrt(s2 / sxx);
        f.prefactor_rel_err = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
    }
    return f;
}

}  // namespace jam::sweep
