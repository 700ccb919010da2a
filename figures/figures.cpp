#include "figures/figures.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/errors.hpp"
#include "sweep/ensemble.hpp"
#include "sweep/paper.hpp"
#include "viz/axes.hpp"
#include "viz/colormap.hpp"

namespace jam::figures {

using namespace jam::viz;
using namespace jam::sweep;

namespace {

const Rgba kWhite{255, 255, 255, 255};
const Rgba kFitInk{30, 30, 30, 255};
const char* const kDphiJ0 = "φ − φ_J0";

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

const std::string kPhiJSLabel = "φ_JS = " + g_text(paper::kPhiJS);

std::string phi_max_name(double phi_max) { return "φ_MAX = " + sci(phi_max); }
std::string dphi_name(double dphi) { return "δφ = " + sci(dphi); }

Rgba color_of(int k) { return categorical(k); }

Series line(std::string name, Rgba c, SeriesStyle style = SeriesStyle::Line) {
    Series s;
    s.name = std::move(name);
    s.color = c;
    s.style = style;
    return s;
}

// Vertical +- err segments at each point, unnamed, in colour c. On a log y axis a lower end at
// or below zero is drawn at y / 20 (the error exceeds the value).
Series error_bars(const std::vector<double>& x, const std::vector<Estimate>& y, Rgba c, bool log_y) {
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
             const std::string& y_name, const std::string& x_name, const std::string& note = "",
             Rgba ink = kFitInk, int min_points = 2, const PowerFit* fit = nullptr) {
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

// Scatter-with-line series per phi_MAX of `get(stat)` against `xof(stat)`, with error bars.
// Colours start at `first_color` and advance per series (returned: the next free one); a
// non-empty `label` is appended to each legend entry (several tables in one plot).
template <class GetY, class GetX>
int add_state_series(Plot& p, const std::vector<StateStats>& stats, GetY get, GetX xof,
                     std::vector<double>* all_x = nullptr, std::vector<double>* all_y = nullptr,
                     int first_color = 0, const std::string& label = "") {
    int k = first_color;
    for (const auto& [pm, v] : by_phi_max(stats)) {
        const Rgba c = color_of(k++);
        Series s = line(series_name(pm, label), c, SeriesStyle::LineAndMarkers);
        std::vector<double> x;
        std::vector<Estimate> y;
        for (const StateStats& st : v) {
            x.push_back(xof(st));
            y.push_back(get(st));
        }
        s.x = x;
        s.y = means(y);
        p.series.push_back(error_bars(x, y, c, p.y.log));
        p.series.push_back(s);
        if (all_x) all_x->insert(all_x->end(), s.x.begin(), s.x.end());
        if (all_y) all_y->insert(all_y->end(), s.y.begin(), s.y.end());
    }
    return k;
}

// A curve of one table and the label its legend entry carries ("" for a single table).
template <class Curve>
struct Labelled {
    const Curve* curve;
    std::string label;
};
template <class Curve>
std::vector<Labelled<Curve>> unlabelled(const std::vector<Curve>& curves) {
    std::vector<Labelled<Curve>> v;
    for (const Curve& c : curves) v.push_back({&c, ""});
    return v;
}
template <class Curve>
std::vector<Labelled<Curve>> across(const std::vector<LabelledStats>& tables,
                                    std::vector<Curve> LabelledStats::*member) {
    std::vector<Labelled<Curve>> v;
    for (const LabelledStats& t : tables)
        for (const Curve& c : t.*member) v.push_back({&c, t.label});
    return v;
}

Plot phi_j_gamma_of(const std::vector<Labelled<PhiJCurve>>& curves) {
    Plot p;
    p.title = "Fig. 5a  φ_J(γ) (thin dashed: φ_J at γ = 0)";
    p.x = {"γ (applied strain)", true};
    p.y = {"φ_J(γ) (mean ± s.e.)"};
    p.legend = LegendPos::Auto;
    double g0 = DBL_MAX, g1 = 0;
    for (const auto& c : curves) positive_range(c.curve->gamma, g0, g1);
    if (!(g1 > 0)) g0 = 1e-3, g1 = 1;
    if (!(g1 > g0)) g0 /= 10, g1 *= 10;
    p.x.min = g0 / 2;
    p.x.max = g1 * 2;
    int k = 0;
    for (const auto& [c, label] : curves) {
        const Rgba col = color_of(k++);
        for (std::size_t j = 0; j < c->gamma.size(); ++j)
            if (c->gamma[j] == 0) {
                Series z = hline(c->phi_j[j].mean, p.x.min, p.x.max, "", col);
                z.line_px = 1.2f;
                p.series.push_back(std::move(z));
            }
        p.series.push_back(error_bars(c->gamma, c->phi_j, col, false));
        Series s = line(series_name(c->phi_max, label), col, SeriesStyle::LineAndMarkers);
        s.x = c->gamma;
        s.y = means(c->phi_j);
        p.series.push_back(std::move(s));
    }
    p.series.push_back(hline(paper::kPhiJS, p.x.min, p.x.max, kPhiJSLabel, kFitInk));
    return p;
}

Plot np_phi_gamma_of(const std::vector<Labelled<ShearCurve>>& curves) {
    Plot p;
    double pressure = NAN;
    if (!curves.empty() && !curves.front().curve->at("pressure").empty())
        pressure = curves.front().curve->at("pressure").front().mean;
    p.title = "Fig. 5b  φ(γ) at constant pressure P = " + sci(pressure);
    p.x = {"γ (applied strain)", true};
    p.y = {"φ(γ, P)"};
    p.legend = LegendPos::Auto;
    double g0 = DBL_MAX, g1 = 0;
    for (const auto& c : curves) positive_range(c.curve->gamma, g0, g1);
    if (!(g1 > g0)) g0 = 1e-3, g1 = 1;
    std::vector<Series> mains;
    int k = 0;
    for (const auto& [c, label] : curves) {
        const Rgba col = color_of(k++);
        add_band(p, c->gamma, c->at("phi"), col);
        Series s = line(series_name(c->phi_max, label), col);
        s.x = c->gamma;
        s.y = means(c->at("phi"));
        mains.push_back(std::move(s));
    }
    for (Series& s : mains) p.series.push_back(std::move(s));
    p.series.push_back(hline(paper::kPhiJS, g0, g1, kPhiJSLabel, kFitInk));
    return p;
}

}  // namespace

std::string power_law_label(const std::string& y, const std::string& x, double prefactor,
                            double exponent) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " = %.4g (", prefactor);
    char e[32];
    std::snprintf(e, sizeof e, ")^%.3g", exponent);
    return "fit " + y + buf + x + e;
}

