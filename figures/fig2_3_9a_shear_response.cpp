// Figs. 2, 3 and 9a: a seed-averaged shear observable against the applied strain.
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

}  // namespace jam::figures
