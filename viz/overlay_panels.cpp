#include "viz/overlay_panels.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include "viz/axes.hpp"

namespace jam::viz {

namespace {
const ImU32 kInk = IM_COL32(20, 20, 20, 255);
const ImU32 kGrid = IM_COL32(215, 215, 215, 255);
const ImU32 kBacking = IM_COL32(255, 255, 255, 215);
// Stresses below this are minimiser noise (an unjammed state's ~1e-13 overlaps), as in the
// console's plots and RenderStyle::min_contact_force.
constexpr double kNoiseFloor = 1e-10;

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}
}  // namespace

ImU32 im_color(Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }

ImVec2 PanelPainter::text_size(const std::string& s, float scale) const {
    return font->CalcTextSizeA(fpx * scale, FLT_MAX, 0.f, s.c_str());
}

void PanelPainter::text(float x, float y, const std::string& s, ImU32 col, float align,
                        float scale) const {
    const ImVec2 sz = text_size(s, scale);
    dl->AddText(font, fpx * scale, ImVec2(std::round(x - align * sz.x), std::round(y)), col,
                s.c_str());
}

void PanelPainter::text_vertical(float cx, float cy, const std::string& s, ImU32 col) const {
    const ImVec2 sz = text_size(s);
    const int v0 = dl->VtxBuffer.Size;
    // ImGui culls glyphs outside the clip rect before we rotate them, so a label longer than
    // twice its distance to the image edge lost its first letters: clip to a square around the
    // centre that holds both the unrotated and the rotated text instead.
    const float r = 0.5f * std::max(sz.x, sz.y) + 2.f;
    dl->PushClipRect(ImVec2(cx - r, cy - r), ImVec2(cx + r, cy + r), false);
    dl->AddText(font, fpx, ImVec2(cx - 0.5f * sz.x, cy - 0.5f * sz.y), col, s.c_str());
    dl->PopClipRect();
    // Rotate the glyph quads just emitted by +90 degrees on screen (reads bottom to top).
    for (int i = v0; i < dl->VtxBuffer.Size; ++i) {
        ImVec2& p = dl->VtxBuffer[i].pos;
        const float dx = p.x - cx, dy = p.y - cy;
        p = ImVec2(cx + dy, cy - dx);
    }
}

float PanelPainter::hud(const Frame& f, const std::string& title, PixelRect col, bool backing,
                        bool compact) const {
    const Observables& o = f.obs;
    auto nz = [](double v) { return v == 0 ? 0.0 : v; };  // -0 (a sum of tiny terms) shows as 0
    struct Row {
        std::string name, value;
    };
    // Unjammed (P below the noise floor, or no contact network at all): P, sigma_xy and U are
    // what the minimiser left, not values to read.
    const bool unjammed = (o.n > 0 && o.n_rattlers == o.n) || std::fabs(o.pressure) < kNoiseFloor;
    auto val = [&](double v) { return unjammed ? std::string("0 (unjammed)") : fmt("%.4e", nz(v)); };
    std::vector<Row> rows = {
        {"step", std::to_string(f.step) + (f.protocol.empty() ? "" : "  (" + f.protocol + ")")},
        {"strain", fmt("%.6g", o.gamma - f.strain_origin)},  // applied, since the run's start
        {"γ box", fmt("%.6g", o.gamma)},                       // Lees-Edwards offset / L_y
        {"φ", fmt("%.5f", o.phi)},
        {"P", val(o.pressure)},
        {"σ_xy", val(o.sigma_xy)},
        {"U/N", val(o.energy)},
        {"Z", fmt("%.3f", o.z)},
        {"rattlers", std::to_string(o.n_rattlers) + " / " + std::to_string(o.n)},
    };
    if (compact) {  // step, strain, P, sigma_xy, Z
        rows = {rows[0], rows[1], rows[4], rows[5], rows[7]};
        rows[0].value = std::to_string(f.step);
    }
    const float line = 1.3f * fpx;
    float name_w = 0;
    for (const Row& r : rows) name_w = std::max(name_w, text_size(r.name).x);
    const float h = line * (rows.size() + (title.empty() ? 0 : 1) + (f.obs.plastic ? 1 : 0));
    if (backing)
        dl->AddRectFilled({col.x0 - 0.4f * fpx, col.y0 - 0.3f * fpx},
                          {col.x1, col.y0 + h + 0.2f * fpx}, kBacking, 0.3f * fpx);
    float y = col.y0;
    if (!title.empty()) {
        text(col.x0, y, title, kInk);
        y += line;
    }
    for (const Row& r : rows) {
        text(col.x0, y, r.name, IM_COL32(90, 90, 90, 255));
        text(col.x0 + name_w + 0.8f * fpx, y, r.value, kInk);
        y += line;
    }
    if (f.obs.plastic) {
        text(col.x0, y, "plastic event", IM_COL32(200, 30, 30, 255));
        y += line;
    }
    return y;
}