Plot training_energy_plot(const Table& t) {
    t.require({"replica", "phi_max", "phi", "energy"});
    Plot p;
    p.title = "Fig. 1a  training: compression to φ_MAX, decompression";
    p.x = {"φ"};
    p.y = {"U (energy per particle, ε)", true};
    p.legend = LegendPos::BottomRight;
    const auto &rep = t.col("replica"), &pm = t.col("phi_max"), &phi = t.col("phi"),
               &u = t.col("energy");
    int k = 0;
    for (double phi_max : distinct_values(t, "phi_max")) {
        // The replica with the longest curve (a failed training stops early), lowest index first.
        std::map<long, long> rows;
        for (std::size_t r = 0; r < t.rows(); ++r)
            if (same_value(pm[r], phi_max)) ++rows[long(rep[r])];
        long pick = -1, most = 0;
        for (const auto& [replica, n] : rows)
            if (n > most) pick = replica, most = n;
        Series s =
            line(phi_max_name(phi_max) + " (replica " + std::to_string(pick) + ")", color_of(k++));
        for (std::size_t r = 0; r < t.rows(); ++r) {
            if (!same_value(pm[r], phi_max) || long(rep[r]) != pick) continue;
            s.x.push_back(phi[r]);
            s.y.push_back(u[r] > 0 ? u[r] : NAN);  // U = 0 exactly: unjammed, off the log axis
        }
        p.series.push_back(std::move(s));
    }
    fit_axis_to_named(p, false, 22);
    // phi_J0 is where U first drops below 1e-16 on decompression (paper Sec. 3.1).
    double x0 = DBL_MAX, x1 = -DBL_MAX;
    for (const Series& s : p.series)
        for (double v : s.x)
            if (std::isfinite(v)) x0 = std::min(x0, v), x1 = std::max(x1, v);
    if (x1 > x0) p.series.push_back(hline(1e-16, x0, x1, "U = 10⁻¹⁶ (defines φ_J0)", kFitInk));
    return p;
}

// One Fig. 1b series: phi_J0 of each phi_MAX of `stats` (a property of the replica, not of dphi)
// at x = phi_MAX - x0, with error bars; depths at or below x0 are left out. Returns the largest x.
static double add_phi_j0_series(Plot& p, const std::vector<StateStats>& stats, double x0,
                                const std::string& name, Rgba c) {
    std::vector<double> x;
    std::vector<Estimate> y;
    for (const auto& [pm, v] : by_phi_max(stats)) {
        if (!(pm > x0)) continue;
        x.push_back(pm - x0);
        y.push_back(v.front().phi_j0);
    }
    p.series.push_back(error_bars(x, y, c, false));
    Series s = line(name, c, SeriesStyle::LineAndMarkers);
    s.x = x;
    s.y = means(y);
    s.marker_px = 7;
    p.series.push_back(std::move(s));
    return x.empty() ? 0.0 : x.back();
}

