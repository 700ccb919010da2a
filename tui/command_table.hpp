// The one table of console commands. Help, tab completion, validation and docs/console.md are
// all generated from it, so a key documented is a key accepted and vice versa.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace jam::tui {

enum class ValueType { Double, Int, String, Path, Enum, Bool };
const char* to_string(ValueType t);

// A key (key=value option) or a positional argument of a command.
struct ValueSpec {
    std::string name;
    ValueType type = ValueType::String;
    std::string default_text;  // empty: no default (the value is absent unless given)
    std::string doc;           // one line; units where they apply
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false;     // true: value must be > min (not >=)
    bool required = false;
    // Enum: the accepted words. Positional arguments of other types: literal words accepted in
    // place of a value (frame next|prev, record stop); matched exactly for paths, by prefix
    // otherwise.
    std::vector<std::string> choices;
    bool rest = false;         // positional only: takes every remaining word (echo, sweep lists)

    // Human-readable range, e.g. "> 0", "[0, 1]" ("" if unbounded).
    std::string range_text() const;
};

struct FlagSpec {
    std::string name;  // without the leading "--"
    std::string doc;
};

struct CommandSpec {
    std::string name;                  // one or two words: "shear", "packing random"
    std::vector<std::string> aliases;  // alternative first words ("exit" for "quit")
    std::string summary;
    std::vector<ValueSpec> args;       // positional, in order
    std::vector<ValueSpec> keys;       // key=value options
    std::vector<FlagSpec> flags;       // --flags
    bool long_running = false;         // runs on the engine worker thread (pause/resume/stop)
    std::string details;               // extra help text (may span lines)
    std::string example;               // one example line

    std::string first_word() const;
    std::string sub_word() const;      // "" for one-word commands
    const ValueSpec* find_key(const std::string& exact) const;
    std::string usage() const;         // "shear to=GAMMA [dgamma=X] ... [--json]"
};

// Every command, in the order help lists them.
const std::vector<CommandSpec>& command_table();

// Session parameters (`set NAME VALUE`, `show params`), with the same spec type as keys.
const std::vector<ValueSpec>& parameter_table();

// Lookup by canonical name ("inspect particle"), nullptr if none.
const CommandSpec* find_command(const std::string& name);

// Help text for everything (topic empty) or one command / group / parameter.
// Throws ParseError (command.hpp) for an unknown topic, with a suggestion.
std::string help_text(const std::string& topic);

// The whole command reference as Markdown (docs/console.md is this output).
std::string reference_markdown();

// Edit distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);
// The closest candidate within a sensible distance, or "".
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace jam::tui
