#include "tui/outputs/braille_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace jam::tui {

namespace {
// Bit of dot (dx, dy) within a cell (Unicode braille patterns, U+2800).
constexpr unsigned char kDotBit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};

std::string utf8(unsigned cp) {
    std::string s;
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
    return s;
}

std::string label(double v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}
}  // namespace

BrailleCanvas::BrailleCanvas(int cols, int rows)
    : cols_(std::max(1, cols)), rows_(std::max(1, rows)),
      cells_(static_cast<size_t>(cols_) * rows_, 0) {}

void BrailleCanvas::set(int x, int y) {
    if (x < 0 || y < 0 || x >= width() || y >= height()) return;
    cells_[static_cast<size_t>(y / 4) * cols_ + x / 2] |= kDotBit[y % 4][x % 2];
}

void BrailleCanvas::line(int x0, int y0, int x1, int y1) {
    const int n = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
    if (n > 4 * (width() + height())) return;  // a jump across the whole canvas: skip
    for (int i = 0; i <= n; ++i) {
        const double t = n ? static_cast<double>(i) / n : 0;
        set(static_cast<int>(std::lround(x0 + t * (x1 - x0))),
            static_cast<int>(std::lround(y0 + t * (y1 - y0))));
    }
}

std::string BrailleCanvas::row(int r) const {
    std::string s;
    for (int c = 0; c < cols_; ++c) s += utf8(0x2800u + cells_[static_cast<size_t>(r) * cols_ + c]);
    return s;
}

double zero_floor_for(const std::string& q) {
    if (q == "pressure" || q == "sigma_xy" || q == "p" || q == "P") return 1e-10;
    if (q == "energy") return 1e-20;
    return 0;
}

std::string zero_note(const std::string& q, double floor) {
    const std::string name = q == "pressure" ? "P" : q == "energy" ? "U/N" : q;
    return name + " = 0 (all |" + name + "| < " + label(floor) + ": unjammed)";
}

std::string braille_cell(unsigned char bits) { return utf8(0x2800u + bits); }

BrailleFigure braille_figure(const std::vector<BrailleSeries>& series, const BrailleOptions& o) {
    BrailleFigure fig;
    std::vector<std::vector<std::pair<double, double>>> layers;
    double max_abs = 0;
    bool any = false;
    for (const auto& sr : series) {
        auto& pts = layers.emplace_back();
        const size_t n = std::min(sr.x.size(), sr.y.size());
        for (size_t i = 0; i < n; ++i) {
            double x = sr.x[i], y = sr.y[i];
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
            if (o.log_x) {
                if (x <= 0) continue;
                x = std::log10(x);
            }
            max_abs = std::max(max_abs, std::fabs(y));
            if (o.log_y) {
                if (y <= 0) continue;
                y = std::log10(y);
            }
            pts.emplace_back(x, y);
            any = true;
        }
    }
    if (!any) {
        fig.lines = {"(no data" + std::string(o.log_x || o.log_y ? " > 0 on a log axis)" : ")")};
        return fig;
    }
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bool first = true;
    for (const auto& pts : layers)
        for (const auto& [x, y] : pts) {
            if (first) x0 = x1 = x, y0 = y1 = y, first = false;
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    const bool floored = o.zero_floor > 0 && !o.log_y;
    const bool all_noise = floored && max_abs < o.zero_floor;
    if (all_noise)  // noise only: drawn as the zero it is, on [0, floor]
        for (auto& pts : layers)
            for (auto& pt : pts) pt.second = 0;
    if (all_noise) y0 = 0, y1 = 0;
    if (floored) {
        y0 = std::min(y0, 0.0);
        y1 = std::max(y1, 0.0);
        if (y1 - y0 < o.zero_floor) {  // noise only: 0 at the bottom (or top, if all negative)
            if (y1 <= 0 && y0 < 0) y0 = y1 - o.zero_floor;
            else y1 = y0 + o.zero_floor;
        }
    }
    if (x1 == x0) x1 = x0 + 1;
    if (y1 == y0) {
        y0 -= 0.5 * std::max(1e-300, std::fabs(y0));
        y1 += 0.5 * std::max(1e-300, std::fabs(y1));
        if (y1 == y0) y1 = y0 + 1;
    }
    BrailleCanvas front(o.cols, o.rows), back(o.cols, o.rows);
    auto px = [&](double x) {
        return static_cast<int>(std::lround((x - x0) / (x1 - x0) * (front.width() - 1)));
    };
    auto py = [&](double y) {
        return static_cast<int>(std::lround((y1 - y) / (y1 - y0) * (front.height() - 1)));
    };
    for (size_t l = 0; l < layers.size(); ++l) {
        BrailleCanvas& cv = l == 0 ? front : back;
        const auto& pts = layers[l];
        for (size_t i = 0; i < pts.size(); ++i) {
            if (i == 0) cv.set(px(pts[0].first), py(pts[0].second));
            else
                cv.line(px(pts[i - 1].first), py(pts[i - 1].second), px(pts[i].first),
                        py(pts[i].second));
        }
    }
    auto unlog = [](double v, bool lg) { return lg ? std::pow(10.0, v) : v; };
    const std::string top = label(unlog(y1, o.log_y)), bottom = label(unlog(y0, o.log_y));
    const size_t w = std::max(top.size(), bottom.size());
    if (!o.title.empty()) fig.lines.push_back(std::string(w + 1, ' ') + o.title);
    if (all_noise)
        fig.lines.push_back(std::string(w + 1, ' ') + zero_note(o.zero_name, o.zero_floor));
    fig.canvas_line = static_cast<int>(fig.lines.size());
    fig.canvas_col = static_cast<int>(w) + 1;
    for (int r = 0; r < o.rows; ++r) {
        std::string lab = r == 0 ? top : r == o.rows - 1 ? bottom : "";
        lab.insert(0, w - lab.size(), ' ');
        std::string row;
        auto& fr = fig.front.emplace_back();
        auto& bk = fig.back.emplace_back();
        for (int c = 0; c < o.cols; ++c) {
            fr.push_back(front.bits(c, r));
            bk.push_back(back.bits(c, r));
            row += braille_cell(front.bits(c, r) | back.bits(c, r));
        }
        fig.lines.push_back(lab + "\u2502" + row);  // U+2502 box drawing vertical
    }
    const std::string xl = label(unlog(x0, o.log_x)), xr = label(unlog(x1, o.log_x));
    std::string axis = std::string(w, ' ') + "\u2514";
    for (int c = 0; c < o.cols; ++c) axis += "\u2500";
    fig.lines.push_back(axis);
    const int gap = std::max(1, o.cols - static_cast<int>(xl.size() + xr.size()));
    fig.lines.push_back(std::string(w + 1, ' ') + xl + std::string(gap, ' ') + xr +
                        (o.log_x ? "  (log)" : ""));
    return fig;
}

std::vector<std::string> braille_plot(const std::vector<double>& xs, const std::vector<double>& ys,
                                      const BrailleOptions& o) {
    return braille_figure({BrailleSeries{xs, ys}}, o).lines;
}

}  // namespace jam::tui
