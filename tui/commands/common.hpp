// Pieces several command groups share: the observables report of a frame, a job's report, the
// status report, and the short number format of text reports.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "engine/errors.hpp"
#include "engine/frame.hpp"
#include "tui/language/parser.hpp"
#include "tui/commands/context.hpp"
#include "tui/language/report.hpp"

namespace jam::tui {

inline std::string num(double v) { return format_number(v); }

// `show`'s values (observables.cpp): every observable, the applied strain (`strain`) beside the
// box strain (`gamma`); and their text rows.
void add_observables(Report& r, const Frame& f);
void observable_rows(Report& r, const Frame& f);

// The frame number a person types (`frame N`, `load FILE frame=N`, d2min from=/to=) of the
// state the commands look at, when that state is a frame of the loaded or last run; and the
// words for it in a title: "frame N", or "the current state" (not a frame of a run).
// Reports add it as "frame" (absent when the state is not a frame).
inline std::optional<long> current_frame_number(const CommandContext& ctx) {
    const RunInfo run = ctx.run_info();
    if (!run.at_position) return std::nullopt;
    return run.position;
}
inline void add_frame_number(Report& r, const CommandContext& ctx) {
    const std::optional<long> k = current_frame_number(ctx);
    if (k) r.add("frame", *k);
    r.note("frame_words", k ? "frame " + std::to_string(*k) : std::string("the current state"));
}

// A job's report: the text, or the JSON object on a line of its own.
inline void put_report(std::ostream& os, const Report& r, bool json) {
    os << r.render(json);
    if (json) os << "\n";
}

// `status` and `show progress` (jobs.cpp).
void print_status(CommandContext& ctx, const Command& c);

// The extension of a path, lower case (".png").
std::string lower_extension(const std::string& path);

}  // namespace jam::tui
