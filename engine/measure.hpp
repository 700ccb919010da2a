// Measuring a configuration and packaging it as a Frame.
#pragma once

#include "engine/energy_model.hpp"
#include "engine/fire.hpp"
#include "engine/frame.hpp"
#include "engine/observables.hpp"

namespace jam {

// All observables of c (contacts computed once; `contacts_out` receives them if given).
Observables measure(const Configuration& c, EnergyModel& model,
                    ContactList* contacts_out = nullptr);

// A frame of c with its contacts and observables; `fire` (if given) fills iterations and stop
// reason.
FramePtr make_frame(const Configuration& c, EnergyModel& model, const std::string& protocol,
                    long index, long step, const MinimizeResult* fire = nullptr);
// The same frame, still being filled in (strain origin, shear bookkeeping). It becomes
// immutable when it is handed on as a FramePtr; nothing may change it after that.
std::shared_ptr<Frame> build_frame(const Configuration& c, EnergyModel& model,
                                   const std::string& protocol, long index, long step,
                                   const MinimizeResult* fire = nullptr);

}  // namespace jam
