// One run = one HDF5 file in the H5MD 1.1 layout (h5md.nongnu.org), schema_version 1:
//
//   /                      attrs schema_version = 1, committed_frames (rows fully written)
//   /h5md                  attr version = [1, 1]; author{name}; creator{name="jamscope", version}
//   /particles/disks/box   attrs dimension = 2, boundary = [periodic, periodic]
//       box/edges/{step,time,value[F,2,2]}  rows are the edge vectors [[L_x,0],[gamma L_y, L_y]]
//       position/{step,time,value[F,N,2]}   lab frame, wrapped (sigma_S)
//       image/value[F,N,2] (int), species/value[F,N] (int), diameter/value[F,N] (sigma_S)
//   /observables/<name>/{step,time,value[R]}  one row per consume(): see run_layout.cpp for the
//       list; stress/value[R,2,2]; stop_reason and protocol are fixed-length strings
//   /connectivity/contacts/{step,time}[F], offset[F] (int64), count[F] (int), and flat
//       value[M,2] (i<j pairs, int), force[M] (-dU/dr > 0), overlap[M] (1 - r/s), rij[M,2]
//   /parameters/<key>      scalar datasets: caller's numbers and texts, seed (uint64),
//                          program_version, script (the command script text)
//
// step = Frame::index (strictly increasing), time = the box strain gamma (exact). Frames with
// particle data follow the Schedule; observables are written for every frame. step/time
// datasets are shared by hard link within /observables and within /particles + /connectivity.
// Every frame is followed by H5Fflush, so a killed process leaves all earlier frames readable.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "engine/frame.hpp"
#include "storage/schedule.hpp"

namespace jam::io {

inline constexpr int kRunSchemaVersion = 1;

struct RunMetadata {
    std::string author;                          // /h5md/author name
    std::uint64_t seed = 0;                      // base seed of the run
    std::string script;                          // the command script that produced the run
    std::map<std::string, double> numbers;       // numeric parameters (key: no '/')
    std::map<std::string, std::string> texts;    // text parameters (key: no '/')
    std::string program_version = JAM_VERSION;   // reader: what the file says
};

struct RunWriterOptions {
    Schedule schedule;
    bool overwrite = false;       // replace an existing file (otherwise refuse)
    int deflate = 4;              // gzip level 0-9 (0 = uncompressed)
    long chunk_rows = 256;        // observable rows per chunk
    long contact_chunk = 1024;    // contact rows per chunk (uncompressed, see run_writer.cpp)
    // Also write the per-frame rigidity series (run_layout.hpp: rigid_largest_cluster_fraction,
    // rigid_percolates, floppy_modes, ...), computed here from every frame's contacts.
    bool rigidity = false;
    std::vector<std::string> problems() const;
};

class RunWriter : public FrameSink {
public:
    // Creates a new run file (refuses an existing one unless options.overwrite).
    RunWriter(const std::string& path, const RunMetadata& meta, const RunWriterOptions& options);
    // Re-opens an existing run file to continue it after a checkpoint: keeps the first
    // `keep_frames` observable rows (and the particle frames up to them), drops the rest.
    static std::unique_ptr<RunWriter> append(const std::string& path, long keep_frames,
                                             const RunWriterOptions& options);
    ~RunWriter() override;
    RunWriter(const RunWriter&) = delete;
    RunWriter& operator=(const RunWriter&) = delete;

    // Writes the frame's observables, and its particles + contacts if the schedule says so.
    // Throws InputError on a write failure (disk full...) or a non-increasing frame index.
    void consume(const FramePtr& frame) override;
    void write(const Frame& frame);
    // Flushes and closes; further consume() calls throw. Idempotent.
    void finish() override;

    long frames_written() const;           // observable rows in the file
    long particle_frames_written() const;  // rows with particle data
    const std::string& path() const;

    struct Impl;

private:
    explicit RunWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// Drops every frame past the first n_frames observable rows (and particle frames whose step is
// past the last kept row), so a resumed run continues the file consistently. Throws InputError
// if the file has fewer than n_frames rows.
void truncate_run_file(const std::string& path, long n_frames);

}  // namespace jam::io
