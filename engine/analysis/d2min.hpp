// Plastic rearrangements between two frames of one packing: the non-affine displacement
// field, D2_min per particle (Falk & Langer, PRE 57, 7192 (1998)) and the contacts made and
// broken.
//
// The global affine map F takes the `from` cell onto the `to` cell: lattice vectors (L_x, 0)
// and (gamma L_y, L_y) of the one onto those of the other (shear strain change and any area
// change, as in constant-pressure runs). Displacements are minimum images in the `to` box, so
// they are right while every particle moves less than half a box length non-affinely.
//
// D2_min of particle i (Falk & Langer, Eqs. 2.11-2.14): with d0_j = r_j - r_i in `from` and
// d_j the same pair in `to` (minimum images), for the neighbours j with |d0_j| < radius,
//   X = sum_j d_j d0_j^T,  Y = sum_j d0_j d0_j^T,  J = X Y^-1 (the best local affine map),
//   D2_min = sum_j |d_j - J d0_j|^2   (sigma_S^2; not divided by the neighbour count).
// An affine deformation gives 0 to round-off whatever F is.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/frame.hpp"

namespace jam {

struct D2minParams {
    double radius = 2.5;  // neighbourhood radius (sigma_S); Falk & Langer use 2.5 particle sizes
    std::vector<std::string> problems() const;
};

struct D2minResult {
    std::vector<double> d2min;       // per particle (sigma_S^2); 0 where it is undefined
    std::vector<int> neighbours;     // neighbours within the radius in `from`
    std::vector<bool> defined;       // false: fewer than 2 neighbours not on one line
    Positions nonaffine;             // 2 x N: r_to - F r_from, minimum image (sigma_S)
    Mat2 affine = Mat2::Identity();  // F
    double mean = 0, max = 0;        // over particles where defined
    int argmax = -1;
    double nonaffine_mean = 0, nonaffine_max = 0;  // |nonaffine| over all particles
    // Contacts (i < j) present in `to` and not in `from`, and the other way round.
    std::vector<std::pair<int, int>> made, broken;
};

// The global affine map from box `a` to box `b` (Lees-Edwards: uses the exact strains).
Mat2 affine_map(const Box& a, const Box& b);

// Throws InputError if the frames hold different particle counts.
D2minResult d2min(const Frame& from, const Frame& to, const D2minParams& p = {});

// The indices of the (at most) k particles with the largest D2_min, largest first.
std::vector<int> largest_d2min(const D2minResult& r, int k);

}  // namespace jam
