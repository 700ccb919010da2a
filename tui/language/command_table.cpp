// Lookups, usage lines, help text and the Markdown reference, all derived from the tables in
// tui/commands/ (registry.cpp, parameters.cpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/errors.hpp"
#include "tui/language/parser.hpp"
#include "tui/language/command_table.hpp"

namespace jam::tui {

const char* to_string(ValueType t) {
    switch (t) {
        case ValueType::Double: return "number";
        case ValueType::Int: return "integer";
        case ValueType::String: return "text";
        case ValueType::Path: return "path";
        case ValueType::Enum: return "choice";
        case ValueType::Bool: return "on|off";
    }
    return "?";
}

namespace {

std::string format_bound(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

std::string placeholder(const ValueSpec& v) {
    if (v.type == ValueType::Enum && !v.choices.empty()) {
        std::string s;
        for (size_t i = 0; i < v.choices.size(); ++i) s += (i ? "|" : "") + v.choices[i];
        return s;
    }
    switch (v.type) {
        case ValueType::Double: return "X";
        case ValueType::Int: return "N";
        case ValueType::Path: return "FILE";
        case ValueType::Bool: return "on|off";
        default: return "TEXT";
    }
}

std::string key_line(const ValueSpec& k) {
    std::ostringstream os;
    os << k.name << "=" << placeholder(k) << "  (" << to_string(k.type);
    const std::string r = k.range_text();
    if (!r.empty()) os << ", " << r;
    if (!k.default_text.empty()) os << ", default " << k.default_text;
    if (k.required) os << ", required";
    os << ")";
    return os.str();
}

std::string command_help(const CommandSpec& c) {
    std::ostringstream os;
    os << "usage: " << c.usage() << "\n  " << c.summary << "\n";
    if (!c.aliases.empty()) {
        os << "  aliases:";
        for (const auto& a : c.aliases) os << " " << a;
        os << "\n";
    }
    if (!c.details.empty()) os << "\n  " << c.details << "\n";
    if (!c.args.empty()) {
        os << "arguments:\n";
        for (const ValueSpec& a : c.args) {
            os << "  " << a.name << "  " << a.doc;
            if (!a.choices.empty() && a.type != ValueType::Enum) {
                os << " (or";
                for (const auto& w : a.choices) os << " " << w;
                os << ")";
            }
            os << "\n";
        }
    }
    if (!c.keys.empty()) {
        os << "keys:\n";
        for (const ValueSpec& k : c.keys) os << "  " << key_line(k) << "\n      " << k.doc << "\n";
    }
    if (!c.flags.empty()) {
        os << "flags:\n";
        for (const FlagSpec& f : c.flags) os << "  --" << f.name << "  " << f.doc << "\n";
    }
    if (!c.example.empty()) os << "example:\n  " << c.example << "\n";
    return os.str();
}

}  // namespace

std::string ValueSpec::range_text() const {
    const bool lo = std::isfinite(min), hi = std::isfinite(max);
    if (lo && hi) return (min_open ? "(" : "[") + format_bound(min) + ", " + format_bound(max) + "]";
    if (lo) return (min_open ? "> " : ">= ") + format_bound(min);
    if (hi) return "<= " + format_bound(max);
    return "";
}

namespace {
// The form the first argument's word picks (the argument's default when it is absent).
const CommandSpec::Form* form_of(const CommandSpec& s, const Command& c) {
    if (s.forms.empty()) return nullptr;
    const std::string& w = c.args.empty() ? s.args.at(0).default_text : c.args[0].text;
    for (const CommandSpec::Form& f : s.forms)
        if (f.word == w) return &f;
    JAM_ASSERT(false, "CommandSpec::forms: every choice of the first argument needs its form");
    return nullptr;
}
}  // namespace

CommandExecutor CommandSpec::executor(const Command& c) const {
    const Form* f = form_of(*this, c);
    return f ? f->run : run;
}

BuiltinExecutor CommandSpec::builtin_executor(const Command& c) const {
    const Form* f = form_of(*this, c);
    return f ? f->builtin : builtin;
}

std::string CommandSpec::first_word() const { return name.substr(0, name.find(' ')); }

std::string CommandSpec::sub_word() const {
    const auto sp = name.find(' ');
    return sp == std::string::npos ? "" : name.substr(sp + 1);
}

const ValueSpec* CommandSpec::find_key(const std::string& exact) const {
    for (const ValueSpec& k : keys)
        if (k.name == exact) return &k;
    return nullptr;
}

std::string CommandSpec::usage() const {
    std::ostringstream os;
    os << name;
    for (const ValueSpec& a : args) {
        std::string w = a.name;
        if (!a.choices.empty() && a.type != ValueType::Enum) {
            for (const auto& c : a.choices) w += "|" + c;
        } else if (a.type == ValueType::Enum && !a.choices.empty() && a.choices.size() <= 6) {
            w = placeholder(a);
        }
        if (a.rest) w += "...";
        os << " " << (a.required ? w : "[" + w + "]");
    }
    for (const ValueSpec& k : keys) {
        const std::string kv = k.name + "=" + placeholder(k);
        os << " " << (k.required ? kv : "[" + kv + "]");
    }
    for (const FlagSpec& f : flags) os << " [--" << f.name << "]";
    return os.str();
}

const CommandSpec* find_command(const std::string& name) {
    for (const CommandSpec& c : command_table())
        if (c.name == name) return &c;
    return nullptr;
}

int edit_distance(const std::string& a, const std::string& b) {
    std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = static_cast<int>(i);
        for (size_t j = 1; j <= b.size(); ++j) {
            const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    int best_d = 1 << 30;
    for (const auto& c : candidates) {
        const int d = edit_distance(word, c);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    // Accept up to a third of the word's length (at least 2 edits): "shaer" -> "shear",
    // but not "x" -> "jam".
    const int limit = std::max(2, static_cast<int>(word.size()) / 3);
    if (best_d > limit || best_d >= static_cast<int>(std::max(word.size(), best.size())))
        return "";
    return best;
}

namespace {

// How a long command is paused, resumed and stopped, mode by mode (help and docs/console.md).
const char* const kJobControl =
    "Pausing and stopping a long command (within a second; files being written stay valid):\n"
    "- console: while it runs, type `pause`, `resume`, `stop`, `show` or `status` and Enter\n"
    "  (the typed line shows after the progress line; other commands are refused until it\n"
    "  ends); Ctrl-C stops it. A line ending in `&` runs in the background: the prompt stays,\n"
    "  the same words act on it, and `wait` waits for it.\n"
    "- dashboard: commands run in the background; type the same words. Ctrl-C stops the\n"
    "  running command, and with nothing running leaves the dashboard.\n"
    "- scripts, `-c` and stdin: Ctrl-C stops the running command and the script ends there\n"
    "  (exit 130).\n"
    "- every mode: SIGTERM or SIGHUP stop the running command and end jamscope (exit 143 or\n"
    "  129).\n";

}  // namespace

std::string help_text(const std::string& topic_in) {
    std::string topic = topic_in;
    while (!topic.empty() && topic.back() == ' ') topic.pop_back();
    std::ostringstream os;
    if (topic.empty()) {
        os << "jamscope commands (help COMMAND for keys; any unambiguous prefix works):\n";
        for (const CommandSpec& c : command_table()) {
            std::string n = c.name;
            n.resize(std::max<size_t>(n.size(), 18), ' ');
            os << "  " << n << c.summary << "\n";
        }
        os << "Variables: NAME = VALUE or set var NAME VALUE, used as ${NAME}. "
              "Comments start with #.\n\n"
           << kJobControl;
        return os.str();
    }
    if (const CommandSpec* c = find_command(topic)) return command_help(*c);
    for (const ValueSpec& p : parameter_table())
        if (p.name == topic) return "parameter " + key_line(p) + "\n  " + p.doc + "\n";
    // Resolve prefixes and aliases through the parser's rules: "help sh" -> shear or show?
    std::vector<std::string> words;
    std::istringstream is(topic);
    for (std::string w; is >> w;) words.push_back(w);
    if (words.empty()) return help_text("");  // only whitespace (found by the fuzzer: "\r")
    std::vector<std::string> firsts, exact_group;
    for (const CommandSpec& c : command_table()) {
        const std::string f = c.first_word();
        if (std::find(firsts.begin(), firsts.end(), f) == firsts.end()) firsts.push_back(f);
        for (const auto& a : c.aliases)
            if (a == words[0]) words[0] = f;
    }
    std::vector<std::string> matches;
    for (const auto& f : firsts)
        if (f == words[0]) matches = {f};
    if (matches.empty())
        for (const auto& f : firsts)
            if (f.rfind(words[0], 0) == 0) matches.push_back(f);
    if (matches.size() > 1) {
        std::string m = "help: ambiguous topic '" + words[0] + "': ";
        for (size_t i = 0; i < matches.size(); ++i) m += (i ? ", " : "") + matches[i];
        throw ParseError(m);
    }
    if (matches.empty()) {
        std::vector<std::string> all = firsts;
        for (const ValueSpec& p : parameter_table()) all.push_back(p.name);
        const std::string s = closest(words[0], all);
        throw ParseError("help: no command or parameter '" + words[0] + "'" +
                         (s.empty() ? "" : " (did you mean '" + s + "'?)"));
    }
    const std::string group = matches[0];
    if (words.size() > 1) {
        for (const CommandSpec& c : command_table())
            if (c.first_word() == group && !c.sub_word().empty() &&
                c.sub_word().rfind(words[1], 0) == 0)
                return command_help(c);
    }
    for (const CommandSpec& c : command_table())
        if (c.first_word() == group) os << command_help(c) << "\n";
    return os.str();
}

std::string reference_markdown() {
    std::ostringstream os;
    os << "# jamscope console reference\n\n"
          "<!-- Generated by `jamscope --reference-markdown` from tui/commands/; "
          "a test checks it is current. -->\n\n"
          "One command per line; `#` starts a comment; `;` separates commands on one line. "
          "Command words,\nkeys, flags and choices may be shortened to any unambiguous prefix. "
          "Variables: `NAME = VALUE`\nor `set var NAME VALUE`, expanded as `${NAME}`. "
          "Quote words with spaces: `\"my file.h5\"`.\n\n"
          "Modes: `jamscope SCRIPT` (stops at the first error, exit code 1, message "
          "`file:line: command: problem`),\n`jamscope -c \"cmd; cmd\"`, a script on stdin, "
          "`jamscope --check SCRIPT` (parse only, every mistake\nreported), the interactive "
          "REPL (`jamscope`), and the dashboard (`jamscope --dashboard`).\n\n"
          "Long commands (marked *worker*) run on the engine thread.\n\n" << kJobControl << "\n";
    os << "## Commands\n\n";
    for (const CommandSpec& c : command_table()) {
        os << "### " << c.name << (c.long_running ? " *(worker)*" : "") << "\n\n"
           << c.summary << ".\n\n```\n" << c.usage() << "\n```\n\n";
        if (!c.aliases.empty()) {
            os << "Aliases:";
            for (const auto& a : c.aliases) os << " `" << a << "`";
            os << "\n\n";
        }
        if (!c.details.empty()) os << c.details << "\n\n";
        if (!c.args.empty() || !c.keys.empty() || !c.flags.empty()) {
            os << "| name | type | default | range | meaning |\n|---|---|---|---|---|\n";
            for (const ValueSpec& a : c.args) {
                std::string doc = a.doc;
                if (!a.choices.empty()) {
                    doc += " (";
                    for (size_t i = 0; i < a.choices.size(); ++i)
                        doc += (i ? ", " : "") + a.choices[i];
                    doc += ")";
                }
                os << "| " << a.name << " | " << to_string(a.type) << " | "
                   << (a.default_text.empty() ? "" : "`" + a.default_text + "`") << " | "
                   << (a.required ? "required" : "optional") << " | " << doc << " |\n";
            }
            for (const ValueSpec& k : c.keys) {
                std::string doc = k.doc;
                if (k.type == ValueType::Enum) {
                    doc += " (";
                    for (size_t i = 0; i < k.choices.size(); ++i)
                        doc += (i ? ", " : "") + k.choices[i];
                    doc += ")";
                }
                os << "| `" << k.name << "=` | " << to_string(k.type) << " | "
                   << (k.default_text.empty() ? "" : "`" + k.default_text + "`") << " | "
                   << k.range_text() << (k.required ? " required" : "") << " | " << doc
                   << " |\n";
            }
            for (const FlagSpec& f : c.flags)
                os << "| `--" << f.name << "` | flag | | | " << f.doc << " |\n";
            os << "\n";
        }
        if (!c.example.empty()) os << "Example: `" << c.example << "`\n\n";
    }
    os << "## Parameters (`set NAME VALUE`, `show params`)\n\n"
          "| name | type | default | range | meaning |\n|---|---|---|---|---|\n";
    for (const ValueSpec& p : parameter_table()) {
        std::string doc = p.doc;
        if (p.type == ValueType::Enum) {
            doc += " (";
            for (size_t i = 0; i < p.choices.size(); ++i) doc += (i ? ", " : "") + p.choices[i];
            doc += ")";
        }
        os << "| " << p.name << " | " << to_string(p.type) << " | `" << p.default_text << "` | "
           << p.range_text() << " | " << doc << " |\n";
    }
    return os.str();
}

}  // namespace jam::tui
