#include "tui/language/interpreter.hpp"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/errors.hpp"
#include "tui/language/demos.hpp"
#include "tui/outputs/outputs.hpp"
#include "tui/session/signals.hpp"

namespace jam::tui {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxIncludeDepth = 16;

std::string read_file(const std::string& path, const std::string& what) {
    // A directory opens as an empty stream on Linux: without this, `jamscope DIR`, `--check
    // DIR` and `include DIR` ran nothing and succeeded.
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw InputError(what + ": '" + path + "' is a directory, not a script");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(what + ": cannot open '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string location_prefix(const SourceLocation& w) {
    return w.line > 0 ? w.file + ":" + std::to_string(w.line) + ": " : "";
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    size_t b = 0;
    while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
    return s.substr(b);
}

// A message or an echoed statement is cut to a readable length: a 100 kB line is not printed
// back in full (twice).
std::string shorten(const std::string& s, size_t keep = 240) {
    if (s.size() <= keep + 40) return s;
    return s.substr(0, keep) + "... (" + std::to_string(s.size()) + " characters in all)";
}

}  // namespace

ScriptError::ScriptError(const std::string& msg, SourceLocation where, std::string statement)
    : std::runtime_error(location_prefix(where) + shorten(msg, 400) +
                         (statement.empty() ? "" : "\n    " + shorten(trim(statement)))),
      where_(std::move(where)),
      reason_(msg) {}

std::vector<std::string> static_problems(const Command& c) {
    std::vector<std::string> p;
    if (c.spec && c.spec->check) c.spec->check(c, p);
    return p;
}

Interpreter::Interpreter(Session& session, std::ostream& out) : session_(session), out_(out) {}

Variables Interpreter::visible_variables() const {
    Variables v = vars_;
    for (const auto& [k, val] : session_.results()) v.emplace(k, val);  // user's vars win
    return v;
}

void Interpreter::run_line(const std::string& line, const SourceLocation& where) {
    std::vector<std::string> stmts;
    try {
        stmts = split_statements(line);
    } catch (const std::exception& e) {
        throw ScriptError(e.what(), where, line);
    }
    for (const std::string& s : stmts) {
        if (quit_) return;
        if (const int sig = termination_signal())
            throw ScriptError(std::string(sig == SIGHUP ? "SIGHUP" : "SIGTERM") +
                                  " received: jamscope ends here (open files were kept valid)",
                              where, s);
        Statement st;
        std::string expanded;
        try {
            expanded = expand_variables(s, visible_variables());
            st = parse_statement(expanded);
        } catch (const std::exception& e) {
            throw ScriptError(e.what(), where, s);
        }
        try {
            run_statement(st, where);
        } catch (const ScriptError&) {
            throw;  // from an include: already located
        } catch (const std::exception& e) {
            std::string msg = e.what();
            // Engine and storage messages may not say which command failed.
            const std::string name = st.is_assignment ? "" : st.command.name;
            if (!name.empty() && msg.rfind(name.substr(0, name.find(' ')), 0) != 0)
                msg = name + ": " + msg;
            throw ScriptError(msg, where, expanded);
        }
    }
}

void Interpreter::run_statement(const Statement& st, const SourceLocation& where) {
    if (st.is_assignment) {
        vars_[st.assignment.name] = st.assignment.value;
        return;
    }
    const Command& c = st.command;
    script_log_ += c.text + "\n";
    session_.set_script_text(script_log_);
    if (const BuiltinExecutor builtin = c.spec->builtin_executor(c)) {
        throw_if_problems(static_problems(c), c.name);
        (this->*builtin)(c, where);
        return;
    }
    session_.execute(c);  // runs the checks, then the session's executor
    // A foreground job stopped by Ctrl-C ends a script (the REPL, line 0, carries on).
    if (c.spec->long_running && !session_.async() && session_.last_job_stopped() && where.line > 0)
        throw InputError(c.name +
                         ": interrupted; the script stops here (open files were kept "
                         "valid)");
}

void Interpreter::check_set_var(const Command& c, std::vector<std::string>& p) {
    if (!c.args.empty() && !is_identifier(c.args[0].text))
        p.push_back("bad variable name '" + c.args[0].text + "'");
}

void Interpreter::run_set_var(const Command& c, const SourceLocation&) {
    vars_[c.args[0].text] = c.args[1].text;  // check_set_var: a valid name
}

void Interpreter::run_echo(const Command& c, const SourceLocation&) {
    session_.print((c.args.empty() ? std::string() : c.args[0].text) + "\n");
}

void Interpreter::run_help(const Command& c, const SourceLocation&) {
    session_.print(help_text(c.args.empty() ? "" : c.args[0].text));
}

void Interpreter::run_show_vars(const Command&, const SourceLocation&) {
    std::ostringstream os;
    for (const auto& [k, v] : visible_variables()) os << "  " << k << " = " << v << "\n";
    if (vars_.empty() && session_.results().empty()) os << "  (no variables)\n";
    session_.print(os.str());
}

void Interpreter::run_include(const Command& c, const SourceLocation& where) {
    if (include_depth_ >= kMaxIncludeDepth)
        throw InputError("include: nested more than " + std::to_string(kMaxIncludeDepth) +
                         " deep (does a script include itself?)");
    const std::string path = resolve_include(c.args[0].text, where);
    ++include_depth_;
    try {
        run_text(read_file(path, "include"), path);
    } catch (...) {
        --include_depth_;
        throw;
    }
    --include_depth_;
}

void Interpreter::run_check(const Command& c, const SourceLocation&) {
    const auto msgs = check_file(c.args[0].text);
    std::string text;
    for (const auto& m : msgs) text += m + "\n";
    text += c.args[0].text + ": " + std::to_string(msgs.size()) + " problem" +
            (msgs.size() == 1 ? "" : "s") + "\n";
    session_.print(text);
    if (!msgs.empty()) throw InputError("check: " + c.args[0].text + " has mistakes");
}

void Interpreter::run_dashboard(const Command&, const SourceLocation&) {
    if (!on_dashboard) throw InputError("dashboard: needs an interactive terminal");
    on_dashboard();
}

void Interpreter::run_quit(const Command& c, const SourceLocation&) {
    session_.execute(c);
    quit_ = true;
}

std::string Interpreter::resolve_include(const std::string& path,
                                         const SourceLocation& where) const {
    if (fs::path(path).is_absolute() || where.line == 0) return path;
    // Relative to the including script first, then to the working directory.
    const fs::path beside = fs::path(where.file).parent_path() / path;
    std::error_code ec;
    if (fs::exists(beside, ec)) return beside.string();
    return path;
}

void Interpreter::run_file(const std::string& path) {
    std::string text;
    try {
        text = read_file(path, "jamscope");
    } catch (const std::exception& e) {
        throw ScriptError(e.what(), {}, "");
    }
    run_text(text, path);
}

void Interpreter::run_text(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (!quit_ && std::getline(in, line)) run_line(line, {name, ++n});
    // A script's long commands may still run in async mode; batch callers wait.
}

std::vector<std::string> Interpreter::check_file(const std::string& path) {
    std::vector<std::string> out;
    Variables vars = vars_;
    try {
        check_lines(read_file(path, "check"), path, vars, out, 0);
    } catch (const std::exception& e) {
        out.push_back(e.what());
    }
    return out;
}

std::vector<std::string> Interpreter::check_text(const std::string& text, const std::string& name) {
    std::vector<std::string> out;
    Variables vars = vars_;
    check_lines(text, name, vars, out, 0);
    return out;
}

void Interpreter::check_lines(const std::string& text, const std::string& name, Variables& vars,
                              std::vector<std::string>& out, int depth) {
    // Results of commands are not known before running; any number parses.
    for (const auto& r : result_variable_names()) vars.emplace(r, "1");
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        const SourceLocation where{name, ++n};
        std::vector<std::string> stmts;
        try {
            stmts = split_statements(line);
        } catch (const std::exception& e) {
            out.push_back(ScriptError(e.what(), where, line).what());
            continue;
        }
        for (const auto& s : stmts) {
            try {
                const Statement st = parse_statement(expand_variables(s, vars));
                if (st.is_assignment) {
                    vars[st.assignment.name] = st.assignment.value;
                    continue;
                }
                const Command& c = st.command;
                if (c.name == "set var") vars[c.args[0].text] = c.args[1].text;
                for (const auto& p : static_problems(c))
                    out.push_back(ScriptError(c.name + ": " + p, where, s).what());
                if (c.name == "include") {
                    const std::string path = resolve_include(c.args[0].text, where);
                    if (depth >= kMaxIncludeDepth) throw InputError("include: nested too deep");
                    check_lines(read_file(path, "include"), path, vars, out, depth + 1);
                }
                if (c.name == "demo" || c.name == "check") continue;
            } catch (const std::exception& e) {
                out.push_back(ScriptError(e.what(), where, s).what());
            }
        }
    }
}

void Interpreter::run_demo(const Command& c, const SourceLocation&) {
    const std::string name = c.args.empty() ? "shear_jamming" : c.args[0].text;
    const std::string dir = c.str("out");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("demo: cannot create directory '" + dir + "': " + ec.message());
    const std::string script = demo_script(name);
    const bool writes = script.find("${out") != std::string::npos;
    session_.print("demo " + name + ": " + (writes ? "writing into " + dir + "/ (" : "(") +
                   std::to_string(std::count(script.begin(), script.end(), '\n')) +
                   "-line script; `help demo` for options)");
    const Variables saved = vars_;
    vars_["out"] = dir;
    if (c.has("n")) vars_["n"] = std::to_string(c.integer("n"));
    try {
        run_text(script, "demo:" + name);
    } catch (...) {
        vars_ = saved;
        throw;
    }
    vars_ = saved;
}

}  // namespace jam::tui
