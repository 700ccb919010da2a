// Reproduction driver for the paper's ensemble measurements (the console's `sweep` runs the same
// engine code). Writes CSV tables into OUTDIR: replicas.csv (one row per state point),
// aggregate.csv (means and standard errors per phi_MAX, dphi), training.csv (U(phi) curves),
// shear.csv (AQS records, with --shear), phij.csv (phi_J(gamma), with --phij).
//   repro_sweep OUTDIR [--n N] [--seeds K] [--first-seed S] [--phimax a,b,c] [--dphi a,b,c]
//                      [--threads T] [--shear GAMMA] [--phij g1,g2,...] [--no-hessian]
//                      [--skip CSV] [--states] [--resume] [--trained DIR]
// --states saves each replica's phi_J0 state to OUTDIR/states/phimax-X_seed-K.ckpt (the
// console's `load` restores phi_J0 from it, so `prepare` and `shear` can reuse the training).
// --skip CSV leaves out every (seed_index, phi_max) that already has a row in CSV (a replicas.csv
// or partial.csv of an earlier run), so a sweep cut short can be completed into a new directory.
// Every replica saves its progress after its training and after each stage (state point,
// constant-pressure run, phi_J(gamma) leg) in OUTDIR/progress/ (its phi_J0 state and its result
// so far). --resume continues a sweep cut short in the same OUTDIR from there: finished replicas
// are read back, unfinished ones continue after their last saved stage, with the same bits as an
// uninterrupted run. It refuses progress written with other sweep parameters.
// --trained DIR starts every replica from the phi_J0 state of the same seed and phi_MAX in DIR
// (another sweep's OUTDIR/states or OUTDIR/progress) instead of training it again, so several
// figures' sweeps share one set of trained packings; every file is checked before anything runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/csv_rows.hpp"
#include "sweep/records.hpp"
#include "sweep/progress_store.hpp"
#include "storage/checkpoint.hpp"

using namespace jam;
using namespace jam::sweep;

static std::vector<double> parse_list(const char* s) {
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
    return v;
}

// (seed_index, phi_max) pairs with a row in a replica CSV; exits with a message if unreadable.
static std::set<std::pair<int, double>> done_replicas(const std::string& path) {
    std::set<std::pair<int, double>> done;
    int line = 1;
    for (const bench::CsvRow& r : bench::read_csv(path)) {
        ++line;
        const double si = bench::num(r, "seed_index"), pm = bench::num(r, "phi_max");
        if (std::isnan(si) || std::isnan(pm)) {
            std::fprintf(stderr, "--skip: %s line %d has no seed_index or phi_max\n", path.c_str(),
                         line);
            std::exit(2);
        }
        done.insert({static_cast<int>(si), pm});
    }
    return done;
}

static void usage(std::FILE* to) {
    std::fprintf(
        to,
        "usage: repro_sweep OUTDIR [--n N] [--seeds K] [--first-seed S] [--phimax list] "
        "[--dphi list] [--threads T] [--shear GAMMA] [--phij list] [--no-hessian] [--np P0] "
        "[--skip CSV] [--states] [--resume] [--trained DIR] [--minimizer fire+newton|fire]\n");
}