float PanelPainter::color_bar(PixelRect at, ColorMap map, const ColorRange& range,
                              const std::string& label, bool backing, double value_max) const {
    const float x0 = at.x0, x1 = at.x1;
    const float bar_h = 0.9f * fpx;
    const bool clipped = !range.log && value_max > range.hi * (1 + 1e-9);
    const float total = 1.3f * fpx + bar_h + 0.4f * fpx + 1.2f * fpx + (clipped ? 1.1f * fpx : 0);
    if (backing)
        dl->AddRectFilled({x0 - 0.4f * fpx, at.y0 - 0.3f * fpx},
                          {x1 + 0.6f * fpx, at.y0 + total + 0.1f * fpx}, kBacking, 0.3f * fpx);
    float y = at.y0;
    text(x0, y, label, kInk);
    y += 1.3f * fpx;
    constexpr int kSteps = 64;
    for (int k = 0; k < kSteps; ++k) {
        const float a = x0 + (x1 - x0) * k / kSteps, b = x0 + (x1 - x0) * (k + 1) / kSteps;
        const ImU32 ca = im_color(sample(map, double(k) / kSteps));
        const ImU32 cb = im_color(sample(map, double(k + 1) / kSteps));
        dl->AddRectFilledMultiColor({a, y}, {b + 0.5f, y + bar_h}, ca, cb, cb, ca);
    }
    dl->AddRect({x0, y}, {x1, y + bar_h}, kInk);
    AxisMap ax{range.lo, range.hi, range.log, x0, x1};
    // As many labels as fit side by side (about five characters each).
    const int ticks = std::clamp(int((x1 - x0) / (4.5f * fpx)), 2, 4);
    for (const Tick& t : make_ticks(range.lo, range.hi, range.log, ticks)) {
        const float x = float(ax(t.value));
        dl->AddLine({x, y + bar_h}, {x, y + bar_h + (t.major ? 0.4f : 0.2f) * fpx}, kInk);
        if (!t.label.empty()) text(x, y + bar_h + 0.4f * fpx, t.label, kInk, 0.5f, 0.85f);
    }
    if (clipped)
        text(x0, y + bar_h + 1.6f * fpx,
             "max " + format_number(value_max, 3) + "; above " + format_number(range.hi, 3) +
                 " drawn as the top colour",
             kInk, 0, 0.8f);
    return at.y0 + total;
}

float PanelPainter::key(PixelRect at, const std::string& title,
                        const std::vector<KeyEntry>& entries, bool backing) const {
    const float line = 1.25f * fpx;
    const float total = line * float(entries.size() + (title.empty() ? 0 : 1));
    if (backing)
        dl->AddRectFilled({at.x0 - 0.4f * fpx, at.y0 - 0.3f * fpx},
                          {at.x1 + 0.6f * fpx, at.y0 + total + 0.1f * fpx}, kBacking, 0.3f * fpx);
    float y = at.y0;
    if (!title.empty()) {
        text(at.x0, y, title, kInk);
        y += line;
    }
    for (const KeyEntry& e : entries) {
        const ImVec2 c(at.x0 + 0.45f * fpx, y + 0.6f * fpx);
        Rgba fill = e.color;
        fill.a = 255;
        if (e.hollow) {
            dl->AddCircle(c, 0.38f * fpx, im_color(fill), 16, std::max(1.5f, 0.14f * fpx));
        } else {
            dl->AddCircleFilled(c, 0.42f * fpx, im_color(fill), 16);
            dl->AddCircle(c, 0.42f * fpx, kInk, 16, 1.f);
        }
        text(at.x0 + 1.3f * fpx, y, e.text, kInk, 0, 0.9f);
        y += line;
    }
    return at.y0 + total;
}

