// Reproduction driver for the paper's ensemble measurements (the console's `sweep` runs the same
// engine code). Writes CSV tables into OUTDIR: replicas.csv (one row per state point),
// aggregate.csv (means and standard errors per phi_MAX, dphi), training.csv (U(phi) curves),
// shear.csv (AQS records, with --shear), phij.csv (phi_J(gamma), with --phij).
//   repro_sweep OUTDIR [--n N] [--seeds K] [--first-seed S] [--phimax a,b,c] [--dphi a,b,c]
//                      [--threads T] [--shear GAMMA] [--phij g1,g2,...] [--no-hessian]
//                      [--skip CSV] [--states] [--resume]
// --states saves each replica's phi_J0 state to OUTDIR/states/phimax-X_seed-K.ckpt (the
// console's `load` restores phi_J0 from it, so `prepare` and `shear` can reuse the training).
// --skip CSV leaves out every (seed_index, phi_max) that already has a row in CSV (a replicas.csv
// or partial.csv of an earlier run), so a sweep cut short can be completed into a new directory.
// Every replica saves its progress after its training and after each stage (state point,
// constant-pressure run, phi_J(gamma) leg) in OUTDIR/progress/ (its phi_J0 state and its result
// so far). --resume continues a sweep cut short in the same OUTDIR from there: finished replicas
// are read back, unfinished ones continue after their last saved stage, with the same bits as an
// uninterrupted run. It refuses progress written with other sweep parameters.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/csv_rows.hpp"
#include "engine/protocols/ensemble.hpp"
#if JAM_BENCH_HAVE_IO
#include "engine/io/checkpoint.hpp"
#include "mpi/replica_codec.hpp"
#endif

using namespace jam;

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

#if JAM_BENCH_HAVE_IO
// What decides a replica's results beyond its seed and phi_MAX: a progress file records it, and
// --resume refuses a file written with another.
static std::string sweep_signature(const SweepParams& p) {
    std::ostringstream os;
    os.precision(17);
    os << "n=" << p.packing.n << " phi0=" << p.packing.phi << " dphi=";
    for (double d : p.dphis) os << d << ',';
    os << " hessian=" << p.linear_response << " shear=" << (p.do_shear ? p.shear.schedule.gamma_max : 0)
       << " phij=";
    for (double g : p.phij_gammas) os << g << ',';
    os << " np=" << p.np_pressure.value_or(0) << " minimizer=" << minimizer_name(p.newton);
    return os.str();
}

static std::string progress_stem(const std::filesystem::path& dir, const ReplicaSpec& r) {
    char name[96];
    std::snprintf(name, sizeof name, "phimax-%.6g_seed-%d", r.phi_max, r.seed_index);
    return (dir / name).string();
}

constexpr const char* kProgressMagic = "jamscope sweep progress 1";

// OUTDIR/progress/<stem>.ckpt (the phi_J0 state, written once) and <stem>.result (magic,
// signature, stage, the encoded result; replaced atomically after each stage).
static void save_progress(const std::filesystem::path& dir, const std::string& signature,
                          const ReplicaSpec& r, const ReplicaProgress& prog) {
    static std::mutex mu;  // HDF5 may be built without thread safety
    const std::string stem = progress_stem(dir, r);
    if (prog.stage == 0) {
        io::Checkpoint ck;
        ck.config = prog.at_phi_j0;
        ck.protocol = "sweep_progress";
        ck.numbers["phi_j0"] = prog.result.phi_j0;
        std::lock_guard lock(mu);
        io::write_checkpoint(stem + ".ckpt", ck);
    }
    const std::string tmp = stem + ".result.tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << kProgressMagic << '\n' << signature << '\n' << prog.stage << '\n'
          << par::encode(prog.result);
        if (!f.flush()) {
            std::fprintf(stderr, "repro_sweep: cannot write %s\n", tmp.c_str());
            std::exit(1);
        }
    }
    std::filesystem::rename(tmp, stem + ".result");
}

