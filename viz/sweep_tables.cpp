#include "viz/sweep_tables.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/mean_error.hpp"

namespace jam::viz {

std::vector<double> distinct_values(const Table& t, const std::string& column) {
    std::vector<double> v;
    for (double x : t.col(column))
        if (std::isfinite(x)) v.push_back(x);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end(), same_value), v.end());
    return v;
}

Stat mean_and_error(const std::vector<double>& samples) {
    const MeanError m = mean_error(samples);
    Stat s;
    s.count = m.count();
    s.mean = m.mean();
    if (s.count > 1) s.err = m.err();  // one seed: drawn without an error bar (err 0)
    return s;
}

std::vector<StateStats> state_stats_from_replicas(const Table& r) {
    r.require({"phi_max", "phi_j0", "dphi", "phi", "energy", "pressure", "z", "g_hessian",
               "yield_stress"});
    const auto &pm = r.col("phi_max"), &pj = r.col("phi_j0"), &dp = r.col("dphi");
    const std::vector<double> gs = r.col_or("gamma_s", NAN);
    std::vector<StateStats> out;
    for (double phi_max : distinct_values(r, "phi_max"))
        for (double dphi : distinct_values(r, "dphi")) {
            std::vector<std::size_t> rows;
            for (std::size_t k = 0; k < r.rows(); ++k)
                if (same_value(pm[k], phi_max) && same_value(dp[k], dphi) && pj[k] > 0)
                    rows.push_back(k);
            if (rows.empty()) continue;
            auto stat = [&](const std::vector<double>& c) {
                std::vector<double> v;
                for (std::size_t k : rows) v.push_back(c[k]);
                return mean_and_error(v);
            };
            StateStats s;
            s.phi_max = phi_max;
            s.dphi = dphi;
            s.count = int(rows.size());
            s.phi_j0 = stat(pj);
            s.phi = stat(r.col("phi"));
            s.pressure = stat(r.col("pressure"));
            s.g_hessian = stat(r.col("g_hessian"));
            s.energy = stat(r.col("energy"));
            s.z = stat(r.col("z"));
            s.yield_stress = stat(r.col("yield_stress"));
            s.gamma_s = stat(gs);
            out.push_back(s);
        }
    return out;
}

std::vector<StateStats> state_stats_from_aggregate(const Table& a) {
    a.require({"phi_max", "dphi", "count", "phi_j0", "phi_j0_err", "pressure", "pressure_err",
               "g_hessian", "g_hessian_err", "energy", "energy_err", "z", "z_err", "yield_stress",
               "yield_stress_err"});
    const std::vector<double> gs = a.col_or("gamma_s", NAN), gse = a.col_or("gamma_s_err", 0);
    std::vector<StateStats> out;
    for (std::size_t k = 0; k < a.rows(); ++k) {
        const int n = int(a.col("count")[k]);
        auto stat = [&](const std::string& c) {
            return Stat{a.col(c)[k], a.col(c + "_err")[k], n};
        };
        StateStats s;
        s.phi_max = a.col("phi_max")[k];
        s.dphi = a.col("dphi")[k];
        s.count = n;
        s.phi_j0 = stat("phi_j0");
        s.phi = {s.phi_j0.mean + s.dphi, s.phi_j0.err, n};
        s.pressure = stat("pressure");
        s.g_hessian = stat("g_hessian");
        s.energy = stat("energy");
        s.z = stat("z");
        s.yield_stress = stat("yield_stress");
        s.gamma_s = {gs[k], gse[k], n};
        out.push_back(s);
    }
    return out;
}

std::vector<StateStats> state_stats(const SweepTables& t) {
    if (t.replicas) return state_stats_from_replicas(*t.replicas);
    if (t.aggregate) return state_stats_from_aggregate(*t.aggregate);
    return {};
}

const std::vector<Stat>& ShearCurve::at(const std::string& column) const {
    const auto it = values.find(column);
    if (it == values.end()) throw InputError("shear curve has no averaged column '" + column + "'");
    return it->second;
}