float PanelPainter::note(PixelRect at, const std::string& s, bool backing) const {
    const float h = 1.3f * fpx;
    if (backing)
        dl->AddRectFilled({at.x0 - 0.4f * fpx, at.y0 - 0.3f * fpx},
                          {at.x1 + 0.6f * fpx, at.y0 + h + 0.1f * fpx}, kBacking, 0.3f * fpx);
    text(at.x0, at.y0, s, kInk, 0, 0.9f);
    return at.y0 + h;
}

void PanelPainter::scale_bar(const View& view, PixelRect scene) const {
    // A 1-2-5 length near a fifth of the view width, in units of the small diameter.
    const double target = 0.2 * (view.x1 - view.x0);
    const double mag = std::pow(10.0, std::floor(std::log10(target)));
    const double r = target / mag;
    const double len = (r < 2 ? 1 : r < 5 ? 2 : 5) * mag;
    const float px = float(len / view.pixel_size());
    const float x0 = scene.x0 + fpx, y = scene.y1 - 1.2f * fpx;
    const std::string label = format_number(len, 3) + " σ_S";
    const float w = std::max(px, text_size(label).x);
    dl->AddRectFilled({x0 - 0.4f * fpx, y - 1.6f * fpx}, {x0 + w + 0.4f * fpx, y + 0.6f * fpx},
                      kBacking, 0.3f * fpx);
    dl->AddRectFilled({x0, y - 0.15f * fpx}, {x0 + px, y + 0.25f * fpx}, kInk);
    text(x0 + 0.5f * px, y - 1.45f * fpx, label, kInk, 0.5f);
}

