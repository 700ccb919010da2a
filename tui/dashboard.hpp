// The full-screen dashboard (ncurses): state and observables, live braille plots of sigma_xy and
// P against gamma, a colour preview of the packing, a log pane and a command line. Commands run
// in the background, so the screen stays live; pause/resume/stop (and Ctrl-C) act on them.
// Resizing works; NO_COLOR gives a monochrome screen; TERM=dumb refuses (use the REPL).
#pragma once

#include <ostream>

#include "tui/interpreter.hpp"

namespace jam::tui {

// Returns 0 on a normal exit (quit, Ctrl-D), 1 if the terminal cannot show it.
int run_dashboard(Interpreter& interp, std::ostream& err);

}  // namespace jam::tui
