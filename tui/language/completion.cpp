// Tab completion from the command table: command words, sub-commands, keys (as "key="), enum
// values after "key=", flags, and whether a file name fits the current position.
#include <algorithm>

#include "tui/language/parser.hpp"

namespace jam::tui {

namespace {

void add_matching(std::vector<std::string>& out, const std::string& prefix, const std::string& w) {
    if (w.rfind(prefix, 0) == 0 && std::find(out.begin(), out.end(), w) == out.end())
        out.push_back(w);
}

}  // namespace

Completion complete(const std::string& line_prefix) {
    Completion c;
    // Only the statement being typed matters.
    const size_t semi = line_prefix.rfind(';');
    const std::string stmt = semi == std::string::npos ? line_prefix : line_prefix.substr(semi + 1);
    std::vector<Token> toks;
    try {
        toks = tokenize(stmt);
    } catch (const ParseError&) {
        c.files = true;  // inside an open quote: most likely a file name
        return c;
    }
    const bool fresh = stmt.empty() || std::isspace(static_cast<unsigned char>(stmt.back()));
    const std::string word = fresh || toks.empty() ? "" : toks.back().text;
    const size_t index = fresh ? toks.size() : toks.size() - 1;  // which word is being completed

    if (index == 0) {
        for (const CommandSpec& s : command_table()) {
            add_matching(c.words, word, s.first_word());
            for (const auto& a : s.aliases) add_matching(c.words, word, a);
        }
        return c;
    }
    // Resolve the command from the complete words before the current one.
    std::vector<Token> done(toks.begin(), toks.begin() + static_cast<long>(index));
    const CommandSpec* spec = nullptr;
    size_t n_cmd_words = 1;
    std::string group;
    for (const CommandSpec& s : command_table()) {
        if (s.first_word() == done[0].text ||
            std::find(s.aliases.begin(), s.aliases.end(), done[0].text) != s.aliases.end()) {
            group = s.first_word();
            break;
        }
    }
    if (group.empty()) {  // a prefix: let the parser resolve it
        for (const CommandSpec& s : command_table())
            if (s.first_word().rfind(done[0].text, 0) == 0) {
                if (!group.empty() && group != s.first_word()) return c;  // ambiguous
                group = s.first_word();
            }
        if (group.empty()) return c;
    }
    bool has_subs = false;
    for (const CommandSpec& s : command_table()) {
        if (s.first_word() != group) continue;
        if (s.sub_word().empty()) {
            if (!spec) spec = &s;
        } else {
            has_subs = true;
            if (done.size() >= 2 && s.sub_word().rfind(done[1].text, 0) == 0) {
                spec = &s;
                n_cmd_words = 2;
            }
        }
    }
    if (index == 1 && has_subs) {
        for (const CommandSpec& s : command_table())
            if (s.first_word() == group && !s.sub_word().empty())
                add_matching(c.words, word, s.sub_word());
        if (spec && spec->sub_word().empty() && !spec->args.empty())
            for (const auto& ch : spec->args[0].choices) add_matching(c.words, word, ch);
        return c;
    }
    if (!spec) return c;

    const size_t eq = word.find('=');
    if (eq != std::string::npos) {  // key=partial
        const ValueSpec* k = spec->find_key(word.substr(0, eq));
        if (!k) return c;
        const std::string part = word.substr(eq + 1);
        std::vector<std::string> vals = k->choices;
        if (k->type == ValueType::Bool) vals = {"on", "off"};
        for (const auto& v : vals) add_matching(c.words, word, word.substr(0, eq + 1) + v);
        (void)part;
        c.files = k->type == ValueType::Path;
        return c;
    }
    if (word.rfind("--", 0) == 0 || word == "-") {
        for (const FlagSpec& f : spec->flags) add_matching(c.words, word, "--" + f.name);
        return c;
    }
    for (const ValueSpec& k : spec->keys) {
        bool used = false;
        for (const Token& t : done)
            if (t.eq != std::string::npos && t.text.substr(0, t.eq) == k.name) used = true;
        if (!used) add_matching(c.words, word, k.name + "=");
    }
    for (const FlagSpec& f : spec->flags)
        if (!word.empty()) add_matching(c.words, word, "--" + f.name);
    // Which positional argument comes next?
    size_t n_pos = 0;
    for (size_t i = n_cmd_words; i < done.size(); ++i)
        if (done[i].eq == std::string::npos && done[i].text.rfind("--", 0) != 0) ++n_pos;
    if (n_pos < spec->args.size()) {
        const ValueSpec& a = spec->args[n_pos];
        for (const auto& ch : a.choices) add_matching(c.words, word, ch);
        if (a.type == ValueType::Path || a.rest) c.files = true;
    }
    return c;
}

}  // namespace jam::tui
