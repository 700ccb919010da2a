// The interactive console: GNU readline with history in ~/.jamscope_history and completion of
// commands, keys, choices and file names from the command table. While a command runs in the
// foreground, the keys p (pause), r (resume) and s (stop) act on it, as does Ctrl-C; a line
// ending in '&' runs in the background (then pause/resume/stop/wait/status at the prompt; a
// pause holds until resume). Messages of a background job are printed above the prompt, which
// is redrawn with the half-typed line (readline's callback interface).
#pragma once

#include <ostream>

#include "tui/interpreter.hpp"

namespace jam::tui {

int run_repl(Interpreter& interp, std::ostream& out, std::ostream& err);

}  // namespace jam::tui
