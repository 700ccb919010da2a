// Summarises a repro_sweep (or console `sweep`) output directory against the paper's numbers:
// phi_J0 per phi_MAX, and power-law fits P = A dphi^a, G = B dphi^b, U = C dphi^c per phi_MAX
// (over the replicas' state points), printed as Markdown tables. When the states were sheared
// (yield_stress, gamma_s columns) it adds the yield stress against phi - phi_JS (paper
// Fig. 7b), the crossover strain gamma_s against dphi (Fig. 9b), and phi_J(gamma) (Fig. 5a)
// from phij.csv or partial_phij.csv.
//   repro_report DIR [--fit-min DPHI] [--fit-max DPHI] [--phi-js X] [--pressure [--n N]]
//                [--probe CSV]... [--hardening LO:HI]
// --pressure adds the analysis of P's prefactor against the paper's (--n: N for the paper's U
// read as a total energy, default 1156). --probe summarises a table written by
// assets/repro/phi_j0_probe.sh (phi_J at zero strain from several starts).
// With shear.csv it adds the shear-hardening exponents of P and U in the strain window
// --hardening LO:HI (default 0.01:0.1) and mu's elastic and softening exponents (Fig. 9), and
// with phij.csv the Fig. 8 collapse fits, and where each state jams or melts under shear (Fig. 4);
// with np_shear.csv the density of the constant-pressure runs (Fig. 5b).
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/csv_rows.hpp"
#include "sweep/mean_error.hpp"
#include "sweep/ensemble.hpp"
#include "sweep/fits.hpp"
#include "sweep/paper.hpp"
#include "sweep/records.hpp"
#include "storage/table_files.hpp"

using namespace jam;
using namespace jam::sweep;

