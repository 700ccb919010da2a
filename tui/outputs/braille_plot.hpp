// Terminal plots in Unicode braille: each character cell holds 2 x 4 dots, so a 60 x 15 cell
// plot has 120 x 60 points. Pure text out (UTF-8), used by `plot` and the dashboard.
#pragma once

#include <string>
#include <vector>

namespace jam::tui {

struct BrailleOptions {
    int cols = 60, rows = 15;   // plot area in character cells (axis labels come on top)
    bool log_x = false, log_y = false;  // non-positive values are skipped on a log axis
    std::string title;
    // Noise shown as zero (linear y only; 0: off). The y range then always contains 0 and spans
    // at least zero_floor, so round-off (P ~ 1e-14 of an unjammed state) is drawn as a flat line
    // at 0, not auto-scaled into a signal; if every |y| < zero_floor, a line under the title
    // says "<zero_name> = 0 (|y| < floor)".
    double zero_floor = 0;
    std::string zero_name = "y";
};

// The floor below which a plotted quantity is zero within the minimiser's noise (mean |f| <
// 1e-14 leaves P and sigma_xy ~ 1e-14, U/N ~ 1e-28), or 0 for quantities with no floor
// (z, phi, contacts). A jammed state near phi_J has P ~ 0.3 dphi: > 1e-10 needs dphi > 3e-10.
double zero_floor_for(const std::string& quantity);
// The note a plot of `quantity` shows when every |y| is below its floor.
std::string zero_note(const std::string& quantity, double floor);

struct BrailleSeries {
    std::vector<double> x, y;
};

// A plot of several series on one pair of axes: series[0] in front, the rest behind (the
// dashboard dims them). lines is the whole text, as braille_plot's; the canvas rows are
// lines[canvas_line + r], starting after canvas_col display columns, and front/back hold the
// dot bits (U+2800 + bits) of each canvas cell for the two layers (rows x cols).
struct BrailleFigure {
    std::vector<std::string> lines;
    int canvas_line = 0, canvas_col = 0;
    std::vector<std::vector<unsigned char>> front, back;
};
BrailleFigure braille_figure(const std::vector<BrailleSeries>& series, const BrailleOptions& o);
// UTF-8 of the braille cell with these dot bits.
std::string braille_cell(unsigned char bits);

// A canvas of dots; set() ignores points outside.
class BrailleCanvas {
public:
    BrailleCanvas(int cols, int rows);
    int width() const { return 2 * cols_; }   // dots
    int height() const { return 4 * rows_; }  // dots
    void set(int x, int y);                   // y = 0 at the top
    void line(int x0, int y0, int x1, int y1);
    std::string row(int r) const;             // UTF-8 text of character row r
    unsigned char bits(int c, int r) const { return cells_[static_cast<size_t>(r) * cols_ + c]; }

private:
    int cols_, rows_;
    std::vector<unsigned char> cells_;
};

// The plot as lines of text: title, the canvas with a y axis on the left, an x axis line.
// Returns a single line "(no data)" if nothing can be drawn.
std::vector<std::string> braille_plot(const std::vector<double>& x, const std::vector<double>& y,
                                      const BrailleOptions& o);

}  // namespace jam::tui