Plot phi_j0_plot(const std::vector<StateStats>& stats) {
    Plot p;
    p.title = "Fig. 1b  jamming density vs training depth";
    p.x = {"φ_MAX"};
    p.y = {"φ_J0 (mean ± s.e.)"};
    p.legend = LegendPos::BottomRight;
    add_phi_j0_series(p, stats, 0.0, "φ_J0", color_of(0));
    return p;
}

Plot phi_j0_depths_plot(const std::vector<LabelledStats>& tables) {
    constexpr double kStart = paper::kStartPhi;  // the paper's training starts there
    Plot p;
    p.title = "Fig. 1b  jamming density vs training depth";
    p.x = {"φ_MAX − " + g_text(kStart) + " (training depth above the start density)", true};
    p.y = {"φ_J0 (mean ± s.e.)"};
    p.legend = LegendPos::BottomRight;
    double x_hi = 0;
    for (size_t k = 0; k < tables.size(); ++k) {
        const std::string& label = tables[k].label;
        x_hi = std::max(x_hi, add_phi_j0_series(p, tables[k].stats, kStart,
                                                label.empty() ? "φ_J0" : "φ_J0, " + label,
                                                color_of(static_cast<int>(k))));
    }
    // Paper, Sec. 3.1: phi_J0 rises up to phi_MAX ~ 1.2, then slightly decreases towards ~0.846.
    const double from = paper::kPhiJ0LimitFrom - kStart;
    if (x_hi > from)
        p.series.push_back(hline(paper::kPhiJ0Limit, from, x_hi,
                                 "paper: tends to ~" + g_text(paper::kPhiJ0Limit) +
                                     " beyond φ_MAX = " + g_text(paper::kPhiJ0LimitFrom),
                                 kFitInk));
    fit_axes_to_named(p, 10);
    return p;
}

Plot shear_response_plot(const std::vector<ShearCurve>& curves, ShearQuantity q) {
    static const char* const kColumn[] = {"sigma_xy", "pressure", "energy", "mu"};
    static const char* const kLabel[] = {"σ_xy (ε/σ_S²)", "P (ε/σ_S²)",
                                         "U (energy per particle, ε)", "μ = σ_xy / P"};
    static const char* const kTitle[] = {"σ_xy", "P", "U", "μ"};
    const int qi = int(q);
    Plot p;
    const double pm = curves.empty() ? NAN : curves.front().phi_max;
    p.title = std::string(kTitle[qi]) + " vs γ for several δφ = φ − φ_J0, " + phi_max_name(pm);
    p.x = {"γ (applied strain)", true};
    p.y = {kLabel[qi], true};
    p.legend = LegendPos::Auto;  // melting runs flicker at large gamma, jamming ones sit on top
    std::vector<Series> mains;
    int k = 0;
    for (const ShearCurve& c : curves) {
        const Rgba col = color_of(k++);
        const std::vector<Estimate>& v = c.at(kColumn[qi]);
        add_band(p, c.gamma, v, col);
        Series s = line(dphi_name(c.dphi), col);
        s.x = c.gamma;
        s.y = means(v);
        mains.push_back(std::move(s));
    }
    for (Series& s : mains) p.series.push_back(std::move(s));
    fit_axis_to_named(p, false, 9);
    fit_axis_to_named(p, true, 30);
    return p;
}

