// The parser: text -> Statement. Every error message names the command and the offending word.
#include "tui/language/parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

namespace jam::tui {

namespace {

std::string did_you_mean(const std::string& word, const std::vector<std::string>& cands,
                         const std::string& prefix = "") {
    const std::string c = closest(word, cands);
    return c.empty() ? "" : " (did you mean '" + prefix + c + "'?)";
}

// Exact match wins; otherwise every candidate that starts with `word`.
std::vector<std::string> prefix_matches(const std::string& word,
                                        const std::vector<std::string>& cands) {
    for (const auto& c : cands)
        if (c == word) return {c};
    std::vector<std::string> out;
    for (const auto& c : cands)
        if (!word.empty() && c.rfind(word, 0) == 0) out.push_back(c);
    return out;
}

bool parse_double(const std::string& s, double& out) {
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;
    if (b == e) return false;
    const auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

std::vector<std::string> first_words() {
    std::vector<std::string> out;
    for (const CommandSpec& c : command_table()) {
        const std::string f = c.first_word();
        if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    }
    return out;
}

// Alias -> canonical first word.
std::string canonical_first(const std::string& w) {
    for (const CommandSpec& c : command_table())
        for (const auto& a : c.aliases)
            if (a == w) return c.first_word();
    return w;
}

std::vector<std::string> first_words_with_aliases() {
    std::vector<std::string> out = first_words();
    for (const CommandSpec& c : command_table())
        for (const auto& a : c.aliases) out.push_back(a);
    return out;
}

const ValueSpec* find_parameter(const std::string& name) {
    for (const ValueSpec& p : parameter_table())
        if (p.name == name) return &p;
    return nullptr;
}

struct Resolved {
    const CommandSpec* spec = nullptr;
    size_t consumed = 0;  // command words taken from the token list
};

Resolved resolve_command(const std::vector<Token>& toks) {
    const std::string& w0 = toks[0].text;
    const auto m = prefix_matches(w0, first_words_with_aliases());
    std::vector<std::string> firsts;
    for (const auto& x : m) {
        const std::string c = canonical_first(x);
        if (std::find(firsts.begin(), firsts.end(), c) == firsts.end()) firsts.push_back(c);
    }
    if (firsts.empty())
        throw ParseError("unknown command '" + w0 + "'" + did_you_mean(w0, first_words()) +
                         "; type 'help' for the list");
    if (firsts.size() > 1)
        throw ParseError("ambiguous command '" + w0 + "': could be " + join(firsts));
    const std::string group = firsts[0];

    std::vector<const CommandSpec*> subs;
    const CommandSpec* bare = nullptr;
    for (const CommandSpec& c : command_table()) {
        if (c.first_word() != group) continue;
        if (c.sub_word().empty()) bare = &c;
        else subs.push_back(&c);
    }
    if (subs.empty()) return {bare, 1};

    std::vector<std::string> sub_names;
    for (const CommandSpec* s : subs) sub_names.push_back(s->sub_word());
    const bool have_word = toks.size() > 1 && !toks[1].quoted && toks[1].eq == std::string::npos &&
                           toks[1].text.rfind("--", 0) != 0;
    if (!have_word) {
        if (bare) return {bare, 1};
        throw ParseError(group + ": missing sub-command (expected " + join(sub_names, " or ") +
                         ")");
    }
    const std::string& w1 = toks[1].text;
    std::vector<std::string> bare_choices;
    if (bare && !bare->args.empty() && bare->args[0].type == ValueType::Enum)
        bare_choices = bare->args[0].choices;
    std::vector<std::string> all = sub_names;
    all.insert(all.end(), bare_choices.begin(), bare_choices.end());
    const auto hits = prefix_matches(w1, all);
    if (hits.size() > 1)
        throw ParseError(group + ": ambiguous '" + w1 + "': could be " + join(hits));
    if (hits.size() == 1) {
        for (const CommandSpec* s : subs)
            if (s->sub_word() == hits[0]) return {s, 2};
        return {bare, 1};
    }
    if (bare) return {bare, 1};  // the bare form's argument check reports the word
    throw ParseError(group + ": unknown sub-command '" + w1 + "'" + did_you_mean(w1, sub_names) +
                     " (expected " + join(sub_names, " or ") + ")");
}

std::string usage_hint(const CommandSpec& s) { return " (usage: " + s.usage() + ")"; }

Value positional(const CommandSpec& spec, const ValueSpec& a, const std::string& text) {
    const std::string what = spec.name + ": argument " + a.name;
    if (!a.choices.empty() && a.type != ValueType::Enum) {
        // Literal words (frame next, record stop). Paths match exactly: "s.mp4" is a file.
        std::vector<std::string> hits;
        if (a.type == ValueType::Path) {
            if (std::find(a.choices.begin(), a.choices.end(), text) != a.choices.end())
                hits = {text};
        } else {
            hits = prefix_matches(text, a.choices);
        }
        if (hits.size() == 1) {
            Value v;
            v.type = ValueType::String;
            v.text = hits[0];
            v.given = true;
            return v;
        }
        if (a.type == ValueType::Int) {
            long long dummy;
            const auto r = std::from_chars(text.data(), text.data() + text.size(), dummy);
            if (r.ec != std::errc() || r.ptr != text.data() + text.size())
                throw ParseError(what + " expects an integer or " + join(a.choices, "|") +
                                 ", got '" + text + "'" + did_you_mean(text, a.choices));
        }
    }
    return convert_value(a, text, what);
}

}  // namespace

bool is_identifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
        return false;
    return std::all_of(s.begin(), s.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
    });
}

