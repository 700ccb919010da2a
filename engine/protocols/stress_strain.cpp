#include "engine/protocols/stress_strain.hpp"

#include <cmath>

namespace jam {

std::vector<double> friction_coefficient(const std::vector<ShearRecord>& records) {
    std::vector<double> mu;
    mu.reserve(records.size());
    for (const ShearRecord& r : records)
        mu.push_back(r.pressure > 0 ? r.sigma_xy / r.pressure : 0.0);
    return mu;
}

double crossover_strain(const std::vector<ShearRecord>& records, double slope) {
    if (records.size() < 4) return NAN;
    const double g0 = records.front().gamma;
    const double mu0 =
        records.front().pressure > 0 ? records.front().sigma_xy / records.front().pressure : 0;
    std::vector<double> lg, lm;
    for (size_t k = 1; k < records.size(); ++k) {
        const ShearRecord& r = records[k];
        const double g = r.gamma - g0;
        if (!(r.pressure > 0) || !(g > 0)) break;  // unjammed from here on
        const double mu = r.sigma_xy / r.pressure - mu0;
        if (!(mu > 0)) break;
        lg.push_back(std::log(g));
        lm.push_back(std::log(mu));
    }
    double prev_s = NAN, prev_g = NAN;
    for (size_t k = 1; k + 1 < lg.size(); ++k) {
        const double s = (lm[k + 1] - lm[k - 1]) / (lg[k + 1] - lg[k - 1]);
        if (s < slope) {
            if (!std::isfinite(prev_s)) return std::exp(lg[k]);
            const double t = (prev_s - slope) / (prev_s - s);  // linear in log gamma
            return std::exp(prev_g + t * (lg[k] - prev_g));
        }
        prev_s = s;
        prev_g = lg[k];
    }
    return NAN;
}

JammingChange jamming_change(const std::vector<ShearRecord>& records, double p_jammed,
                             double window) {
    JammingChange out;
    if (records.size() < 2) return out;
    const double g0 = records.front().gamma, g1 = records.back().gamma;
    const double span = g1 - g0;
    long n0 = 0, j0 = 0, n1 = 0, j1 = 0;
    for (const ShearRecord& r : records) {
        const double x = span > 0 ? (r.gamma - g0) / span : 0;
        if (x <= window) ++n0, j0 += r.pressure > p_jammed;
        if (x >= 1 - window) ++n1, j1 += r.pressure > p_jammed;
    }
    out.jammed_fraction_start = n0 ? double(j0) / n0 : 0;
    out.jammed_fraction_end = n1 ? double(j1) / n1 : 0;
    return out;
}

}  // namespace jam
