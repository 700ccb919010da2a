// The drawing kit the figure units share (not part of jam_figures' interface): number and
// legend text, series, error bars and bands, fits drawn as dashed lines, axis ranges, and the
// state points of a table grouped per training depth.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "figures/figures.hpp"
#include "sweep/curves.hpp"
#include "sweep/ensemble.hpp"
#include "sweep/mean_error.hpp"
#include "viz/colormap.hpp"
#include "viz/plot.hpp"

namespace jam::figures::kit {

using sweep::Estimate;
using sweep::PowerFit;
using viz::Rgba;
using viz::Series;
using viz::SeriesStyle;

inline const Rgba kWhite{255, 255, 255, 255};
inline const Rgba kFitInk{30, 30, 30, 255};
inline const char* const kDphiJ0 = "φ − φ_J0";

// "1.2", "0.8415", "10⁻³", "2×10⁻³", "−10⁻³": powers of ten as superscripts.
std::string sci(double v);
// A number as %g prints it: the paper's numbers as text ("0.8426").
std::string g_text(double v);
// "φ_JS = 0.8426" (sweep/paper.hpp).
const std::string& phi_js_label();
std::string phi_max_name(double phi_max);
std::string dphi_name(double dphi);
Rgba color_of(int k);
Series line(std::string name, Rgba c, SeriesStyle style = SeriesStyle::Line);
// Vertical +- err segments at each point, unnamed, in colour c (see kit.cpp).
Series error_bars(const std::vector<double>& x, const std::vector<Estimate>& y, Rgba c,
                  bool log_y);
// Mean +- err as two thin lines in a lighter shade of c (a band's edges).
void add_band(Plot& p, const std::vector<double>& x, const std::vector<Estimate>& y, Rgba c);
std::vector<double> means(const std::vector<Estimate>& v);
// The axis to the padded range of the named series, at most `decades` below the maximum on a
// log axis; an explicit range is left alone.
void fit_axis_to_named(Plot& p, bool for_x, double decades);
void fit_axes_to_named(Plot& p, double decades);
// A dashed power-law line over the fitted x range, named by its formula; nothing when fewer
// than `min_points` points are fitted. `fit`: the fit of (x, y) when the caller has it (the
// pipeline's), else computed here.
void add_fit(Plot& p, const std::vector<double>& x, const std::vector<double>& y,
             const std::string& y_name, const std::string& x_name, const std::string& note = "",
             Rgba ink = kFitInk, int min_points = 2, const PowerFit* fit = nullptr);
// A horizontal dashed line at y over [x0, x1].
Series hline(double y, double x0, double x1, std::string name, Rgba c);
// Positive x range of the curves' points.
void positive_range(const std::vector<double>& x, double& lo, double& hi);
// Stats grouped by phi_MAX, in increasing phi_MAX and dphi.
std::map<double, std::vector<StateStats>> by_phi_max(const std::vector<StateStats>& stats);
// A legend entry: the depth, and the table's label when several tables share a plot.
std::string series_name(double phi_max, const std::string& label);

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

}  // namespace jam::figures::kit
