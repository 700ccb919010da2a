// The full-screen dashboard (ncurses): the live state (during and after every command), braille
// plots of sigma_xy and P against the applied strain of one run at a time (F3/F4 choose; the run
// before is dimmed), a preview drawn by the renderer and downsampled into colour half blocks
// (F5/F6 zoom, Shift+arrows pan, F7 colouring, F8 whole cell), a log that scrolls (PgUp/PgDn,
// wheel, End) and wraps, and a command line. Below 120x36 plots and preview share a panel (F2).
// Commands run in the background, so the screen stays live; pause/resume/stop (and Ctrl-C) act
// on them. Resizing works; NO_COLOR gives a monochrome screen; TERM=dumb refuses (use the REPL).
#pragma once

#include <ostream>

#include "tui/language/interpreter.hpp"

namespace jam::tui {

// Returns 0 on a normal exit (quit, Ctrl-D), 1 if the terminal cannot show it.
int run_dashboard(Interpreter& interp, std::ostream& err);

}  // namespace jam::tui
