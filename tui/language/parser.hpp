// The command language, as a pure parser: a line of text -> typed Commands, or a ParseError with
// a precise message. No state beyond the variables passed in; nothing is executed here.
//
// Grammar (one command per line; `;` separates several on one line):
//   line     := [statement (';' statement)*] ['#' comment]
//   statement:= NAME '=' VALUE...                  (variable assignment)
//              | command word* (key=value | --flag | word)*
// Words may be quoted ("a b" or 'a b'); ${NAME} expands a variable anywhere outside single quotes.
// Command words, sub-command words, keys, flags and enum values may be abbreviated to any
// unambiguous prefix.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "tui/language/command_table.hpp"

namespace jam::tui {

class ParseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A parsed, typed value. `text` is what was given (or the default); number/integer/boolean hold
// the converted form for the matching type.
struct Value {
    ValueType type = ValueType::String;
    std::string text;
    double number = 0;
    long long integer = 0;
    bool boolean = false;
    bool given = false;  // false: filled from the table's default
};

struct Command {
    const CommandSpec* spec = nullptr;
    std::string name;                      // canonical, e.g. "inspect particle"
    std::vector<Value> args;               // positional, in the spec's order (absent ones omitted)
    std::map<std::string, Value> options;  // every key given or with a default
    std::set<std::string> flags;           // canonical flag names given
    std::string text;                      // the statement as written (after expansion)

    bool has(const std::string& key) const { return options.count(key) != 0; }
    bool given(const std::string& key) const;
    bool flag(const std::string& f) const { return flags.count(f) != 0; }
    // Typed access to an option; throws ParseError naming the command if absent.
    double number(const std::string& key) const;
    long long integer(const std::string& key) const;
    const std::string& str(const std::string& key) const;
    bool boolean(const std::string& key) const;
};

// A statement that is a variable assignment rather than a command.
struct Assignment {
    std::string name, value;
};

struct Statement {
    bool is_assignment = false;
    Assignment assignment;
    Command command;
};

using Variables = std::map<std::string, std::string>;

// Expands ${NAME} (outside single quotes and comments). Throws ParseError for an undefined name
// (suggesting the closest defined one) or an unterminated ${.
std::string expand_variables(const std::string& line, const Variables& vars);

// The words of v separated by sep.
std::string join(const std::vector<std::string>& v, const std::string& sep = ", ");

// Splits a line into statements at ';' (outside quotes), dropping the '#' comment. Empty
// statements are skipped.
std::vector<std::string> split_statements(const std::string& line);

// One word of a statement, quotes removed.
struct Token {
    std::string text;
    bool quoted = false;  // started with a quote: never a key=value, a --flag or an assignment
    size_t eq = std::string::npos;  // position in `text` of the first '=' outside quotes
    size_t column = 0;    // 1-based column in the statement
};

// Tokenises one statement at whitespace. Throws ParseError for an unterminated quote.
std::vector<Token> tokenize(const std::string& statement);

// Parses one statement (already expanded) against the command table.
Statement parse_statement(const std::string& statement);

// split + expand (statement by statement, so an assignment is visible later on the line) +
// parse: the whole pipeline for a line.
std::vector<Statement> parse_line(const std::string& line, const Variables& vars);

// Converts text to a typed value under `spec` (range-checked). `what` names the context for the
// message ("shear: key 'to'").
Value convert_value(const ValueSpec& spec, const std::string& text, const std::string& what);

// Tab completion for the last (possibly empty) word of `line_prefix`: the candidate words
// (whole words, e.g. "dgamma=" or "--json"), and whether file names fit there too.
struct Completion {
    std::vector<std::string> words;
    bool files = false;
};
Completion complete(const std::string& line_prefix);

bool is_identifier(const std::string& s);

}  // namespace jam::tui
