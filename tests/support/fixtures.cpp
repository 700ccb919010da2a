#include "support/fixtures.hpp"

#include <cmath>

namespace jam::test {

Configuration triangular_lattice(int nx, int ny, double a) {
    Configuration c;
    const int n = nx * ny;
    c.box = Box(nx * a, ny * a * std::sqrt(3.0) / 2);
    c.positions.resize(2, n);
    c.diameters = VecX::Ones(n);
    c.species = Eigen::VectorXi::Zero(n);
    c.images = Images::Zero(2, n);
    for (int r = 0; r < ny; ++r)
        for (int q = 0; q < nx; ++q)
            c.positions.col(r * nx + q) << (q + 0.5 * (r % 2)) * a, r * a * std::sqrt(3.0) / 2;
    return c;
}

Configuration random_config(int n, double phi, std::uint64_t seed, double strain) {
    RandomPackingParams p;
    p.n = n;
    p.phi = phi;
    p.seed = seed;
    Configuration c = random_packing(p);
    c.box.set_strain(strain);
    c.wrap();
    return c;
}

double total_energy(Configuration c, const Potential& pot) {
    EnergyModel m(pot);
    return m.energy(c).energy;
}

double central_diff(const std::function<double(double)>& f, double x, double h) {
    return (f(x + h) - f(x - h)) / (2 * h);
}

}  // namespace jam::test