namespace {

using bench::num;
using bench::read_csv;

// The shear-derived quantities, if the sweep sheared its states.
void report_shear(const std::vector<std::map<std::string, std::string>>& rows,
                  const std::string& replicas_file, const std::string& dir, double phi_js) {
    // (phi_max, dphi) -> rows; only sheared sweeps have a nonzero yield stress somewhere.
    std::map<double, std::map<double, std::vector<const std::map<std::string, std::string>*>>> pts;
    bool sheared = false;
    for (const auto& r : rows) {
        // A failed replica's row without a state point (no dphi) has nothing to report here.
        if (!(num(r, "phi_j0") > 0) || !std::isfinite(num(r, "dphi"))) continue;
        pts[num(r, "phi_max")][num(r, "dphi")].push_back(&r);
        if (num(r, "yield_stress") != 0) sheared = true;
    }
    if (!sheared) return;
    // The state points averaged over seeds as the figures average them (sweep/records.hpp).
    std::vector<Aggregate> stats;
    try {
        stats = aggregate(read_replica_table(io::read_csv_table(replicas_file)));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "repro_report: %s\n", e.what());
        std::exit(2);
    }
    std::printf(
        "\nSheared states (yield stress: mean sigma_xy over applied gamma > 0.2; gamma_s: "
        "elastic-to-softening crossover):\n\n");
    std::printf(
        "| phi_MAX | dphi | seeds | phi | sigma^Y | gamma_s (seeds with one) |\n"
        "|---|---|---|---|---|---|\n");
    std::string gamma_fits;
    for (const auto& [pm, byd] : pts) {
        std::vector<double> gx, gy;
        for (const auto& [d, list] : byd) {
            std::vector<double> phi, sy, gs;
            for (const auto* r : list)
                phi.push_back(num(*r, "phi")), sy.push_back(num(*r, "yield_stress")),
                    gs.push_back(num(*r, "gamma_s"));
            const Estimate mp = estimate(phi), ms = estimate(sy), mg = estimate(gs);
            std::printf("| %.4f | %g | %zu | %.5f | %.3e +- %.1e | %.2e +- %.1e (%d) |\n", pm, d,
                        list.size(), mp.mean, ms.mean, ms.err, mg.mean, mg.err, mg.count);
            if (d > 0 && mg.count > 0 && mg.mean > 0) gx.push_back(d), gy.push_back(mg.mean);
        }
        if (gx.size() >= 2) {
            const PowerFit f = fit_power_law(gx, gy);
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "- phi_MAX = %.4f: gamma_s = %.3g dphi^(%.2f +- %.2f) over %d dphi > 0 "
                          "(paper, Fig. 9b: gamma_s ~ dphi)\n",
                          pm, f.prefactor, f.exponent, f.exponent_err, f.points);
            gamma_fits += buf;
        }
    }
    std::printf("\n%s", gamma_fits.c_str());
    // sigma^Y against phi - phi_JS over every phi_MAX: the pipeline's fit, as Fig. 7b draws it.
    const YieldStressFit y = yield_stress_fit({&stats}, phi_js);
    if (y.x.size() >= 2) {
        const PowerFit& f = y.fit;
        std::printf(
            "- sigma^Y = %.4g (phi - phi_JS)^(%.2f +- %.2f), phi_JS = %.4f, over %d "
            "(phi_MAX, dphi) points with phi > phi_JS (paper, Fig. 7b: exponent %g)\n",
            f.prefactor, f.exponent, f.exponent_err, phi_js, f.points, paper::kYieldExponent);
    }
    // phi_J(gamma), if measured.
    const std::string file = io::sweep_table_file(dir, "phij");
    if (file.empty()) return;
    std::map<double, std::map<double, std::vector<double>>> pj;  // phi_max -> gamma -> phi_J
    std::vector<double> gammas;  // one group per strain, whatever each replica's round-off
    // phi_JS, the large-gamma limit: each replica's mean phi_J over gamma >= kLargeGamma (all
    // phi_MAX: the limit forgets the training), then mean +- s.e. over replicas.
    constexpr double kLargeGamma = 0.3;
    std::map<std::pair<double, int>, MeanError> large;  // (phi_max, replica)
    for (const auto& r : read_csv(file)) {
        const double pm = num(r, "phi_max"), g = num(r, "gamma"), v = num(r, "phi_j");
        pj[pm][snap_to(gammas, g)].push_back(v);
        if (g >= kLargeGamma * (1 - 1e-9)) large[{pm, static_cast<int>(num(r, "replica"))}].add(v);
    }
    std::printf(
        "\nphi_J(gamma) from the state at phi = %g (paper, Fig. 5a: converges to "
        "phi_JS ~ %g):\n\n| phi_MAX | gamma | seeds | phi_J(gamma) |\n|---|---|---|---|\n",
        paper::kPhiJGammaPhi, paper::kPhiJS);
    for (const auto& [pm, byg] : pj)
        for (const auto& [g, v] : byg) {
            const Estimate m = estimate(v);
            std::printf("| %.4f | %g | %d | %.5f +- %.5f |\n", pm, g, m.count, m.mean, m.err);
        }
    std::vector<double> per_replica;
    for (const auto& [key, m] : large)
        if (m.count() > 0) per_replica.push_back(m.mean());
    if (per_replica.size() >= 2) {
        const Estimate m = estimate(per_replica);
        std::printf(
            "\n- phi_JS (each replica's mean phi_J(gamma) over gamma >= %g, then over %d "
            "replicas of every phi_MAX) = %.5f +- %.5f (paper: ~%g)\n",
            kLargeGamma, m.count, m.mean, m.err, paper::kPhiJS);
    }
}

// Where P's prefactor differs from the paper's (P = 0.2866 dphi^1.0266). Per phi_MAX:
// P/dphi per dphi against the paper's law, the identity P = (phi^2/a_bar) dU/dphi on the kept
// replicas, what the paper's own U fit (C = 325.14 read as the total energy, C/N per particle)
// implies for P, and the P prefactor for several fit ranges and averagings.
constexpr double kPaperA = paper::kPressure.prefactor, kPaperAlpha = paper::kPressure.exponent;
constexpr double kPaperC = paper::kEnergy.prefactor, kPaperGammaU = paper::kEnergy.exponent;
constexpr double kABar = 1.16238928;  // (pi/4)(1 + 1.4^2)/2, mean disk area, sigma_S = 1

using Rows = std::vector<const std::map<std::string, std::string>*>;

