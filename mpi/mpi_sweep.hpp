// Ensembles past one machine. The same sweep runs on a thread pool (plain process) or spread over
// MPI ranks (`mpirun -np K jamscope ...`): replicas are dealt round robin to ranks, each rank
// writes its own replica file (OUTDIR/rank-K.csv), and rank 0 gathers every result and writes the
// merged tables. Seeds derive from (base seed, seed index), so the merged tables equal the serial
// ones byte for byte.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "sweep/ensemble.hpp"

namespace jam::par {

// True when this process was started by mpirun (OpenMPI / PMIx environment).
bool launched_by_mpirun();

// MPI for the lifetime of the process: initialises only when launched by mpirun (a plain run
// never touches MPI), finalises in the destructor. One per process, created in main.
class MpiSession {
  public:
    MpiSession(int* argc, char*** argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    bool active() const { return active_; }
    int rank() const { return rank_; }
    int size() const { return size_; }
    static bool compiled_with_mpi();

  private:
    bool active_ = false;
    int rank_ = 0, size_ = 1;
};

struct SweepOutput {
    std::vector<sweep::ReplicaResult> results;  // all replicas on rank 0 (in replica order), own elsewhere
    int rank = 0, ranks = 1;
    bool root() const { return rank == 0; }
};

// Runs the sweep (see the file comment); an empty outdir writes no files. `on_done` sees each
// replica this rank finishes.
SweepOutput run_sweep_distributed(const sweep::SweepParams& p, int threads, const RunControl* control,
                                  const std::filesystem::path& outdir,
                                  const std::function<void(const sweep::ReplicaResult&)>& on_done = {});

// The merged tables: replicas.csv, aggregate.csv, training.csv, timing.csv, and shear.csv /
// phij.csv when the sweep did those. Each is written to a temporary name and renamed into place.
void write_sweep_tables(const std::filesystem::path& outdir, const sweep::SweepParams& p,
                        const std::vector<sweep::ReplicaResult>& results);

}  // namespace jam::par
