// Checkpoints of the long runs (train, shear): what they share. A checkpoint records the
// physics settings of the session (ParameterSpec::physics) and where the open run file is; a
// `continue=` reads one back, refusing keys that come from it and settings that conflict.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "tui/command.hpp"
#include "tui/commands/context.hpp"
#include "tui/outputs.hpp"  // JAM_TUI_HAVE_IO

#if JAM_TUI_HAVE_IO
#include "storage/checkpoint.hpp"
#endif

namespace jam::tui {

#if JAM_TUI_HAVE_IO
// Where the open run file is (path, cadence, rows written), so a continue can cut it back to
// the checkpoint and append to it.
void stamp_run_position(const Outputs* outputs, io::Checkpoint& ck);

// The session parameters that change a protocol's result (ParameterSpec::physics): a
// checkpoint carries them ("setting.NAME"), so a continued run has the physics it started with.
void put_physics_settings(const SessionParams& s, io::Checkpoint& ck);

// Typed reads of a checkpoint's fields; a missing one is an InputError naming the file.
struct CheckpointFields {
    const io::Checkpoint& ck;
    std::string where;  // "shear continue: checkpoint FILE"
    double number(const char* k) const { return get(ck.numbers, k); }
    std::int64_t integer(const char* k) const { return get(ck.integers, k); }
    const std::vector<double>& array(const char* k) const { return get(ck.arrays, k); }

  private:
    template <class Map>
    const typename Map::mapped_type& get(const Map& m, const char* k) const {
        const auto it = m.find(k);
        if (it == m.end()) throw InputError(where + " lacks '" + k + "'");
        return it->second;
    }
};

// `train|shear continue=FILE`: the checkpoint, after refusing the keys that come from it and
// checking it is one of `protocol`; the settings it records are adopted.
io::Checkpoint read_continue_checkpoint(CommandContext& ctx, const Command& c,
                                        const std::string& protocol, const std::string& run_kind,
                                        std::initializer_list<const char*> from_file);
// The state, frame counter and run file it recorded are restored.
void restore_checkpoint(CommandContext& ctx, const io::Checkpoint& ck,
                        const std::string& protocol);
#endif

}  // namespace jam::tui