// Fits P against dphi over [lo, hi] four ways; returns a Markdown cell row.
std::string pressure_fits(const std::map<double, Rows>& byd, double lo, double hi,
                          bool per_seed_fits = true) {
    std::vector<double> x, pm, pg, logoff;
    std::map<int, std::pair<std::vector<double>, std::vector<double>>> per_seed;
    for (const auto& [d, list] : byd) {
        if (d < lo * 0.999 || d > hi * 1.001) continue;
        double s = 0, sl = 0;
        for (const auto* r : list) {
            const double p = num(*r, "pressure");
            s += p, sl += std::log(p);
            logoff.push_back(std::log(p) - kPaperAlpha * std::log(d));
            auto& ps = per_seed[static_cast<int>(num(*r, "seed_index"))];
            ps.first.push_back(d), ps.second.push_back(p);
        }
        x.push_back(d), pm.push_back(s / list.size()), pg.push_back(std::exp(sl / list.size()));
    }
    if (x.size() < 2) return "";
    const PowerFit fm = fit_power_law(x, pm), fg = fit_power_law(x, pg);
    std::vector<double> a, e;
    for (const auto& [seed, v] : per_seed)
        if (v.first.size() == x.size()) {
            const PowerFit f = fit_power_law(v.first, v.second);
            a.push_back(f.prefactor), e.push_back(f.exponent);
        }
    const Estimate ma = estimate(a), me = estimate(e), mo = estimate(logoff);
    char seeds[120] = "-";
    if (per_seed_fits)
        std::snprintf(seeds, sizeof seeds, "%.4f +- %.4f, a = %.4f (%d)", ma.mean, ma.err, me.mean,
                      ma.count);
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "| %g..%g | %.4f dphi^%.4f | %.4f dphi^%.4f | %s | %.4f (%.2f) |\n", lo, hi,
                  fm.prefactor, fm.exponent, fg.prefactor, fg.exponent, seeds, std::exp(mo.mean),
                  std::exp(mo.mean) / kPaperA);
    return buf;
}

void report_pressure(const std::map<double, std::map<double, Rows>>& pts, int n_particles) {
    std::printf(
        "\nPressure prefactor. Paper: P = %.4f dphi^%.4f; its U = %.2f dphi^%.5f "
        "read as the total energy (C/N = %.4f per particle at N = %d) implies through "
        "P = (phi^2/a_bar) dU/dphi, a_bar = %.5f, P_U = (phi^2/a_bar) %.5f (C/N) dphi^%.5f.\n",
        kPaperA, kPaperAlpha, kPaperC, kPaperGammaU, kPaperC / n_particles, n_particles, kABar,
        kPaperGammaU, kPaperGammaU - 1);
    for (const auto& [pm, byd] : pts) {
        // The exponent of U over 1e-5..1e-2 (seed means) for dU/dphi = c U / dphi.
        std::vector<double> xu, yu;
        for (const auto& [d, list] : byd) {
            if (d < 0.999e-5 || d > 1.001e-2) continue;
            double s = 0;
            for (const auto* r : list) s += num(*r, "energy");
            xu.push_back(d), yu.push_back(s / list.size());
        }
        const double cu = xu.size() >= 2 ? fit_power_law(xu, yu).exponent : 2.0;
        std::printf(
            "\nphi_MAX = %.4f (U exponent over 1e-5..1e-2: c = %.4f):\n\n"
            "| dphi | replicas | <P>/dphi | exp<log P>/dphi | <P> / paper's P | identity "
            "(phi^2/a_bar) c U/dphi / P | paper's P_U / paper's P | <P> / paper's P_U |\n"
            "|---|---|---|---|---|---|---|---|\n",
            pm, cu);
        for (const auto& [d, list] : byd) {
            std::vector<double> p, lp, id, phi;
            for (const auto* r : list) {
                const double pr = num(*r, "pressure"), u = num(*r, "energy"), f = num(*r, "phi");
                p.push_back(pr / d), lp.push_back(std::log(pr)), phi.push_back(f);
                id.push_back(f * f / kABar * cu * u / d / pr);
            }
            const Estimate mp = estimate(p), ml = estimate(lp), mi = estimate(id), mf = estimate(phi);
            const double paper_p = kPaperA * std::pow(d, kPaperAlpha);
            const double paper_pu = mf.mean * mf.mean / kABar * kPaperGammaU *
                                    (kPaperC / n_particles) * std::pow(d, kPaperGammaU - 1);
            std::printf("| %g | %d | %.4f +- %.4f | %.4f | %.3f | %.3f +- %.3f | %.3f | %.3f |\n",
                        d, mp.count, mp.mean, mp.err, std::exp(ml.mean) / d, mp.mean * d / paper_p,
                        mi.mean, mi.err, paper_pu / paper_p, mp.mean * d / paper_pu);
        }
        std::printf(
            "\n| fit range | fit of <P> | fit of exp<log P> | per-seed fits: mean A +- s.e., "
            "mean a (seeds) | A at the paper's a = %g (/ %g) |\n|---|---|---|---|---|\n",
            kPaperAlpha, kPaperA);
        const double ranges[][2] = {{1e-5, 1e-2}, {1e-5, 1e-4}, {1e-5, 1e-3}, {1e-4, 1e-2},
                                    {1e-3, 1e-2}, {1e-3, 1e-1}, {1e-5, 1e-1}};
        for (const auto& rg : ranges) std::printf("%s", pressure_fits(byd, rg[0], rg[1]).c_str());
    }
    // All training depths pooled, in case the paper's dashed line fits every phi_MAX at once.
    std::map<double, Rows> pooled;
    for (const auto& [pm, byd] : pts)
        for (const auto& [d, list] : byd)
            pooled[d].insert(pooled[d].end(), list.begin(), list.end());
    std::printf(
        "\nAll phi_MAX pooled:\n\n"
        "| fit range | fit of <P> | fit of exp<log P> | per-seed fits | A at a = %g |\n"
        "|---|---|---|---|---|\n%s",
        kPaperAlpha, pressure_fits(pooled, 1e-5, 1e-2, false).c_str());
}

