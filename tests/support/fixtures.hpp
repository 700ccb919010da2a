// Small configuration builders and finite-difference helpers shared by the test suites.
#pragma once

#include <functional>

#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"

namespace jam::test {

// A random bidisperse packing of n disks at phi (overlapping; not minimised).
Configuration random_config(int n, double phi, std::uint64_t seed, double strain = 0.0);

// Equal unit disks on an nx x ny triangular lattice of spacing a (ny even), in the box that
// makes it periodic: they touch at a = 1, where phi = pi / (2 sqrt 3).
Configuration triangular_lattice(int nx, int ny, double a);

// Total energy of c with a fresh harmonic model (exact, no neighbour-list state carried over).
double total_energy(Configuration c, const Potential& pot = Harmonic{});

// Central difference of f at x with step h.
double central_diff(const std::function<double(double)>& f, double x, double h);

}  // namespace jam::test