void PanelPainter::stress_strain(PixelRect r, const StressStrainHistory& h, double strain,
                                 double sigma, bool log_g, bool log_s, bool backing) const {
    if (backing) dl->AddRectFilled({r.x0, r.y0}, {r.x1, r.y1}, kBacking, 0.3f * fpx);
    auto yv = [&](double s) { return log_s ? std::fabs(s) : s; };
    double g0 = DBL_MAX, g1 = -DBL_MAX, s0 = DBL_MAX, s1 = -DBL_MAX;
    auto grow = [&](double g, double s) {
        if ((log_g && !(g > 0)) || (log_s && !(yv(s) > 0)) || !std::isfinite(g + s)) return;
        g0 = std::min(g0, g);
        g1 = std::max(g1, g);
        s0 = std::min(s0, yv(s));
        s1 = std::max(s1, yv(s));
    };
    for (const StressStrainPoint& p : h) grow(p.strain, p.sigma_xy);
    grow(strain, sigma);
    if (g0 > g1) {  // nothing plottable yet
        g0 = log_g ? 1e-7 : 0;
        g1 = log_g ? 1 : 1;
        s0 = log_s ? 1e-6 : -1;
        s1 = log_s ? 1e-2 : 1;
    }
    // An unjammed run's stress is minimiser noise (~1e-15): the axis spans at least
    // kNoiseFloor from 0, so noise is drawn as zero and labelled as such.
    const bool all_noise = !log_s && std::max(std::fabs(s0), std::fabs(s1)) < kNoiseFloor;
    if (!log_s) {
        s0 = std::min(s0, 0.0);
        s1 = std::max(s1, 0.0);
        if (s1 - s0 < kNoiseFloor) s1 = s0 + kNoiseFloor;
    }
    pad_range(g0, g1, log_g, 0.02);
    pad_range(s0, s1, log_s, 0.06);
    const float left = r.x0 + 4.6f * fpx, right = r.x1 - 0.8f * fpx;
    const float top = r.y0 + 1.6f * fpx, bottom = r.y1 - 2.6f * fpx;
    AxisMap ax{g0, g1, log_g, left, right}, ay{s0, s1, log_s, bottom, top};
    text(r.x0 + 0.5f * fpx, r.y0 + 0.3f * fpx, log_s ? "|σ_xy|" : "σ_xy", kInk);
    // The marks' key, in the title row: red dots are plastic events, orange is this frame.
    const bool any_plastic =
        std::any_of(h.begin(), h.end(), [](const StressStrainPoint& p) { return p.plastic; });
    {
        float kx = r.x1 - 0.6f * fpx;
        auto mark = [&](const char* what, ImU32 col) {
            const float w = text_size(what, 0.8f).x;
            text(kx, r.y0 + 0.4f * fpx, what, kInk, 1.f, 0.8f);
            dl->AddCircleFilled({kx - w - 0.45f * fpx, r.y0 + 0.85f * fpx}, 0.25f * fpx, col, 10);
            kx -= w + 1.3f * fpx;
        };
        mark("now", IM_COL32(230, 120, 0, 255));
        if (any_plastic) mark("plastic event", IM_COL32(215, 40, 30, 255));
    }
    text(0.5f * (left + right), bottom + 1.3f * fpx, "applied strain", kInk, 0.5f);
    const int xticks = std::clamp(int((right - left) / (4.f * fpx)), 2, 4);
    const int yticks = std::clamp(int((bottom - top) / (2.5f * fpx)), 2, 4);
    for (const Tick& t : make_ticks(g0, g1, log_g, xticks)) {
        const float x = float(ax(t.value));
        if (t.major) dl->AddLine({x, top}, {x, bottom}, kGrid);
        dl->AddLine({x, bottom}, {x, bottom + (t.major ? 0.35f : 0.2f) * fpx}, kInk);
        if (!t.label.empty()) text(x, bottom + 0.35f * fpx, t.label, kInk, 0.5f, 0.8f);
    }
    for (const Tick& t : make_ticks(s0, s1, log_s, yticks)) {
        const float y = float(ay(t.value));
        if (t.major) dl->AddLine({left, y}, {right, y}, kGrid);
        dl->AddLine({left - (t.major ? 0.35f : 0.2f) * fpx, y}, {left, y}, kInk);
        if (!t.label.empty()) text(left - 0.45f * fpx, y - 0.45f * fpx, t.label, kInk, 1.f, 0.8f);
    }
    dl->PushClipRect({left, top}, {right + 1, bottom + 1}, true);
    // Decimated polyline (points closer than a pixel are merged) and plastic-event marks.
    std::vector<ImVec2> pts;
    std::vector<ImVec2> marks;
    for (const StressStrainPoint& p : h) {
        if (!ax.valid(p.strain) || !ay.valid(yv(p.sigma_xy))) continue;
        const ImVec2 q(float(ax(p.strain)), float(ay(yv(p.sigma_xy))));
        if (pts.empty() || std::fabs(q.x - pts.back().x) + std::fabs(q.y - pts.back().y) >= 1.f)
            pts.push_back(q);
        if (p.plastic &&
            (marks.empty() ||
             std::fabs(q.x - marks.back().x) + std::fabs(q.y - marks.back().y) >= 0.3f * fpx))
            marks.push_back(q);
    }
    if (pts.size() >= 2)
        dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(0, 90, 170, 255), 0,
                        std::max(1.5f, 0.12f * fpx));
    for (const ImVec2& m : marks)
        dl->AddCircleFilled(m, 0.22f * fpx, IM_COL32(215, 40, 30, 255), 10);
    if (ax.valid(strain)) {
        const float x = float(ax(strain));
        dl->AddLine({x, top}, {x, bottom}, IM_COL32(230, 120, 0, 255), 1.5f);
        if (ay.valid(yv(sigma)))
            dl->AddCircleFilled({x, float(ay(yv(sigma)))}, 0.3f * fpx, IM_COL32(230, 120, 0, 255),
                                12);
    }
    dl->PopClipRect();
    dl->AddRect({left, top}, {right, bottom}, kInk);
    if (all_noise)
        text(0.5f * (left + right), 0.5f * (top + bottom), "σ_xy = 0 (unjammed)", kInk, 0.5f);
}

}  // namespace jam::viz
