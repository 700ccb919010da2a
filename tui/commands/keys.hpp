// Building blocks of command table entries: keys and arguments by type, and the key sets that
// several commands share (FIRE settings, checkpoints, picture style). The keys of the engine's
// protocols and analyses (packing, minimize, shear, train, jam, prepare, phij, analyze) are the
// engine's tables (engine/keys.hpp), which the Python module reads too; to_value_specs() makes
// them entry keys. Defaults are the paper's (Kawasaki & Miyazaki) unless a comment says
// otherwise.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "engine/keys.hpp"
#include "tui/language/command_table.hpp"

namespace jam::tui::keys {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

ValueSpec num(std::string name, std::string def, std::string doc, double lo = -kInf,
              double hi = kInf, bool lo_open = false);
ValueSpec pos(std::string name, std::string def, std::string doc);  // > 0
ValueSpec integer(std::string name, std::string def, std::string doc, double lo = -kInf,
                  double hi = kInf);
ValueSpec word(std::string name, ValueType type, std::string def, std::string doc,
               std::vector<std::string> choices = {});
ValueSpec enumeration(std::string name, std::string def, std::string doc,
                      std::vector<std::string> choices);
ValueSpec required(ValueSpec v);
ValueSpec rest(ValueSpec v);  // takes every remaining word
ValueSpec file_arg(std::string doc, std::vector<std::string> keywords = {});
FlagSpec json_flag();
FlagSpec force_flag();

// The engine's key tables (engine/keys.hpp) as command entry keys.
ValueSpec to_value_spec(const KeySpec& k);
std::vector<ValueSpec> to_value_specs(const std::vector<KeySpec>& table);

std::vector<ValueSpec> fire_keys();  // minimize_keys()
// checkpoint=, checkpoint_every= and continue= of a long protocol (train, shear).
std::vector<ValueSpec> checkpoint_keys(const char* every_default, const std::string& run);
// The picture style of render and record (viz/style_keys.hpp).
std::vector<ValueSpec> style_keys();

}  // namespace jam::tui::keys
