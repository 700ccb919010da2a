// Reads run files written by RunWriter (layout in run_writer.hpp). Every problem with the file
// (missing, truncated, corrupt, unknown schema version, missing datasets, non-finite or
// inconsistent values) is a jam::InputError naming the file and what is wrong.
//
// Rows: observable row r (0 <= r < frame_count()) is the r-th frame written; its Frame::index
// is steps()[r]. Only rows present in every observable dataset and counted by the commit
// counter are visible, so a file cut short by a crash reads as the frames flushed before it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/frame.hpp"
#include "storage/run_writer.hpp"

namespace jam::io {

class RunReader {
public:
    explicit RunReader(const std::string& path);
    ~RunReader();
    RunReader(RunReader&&) noexcept;
    RunReader& operator=(RunReader&&) noexcept;

    const std::string& path() const;
    int schema_version() const;
    long frame_count() const;
    // Observable rows that have particle data, increasing.
    const std::vector<long>& particle_rows() const;
    bool has_particles(long row) const;
    int particle_count() const;  // 0 if no particle frame was written
    const std::vector<std::int64_t>& steps() const;

    // Observables, configuration and contacts of row `row`. Throws InputError if the row has no
    // particle data (the message names the nearest rows that have).
    Frame read_frame(long row) const;
    // Observables only (config and contacts left empty).
    Frame read_observables(long row) const;
    // Shortcut: the configuration of the last row with particle data.
    Configuration last_configuration() const;

    // Names of the scalar observables (as in /observables), "time" is also accepted by series().
    std::vector<std::string> observable_names() const;
    std::vector<double> series(const std::string& name) const;
    std::vector<std::string> text_series(const std::string& name) const;  // stop_reason, protocol
    std::vector<Mat2> stress_series() const;
    RunMetadata metadata() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace jam::io
