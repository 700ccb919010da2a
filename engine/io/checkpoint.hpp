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

}  // namespace jam::io
