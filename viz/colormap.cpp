#include "viz/colormap.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "engine/errors.hpp"

namespace jam::viz {

namespace {
#include "viz/colormap_tables.inc"

const unsigned char* table(ColorMap m) {
    switch (m) {
        case ColorMap::Viridis:
            return k_viridis;
        case ColorMap::Magma:
            return k_magma;
        case ColorMap::Inferno:
            return k_inferno;
        case ColorMap::Plasma:
            return k_plasma;
        case ColorMap::Cividis:
            return k_cividis;
        case ColorMap::RdBu:
            return k_rdbu;
        case ColorMap::Gray:
            return k_gray;
    }
    return k_viridis;
}
constexpr ColorMap kAll[] = {ColorMap::Viridis, ColorMap::Magma,   ColorMap::Inferno,
                             ColorMap::Plasma,  ColorMap::Cividis, ColorMap::RdBu,
                             ColorMap::Gray};
}  // namespace

const char* to_string(ColorMap m) {
    switch (m) {
        case ColorMap::Viridis:
            return "viridis";
        case ColorMap::Magma:
            return "magma";
        case ColorMap::Inferno:
            return "inferno";
        case ColorMap::Plasma:
            return "plasma";
        case ColorMap::Cividis:
            return "cividis";
        case ColorMap::RdBu:
            return "rdbu";
        case ColorMap::Gray:
            return "gray";
    }
    return "?";
}

ColorMap parse_color_map(const std::string& name) {
    std::string s = name;
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    std::string valid;
    for (ColorMap m : kAll) {
        if (s == to_string(m)) return m;
        valid += std::string(valid.empty() ? "" : ", ") + to_string(m);
    }
    throw InputError("unknown colour map '" + name + "' (valid: " + valid + ")");
}

Rgba sample(ColorMap m, double t, std::uint8_t alpha) {
    if (!(t >= 0)) t = 0;  // also NaN
    if (t > 1) t = 1;
    const unsigned char* tab = table(m);
    const double x = t * 255.0;
    const int i = std::min(static_cast<int>(x), 254);
    const double f = x - i;
    auto ch = [&](int c) {
        return static_cast<std::uint8_t>(
            std::lround(tab[3 * i + c] * (1 - f) + tab[3 * (i + 1) + c] * f));
    };
    return {ch(0), ch(1), ch(2), alpha};
}

double ColorRange::normalize(double v) const {
    double t;
    if (log) {
        if (!(v > 0) || !(lo > 0) || !(hi > lo)) return 0;
        t = (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo));
    } else {
        t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
    }
    return std::clamp(t, 0.0, 1.0);
}

Rgba categorical(int index) {
    // Okabe-Ito: blue, vermillion, bluish green, orange, reddish purple, sky blue, yellow, black.
    static const Rgba kPal[] = {{0, 114, 178, 255},  {213, 94, 0, 255},    {0, 158, 115, 255},
                                {230, 159, 0, 255},  {204, 121, 167, 255}, {86, 180, 233, 255},
                                {240, 228, 66, 255}, {0, 0, 0, 255}};
    const int n = sizeof kPal / sizeof kPal[0];
    return kPal[((index % n) + n) % n];
}

Rgba mix(Rgba a, Rgba b, double t) {
    auto m = [&](std::uint8_t x, std::uint8_t y) {
        return static_cast<std::uint8_t>(std::lround(x * (1 - t) + y * t));
    };
    return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

}  // namespace jam::viz
