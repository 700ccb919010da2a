// Colour maps (sRGB tables generated from matplotlib by assets/palettes/generate_palettes.py)
// and the fixed colours of the scene.
#pragma once

#include <string>

#include "viz/image.hpp"

namespace jam::viz {

enum class ColorMap { Viridis, Magma, Inferno, Plasma, Cividis, RdBu, Gray };

const char* to_string(ColorMap m);
// Case-insensitive name ("viridis", ...). Throws InputError listing the valid names.
ColorMap parse_color_map(const std::string& name);

// Colour at t in [0, 1] (clamped; NaN maps to 0), linearly interpolated between table entries.
Rgba sample(ColorMap m, double t, std::uint8_t alpha = 255);

// Value range mapped onto [0, 1], linear or logarithmic (log needs lo > 0).
struct ColorRange {
    double lo = 0, hi = 1;
    bool log = false;
    // Position of v in [0, 1] (clamped).
    double normalize(double v) const;
};

// A categorical palette for species and plot series (colour-blind safe, Okabe & Ito 2008).
Rgba categorical(int index);

// Straight-alpha mix a*(1-t) + b*t of every channel.
Rgba mix(Rgba a, Rgba b, double t);

}  // namespace jam::viz
