#include "engine/configuration.hpp"

#include <cmath>

#include "engine/errors.hpp"
#include "engine/rng.hpp"

namespace jam {

double Configuration::disk_area() const { return kPi / 4.0 * diameters.squaredNorm(); }

double Configuration::packing_fraction() const { return disk_area() / box.area(); }

std::vector<std::string> Configuration::problems() const {
    std::vector<std::string> out;
    const auto n = diameters.size();
    if (n < 2)
        out.push_back("a packing needs at least 2 particles (got " + std::to_string(n) + ")");
    if (positions.cols() != n)
        out.push_back("positions has " + std::to_string(positions.cols()) + " columns for " +
                      std::to_string(n) + " diameters");
    if (species.size() != n) out.push_back("species list length differs from diameter count");
    if (images.cols() != n) out.push_back("image list length differs from diameter count");
    if (!positions.allFinite()) out.push_back("positions contain non-finite values");
    for (Eigen::Index j = 0; j < n; ++j) {
        if (!(diameters[j] > 0) || !std::isfinite(diameters[j])) {
            out.push_back("diameter of particle " + std::to_string(j) +
                          " must be finite and positive (got " + std::to_string(diameters[j]) +
                          ")");
            break;
        }
    }
    if (n > 0 && out.empty()) {
        const double dmax = diameters.maxCoeff();
        if (box.lx() < 2 * dmax || box.ly() < 2 * dmax)
            out.push_back("box " + std::to_string(box.lx()) + " x " + std::to_string(box.ly()) +
                          " is smaller than twice the largest diameter " + std::to_string(dmax) +
                          " (the contact cut-off)");
    }
    return out;
}

void Configuration::validate() const { throw_if_problems(problems(), "invalid configuration"); }

void Configuration::set_packing_fraction(double phi) {
    if (!(phi > 0 && phi < 10 && std::isfinite(phi)))
        throw InputError("packing fraction must be in (0, 10) (got " + std::to_string(phi) + ")");
    const double factor = std::sqrt(packing_fraction() / phi);
    box.scale_affine(positions, factor);
}

void Configuration::wrap() { box.wrap_all(positions, &images); }

std::vector<std::string> RandomPackingParams::problems() const {
    std::vector<std::string> out;
    if (n < 2) out.push_back("n must be at least 2 (got " + std::to_string(n) + ")");
    if (!(phi > 0 && phi < 10))
        out.push_back("phi must be in (0, 10) (got " + std::to_string(phi) + ")");
    if (!(size_ratio > 0)) out.push_back("size ratio must be positive");
    if (!(large_fraction >= 0 && large_fraction <= 1))
        out.push_back("large fraction must be in [0, 1]");
    if (!(aspect > 0)) out.push_back("aspect must be positive");
    return out;
}

Configuration random_packing(const std::vector<double>& diameters, double phi, Rng& rng,
                             double aspect) {
    Configuration c;
    const auto n = static_cast<Eigen::Index>(diameters.size());
    c.diameters = Eigen::Map<const VecX>(diameters.data(), n);
    c.species = Eigen::VectorXi::Zero(n);
    if (n > 0) {
        const double dmin = c.diameters.minCoeff();
        for (Eigen::Index j = 0; j < n; ++j) c.species[j] = c.diameters[j] > dmin * (1 + 1e-12);
    }
    if (!(phi > 0 && phi < 10))
        throw InputError("phi must be in (0, 10) (got " + std::to_string(phi) + ")");
    const double area = c.disk_area() / phi;
    const double lx = std::sqrt(area / aspect);
    c.box = Box(lx, lx * aspect);
    c.positions.resize(2, n);
    c.images = Images::Zero(2, n);
    for (Eigen::Index j = 0; j < n; ++j) {
        c.positions(0, j) = rng.uniform() * c.box.lx();
        c.positions(1, j) = rng.uniform() * c.box.ly();
    }
    c.validate();
    return c;
}

Configuration random_packing(const RandomPackingParams& p) {
    throw_if_problems(p.problems(), "packing random");
    const int n_large = static_cast<int>(std::floor(p.n * p.large_fraction + 1e-9));
    std::vector<double> d(p.n, 1.0);
    for (int j = p.n - n_large; j < p.n; ++j) d[j] = p.size_ratio;
    Rng rng(p.seed);
    return random_packing(d, p.phi, rng, p.aspect);
}

}  // namespace jam