// The table of assets/repro/phi_j0_probe.sh (phi_J at zero strain from several starts
// against the phi_J0 of the same training), summarised per N and probe.
void report_probe(const std::string& file) {
    std::map<std::pair<int, std::string>, std::vector<double>> by;
    for (const auto& r : read_csv(file))
        by[{static_cast<int>(num(r, "n")), r.at("probe")}].push_back(num(r, "phi_j") -
                                                                     num(r, "phi_j0"));
    std::printf(
        "\nphi_J(0) - phi_J0 by start of the probe (%s):\n\n"
        "| N | probe | seeds | mean +- s.e. | min | max | seeds with > 1e-5 |\n"
        "|---|---|---|---|---|---|---|\n",
        file.c_str());
    for (const auto& [key, v] : by) {
        const Estimate m = estimate(v);
        double lo = 1, hi = -1;
        int big = 0;
        for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x), big += x > 1e-5;
        std::printf("| %d | %s | %d | %.2e +- %.1e | %.1e | %.1e | %d |\n", key.first,
                    key.second.c_str(), m.count, m.mean, m.err, lo, hi, big);
    }
}

// A sweep table of DIR (sweep_table_file), read; nullopt if there is none or it has no rows.
std::optional<CsvTable> read_table(const std::string& dir, const std::string& name) {
    const std::string f = io::sweep_table_file(dir, name);
    if (f.empty()) return std::nullopt;
    try {
        CsvTable t = io::read_csv_table(f);
        if (t.rows() == 0) return std::nullopt;
        return t;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        std::exit(2);
    }
}

// Fig. 5b: phi(gamma, P) of the constant-pressure runs, at the start and over gamma >= 0.2,
// beside phi_J(gamma) of phij.csv (np_density picks the strain) when the sweep has both.
void report_np(const std::string& dir) {
    const std::optional<CsvTable> np = read_table(dir, "np_shear");
    if (!np) return;
    const std::optional<CsvTable> phij = read_table(dir, "phij");
    std::printf(
        "\nFig. 5b: density of the constant-pressure runs, at gamma = 0 and each run's mean over "
        "gamma >= 0.2, mean +- s.e. over replicas; with phij.csv, phi_J at its largest strain the "
        "runs reached and "
        "the difference of the two on the same trained packings (paper: phi(gamma, P = 1e-5) ~ "
        "phi_J(gamma), tending to phi_JS ~ %g):\n\n| phi_MAX | runs | phi at gamma = 0 | "
        "phi, gamma >= 0.2 | phi_J(gamma) of phij.csv | phi - phi_J, paired |\n"
        "|---|---|---|---|---|---|\n",
        paper::kPhiJS);
    std::set<double> depths;
    for (double pm : np->col("phi_max")) depths.insert(pm);
    auto cell = [](const MeanError& m, const char* fmt) {
        if (m.count() == 0) return std::string("-");
        char buf[96];
        std::snprintf(buf, sizeof buf, fmt, m.mean(), m.err(), m.count());
        return std::string(buf);
    };
    for (double pm : depths) {
        const NpDensity d = np_density(*np, pm, 0.2, phij ? &*phij : nullptr);
        std::string pj = cell(d.phi_j, "%.5f +- %.5f (%d replicas)");
        if (d.phi_j.count() > 0) {
            char at[32];
            std::snprintf(at, sizeof at, " at gamma = %g", d.phi_j_gamma);
            pj += at;
        }
        const std::string late =
            d.late.count() > 0 ? cell(d.late, "%.5f +- %.5f") : "n/a (no record at gamma >= 0.2)";
        std::printf("| %.4f | %d | %.5f +- %.5f | %s | %s | %s |\n", pm, d.runs, d.start.mean(),
                    d.start.err(), late.c_str(), pj.c_str(),
                    cell(d.paired, "%+.5f +- %.5f (%d)").c_str());
    }
}

