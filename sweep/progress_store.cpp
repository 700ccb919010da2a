#include "sweep/progress_store.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/errors.hpp"
#include "engine/newton.hpp"
#include "sweep/replica_codec.hpp"
#if JAM_SWEEP_HAVE_IO
#include "storage/checkpoint.hpp"
#endif

namespace jam::sweep {

namespace {

constexpr const char* kMagic = "jamscope sweep progress 1";

std::string g6(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string stem(const std::filesystem::path& dir, const ReplicaSpec& r) {
    char name[96];
    std::snprintf(name, sizeof name, "phimax-%.6g_seed-%d", r.phi_max, r.seed_index);
    return (dir / name).string();
}

// What differs between two signatures ("key=value key=value ..."): "minimizer (fire there,
// fire+newton here), ..."; empty when they do not split into the same keys.
std::string signature_differences(const std::string& there, const std::string& here) {
    auto fields = [](const std::string& sig) {
        std::vector<std::pair<std::string, std::string>> out;
        std::istringstream in(sig);
        for (std::string tok; in >> tok;) {
            const auto eq = tok.find('=');
            if (eq == std::string::npos) {
                if (out.empty()) return decltype(out){};
                out.back().second += " " + tok;  // a value with a space in it
            } else {
                out.emplace_back(tok.substr(0, eq), tok.substr(eq + 1));
            }
        }
        return out;
    };
    const auto a = fields(there), b = fields(here);
    if (a.empty() || a.size() != b.size()) return "";
    std::string out;
    for (size_t k = 0; k < a.size(); ++k) {
        if (a[k].first != b[k].first) return "";
        if (a[k].second == b[k].second) continue;
        if (!out.empty()) out += ", ";
        out += a[k].first + " (" + a[k].second + " there, " + b[k].second + " here)";
    }
    return out;
}

// The header of a progress file: magic, signature, stage; InputError naming the file if it is
// not a progress file of this signature (and what differs, when the two say).
int read_header(std::istream& f, const std::string& path, const std::string& signature) {
    std::string magic, sig, stage;
    std::getline(f, magic);
    std::getline(f, sig);
    std::getline(f, stage);
    if (magic != kMagic) throw InputError(path + ": not a sweep progress file");
    if (sig != signature) {
        const std::string diff = signature_differences(sig, signature);
        throw InputError(
            path + ": written by a sweep with other parameters (" +
            (diff.empty() ? sig + "; this one: " + signature : "they differ in " + diff) +
            "): resume with those, or use another output directory");
    }
    try {
        return std::stoi(stage);
    } catch (const std::exception&) {
        throw InputError(path + ": damaged progress file (stage '" + stage + "')");
    }
}

std::mutex& hdf5_mutex() {  // HDF5 may be built without thread safety
    static std::mutex mu;
    return mu;
}

}  // namespace

bool sweep_progress_available() {
#if JAM_SWEEP_HAVE_IO
    return true;
#else
    return false;
#endif
}

std::string sweep_signature(const SweepParams& p) {
    std::ostringstream os;
    os.precision(17);
    os << "n=" << p.packing.n << " phi0=" << p.packing.phi << " dphi=";
    for (double d : p.dphis) os << d << ',';
    os << " hessian=" << p.linear_response
       << " shear=" << (p.do_shear || p.np_pressure ? p.shear.schedule.gamma_max : 0);
    if (p.shear.schedule.fixed_dgamma) os << " dgamma=" << *p.shear.schedule.fixed_dgamma;
    os << " phij=";
    for (double g : p.phij_gammas) os << g << ',';
    os << " phij_phi=" << p.phij_phi << " np=" << p.np_pressure.value_or(0)
       << " minimizer=" << minimizer_name(p.newton);
    if (!p.trained_from.empty()) os << " trained=" << p.trained_from;
    return os.str();
}

void attach_sweep_progress(SweepParams& p, const std::filesystem::path& dir, bool resume,
                           const std::vector<ReplicaSpec>& replicas) {
#if JAM_SWEEP_HAVE_IO
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError("cannot create '" + dir.string() + "': " + ec.message());
    const std::string sig = sweep_signature(p);
    if (resume)
        for (const ReplicaSpec& r : replicas) {
            const std::string path = stem(dir, r) + ".result";
            std::ifstream f(path, std::ios::binary);
            if (f) read_header(f, path, sig);
        }
    p.save_progress = [dir, sig](const ReplicaSpec& r, const ReplicaProgress& prog) {
        const std::string s = stem(dir, r);
        if (prog.stage == 0) {
            io::Checkpoint ck;
            ck.config = prog.at_phi_j0;
            ck.protocol = "sweep_progress";
            ck.numbers["phi_j0"] = prog.result.phi_j0;
            ck.numbers["phi_max"] = r.phi_max;  // what attach_trained_states checks
            ck.integers["seed_index"] = r.seed_index;
            ck.integers["seed"] = static_cast<std::int64_t>(r.seed);
            std::lock_guard lock(hdf5_mutex());
            io::write_checkpoint(s + ".ckpt", ck);
        }
        const std::string tmp = s + ".result.tmp";
        {
            std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
            f << kMagic << '\n' << sig << '\n' << prog.stage << '\n' << encode(prog.result);
            if (!f.flush()) throw InputError("cannot write " + tmp);
        }
        std::filesystem::rename(tmp, s + ".result");
    };
    if (!resume) return;
    p.load_progress = [dir, sig](const ReplicaSpec& r) -> std::optional<ReplicaProgress> {
        const std::string s = stem(dir, r);
        std::ifstream f(s + ".result", std::ios::binary);
        if (!f || !std::filesystem::exists(s + ".ckpt")) return std::nullopt;
        ReplicaProgress prog;
        prog.stage = read_header(f, s + ".result", sig);
        const std::string bytes((std::istreambuf_iterator<char>(f)),
                                std::istreambuf_iterator<char>());
        try {
            prog.result = decode(bytes);
        } catch (const std::exception& e) {
            throw InputError(s + ".result: " + e.what());
        }
        std::lock_guard lock(hdf5_mutex());
        prog.at_phi_j0 = io::read_checkpoint(s + ".ckpt").config;
        return prog;
    };
#else
    (void)p, (void)dir, (void)resume, (void)replicas;
    throw InputError("saving a sweep's progress needs the storage library (built without HDF5)");
#endif
}

void attach_trained_states(SweepParams& p, const std::filesystem::path& dir,
                           const std::vector<ReplicaSpec>& replicas) {
#if JAM_SWEEP_HAVE_IO
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(dir, ec);
    if (ec || !std::filesystem::is_directory(abs))
        throw InputError("trained states: '" + dir.string() + "' is not a directory");
    const int n = p.packing.n;
    // Reads and checks one replica's state; InputError naming the file.
    auto read = [abs, n](const ReplicaSpec& r) {
        const std::string path = stem(abs, r) + ".ckpt";
        if (!std::filesystem::exists(path))
            throw InputError("trained states: no " + path + " (phi_MAX " + g6(r.phi_max) +
                             ", seed index " + std::to_string(r.seed_index) + ")");
        io::Checkpoint ck;
        {
            std::lock_guard lock(hdf5_mutex());
            ck = io::read_checkpoint(path);
        }
        auto fail = [&](const std::string& why) { throw InputError(path + ": " + why); };
        if (ck.protocol != "phi_j0_state" && ck.protocol != "sweep_progress")
            fail("holds a '" + ck.protocol + "' checkpoint, not a trained phi_J0 state");
        const auto pj = ck.numbers.find("phi_j0");
        if (pj == ck.numbers.end() || !std::isfinite(pj->second))
            fail("has no phi_J0 (its training found none)");
        if (ck.config.size() != n)
            fail("has " + std::to_string(ck.config.size()) + " particles, the sweep " +
                 std::to_string(n));
        const auto pm = ck.numbers.find("phi_max");
        if (pm != ck.numbers.end() && std::abs(pm->second - r.phi_max) > 1e-12)
            fail("was trained to phi_MAX " + g6(pm->second) + ", not " + g6(r.phi_max));
        const auto si = ck.integers.find("seed_index"), sd = ck.integers.find("seed");
        if (si != ck.integers.end() && si->second != r.seed_index)
            fail("is seed index " + std::to_string(si->second) + ", not " +
                 std::to_string(r.seed_index));
        if (sd != ck.integers.end() && static_cast<std::uint64_t>(sd->second) != r.seed)
            fail("has seed " + std::to_string(static_cast<std::uint64_t>(sd->second)) +
                 ", not this sweep's " + std::to_string(r.seed) + " (another base seed)");
        return SweepParams::TrainedState{std::move(ck.config), pj->second};
    };
    for (const ReplicaSpec& r : replicas) read(r);
    p.trained_from = abs.string();
    p.load_trained = [read](const ReplicaSpec& r) -> std::optional<SweepParams::TrainedState> {
        return read(r);
    };
#else
    (void)p, (void)dir, (void)replicas;
    throw InputError("trained states need the storage library (built without HDF5)");
#endif
}

}  // namespace jam::sweep
