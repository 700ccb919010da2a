// Axis arithmetic shared by the overlay's stress-strain panel and the plot module: value ->
// pixel mapping (linear or log10), "nice" tick positions and compact tick labels.
#pragma once

#include <string>
#include <vector>

namespace jam::viz {

struct AxisMap {
    double lo = 0, hi = 1;  // data range (log axes: lo > 0)
    bool log = false;
    double p0 = 0, p1 = 1;  // pixel positions of lo and hi (p1 < p0 for a y axis)
    double operator()(double v) const;
    bool valid(double v) const { return !log || v > 0; }
};

struct Tick {
    double value;
    bool major;
    std::string label;  // empty for minor ticks
};

// Ticks inside [lo, hi]: about `target` labelled ticks at 1-2-5 steps (linear), or at decades
// with minor ticks at 2..9 (log; labelled "1e-3" style, every k-th decade when many).
std::vector<Tick> make_ticks(double lo, double hi, bool log, int target = 5);

// A padded data range covering [lo, hi]: 5% of the span (linear) or of the decades (log);
// degenerate spans are widened. A log range with lo <= 0 gets lo = hi/1000.
void pad_range(double& lo, double& hi, bool log, double frac = 0.05);

// Compact number text: "0", "0.25", "1.5e-04", "3e+02" (at most ~4 significant digits).
std::string format_number(double v, int digits = 3);

}  // namespace jam::viz