Plot stress_map_plot(const std::vector<ShearCurve>& curves, bool jammed_fraction) {
    Plot p;
    const double pm = curves.empty() ? NAN : curves.front().phi_max;
    p.title = jammed_fraction ? "Fig. 4  fraction of seeds jammed (P > 10⁻⁹), " + phi_max_name(pm)
                              : "Fig. 4  σ_xy(φ, γ), " + phi_max_name(pm) +
                                    " (darkest: σ_xy < 10⁻⁶ of max: unjammed)";
    const std::string column = jammed_fraction ? "jammed" : "sigma_xy";
    p.legend = LegendPos::None;
    if (curves.empty()) return p;
    // Column positions on the x axis.
    const bool have_phi = curves.front().values.count("phi") != 0;
    bool all_positive = true;
    for (const ShearCurve& c : curves) all_positive = all_positive && c.dphi > 0;
    std::vector<std::pair<double, const ShearCurve*>> cols;
    for (const ShearCurve& c : curves) {
        const double x = have_phi ? c.at("phi").front().mean : c.dphi;
        cols.push_back({x, &c});
    }
    std::sort(cols.begin(), cols.end(), [](auto& a, auto& b) { return a.first < b.first; });
    const bool log_x = !have_phi && all_positive;
    p.x = {have_phi ? "φ" : "δφ = φ − φ_J0", log_x};
    p.y = {"γ (applied strain)", true};
    auto to_s = [&](double v) { return log_x ? std::log10(v) : v; };
    auto from_s = [&](double v) { return log_x ? std::pow(10.0, v) : v; };
    std::vector<double> edges;  // in axis scale, cols.size() + 1
    for (std::size_t k = 0; k + 1 < cols.size(); ++k)
        edges.push_back(0.5 * (to_s(cols[k].first) + to_s(cols[k + 1].first)));
    const double half =
        cols.size() > 1 ? 0.5 * (to_s(cols[1].first) - to_s(cols[0].first)) : (log_x ? 0.5 : 0.001);
    const double half_end =
        cols.size() > 1 ? 0.5 * (to_s(cols.back().first) - to_s(cols[cols.size() - 2].first))
                        : half;
    edges.insert(edges.begin(), to_s(cols.front().first) - half);
    edges.push_back(to_s(cols.back().first) + half_end);
    // Strain range: positive strains of every curve.
    double g0 = DBL_MAX, g1 = 0, zmax = 0;
    for (const auto& [x, c] : cols) {
        positive_range(c->gamma, g0, g1);
        for (const Estimate& s : c->at(column)) zmax = std::max(zmax, s.mean);
    }
    if (jammed_fraction) zmax = 1;  // a fraction: the full 0..1 range, whatever the data
    if (!(g1 > g0) || !(zmax > 0)) return p;
    HeatMap h;
    h.nx = 400;
    h.ny = 240;
    h.x0 = from_s(edges.front());
    h.x1 = from_s(edges.back());
    h.y0 = g0;
    h.y1 = g1;
    h.log_z = !jammed_fraction;
    h.range = jammed_fraction ? ColorRange{0, 1, false} : ColorRange{zmax * 1e-6, zmax, true};
    h.map = ColorMap::Viridis;
    h.label = jammed_fraction ? "fraction of seeds jammed" : "σ_xy (ε/σ_S²)";
    h.z.assign(std::size_t(h.nx) * h.ny, NAN);
    const double floor = jammed_fraction ? 0.0 : zmax * 1e-6;
    std::vector<std::vector<double>> sig;
    for (const auto& [x, c] : cols) sig.push_back(means(c->at(column)));
    for (int ix = 0; ix < h.nx; ++ix) {
        const double xs = edges.front() + (edges.back() - edges.front()) * (ix + 0.5) / h.nx;
        std::size_t col = 0;
        while (col + 1 < cols.size() && xs > edges[col + 1]) ++col;
        for (int iy = 0; iy < h.ny; ++iy) {
            const double g = g0 * std::pow(g1 / g0, (iy + 0.5) / h.ny);
            const double v = interpolate(cols[col].second->gamma, sig[col], g);
            if (std::isfinite(v)) h.z[std::size_t(iy) * h.nx + ix] = std::max(v, floor);
        }
    }
    p.heat_maps.push_back(std::move(h));
    // Column centres as small white ticks along the bottom edge.
    Series marks = line("", kWhite, SeriesStyle::Scatter);
    marks.marker_px = 4;
    for (const auto& [x, c] : cols) {
        marks.x.push_back(x);
        marks.y.push_back(g0 * std::pow(g1 / g0, 0.015));
    }
    p.series.push_back(std::move(marks));
    p.x.min = p.heat_maps.front().x0;
    p.x.max = p.heat_maps.front().x1;
    p.y.min = g0;
    p.y.max = g1;
    return p;
}

Plot with_jamming_boundary(Plot map, const std::vector<JammingBoundary>& boundaries) {
    if (map.heat_maps.empty()) return map;
    const Rgba red{235, 45, 45, 255};
    Series pts = line("jams / melts (≥ " + std::to_string(kChangePersist) + " records)", red,
                      SeriesStyle::Scatter);
    pts.marker_px = 6;
    Series bars = line("", red);
    bars.line_px = 2.f;
    for (const JammingBoundary& b : boundaries) {
        const MeanError& l = b.log10_strain;
        if (2 * l.count() <= b.runs) continue;  // no majority of the runs changes state
        const double g = std::pow(10.0, l.mean()), f = std::pow(10.0, l.err());
        pts.x.push_back(b.phi.mean());
        pts.y.push_back(g);
        if (std::isfinite(f)) {
            bars.x.insert(bars.x.end(), {b.phi.mean(), b.phi.mean(), NAN});
            bars.y.insert(bars.y.end(), {g / f, g * f, NAN});
        }
    }
    if (pts.x.empty()) return map;
    map.series.push_back(std::move(bars));
    map.series.push_back(std::move(pts));
    map.legend = LegendPos::Auto;
    return map;
}