bool Command::given(const std::string& key) const {
    const auto it = options.find(key);
    return it != options.end() && it->second.given;
}

namespace {
const Value& option_or_throw(const Command& c, const std::string& key) {
    const auto it = c.options.find(key);
    if (it == c.options.end()) throw ParseError(c.name + ": key '" + key + "' is required");
    return it->second;
}
}  // namespace

double Command::number(const std::string& key) const {
    const Value& v = option_or_throw(*this, key);
    return v.type == ValueType::Int ? static_cast<double>(v.integer) : v.number;
}
long long Command::integer(const std::string& key) const {
    return option_or_throw(*this, key).integer;
}
const std::string& Command::str(const std::string& key) const {
    return option_or_throw(*this, key).text;
}
bool Command::boolean(const std::string& key) const { return option_or_throw(*this, key).boolean; }

Value convert_value(const ValueSpec& spec, const std::string& text, const std::string& what) {
    Value v;
    v.type = spec.type;
    v.text = text;
    v.given = true;
    if (text.empty()) throw ParseError(what + " needs a value");
    auto check_range = [&](double x) {
        const bool low = spec.min_open ? !(x > spec.min) : x < spec.min;
        if (low || x > spec.max)
            throw ParseError(what + " must be " + spec.range_text() + ", got " + text);
    };
    switch (spec.type) {
        case ValueType::Double:
            if (!parse_double(text, v.number))
                throw ParseError(what + " expects a number, got '" + text + "'");
            check_range(v.number);
            break;
        case ValueType::Int: {
            // Digits are read exactly (seeds beyond 2^53 keep every bit); 1e6 is accepted for
            // an integer key (it is one); 2.5 is not.
            long long exact = 0;
            const auto r = std::from_chars(text.data(), text.data() + text.size(), exact);
            const bool whole = r.ptr == text.data() + text.size();
            if (whole && r.ec == std::errc::result_out_of_range)
                throw ParseError(what + " must be " +
                                 (spec.range_text().empty() ? "a 64-bit integer"
                                                            : spec.range_text()) +
                                 ", got " + text + " (out of range)");
            if (whole && r.ec == std::errc()) {
                check_range(static_cast<double>(exact));
                v.integer = exact;
                v.number = static_cast<double>(exact);
                break;
            }
            double x = 0;
            if (!parse_double(text, x) || x != std::floor(x))
                throw ParseError(what + " expects an integer, got '" + text + "'");
            check_range(x);
            if (std::fabs(x) > 9.2e18)
                throw ParseError(what + " must be a 64-bit integer, got " + text + " (out of range)");
            v.integer = static_cast<long long>(x);
            v.number = x;
            break;
        }
        case ValueType::Bool: {
            static const std::vector<std::string> yes = {"on", "true", "yes", "1"};
            static const std::vector<std::string> no = {"off", "false", "no", "0"};
            if (std::find(yes.begin(), yes.end(), text) != yes.end()) v.boolean = true;
            else if (std::find(no.begin(), no.end(), text) != no.end()) v.boolean = false;
            else throw ParseError(what + " expects on or off, got '" + text + "'");
            break;
        }
        case ValueType::Enum: {
            const auto hits = prefix_matches(text, spec.choices);
            if (hits.size() > 1)
                throw ParseError(what + ": ambiguous '" + text + "': could be " + join(hits));
            if (hits.empty())
                throw ParseError(what + " must be one of " + join(spec.choices) + ", got '" +
                                 text + "'" + did_you_mean(text, spec.choices));
            v.text = hits[0];
            break;
        }
        case ValueType::String:
        case ValueType::Path:
            if (text.find('\0') != std::string::npos)
                throw ParseError(what + " contains a NUL character");
            break;
    }
    return v;
}

