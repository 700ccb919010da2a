// Fig. 1a (U along the training) and Fig. 1b (phi_J0 against the training depth).
#include "figures/figures.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>

#include "figures/kit.hpp"

namespace jam::figures {

using namespace jam::viz;
using namespace jam::sweep;
using namespace kit;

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
namespace {

double add_phi_j0_series(Plot& p, const std::vector<StateStats>& stats, double x0,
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

}  // namespace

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

}  // namespace jam::figures
