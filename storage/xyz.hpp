// Extended XYZ (the ASE / OVITO / QUIP convention), 2D embedded in 3D with z = 0:
//
//   N
//   Lattice="L_x 0 0 gamma*L_y L_y 0 0 0 1" Properties=species:S:1:pos:R:3:radius:R:1:image:I:2
//        strain=<gamma, %.17g> pbc="T T F"
//   S x y 0 r nx ny
//
// The second lattice vector carries the accumulated shear (so OVITO draws the sheared cell);
// strain= gives gamma exactly. Species labels: 0 -> "S" (small), 1 -> "L" (large), k -> "T<k>".
#pragma once

#include <map>
#include <string>

#include "engine/configuration.hpp"

namespace jam::io {

struct XyzReadOptions {
    // Diameter (sigma_S) per species name, used when the file has neither radius nor diameter.
    std::map<std::string, double> species_diameters;
};

// Reads the first frame. Requires Lattice with a = (L_x, 0, 0), b = (b_x, L_y, 0). Species
// "S", "L", "T<k>" and integers map to their labels; other names get labels 0, 1, ... in order
// of first appearance. Radius or diameter column (or species_diameters) required.
Configuration read_xyz(const std::string& path, const XyzReadOptions& options = {});

// Refuses an existing file unless overwrite. %.17g everywhere: read_xyz returns the same bits.
void write_xyz(const std::string& path, const Configuration& c, bool overwrite = false);

}  // namespace jam::io
