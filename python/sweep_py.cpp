// sweep: the sweep pipeline's ensemble runner (sweep/ensemble.hpp: seeds x phi_MAX x dphi,
// each replica trained, prepared at phi_J0 + dphi, its moduli and optionally its shear) on a
// pool of threads, as the console's `sweep` runs it (tui/commands/sweep.cpp), with the results
// as numpy records: one row per state point of each replica, one per aggregate, one per
// replica. Bound through ensemble.hpp's public functions only (sweep_replicas, run_sweep,
// aggregate).
#include <thread>

#include <pybind11/stl.h>

#include "sweep/ensemble.hpp"
#include "sweep/records.hpp"
#include "python/bindings.hpp"
#include "python/keys.hpp"

namespace jam::python {

namespace {

using namespace jam::sweep;

// The console's sweep keys the module takes. The console's table (tui/commands/sweep.cpp) is
// not in engine/keys.hpp yet, so these are its entries restated; python/tests/test_defaults.py
// compares names, defaults and ranges with `help sweep`, so a change there fails here.
const KeyTable& sweep_table() {
    static const KeyTable table("sweep", [] {
        const double inf = std::numeric_limits<double>::infinity();
        auto key = [](const char* name, KeyType type, const char* def, const char* doc, double lo,
                      double hi, bool lo_open = false) {
            KeySpec k;
            k.name = name, k.type = type, k.default_text = def, k.doc = doc;
            k.min = lo, k.max = hi, k.min_open = lo_open;
            return k;
        };
        using T = KeyType;
        return std::vector<KeySpec>{
            key("seeds", T::Int, "4", "replicas (seeds) per point", 1, 100000),
            key("seed", T::Int, "1", "base seed (replica seeds derive from it)", 0, 9.0e18),
            key("first_seed", T::Int, "0", "first seed index (split a sweep across runs)", 0, 1e9),
            key("n", T::Int, "256", "disks per replica", 2, 1e7),
            key("phimax", T::String, "1.2", "phi_MAX values (a list)", -inf, inf),
            key("dphi", T::String, "1e-3", "phi - phi_J0 values (a list)", -inf, inf),
            key("moduli", T::Bool, "on", "G and K from the Hessian at each state", -inf, inf),
            key("to", T::Double, "0", "AQS shear of each state to this strain (0: no shear)", 0,
                inf),
            key("dgamma", T::Double, "", "sweep shear: constant step (default: paper schedule)", 0,
                inf, true),
            key("threads", T::Int, "0",
                "cores to use (0: all): replicas run side by side, one per core; cores beyond "
                "the replica count go to each replica's force pass",
                0, 1024),
            key("phij", T::String, "", "phi_J(gamma) at these strains (a list; Fig. 5a)", -inf,
                inf),
            key("phij_phi", T::Double, "0.843", "the state phi_J(gamma) starts from", 0, inf, true),
            key("np", T::Double, "",
                "shear at constant pressure P0 (to strain `to`) instead of volume (Fig. 5b)", 0,
                inf, true),
        };
    }());
    return table;
}

template <class T>
py::array_t<T> column(const std::vector<T>& v) {
    return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::object sweep(long long seeds, long long seed, long long first_seed, long long n,
                 std::vector<double> phimax, std::vector<double> dphi, bool moduli, double to,
                 std::optional<double> dgamma, long long threads,
                 std::optional<std::vector<double>> phij, double phij_phi,
                 std::optional<double> np) {
    const KeyTable& t = sweep_table();
    t.check("seeds", static_cast<double>(seeds));
    t.check("seed", static_cast<double>(seed));
    t.check("first_seed", static_cast<double>(first_seed));
    t.check("n", static_cast<double>(n));
    t.check("to", to);
    if (dgamma) t.check("dgamma", *dgamma);
    t.check("threads", static_cast<double>(threads));
    t.check("phij_phi", phij_phi);
    if (np) t.check("np", *np);
    if (phimax.empty()) throw py::value_error("sweep: phimax= needs at least one value");
    if (dphi.empty()) throw py::value_error("sweep: dphi= needs at least one value");
    // As the console builds it (run_sweep in tui/commands/sweep.cpp), with the session's
    // default settings: FireParams, NewtonParams, ModelParams; the cores to replicas first, the
    // cores beyond the replica count to each replica's force pass.
    SweepParams p;
    p.packing.n = static_cast<int>(n);
    p.packing.seed = static_cast<std::uint64_t>(seed);
    p.phi_maxes = std::move(phimax);
    p.dphis = std::move(dphi);
    p.seeds = static_cast<int>(seeds);
    p.first_seed = static_cast<int>(first_seed);
    p.linear_response = moduli;
    p.do_shear = to > 0;
    p.shear.schedule.gamma_max = p.do_shear ? to : 1.0;
    if (dgamma) p.shear.schedule.fixed_dgamma = *dgamma;
    if (phij) p.phij_gammas = *phij;
    p.phij_phi = phij_phi;
    if (np) {
        if (!p.do_shear)
            throw py::value_error("sweep: np= shears at constant pressure: give to=GAMMA");
        p.np_pressure = *np;
        p.do_shear = false;  // np= replaces the constant-volume shear of each state
    }
    throw_if_problems(p.problems(), "sweep");
    int cores = static_cast<int>(threads);
    if (cores == 0) cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int workers = std::max(1, std::min(cores, static_cast<int>(sweep_replicas(p).size())));
    p.model.threads = std::max(1, cores / workers);
    RunControl control;
    const std::vector<ReplicaResult> results =
        run_interruptible(control, [&] { return run_sweep(p, workers, &control); });
    const std::vector<Aggregate> agg = aggregate(results);

    // One row per state point of each replica (the console's replicas.csv).
    std::vector<int> replica, seed_index;
    std::vector<std::uint64_t> seed_of;
    std::vector<double> phi_max, phi_j0, pdphi, phi, energy, pressure, sigma_xy, z, g, bulk,
        g_slope, yield, gamma_s;
    std::vector<int> n_rattlers;
    for (const ReplicaResult& r : results)
        for (const StatePoint& s : r.points) {
            replica.push_back(r.replica), seed_index.push_back(r.seed_index);
            seed_of.push_back(r.seed), phi_max.push_back(r.phi_max), phi_j0.push_back(r.phi_j0);
            pdphi.push_back(s.dphi), phi.push_back(s.phi), energy.push_back(s.energy);
            pressure.push_back(s.pressure), sigma_xy.push_back(s.sigma_xy), z.push_back(s.z);
            n_rattlers.push_back(s.n_rattlers), g.push_back(s.g_hessian);
            bulk.push_back(s.bulk_hessian), g_slope.push_back(s.g_slope);
            yield.push_back(s.yield_stress), gamma_s.push_back(s.gamma_s);
        }
    py::dict points;
    points["replica"] = column(replica), points["seed_index"] = column(seed_index);
    points["seed"] = column(seed_of), points["phi_max"] = column(phi_max);
    points["phi_j0"] = column(phi_j0), points["dphi"] = column(pdphi);
    points["phi"] = column(phi), points["energy"] = column(energy);
    points["pressure"] = column(pressure), points["sigma_xy"] = column(sigma_xy);
    points["z"] = column(z), points["n_rattlers"] = column(n_rattlers);
    points["g_hessian"] = column(g), points["bulk_hessian"] = column(bulk);
    points["g_slope"] = column(g_slope), points["yield_stress"] = column(yield);
    points["gamma_s"] = column(gamma_s);

    // One row per (phi_max, dphi): means and standard errors over the seeds.
    py::dict a;
    auto agg_column = [&](const char* name, auto member) {
        using V = std::decay_t<decltype(agg[0].*member)>;
        std::vector<V> v;
        for (const Aggregate& x : agg) v.push_back(x.*member);
        a[name] = column(v);
    };
    agg_column("phi_max", &Aggregate::phi_max), agg_column("dphi", &Aggregate::dphi);
    agg_column("count", &Aggregate::count);
    // The estimates as aggregate.csv has them (its field table): NAME and NAME_err.
    for (const AggregateField& f : aggregate_fields()) {
        if (!f.in_csv) continue;
        std::vector<double> mean, err;
        for (const Aggregate& x : agg)
            mean.push_back((x.*f.member).mean), err.push_back((x.*f.member).err);
        a[f.name] = column(mean);
        a[(std::string(f.name) + "_err").c_str()] = column(err);
    }

    // One row per replica.
    std::vector<int> r_replica, r_seed_index;
    std::vector<std::uint64_t> r_seed;
    std::vector<double> r_phi_max, r_phi_j0, r_seconds;
    std::vector<bool> r_stopped;
    py::list failures;
    for (const ReplicaResult& r : results) {
        r_replica.push_back(r.replica), r_seed_index.push_back(r.seed_index);
        r_seed.push_back(r.seed), r_phi_max.push_back(r.phi_max), r_phi_j0.push_back(r.phi_j0);
        r_seconds.push_back(r.seconds), r_stopped.push_back(r.stopped);
        failures.append(r.failure);
    }
    py::dict reps;
    reps["replica"] = column(r_replica), reps["seed_index"] = column(r_seed_index);
    reps["seed"] = column(r_seed), reps["phi_max"] = column(r_phi_max);
    reps["phi_j0"] = column(r_phi_j0), reps["seconds"] = column(r_seconds);
    py::array_t<bool> stopped(static_cast<py::ssize_t>(r_stopped.size()));
    for (size_t k = 0; k < r_stopped.size(); ++k) stopped.mutable_at(k) = r_stopped[k];
    reps["stopped"] = stopped;
    reps["failure"] = py::module_::import("numpy").attr("array")(failures, "U");

    py::dict d;
    d["points"] = points, d["aggregate"] = a, d["replicas"] = reps;
    d["workers"] = workers;
    d["threads_per_replica"] = p.model.threads;
    d["stopped"] = control.stop_requested();
    return py::module_::import("jamscope._results").attr("SweepResult")(**d);
}

}  // namespace

void bind_sweep(py::module_& m) {
    const KeyTable& t = sweep_table();
    m.def("sweep", &sweep, py::kw_only(), t.arg("seeds"), t.arg("seed"), t.arg("first_seed"),
          t.arg("n"), py::arg("phimax") = std::vector<double>{1.2},
          py::arg("dphi") = std::vector<double>{1e-3}, t.arg("moduli"), t.arg("to"),
          t.arg("dgamma"), t.arg("threads"), py::arg("phij") = py::none(), t.arg("phij_phi"),
          t.arg("np"),
          ("An ensemble on threads (the console's `sweep`): seeds x phimax x dphi, each replica "
           "trained from its own random packing to phi_J0, prepared at phi_J0 + dphi, with its "
           "Hessian moduli (moduli=True) and an AQS shear to `to` (to > 0). A replica's bits do "
           "not depend on the thread count. Returns a SweepResult: points (numpy arrays, one "
           "row per state point of each replica: replica, seed, phi_max, phi_j0, dphi, phi, "
           "pressure, g_hessian, ...), aggregate (one row per (phi_max, dphi): means and "
           "standard errors over the seeds, as `sweep --json` reports), replicas (one row per "
           "replica: phi_j0, seconds, stopped, failure). phimax, dphi and phij are lists. "
           "Ctrl-C stops every replica and raises KeyboardInterrupt.\n\n" +
           t.doc({"seeds", "seed", "first_seed", "n", "moduli", "to", "dgamma", "threads",
                  "phij_phi", "np"}))
              .c_str());
}

}  // namespace jam::python
