// Benchmark of the paper's protocols, one core, N = 1156 unless --n is given:
//   - the full training to phi_MAX (default 1.2) with phi_J0 detection, one seed (target < 60 s);
//   - one AQS step of dgamma = 1e-3 at phi = 0.90 (FIRE to mean |f| < 1e-14), median of 20
//     (target <= 25 ms);
//   - an AQS run to gamma = 1 with the paper's schedule at phi_J0 + 1e-3 (wall time reported).
//   - with --ensemble R: R replicas of the sweep pipeline (training to --ensemble-phimax, default
//     0.8415, then the state at phi_J0 + 1e-3 with its Hessian G) on one thread and on two,
//     and the throughput ratio (target >= 1.9 on the 2 cores). Run it on an idle machine.
//   Each measure runs with FIRE alone and with FIRE then Newton (newton.hpp) side by side, with
//   FIRE iterations, Newton solves and factorisation times beside the times (--minimizer picks
//   one; --switch sets the hand-over tolerance; --gamma the shear run's end).
//   bench_protocols [--n N] [--phimax X] [--seed S] [--skip-train] [--skip-run]
//                   [--minimizer both|fire|newton] [--switch X] [--gamma G]
//                   [--ensemble R] [--ensemble-n N] [--ensemble-phimax X]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_clock.hpp"
#include "engine/newton.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "sweep/records.hpp"
#include "engine/protocols/linear_response.hpp"
#include "engine/protocols/training.hpp"

