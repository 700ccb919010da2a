// What the console keeps of runs for display: the stress-strain history and the frames that
// `frame N` steps through. Shared by the session and the output writers.
#pragma once

#include <string>

#include "engine/frame.hpp"

namespace jam::tui {

// One point of the live stress-strain history (dashboard plots, `plot`, the movie panel).
struct HistoryPoint {
    // strain: the applied strain of the run (box strain minus the run's origin), the paper's
    // gamma and the x axis of every plot; gamma: the box strain (Lees-Edwards offset / L_y).
    double strain = 0, gamma = 0;
    double sigma_xy = 0, pressure = 0, energy = 0, z = 0, phi = 0;
    int n_contacts = 0;
    bool plastic = false;
};

// Frames that `frame N` moves through: the loaded run file, or the frames of the last run.
class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual long count() const = 0;
    virtual FramePtr get(long i) const = 0;  // throws InputError if i has no particle data
    virtual std::string describe() const = 0;
};

}  // namespace jam::tui