std::string expand_variables(const std::string& line, const Variables& vars) {
    std::string out;
    out.reserve(line.size());
    char quote = 0;
    for (size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        const bool dollar = ch == '$' && i + 1 < line.size() && line[i + 1] == '{';
        if (quote == '\'') {  // single quotes: literal
            if (ch == quote) quote = 0;
            out += ch;
            continue;
        }
        if (quote == '"') {  // double quotes: ${...} still expands
            if (ch == quote) quote = 0;
            if (!dollar) {
                out += ch;
                continue;
            }
        } else if (ch == '\'' || ch == '"') {
            quote = ch;
            out += ch;
            continue;
        } else if (ch == '#') {
            out.append(line, i, std::string::npos);  // comment: kept verbatim, dropped later
            break;
        }
        if (dollar) {
            const size_t close = line.find('}', i + 2);
            if (close == std::string::npos)
                throw ParseError("unterminated '${' at column " + std::to_string(i + 1));
            std::string name = line.substr(i + 2, close - i - 2);
            std::optional<std::string> fallback;  // ${NAME:-default}, as in the shell
            if (const auto dash = name.find(":-"); dash != std::string::npos) {
                fallback = name.substr(dash + 2);
                name.resize(dash);
            }
            if (!is_identifier(name))
                throw ParseError("bad variable name '" + name + "' in ${...} at column " +
                                 std::to_string(i + 1));
            const auto it = vars.find(name);
            if (it == vars.end() && fallback) {
                out += *fallback;
                i = close;
                continue;
            }
            if (it == vars.end()) {
                std::vector<std::string> names;
                for (const auto& [k, _] : vars) names.push_back(k);
                throw ParseError("undefined variable '" + name + "'" + did_you_mean(name, names) +
                                 "; define it with " + name + " = VALUE");
            }
            out += it->second;
            i = close;
            continue;
        }
        out += ch;
    }
    return out;
}

std::vector<std::string> split_statements(const std::string& line) {
    std::vector<std::string> out;
    std::string cur;
    char quote = 0;
    auto flush = [&] {
        if (cur.find_first_not_of(" \t\r\n") != std::string::npos) out.push_back(cur);
        cur.clear();
    };
    for (const char ch : line) {
        if (quote) {
            if (ch == quote) quote = 0;
            cur += ch;
        } else if (ch == '"' || ch == '\'') {
            quote = ch;
            cur += ch;
        } else if (ch == '#') {
            break;
        } else if (ch == ';') {
            flush();
        } else {
            cur += ch;
        }
    }
    flush();  // an unterminated quote is reported by tokenize()
    return out;
}

std::vector<Token> tokenize(const std::string& s) {
    std::vector<Token> out;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i >= s.size()) break;
        Token t;
        t.column = i + 1;
        t.quoted = s[i] == '"' || s[i] == '\'';
        char quote = 0;
        size_t quote_col = 0;
        while (i < s.size() && (quote || !std::isspace(static_cast<unsigned char>(s[i])))) {
            const char ch = s[i];
            if (quote) {
                if (ch == quote) quote = 0;
                else t.text += ch;
            } else if (ch == '"' || ch == '\'') {
                quote = ch;
                quote_col = i + 1;
            } else {
                if (ch == '=' && t.eq == std::string::npos) t.eq = t.text.size();
                t.text += ch;
            }
            ++i;
        }
        if (quote)
            throw ParseError(std::string("unterminated ") + (quote == '"' ? "\"" : "'") +
                             " quote starting at column " + std::to_string(quote_col));
        out.push_back(std::move(t));
    }
    return out;
}

