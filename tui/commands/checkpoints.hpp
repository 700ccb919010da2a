// Checkpoints of the long runs (train, shear): what their commands share. A checkpoint records
// the physics settings of the session (ParameterSpec::physics) and where the open run file is;
// a `continue=` reads one back, refusing keys that come from it and settings that conflict.
// The files and their schema are the storage layer's, through the outputs layer (outputs.hpp).
#pragma once

#include <initializer_list>
#include <string>

#include "tui/language/parser.hpp"
#include "tui/commands/context.hpp"
#include "tui/outputs/outputs.hpp"

namespace jam::tui {

// What the session's checkpoints record beside a protocol's own fields.
CheckpointStamp checkpoint_stamp(CommandContext& ctx);

// `train|shear continue=FILE`: the checkpoint, after refusing the keys that come from it and
// checking it is one of `protocol`; the settings it records are adopted.
RunCheckpoint read_continue_checkpoint(CommandContext& ctx, const Command& c,
                                       const std::string& protocol, const std::string& run_kind,
                                       std::initializer_list<const char*> from_file);
// The state, frame counter and run file it recorded are restored.
void restore_checkpoint(CommandContext& ctx, const RunCheckpoint& ck,
                        const std::string& protocol);

}  // namespace jam::tui
