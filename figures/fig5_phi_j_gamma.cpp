// Fig. 5a (phi_J(gamma)) and Fig. 5b (phi(gamma) at constant pressure).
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

namespace {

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
    p.series.push_back(hline(paper::kPhiJS, p.x.min, p.x.max, phi_js_label(), kFitInk));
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
    p.series.push_back(hline(paper::kPhiJS, g0, g1, phi_js_label(), kFitInk));
    return p;
}

}  // namespace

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

}  // namespace jam::figures
