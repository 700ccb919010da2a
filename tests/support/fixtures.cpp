#include "support/fixtures.hpp"

namespace jam::test {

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
