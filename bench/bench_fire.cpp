// Benchmark of the engine core: FIRE from random starts at phi = 0.85 and 0.90 to mean
// |f| < 1e-14, N = 1156, one core. Prints per-iteration cost, iterations (median over seeds), and
// the cost per particle at larger N.
//   bench_fire [--seeds K] [--dt DT] [--bitzek] [--style jamscope|lammps] [--norm mean|two]
//              [--ftol X] [--skin X] [--large] [--sizes N,N,...]
//              (--large adds N = 1e4 and 1e5; --sizes those N instead)
// --style lammps is FireParams::lammps() (LAMMPS `min_style fire` step for step); --norm two
// --ftol X stops where LAMMPS' `minimize 0 X ...` does. bench/lammps_reference/ has LAMMPS' side.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/bench_clock.hpp"
#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"
#include "engine/fire.hpp"

using namespace jam;

struct Run {
    long iterations;
    double us_per_iter;
    double mean_force;
    double energy;
    std::string reason;
    long builds;
};

static double g_skin = 0;  // --skin: the neighbour-list skin (0: the model's default)

static Run run(int n, double phi, std::uint64_t seed, const FireParams& fp) {
    RandomPackingParams p;
    p.n = n;
    p.phi = phi;
    p.seed = seed;
    Configuration c = random_packing(p);
    EnergyModel model;
    if (g_skin > 0) model.neighbor_list().set_skin(g_skin);
    const double t0 = bench::thread_cpu_seconds();
    const MinimizeResult r = minimize_fire(c, model, {.fire = fp});
    const double s = bench::thread_cpu_seconds() - t0;
    if (std::getenv("JAM_BENCH_FORCES")) {  // the force kernel alone on the relaxed packing
        Positions f(2, n);
        const int contacts = model.compute(c, f).n_contacts;
        const double t1 = bench::thread_cpu_seconds();
        for (int k = 0; k < 2000; ++k) model.compute(c, f);
        const double us = 1e6 * (bench::thread_cpu_seconds() - t1) / 2000;
        std::printf("    force kernel: %.2f us per call, %zu pairs in list, %d in contact\n", us,
                    model.neighbor_list().pairs().size(), contacts);
    }
    Run out;
    out.iterations = r.iterations;
    out.us_per_iter = 1e6 * s / std::max(1L, r.iterations);
    out.mean_force = r.mean_force;
    out.energy = r.energy;
    out.reason = to_string(r.reason);
    out.builds = r.list_builds;
    return out;
}

static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty()
               ? 0
               : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

int main(int argc, char** argv) {
    int seeds = 5;
    bool large = false;
    std::vector<int> large_sizes = {10000, 100000};
    FireParams fp;
    auto usage = [] {
        std::fprintf(stderr,
                     "usage: bench_fire [--seeds K] [--dt DT] [--bitzek] [--style jamscope|lammps] "
                     "[--norm mean|two] [--ftol X] [--skin X] [--large] [--sizes N,N,...]\n");
        return 2;
    };
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has_value = i + 1 < argc;
        if (a == "--seeds" && has_value) {
            seeds = std::atoi(argv[++i]);
        } else if (a == "--dt" && has_value) {
            fp.dt = std::atof(argv[++i]);
        } else if (a == "--skin" && has_value) {
            g_skin = std::atof(argv[++i]);
        } else if (a == "--ftol" && has_value) {
            fp.ftol = std::atof(argv[++i]);
        } else if (a == "--style" && has_value) {
            const std::string v = argv[++i];
            if (v != "lammps" && v != "jamscope") return usage();
            fp.step = v == "lammps" ? FireStep::Lammps : FireStep::Jamscope;
        } else if (a == "--norm" && has_value) {
            const std::string v = argv[++i];
            if (v != "two" && v != "mean") return usage();
            fp.ftol_norm = v == "two" ? ForceNorm::Two : ForceNorm::Mean;
        } else if (a == "--bitzek") {
            fp.variant = FireVariant::Bitzek;
        } else if (a == "--large") {
            large = true;
        } else if (a == "--sizes" && has_value) {  // --large with these N instead of 1e4, 1e5
            large = true;
            large_sizes.clear();
            for (std::string v = argv[++i]; !v.empty();) {
                const size_t comma = v.find(',');
                large_sizes.push_back(std::atoi(v.substr(0, comma).c_str()));
                v = comma == std::string::npos ? "" : v.substr(comma + 1);
            }
        } else {
            return usage();
        }
    }
    std::printf("FIRE %s%s, dt = %g, dt_max = %g, ftol = %g (%s)\n",
                fp.variant == FireVariant::Fire2 ? "2.0" : "Bitzek",
                fp.step == FireStep::Lammps ? " (LAMMPS step)" : "", fp.dt,
                fp.dt * fp.dt_max_factor, fp.ftol,
                fp.ftol_norm == ForceNorm::Two ? "|F|_2" : "mean |f|");
    double us_n1156 = 0;
    for (double phi : {0.90, 0.85}) {
        std::vector<double> its, us;
        for (int s = 1; s <= seeds; ++s) {
            const Run r = run(1156, phi, s, fp);
            its.push_back(r.iterations);
            us.push_back(r.us_per_iter);
            std::printf(
                "  N=1156 phi=%.2f seed=%d: %ld iterations, %.2f us/iter, mean|f| = %.2e, U = "
                "%.15g, %s, %ld list builds\n",
                phi, s, r.iterations, r.us_per_iter, r.mean_force, r.energy, r.reason.c_str(),
                r.builds);
        }
        std::printf(
            "N=1156 phi=%.2f: median %.0f iterations, median %.2f us/iteration (CPU time)\n", phi,
            median(its), median(us));
        if (phi == 0.90) us_n1156 = median(us);
    }
    if (large) {
        // Per-particle cost of the same first 3000 iterations (the expensive early phase from a
        // random start included) at N = 1156, 1e4 and 1e5.
        FireParams capped = fp;
        capped.max_iterations = 3000;
        const Run small = run(1156, 0.90, 1, capped);
        us_n1156 = small.us_per_iter;
        std::printf("N=1156 phi=0.90, first 3000 iterations: %.2f us/iteration, %ld list builds\n",
                    us_n1156, small.builds);
        for (int n : large_sizes) {
            const Run r = run(n, 0.90, 1, capped);
            const double per = r.us_per_iter / n * 1156.0;
            std::printf(
                "N=%d phi=0.90: %ld iterations, %.1f us/iter, per-particle cost %.2fx of N=1156, "
                "%ld list builds, %s, U = %.15g\n",
                n, r.iterations, r.us_per_iter, per / us_n1156, r.builds, r.reason.c_str(),
                r.energy);
        }
    }
    return 0;
}