Statement parse_statement(const std::string& statement) {
    const std::vector<Token> toks = tokenize(statement);
    if (toks.empty()) throw ParseError("empty statement");
    Statement st;

    // NAME = VALUE, NAME=VALUE, NAME =VALUE
    const Token& t0 = toks[0];
    const bool spaced = toks.size() >= 2 && !toks[1].quoted && toks[1].text.rfind('=', 0) == 0 &&
                        t0.eq == std::string::npos && !t0.quoted;
    if (spaced || (!t0.quoted && t0.eq != std::string::npos && t0.eq > 0)) {
        std::string name, value;
        size_t rest_from;
        if (spaced) {
            name = t0.text;
            value = toks[1].text.substr(1);
            rest_from = 2;
        } else {
            name = t0.text.substr(0, t0.eq);
            value = t0.text.substr(t0.eq + 1);
            rest_from = 1;
        }
        for (size_t k = rest_from; k < toks.size(); ++k)
            value += (value.empty() ? "" : " ") + toks[k].text;
        if (!is_identifier(name))
            throw ParseError("bad variable name '" + name +
                             "' (letters, digits and _, not starting with a digit)");
        st.is_assignment = true;
        st.assignment = {name, value};
        return st;
    }
    if (t0.text.rfind("--", 0) == 0 && !t0.quoted)
        throw ParseError("a line starts with a command, not the flag '" + t0.text + "'");

    const Resolved r = resolve_command(toks);
    const CommandSpec& spec = *r.spec;
    Command& cmd = st.command;
    cmd.spec = &spec;
    cmd.name = spec.name;
    cmd.text = statement;

    std::vector<std::string> key_names, flag_names;
    for (const ValueSpec& k : spec.keys) key_names.push_back(k.name);
    for (const FlagSpec& f : spec.flags) flag_names.push_back(f.name);

    size_t n_pos = 0;
    for (size_t ti = r.consumed; ti < toks.size(); ++ti) {
        const Token& t = toks[ti];
        // The rest of the line belongs to a trailing text argument (echo, help, set var).
        if (n_pos < spec.args.size() && spec.args[n_pos].rest) {
            std::string text;
            for (size_t k = ti; k < toks.size(); ++k) text += (k > ti ? " " : "") + toks[k].text;
            Value v;
            v.type = ValueType::String;
            v.text = text;
            v.given = true;
            cmd.args.push_back(v);
            ++n_pos;
            break;
        }
        if (!t.quoted && t.text.rfind("--", 0) == 0) {
            const std::string f = t.text.substr(2);
            const auto hits = prefix_matches(f, flag_names);
            if (flag_names.empty())
                throw ParseError(spec.name + ": unknown flag '" + t.text +
                                 "' (this command takes no flags)");
            if (hits.size() > 1)
                throw ParseError(spec.name + ": ambiguous flag '" + t.text + "': could be --" +
                                 join(hits, ", --"));
            if (hits.empty())
                throw ParseError(spec.name + ": unknown flag '" + t.text + "'" +
                                 did_you_mean(f, flag_names, "--") + " (flags: --" +
                                 join(flag_names, ", --") + ")");
            cmd.flags.insert(hits[0]);
            continue;
        }
        if (!t.quoted && t.eq != std::string::npos && is_identifier(t.text.substr(0, t.eq))) {
            const std::string k = t.text.substr(0, t.eq);
            const std::string val = t.text.substr(t.eq + 1);
            if (key_names.empty())
                throw ParseError(spec.name + ": unknown key '" + k +
                                 "' (this command takes no keys)");
            const auto hits = prefix_matches(k, key_names);
            if (hits.size() > 1)
                throw ParseError(spec.name + ": ambiguous key '" + k + "': could be " +
                                 join(hits));
            if (hits.empty())
                throw ParseError(spec.name + ": unknown key '" + k + "'" +
                                 did_you_mean(k, key_names) + " (keys: " + join(key_names) + ")");
            const std::string& key = hits[0];
            if (cmd.given(key))
                throw ParseError(spec.name + ": key '" + key + "' given twice");
            cmd.options[key] = convert_value(*spec.find_key(key), val,
                                             spec.name + ": key '" + key + "'");
            continue;
        }
        if (n_pos >= spec.args.size())
            throw ParseError(spec.name + ": unexpected argument '" + t.text + "'" +
                             usage_hint(spec));
        const ValueSpec& a = spec.args[n_pos];
        Value v = positional(spec, a, t.text);
        // `set PARAM VALUE`: the value is checked against the parameter's own spec.
        if (spec.name == "set" && n_pos == 1) {
            const ValueSpec* p = find_parameter(cmd.args[0].text);
            v = convert_value(*p, t.text, "set: parameter '" + p->name + "'");
        }
        cmd.args.push_back(v);
        ++n_pos;
    }
    // Defaults, then required checks.
    for (; n_pos < spec.args.size(); ++n_pos) {
        const ValueSpec& a = spec.args[n_pos];
        if (a.required)
            throw ParseError(spec.name + ": missing argument " + a.name + usage_hint(spec));
        if (a.default_text.empty()) break;
        Value v = convert_value(a, a.default_text, spec.name);
        v.given = false;
        cmd.args.push_back(v);
    }
    for (const ValueSpec& k : spec.keys) {
        if (cmd.given(k.name)) continue;
        if (k.required)
            throw ParseError(spec.name + ": missing key " + k.name + "=" + usage_hint(spec));
        if (k.default_text.empty()) continue;
        Value v = convert_value(k, k.default_text, spec.name + ": default of '" + k.name + "'");
        v.given = false;
        cmd.options[k.name] = v;
    }
    return st;
}

std::vector<Statement> parse_line(const std::string& line, const Variables& vars) {
    std::vector<Statement> out;
    Variables local = vars;  // "a = 1; echo ${a}" works on one line
    for (const std::string& s : split_statements(line)) {
        out.push_back(parse_statement(expand_variables(s, local)));
        if (out.back().is_assignment) local[out.back().assignment.name] = out.back().assignment.value;
    }
    return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

}  // namespace jam::tui
