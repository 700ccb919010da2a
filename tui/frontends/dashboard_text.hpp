// Text layout for the dashboard, pure functions (tested in tests/tui/test_explorer.cpp): UTF-8 column arithmetic, log-line wrapping and the split of the
// stress-strain history into runs.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tui/session/session.hpp"

namespace jam::tui {

// Display width of UTF-8 text (one column per code point: the log is ASCII and braille).
size_t display_width(const std::string& s);
// Byte offset of display column `col` in UTF-8 text (the size if past the end).
size_t byte_at_column(const std::string& s, size_t col);
// One log line wrapped to `width` columns (at least 8), at a space where one is in the second
// half of the line, so numbers are not cut ("P = 0.003" stays whole); continuation lines are
// indented by two.
std::vector<std::string> wrap_line(const std::string& line, int width);
// The history cut into runs [begin, end): a run starts at applied strain 0 (the start record of
// a shear run) after a point that was not at 0.
std::vector<std::pair<size_t, size_t>> split_runs(const std::vector<HistoryPoint>& h);

}  // namespace jam::tui
