// When a run file gets a full particle frame (positions, images, species, diameters, box,
// contacts). Observables are written on every frame regardless; this only thins the heavy data.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame.hpp"

namespace jam::io {

struct Schedule {
    enum class Kind {
        Every,      // every frame
        EveryK,     // frames whose index is a multiple of `every`
        LogStrain,  // `per_decade` frames per decade of |gamma| (see due())
        Never,      // observables only
    };
    Kind kind = Kind::Every;
    long every = 1;           // EveryK: period in frames (>= 1)
    int per_decade = 10;      // LogStrain: frames per decade of |gamma| (>= 1)
    double gamma_min = 1e-9;  // LogStrain: strains with |gamma| below this share one bucket
    // If set, overrides kind: a frame gets particle data iff predicate(frame) is true.
    std::function<bool(const Frame&)> predicate;

    static Schedule every_frame() { return {}; }
    static Schedule every_kth(long k) { return {Kind::EveryK, k, 10, 1e-9, {}}; }
    static Schedule log_strain(int per_decade, double gamma_min = 1e-9) {
        return {Kind::LogStrain, 1, per_decade, gamma_min, {}};
    }
    static Schedule never() { return {Kind::Never, 1, 10, 1e-9, {}}; }

    std::vector<std::string> problems() const;

    // Whether `frame` gets particle data. `last_gamma` is the strain of the last frame that got
    // particle data in this run file (none yet: nullopt). Stateless, so a resumed writer decides
    // exactly as an uninterrupted one: LogStrain writes the first frame, then a frame whenever
    // the bucket floor(per_decade * log10(|gamma| / gamma_min)) differs from the last written
    // frame's bucket (all |gamma| < gamma_min share one bucket).
    bool due(const Frame& frame, std::optional<double> last_gamma) const;
};

}  // namespace jam::io
