// Fig. 4: the sigma_xy (or jammed-fraction) map over (phi, gamma) and its boundary.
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

}  // namespace jam::figures
