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
};

// A canvas of dots; set() ignores points outside.
class BrailleCanvas {
public:
    BrailleCanvas(int cols, int rows);
    int width() const { return 2 * cols_; }   // dots
    int height() const { return 4 * rows_; }  // dots
    void set(int x, int y);                   // y = 0 at the top
    void line(int x0, int y0, int x1, int y1);
    std::string row(int r) const;             // UTF-8 text of character row r

private:
    int cols_, rows_;
    std::vector<unsigned char> cells_;
};

// The plot as lines of text: title, the canvas with a y axis on the left, an x axis line.
// Returns a single line "(no data)" if nothing can be drawn.
std::vector<std::string> braille_plot(const std::vector<double>& x, const std::vector<double>& y,
                                      const BrailleOptions& o);

}  // namespace jam::tui
