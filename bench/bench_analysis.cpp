// Benchmark of the contact-network analyses (engine/analysis/) beside one AQS step, one core:
//   - a packing of N disks (default 1156) at phi (default 0.845, near jamming, where the
//     rigid cluster is largest and the pebble game slowest; 0.90 is also reported) relaxed
//     by FIRE to mean |f| < 1e-14;
//   - one AQS step of dgamma = 1e-4 and one of 1e-3 (the paper's step past gamma = 1e-3):
//     affine step + FIRE to 1e-14, median of 11 each, from the same start;
//   - rigid_clusters (pebble game + cluster decomposition), d2min (radius 2.5) between the
//     frames before and after the step, force_stats: median of 21 each.
// CPU time per thread (the machine is shared), wall time beside it.
//   bench_analysis [--n N] [--seed S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "bench/bench_clock.hpp"
#include "engine/analysis/d2min.hpp"
#include "engine/analysis/force_stats.hpp"
#include "engine/analysis/rigidity.hpp"
#include "engine/fire.hpp"
#include "engine/measure.hpp"

using namespace jam;
using Clock = std::chrono::steady_clock;

namespace {

struct Timing {
    double cpu_ms, wall_ms;
};

Timing median_of(int reps, const std::function<void()>& f) {
    std::vector<double> cpu, wall;
    for (int k = 0; k < reps; ++k) {
        const auto t0 = Clock::now();
        const double c0 = bench::thread_cpu_seconds();
        f();
        cpu.push_back(1e3 * (bench::thread_cpu_seconds() - c0));
        wall.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(cpu.begin(), cpu.end());
    std::sort(wall.begin(), wall.end());
    return {cpu[cpu.size() / 2], wall[wall.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
    int n = 1156;
    std::uint64_t seed = 1;
    if (!bench::parse_n_seed(argc, argv, "bench_analysis [--n N] [--seed S]", n, seed)) return 2;
    for (double phi : {0.845, 0.90}) {
        Timing aqs{};
        Configuration c = random_packing({.n = n, .phi = phi, .seed = seed});
        EnergyModel model;
        FireParams fp;
        minimize_fire(c, model, {.fire = fp});
        const FramePtr before = make_frame(c, model, "bench", 0, 0);
        // One AQS step, repeated from the same start so every repetition does the same work.
        FramePtr after;
        long its = 0;
        Timing aqs3{};
        for (double dg : {1e-3, 1e-4}) {
            const Timing t = median_of(11, [&] {
                Configuration s = c;
                s.box.shear_affine(s.positions, dg);
                its = minimize_fire(s, model, {.fire = fp}).iterations;
                after = make_frame(s, model, "bench", 1, 1);
            });
            if (dg == 1e-3)
                aqs3 = t;
            else
                aqs = t;
        }
        RigidityResult rr;
        const Timing rig = median_of(21, [&] { rr = rigid_clusters(*after); });
        D2minResult dr;
        const Timing d2 = median_of(21, [&] { dr = d2min(*before, *after); });
        ForceStats fs;
        const Timing fo = median_of(21, [&] { fs = force_stats(*after); });
        std::printf(
            "N = %d, phi = %.3f: P = %.3g, Z = %.3f, %d rattlers; %ld FIRE iterations (1e-4 "
            "step)\n",
            n, phi, after->obs.pressure, after->obs.z, after->obs.n_rattlers, its);
        std::printf("  AQS step dgamma=1e-3   %8.3f ms CPU (%8.3f ms wall)\n", aqs3.cpu_ms,
                    aqs3.wall_ms);
        std::printf("  AQS step dgamma=1e-4   %8.3f ms CPU (%8.3f ms wall)  (the frame analysed)\n",
                    aqs.cpu_ms, aqs.wall_ms);
        std::printf(
            "  rigid_clusters         %8.3f ms CPU (%8.3f ms wall): %d clusters, largest "
            "%d, percolates %s, floppy %d, redundant %d\n",
            rig.cpu_ms, rig.wall_ms, rr.n_clusters, rr.largest_cluster,
            rr.percolates ? "yes" : "no", rr.floppy_modes, rr.redundant_bonds);
        std::printf("  d2min (radius 2.5)     %8.3f ms CPU (%8.3f ms wall): max %.3g\n", d2.cpu_ms,
                    d2.wall_ms, dr.max);
        std::printf("  force_stats            %8.3f ms CPU (%8.3f ms wall): %d contacts\n",
                    fo.cpu_ms, fo.wall_ms, fs.n_contacts);
        std::fflush(stdout);
    }
    return 0;
}
