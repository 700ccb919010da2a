// What every protocol (training, AQS shear, phi_J search, constant-pressure shear, ...) shares:
// the energy model and minimiser settings it relaxes with, where its frames go, how it reports
// progress and how it is paused or stopped. Protocols never draw, print or write files: they
// emit Frames to sinks and Progress to a callback.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/energy_model.hpp"
#include "engine/fire.hpp"
#include "engine/frame.hpp"
#include "engine/newton.hpp"
#include "engine/run_control.hpp"

namespace jam {

struct Progress {
    std::string protocol;
    long step = 0;
    double fraction = 0;  // 0..1 of the planned work, or -1 if unknown
    std::string message;  // one line, e.g. "phi = 0.84512  U = 3.1e-9"
};

struct ProtocolContext {
    EnergyModel model;                              // potential and neighbour list
    FireParams fire;                                // minimiser settings for every relaxation
    NewtonParams newton;                            // the Newton finish (enabled: FIRE+Newton)
    NewtonCache newton_cache;                       // its dof order and analyses, step to step
    const RunControl* control = nullptr;            // pause / stop (may be null)
    std::vector<FrameSink*> sinks;                  // receive every emitted frame
    std::function<void(const Progress&)> progress;  // may be empty
    long frame_counter = 0;                         // index given to the next emitted frame

    // The settings of a relaxation with box dofs `box`: fire, newton, control and the cache.
    MinimizeSettings minimizer(const BoxDofs& box = {}) {
        return {.fire = fire,
                .newton = newton,
                .box = box,
                .control = control,
                .observer = {},
                .observe_every = 10000,
                .cache = &newton_cache};
    }
    bool stop_requested() const { return control && control->checkpoint(); }
    void emit(const FramePtr& f) {
        for (FrameSink* s : sinks) s->consume(f);
    }
    void report(const Progress& p) const {
        if (progress) progress(p);
    }
};

// Thrown by a protocol when a relaxation fails in a way that makes the result meaningless
// (non-finite forces). Stops by the user are not errors: protocols return with `stopped` set.
class ProtocolError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace jam