Plot phi_j_gamma_plot(const std::vector<PhiJCurve>& curves) {
    return phi_j_gamma_of(unlabelled(curves));
}
Plot phi_j_gamma_plot(const std::vector<LabelledStats>& tables) {
    return phi_j_gamma_of(across(tables, &LabelledStats::phi_j));
}
Plot np_phi_gamma_plot(const std::vector<ShearCurve>& curves) {
    return np_phi_gamma_of(unlabelled(curves));
}
Plot np_phi_gamma_plot(const std::vector<LabelledStats>& tables) {
    return np_phi_gamma_of(across(tables, &LabelledStats::np));
}

Plot critical_scaling_plot(const std::vector<StateStats>& stats, StateQuantity q) {
    static const char* const kName[] = {"P", "G", "U"};
    static const char* const kLabel[] = {"P (ε/σ_S²)", "G (Hessian, ε/σ_S²)",
                                         "U (energy per particle, ε)"};
    static const char* const kPanel[] = {"6a", "6b", "6c"};
    const int qi = int(q);
    Plot p;
    p.title = std::string("Fig. ") + kPanel[qi] + "  " + kName[qi] + " vs distance to φ_J0";
    p.x = {kDphiJ0, true};
    p.y = {kLabel[qi], true};
    p.legend = LegendPos::TopLeft;
    auto get = [qi](const StateStats& s) {
        return qi == 0 ? s.pressure : qi == 1 ? s.g_hessian : s.energy;
    };
    std::vector<double> fx, fy;
    add_state_series(
        p, stats, get, [](const StateStats& s) { return s.dphi; }, &fx, &fy);
    add_fit(p, fx, fy, kName[qi], kDphiJ0);
    fit_axes_to_named(p, 10);
    return p;
}

Plot yield_stress_plot(const std::vector<StateStats>& stats, bool vs_phi_js) {
    return yield_stress_plot(std::vector<LabelledStats>{{stats, "", {}, {}}}, vs_phi_js);
}

Plot yield_stress_plot(const std::vector<LabelledStats>& tables, bool vs_phi_js) {
    Plot p;
    p.title = vs_phi_js ? "Fig. 7b  yield stress vs φ − φ_JS (" + kPhiJSLabel + ")"
                        : "Fig. 7a  yield stress vs φ − φ_J0";
    p.x = {vs_phi_js ? "φ − φ_JS" : kDphiJ0, true};
    p.y = {"σ^Y (ε/σ_S²)", true};
    p.legend = LegendPos::TopLeft;
    auto get = [](const StateStats& s) { return s.yield_stress; };
    int color = 0;
    std::vector<const std::vector<StateStats>*> all;
    for (const LabelledStats& t : tables) {
        all.push_back(&t.stats);
        if (vs_phi_js)
            color = add_state_series(
                p, t.stats, get, [](const StateStats& s) { return s.phi.mean - paper::kPhiJS; },
                nullptr, nullptr, color, t.label);
        else
            color = add_state_series(
                p, t.stats, get, [](const StateStats& s) { return s.dphi; }, nullptr, nullptr,
                color, t.label);
    }
    // The points above phi_JS and the yield-stress floor, fitted as repro_report fits them.
    if (vs_phi_js) {
        const YieldStressFit f = yield_stress_fit(all);
        add_fit(p, f.x, f.y, "σ^Y", "φ − φ_JS", "", kFitInk, 2, &f.fit);
    }
    fit_axes_to_named(p, 10);
    return p;
}

