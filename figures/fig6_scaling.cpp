// Fig. 6: P, G and U against phi - phi_J0, and the finite-size test of G.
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

}  // namespace jam::figures
