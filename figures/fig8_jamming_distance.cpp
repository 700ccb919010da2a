// Fig. 8: P and sigma_xy against phi - phi_J(gamma).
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

}  // namespace jam::figures
