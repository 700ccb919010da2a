// Fig. 9b (gamma_s against dphi) and Fig. 9c (the collapse of mu).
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

}  // namespace jam::figures
