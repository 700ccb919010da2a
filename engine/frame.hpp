// Frame: an immutable snapshot the engine hands to sinks (HDF5 writer, renderer, console
// progress). Sinks never see live state; they get a shared_ptr<const Frame>.
#pragma once

#include <memory>
#include <string>

#include "engine/configuration.hpp"
#include "engine/contact.hpp"
#include "engine/observables.hpp"

namespace jam {

struct Frame {
    long index = 0;            // frame number within the run (0, 1, ...)
    long step = 0;             // protocol step that produced it
    std::string protocol;      // "minimize", "train", "shear", "cyclic", "phij", "npshear", ...
    double strain_origin = 0;  // box strain where the protocol started: the applied strain is
                               // obs.gamma - strain_origin (what the paper calls gamma)
    Configuration config;      // positions wrapped into the box
    ContactList contacts;      // with forces
    Observables obs;           // with the shear bookkeeping (dgamma, contacts made, ...)
};

using FramePtr = std::shared_ptr<const Frame>;

// Receives frames. consume() is called from the engine thread in order; a sink that does heavy
// work (rendering, encoding) hands it to its own thread. finish() is called once at the end of a
// run, also when it was stopped or failed, so files are closed valid.
class FrameSink {
  public:
    virtual ~FrameSink() = default;
    virtual void consume(const FramePtr& frame) = 0;
    virtual void finish() {}
};

}  // namespace jam
