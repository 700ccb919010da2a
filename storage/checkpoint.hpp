// Checkpoints: everything a protocol needs to continue bit-for-bit, in one small HDF5 file
// (separate from the run file). Doubles are stored as IEEE binary64, so they round-trip exactly.
//
// write_checkpoint() writes "<path>.tmp-<pid>-<n>" in the same directory, fsyncs it, and
// rename()s it over `path`: a crash at any moment leaves either the old or the new checkpoint,
// never a torn one. (Replacing the previous checkpoint is the point, so there is no
// overwrite flag here.)
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/configuration.hpp"

namespace jam::io {

inline constexpr int kCheckpointSchemaVersion = 1;

struct Checkpoint {
    Configuration config;          // positions, images, diameters, species, box with strain
    std::string protocol;          // protocol name ("train", "shear", ...)
    long run_frames = 0;           // run-file rows written at this point (RunWriter::append)
    std::map<std::string, double> numbers;                // numeric protocol state
    std::map<std::string, std::int64_t> integers;         // counters beyond 2^53 stay exact
    std::map<std::string, std::string> texts;             // e.g. Rng::state(), schedule name
    std::map<std::string, std::vector<double>> arrays;    // e.g. FIRE velocities, curves

    bool operator==(const Checkpoint&) const = default;
};

void write_checkpoint(const std::string& path, const Checkpoint& ckpt);
Checkpoint read_checkpoint(const std::string& path);

// A trained replica's phi_J0 state, DIR/phimax-<phi_max>_seed-<index>.ckpt (protocol
// "phi_j0_state"; numbers phi_j0 and phi_max, integers seed_index and seed). The console's
// `load` restores phi_J0 from it, so `prepare` starts from the trained state. Serialised by a
// lock: replicas call it from their worker threads. Returns the path.
std::string write_trained_state(const std::string& dir, double phi_max, int seed_index,
                                std::uint64_t seed, const Configuration& at_phi_j0,
                                double phi_j0);

}  // namespace jam::io
