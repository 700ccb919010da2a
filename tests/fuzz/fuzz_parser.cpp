// libFuzzer target: any bytes through the whole parsing pipeline (split, expand, tokenise,
// resolve, convert) and the completer. Parse errors are fine; crashes, hangs and other
// exceptions are bugs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tui/language/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string line(reinterpret_cast<const char*>(data), size);
    const jam::tui::Variables vars = {{"n", "64"}, {"phi", "0.85"}, {"out", "a b"}};
    try {
        jam::tui::parse_line(line, vars);
    } catch (const jam::tui::ParseError&) {
    }
    (void)jam::tui::complete(line);
    try {
        (void)jam::tui::help_text(line.substr(0, 40));
    } catch (const jam::tui::ParseError&) {
    }
    return 0;
}
