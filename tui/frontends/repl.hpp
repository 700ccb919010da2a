// The interactive console: GNU readline with history in ~/.jamscope_history and completion of
// commands, keys, choices and file names from the command table. While a command runs in the
// foreground, whole typed lines are read (shown after the progress line): pause, resume, stop,
// show, status, help and echo run at once, other commands are refused with the reason, and
// Ctrl-C stops the command. A line ending in '&' runs in the background (then the same words
// at the prompt; a pause holds until resume). Messages of a background job are printed above
// the prompt, which is redrawn with the half-typed line (readline's callback interface).
// SIGTERM and SIGHUP leave the console (tui/session/signals.hpp).
#pragma once

#include <ostream>

#include "tui/language/interpreter.hpp"

namespace jam::tui {

int run_repl(Interpreter& interp, std::ostream& out, std::ostream& err);

}  // namespace jam::tui
