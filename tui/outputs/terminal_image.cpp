#include "tui/outputs/terminal_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "engine/observables.hpp"

namespace jam::tui {

void RgbImage::set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &rgb[3 * (static_cast<size_t>(y) * width + x)];
    p[0] = r, p[1] = g, p[2] = b;
}

RgbImage rasterize_preview(const Frame& f, int width, int height) {
    RgbImage img;
    img.width = std::max(1, width);
    img.height = std::max(1, height);
    img.rgb.assign(3 * static_cast<size_t>(img.width) * img.height, 255);
    const Configuration& c = f.config;
    if (c.size() == 0) return img;
    const Box& box = c.box;
    // World -> pixel: uniform scale, y up.
    const double scale = std::min(img.width / box.lx(), img.height / box.ly());
    const double ox = 0.5 * (img.width - scale * box.lx());
    const double oy = 0.5 * (img.height - scale * box.ly());
    const auto rattler = find_rattlers(c.size(), f.contacts);
    const bool have_contacts = !f.contacts.empty();
    for (int j = 0; j < c.size(); ++j) {
        const double rad = 0.5 * c.diameters[j];
        const bool grey = have_contacts && rattler[j];
        const std::uint8_t col[2][3] = {{86, 180, 233}, {0, 114, 178}};  // Okabe-Ito blues
        const std::uint8_t* rgb = col[c.species[j] ? 1 : 0];
        const std::uint8_t gr[3] = {190, 190, 190};
        if (grey) rgb = gr;
        // Periodic images that can reach into the cell (Lees-Edwards offsets from the Box).
        for (int ny = -1; ny <= 1; ++ny)
            for (int nx = -1; nx <= 1; ++nx) {
                const Vec2 p = Vec2(c.positions.col(j)) + box.image_offset(nx, ny);
                if (p.x() < -rad || p.x() > box.lx() + rad || p.y() < -rad ||
                    p.y() > box.ly() + rad)
                    continue;
                const double cx = ox + scale * p.x(), cy = oy + scale * (box.ly() - p.y());
                const double pr = scale * rad;
                const int x0 = static_cast<int>(std::floor(cx - pr)), x1 = static_cast<int>(std::ceil(cx + pr));
                const int y0 = static_cast<int>(std::floor(cy - pr)), y1 = static_cast<int>(std::ceil(cy + pr));
                for (int y = std::max(y0, 0); y <= std::min(y1, img.height - 1); ++y)
                    for (int x = std::max(x0, 0); x <= std::min(x1, img.width - 1); ++x) {
                        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
                        const double d2 = dx * dx + dy * dy;
                        if (d2 > pr * pr) continue;
                        // A darker rim (outer 20% of the radius) keeps touching disks apart.
                        const bool rim = pr > 2.5 && d2 > 0.64 * pr * pr;
                        const double k = rim ? 0.55 : 1.0;
                        img.set(x, y, static_cast<std::uint8_t>(rgb[0] * k),
                                static_cast<std::uint8_t>(rgb[1] * k),
                                static_cast<std::uint8_t>(rgb[2] * k));
                    }
            }
    }
    return img;
}

ColorDepth detect_color_depth(int colors) {
    if (const char* nc = std::getenv("NO_COLOR"); nc && *nc) return ColorDepth::None;
    if (const char* t = std::getenv("TERM"); t && std::strcmp(t, "dumb") == 0)
        return ColorDepth::None;
    if (const char* ct = std::getenv("COLORTERM");
        ct && (std::strstr(ct, "truecolor") || std::strstr(ct, "24bit")))
        return ColorDepth::TrueColor;
    if (colors != 0 && colors < 256) return ColorDepth::None;
    return ColorDepth::Ansi256;
}

int ansi256(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    auto level = [](int v) { return v < 48 ? 0 : v < 115 ? 1 : (v - 35) / 40; };
    const int lr = level(r), lg = level(g), lb = level(b);
    static const int steps[6] = {0, 95, 135, 175, 215, 255};
    const int cube = 16 + 36 * lr + 6 * lg + lb;
    const int avg = (r + g + b) / 3;
    const int grey_i = avg > 238 ? 23 : std::max(0, (avg - 3) / 10);
    const int grey = 232 + grey_i, gv = 8 + 10 * grey_i;
    auto dist = [&](int cr, int cg, int cb) {
        return (cr - r) * (cr - r) + (cg - g) * (cg - g) + (cb - b) * (cb - b);
    };
    return dist(gv, gv, gv) < dist(steps[lr], steps[lg], steps[lb]) ? grey : cube;
}

std::string halfblock_ansi(const RgbImage& img, int row0, int col0, ColorDepth depth) {
    std::string s;
    char buf[64];
    for (int r = 0; 2 * r + 1 < img.height; ++r) {
        std::snprintf(buf, sizeof buf, "\x1b[%d;%dH", row0 + r, col0);
        s += buf;
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* t = img.at(x, 2 * r);
            const std::uint8_t* b = img.at(x, 2 * r + 1);
            if (depth == ColorDepth::TrueColor)
                std::snprintf(buf, sizeof buf, "\x1b[38;2;%d;%d;%dm\x1b[48;2;%d;%d;%dm", t[0], t[1],
                              t[2], b[0], b[1], b[2]);
            else
                std::snprintf(buf, sizeof buf, "\x1b[38;5;%dm\x1b[48;5;%dm", ansi256(t[0], t[1], t[2]),
                              ansi256(b[0], b[1], b[2]));
            s += buf;
            s += "\u2580";  // upper half block
        }
        s += "\x1b[0m";
    }
    return s;
}

std::vector<std::string> ascii_preview(const RgbImage& img) {
    static const char ramp[] = " .:-=+*#%@";
    std::vector<std::string> out;
    for (int r = 0; 2 * r + 1 < img.height; ++r) {
        std::string line;
        for (int x = 0; x < img.width; ++x) {
            double lum = 0;
            for (int k = 0; k < 2; ++k) {
                const std::uint8_t* p = img.at(x, 2 * r + k);
                lum += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 510.0;
            }
            line += ramp[std::clamp(static_cast<int>((1.0 - lum) * 9.99), 0, 9)];
        }
        out.push_back(line);
    }
    return out;
}

}  // namespace jam::tui
