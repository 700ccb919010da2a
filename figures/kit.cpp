#include "figures/kit.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>

#include "sweep/ensemble.hpp"
#include "viz/axes.hpp"
#include "viz/colormap.hpp"

namespace jam::figures {

std::string power_law_label(const std::string& y, const std::string& x, double prefactor,
                            double exponent) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " = %.4g (", prefactor);
    char e[32];
    std::snprintf(e, sizeof e, ")^%.3g", exponent);
    return "fit " + y + buf + x + e;
}

namespace kit {

using namespace jam::viz;
using namespace jam::sweep;

// "1.2", "0.8415", "10⁻³", "2×10⁻³", "−10⁻³": powers of ten as superscripts (the overlay font
// carries U+2070..U+209F and Latin-1's ¹²³).
std::string sci(double v) {
    if (v == 0) return "0";
    if (!std::isfinite(v)) return "nan";
    const std::string sign = v < 0 ? "−" : "";
    const double a = std::fabs(v);
    int e = int(std::floor(std::log10(a) + 1e-9));
    if (e >= -2 && e <= 3) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.4g", a);
        return sign + buf;
    }
    double m = a / std::pow(10.0, e);
    m = std::round(m * 10) / 10;
    if (m >= 10) m /= 10, ++e;
    static const char* const kSup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string exp = e < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(e))) exp += kSup[c - '0'];
    std::string mant;
    if (m != 1) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g×", m);
        mant = buf;
    }
    return sign + mant + "10" + exp;
}

// A number as %g prints it: the paper's numbers as text ("0.8426").
std::string g_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

const std::string& phi_js_label() {
    static const std::string label = "φ_JS = " + g_text(paper::kPhiJS);
    return label;
}

std::string phi_max_name(double phi_max) { return "φ_MAX = " + sci(phi_max); }
std::string dphi_name(double dphi) { return "δφ = " + sci(dphi); }

Rgba color_of(int k) { return categorical(k); }

Series line(std::string name, Rgba c, SeriesStyle style) {
    Series s;
    s.name = std::move(name);
    s.color = c;
    s.style = style;
    return s;
}

// Vertical +- err segments at each point, unnamed, in colour c. On a log y axis a lower end at
// or below zero is drawn at y / 20 (the error exceeds the value).
Series error_bars(const std::vector<double>& x, const std::vector<Estimate>& y, Rgba c,
                  bool log_y) {
    Series s = line("", c);
    s.line_px = 1.6f;
    for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
        if (!(y[k].err > 0) || !std::isfinite(y[k].mean)) continue;
        double lo = y[k].mean - y[k].err;
        if (log_y && !(lo > 0)) lo = y[k].mean / 20;
        s.x.insert(s.x.end(), {x[k], x[k], NAN});
        s.y.insert(s.y.end(), {lo, y[k].mean + y[k].err, NAN});
    }
    return s;
}

// Mean +- err as two thin lines in a lighter shade of c (a band's edges).
void add_band(Plot& p, const std::vector<double>& x, const std::vector<Estimate>& y, Rgba c) {
    bool any = false;
    for (const Estimate& s : y) any = any || s.err_or(0) > 0;
    if (!any) return;
    for (double sign : {-1.0, 1.0}) {
        Series s = line("", mix(c, kWhite, 0.55));
        s.line_px = 1.2f;
        s.x = x;
        for (const Estimate& v : y) s.y.push_back(v.mean + sign * v.err_or(0));
        p.series.push_back(std::move(s));
    }
}

std::vector<double> means(const std::vector<Estimate>& v) {
    std::vector<double> m;
    for (const Estimate& s : v) m.push_back(s.mean);
    return m;
}

// Sets the axis to the padded range of the named series (bands and error bars may run off the
// frame), at most `decades` below the maximum on a log axis (so values at round-off level, e.g.
// the stress of an unjammed state, fall off the bottom). Leaves an explicit range alone.
void fit_axis_to_named(Plot& p, bool for_x, double decades) {
    Axis& a = for_x ? p.x : p.y;
    if (a.max > a.min) return;
    double lo = DBL_MAX, hi = -DBL_MAX;
    for (const Series& s : p.series) {
        if (s.name.empty()) continue;
        for (std::size_t k = 0; k < s.x.size(); ++k) {
            const double v = for_x ? s.x[k] : s.y[k];
            if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
            if ((p.x.log && !(s.x[k] > 0)) || (p.y.log && !(s.y[k] > 0))) continue;
            lo = std::min(lo, v), hi = std::max(hi, v);
        }
    }
    if (lo > hi) return;
    if (a.log && hi / lo > std::pow(10.0, decades)) lo = hi / std::pow(10.0, decades);
    pad_range(lo, hi, a.log, 0.04);
    a.min = lo;
    a.max = hi;
}

void fit_axes_to_named(Plot& p, double decades) {
    fit_axis_to_named(p, true, decades);
    fit_axis_to_named(p, false, decades);
}

// A dashed power-law line (black unless `ink` says) over the fitted x range, named by its
// formula; nothing when fewer than `min_points` points are fitted.
// `fit`: the fit of (x, y) when the caller has it (the pipeline's), else computed here.
void add_fit(Plot& p, const std::vector<double>& x, const std::vector<double>& y,
             const std::string& y_name, const std::string& x_name, const std::string& note,
             Rgba ink, int min_points, const PowerFit* fit) {
    const PowerFit f = fit ? *fit : fit_power_law(x, y);
    if (f.points < min_points || !(f.prefactor > 0)) return;
    double lo = DBL_MAX, hi = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
        if (x[k] > 0 && y[k] > 0 && std::isfinite(x[k]) && std::isfinite(y[k]))
            lo = std::min(lo, x[k]), hi = std::max(hi, x[k]);
    Series s = line(power_law_label(y_name, x_name, f.prefactor, f.exponent) + note, ink);
    s.dashed = true;
    s.line_px = 2.f;
    constexpr int kPoints = 16;
    for (int k = 0; k <= kPoints; ++k) {
        const double xv = lo * std::pow(hi / lo, double(k) / kPoints);
        s.x.push_back(xv);
        s.y.push_back(f.prefactor * std::pow(xv, f.exponent));
    }
    p.series.push_back(std::move(s));
}

// A horizontal dashed line at y over [x0, x1].
Series hline(double y, double x0, double x1, std::string name, Rgba c) {
    Series s = line(std::move(name), c);
    s.dashed = true;
    s.line_px = 2.f;
    s.x = {x0, x1};
    s.y = {y, y};
    return s;
}

// Positive x range of the curves' points, widened by a factor 1.5 each side.
void positive_range(const std::vector<double>& x, double& lo, double& hi) {
    for (double v : x)
        if (v > 0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
}

// Stats grouped by phi_MAX, in increasing phi_MAX and dphi.
std::map<double, std::vector<StateStats>> by_phi_max(const std::vector<StateStats>& stats) {
    std::map<double, std::vector<StateStats>> g;
    for (const StateStats& s : stats) g[s.phi_max].push_back(s);
    for (auto& [pm, v] : g)
        std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.dphi < b.dphi; });
    return g;
}

// A legend entry: the depth, and the table's label when several tables share a plot.
std::string series_name(double phi_max, const std::string& label) {
    return label.empty() ? phi_max_name(phi_max) : phi_max_name(phi_max) + ", " + label;
}

}  // namespace kit
}  // namespace jam::figures
