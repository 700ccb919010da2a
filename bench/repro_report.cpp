// Summarises a repro_sweep (or console `sweep`) output directory against the paper's numbers:
// phi_J0 per phi_MAX, and power-law fits P = A dphi^a, G = B dphi^b, U = C dphi^c per phi_MAX
// (over the replicas' state points), printed as Markdown tables. When the states were sheared
// (yield_stress, gamma_s columns) it adds the yield stress against phi - phi_JS (paper
// Fig. 7b), the crossover strain gamma_s against dphi (Fig. 9b), and phi_J(gamma) (Fig. 5a)
// from phij.csv or partial_phij.csv.
//   repro_report DIR [--fit-min DPHI] [--fit-max DPHI] [--phi-js X]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/csv_rows.hpp"
#include "engine/protocols/ensemble.hpp"

using namespace jam;

namespace {

using bench::num;
using bench::read_csv;

struct MeanSe {
    double mean = NAN, se = NAN;
    int n = 0;
};

MeanSe mean_se(const std::vector<double>& v) {
    MeanSe m;
    double s = 0, s2 = 0;
    for (double x : v)
        if (std::isfinite(x)) s += x, s2 += x * x, ++m.n;
    if (m.n == 0) return m;
    m.mean = s / m.n;
    if (m.n > 1) m.se = std::sqrt(std::max(0.0, s2 / m.n - m.mean * m.mean) / (m.n - 1));
    return m;
}

// The shear-derived quantities, if the sweep sheared its states.
void report_shear(const std::vector<std::map<std::string, std::string>>& rows,
                  const std::string& dir, double phi_js) {
    // (phi_max, dphi) -> rows; only sheared sweeps have a nonzero yield stress somewhere.
    std::map<double, std::map<double, std::vector<const std::map<std::string, std::string>*>>> pts;
    bool sheared = false;
    for (const auto& r : rows) {
        if (!(num(r, "phi_j0") > 0)) continue;
        pts[num(r, "phi_max")][num(r, "dphi")].push_back(&r);
        if (num(r, "yield_stress") != 0) sheared = true;
    }
    if (!sheared) return;
    std::printf(
        "\nSheared states (yield stress: mean sigma_xy over applied gamma > 0.2; gamma_s: "
        "elastic-to-softening crossover):\n\n");
    std::printf(
        "| phi_MAX | dphi | seeds | phi | sigma^Y | gamma_s (seeds with one) |\n"
        "|---|---|---|---|---|---|\n");
    std::vector<double> xs, ys;  // sigma^Y against phi - phi_JS, all phi_MAX
    std::string gamma_fits;
    for (const auto& [pm, byd] : pts) {
        std::vector<double> gx, gy;
        for (const auto& [d, list] : byd) {
            std::vector<double> phi, sy, gs;
            for (const auto* r : list)
                phi.push_back(num(*r, "phi")), sy.push_back(num(*r, "yield_stress")),
                    gs.push_back(num(*r, "gamma_s"));
            const MeanSe mp = mean_se(phi), ms = mean_se(sy), mg = mean_se(gs);
            std::printf("| %.4f | %g | %zu | %.5f | %.3e +- %.1e | %.2e +- %.1e (%d) |\n", pm, d,
                        list.size(), mp.mean, ms.mean, ms.se, mg.mean, mg.se, mg.n);
            if (mp.mean > phi_js && ms.mean > 1e-8)
                xs.push_back(mp.mean - phi_js), ys.push_back(ms.mean);
            if (d > 0 && mg.n > 0 && mg.mean > 0) gx.push_back(d), gy.push_back(mg.mean);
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
    if (xs.size() >= 2) {
        const PowerFit f = fit_power_law(xs, ys);
        std::printf(
            "- sigma^Y = %.4g (phi - phi_JS)^(%.2f +- %.2f), phi_JS = %.4f, over %d "
            "(phi_MAX, dphi) points with phi > phi_JS (paper, Fig. 7b: exponent 1.01)\n",
            f.prefactor, f.exponent, f.exponent_err, phi_js, f.points);
    }
    // phi_J(gamma), if measured.
    std::string file = dir + "/phij.csv";
    if (!std::ifstream(file)) file = dir + "/partial_phij.csv";
    if (!std::ifstream(file)) return;
    std::map<double, std::map<double, std::vector<double>>> pj;  // phi_max -> gamma -> phi_J
    for (const auto& r : read_csv(file))
        pj[num(r, "phi_max")][num(r, "gamma")].push_back(num(r, "phi_j"));
    std::printf(
        "\nphi_J(gamma) from the state at phi = 0.843 (paper, Fig. 5a: converges to "
        "phi_JS ~ 0.8426):\n\n| phi_MAX | gamma | seeds | phi_J(gamma) |\n|---|---|---|---|\n");
    for (const auto& [pm, byg] : pj)
        for (const auto& [g, v] : byg) {
            const MeanSe m = mean_se(v);
            std::printf("| %.4f | %g | %d | %.5f +- %.5f |\n", pm, g, m.n, m.mean, m.se);
        }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: repro_report DIR [--fit-min DPHI] [--fit-max DPHI] [--phi-js X]\n");
        return 2;
    }
    double fit_min = 0, fit_max = 1;
    double phi_js = 0.8426;  // the paper's value; --phi-js to use another
    for (int i = 2; i + 1 < argc; i += 2) {
        if (std::string(argv[i]) == "--fit-min") fit_min = std::atof(argv[i + 1]);
        if (std::string(argv[i]) == "--fit-max") fit_max = std::atof(argv[i + 1]);
        if (std::string(argv[i]) == "--phi-js") phi_js = std::atof(argv[i + 1]);
    }
    const std::string dir = argv[1];
    std::string file = dir + "/replicas.csv";
    if (!std::ifstream(file)) file = dir + "/partial.csv";
    const auto rows = read_csv(file);
    // phi_J0 per phi_MAX (one value per seed; keyed by seed index, so the rows of several runs
    // of the same sweep can be concatenated).
    std::map<double, std::map<int, double>> pj;
    std::map<double, std::map<double, std::vector<const std::map<std::string, std::string>*>>> pts;
    for (const auto& r : rows) {
        const double pm = num(r, "phi_max"), p0 = num(r, "phi_j0");
        if (!(p0 > 0)) continue;
        pj[pm][static_cast<int>(num(r, "seed_index"))] = p0;
        pts[pm][num(r, "dphi")].push_back(&r);
    }
    std::printf("Source: %s (%zu rows)\n\n", file.c_str(), rows.size());
    std::printf("| phi_MAX | seeds | phi_J0 (mean +- s.e.) | min | max |\n|---|---|---|---|---|\n");
    for (const auto& [pm, m] : pj) {
        double s = 0, s2 = 0, lo = 1, hi = 0;
        for (const auto& [rep, v] : m)
            s += v, s2 += v * v, lo = std::min(lo, v), hi = std::max(hi, v);
        const double n = m.size(), mean = s / n;
        const double se = n > 1 ? std::sqrt(std::max(0.0, s2 / n - mean * mean) / (n - 1)) : NAN;
        std::printf("| %.4f | %zu | %.5f +- %.5f | %.5f | %.5f |\n", pm, m.size(), mean, se, lo,
                    hi);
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
        const PowerFit fp = fit_power_law(x, p), fg = fit_power_law(x, g), fu = fit_power_law(x, u);
        std::printf(
            "| %.4f | %.4f dphi^(%.3f +- %.3f) | %.4f dphi^(%.3f +- %.3f) | %.4f dphi^(%.3f +- "
            "%.3f) | %.3f |\n",
            pm, fp.prefactor, fp.exponent, fp.exponent_err, fg.prefactor, fg.exponent,
            fg.exponent_err, fu.prefactor, fu.exponent, fu.exponent_err, z0);
    }
    report_shear(rows, dir, phi_js);
    return 0;
}
