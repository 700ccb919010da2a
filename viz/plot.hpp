// A small 2D plotting module rendered by the same GL stack: line and scatter series with linear
// or log axes, ticks, labels, a legend, and a heat map (e.g. sigma_xy(phi, gamma), paper Fig. 4)
// with a colour bar. Data go through the Painter's capsule and disk pipelines (any number of
// points); only text and decorations go through ImGui.
//   Plot p; p.x = {"γ", true}; p.y = {"σ_xy", true};
//   p.series.push_back({"Δφ = 1e-3", gammas, sigmas});
//   write_png(render_plot(p, renderer), "fig.png");
#pragma once

#include <string>
#include <vector>

#include "viz/colormap.hpp"
#include "viz/image.hpp"

namespace jam::viz {

class Renderer;

enum class SeriesStyle { Line, Scatter, LineAndMarkers };

struct Series {
    std::string name;          // legend entry (empty: not listed)
    std::vector<double> x, y;  // same length; non-finite points (and <= 0 on log axes) break
                               // the line
    SeriesStyle style = SeriesStyle::Line;
    Rgba color{0, 0, 0, 0};  // alpha 0: the categorical palette by series index
    float line_px = 2.5f;    // line width, pixels
    float marker_px = 5.f;   // marker radius, pixels
    bool dashed = false;
};

struct Axis {
    std::string label;
    bool log = false;
    double min = 0, max = 0;  // max <= min: automatic (data range, padded)
};

// Cells uniform in the axes' scales (log-spaced on a log axis) over [x0, x1] x [y0, y1];
// z has nx * ny values, row-major with y slowest (z[iy * nx + ix]); NaN cells are left blank.
struct HeatMap {
    int nx = 0, ny = 0;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    std::vector<double> z;
    ColorMap map = ColorMap::Viridis;
    ColorRange range{0, 0};  // hi <= lo: data min..max (log: positive min..max)
    bool log_z = false;
    std::string label;  // colour-bar label
};

// Auto: the corner (top right, top left, bottom right, bottom left, in that order on a tie)
// whose legend box covers the fewest drawn data points (line vertices, segment midpoints,
// markers).
enum class LegendPos { TopRight, TopLeft, BottomRight, BottomLeft, None, Auto };

struct Plot {
    int width = 1200, height = 900;  // pixels
    std::string title;
    Axis x, y;
    std::vector<Series> series;
    std::vector<HeatMap> heat_maps;  // at most one is drawn (the first)
    LegendPos legend = LegendPos::TopRight;
    bool grid = true;
    float font_px = 0;  // 0: height / 38, at least 13
    Rgba background{255, 255, 255, 255};
    std::vector<std::string> problems() const;
};

// Renders with `renderer`'s context (create the Renderer on the calling thread).
Image render_plot(const Plot& plot, Renderer& renderer);

}  // namespace jam::viz
