// The checkpoint schema of the protocols' parameters: what a training or a shear run stores in
// its Checkpoint (checkpoint.hpp) to continue bit for bit, one symmetric write/read pair per
// protocol. The field names are the file format (kCheckpointSchemaVersion): add fields, never
// rename them, so old checkpoints still load. A read names the checkpoint (`where`) and the
// missing field in its InputError.
#pragma once

#include <string>

#include "storage/checkpoint.hpp"
#include "engine/protocols/aqs_shear.hpp"
#include "engine/protocols/training.hpp"

namespace jam::io {

// The shear schedule, pressure and frame cadence, and `step`, the increments done (the
// schedule fixes every increment, so the step says where the run is). Sets the protocol.
void put_shear(const ShearParams& p, long step, Checkpoint& ck);
// The same parameters, with start_step = the stored step (hooks unset).
ShearParams get_shear(const Checkpoint& ck, const std::string& where);

// The training parameters and its TrainingState (with the U(phi) curve as arrays). Sets the
// protocol.
void put_training(const TrainingParams& p, const TrainingState& st, Checkpoint& ck);
// The same parameters, with `resume` holding the stored state (hooks unset).
TrainingParams get_training(const Checkpoint& ck, const std::string& where);

}  // namespace jam::io
