// The keys of the engine's protocols and analyses as the console's commands and the Python
// module take them: name, type, default, range and one line of help each. One table for both,
// so a key's name, default and range cannot differ between `help shear` and jamscope.shear():
// the console builds its command entries from these (tui/commands/keys.hpp, to_value_specs),
// the module its keyword arguments, defaults and range checks (python/keys.hpp). Defaults are
// the paper's (Kawasaki & Miyazaki) unless a doc says otherwise. Keys that only the console has
// (checkpoint files, terminal plots) stay in the console's entries.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace jam {

enum class KeyType { Double, Int, String, Path, Enum, Bool };

struct KeySpec {
    std::string name;
    KeyType type = KeyType::String;
    std::string default_text;  // empty: no default (the value is absent unless given)
    std::string doc;           // one line; units where they apply
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false;  // true: value must be > min (not >=)
    bool required = false;
    std::vector<std::string> choices;  // Enum: the accepted words
};

// Building entries: a number in [lo, hi] (lo_open: > lo), a positive number, an integer, a
// word of `type` (Enum: one of `choices`), and a required key. The console's builders of its
// command entries (tui/commands/keys.hpp) are these.
namespace key {
KeySpec num(std::string name, std::string def, std::string doc,
            double lo = -std::numeric_limits<double>::infinity(),
            double hi = std::numeric_limits<double>::infinity(), bool lo_open = false);
KeySpec pos(std::string name, std::string def, std::string doc);
KeySpec integer(std::string name, std::string def, std::string doc,
                double lo = -std::numeric_limits<double>::infinity(),
                double hi = std::numeric_limits<double>::infinity());
KeySpec word(std::string name, KeyType type, std::string def, std::string doc,
             std::vector<std::string> choices = {});
KeySpec enumeration(std::string name, std::string def, std::string doc,
                    std::vector<std::string> choices);
KeySpec required(KeySpec v);
}  // namespace key

// The entry named `name` of `table`, nullptr if there is none.
const KeySpec* find_key(const std::vector<KeySpec>& table, const std::string& name);

// `packing random`: n, phi, seed, ratio, large_fraction, aspect.
std::vector<KeySpec> packing_keys();
// `minimize`: the FIRE settings (tolerance, algorithm, stabilize, pressure, max_iterations,
// minimizer). algorithm and minimizer have no default here: the console takes its session's
// (`set algorithm`, `set minimizer`), whose defaults are FireParams' and NewtonParams'.
std::vector<KeySpec> minimize_keys();
// `shear`: to, then the schedule (dgamma, dgamma_first, gamma_switch, dgamma_max, per_decade,
// amplitude, cycles, pressure, frame_every).
std::vector<KeySpec> shear_keys();
// `train`: phimax, dphi_up, then the decompression keys jam_keys() has.
std::vector<KeySpec> train_keys();
// `jam`: dphi_down, dphi_fine, u_fine, u_jam, stabilize, frame_every.
std::vector<KeySpec> jam_keys();
// `prepare`: dphi (required), stabilize.
std::vector<KeySpec> prepare_keys();
// `phij`: dphi, dphi_fine, u_fine, u_jam.
std::vector<KeySpec> phij_keys();
// `analyze rigidity`: min_force.
std::vector<KeySpec> rigidity_keys();
// `analyze d2min`: from, to (frame numbers), radius, top.
std::vector<KeySpec> d2min_keys();
// `analyze forces`: bins, max_ratio (then the console's plot keys, which it adds itself).
std::vector<KeySpec> force_keys();
// The picture style of `render` and `record`; `colorings` are the words of the color key
// (viz::coloring_table(), viz/style_keys.hpp passes them).
std::vector<KeySpec> picture_keys(const std::vector<std::string>& colorings);

}  // namespace jam