// From the shear records, the shear-hardening exponents of P and U (paper, Figs. 2b,
// 2c: P ~ gamma^1.5, U ~ gamma^3) in the strain window [g_lo, g_hi], per replica then averaged;
// with phij.csv, the Fig. 8 collapse fits P = P0 (phi - phi_J(gamma))^a over every gamma and
// sigma_xy = sigma_0 (phi - phi_J(gamma))^b over gamma >= 0.01 (the figure's points and fit).
void report_shear_fits(const std::string& dir, double g_lo, double g_hi) {
    const std::optional<CsvTable> shear = read_table(dir, "shear");
    if (!shear) return;
    const std::optional<CsvTable> phij = read_table(dir, "phij");
    std::set<double> depths;
    for (double pm : shear->col("phi_max")) depths.insert(pm);
    std::printf(
        "\nShear hardening: exponent a of P = A gamma^a and of U = C gamma^a fitted per seed over "
        "%g <= gamma <= %g (jammed records: P > 1e-9, for U too), mean +- s.e. over seeds (paper, "
        "Figs. 2b and 2c: 1.5 and 3):\n\n| phi_MAX | dphi | seeds fitted / runs | a (P) | a (U) |\n"
        "|---|---|---|---|---|\n",
        g_lo, g_hi);
    for (double pm : depths) {
        const auto hp = strain_exponents(*shear, pm, "pressure", g_lo, g_hi);
        const auto hu = strain_exponents(*shear, pm, "energy", g_lo, g_hi);
        for (std::size_t k = 0; k < hp.size() && k < hu.size(); ++k)
            std::printf("| %.4f | %g | %d / %d | %.3f +- %.3f | %.3f +- %.3f |\n", pm, hp[k].dphi,
                        hp[k].exponent.count(), hp[k].runs, hp[k].exponent.mean(),
                        hp[k].exponent.err(), hu[k].exponent.mean(), hu[k].exponent.err());
    }
    // Fig. 4: where each state jams (or melts) under shear, and its large-strain state.
    std::printf(
        "\nFig. 4 boundaries: the first applied strain from which a run's state is not as it "
        "started (jammed: P > %g) for %d records or more, log-mean over the runs that change, x/ "
        "its standard error; "
        "and the fraction of a run's records at gamma >= 0.2 that are jammed, mean +- s.e. "
        "(paper, Fig. 4: below phi_J0 a trained packing jams under shear, below phi_JS a poorly "
        "trained one melts):\n\n| phi_MAX | dphi | phi | starts | runs (changed) | changes at "
        "gamma | jammed at gamma >= 0.2 |\n|---|---|---|---|---|---|---|\n",
        kJammedFloor, kChangePersist);
    for (double pm : depths)
        for (const JammingBoundary& b : jamming_boundaries(*shear, pm)) {
            const MeanError& l = b.log10_strain;
            char at[64] = "never";
            if (l.count() > 0)
                std::snprintf(at, sizeof at, l.count() > 1 ? "%.2e x/ %.2f" : "%.2e",
                              std::pow(10.0, l.mean()), std::pow(10.0, l.err()));
            std::printf("| %.4f | %g | %.5f | %s | %d (%d) | %s | %.2f +- %.2f |\n", pm, b.dphi,
                        b.phi.mean(), b.starts_jammed ? "jammed" : "unjammed", b.runs, l.count(),
                        at, b.late_jammed.mean(), b.late_jammed.err());
        }
    // Fig. 9: mu = sigma_xy / P ~ gamma in the elastic regime and ~ gamma^(1/2) in the softening
    // regime, which the collapse of mu / dphi^(1/2) against gamma / dphi puts at gamma / dphi
    // below and above ~0.1 (gamma_s ~ 0.15 dphi here): the windows are in gamma / dphi.
    constexpr double kElastic[2] = {0, 0.02}, kSoftening[2] = {0.5, 5};
    std::printf(
        "\nFig. 9: exponent of mu = sigma_xy / P against gamma, fitted per seed in windows of "
        "gamma / dphi (elastic %g..%g, softening %g..%g), mean +- s.e. over seeds (paper: 1 and "
        "1/2, from the collapse of mu / dphi^0.5 against gamma / dphi):\n\n"
        "| phi_MAX | dphi | seeds fitted (elastic, softening) / runs | elastic | softening |\n"
        "|---|---|---|---|---|\n",
        kElastic[0], kElastic[1], kSoftening[0], kSoftening[1]);
    for (double pm : depths) {
        const auto el = strain_exponents(*shear, pm, "mu", kElastic[0], kElastic[1], true);
        const auto so = strain_exponents(*shear, pm, "mu", kSoftening[0], kSoftening[1], true);
        for (std::size_t k = 0; k < el.size() && k < so.size(); ++k)
            std::printf("| %.4f | %g | %d, %d / %d | %.3f +- %.3f | %.3f +- %.3f |\n", pm,
                        el[k].dphi, el[k].exponent.count(), so[k].exponent.count(), el[k].runs,
                        el[k].exponent.mean(), el[k].exponent.err(), so[k].exponent.mean(),
                        so[k].exponent.err());
    }
    if (!phij) return;
    std::printf(
        "\nFig. 8 collapse: P and sigma_xy at strain gamma against phi - phi_J(gamma) (seed means "
        "per (gamma, dphi); paper: P0 = %g, exponent %g; sigma_0 = %g, exponent %g "
        "for gamma >= 0.01). Beside the fit over every strain, the near-isotropic states "
        "(gamma <= 0.01) and the shear-jammed ones (gamma >= 0.1) alone: one law holds for both "
        "only if their fits agree:\n\n"
        "| phi_MAX | quantity | strains | points (gammas) | prefactor | exponent |\n"
        "|---|---|---|---|---|---|\n",
        paper::kJammingDistanceP.prefactor, paper::kJammingDistanceP.exponent,
        paper::kJammingDistanceSigma.prefactor, paper::kJammingDistanceSigma.exponent);
    struct Window {
        const char* name;
        double lo, hi;
    };
    const Window windows[] = {{"all", 0, INFINITY},
                              {"<= 0.01", 0, kNearIsotropicStrain},
                              {">= 0.1", kShearJammedStrain, INFINITY}};
    for (double pm : depths)
        for (const bool sigma : {false, true})
            for (const Window& w : windows) {
                const JammingDistanceFit j =
                    jamming_distance_fit(*shear, *phij, pm, sigma, w.lo, w.hi);
                const PowerFit& f = j.fit;
                if (f.points < 3) continue;  // two points always fit exactly
                std::printf(
                    "| %.4f | %s | %s | %d (%d) | %.4g +- %.0f%% (jackknife %.0f%%) | "
                    "%.3f +- %.3f (jackknife %.3f, %d replicas) |\n",
                    pm, sigma ? "sigma_xy" : "P", w.name, f.points, j.strains, f.prefactor,
                    100 * f.prefactor_rel_err, 100 * j.prefactor_rel_jackknife, f.exponent,
                    f.exponent_err, j.exponent_jackknife, j.replicas);
            }
}

}  // namespace