namespace {

// Rows of each replica in file order, for the rows that pass `keep`.
template <class Keep>
std::map<long, std::vector<std::size_t>> rows_by_replica(const Table& t, Keep keep) {
    std::map<long, std::vector<std::size_t>> by;
    const auto& rep = t.col("replica");
    for (std::size_t k = 0; k < t.rows(); ++k)
        if (keep(k)) by[long(rep[k])].push_back(k);
    return by;
}

// Averages replicas' runs (each a list of row indices in step order) at equal step index.
ShearCurve average_runs(const Table& t, const std::vector<std::vector<std::size_t>>& runs,
                        const std::vector<std::string>& columns) {
    ShearCurve c;
    c.replicas = int(runs.size());
    if (runs.empty()) return c;
    std::size_t steps = runs.front().size();
    for (const auto& r : runs) steps = std::min(steps, r.size());
    const auto& gamma = t.col("gamma");
    std::vector<double> g;
    for (std::size_t s = 0; s < steps; ++s) {
        g.clear();
        for (const auto& r : runs) g.push_back(gamma[r[s]] - gamma[r.front()]);
        c.gamma.push_back(mean_and_error(g).mean);
    }
    for (const std::string& name : columns) {
        std::vector<Stat>& out = c.values[name];
        const bool mu = name == "mu", jammed = name == "jammed";
        const std::vector<double>& v = t.col(mu ? "sigma_xy" : jammed ? "pressure" : name);
        const std::vector<double>* p = mu ? &t.col("pressure") : nullptr;
        for (std::size_t s = 0; s < steps; ++s) {
            g.clear();
            for (const auto& r : runs)
                g.push_back(mu       ? v[r[s]] / (*p)[r[s]]
                            : jammed ? double(is_jammed(v[r[s]]))
                                     : v[r[s]]);
            out.push_back(mean_and_error(g));
        }
    }
    return c;
}

// Splits a replica's rows into runs at each step-0 row (one shear run per state point).
std::vector<std::vector<std::size_t>> split_runs(const Table& t,
                                                 const std::vector<std::size_t>& rows) {
    std::vector<std::vector<std::size_t>> runs;
    const auto& step = t.col("step");
    for (std::size_t k : rows) {
        if (runs.empty() || step[k] == 0) runs.emplace_back();
        runs.back().push_back(k);
    }
    return runs;
}

}  // namespace

std::vector<ShearCurve> shear_curves(const Table& t, double phi_max,
                                     const std::vector<std::string>& columns) {
    t.require({"replica", "phi_max", "dphi", "step", "gamma"});
    for (const std::string& c : columns)
        t.require({c == "mu" ? "sigma_xy" : c == "jammed" ? "pressure" : c});
    const auto &pm = t.col("phi_max"), &dp = t.col("dphi");
    std::vector<ShearCurve> out;
    for (double dphi : distinct_values(t, "dphi")) {
        const auto by = rows_by_replica(t, [&](std::size_t k) {
            return same_value(pm[k], phi_max) && same_value(dp[k], dphi);
        });
        std::vector<std::vector<std::size_t>> runs;
        for (const auto& [rep, rows] : by)
            for (auto& r : split_runs(t, rows)) runs.push_back(std::move(r));
        if (runs.empty()) continue;
        ShearCurve c = average_runs(t, runs, columns);
        c.phi_max = phi_max;
        c.dphi = dphi;
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<ShearCurve> np_shear_curves(const Table& t) {
    t.require({"replica", "phi_max", "step", "gamma", "phi", "pressure"});
    const auto& pm = t.col("phi_max");
    std::vector<ShearCurve> out;
    for (double phi_max : distinct_values(t, "phi_max")) {
        const auto by =
            rows_by_replica(t, [&](std::size_t k) { return same_value(pm[k], phi_max); });
        std::vector<std::vector<std::size_t>> runs;
        for (const auto& [rep, rows] : by)
            for (auto& r : split_runs(t, rows)) runs.push_back(std::move(r));
        ShearCurve c = average_runs(t, runs, {"phi", "pressure"});
        c.phi_max = phi_max;
        c.dphi = NAN;
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<PhiJCurve> phi_j_curves(const Table& t) {
    t.require({"phi_max", "gamma", "phi_j"});
    const auto &pm = t.col("phi_max"), &g = t.col("gamma"), &pj = t.col("phi_j");
    std::vector<PhiJCurve> out;
    for (double phi_max : distinct_values(t, "phi_max")) {
        PhiJCurve c;
        c.phi_max = phi_max;
        for (double gamma : distinct_values(t, "gamma")) {
            std::vector<double> v;
            for (std::size_t k = 0; k < t.rows(); ++k)
                if (same_value(pm[k], phi_max) && same_value(g[k], gamma)) v.push_back(pj[k]);
            const Stat s = mean_and_error(v);
            if (s.count == 0) continue;
            c.gamma.push_back(gamma);
            c.phi_j.push_back(s);
        }
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace jam::viz
