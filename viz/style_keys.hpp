// The picture keys of `render` and `record` (engine/keys.hpp's picture_keys) with the colouring
// words of coloring_table(): the console's entries and the Python module's render() read them
// here, so both offer the same colourings. Header-only, like style.hpp: the console names them
// also when it is built without the renderer.
#pragma once

#include <string>
#include <vector>

#include "engine/keys.hpp"
#include "viz/style.hpp"

namespace jam::viz {

inline std::vector<KeySpec> style_keys() {
    std::vector<std::string> words;
    for (const Coloring& k : coloring_table()) words.push_back(k.name);
    return picture_keys(words);
}

}  // namespace jam::viz
