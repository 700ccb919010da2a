#include "engine/energy_model.hpp"

namespace jam {

template <class Pot, bool kForces>
ForceResult EnergyModel::pair_loop(const Pot& pot, const Configuration& c, double* f,
                                   ContactList* out) {
    ForceResult res;
    const double* x = c.positions.data();
    const double lx = c.box.lx(), ly = c.box.ly(), shift = c.box.shift();
    double e = 0, vxx = 0, vxy = 0, vyy = 0;
    int nc = 0;
    for (const NeighborPair& p : list_.pairs()) {
        const double dx = x[2 * p.j] - x[2 * p.i] + p.nx * lx + p.ny * shift;
        const double dy = x[2 * p.j + 1] - x[2 * p.i + 1] + p.ny * ly;
        const double r2 = dx * dx + dy * dy;
        if (r2 >= p.s * p.s) continue;
        const double r = std::sqrt(r2);
        const PairTerm t = pot.evaluate(r, p.s);
        e += t.energy;
        const double fr = t.dudr / r;  // U'(r)/r
        vxx += dx * dx * fr;
        vxy += dx * dy * fr;
        vyy += dy * dy * fr;
        ++nc;
        if constexpr (kForces) {
            // Force on j is -U'(r) r_jk/r, on i the opposite.
            f[2 * p.j] -= fr * dx;
            f[2 * p.j + 1] -= fr * dy;
            f[2 * p.i] += fr * dx;
            f[2 * p.i + 1] += fr * dy;
        }
        if (out) out->push_back({p.i, p.j, Vec2(dx, dy), 1.0 - r / p.s, -t.dudr});
    }
    res.energy = e;
    res.virial << vxx, vxy, vxy, vyy;
    res.n_contacts = nc;
    return res;
}

ForceResult EnergyModel::compute(Configuration& c, Eigen::Ref<Positions> forces) {
    list_.update(c);
    forces.setZero();
    double* f = forces.data();
    return std::visit([&](const auto& pot) { return pair_loop<std::decay_t<decltype(pot)>, true>(pot, c, f, nullptr); }, pot_);
}

ForceResult EnergyModel::energy(Configuration& c) {
    list_.update(c);
    return std::visit([&](const auto& pot) { return pair_loop<std::decay_t<decltype(pot)>, false>(pot, c, nullptr, nullptr); }, pot_);
}

ContactList EnergyModel::contacts(Configuration& c) {
    list_.update(c);
    ContactList out;
    std::visit([&](const auto& pot) { pair_loop<std::decay_t<decltype(pot)>, false>(pot, c, nullptr, &out); }, pot_);
    return out;
}

double mean_force(const Eigen::Ref<const Positions>& forces) {
    if (forces.cols() == 0) return 0;
    return forces.colwise().norm().sum() / static_cast<double>(forces.cols());
}

}  // namespace jam
