// A packing drawn for the terminal: a small software rasteriser (disks with their periodic
// images, coloured by species, rattlers grey) and the encoding of an image as Unicode upper
// half blocks, one character = two pixels stacked (foreground = top, background = bottom), in
// 24-bit colour or the xterm 256-colour cube. Pure functions, no terminal state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/frame.hpp"

namespace jam::tui {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // 3 * width * height, row 0 = top
    void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);
    const std::uint8_t* at(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// The whole cell [0, L_x) x [0, L_y) fitted into width x height pixels (aspect kept, centred).
RgbImage rasterize_preview(const Frame& frame, int width, int height);

enum class ColorDepth { TrueColor, Ansi256, None };
// Terminal colour support from the environment: NO_COLOR -> None; COLORTERM truecolor/24bit ->
// TrueColor; otherwise Ansi256 (or None if `colors` < 256 and != 0 is reported).
ColorDepth detect_color_depth(int colors);

// xterm 256-colour index nearest to an RGB colour (6x6x6 cube or the grey ramp).
int ansi256(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// Escape sequences that draw `img` (height must be even) with its top-left character at 1-based
// terminal row/column (row0, col0). Ends with an attribute reset.
std::string halfblock_ansi(const RgbImage& img, int row0, int col0, ColorDepth depth);

// Monochrome fallback: one character per cell from a density ramp (" .:-=+*#%@").
std::vector<std::string> ascii_preview(const RgbImage& img);

}  // namespace jam::tui
