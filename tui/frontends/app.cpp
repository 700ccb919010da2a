#include "tui/frontends/app.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tui/frontends/dashboard.hpp"
#include "tui/language/interpreter.hpp"
#include "tui/frontends/repl.hpp"
#include "tui/session/signals.hpp"

namespace jam::tui {

namespace {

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
    if (const int sig = termination_signal()) return 128 + sig;  // SIGTERM, SIGHUP: 143, 129
    if (interrupt_count() > 0 && code != 0) return 130;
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
    session.set_progress_tty(tty_err, [] {
        winsize ws{};
        return ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 ? static_cast<int>(ws.ws_col) : 0;
    });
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
            // Full screen needs a terminal on both ends: from a script, a pipe or cron it
            // would wait for keys that never come.
            if (!tty_in || !isatty(STDOUT_FILENO)) {
                err << "jamscope: --dashboard needs an interactive terminal (standard input "
                       "and output are not terminals here); use a script, -c or piped "
                       "commands instead\n";
                return finish(session, interp, err, 2);
            }
            return finish(session, interp, err, run_dashboard(interp, err));
        } else if (tty_in && script.empty()) {
            if (isatty(STDOUT_FILENO)) interp.on_dashboard = [&] { run_dashboard(interp, err); };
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