Plot jamming_distance_plot(const Table& shear, const Table& phij, double phi_max, bool sigma) {
    Plot p;
    p.title = std::string(sigma ? "Fig. 8b  σ_xy" : "Fig. 8a  P") + " vs φ − φ_J(γ), " +
              phi_max_name(phi_max);
    p.x = {"φ − φ_J(γ)", true};
    p.y = {sigma ? "σ_xy (ε/σ_S²)" : "P (ε/σ_S²)", true};
    p.legend = LegendPos::TopLeft;
    std::map<double, Series> by_gamma;
    // The fit over every strain, and over the near-isotropic (gamma <= 0.01) and the
    // shear-jammed (gamma >= 0.1) states apart, as repro_report gives them.
    std::vector<double> fx, fy, early_x, early_y, late_x, late_y;
    for (const JammingDistancePoint& q : jamming_distance_points(shear, phij, phi_max, sigma)) {
        if (sigma && q.gamma == 0) continue;  // sigma_xy = 0 at gamma = 0 (shear-stabilised)
        Series& s = by_gamma[q.gamma];
        s.x.push_back(q.x.mean());
        s.y.push_back(q.y.mean());
        if (!in_jamming_distance_fit(q, sigma)) continue;
        fx.push_back(q.x.mean()), fy.push_back(q.y.mean());
        if (in_strain_window(q.gamma, 0, kNearIsotropicStrain))
            early_x.push_back(q.x.mean()), early_y.push_back(q.y.mean());
        if (in_strain_window(q.gamma, kShearJammedStrain, INFINITY))
            late_x.push_back(q.x.mean()), late_y.push_back(q.y.mean());
    }
    int ci = 0;
    for (auto& [g, s] : by_gamma) {
        Series out = line("γ = " + sci(g), color_of(ci++), SeriesStyle::Scatter);
        std::vector<std::size_t> order(s.x.size());
        for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
        std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.x[a] < s.x[b]; });
        for (std::size_t j : order) out.x.push_back(s.x[j]), out.y.push_back(s.y[j]);
        out.marker_px = 6;
        p.series.push_back(std::move(out));
    }
    const std::string yn = sigma ? "σ_xy" : "P";
    add_fit(p, fx, fy, yn, "φ − φ_J", sigma ? ", γ ≥ 0.01" : "");
    if (!sigma) add_fit(p, early_x, early_y, yn, "φ − φ_J", ", γ ≤ 0.01", {150, 150, 150, 255}, 3);
    add_fit(p, late_x, late_y, yn, "φ − φ_J", ", γ ≥ 0.1", {170, 40, 40, 255}, 3);
    fit_axes_to_named(p, 10);
    return p;
}

Plot gamma_s_plot(const std::vector<StateStats>& stats) {
    Plot p;
    p.title = "Fig. 9b  elastic-to-softening crossover strain";
    p.x = {kDphiJ0, true};
    p.y = {"γ_s", true};
    p.legend = LegendPos::TopLeft;
    std::vector<double> fx, fy;
    add_state_series(
        p, stats, [](const StateStats& s) { return s.gamma_s; },
        [](const StateStats& s) { return s.dphi; }, &fx, &fy);
    add_fit(p, fx, fy, "γ_s", kDphiJ0);
    fit_axes_to_named(p, 10);
    return p;
}

Plot finite_size_g_plot(const std::vector<SizedStats>& sizes) {
    Plot p;
    p.title = "G N against δφ N² (finite-size scaling of G)";
    p.x = {"δφ N²", true};
    p.y = {"G N (Hessian, ε/σ_S²)", true};
    p.legend = LegendPos::TopLeft;
    int k = 0;
    double x_lo = INFINITY, x_hi = 0;
    for (const SizedStats& sz : sizes) {
        const double n = sz.n;
        for (const auto& [pm, v] : by_phi_max(sz.stats)) {
            const Rgba c = color_of(k++);
            Series s = line("N = " + std::to_string(sz.n) + ", " + phi_max_name(pm) +
                                (sz.label.empty() ? "" : " (" + sz.label + ")"),
                            c, SeriesStyle::LineAndMarkers);
            std::vector<double> x;
            std::vector<Estimate> y;
            for (const StateStats& st : v) {
                if (!(st.dphi > 0)) continue;
                x.push_back(st.dphi * n * n);
                Estimate g = st.g_hessian;
                g.mean *= n;
                g.err *= n;
                y.push_back(g);
                x_lo = std::min(x_lo, x.back());
                x_hi = std::max(x_hi, x.back());
            }
            s.x = x;
            s.y = means(y);
            p.series.push_back(error_bars(x, y, c, true));
            p.series.push_back(s);
        }
    }
    // The paper's law G = 0.2811 dphi^0.487 at the smallest N: G N = 0.2811 N^(1 - 2 b) x^b.
    if (!sizes.empty() && x_hi > 0) {
        const paper::Law g = paper::kShearModulus;
        const double n = sizes.front().n, b = g.exponent,
                     a = g.prefactor * std::pow(n, 1.0 - 2.0 * b);
        Series law = line("paper: G = " + g_text(g.prefactor) + " δφ^" + g_text(b) + " (N = " +
                              std::to_string(sizes.front().n) + ")",
                          Rgba{0, 0, 0, 160});
        for (int q = 0; q <= 40; ++q) {
            const double x = x_lo * std::pow(x_hi / x_lo, q / 40.0);
            law.x.push_back(x);
            law.y.push_back(a * std::pow(x, b));
        }
        p.series.push_back(law);
    }
    fit_axes_to_named(p, 10);
    return p;
}

