// Every figure a sweep's tables have data for (build_figures), and those across sweeps.
#include "figures/figures.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>

#include "figures/kit.hpp"
#include "engine/errors.hpp"

namespace jam::figures {

using namespace jam::viz;
using namespace jam::sweep;
using namespace kit;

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
