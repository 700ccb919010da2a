// The one table of console commands. Help, tab completion, validation, value checks, execution
// and docs/console.md all come from it, so a key documented is a key accepted and vice versa,
// and a command is one entry: its keys, its checks and its executor. The entries live in the
// files of their groups (tui/commands/*.cpp), beside their executors; tui/commands/registry.cpp
// lists them in order.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "engine/keys.hpp"

namespace jam::tui {

class CommandContext;
class Interpreter;
struct Command;
struct Value;
struct SourceLocation;
struct SessionParams;

// Runs a command against the console's state, jobs and outputs (tui/commands/context.hpp).
using CommandExecutor = void (*)(CommandContext&, const Command&);
// Runs a command of the language (variables, include, help, ...); the interpreter's own.
using BuiltinExecutor = void (Interpreter::*)(const Command&, const SourceLocation&);
// Value checks that need no state: appends every problem (without the command name) to
// `problems`. Run before executing and by `check` / `--check`, which executes nothing.
using CommandCheck = void (*)(const Command&, std::vector<std::string>& problems);

// The engine's key types (engine/keys.hpp): a command's keys are the engine's entries where
// the engine has them.
using ValueType = KeyType;
const char* to_string(ValueType t);

// A key (key=value option) or a positional argument of a command: the engine's KeySpec (name,
// type, default, doc, range, required, choices), where for positional arguments of types other
// than Enum the choices are literal words accepted in place of a value (frame next|prev,
// record stop; matched exactly for paths, by prefix otherwise).
struct ValueSpec : KeySpec {
    bool rest = false;  // positional only: takes every remaining word (echo, sweep lists)

    ValueSpec() = default;
    ValueSpec(KeySpec k) : KeySpec(std::move(k)) {}  // NOLINT: an engine entry is a key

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

    // Execution. The interpreter runs `builtin` if there is one, else hands the command to
    // Session::execute, which runs `run`. A builtin may hand on to `run` itself (quit: the
    // session stops its job, the interpreter stops reading).
    CommandExecutor run = nullptr;
    BuiltinExecutor builtin = nullptr;
    bool while_busy = false;           // runs while a job runs (job control, show, status)
    CommandCheck check = nullptr;      // value checks, nullptr: none beyond the keys' ranges
    std::vector<std::string> results;  // script variables it defines (${phi_j0}, ...)
    // Forms chosen by the first argument's word, each with its own executor (show state|params|
    // ...); an absent argument is its default word. Empty: `run` / `builtin` above.
    struct Form {
        std::string word;
        CommandExecutor run = nullptr;
        BuiltinExecutor builtin = nullptr;
    };
    std::vector<Form> forms;

    // The executors for `c`: its form's, or the entry's own.
    CommandExecutor executor(const Command& c) const;
    BuiltinExecutor builtin_executor(const Command& c) const;

    std::string first_word() const;
    std::string sub_word() const;      // "" for one-word commands
    const ValueSpec* find_key(const std::string& exact) const;
    std::string usage() const;         // "shear to=GAMMA [dgamma=X] ... [--json]"
};

// Every command, in the order help lists them (tui/commands/registry.cpp).
const std::vector<CommandSpec>& command_table();

// A session parameter (`set NAME VALUE`, `show params`): the same spec as a key, with how it is
// stored in and read back from SessionParams (tui/session/session.hpp). The table is
// tui/commands/parameters.cpp.
struct ParameterSpec : ValueSpec {
    void (*assign)(SessionParams&, const Value&) = nullptr;
    std::string (*show)(const SessionParams&) = nullptr;
    bool energy_model = false;  // part of the energy model: the state is measured again
    // A physics setting changes a protocol's result (pair potential, minimiser): checkpoints
    // keep it as the number "setting.NAME", run files in their metadata, and a continued run
    // adopts it. A number is kept as `exact` reads it, a word as its index in `codes` (append
    // only: old checkpoints keep their indices).
    double (*exact)(const SessionParams&) = nullptr;
    std::vector<std::string> codes;

    bool physics() const { return exact != nullptr || !codes.empty(); }
    // Its value as a checkpoint stores it (a word not in `codes`: -1).
    double number(const SessionParams& s) const;
    // A stored value as `set NAME VALUE` takes it ("?" for an unknown code), and assigned.
    std::string text(double v) const;
    void set_number(SessionParams& s, double v) const;  // InputError for an unknown code
};
const std::vector<ParameterSpec>& parameter_table();

// Names of the script variables that commands define (every entry's `results`, once each).
const std::vector<std::string>& result_variable_names();

// Lookup by canonical name ("inspect particle"), nullptr if none.
const CommandSpec* find_command(const std::string& name);

// Help text for everything (topic empty) or one command / group / parameter.
// Throws ParseError (parser.hpp) for an unknown topic, with a suggestion.
std::string help_text(const std::string& topic);

// The whole command reference as Markdown (docs/console.md is this output).
std::string reference_markdown();

// Edit distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);
// The closest candidate within a sensible distance, or "".
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace jam::tui