Plot friction_collapse_plot(const std::vector<ShearCurve>& curves) {
    Plot p;
    const double pm = curves.empty() ? NAN : curves.front().phi_max;
    p.title = "Fig. 9c  collapse of μ, " + phi_max_name(pm);
    p.x = {"γ / δφ", true};
    p.y = {"μ / δφ^0.5", true};
    p.legend = LegendPos::BottomRight;
    int k = 0;
    for (const ShearCurve& c : curves) {
        const Rgba col = color_of(k++);
        if (!(c.dphi > 0)) continue;
        Series s = line(dphi_name(c.dphi), col);
        const std::vector<Estimate>& mu = c.at("mu");
        for (std::size_t j = 0; j < c.gamma.size(); ++j) {
            s.x.push_back(c.gamma[j] / c.dphi);
            s.y.push_back(mu[j].mean / std::sqrt(c.dphi));
        }
        p.series.push_back(std::move(s));
    }
    fit_axis_to_named(p, false, 6);
    fit_axis_to_named(p, true, 30);
    return p;
}

namespace {

// Points of the plot that land on its axes (finite, positive on log axes).
long drawable_points(const Plot& p) {
    if (!p.heat_maps.empty()) return 1;
    long n = 0;
    for (const Series& s : p.series)
        for (std::size_t k = 0; k < s.x.size(); ++k)
            n += std::isfinite(s.x[k]) && std::isfinite(s.y[k]) && (!p.x.log || s.x[k] > 0) &&
                 (!p.y.log || s.y[k] > 0);
    return n;
}

// A figure of the plot, or its reason to be skipped when no point lands on the axes.
Figure figure_of(std::string name, Plot p, const std::string& why_empty) {
    if (drawable_points(p) == 0) return {std::move(name), std::nullopt, why_empty};
    return {std::move(name), std::move(p), ""};
}

std::string pm_suffix(double pm) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "_phimax%g", pm);
    return buf;
}

}  // namespace