using namespace jam;
using namespace jam::sweep;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
    int n = 1156;
    double phimax = 1.2;
    std::uint64_t seed = 1;
    bool skip_train = false, skip_run = false;
    int ensemble = 0, ensemble_n = 1156;
    double ensemble_phimax = 0.8415;
    FireParams fire;
    std::string minimizer = "both";
    double switch_tol = 0, gamma_max = 1.0;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--n") && i + 1 < argc)
            n = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--phimax") && i + 1 < argc)
            phimax = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = std::strtoull(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--skip-train"))
            skip_train = true;
        else if (!std::strcmp(argv[i], "--dt") && i + 1 < argc)
            fire.dt = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--dtmax") && i + 1 < argc)
            fire.dt_max_factor = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--minimizer") && i + 1 < argc)
            minimizer = argv[++i];
        else if (!std::strcmp(argv[i], "--switch") && i + 1 < argc)
            switch_tol = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--gamma") && i + 1 < argc)
            gamma_max = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--skip-run"))
            skip_run = true;
        else if (!std::strcmp(argv[i], "--ensemble") && i + 1 < argc)
            ensemble = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--ensemble-n") && i + 1 < argc)
            ensemble_n = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--ensemble-phimax") && i + 1 < argc)
            ensemble_phimax = std::atof(argv[++i]);
        else {
            std::fprintf(stderr,
                         "usage: bench_protocols [--n N] [--phimax X] [--seed S] [--skip-train] "
                         "[--skip-run] [--minimizer both|fire|newton] [--switch X] [--gamma G] "
                         "[--ensemble R] [--ensemble-n N] [--ensemble-phimax X]\n");
            return 2;
        }
    }
    if (ensemble > 0) {
        SweepParams sp;
        sp.packing.n = ensemble_n;
        sp.packing.seed = seed;
        sp.phi_maxes = {ensemble_phimax};
        sp.dphis = {1e-3};
        sp.seeds = ensemble;
        double wall[2] = {0, 0};
        std::vector<ReplicaResult> res[2];
        for (int t = 1; t <= 2; ++t) {
            const auto t0 = Clock::now();
            res[t - 1] = run_sweep(sp, t, nullptr, {});
            wall[t - 1] = seconds_since(t0);
            std::printf("ensemble of %d replicas (N = %d, phi_MAX = %.4f) on %d thread%s: %.1f s\n",
                        ensemble, ensemble_n, ensemble_phimax, t, t > 1 ? "s" : "", wall[t - 1]);
            std::fflush(stdout);
        }
        // Every replica's table rows (phi_J0 and each state point, 17 digits) must agree.
        std::ostringstream one, two;
        write_replica_csv(one, res[0]);
        write_replica_csv(two, res[1]);
        const bool same = one.str() == two.str();
        std::printf("throughput, 2 threads over 1: %.2fx (target >= 1.9); replicas %s\n",
                    wall[0] / wall[1], same ? "bit-identical" : "DIFFER");
        return same ? 0 : 1;
    }
    RandomPackingParams rp;
    rp.n = n;
    rp.seed = seed;
    // The minimisers side by side: FIRE alone and FIRE then Newton.
    std::vector<NewtonParams> ways;
    if (minimizer != "newton") {
        NewtonParams off;
        off.enabled = false;
        ways.push_back(off);
    }
    if (minimizer != "fire") {
        NewtonParams on = NewtonParams::on();
        if (switch_tol > 0) on.switch_tol = switch_tol;
        ways.push_back(on);
    }
    auto label = [](const NewtonParams& np) { return np.enabled ? "fire+newton" : "fire       "; };

    // One AQS step at phi = 0.90: the same relaxed start for both, 21 steps, medians.
    {
        rp.phi = 0.90;
        Configuration start = random_packing(rp);
        {
            EnergyModel m;
            minimize_fire(start, m, {.fire = fire});
        }
        for (const NewtonParams& np : ways) {
            Configuration c = start;
            ProtocolContext ctx;
            ctx.fire = fire;
            ctx.newton = np;
            std::vector<double> ms, cpu_ms;
            long its = 0;
            NewtonStats st;
            for (int k = 0; k < 21; ++k) {
                ctx.model.neighbor_list().build(c);  // as the shear protocol does
                const auto t0 = Clock::now();
                const double c0 = bench::thread_cpu_seconds();
                c.box.shear_affine(c.positions, 1e-3);
                const MinimizeResult r = minimize(c, ctx.model, ctx.minimizer());
                cpu_ms.push_back(1e3 * (bench::thread_cpu_seconds() - c0));
                ms.push_back(1e3 * seconds_since(t0));
                its += r.iterations;
                st.solves += r.newton_stats.solves;
                st.factorizations += r.newton_stats.factorizations;
                st.analyses += r.newton_stats.analyses;
                st.fallbacks += r.newton_stats.fallbacks;
                st.seconds += r.newton_stats.seconds;
                st.factor_seconds += r.newton_stats.factor_seconds;
            }
            double cpu_total = 0;
            for (double v : cpu_ms) cpu_total += v;
            std::sort(ms.begin(), ms.end());
            std::sort(cpu_ms.begin(), cpu_ms.end());
            // The mean is the cost of a run (plastic steps take several times the iterations of
            // an elastic one); the median is a typical elastic step. Cost per iteration: total
            // CPU over total iterations (Newton's time included when it runs).
            std::printf(
                "AQS step dgamma=1e-3 at phi=0.90, N=%d, %s: mean %.2f ms CPU, median %.2f ms CPU "
                "(%.2f ms wall), %.2f us CPU per FIRE iteration; "
                "per step %.0f FIRE iterations, %.2f Newton solves, %.2f factorisations "
                "(%.2f ms), %.2f analyses, Newton %.2f ms, %d fallbacks in 21\n",
                n, label(np), cpu_total / 21, cpu_ms[cpu_ms.size() / 2], ms[ms.size() / 2],
                1e3 * cpu_total / std::max(1L, its), its / 21.0, st.solves / 21.0,
                st.factorizations / 21.0, 1e3 * st.factor_seconds / 21, st.analyses / 21.0,
                1e3 * st.seconds / 21, st.fallbacks);
            std::fflush(stdout);
        }
    }
    if (skip_train) return 0;
    // The sheared replica starts for every way from the state the first way's training gives
    // (a training path can branch between the minimisers, and states near jamming differ
    // much in cost), so the shear runs compare one start.
    std::optional<Configuration> shared_start;
    for (const NewtonParams& np : ways) {
        rp.phi = 0.8395;
        Configuration c = random_packing(rp);
        ProtocolContext ctx;
        ctx.fire = fire;
        ctx.newton = np;
        TrainingParams tp;
        tp.phi_max = phimax;
        const auto t0 = Clock::now();
        const double c0 = bench::thread_cpu_seconds();
        const TrainingResult tr = train(c, tp, ctx);
        const double train_cpu = bench::thread_cpu_seconds() - c0;
        std::printf(
            "training to phi_MAX=%.4f, N=%d, seed %llu, %s: phi_J0 = %.7f, %ld steps, %ld FIRE "
            "iterations, %ld Newton solves, %.1f s CPU time (%.1f s wall)%s%s\n",
            phimax, n, (unsigned long long)seed, label(np), tr.phi_j0, tr.steps, tr.iterations,
            tr.newton_solves, train_cpu, seconds_since(t0),
            tr.failure.empty() ? "" : ", first failure: ", tr.failure.c_str());
        std::fflush(stdout);
        if (skip_run || !std::isfinite(tr.phi_j0)) continue;
        if (!shared_start) {
            shared_start = tr.at_phi_j0;
            prepare_at_phi(*shared_start, tr.phi_j0 + 1e-3, true, ctx);
        }
        Configuration s = *shared_start;
        ctx.model.neighbor_list().invalidate();
        Configuration h = s;
        const LinearResponse lr = linear_response(h, ctx.model);
        ShearParams sp;
        sp.schedule.gamma_max = gamma_max;
        sp.frame_every = 0;
        const auto t1 = Clock::now();
        const double c1 = bench::thread_cpu_seconds();
        const ShearResult sr = shear(s, sp, ctx);
        const double shear_cpu = bench::thread_cpu_seconds() - c1;
        long its = 0, solves = 0;
        int plastic = 0;
        for (const auto& r : sr.records) its += r.iterations, solves += r.newton_solves;
        for (const auto& r : sr.records) plastic += r.plastic;
        std::printf(
            "AQS to gamma=%g at phi_J0+1e-3 of the first training (paper schedule, %zu steps), "
            "%s: %.1f s CPU time "
            "(%.1f s wall), %ld FIRE iterations, %ld Newton solves, %d plastic events, "
            "G(slope at gamma = 1e-7) = %.5f, G(Hessian) = %.5f, sigma_Y = %.3e%s%s\n",
            gamma_max, sr.records.size() - 1, label(np), shear_cpu, seconds_since(t1), its, solves,
            plastic, sr.g_slope(), lr.g, sr.yield_stress(),
            sr.failure.empty() ? "" : ", first failure: ", sr.failure.c_str());
        std::fflush(stdout);
    }
    return 0;
}
