// Reductions of a sweep's shear and phi_J(gamma) tables (shear.csv, phij.csv; ensemble.hpp
// writes them) that the figures (figures/figures.cpp) and the reproduction report
// (bench/repro_report.cpp) share, so a figure and the number quoted beside it come from one
// computation:
//   - Fig. 8: P or sigma_xy at strain gamma against phi - phi_J(gamma);
//   - Figs. 2b, 2c and 9: power-law exponents against the strain in a strain window;
//   - Fig. 4: where each state jams or melts under shear;
//   - Fig. 5b: the density of the constant-pressure runs.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "engine/csv_table.hpp"
#include "sweep/mean_error.hpp"
#include "sweep/ensemble.hpp"
#include "sweep/paper.hpp"
#include "engine/protocols/stress_strain.hpp"

namespace jam::sweep {


// Equal within a relative 1e-9 (table values such as phi_MAX and dphi, written and read back).
bool same_value(double a, double b);

// The first value of `seen` that equals v (same_value), or v, appended: strains that replicas
// accumulated with different round-off (0.010000000000000009 and ...12) fall into one group.
double snap_to(std::vector<double>& seen, double v);

// Linear interpolation of y(x) at xq on a monotone x (in log-log when x, xq > 0); NaN outside.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq);

// Fig. 8: one point per (gamma of phij.csv, dphi) at one phi_MAX, over the replicas that have
// both a shear run at dphi and phi_J(gamma): x = phi - phi_J(gamma) of the replica, y = P (or
// sigma_xy) at the applied strain gamma (interpolated in log gamma on the run's records). The
// means and errors are over those replicas.
struct JammingDistancePoint {
    double gamma = 0, dphi = 0;
    MeanError x, y;
};
// leave_out >= 0 leaves that replica out (a jackknife over replicas).
std::vector<JammingDistancePoint> jamming_distance_points(const CsvTable& shear,
                                                          const CsvTable& phij, double phi_max,
                                                          bool sigma, long leave_out = -1);
// The points a Fig. 8 fit takes: jammed on average (y above kJammedFloor), x > 0, and for
// sigma_xy gamma >= 0.01 (the paper's collapse holds there; sigma_xy = 0 at gamma = 0).
bool in_jamming_distance_fit(const JammingDistancePoint& p, bool sigma);

// The Fig. 8 fit (fit_power_law of the points in_jamming_distance_fit), and the jackknife over
// replicas of its exponent and log prefactor: the fit's own errors treat the points as
// independent, but the points at several strains are means of the same replicas.
struct JammingDistanceFit {
    PowerFit fit;
    int strains = 0;                                    // distinct gammas among the points fitted
    int replicas = 0;                                   // in the jackknife
    double exponent_jackknife = NAN, prefactor_rel_jackknife = NAN;  // standard errors
};
// gamma_lo <= gamma <= gamma_hi (in_strain_window) narrows the fit to those strains: the
// near-isotropic states (gamma <= kNearIsotropicStrain) against the shear-jammed ones
// (gamma >= kShearJammedStrain), which repro_report and the Fig. 8 figure fit apart: does one
// law hold for both?
inline constexpr double kNearIsotropicStrain = 0.01, kShearJammedStrain = 0.1;
// lo <= gamma <= hi, the ends within round-off (a probe's strain 0.010000000000000012 is 0.01).
bool in_strain_window(double gamma, double lo, double hi);
JammingDistanceFit jamming_distance_fit(const CsvTable& shear, const CsvTable& phij, double phi_max,
                                        bool sigma, double gamma_lo = 0,
                                        double gamma_hi = INFINITY);

// The exponent a of column = A gamma^a fitted per run (replica, dphi) of one phi_MAX over the
// jammed records (is_jammed(P), whatever the column) with lo <= x <= hi and a positive
// value (at least 3 of them), where x is the applied strain gamma - gamma_0, or with `per_dphi`
// gamma / dphi (Fig. 9c's scaled strain; runs with dphi > 0 only), then averaged over the runs
// at each dphi. Column "mu" is sigma_xy / P.
//   Figs. 2b, 2c: the shear-hardening exponents of "pressure" and "energy" (paper 1.5 and 3);
//   Fig. 9: mu's elastic (paper 1) and softening (paper 1/2) exponents, in windows of gamma/dphi.
struct StrainExponent {
    double dphi = 0;
    MeanError exponent;
    int runs = 0;  // runs at this dphi (some may lack enough jammed records in the window)
};
std::vector<StrainExponent> strain_exponents(const CsvTable& shear, double phi_max,
                                             const std::string& column, double lo, double hi,
                                             bool per_dphi = false);

// Fig. 4's boundaries: per run (replica, dphi) of one phi_MAX, whether its state starts jammed
// (is_jammed(P) at step 0), the first applied strain from which it is not as it started
// (it jams under shear, or melts) for at least `persist` consecutive records (or to the run's
// end: a flicker of fewer records is not a change), and the fraction of its records with applied
// strain >= `late_from` that are jammed (the large-strain state: 0.2, the yield-stress window).
// Grouped by (dphi, starts jammed), in increasing dphi. The strain is averaged in log10 (the
// schedule spans decades), over the runs that change; a run that never changes leaves it out.
//   Shear jamming (phi_MAX = 1.2, phi < phi_J0): starts unjammed, jams at the strain, late ~ 1.
//   Shear melting (phi_MAX = 0.8415, phi < phi_JS): starts jammed, unjams, late ~ 0.
inline constexpr int kChangePersist = 5;  // records a change must last to count
struct JammingBoundary {
    double dphi = 0;
    bool starts_jammed = false;
    int runs = 0;            // runs at this dphi that start so
    MeanError phi;           // their density
    MeanError log10_strain;  // log10 of the first strain at which the state changes
    MeanError late_jammed;   // per run: jammed fraction of the records at strain >= late_from
};
std::vector<JammingBoundary> jamming_boundaries(const CsvTable& shear, double phi_max,
                                                double late_from = 0.2,
                                                int persist = kChangePersist);

// Fig. 5b: the density of the constant-pressure runs (np_shear.csv) of one phi_MAX, over
// replicas: at the start (record 0, the trained state relaxed at the pressure) and each run's
// mean over its records with applied strain >= late_from (the large-strain density the paper
// compares with phi_JS). With a phij.csv, phi_J at its largest strain that the runs reached
// (else its largest) over its replicas, and the paired difference late - phi_J over the
// replicas in both tables (the same replica index and phi_J0: the same trained packing).
struct NpDensity {
    int runs = 0;
    MeanError start, late;
    double phi_j_gamma = NAN;  // the strain of phij.csv compared
    MeanError phi_j, paired;
};
NpDensity np_density(const CsvTable& np_shear, double phi_max, double late_from = 0.2,
                     const CsvTable* phij = nullptr);

// Fig. 7b: the yield stress against phi - phi_JS, pooled over every phi_MAX (and every table
// given, in their order): the state points whose mean phi is above phi_JS and whose mean yield
// stress is above kYieldFloor (below it the state flows), and the power-law fit of them. The
// figure draws this fit and repro_report prints it.
inline constexpr double kYieldFloor = 1e-8;
struct YieldStressFit {
    std::vector<double> x, y;  // phi - phi_JS and sigma^Y of the points fitted
    PowerFit fit;
};
YieldStressFit yield_stress_fit(const std::vector<const std::vector<Aggregate>*>& tables,
                                double phi_js = paper::kPhiJS);

}  // namespace jam::sweep
