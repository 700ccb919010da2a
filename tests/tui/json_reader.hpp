// A minimal JSON reader for the tests (objects, arrays, numbers, strings, true/false/null), so
// the console's --json output is checked by parsing it, not by matching text.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace jam::tui::test {

struct Json {
    enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;

    bool has(const std::string& k) const { return kind == Kind::Object && object.count(k); }
    const Json& operator[](const std::string& k) const {
        auto it = object.find(k);
        if (it == object.end()) throw std::runtime_error("json: no key " + k);
        return it->second;
    }
    const Json& operator[](size_t i) const { return array.at(i); }
};

// Throws std::runtime_error with the offset on malformed input (trailing garbage included).
Json parse_json(const std::string& text);

}  // namespace jam::tui::test
