// Summarises a repro_sweep (or console `sweep`) output directory against the paper's numbers:
// phi_J0 per phi_MAX, and power-law fits P = A dphi^a, G = B dphi^b, U = C dphi^c per phi_MAX
// (over the replicas' state points), printed as Markdown tables.
//   repro_report DIR [--fit-min DPHI] [--fit-max DPHI]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/protocols/ensemble.hpp"

using namespace jam;

namespace {

std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
    std::ifstream f(path);
    if (!f) {
        std::fprintf(stderr, "cannot read %s\n", path.c_str());
        std::exit(1);
    }
    std::string line;
    std::getline(f, line);
    std::vector<std::string> head;
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) head.push_back(h);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(f, line)) {
        if (line.empty()) continue;
        std::map<std::string, std::string> row;
        std::stringstream ls(line);
        size_t k = 0;
        for (std::string v; k < head.size() && std::getline(ls, v, ','); ++k) row[head[k]] = v;
        rows.push_back(row);
    }
    return rows;
}

double num(const std::map<std::string, std::string>& r, const std::string& k) {
    auto it = r.find(k);
    return it == r.end() || it->second.empty() ? NAN : std::stod(it->second);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: repro_report DIR [--fit-min DPHI] [--fit-max DPHI]\n");
        return 2;
    }
    double fit_min = 0, fit_max = 1;
    for (int i = 2; i + 1 < argc; i += 2) {
        if (std::string(argv[i]) == "--fit-min") fit_min = std::atof(argv[i + 1]);
        if (std::string(argv[i]) == "--fit-max") fit_max = std::atof(argv[i + 1]);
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
    return 0;
}