int main(int argc, char** argv) {
    if (argc >= 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
        usage(stdout);
        return 0;
    }
    if (argc < 2 || argv[1][0] == '-') {
        if (argc >= 2) std::fprintf(stderr, "repro_sweep: the first argument is OUTDIR, not %s\n", argv[1]);
        usage(stderr);
        return 2;
    }
    const std::filesystem::path out = argv[1];
    SweepParams p;
    p.packing.n = 1156;
    int threads = 2;
    std::string skip_file, trained_dir;
    bool resume = false;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--n")
            p.packing.n = std::atoi(next());
        else if (a == "--seeds")
            p.seeds = std::atoi(next());
        else if (a == "--first-seed")
            p.first_seed = std::atoi(next());
        else if (a == "--phimax")
            p.phi_maxes = parse_list(next());
        else if (a == "--dphi")
            p.dphis = parse_list(next());
        else if (a == "--threads")
            threads = std::atoi(next());
        else if (a == "--shear") {
            p.do_shear = true;
            p.shear.schedule.gamma_max = std::atof(next());
        } else if (a == "--phij")
            p.phij_gammas = parse_list(next());
        else if (a == "--no-hessian")
            p.linear_response = false;
        else if (a == "--skip")
            skip_file = next();
        else if (a == "--states") {
            const std::string dir = (out / "states").string();
            p.on_trained = [dir](const ReplicaSpec& r, const Configuration& c, double phi_j0) {
                std::filesystem::create_directories(dir);  // once the sweep is under way
                io::write_trained_state(dir, r.phi_max, r.seed_index, r.seed, c, phi_j0);
            };
        } else if (a == "--resume") {
            if (!sweep::sweep_progress_available()) {
                std::fprintf(stderr, "--resume needs the storage library (built without HDF5)\n");
                return 2;
            }
            resume = true;
        } else if (a == "--trained")
            trained_dir = next();
        else if (a == "--np")
            p.np_pressure = std::atof(next());
        else if (a == "--minimizer") {
            // Every relaxation's minimiser (default fire+newton). A sweep resumes only with the
            // minimiser its progress was written with (the signature says which).
            const std::string m = next();
            if (m != "fire+newton" && m != "fire") {
                std::fprintf(stderr, "--minimizer is fire+newton or fire, not %s\n", m.c_str());
                return 2;
            }
            p.newton.enabled = m == "fire+newton";
        } else {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        }
    }
    // As the console's sweep np=: the constant-pressure run replaces the constant-volume shear
    // of each state (--shear gives its strain).
    if (p.np_pressure) {
        if (!p.do_shear) {
            std::fprintf(stderr, "--np shears at constant pressure: give --shear GAMMA too\n");
            return 2;
        }
        p.do_shear = false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    // Seed-major order, so a sweep cut short still covers every phi_MAX; each finished replica
    // is appended to partial.csv at once.
    auto specs = sweep_replicas(p);
    std::stable_sort(specs.begin(), specs.end(), [](const ReplicaSpec& a, const ReplicaSpec& b) {
        return a.seed_index < b.seed_index;
    });
    if (!skip_file.empty()) {
        const auto done = done_replicas(skip_file);
        std::erase_if(specs, [&](const ReplicaSpec& s) {
            for (const auto& [si, pm] : done)
                if (si == s.seed_index && std::abs(pm - s.phi_max) < 1e-12) return true;
            return false;
        });
        if (specs.empty()) {
            std::printf("every replica is already in %s\n", skip_file.c_str());
            return 0;
        }
    }
    if (sweep::sweep_progress_available()) {
        try {
            // Before the progress: the trained states' source is part of the signature.
            if (!trained_dir.empty()) sweep::attach_trained_states(p, trained_dir, specs);
            sweep::attach_sweep_progress(p, out / "progress", resume, specs);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "repro_sweep: %s\n", e.what());
            return 2;
        }
    }
    // A line per finished stage, so a replica of an hour shows that it moves.
    p.save_progress = [save = p.save_progress, stages = ReplicaProgress::last_stage(p) + 1](
                          const ReplicaSpec& r, const ReplicaProgress& g) {
        if (save) save(r, g);
        std::printf("replica %d (phi_MAX %.4f, seed %d): stage %d of %d done, %.0f s\n", r.replica,
                    r.phi_max, r.seed_index, g.stage + 1, stages, g.result.seconds);
        std::fflush(stdout);
    };
    if (!trained_dir.empty() && !sweep::sweep_progress_available()) {
        std::fprintf(stderr, "--trained needs the storage library (built without HDF5)\n");
        return 2;
    }
    std::filesystem::create_directories(out);  // after every check: a refused sweep writes nothing
    std::printf("%zu replicas, N = %d, %d threads%s%s\n", specs.size(), p.packing.n, threads,
                p.trained_from.empty() ? "" : ", trained states from ", p.trained_from.c_str());
    std::fflush(stdout);
    // Every finished replica is appended at once to partial*.csv (same columns as the final
    // tables), so a sweep cut short keeps all it computed.
    struct Partial {
        std::ofstream file;
        bool header = true;
        void add(const std::string& text) {
            if (text.empty()) return;
            file << (header ? text : text.substr(text.find('\n') + 1)) << std::flush;
            header = false;
        }
    };
    Partial partial{std::ofstream(out / "partial.csv")};
    Partial partial_shear, partial_phij, partial_np;
    if (p.do_shear) partial_shear.file.open(out / "partial_shear.csv");
    if (!p.phij_gammas.empty()) partial_phij.file.open(out / "partial_phij.csv");
    if (p.np_pressure) partial_np.file.open(out / "partial_np_shear.csv");
    const auto text_of = [](auto writer, const ReplicaResult& r) {
        std::ostringstream os;
        writer(os, std::vector<ReplicaResult>{r});
        return os.str();
    };
    const auto results = run_sweep(
        p, threads, nullptr,
        [&](const ReplicaResult& r) {
            std::printf("replica %d (phi_MAX %.4f, seed %d): phi_J0 = %.6f, %.1f s%s%s\n",
                        r.replica, r.phi_max, r.seed_index, r.phi_j0, r.seconds,
                        r.failure.empty() ? "" : "  ", r.failure.c_str());
            std::fflush(stdout);
            partial.add(text_of(write_replica_csv, r));
            if (p.do_shear) partial_shear.add(text_of(write_shear_csv, r));
            if (!p.phij_gammas.empty()) partial_phij.add(text_of(write_phij_csv, r));
            if (p.np_pressure) partial_np.add(text_of(write_np_shear_csv, r));
        },
        specs);
    auto write = [&](const char* name, auto fn) {
        std::ofstream f(out / name);
        fn(f);
    };
    write("replicas.csv", [&](std::ostream& f) { write_replica_csv(f, results); });
    write("aggregate.csv", [&](std::ostream& f) { write_aggregate_csv(f, aggregate(results)); });
    write("training.csv", [&](std::ostream& f) { write_training_csv(f, results); });
    if (p.do_shear) write("shear.csv", [&](std::ostream& f) { write_shear_csv(f, results); });
    if (!p.phij_gammas.empty())
        write("phij.csv", [&](std::ostream& f) { write_phij_csv(f, results); });
    if (p.np_pressure)
        write("np_shear.csv", [&](std::ostream& f) { write_np_shear_csv(f, results); });
    std::printf("wall time %.1f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
}
