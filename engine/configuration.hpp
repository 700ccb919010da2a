// A packing: positions, diameters, species and the box. A plain copyable value; nothing caches it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/box.hpp"
#include "engine/math.hpp"

namespace jam {

class Rng;

struct Configuration {
    Positions positions;  // 2 x N, lab frame; may lie outside the primary cell between
                          // neighbour-list rebuilds (wrapped() gives the wrapped copy)
    Images images;        // 2 x N, periodic image counters (n_x, n_y) for unwrapped trajectories
    VecX diameters;       // N, in units of sigma_S
    Eigen::VectorXi species;  // N, 0 = small, 1 = large (free labels for arbitrary lists)
    Box box;

    int size() const { return static_cast<int>(diameters.size()); }
    // phi = (pi/4) sum_j s_j^2 / area.
    double packing_fraction() const;
    // Sum of disk areas.
    double disk_area() const;
    // Every problem at once (empty = valid).
    std::vector<std::string> problems() const;
    // Throws InputError listing every problem.
    void validate() const;
    // Affinely rescales the box and positions to reach packing fraction phi.
    void set_packing_fraction(double phi);
    // Wraps positions into the primary cell, updating images.
    void wrap();
    Configuration wrapped() const {
        Configuration w = *this;
        w.wrap();
        return w;
    }

    bool operator==(const Configuration& o) const {
        return box == o.box && positions == o.positions && diameters == o.diameters &&
               species == o.species && images == o.images;
    }
};

// Parameters of a random binary packing (defaults: the paper's 50:50, sigma_L/sigma_S = 1.4).
struct RandomPackingParams {
    int n = 1156;
    double phi = 0.8395;
    double size_ratio = 1.4;      // sigma_L / sigma_S
    double large_fraction = 0.5;  // fraction of large particles (rounded down to whole particles)
    double aspect = 1.0;          // L_y / L_x
    std::uint64_t seed = 1;
    std::vector<std::string> problems() const;
};

// Uniformly random positions (overlaps allowed: a minimiser removes them) at the given phi.
// Species are assigned in a fixed pattern (first n_small small) so the composition is exact.
Configuration random_packing(const RandomPackingParams& p);

// A packing from an explicit diameter list at packing fraction phi.
Configuration random_packing(const std::vector<double>& diameters, double phi, Rng& rng,
                             double aspect = 1.0);

}  // namespace jam
