// One contact (overlapping pair) of a configuration.
#pragma once

#include <vector>

#include "engine/math.hpp"

namespace jam {

struct Contact {
    int i = 0, j = 0;    // particle indices, i < j
    Vec2 rij;            // minimum-image r_j - r_i
    double overlap = 0;  // 1 - r/s_ij (dimensionless, > 0 in contact)
    double force = 0;    // normal force magnitude -dU/dr (> 0: repulsive)
};

using ContactList = std::vector<Contact>;

}  // namespace jam
