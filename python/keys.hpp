// The module's keyword arguments from the engine's key tables (engine/keys.hpp), the ones the
// console's commands are built from: a function's keyword names, defaults and range checks all
// come from its command's table, so `help shear` and jamscope.shear() cannot drift apart. Range
// errors are in the console's words ("shear: key 'dgamma' must be > 0, got 0").
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>

#include "engine/keys.hpp"

namespace jam::python {

namespace py = pybind11;

inline std::string bound_text(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

// As the console's help prints a range: "(0, 4]", "> 0", ">= 1", "" if unbounded.
inline std::string range_text(const KeySpec& k) {
    const bool lo = std::isfinite(k.min), hi = std::isfinite(k.max);
    if (lo && hi)
        return std::string(k.min_open ? "(" : "[") + bound_text(k.min) + ", " + bound_text(k.max) +
               "]";
    if (lo) return std::string(k.min_open ? "> " : ">= ") + bound_text(k.min);
    if (hi) return "<= " + bound_text(k.max);
    return "";
}

// One command's key table, kept for the life of the process (py::arg keeps a pointer to the
// name). `label` starts the error messages: the console command's first word.
class KeyTable {
  public:
    KeyTable(const char* label, std::vector<KeySpec> keys)
        : label_(label), keys_(std::move(keys)) {}

    const char* label() const { return label_; }
    const std::vector<KeySpec>& keys() const { return keys_; }

    // The entry `name`; a name the table lacks is a bug of the binding (it fails at import).
    const KeySpec& operator[](const std::string& name) const {
        const KeySpec* k = find_key(keys_, name);
        if (!k)
            throw std::logic_error(std::string("jamscope: the ") + label_ +
                                   " key table has no key '" + name + "'");
        return *k;
    }

    // The keyword argument `name` with the table's default: a number, a word, True/False for
    // on/off; a key without a default defaults to `fallback` (None unless given).
    py::arg_v arg(const std::string& name, py::object fallback = py::none()) const {
        const KeySpec& k = (*this)[name];
        py::object v = fallback;
        if (!k.default_text.empty()) {
            switch (k.type) {
                case KeyType::Double:
                    v = py::float_(std::stod(k.default_text));
                    break;
                case KeyType::Int:
                    v = py::int_(std::stoll(k.default_text));
                    break;
                case KeyType::Bool:
                    v = py::bool_(k.default_text == "on");
                    break;
                default:
                    v = py::str(k.default_text);
                    break;
            }
        }
        return py::arg(k.name.c_str()) = v;
    }
    // A keyword without a default (the table marks it required).
    py::arg required(const std::string& name) const {
        const KeySpec& k = (*this)[name];
        if (!k.required)
            throw std::logic_error(std::string("jamscope: ") + label_ + " key '" + name +
                                   "' is not required in its table");
        return py::arg(k.name.c_str());
    }

    // ValueError "LABEL: key 'NAME' must be RANGE, got VALUE" when v is outside (or NaN).
    void check(const std::string& name, double v) const {
        const KeySpec& k = (*this)[name];
        const bool low = k.min_open ? !(v > k.min) : !(v >= k.min);
        if (low || !(v <= k.max))
            throw py::value_error(std::string(label_) + ": key '" + k.name + "' must be " +
                                  range_text(k) + ", got " + bound_text(v));
    }
    // ValueError "LABEL: NAME must be one of A, B, got 'X'" for a word not among the choices.
    void check_choice(const std::string& name, const std::string& v,
                      const std::string& note = "") const {
        const KeySpec& k = (*this)[name];
        std::string words;
        for (const std::string& w : k.choices) {
            if (w == v) return;
            words += (words.empty() ? "" : ", ") + w;
        }
        throw py::value_error(std::string(label_) + ": " + k.name + " must be one of " + words +
                              ", got '" + v + "'" + note);
    }

    // "  NAME: DOC (RANGE, default X)" lines of the given keys, for docstrings; `fallbacks`
    // names the module's default of a key whose table has none (the console's session value).
    std::string doc(const std::vector<std::string>& names,
                    const std::vector<std::pair<std::string, std::string>>& fallbacks = {}) const {
        std::string out;
        for (const std::string& name : names) {
            const KeySpec& k = (*this)[name];
            out += "  " + k.name + ": " + k.doc;
            std::string extra = range_text(k);
            std::string def = k.default_text;
            for (const auto& [key, value] : fallbacks)
                if (key == name && def.empty()) def = value + " here, the session's default";
            if (!def.empty()) extra += (extra.empty() ? "" : ", ") + std::string("default ") + def;
            if (!extra.empty()) out += " (" + extra + ")";
            out += "\n";
        }
        return out;
    }

  private:
    const char* label_;
    std::vector<KeySpec> keys_;
};

// The tables of the console's commands the module binds.
const KeyTable& packing_table();
const KeyTable& minimize_table();
const KeyTable& shear_table();
const KeyTable& train_table();
const KeyTable& jam_table();
const KeyTable& prepare_table();
const KeyTable& phij_table();
const KeyTable& rigidity_table();
const KeyTable& d2min_table();
const KeyTable& forces_table();
const KeyTable& render_table();

}  // namespace jam::python