int run(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: repro_report DIR [--fit-min DPHI] [--fit-max DPHI] [--phi-js X] "
                     "[--pressure [--n N]] [--probe CSV]... [--hardening LO:HI]\n");
        return 2;
    }
    double fit_min = 0, fit_max = 1;
    double hard_lo = 0.01, hard_hi = 0.1;  // the shear-hardening window
    double phi_js = paper::kPhiJS;  // the paper's value; --phi-js to use another
    bool pressure = false;
    std::vector<std::string> probe_files;
    int n_particles = 1156;
    for (int i = 2; i < argc; i += 2) {
        if (std::string(argv[i]) == "--pressure") {
            pressure = true;
            --i;
            continue;
        }
        if (i + 1 >= argc) break;
        if (std::string(argv[i]) == "--probe") probe_files.push_back(argv[i + 1]);
        if (std::string(argv[i]) == "--n") n_particles = std::atoi(argv[i + 1]);
        if (std::string(argv[i]) == "--fit-min") fit_min = std::atof(argv[i + 1]);
        if (std::string(argv[i]) == "--fit-max") fit_max = std::atof(argv[i + 1]);
        if (std::string(argv[i]) == "--phi-js") phi_js = std::atof(argv[i + 1]);
        if (std::string(argv[i]) == "--hardening" &&
            std::sscanf(argv[i + 1], "%lf:%lf", &hard_lo, &hard_hi) != 2) {
            std::fprintf(stderr, "repro_report: --hardening wants LO:HI, not %s\n", argv[i + 1]);
            return 2;
        }
    }
    const std::string dir = argv[1];
    const std::string file = io::sweep_table_file(dir, "replicas");
    if (file.empty()) {
        std::fprintf(stderr, "repro_report: %s has no replicas.csv and no partial.csv with rows\n",
                     dir.c_str());
        return 2;
    }
    const auto rows = read_csv(file);
    // phi_J0 per phi_MAX (one value per seed; keyed by seed index, so the rows of several runs
    // of the same sweep can be concatenated).
    std::map<double, std::map<int, double>> pj;
    std::map<double, std::map<double, std::vector<const std::map<std::string, std::string>*>>> pts;
    for (const auto& r : rows) {
        const double pm = num(r, "phi_max"), p0 = num(r, "phi_j0");
        // Rows without a state point: replicas that failed before their first (no dphi).
        if (!(p0 > 0) || !std::isfinite(num(r, "dphi"))) continue;
        pj[pm][static_cast<int>(num(r, "seed_index"))] = p0;
        pts[pm][num(r, "dphi")].push_back(&r);
    }
    std::printf("Source: %s (%zu rows)\n\n", file.c_str(), rows.size());
    std::printf("| phi_MAX | seeds | phi_J0 (mean +- s.e.) | min | max |\n|---|---|---|---|---|\n");
    for (const auto& [pm, m] : pj) {
        MeanError e;
        double lo = 1, hi = 0;
        for (const auto& [rep, v] : m) e.add(v), lo = std::min(lo, v), hi = std::max(hi, v);
        std::printf("| %.4f | %zu | %.5f +- %.5f | %.5f | %.5f |\n", pm, m.size(), e.mean(),
                    e.err(), lo, hi);
    }
    std::printf("\nFits of seed-averaged values, %g <= dphi <= %g:\n\n", fit_min, fit_max);
    std::printf(
        "| phi_MAX | P = A dphi^a | G = B dphi^b (Hessian) | U = C dphi^c | Z at smallest dphi "
        "|\n|---|---|---|---|---|\n");
    for (const auto& [pm, byd] : pts) {
        std::vector<double> x, p, g, u;
        double z0 = NAN;
        for (const auto& [d, list] : byd) {
            if (d < fit_min || d > fit_max) continue;
            double sp = 0, sg = 0, su = 0, sz = 0;
            for (const auto* r : list)
                sp += num(*r, "pressure"), sg += num(*r, "g_hessian"), su += num(*r, "energy"),
                    sz += num(*r, "z");
            const double n = list.size();
            x.push_back(d), p.push_back(sp / n), g.push_back(sg / n), u.push_back(su / n);
            if (std::isnan(z0)) z0 = sz / n;
        }
        // A sweep without moduli (--no-hessian) stores G = 0: no fit, rather than "0 dphi^0".
        auto law = [&](const std::vector<double>& y) {
            const PowerFit f = fit_power_law(x, y);
            if (f.points < 2) return std::string("n/a (fewer than 2 positive values)");
            char b[96];
            std::snprintf(b, sizeof b, "%.4f dphi^(%.3f +- %.3f)", f.prefactor, f.exponent,
                          f.exponent_err);
            return std::string(b);
        };
        std::printf("| %.4f | %s | %s | %s | %.3f |\n", pm, law(p).c_str(), law(g).c_str(),
                    law(u).c_str(), z0);
    }
    if (pressure) report_pressure(pts, n_particles);
    for (const auto& f : probe_files) report_probe(f);
    report_shear(rows, file, dir, phi_js);
    report_shear_fits(dir, hard_lo, hard_hi);
    report_np(dir);
    return 0;
}

// A table that cannot be read (a missing column, a malformed number) ends the report with the
// reader's message, which names the file and what is wrong.
int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fflush(stdout);
        std::fprintf(stderr, "repro_report: %s\n", e.what());
        return 1;
    }
}
