// Threads inside one replica (EnergyModel::set_threads), side by side in one run: 1 and 2
// threads, and all cores when there are more, at each N, for
//  - FIRE iterations from a random start at phi = 0.90 (a fixed number of them: the early
//    iterations, where the list is rebuilt often), and
//  - AQS steps at phi = 0.90 (dgamma = 1e-4, FIRE then the Newton finish with a kept cache)
//    from a state relaxed once on all threads,
// with iterations, list builds and factorisations beside wall times (threads make a thread's
// CPU time the wrong clock; the process's CPU time, every thread's work and waiting, is printed
// beside it), and whether every thread count ended on the same bits as one thread.
//   bench_threads [--sizes N,N,...] [--fire-iterations K] [--aqs-steps S] [--aqs-max-n N]
// On a shared machine compare the ratios of one run; the absolute times move with the load.
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "engine/configuration.hpp"
#include "engine/energy_model.hpp"
#include "engine/newton.hpp"

using namespace jam;

namespace {

// CPU time of the whole process (every thread; a waiting thread's spinning included).
double cpu() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

struct Timed {
    double seconds = 0, cpu_seconds = 0;
    double build_seconds = 0;  // one neighbour-list build of the end state, on the same threads
    double sigma_xy = 0;       // AQS: the last step's shear stress
    long iterations = 0, builds = 0, factorizations = 0, solves = 0;
    Positions end;
};

// K FIRE iterations from the random start (max_iterations stops them).
Timed fire_from_random(const Configuration& start, int threads, long k) {
    Configuration c = start;
    EnergyModel m;
    m.set_threads(threads);
    FireParams fp;
    fp.max_iterations = k;
    const double t0 = now(), c0 = cpu();
    const MinimizeResult r = minimize_fire(c, m, {.fire = fp});
    Timed out;
    out.seconds = now() - t0;
    out.cpu_seconds = cpu() - c0;
    out.iterations = r.iterations;
    out.builds = r.list_builds;
    out.end = c.positions;
    // What one rebuild costs, so a reader can tell fewer builds from cheaper ones: the list
    // built afresh on the end state, the best of 20.
    out.build_seconds = 1e30;
    for (int rep = 0; rep < 20; ++rep) {
        const double b0 = now();
        m.neighbor_list().build(c);
        out.build_seconds = std::min(out.build_seconds, now() - b0);
    }
    return out;
}

// S AQS steps from the relaxed state (the list built on it first, as the protocol does).
Timed aqs_steps(const Configuration& relaxed, int threads, int steps, bool newton = true) {
    Configuration c = relaxed;
    EnergyModel m;
    m.set_threads(threads);
    NewtonCache cache;
    m.neighbor_list().build(c);
    Timed out;
    const double t0 = now(), c0 = cpu();
    for (int s = 0; s < steps; ++s) {
        c.box.shear_affine(c.positions, 1e-4);
        const MinimizeResult r =
            minimize(c, m,
                     {.newton = newton ? NewtonParams::on() : NewtonParams::off(), .box = {},
                      .cache = &cache});
        out.sigma_xy = r.stress(0, 1);
        out.iterations += r.iterations;
        out.builds += r.list_builds;
        out.factorizations += r.newton_stats.factorizations;
        out.solves += r.newton_stats.solves;
    }
    out.seconds = now() - t0;
    out.cpu_seconds = cpu() - c0;
    out.end = c.positions;
    return out;
}

std::vector<int> parse_list(const char* s) {
    std::vector<int> out;
    for (const char* p = s; *p;) {
        out.push_back(std::atoi(p));
        while (*p && *p != ',') ++p;
        if (*p == ',') ++p;
    }
    return out;
}

bool same(const Positions& a, const Positions& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes = {1156, 10000, 100000};
    std::vector<int> counts = {1, 2};
    {
        const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        if (all > 2) counts.push_back(all);
    }
    long fire_iterations = 2000;
    int aqs = 5;
    int aqs_max_n = 100000;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) {
            sizes = parse_list(argv[++i]);
        } else if (!std::strcmp(argv[i], "--fire-iterations") && i + 1 < argc) {
            fire_iterations = std::atol(argv[++i]);
        } else if (!std::strcmp(argv[i], "--aqs-steps") && i + 1 < argc) {
            aqs = std::atoi(argv[++i]);
        } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
            counts = parse_list(argv[++i]);  // instead of 1, 2 and all cores
        } else if (!std::strcmp(argv[i], "--aqs-max-n") && i + 1 < argc) {
            aqs_max_n = std::atoi(argv[++i]);
        } else {
            std::fprintf(stderr,
                         "usage: bench_threads [--sizes N,N,...] [--threads T,T,...] "
                         "[--fire-iterations K] [--aqs-steps S] [--aqs-max-n N]\n");
            return 2;
        }
    }
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::string compared;
    for (int t : counts) compared += (compared.empty() ? "" : ", ") + std::to_string(t);
    std::printf("threads compared: %s (hardware threads: %d; threaded from N = %d; the first "
                "count is the reference of the ratios)\n",
                compared.c_str(), cores, EnergyModel::kThreadMinParticles);
    for (int n : sizes) {
        const Configuration start = random_packing({.n = n, .phi = 0.90, .seed = 1});
        std::printf("\nN = %d\n", n);
        std::printf("  FIRE from random, %ld iterations:\n", fire_iterations);
        Timed base;
        for (int t : counts) {
            const Timed r = fire_from_random(start, t, fire_iterations);
            if (t == counts.front()) base = r;
            std::printf(
                "    %2d threads: %8.2f us/iteration  %5.2fx  (CPU %.2f us; %ld iterations, %ld "
                "builds: %.1f per 1000, %.1f us each = %.0f%% of the time)  %s\n",
                t, 1e6 * r.seconds / std::max(1L, r.iterations), base.seconds / r.seconds,
                1e6 * r.cpu_seconds / std::max(1L, r.iterations), r.iterations, r.builds,
                1000.0 * r.builds / std::max(1L, r.iterations), 1e6 * r.build_seconds,
                100.0 * r.builds * r.build_seconds / r.seconds,
                same(r.end, base.end) ? "same bits" : "BITS DIFFER");
        }
        if (n > aqs_max_n || aqs <= 0) continue;
        Configuration relaxed = start;
        {
            EnergyModel m;
            m.set_threads(counts.back());
            const double t0 = now();
            const MinimizeResult r = minimize(relaxed, m, {.newton = NewtonParams::on()});
            std::printf("  relaxed once on %d threads: %ld iterations, %.1f s, %s\n", counts.back(),
                        r.iterations, now() - t0, to_string(r.reason));
        }
        std::printf("  AQS steps at dgamma = 1e-4, FIRE + Newton, %d steps:\n", aqs);
        for (int t : counts) {
            const Timed r = aqs_steps(relaxed, t, aqs);
            if (t == counts.front()) base = r;
            std::printf(
                "    %2d threads: %8.2f ms/step  %5.2fx  (CPU %.2f ms; %.2f us per FIRE iteration "
                "of "
                "%ld, %ld builds, %ld factorisations, %ld solves)  %s\n",
                t, 1e3 * r.seconds / aqs, base.seconds / r.seconds, 1e3 * r.cpu_seconds / aqs,
                1e6 * r.seconds / std::max(1L, r.iterations), r.iterations, r.builds,
                r.factorizations, r.solves, same(r.end, base.end) ? "same bits" : "BITS DIFFER");
        }
        {  // The same steps with FIRE alone (no Newton finish), on the reference's threads.
            const Timed r = aqs_steps(relaxed, counts.front(), aqs, false);
            std::printf(
                "    FIRE alone, %d thread%s: %8.2f ms/step  %5.2fx of FIRE + Newton  (CPU %.2f ms, "
                "%.2fx; %ld FIRE iterations, %.2f us each; sigma_xy %.3e apart relative to FIRE "
                "+ Newton's)\n",
                counts.front(), counts.front() == 1 ? "" : "s", 1e3 * r.seconds / aqs,
                base.seconds / r.seconds, 1e3 * r.cpu_seconds / aqs,
                base.cpu_seconds / r.cpu_seconds, r.iterations,
                1e6 * r.seconds / std::max(1L, r.iterations),
                std::abs(r.sigma_xy - base.sigma_xy) / std::max(1e-300, std::abs(base.sigma_xy)));
        }
    }
    return 0;
}
