// The jamscope program: command-line modes over the interpreter (main.cpp is a thin wrapper).
//   jamscope                    interactive REPL (stdin a terminal) or a script on stdin
//   jamscope SCRIPT [-D k=v]    run a script; exit 1 at the first error (file:line: message)
//   jamscope -c "cmd; cmd"      run commands
//   jamscope --check SCRIPT...  parse only: one message per mistake, exit 1 if any
//   jamscope --dashboard        full-screen dashboard
//   jamscope demo [NAME] [k=v]  run a demo
//   jamscope --reference-markdown   print docs/console.md
#pragma once

#include <ostream>

namespace jam::tui {

// Returns the process exit code: 0 ok, 1 an error, 2 bad usage, 130 interrupted (Ctrl-C).
int run_app(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace jam::tui
