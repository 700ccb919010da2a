#include "engine/analysis/force_stats.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"

namespace jam {

std::vector<std::string> ForceStatsParams::problems() const {
    std::vector<std::string> out;
    if (bins < 1 || bins > 100000)
        out.push_back("bins must be 1..100000 (got " + std::to_string(bins) + ")");
    if (!(max_ratio >= 0)) out.push_back("max_ratio must be >= 0 (0: automatic)");
    if (!(min_force >= 0)) out.push_back("min_force must be >= 0");
    return out;
}

namespace {

Fabric fabric_of(const ContactList& cl, double lo, double hi) {  // contacts with lo < f <= hi
    Fabric fb;
    for (const Contact& c : cl) {
        if (!(c.force > lo && c.force <= hi)) continue;
        const double r = c.rij.norm();
        if (!(r > 0)) continue;
        const Vec2 u = c.rij / r;
        fb.tensor += u * u.transpose();
        ++fb.contacts;
    }
    if (fb.contacts == 0) return fb;
    fb.tensor /= fb.contacts;
    const Eigen::SelfAdjointEigenSolver<Mat2> es(fb.tensor);
    fb.anisotropy = es.eigenvalues()(1) - es.eigenvalues()(0);
    const Vec2 major = es.eigenvectors().col(1);
    double deg = std::atan2(major.y(), major.x()) * 180.0 / kPi;
    if (deg <= -90) deg += 180;
    if (deg > 90) deg -= 180;
    fb.angle_deg = deg;
    return fb;
}

}  // namespace

Fabric fabric_tensor(const ContactList& contacts, double min_force) {
    return fabric_of(contacts, min_force, std::numeric_limits<double>::infinity());
}

ForceStats force_stats(const Frame& frame, const ForceStatsParams& p) {
    throw_if_problems(p.problems(), "force statistics");
    ForceStats s;
    const ContactList& cl = frame.contacts;
    double sum = 0, sum_rf = 0;
    for (const Contact& c : cl) {
        if (!(c.force > p.min_force)) continue;
        ++s.n_contacts;
        sum += c.force;
        sum_rf += c.rij.norm() * c.force;
        s.max = std::max(s.max, c.force);
    }
    s.tail_thresholds = p.tail_thresholds;
    s.tail_fraction.assign(p.tail_thresholds.size(), 0.0);
    if (s.n_contacts == 0) return s;
    s.mean = sum / s.n_contacts;
    s.max_ratio = s.max / s.mean;
    const double hi = p.max_ratio > 0 ? p.max_ratio : s.max_ratio;
    const double w = hi / p.bins;
    s.edges.resize(p.bins + 1);
    for (int k = 0; k <= p.bins; ++k) s.edges[k] = k * w;
    s.count.assign(p.bins, 0);
    double strong_f = 0, strong_rf = 0, tail_sum = 0;
    int tail_n = 0;
    for (const Contact& c : cl) {
        if (!(c.force > p.min_force)) continue;
        const double x = c.force / s.mean;
        // Contacts above `hi` (a fixed max_ratio) fall outside the histogram but not the tail.
        const int k = std::min(static_cast<int>(x / w), p.bins - 1);
        if (x <= hi) ++s.count[k];
        for (size_t t = 0; t < s.tail_thresholds.size(); ++t)
            if (x > s.tail_thresholds[t]) s.tail_fraction[t] += 1.0;
        if (x > 1.0) {
            ++s.n_strong;
            strong_f += c.force;
            strong_rf += c.rij.norm() * c.force;
            tail_sum += x - 1.0;
            ++tail_n;
        } else {
            ++s.n_weak;
        }
    }
    s.density.resize(p.bins);
    for (int k = 0; k < p.bins; ++k) s.density[k] = s.count[k] / (double(s.n_contacts) * w);
    for (double& f : s.tail_fraction) f /= s.n_contacts;
    s.tail_beta = tail_n > 0 && tail_sum > 0 ? tail_n / tail_sum : 0.0;
    s.strong_force_share = strong_f / sum;
    s.strong_pressure_share = sum_rf > 0 ? strong_rf / sum_rf : 0.0;
    const double inf = std::numeric_limits<double>::infinity();
    s.all = fabric_of(cl, p.min_force, inf);
    s.strong = fabric_of(cl, std::max(p.min_force, s.mean), inf);
    s.weak = fabric_of(cl, p.min_force, s.mean);
    return s;
}

}  // namespace jam
