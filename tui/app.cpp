#include "tui/app.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tui/dashboard.hpp"
#include "tui/interpreter.hpp"
#include "tui/repl.hpp"

namespace jam::tui {

namespace {

// The one process-wide hook a signal handler can reach: the RunControl of the session that
// runs (a lock-free atomic pointer; request_stop() is an atomic store, async-signal-safe).
std::atomic<RunControl*> g_interrupt_target{nullptr};
std::atomic<int> g_interrupts{0};

extern "C" void on_sigint(int) {
    g_interrupts.fetch_add(1);
    if (RunControl* c = g_interrupt_target.load()) c->request_stop();
}

struct SignalScope {
    explicit SignalScope(RunControl& c) {
        g_interrupt_target.store(&c);
        struct sigaction sa;
        std::memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_sigint;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_);
        sigaction(SIGTERM, &sa, &old_term_);
    }
    ~SignalScope() {
        sigaction(SIGINT, &old_, nullptr);
        sigaction(SIGTERM, &old_term_, nullptr);
        g_interrupt_target.store(nullptr);
    }
    struct sigaction old_ {}, old_term_{};
};

const char* kUsage =
    "usage: jamscope [SCRIPT | -c \"CMD; CMD\" | --check SCRIPT... | --dashboard | demo [NAME]]\n"
    "                [-D NAME=VALUE]... [--no-progress]\n"
    "  with no arguments: the interactive console (or a script read from stdin)\n"
    "  jamscope -c help     lists the commands; docs/console.md is the reference\n";

int finish(Session& s, Interpreter&, std::ostream& err, int code) {
    try {
        if (s.busy()) s.wait();
    } catch (const std::exception& e) {
        err << "error: " << e.what() << "\n";
        code = code ? code : 1;
    }
    s.close_outputs();
    if (g_interrupts.load() > 0 && code != 0) return 130;
    return code;
}

}  // namespace

int run_app(int argc, char** argv, std::ostream& out, std::ostream& err) {
    std::vector<std::string> args(argv + 1, argv + argc);
    std::string command_string, script;
    std::vector<std::string> check_paths, defines, demo_words;
    bool dashboard = false, have_c = false, no_progress = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto next = [&](const char* what) -> std::string {
            if (i + 1 >= args.size()) throw std::invalid_argument(std::string(what) + " needs a value");
            return args[++i];
        };
        try {
            if (!demo_words.empty()) demo_words.push_back(a);
            else if (a == "-c") have_c = true, command_string = next("-c");
            else if (a == "--check") {
                while (i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) check_paths.push_back(args[++i]);
                if (check_paths.empty()) throw std::invalid_argument("--check needs a script");
            } else if (a == "-D") defines.push_back(next("-D"));
            else if (a == "--dashboard") dashboard = true;
            else if (a == "--no-progress") no_progress = true;
            else if (a == "--reference-markdown") {
                out << reference_markdown();
                return 0;
            } else if (a == "-h" || a == "--help") {
                out << kUsage;
                return 0;
            } else if (a == "--version") {
                out << "jamscope " JAM_VERSION "\n";
                return 0;
            } else if (a == "demo" && script.empty()) demo_words.push_back("demo");
            else if (!a.empty() && a[0] == '-' && a != "-") throw std::invalid_argument("unknown option " + a);
            else if (script.empty()) script = a;
            else throw std::invalid_argument("one script at a time ('" + a + "' is extra; use include)");
        } catch (const std::invalid_argument& e) {
            err << "jamscope: " << e.what() << "\n" << kUsage;
            return 2;
        }
    }

    Session session(out, err);
    Interpreter interp(session, out);
    SignalScope signals(session.control());
    const bool tty_in = isatty(STDIN_FILENO), tty_err = isatty(STDERR_FILENO);
    session.set_progress_tty(tty_err);
    for (const auto& d : defines) {
        const auto eq = d.find('=');
        if (eq == std::string::npos || !is_identifier(d.substr(0, eq))) {
            err << "jamscope: -D expects NAME=VALUE, got '" << d << "'\n";
            return 2;
        }
        interp.set_variable(d.substr(0, eq), d.substr(eq + 1));
    }
    if (no_progress) interp.run_line("set progress off", {});

    if (!check_paths.empty()) {
        size_t total = 0;
        for (const auto& p : check_paths) {
            const auto msgs = interp.check_file(p);
            for (const auto& m : msgs) err << m << "\n";
            total += msgs.size();
        }
        err << total << " problem" << (total == 1 ? "" : "s") << " found\n";
        return total ? 1 : 0;
    }

    try {
        if (!demo_words.empty()) {
            std::string line;
            for (const auto& w : demo_words) line += (line.empty() ? "" : " ") + w;
            interp.run_line(line, {"<command line>", 1});
        } else if (have_c) {
            // Each statement is a "line" of the -c script, so an error names it: -c:3.
            std::vector<std::string> stmts;
            try {
                stmts = split_statements(command_string);
            } catch (const std::exception& e) {
                throw ScriptError(e.what(), {"-c", 1}, command_string);
            }
            for (size_t k = 0; k < stmts.size() && !interp.quit_requested(); ++k)
                interp.run_line(stmts[k], {"-c", static_cast<int>(k + 1)});
        } else if (!script.empty() && script != "-") {
            interp.run_file(script);
        } else if (dashboard) {
            return finish(session, interp, err, run_dashboard(interp, err));
        } else if (tty_in && script.empty()) {
            interp.on_dashboard = [&] { run_dashboard(interp, err); };
            return finish(session, interp, err, run_repl(interp, out, err));
        } else {
            std::ostringstream ss;
            ss << std::cin.rdbuf();
            interp.run_text(ss.str(), "<stdin>");
        }
    } catch (const ScriptError& e) {
        err << e.what() << "\n";
        return finish(session, interp, err, 1);
    } catch (const std::exception& e) {
        err << "jamscope: " << e.what() << "\n";
        return finish(session, interp, err, 1);
    }
    return finish(session, interp, err, 0);
}

}  // namespace jam::tui
