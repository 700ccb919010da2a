#include "sweep/fits.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "sweep/ensemble.hpp"

namespace jam::sweep {

namespace {

// Calls f(begin, end) for each shear run of the table: one run per (replica, phi_MAX, dphi),
// the rows from a step-0 row up to the next.
template <class F>
void for_each_run(const CsvTable& shear, F&& f) {
    const auto& step = shear.col("step");
    std::size_t k = 0;
    while (k < shear.rows()) {
        std::size_t e = k + 1;
        while (e < shear.rows() && step[e] != 0) ++e;
        f(k, e);
        k = e;
    }
}

}  // namespace

bool same_value(double a, double b) {
    return a == b || std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
}

double snap_to(std::vector<double>& seen, double v) {
    for (double s : seen)
        if (same_value(s, v)) return s;
    seen.push_back(v);
    return v;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
    for (std::size_t k = 0; k + 1 < std::min(x.size(), y.size()); ++k) {
        const double a = x[k], b = x[k + 1];
        if (!((xq >= a && xq <= b) || (xq <= a && xq >= b))) continue;
        if (a == b) return y[k];
        const bool lg = a > 0 && b > 0 && xq > 0;
        const double t = lg ? std::log(xq / a) / std::log(b / a) : (xq - a) / (b - a);
        return y[k] + t * (y[k + 1] - y[k]);
    }
    return NAN;
}

std::vector<JammingDistancePoint> jamming_distance_points(const CsvTable& shear,
                                                          const CsvTable& phij, double phi_max,
                                                          bool sigma, long leave_out) {
    shear.require({"replica", "phi_max", "dphi", "step", "gamma", "phi", "pressure", "sigma_xy"});
    phij.require({"replica", "phi_max", "gamma", "phi_j"});
    // phi_J(gamma) of each replica.
    std::map<long, std::vector<std::pair<double, double>>> pj;
    {
        const auto &r = phij.col("replica"), &pm = phij.col("phi_max"), &g = phij.col("gamma"),
                   &v = phij.col("phi_j");
        for (std::size_t k = 0; k < phij.rows(); ++k)
            if (same_value(pm[k], phi_max) && std::isfinite(v[k]) && long(r[k]) != leave_out)
                pj[long(r[k])].push_back({g[k], v[k]});
    }
    std::map<std::pair<double, double>, JammingDistancePoint> acc;  // (gamma, dphi)
    std::vector<double> gammas;                                     // the strains seen
    const auto &rep = shear.col("replica"), &pm = shear.col("phi_max"), &dp = shear.col("dphi"),
               &gam = shear.col("gamma"), &phi = shear.col("phi"),
               &yv = shear.col(sigma ? "sigma_xy" : "pressure");
    for_each_run(shear, [&](std::size_t k, std::size_t e) {
        const auto it = pj.find(long(rep[k]));
        if (!same_value(pm[k], phi_max) || it == pj.end()) return;
        std::vector<double> g, y;
        for (std::size_t r = k; r < e; ++r) {
            g.push_back(gam[r] - gam[k]);
            y.push_back(yv[r]);
        }
        for (const auto& [gq, phi_j] : it->second) {
            double yq = gq == 0 ? y.front() : interpolate(g, y, gq);
            // The run's last record at the probe's strain up to round-off (both end at gamma = 1).
            if (std::isnan(yq) && same_value(gq, g.back())) yq = y.back();
            // A strain the run did not reach gives no point: x and y must average the same seeds.
            if (!std::isfinite(yq)) continue;
            const double key = snap_to(gammas, gq);
            JammingDistancePoint& p = acc[{key, dp[k]}];
            p.gamma = key;
            p.dphi = dp[k];
            p.x.add(phi[k] - phi_j);
            p.y.add(yq);
        }
    });
    std::vector<JammingDistancePoint> out;
    for (auto& [key, p] : acc) out.push_back(p);
    return out;
}

bool in_jamming_distance_fit(const JammingDistancePoint& p, bool sigma) {
    if (sigma && p.gamma < 0.01) return false;
    return p.x.mean() > 0 && p.y.mean() > kJammedFloor;
}

bool in_strain_window(double gamma, double lo, double hi) {
    return (gamma >= lo || same_value(gamma, lo)) && (gamma <= hi || same_value(gamma, hi));
}

JammingDistanceFit jamming_distance_fit(const CsvTable& shear, const CsvTable& phij, double phi_max,
                                        bool sigma, double gamma_lo, double gamma_hi) {
    std::vector<double> strains;
    auto fit = [&](long leave_out) {
        std::vector<double> x, y;
        for (const JammingDistancePoint& q :
             jamming_distance_points(shear, phij, phi_max, sigma, leave_out))
            if (in_jamming_distance_fit(q, sigma) &&
                in_strain_window(q.gamma, gamma_lo, gamma_hi)) {
                x.push_back(q.x.mean()), y.push_back(q.y.mean());
                if (leave_out < 0) snap_to(strains, q.gamma);
            }
        return fit_power_law(x, y);
    };
    JammingDistanceFit out;
    out.fit = fit(-1);
    out.strains = static_cast<int>(strains.size());
    std::vector<long> reps;
    {
        const auto &r = phij.col("replica"), &pm = phij.col("phi_max");
        for (std::size_t k = 0; k < phij.rows(); ++k)
            if (same_value(pm[k], phi_max) &&
                std::find(reps.begin(), reps.end(), long(r[k])) == reps.end())
                reps.push_back(long(r[k]));
    }
    out.replicas = static_cast<int>(reps.size());
    if (reps.size() < 3 || out.fit.points < 3) return out;
    // Jackknife: se^2 = (n - 1) / n sum (theta_i - mean theta)^2 over the leave-one-out fits.
    std::vector<double> a, la;
    for (long rep : reps) {
        const PowerFit f = fit(rep);
        if (f.points < 3 || !(f.prefactor > 0)) return out;
        a.push_back(f.exponent);
        la.push_back(std::log(f.prefactor));
    }
    auto jack = [](const std::vector<double>& v) {
        double m = 0, s2 = 0;
        for (double t : v) m += t;
        m /= static_cast<double>(v.size());
        for (double t : v) s2 += (t - m) * (t - m);
        const double n = static_cast<double>(v.size());
        return std::sqrt((n - 1) / n * s2);
    };
    out.exponent_jackknife = jack(a);
    out.prefactor_rel_jackknife = jack(la);
    return out;
}

std::vector<StrainExponent> strain_exponents(const CsvTable& shear, double phi_max,
                                             const std::string& column, double lo, double hi,
                                             bool per_dphi) {
    const bool mu = column == "mu";
    shear.require({"phi_max", "dphi", "step", "gamma", "pressure"});
    if (!mu) shear.require({column});
    const auto &pm = shear.col("phi_max"), &dp = shear.col("dphi"), &gam = shear.col("gamma"),
               &pv = shear.col("pressure");
    const std::vector<double>& yv = shear.col(mu ? "sigma_xy" : column);
    std::map<double, StrainExponent> by;
    for_each_run(shear, [&](std::size_t k, std::size_t e) {
        if (!same_value(pm[k], phi_max) || (per_dphi && !(dp[k] > 0))) return;
        StrainExponent& h = by[dp[k]];
        h.dphi = dp[k];
        ++h.runs;
        std::vector<double> x, y;
        for (std::size_t r = k; r < e; ++r) {
            const double g = gam[r] - gam[k], xr = per_dphi ? g / dp[k] : g;
            // Jammed records only, judged by P for every column: kJammedFloor is a stress, and
            // U ~ 24 P^2 here, so a floor on U itself would drop jammed records up to P ~ 6e-6.
            if (!is_jammed(pv[r])) continue;
            const double v = mu ? yv[r] / pv[r] : yv[r];
            if (xr >= lo && xr <= hi && v > 0) x.push_back(g), y.push_back(v);
        }
        if (x.size() < 3) return;
        h.exponent.add(fit_power_law(x, y).exponent);
    });
    std::vector<StrainExponent> out;
    for (auto& [d, h] : by) out.push_back(h);
    return out;
}

std::vector<JammingBoundary> jamming_boundaries(const CsvTable& shear, double phi_max,
                                                double late_from, int persist) {
    shear.require({"phi_max", "dphi", "step", "gamma", "pressure", "phi"});
    const auto &pm = shear.col("phi_max"), &dp = shear.col("dphi"), &gam = shear.col("gamma"),
               &pr = shear.col("pressure"), &ph = shear.col("phi");
    std::map<std::pair<double, bool>, JammingBoundary> by;
    for_each_run(shear, [&](std::size_t k, std::size_t e) {
        if (!same_value(pm[k], phi_max)) return;
        const bool start = is_jammed(pr[k]);
        JammingBoundary& b = by[{dp[k], start}];
        b.dphi = dp[k];
        b.starts_jammed = start;
        ++b.runs;
        b.phi.add(ph[k]);
        double first = NAN;
        int late = 0, late_jammed = 0;
        std::size_t run_from = 0;  // first record of the current stretch of changed records
        for (std::size_t r = k + 1; r < e; ++r) {
            const double g = gam[r] - gam[k];
            const bool jammed = is_jammed(pr[r]);
            if (jammed == start) {
                run_from = 0;
            } else {
                if (run_from == 0) run_from = r;
                // A change counts once it lasts `persist` records, or to the run's end.
                if (!std::isfinite(first) &&
                    (r + 1 - run_from >= std::size_t(persist) || r + 1 == e))
                    first = gam[run_from] - gam[k];
            }
            if (g >= late_from) ++late, late_jammed += jammed;
        }
        if (first > 0) b.log10_strain.add(std::log10(first));
        if (late > 0) b.late_jammed.add(double(late_jammed) / late);
    });
    std::vector<JammingBoundary> out;
    for (auto& [key, b] : by) out.push_back(b);
    return out;
}

NpDensity np_density(const CsvTable& np_shear, double phi_max, double late_from,
                     const CsvTable* phij) {
    np_shear.require({"phi_max", "step", "gamma", "phi"});
    const auto &pm = np_shear.col("phi_max"), &gam = np_shear.col("gamma"),
               &ph = np_shear.col("phi");
    NpDensity d;
    // replica -> (its phi_J0, phi_J at the strain compared).
    std::map<long, std::pair<double, double>> pj;
    if (phij) {
        phij->require({"replica", "phi_max", "phi_j0", "gamma", "phi_j"});
        const auto &rep = phij->col("replica"), &ppm = phij->col("phi_max"),
                   &pj0 = phij->col("phi_j0"), &pg = phij->col("gamma"), &pv = phij->col("phi_j");
        // The largest strain of phij.csv that the runs reached (else its largest).
        double reached = 0;
        for_each_run(np_shear, [&](std::size_t k, std::size_t e) {
            if (same_value(pm[k], phi_max)) reached = std::max(reached, gam[e - 1] - gam[k]);
        });
        double largest = NAN;
        for (std::size_t k = 0; k < phij->rows(); ++k) {
            if (!same_value(ppm[k], phi_max)) continue;
            if (!(pg[k] <= largest)) largest = pg[k];
            if (pg[k] <= reached * (1 + 1e-9) && !(pg[k] <= d.phi_j_gamma)) d.phi_j_gamma = pg[k];
        }
        if (!std::isfinite(d.phi_j_gamma)) d.phi_j_gamma = largest;
        for (std::size_t k = 0; k < phij->rows(); ++k)
            if (same_value(ppm[k], phi_max) && same_value(pg[k], d.phi_j_gamma)) {
                d.phi_j.add(pv[k]);
                pj[long(rep[k])] = {pj0[k], pv[k]};
            }
    }
    const bool pairable = phij && np_shear.has("replica") && np_shear.has("phi_j0");
    for_each_run(np_shear, [&](std::size_t k, std::size_t e) {
        if (!same_value(pm[k], phi_max)) return;
        ++d.runs;
        d.start.add(ph[k]);
        MeanError late;
        for (std::size_t r = k; r < e; ++r)
            if (gam[r] - gam[k] >= late_from) late.add(ph[r]);
        if (late.count() == 0) return;
        d.late.add(late.mean());
        if (!pairable) return;
        const auto it = pj.find(long(np_shear.col("replica")[k]));
        if (it != pj.end() && same_value(it->second.first, np_shear.col("phi_j0")[k]))
            d.paired.add(late.mean() - it->second.second);
    });
    return d;
}

YieldStressFit yield_stress_fit(const std::vector<const std::vector<Aggregate>*>& tables,
                                double phi_js) {
    YieldStressFit out;
    for (const std::vector<Aggregate>* t : tables)
        for (const Aggregate& a : *t)
            if (a.phi.mean > phi_js && a.yield_stress.mean > kYieldFloor) {
                out.x.push_back(a.phi.mean - phi_js);
                out.y.push_back(a.yield_stress.mean);
            }
    out.fit = fit_power_law(out.x, out.y);
    return out;
}

}  // namespace jam::sweep
