#include "viz/plot.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "engine/errors.hpp"
#include "viz/axes.hpp"
#include "viz/overlay_panels.hpp"
#include "viz/renderer.hpp"

namespace jam::viz {

std::vector<std::string> Plot::problems() const {
    std::vector<std::string> p;
    if (width < 16 || height < 16 || width > kMaxImageSide || height > kMaxImageSide)
        p.push_back("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                    " outside 16.." + std::to_string(kMaxImageSide));
    for (const Series& s : series)
        if (s.x.size() != s.y.size())
            p.push_back("series '" + s.name + "' has " + std::to_string(s.x.size()) + " x and " +
                        std::to_string(s.y.size()) + " y values");
    for (const HeatMap& h : heat_maps) {
        if (h.nx < 1 || h.ny < 1 || h.z.size() != std::size_t(h.nx) * h.ny)
            p.push_back("heat map needs nx * ny = " + std::to_string(h.nx * h.ny) +
                        " values, has " + std::to_string(h.z.size()));
        if ((x.log && !(h.x0 > 0)) || (y.log && !(h.y0 > 0)))
            p.push_back("heat map extent must be positive on a log axis");
    }
    if (x.log && x.max > x.min && !(x.min > 0)) p.push_back("log x axis needs min > 0");
    if (y.log && y.max > y.min && !(y.min > 0)) p.push_back("log y axis needs min > 0");
    return p;
}

namespace {

void data_range(const Plot& p, bool for_x, double& lo, double& hi) {
    const Axis& a = for_x ? p.x : p.y;
    if (a.max > a.min) {
        lo = a.min;
        hi = a.max;
        return;
    }
    lo = DBL_MAX;
    hi = -DBL_MAX;
    auto take = [&](double v) {
        if (!std::isfinite(v) || (a.log && !(v > 0))) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    };
    for (const Series& s : p.series)
        for (double v : for_x ? s.x : s.y) take(v);
    bool heat = false;
    for (const HeatMap& h : p.heat_maps) {
        take(for_x ? h.x0 : h.y0);
        take(for_x ? h.x1 : h.y1);
        heat = true;
    }
    if (lo > hi) {
        lo = a.log ? 1 : 0;
        hi = a.log ? 10 : 1;
    }
    if (!heat) pad_range(lo, hi, a.log, 0.04);  // heat maps fill the frame exactly
}

Rgba series_color(const Series& s, int i) { return s.color.a ? s.color : categorical(i); }

}  // namespace

Image render_plot(const Plot& plot, Renderer& renderer) {
    throw_if_problems(plot.problems(), "plot");
    Painter& painter = renderer.painter();
    Overlay& overlay = renderer.overlay();
    const float fpx = plot.font_px > 0 ? plot.font_px : std::max(13.f, plot.height / 38.f);
    const HeatMap* heat = plot.heat_maps.empty() ? nullptr : &plot.heat_maps.front();

    double xlo, xhi, ylo, yhi;
    data_range(plot, true, xlo, xhi);
    data_range(plot, false, ylo, yhi);
    const float left = 5.6f * fpx, right = plot.width - (heat ? 7.5f : 1.2f) * fpx;
    const float top = (plot.title.empty() ? 1.0f : 2.2f) * fpx;
    const float bottom = plot.height - 3.4f * fpx;
    const AxisMap ax{xlo, xhi, plot.x.log, left, right};
    const AxisMap ay{ylo, yhi, plot.y.log, bottom, top};

    painter.begin(plot.width, plot.height, plot.background);
    // World coordinates of the data pipelines = pixels with y negated; the View's scissor clips
    // the data to the plot frame.
    const View area{
        left, -bottom, right, -top, int(left), int(top), int(right - left), int(bottom - top)};

    ColorRange zr;
    if (heat) {
        zr = heat->range;
        zr.log = heat->log_z;
        if (!(zr.hi > zr.lo)) {
            zr.lo = DBL_MAX;
            zr.hi = -DBL_MAX;
            for (double v : heat->z)
                if (std::isfinite(v) && (!zr.log || v > 0)) {
                    zr.lo = std::min(zr.lo, v);
                    zr.hi = std::max(zr.hi, v);
                }
            if (zr.lo > zr.hi) zr = {0, 1, zr.log};
            if (!(zr.hi > zr.lo)) zr.hi = zr.lo + (zr.lo != 0 ? std::fabs(zr.lo) : 1.0);
        }
        Image img(heat->nx, heat->ny, Rgba{0, 0, 0, 0});
        for (int iy = 0; iy < heat->ny; ++iy)
            for (int ix = 0; ix < heat->nx; ++ix) {
                const double v = heat->z[std::size_t(iy) * heat->nx + ix];
                if (std::isfinite(v))
                    img.set(ix, heat->ny - 1 - iy, sample(heat->map, zr.normalize(v)));
            }
        Texture tex(&painter.gl(), img, false);
        painter.draw_texture(tex.id(), float(ax(heat->x0)), float(ay(heat->y1)),
                             float(ax(heat->x1)), float(ay(heat->y0)));
    }

    std::vector<SegmentInstance> segs;
    if (plot.grid && !heat) {
        for (const Tick& t : make_ticks(xlo, xhi, plot.x.log))
            if (t.major) {
                const float x = float(ax(t.value));
                segs.push_back({x, -top, x, -bottom, 0.5f, {225, 225, 225, 255}});
            }
        for (const Tick& t : make_ticks(ylo, yhi, plot.y.log))
            if (t.major) {
                const float y = -float(ay(t.value));
                segs.push_back({left, y, right, y, 0.5f, {225, 225, 225, 255}});
            }
    }
    const std::size_t first_data_seg = segs.size();  // before: the grid
    std::vector<DiskInstance> marks;
    for (std::size_t si = 0; si < plot.series.size(); ++si) {
        const Series& s = plot.series[si];
        const Rgba c = series_color(s, int(si));
        const bool line = s.style != SeriesStyle::Scatter;
        const bool mark = s.style != SeriesStyle::Line;
        const float hw = 0.5f * s.line_px, dash = 4 * s.line_px, gap = 2.5f * s.line_px;
        double phase = 0;  // distance along the dash pattern
        bool have_prev = false;
        float px = 0, py = 0;
        for (std::size_t k = 0; k < s.x.size(); ++k) {
            const double xv = s.x[k], yv = s.y[k];
            if (!std::isfinite(xv) || !std::isfinite(yv) || !ax.valid(xv) || !ay.valid(yv)) {
                have_prev = false;
                continue;
            }
            const float qx = float(ax(xv)), qy = -float(ay(yv));
            if (mark) marks.push_back({qx, qy, s.marker_px, 1.f, c, {255, 255, 255, 255}});
            if (line && have_prev) {
                if (!s.dashed) {
                    segs.push_back({px, py, qx, qy, hw, c});
                } else {
                    const float len = std::hypot(qx - px, qy - py);
                    double t = 0;
                    while (t < len) {
                        const double period = dash + gap;
                        const double in = std::fmod(phase, period);
                        // At least 1e-6 px: a rounded `in` just short of a dash boundary gave
                        // steps below the precision of `phase`, which then never moved (an
                        // endless loop filling `segs` on long dashed lines).
                        const double step =
                            std::max(1e-6, std::min(len - t, (in < dash ? dash : period) - in));
                        if (in < dash) {
                            const float a = t / len, b = (t + step) / len;
                            segs.push_back({px + a * (qx - px), py + a * (qy - py),
                                            px + b * (qx - px), py + b * (qy - py), hw, c});
                        }
                        t += step;
                        phase += step;
                    }
                }
            }
            px = qx;
            py = qy;
            have_prev = true;
        }
    }
    painter.draw_segments(segs, area);
    painter.draw_disks(marks, area);

    overlay.with_frame(fpx, [&] {
        ImDrawList* dl = ImGui::GetForegroundDrawList();
        PanelPainter pp{dl, overlay.font(), fpx};
        const ImU32 ink = IM_COL32(20, 20, 20, 255);
        dl->AddRect({left, top}, {right + 1, bottom + 1}, ink, 0, 0, 1.5f);
        for (const Tick& t : make_ticks(xlo, xhi, plot.x.log)) {
            const float x = float(ax(t.value));
            dl->AddLine({x, bottom}, {x, bottom + (t.major ? 0.45f : 0.25f) * fpx}, ink, 1.2f);
            if (!t.label.empty()) pp.text(x, bottom + 0.5f * fpx, t.label, ink, 0.5f, 0.9f);
        }
        for (const Tick& t : make_ticks(ylo, yhi, plot.y.log)) {
            const float y = float(ay(t.value));
            dl->AddLine({left - (t.major ? 0.45f : 0.25f) * fpx, y}, {left, y}, ink, 1.2f);
            if (!t.label.empty())
                pp.text(left - 0.6f * fpx, y - 0.5f * fpx, t.label, ink, 1.f, 0.9f);
        }
        pp.text(0.5f * (left + right), bottom + 1.9f * fpx, plot.x.label, ink, 0.5f);
        pp.text_vertical(1.0f * fpx, 0.5f * (top + bottom), plot.y.label, ink);
        if (!plot.title.empty()) pp.text(0.5f * (left + right), 0.5f * fpx, plot.title, ink, 0.5f);
        if (heat) {  // vertical colour bar at the right
            const float bx0 = right + 1.2f * fpx, bx1 = bx0 + 1.1f * fpx;
            constexpr int kSteps = 64;
            for (int k = 0; k < kSteps; ++k) {
                const float y0 = bottom - (bottom - top) * (k + 1) / kSteps;
                const float y1 = bottom - (bottom - top) * k / kSteps;
                const ImU32 ca = im_color(sample(heat->map, double(k + 1) / kSteps));
                const ImU32 cb = im_color(sample(heat->map, double(k) / kSteps));
                dl->AddRectFilledMultiColor({bx0, y0}, {bx1, y1 + 0.5f}, ca, ca, cb, cb);
            }
            dl->AddRect({bx0, top}, {bx1, bottom}, ink);
            const AxisMap az{zr.lo, zr.hi, zr.log, bottom, top};
            for (const Tick& t : make_ticks(zr.lo, zr.hi, zr.log, 5)) {
                const float y = float(az(t.value));
                dl->AddLine({bx1, y}, {bx1 + (t.major ? 0.35f : 0.2f) * fpx, y}, ink);
                if (!t.label.empty())
                    pp.text(bx1 + 0.45f * fpx, y - 0.42f * fpx, t.label, ink, 0, 0.8f);
            }
            pp.text_vertical(plot.width - 0.9f * fpx, 0.5f * (top + bottom), heat->label, ink);
        }
        // Legend.
        std::vector<int> entries;
        for (std::size_t i = 0; i < plot.series.size(); ++i)
            if (!plot.series[i].name.empty()) entries.push_back(int(i));
        if (plot.legend != LegendPos::None && !entries.empty()) {
            float tw = 0;
            for (int i : entries) tw = std::max(tw, pp.text_size(plot.series[i].name, 0.9f).x);
            const float line = 1.25f * fpx, w = tw + 3.4f * fpx,
                        h = line * entries.size() + 0.5f * fpx;
            auto box = [&](LegendPos pos) {
                const bool at_right = pos == LegendPos::TopRight || pos == LegendPos::BottomRight;
                const bool at_top = pos == LegendPos::TopRight || pos == LegendPos::TopLeft;
                return std::pair<float, float>{at_right ? right - w - 0.6f * fpx : left + 0.6f * fpx,
                                               at_top ? top + 0.6f * fpx : bottom - h - 0.6f * fpx};
            };
            LegendPos pos = plot.legend;
            if (pos == LegendPos::Auto) {
                long best = -1;
                for (LegendPos c : {LegendPos::TopRight, LegendPos::TopLeft, LegendPos::BottomRight,
                                    LegendPos::BottomLeft}) {
                    const auto [bx, by] = box(c);
                    auto inside = [&](float x, float y) {  // drawn y is negated
                        return x >= bx && x <= bx + w && -y >= by && -y <= by + h;
                    };
                    long n = 0;
                    for (std::size_t k = first_data_seg; k < segs.size(); ++k) {
                        const SegmentInstance& g = segs[k];
                        n += inside(g.x0, g.y0) + inside(g.x1, g.y1) +
                             inside(0.5f * (g.x0 + g.x1), 0.5f * (g.y0 + g.y1));
                    }
                    for (const DiskInstance& m : marks) n += inside(m.x, m.y);
                    if (best < 0 || n < best) best = n, pos = c;
                }
            }
            const auto [lx, ly] = box(pos);
            dl->AddRectFilled({lx, ly}, {lx + w, ly + h}, IM_COL32(255, 255, 255, 230), 0.2f * fpx);
            dl->AddRect({lx, ly}, {lx + w, ly + h}, IM_COL32(160, 160, 160, 255), 0.2f * fpx);
            float y = ly + 0.25f * fpx;
            for (int i : entries) {
                const Series& s = plot.series[i];
                const ImU32 c = im_color(series_color(s, i));
                const float cy = y + 0.5f * line;
                if (s.style != SeriesStyle::Scatter)
                    dl->AddLine({lx + 0.5f * fpx, cy}, {lx + 2.3f * fpx, cy}, c, s.line_px);
                if (s.style != SeriesStyle::Line)
                    dl->AddCircleFilled({lx + 1.4f * fpx, cy}, s.marker_px, c, 16);
                pp.text(lx + 2.8f * fpx, cy - 0.5f * 0.9f * fpx, s.name, ink, 0, 0.9f);
                y += line;
            }
        }
    });
    return painter.read();
}

}  // namespace jam::viz
