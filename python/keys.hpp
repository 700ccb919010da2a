// Range checks of the keyword arguments, in the console's words ("key 'phi' must be (0, 4], got
// 5"). The ranges and defaults are those of the console's command entries (tui/commands/:
// state.cpp `packing random`, relax.cpp `minimize` with keys.cpp fire_keys(), shear.cpp `shear`
// with schedule_keys(), keys.cpp's picture keys for `render`, analyze.cpp `analyze rigidity`,
// parameters.cpp for the session defaults); python/tests/test_defaults.py compares them with
// the console's `help`, until the module reads them from the same table.
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <pybind11/pybind11.h>

namespace jam::python {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct KeyRange {
    const char* name;
    double min = -kUnbounded;
    double max = kUnbounded;
    bool min_open = false;  // true: value must be > min
};

inline std::string bound_text(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

inline std::string range_text(const KeyRange& k) {
    const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
    if (lo && hi)
        return std::string(k.min_open ? "(" : "[") + bound_text(k.min) + ", " + bound_text(k.max) +
               "]";
    if (lo) return std::string(k.min_open ? "> " : ">= ") + bound_text(k.min);
    if (hi) return "<= " + bound_text(k.max);
    return "";
}

// ValueError "COMMAND: NAME must be RANGE, got VALUE" when v is outside (or NaN).
inline void check_key(const char* command, const KeyRange& k, double v) {
    const bool low = k.min_open ? !(v > k.min) : !(v >= k.min);
    if (low || !(v <= k.max))
        throw pybind11::value_error(std::string(command) + ": key '" + k.name + "' must be " +
                                    range_text(k) + ", got " + bound_text(v));
}

}  // namespace jam::python