std::vector<Figure> build_figures(const SweepTables& t) {
    std::vector<Figure> out;
    auto add = [&](std::string name, Plot p, std::string why_empty = "") {
        if (why_empty.empty()) why_empty = "no data point lands on the axes";
        out.push_back(figure_of(std::move(name), std::move(p), why_empty));
    };
    auto skip = [&](std::string name, const std::string& why) {
        out.push_back({std::move(name), std::nullopt, why + " in " + t.dir});
    };
    // A table that lacks a column the group needs skips the group with the reader's message
    // (which names the file and the column) instead of failing every figure.
    auto group = [&](const std::string& name, const auto& build) {
        const std::size_t before = out.size();
        try {
            build();
        } catch (const InputError& e) {
            out.resize(before);
            out.push_back({name, std::nullopt, e.what()});
        }
    };
    group("fig1a_training_energy", [&] {
        if (t.training)
            add("fig1a_training_energy", training_energy_plot(*t.training));
        else
            skip("fig1a_training_energy", "no training.csv");
    });
    group("fig1b_6_7_9b_state_points", [&] {
        const std::vector<StateStats> stats = state_stats(t);
        if (stats.empty()) {
            for (const char* n :
                 {"fig1b_phi_j0", "fig6a_pressure", "fig6b_shear_modulus", "fig6c_energy",
                  "fig7a_yield_phi_j0", "fig7b_yield_phi_js", "fig9b_gamma_s"})
                skip(n, "no replicas.csv, partial.csv or aggregate.csv (or no replica jammed)");
            return;
        }
        add("fig1b_phi_j0", phi_j0_plot(stats));
        add("fig6a_pressure", critical_scaling_plot(stats, StateQuantity::Pressure));
        add("fig6b_shear_modulus", critical_scaling_plot(stats, StateQuantity::ShearModulus));
        add("fig6c_energy", critical_scaling_plot(stats, StateQuantity::Energy));
        const std::string no_yield = "no positive yield_stress (a sweep without shear?)";
        add("fig7a_yield_phi_j0", yield_stress_plot(stats, false), no_yield);
        add("fig7b_yield_phi_js", yield_stress_plot(stats, true), no_yield + " or no φ > φ_JS");
        add("fig9b_gamma_s", gamma_s_plot(stats),
            "no finite gamma_s (an older sweep without the column, or no shear)");
    });
    group("fig2_3_4_9_shear", [&] {
        if (!t.shear) {
            for (const char* n : {"fig2_3_shear_response", "fig4_sigma_map", "fig4_jammed_fraction",
                                  "fig9a_mu", "fig9c_mu_collapse"})
                skip(n, "no shear.csv");
            return;
        }
        auto numbered = [](const std::string& panel, Plot p) {
            p.title = "Fig. " + panel + "  " + p.title;
            return p;
        };
        for (double pm : distinct_values(*t.shear, "phi_max")) {
            const auto curves = shear_curves(
                *t.shear, pm, {"sigma_xy", "pressure", "energy", "phi", "mu", "jammed"});
            const std::string sfx = pm_suffix(pm);
            // The paper's Fig. 2 is well trained (phi_MAX = 1.2), Fig. 3 poorly (0.8415).
            const std::string n = pm < 0.85 ? "3" : "2";
            add("fig" + n + "a_sigma_xy" + sfx,
                numbered(n + "a", shear_response_plot(curves, ShearQuantity::SigmaXY)));
            add("fig" + n + "b_pressure" + sfx,
                numbered(n + "b", shear_response_plot(curves, ShearQuantity::Pressure)));
            add("fig" + n + "c_energy" + sfx,
                numbered(n + "c", shear_response_plot(curves, ShearQuantity::Energy)));
            const auto boundary = jamming_boundaries(*t.shear, pm);
            add("fig4_sigma_map" + sfx, with_jamming_boundary(stress_map_plot(curves), boundary));
            add("fig4_jammed_fraction" + sfx,
                with_jamming_boundary(stress_map_plot(curves, true), boundary));
            add("fig9a_mu" + sfx,
                numbered("9a", shear_response_plot(curves, ShearQuantity::Friction)));
            add("fig9c_mu_collapse" + sfx, friction_collapse_plot(curves));
        }
    });
    group("fig5a_phi_j_gamma", [&] {
        if (t.phij)
            add("fig5a_phi_j_gamma", phi_j_gamma_plot(phi_j_curves(*t.phij)));
        else
            skip("fig5a_phi_j_gamma", "no phij.csv");
    });
    group("fig5b_np_phi_gamma", [&] {
        if (t.np_shear)
            add("fig5b_np_phi_gamma", np_phi_gamma_plot(np_shear_curves(*t.np_shear)));
        else
            skip("fig5b_np_phi_gamma", "no np_shear.csv");
    });
    group("fig8_phi_j_distance", [&] {
        if (!t.shear || !t.phij) {
            skip("fig8_phi_j_distance", "needs shear.csv and phij.csv: one is missing");
            return;
        }
        for (double pm : distinct_values(*t.phij, "phi_max")) {
            const std::string sfx = pm_suffix(pm);
            add("fig8a_pressure_phi_j" + sfx, jamming_distance_plot(*t.shear, *t.phij, pm, false));
            add("fig8b_sigma_phi_j" + sfx, jamming_distance_plot(*t.shear, *t.phij, pm, true));
        }
    });
    return out;
}

LabelledStats labelled_stats(const SweepTables& t, std::string label) {
    LabelledStats l{state_stats(t), std::move(label), {}, {}};
    if (t.phij) l.phi_j = phi_j_curves(*t.phij);
    if (t.np_shear) l.np = np_shear_curves(*t.np_shear);
    return l;
}

std::vector<Figure> build_depth_figures(const std::vector<LabelledStats>& tables) {
    const std::string no_yield = "no positive yield_stress in any table (sweeps without shear?)";
    std::vector<Figure> out;
    out.push_back(figure_of("fig1b_phi_j0_depths", phi_j0_depths_plot(tables),
                            "no replica jammed in any table"));
    // The phi_JS line alone is not a figure: without some table's curves the figure is skipped.
    auto curves_figure = [&](std::string name, auto member, Plot plot, const std::string& why) {
        const bool any = std::any_of(tables.begin(), tables.end(),
                                     [&](const LabelledStats& t) { return !(t.*member).empty(); });
        out.push_back(any ? figure_of(std::move(name), std::move(plot), why)
                          : Figure{std::move(name), std::nullopt, why});
    };
    curves_figure("fig5a_phi_j_gamma_depths", &LabelledStats::phi_j, phi_j_gamma_plot(tables),
                  "no phij.csv in any directory");
    curves_figure("fig5b_np_phi_gamma_depths", &LabelledStats::np, np_phi_gamma_plot(tables),
                  "no np_shear.csv in any directory");
    out.push_back(
        figure_of("fig7a_yield_phi_j0_depths", yield_stress_plot(tables, false), no_yield));
    out.push_back(figure_of("fig7b_yield_phi_js_depths", yield_stress_plot(tables, true),
                            no_yield + " or no φ > φ_JS"));
    return out;
}

}  // namespace jam::figures
