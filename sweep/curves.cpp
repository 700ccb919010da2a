#include "sweep/curves.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "engine/errors.hpp"
#include "sweep/mean_error.hpp"

namespace jam::sweep {

std::vector<double> distinct_values(const Table& t, const std::string& column) {
    std::vector<double> v;
    for (double x : t.col(column))
        if (std::isfinite(x)) v.push_back(x);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end(), same_value), v.end());
    return v;
}

std::vector<StateStats> state_stats_from_replicas(const Table& r) {
    return aggregate(read_replica_table(r));
}

std::vector<StateStats> state_stats_from_aggregate(const Table& a) {
    return read_aggregate_table(a);
}

std::vector<StateStats> state_stats(const SweepTables& t) {
    if (t.replicas) return state_stats_from_replicas(*t.replicas);
    if (t.aggregate) return state_stats_from_aggregate(*t.aggregate);
    return {};
}

const std::vector<Estimate>& ShearCurve::at(const std::string& column) const {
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
        c.gamma.push_back(estimate(g).mean);
    }
    for (const std::string& name : columns) {
        std::vector<Estimate>& out = c.values[name];
        const bool mu = name == "mu", jammed = name == "jammed";
        const std::vector<double>& v = t.col(mu ? "sigma_xy" : jammed ? "pressure" : name);
        const std::vector<double>* p = mu ? &t.col("pressure") : nullptr;
        for (std::size_t s = 0; s < steps; ++s) {
            g.clear();
            for (const auto& r : runs)
                g.push_back(mu       ? v[r[s]] / (*p)[r[s]]
                            : jammed ? double(is_jammed(v[r[s]]))
                                     : v[r[s]]);
            out.push_back(estimate(g));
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
            const Estimate s = estimate(v);
            if (s.count == 0) continue;
            c.gamma.push_back(gamma);
            c.phi_j.push_back(s);
        }
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace jam::sweep
