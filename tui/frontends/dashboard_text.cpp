#include "tui/frontends/dashboard_text.hpp"

#include <algorithm>

namespace jam::tui {

// Display width of UTF-8 text (one column per code point: the log is ASCII and braille).
size_t display_width(const std::string& s) {
    size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
}

// Byte offset of display column `col` in UTF-8 text.
size_t byte_at_column(const std::string& s, size_t col) {
    size_t n = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) {
            if (n == col) return i;
            ++n;
        }
    }
    return s.size();
}

// Wraps one log line to `width` columns, at a space where one is near the end, so numbers are
// not cut ("P = 0.003" stays whole); continuation lines are indented by two.
std::vector<std::string> wrap_line(const std::string& line, int width) {
    std::vector<std::string> out;
    const size_t w = static_cast<size_t>(std::max(8, width));
    std::string rest = line;
    bool first = true;
    while (true) {
        const size_t avail = first ? w : w - 2;
        if (display_width(rest) <= avail) {
            out.push_back((first ? "" : "  ") + rest);
            break;
        }
        size_t cut = byte_at_column(rest, avail);
        const size_t sp = rest.rfind(' ', cut);
        if (sp != std::string::npos && sp > cut / 2) cut = sp;
        out.push_back((first ? "" : "  ") + rest.substr(0, cut));
        rest = rest.substr(cut);
        if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
        first = false;
    }
    return out;
}

// The stress-strain history cut into runs: each run starts at applied strain 0 (the start
// record of a shear run) after a point that was not at 0.
std::vector<std::pair<size_t, size_t>> split_runs(const std::vector<HistoryPoint>& h) {
    std::vector<std::pair<size_t, size_t>> runs;
    size_t b = 0;
    for (size_t i = 1; i < h.size(); ++i)
        if (h[i].strain == 0 && h[i - 1].strain != 0) runs.emplace_back(b, i), b = i;
    if (b < h.size()) runs.emplace_back(b, h.size());
    return runs;
}

}  // namespace jam::tui