// With --resume, every replica's progress file is checked before anything is written: a file
// of another sweep ends the program while partial*.csv still hold the earlier run's rows.
static void check_progress(const std::filesystem::path& dir, const std::string& signature,
                           const ReplicaSpec& r) {
    const std::string path = progress_stem(dir, r) + ".result";
    std::ifstream f(path, std::ios::binary);
    if (!f) return;
    std::string magic, sig;
    std::getline(f, magic);
    std::getline(f, sig);
    if (magic != kProgressMagic) {
        std::fprintf(stderr, "repro_sweep --resume: %s: not a sweep progress file\n", path.c_str());
        std::exit(2);
    }
    if (sig != signature) {
        std::fprintf(stderr,
                     "repro_sweep --resume: %s: written by a sweep with other parameters (%s; "
                     "this one: %s): resume with those, or use another OUTDIR\n",
                     path.c_str(), sig.c_str(), signature.c_str());
        std::exit(2);
    }
}

static std::optional<ReplicaProgress> load_progress(const std::filesystem::path& dir,
                                                    const std::string& signature,
                                                    const ReplicaSpec& r) {
    static std::mutex mu;
    const std::string stem = progress_stem(dir, r);
    std::ifstream f(stem + ".result", std::ios::binary);
    if (!f || !std::filesystem::exists(stem + ".ckpt")) return std::nullopt;
    std::string magic, sig, stage;
    std::getline(f, magic);
    std::getline(f, sig);
    std::getline(f, stage);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    auto fail = [&](const std::string& why) {
        std::fprintf(stderr, "repro_sweep --resume: %s.result: %s\n", stem.c_str(), why.c_str());
        std::exit(2);
    };
    if (magic != kProgressMagic) fail("not a sweep progress file");
    if (sig != signature)
        fail("written by a sweep with other parameters (" + sig + "; this one: " + signature +
             "): resume with those, or use another OUTDIR");
    ReplicaProgress prog;
    try {
        prog.stage = std::stoi(stage);
        prog.result = par::decode(bytes);
        std::lock_guard lock(mu);
        prog.at_phi_j0 = io::read_checkpoint(stem + ".ckpt").config;
    } catch (const std::exception& e) {
        fail(e.what());
    }
    return prog;
}
#endif

static void usage(std::FILE* to) {
    std::fprintf(
        to,
        "usage: repro_sweep OUTDIR [--n N] [--seeds K] [--first-seed S] [--phimax list] "
        "[--dphi list] [--threads T] [--shear GAMMA] [--phij list] [--no-hessian] [--np P0] "
        "[--skip CSV] [--states] [--resume]\n");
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
    std::string skip_file;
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
#if JAM_BENCH_HAVE_IO
            const std::string dir = (out / "states").string();
            std::filesystem::create_directories(dir);
            p.on_trained = [dir](const ReplicaSpec& r, const Configuration& c, double phi_j0) {
                io::write_trained_state(dir, r.phi_max, r.seed_index, r.seed, c, phi_j0);
            };
#else
            std::fprintf(stderr, "--states needs the storage library (built without HDF5)\n");
            return 2;
#endif
        } else if (a == "--resume") {
#if JAM_BENCH_HAVE_IO
            resume = true;
#else
            std::fprintf(stderr, "--resume needs the storage library (built without HDF5)\n");
            return 2;
#endif
        } else if (a == "--np")
            p.np_pressure = std::atof(next());
        else {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        }
    }
    std::filesystem::create_directories(out);
#if JAM_BENCH_HAVE_IO
    {
        const std::filesystem::path dir = out / "progress";
        std::filesystem::create_directories(dir);
        const std::string sig = sweep_signature(p);
        p.save_progress = [dir, sig](const ReplicaSpec& r, const ReplicaProgress& prog) {
            save_progress(dir, sig, r, prog);
        };
        if (resume)
            p.load_progress = [dir, sig](const ReplicaSpec& r) { return load_progress(dir, sig, r); };
    }
#endif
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
#if JAM_BENCH_HAVE_IO
    if (resume)
        for (const ReplicaSpec& r : specs) check_progress(out / "progress", sweep_signature(p), r);
#endif
    std::printf("%zu replicas, N = %d, %d threads\n", specs.size(), p.packing.n, threads);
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
