// The figure types of Kawasaki & Miyazaki, "Shear jamming and shear melting in mechanically
// trained frictionless particles", built as Plots (viz/plot.hpp) from a sweep's CSV tables
// through the sweep pipeline's reductions and fits (sweep/curves.hpp, sweep/fits.hpp).
// Each builder returns one panel; render it with render_plot(plot, renderer). Error bars are
// +- one standard error over seeds, drawn as unnamed vertical segments in the series' colour.
//   SweepTables t = io::load_sweep_tables(dir);  // storage/table_files.hpp
//   for (const Figure& f : build_figures(t)) if (f.plot) write_png(render_plot(*f.plot, r), ...);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep/curves.hpp"
#include "viz/plot.hpp"

namespace jam::figures {

// The figures draw with the renderer library's plots (viz/plot.hpp) what the sweep pipeline
// reduces (sweep/curves.hpp, sweep/fits.hpp).
using io::SweepTables;
using sweep::JammingBoundary;
using sweep::PhiJCurve;
using sweep::ShearCurve;
using sweep::StateStats;
using sweep::Table;
using viz::Plot;

// Fig. 1a: U vs phi along the compression-decompression training, one replica per phi_MAX (the
// longest curve: a failed training stops early), log U (zero energies are off the log axis).
Plot training_energy_plot(const Table& training);

// Fig. 1b: phi_J0 vs phi_MAX, mean +- s.e. over seeds.
Plot phi_j0_plot(const std::vector<StateStats>& stats);
// The same from several tables (e.g. depths run at different times), one series each, labelled
// in the legend; x is phi_MAX - 0.8395 (the paper's start density) on a log axis, which spreads
// depths from 0.8415 to 2 and beyond. A table's phi_MAX may also appear in another. A sweep
// directory's phi_J(gamma) and constant-pressure curves ride along for Figs. 5a and 5b across
// tables (empty when it has no phij.csv or np_shear.csv).
struct LabelledStats {
    std::vector<StateStats> stats;
    std::string label;
    std::vector<PhiJCurve> phi_j;
    std::vector<ShearCurve> np;
};
LabelledStats labelled_stats(const SweepTables& t, std::string label);
Plot phi_j0_depths_plot(const std::vector<LabelledStats>& tables);

// Figs. 2 and 3 (and 9a): a seed-averaged shear observable vs the applied strain, log-log, one
// series per dphi at one phi_MAX, with +- s.e. bands as thin lines.
enum class ShearQuantity { SigmaXY, Pressure, Energy, Friction };
Plot shear_response_plot(const std::vector<ShearCurve>& curves, ShearQuantity q);

// Fig. 4: sigma_xy colour map over (phi, gamma) for one phi_MAX (log gamma). x is the curves'
// mean "phi" column when they carry it, else dphi (log dphi when every dphi is positive). Each
// column is a seed-averaged shear curve drawn over the half-way span to its neighbours;
// sigma_xy below 1e-6 of the maximum (unjammed) takes the bottom colour. With jammed_fraction
// the colour is instead the fraction of seeds jammed (the curves' "jammed" column, 0..1): the
// seed mean of sigma_xy is bright wherever one seed is jammed, this shows how many are, which
// is what tells shear melting from a flicker.
Plot stress_map_plot(const std::vector<ShearCurve>& curves, bool jammed_fraction = false);
// The map with its boundary (jamming_boundaries of the same phi_MAX): at each dphi where most
// runs (more than half) change state, a marker at the mean phi and the log-mean strain of the
// change, with a bar of x/ its standard error. A plot without a heat map is returned as it is.
Plot with_jamming_boundary(Plot map, const std::vector<JammingBoundary>& boundaries);

// Fig. 5a: phi_J(gamma) per phi_MAX (log gamma), dashed line at phi_JS.
Plot phi_j_gamma_plot(const std::vector<PhiJCurve>& curves);
// Fig. 5b: phi(gamma) at constant pressure per phi_MAX (log gamma), dashed line at phi_JS.
Plot np_phi_gamma_plot(const std::vector<ShearCurve>& np_curves);
// Both across several tables (each table's `phi_j` or `np`): one series per table and phi_MAX,
// the table's label appended to its legend entries, colours running on across tables.
Plot phi_j_gamma_plot(const std::vector<LabelledStats>& tables);
Plot np_phi_gamma_plot(const std::vector<LabelledStats>& tables);

// Fig. 6: P, G (Hessian) or U vs phi - phi_J0, log-log, one series per phi_MAX, with the
// power-law fit over every dphi > 0 point as a dashed black line named by its formula.
enum class StateQuantity { Pressure, ShearModulus, Energy };
Plot critical_scaling_plot(const std::vector<StateStats>& stats, StateQuantity q);

// Fig. 7: yield stress vs phi - phi_J0 (a) or phi - phi_JS (b, with the power-law fit).
Plot yield_stress_plot(const std::vector<StateStats>& stats, bool vs_phi_js);
// The same from several tables (e.g. one sweep per training depth), one series per table and
// phi_MAX, labelled in the legend; (b) fits every table's points above phi_JS together.
Plot yield_stress_plot(const std::vector<LabelledStats>& tables, bool vs_phi_js);

// Fig. 8: P (or sigma_xy) vs phi - phi_J(gamma) at the gammas of phij.csv for one phi_MAX: each
// shear curve is read at gamma and paired with its replica's phi_J(gamma), averaged over seeds
// per (gamma, dphi); one series per gamma, power-law fit over all points (sigma_xy: gamma = 0 is
// left out, shear stabilisation zeroes it, and the fit takes gamma >= 0.01 as in the paper).
// Points whose stress is below 1e-9 (unjammed at that gamma) are drawn but not fitted.
Plot jamming_distance_plot(const Table& shear, const Table& phij, double phi_max, bool sigma);

// Fig. 9b: gamma_s vs dphi per phi_MAX, log-log, with the power-law fit.
Plot gamma_s_plot(const std::vector<StateStats>& stats);
// The finite-size test of G: G N against dphi N^2, one series per (N, phi_MAX) from
// each N's state points, with the large-system law G = B dphi^b drawn in those variables for
// the N given as `law_n` (b = 0.5 collapses it for every N). Goodrich et al. (2012): where
// dphi N^2 is small G crosses over to ~1/N, i.e. G N to a constant.
struct SizedStats {
    int n = 0;
    std::vector<StateStats> stats;
    std::string label;  // appended to its series' legend entries, if not empty
};
Plot finite_size_g_plot(const std::vector<SizedStats>& sizes);
// Fig. 9c: mu / dphi^0.5 vs gamma / dphi per dphi > 0 (curves averaged with the "mu" column).
Plot friction_collapse_plot(const std::vector<ShearCurve>& curves);

// Legend text of a fit: "fit P = 0.287 (φ−φ_J0)^1.03".
std::string power_law_label(const std::string& y, const std::string& x, double prefactor,
                            double exponent);

// Every figure the tables have data for, in paper order; a figure without its table (or whose
// table lacks a column: the InputError's message) carries the reason in `skipped` instead of
// a plot. Names are file stems ("fig2a_sigma_xy_phimax1.2").
struct Figure {
    std::string name;
    std::optional<Plot> plot;
    std::string skipped;
};
std::vector<Figure> build_figures(const SweepTables& tables);
// The figures across several sweeps' tables (repro_figures --depths): fig1b_phi_j0_depths,
// fig5a_phi_j_gamma_depths and fig5b_np_phi_gamma_depths (when some table has phi_J(gamma) or
// constant-pressure curves), fig7a_yield_phi_j0_depths and fig7b_yield_phi_js_depths (when some
// table has a yield stress); a figure without data carries the reason in `skipped`.
std::vector<Figure> build_depth_figures(const std::vector<LabelledStats>& tables);

}  // namespace jam::figures
