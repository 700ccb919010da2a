// Process signals as the console obeys them, in every mode (script, -c, stdin, REPL, dashboard):
// - SIGINT (Ctrl-C) stops the running command; a script then stops at that line. At the REPL's
//   idle prompt it drops the half-typed line; in the dashboard with nothing running it leaves
//   the dashboard.
// - SIGTERM and SIGHUP stop the running command and end jamscope once its files are closed
//   (exit status 128 + the signal).
// The handlers only store to lock-free atomics and ask the session's RunControl to stop, which
// is async-signal-safe; everything else polls the state below.
#pragma once

#include "engine/run_control.hpp"

namespace jam::tui {

// Installs the handlers for the lifetime of the scope; `control` is what a signal stops.
class SignalScope {
public:
    explicit SignalScope(RunControl& control);
    ~SignalScope();
    SignalScope(const SignalScope&) = delete;
    SignalScope& operator=(const SignalScope&) = delete;
};

// SIGINTs received since the process started.
int interrupt_count();
// The signal (SIGTERM, SIGHUP) that asked jamscope to end, or 0.
int termination_signal();

}  // namespace jam::tui
