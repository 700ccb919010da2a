// The overlay's pieces, drawn into an ImGui draw list (internal to jam_viz; used by overlay.cpp
// and plot.cpp). Every function returns the y pixel just below what it drew.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "viz/colormap.hpp"
#include "viz/overlay.hpp"
#include "viz/painter.hpp"
#include "viz/scene.hpp"

namespace jam::viz {

ImU32 im_color(Rgba c);

struct PanelPainter {
    ImDrawList* dl;
    ImFont* font;
    float fpx;  // font size, pixels

    ImVec2 text_size(const std::string& s, float scale = 1) const;
    // Text with its top-left corner (align 0), centre (0.5) or right end (1) at x.
    void text(float x, float y, const std::string& s, ImU32 col, float align = 0,
              float scale = 1) const;
    // Text turned 90 degrees counter-clockwise, centred on (cx, cy) (y-axis labels).
    void text_vertical(float cx, float cy, const std::string& s, ImU32 col) const;

    // compact: step, strain, P, sigma_xy, Z only (small pictures).
    float hud(const Frame& f, const std::string& title, PixelRect col, bool backing,
              bool compact = false) const;
    // value_max above range.hi (linear bars): a line says the colours are clipped there.
    float color_bar(PixelRect at, ColorMap map, const ColorRange& range, const std::string& label,
                    bool backing, double value_max = 0) const;
    // A categorical key: title, then a swatch and a text per entry.
    float key(PixelRect at, const std::string& title, const std::vector<KeyEntry>& entries,
              bool backing) const;
    // One line of text in the legend column (what a bar would show, said in words).
    float note(PixelRect at, const std::string& text, bool backing) const;
    void scale_bar(const View& view, PixelRect scene) const;
    void stress_strain(PixelRect r, const StressStrainHistory& h, double strain, double sigma,
                       bool log_gamma, bool log_sigma, bool backing) const;
};

}  // namespace jam::viz
