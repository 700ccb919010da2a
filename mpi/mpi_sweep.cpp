#include "mpi/mpi_sweep.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/errors.hpp"
#include "sweep/records.hpp"
#include "sweep/replica_codec.hpp"

#ifdef JAM_HAVE_MPI
#include <mpi.h>
#endif

namespace jam::par {

using namespace jam::sweep;

bool launched_by_mpirun() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") ||
           std::getenv("PMI_SIZE");
}

bool MpiSession::compiled_with_mpi() {
#ifdef JAM_HAVE_MPI
    return true;
#else
    return false;
#endif
}

MpiSession::MpiSession(int* argc, char*** argv) {
#ifdef JAM_HAVE_MPI
    if (!launched_by_mpirun()) return;
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    active_ = true;
#else
    (void)argc;
    (void)argv;
#endif
}

MpiSession::~MpiSession() {
#ifdef JAM_HAVE_MPI
    if (active_) MPI_Finalize();
#endif
}

namespace {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) throw InputError("cannot write " + tmp.string());
        f << text;
        f.flush();
        if (!f) throw InputError("write failed (disk full?): " + tmp.string());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
        throw InputError("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                         ec.message());
}

template <class Fn>
std::string table(Fn fn) {
    std::ostringstream os;
    fn(os);
    return os.str();
}

}  // namespace

void write_sweep_tables(const std::filesystem::path& outdir, const SweepParams& p,
                        const std::vector<ReplicaResult>& results) {
    std::filesystem::create_directories(outdir);
    write_atomically(outdir / "replicas.csv",
                     table([&](std::ostream& o) { write_replica_csv(o, results); }));
    write_atomically(outdir / "aggregate.csv",
                     table([&](std::ostream& o) { write_aggregate_csv(o, aggregate(results)); }));
    write_atomically(outdir / "training.csv",
                     table([&](std::ostream& o) { write_training_csv(o, results); }));
    write_atomically(outdir / "timing.csv",
                     table([&](std::ostream& o) { write_timing_csv(o, results); }));
    if (p.do_shear)
        write_atomically(outdir / "shear.csv",
                         table([&](std::ostream& o) { write_shear_csv(o, results); }));
    if (!p.phij_gammas.empty())
        write_atomically(outdir / "phij.csv",
                         table([&](std::ostream& o) { write_phij_csv(o, results); }));
    if (p.np_pressure)
        write_atomically(outdir / "np_shear.csv",
                         table([&](std::ostream& o) { write_np_shear_csv(o, results); }));
}

SweepOutput run_sweep_distributed(const SweepParams& p, int threads, const RunControl* control,
                                  const std::filesystem::path& outdir,
                                  const std::function<void(const ReplicaResult&)>& on_done) {
    throw_if_problems(p.problems(), "sweep");
    SweepOutput out;
#ifdef JAM_HAVE_MPI
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) {
        MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
        MPI_Comm_size(MPI_COMM_WORLD, &out.ranks);
    }
#endif
    const std::vector<ReplicaSpec> all = sweep_replicas(p);
    std::vector<ReplicaSpec> mine;
    for (size_t k = 0; k < all.size(); ++k)
        if (static_cast<int>(k % out.ranks) == out.rank) mine.push_back(all[k]);
    std::vector<ReplicaResult> own = run_sweep(p, threads, control, on_done, mine);
    const bool files = !outdir.empty();
    if (files) std::filesystem::create_directories(outdir);
    if (files && out.ranks > 1)
        write_atomically(outdir / ("rank-" + std::to_string(out.rank) + ".csv"),
                         table([&](std::ostream& o) { write_replica_csv(o, own); }));
#ifdef JAM_HAVE_MPI
    if (out.ranks > 1) {
        // Gather: every rank sends its encoded replicas to rank 0.
        if (out.rank != 0) {
            std::string blob;
            for (const ReplicaResult& r : own) {
                const std::string e = encode(r);
                const std::uint64_t n = e.size();
                blob.append(reinterpret_cast<const char*>(&n), sizeof n);
                blob += e;
            }
            const std::uint64_t size = blob.size();
            MPI_Send(&size, 1, MPI_UINT64_T, 0, 1, MPI_COMM_WORLD);
            MPI_Send(blob.data(), static_cast<int>(blob.size()), MPI_CHAR, 0, 2, MPI_COMM_WORLD);
            out.results = std::move(own);
            return out;
        }
        std::vector<ReplicaResult> merged = std::move(own);
        for (int src = 1; src < out.ranks; ++src) {
            std::uint64_t size = 0;
            MPI_Recv(&size, 1, MPI_UINT64_T, src, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            std::string blob(size, '\0');
            MPI_Recv(blob.data(), static_cast<int>(size), MPI_CHAR, src, 2, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            size_t pos = 0;
            while (pos < blob.size()) {
                std::uint64_t n = 0;
                std::memcpy(&n, blob.data() + pos, sizeof n);
                pos += sizeof n;
                merged.push_back(decode(blob.substr(pos, n)));
                pos += n;
            }
        }
        std::sort(merged.begin(), merged.end(), [](const ReplicaResult& a, const ReplicaResult& b) {
            return a.replica < b.replica;
        });
        out.results = std::move(merged);
        if (files) write_sweep_tables(outdir, p, out.results);
        return out;
    }
#endif
    out.results = std::move(own);
    if (files) write_sweep_tables(outdir, p, out.results);
    return out;
}

}  // namespace jam::par
