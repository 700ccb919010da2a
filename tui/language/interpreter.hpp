// Interpreter: the language around the session. Reads lines (from a file, a -c string, stdin,
// the REPL or the dashboard), keeps the variables, handles include/help/echo/check/demo, and
// hands every other command to the Session. Errors carry "file:line: " and the statement.
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tui/language/parser.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

struct SourceLocation {
    std::string file = "<input>";
    int line = 0;
};

// A failed statement, with its location. what() is the full message:
//   "run.jam:12: shear: key 'to' expects a number, got 'abc'\n    shear to=abc"
class ScriptError : public std::runtime_error {
public:
    ScriptError(const std::string& msg, SourceLocation where, std::string statement);
    const SourceLocation& where() const { return where_; }
    const std::string& reason() const { return reason_; }

private:
    SourceLocation where_;
    std::string reason_;
};

// Semantic checks that need no state (shear needs to= or cyclic, ...): the command table entry's
// `check`; used by check and before executing. Empty: fine.
std::vector<std::string> static_problems(const Command& c);

class Interpreter {
public:
    Interpreter(Session& session, std::ostream& out);

    // Runs one line (several ';'-separated statements). Throws ScriptError on the first error.
    void run_line(const std::string& line, const SourceLocation& where);
    // Runs a whole script; stops at the first error (throws ScriptError).
    void run_file(const std::string& path);
    void run_text(const std::string& text, const std::string& name);
    // Parses a script (and its includes) without running it: one message per mistake.
    std::vector<std::string> check_file(const std::string& path);
    std::vector<std::string> check_text(const std::string& text, const std::string& name);

    bool quit_requested() const { return quit_; }
    const Variables& variables() const { return vars_; }
    void set_variable(const std::string& k, const std::string& v) { vars_[k] = v; }
    // Set by the app: what `dashboard` does (empty: the command reports it is unavailable).
    std::function<void()> on_dashboard;
    Session& session() { return session_; }

    // Builtins: the executors of the language's commands (CommandSpec::builtin; their entries
    // are tui/commands/language.cpp).
    void run_set_var(const Command& c, const SourceLocation& where);
    static void check_set_var(const Command& c, std::vector<std::string>& p);
    void run_echo(const Command& c, const SourceLocation& where);
    void run_help(const Command& c, const SourceLocation& where);
    void run_show_vars(const Command& c, const SourceLocation& where);  // `show vars`
    void run_include(const Command& c, const SourceLocation& where);
    void run_check(const Command& c, const SourceLocation& where);
    void run_demo(const Command& c, const SourceLocation& where);
    void run_dashboard(const Command& c, const SourceLocation& where);
    void run_quit(const Command& c, const SourceLocation& where);

private:
    void run_statement(const Statement& st, const SourceLocation& where);
    void check_lines(const std::string& text, const std::string& name, Variables& vars,
                     std::vector<std::string>& out, int depth);
    Variables visible_variables() const;  // vars_ + the session's results
    std::string resolve_include(const std::string& path, const SourceLocation& where) const;

    Session& session_;
    std::ostream& out_;
    Variables vars_;
    bool quit_ = false;
    int include_depth_ = 0;
    std::string script_log_;  // every statement run, for run-file metadata
};

}  // namespace jam::tui
