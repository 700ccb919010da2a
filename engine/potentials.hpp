// Pair potentials between soft disks j, k at centre distance r with contact distance
// s = (s_j + s_k) / 2. Each is a tiny pure struct; a new potential touches this file and one test.
// energy: U(r) for r < s, 0 beyond; dudr: dU/dr (negative: repulsive). Units: eps, sigma_S.
#pragma once

#include <cmath>
#include <string>
#include <variant>

namespace jam {

struct PairTerm {
    double energy;
    double dudr;
};

// U = eps/2 (1 - r/s)^2: the paper's harmonic contact (Durian, PRL 75, 4780 (1995)).
struct Harmonic {
    double eps = 1.0;
    PairTerm evaluate(double r, double s) const { return evaluate_inv(r, 1.0 / s); }
    // The same with the inverse contact distance given (no division in the force loop).
    PairTerm evaluate_inv(double r, double inv_s) const {
        const double d = 1.0 - r * inv_s;
        return {0.5 * eps * d * d, -eps * d * inv_s};
    }
    double stiffness(double r, double s) const {  // d2U/dr2
        (void)r;
        return eps / (s * s);
    }
};

// U = eps/alpha (1 - r/s)^alpha: alpha = 2 is harmonic, alpha = 5/2 Hertzian (O'Hern et al.,
// PRE 68, 011306 (2003)).
struct PowerLaw {
    double eps = 1.0;
    double alpha = 2.5;
    PairTerm evaluate(double r, double s) const { return evaluate_inv(r, 1.0 / s); }
    PairTerm evaluate_inv(double r, double inv_s) const {
        const double d = 1.0 - r * inv_s;
        const double dam1 = std::pow(d, alpha - 1.0);
        return {eps / alpha * dam1 * d, -eps * dam1 * inv_s};
    }
    double stiffness(double r, double s) const {
        const double d = 1.0 - r / s;
        return eps * (alpha - 1.0) * std::pow(d, alpha - 2.0) / (s * s);
    }
};

using Potential = std::variant<Harmonic, PowerLaw>;

// alpha == 2 gives the exact Harmonic struct (fast path); anything else PowerLaw.
inline Potential make_potential(double alpha, double eps = 1.0) {
    if (alpha == 2.0) return Harmonic{eps};
    return PowerLaw{eps, alpha};
}

inline double potential_alpha(const Potential& p) {
    return std::visit(
        [](const auto& q) -> double {
            if constexpr (std::is_same_v<std::decay_t<decltype(q)>, Harmonic>)
                return 2.0;
            else
                return q.alpha;
        },
        p);
}

inline double potential_eps(const Potential& p) {
    return std::visit([](const auto& q) { return q.eps; }, p);
}

}  // namespace jam
