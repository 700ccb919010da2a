// The language's own commands (variables, include, check, echo, help, demo, dashboard): table
// entries whose executors are the interpreter's (interpreter.cpp).
#include "tui/commands/keys.hpp"
#include "tui/language/interpreter.hpp"

namespace jam::tui {

using namespace keys;

// Table entries use designated initialisers that leave most members at their in-class
// defaults on purpose; GCC's -Wextra would flag every entry.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
using T = ValueType;

CommandSpec set_var_command() {
    return {.name = "set var",
            .summary = "define a variable, used as ${NAME} (also: NAME = VALUE)",
            .args = {required(word("NAME", T::String, "", "variable name")),
                     rest(required(word("VALUE", T::String, "", "text (rest of line)")))},
            .example = "set var phimax 1.2",
            .builtin = &Interpreter::run_set_var,
            .check = &Interpreter::check_set_var};
}

CommandSpec include_command() {
    return {.name = "include",
            .summary = "run the commands of another script",
            .args = {file_arg("script")},
            .builtin = &Interpreter::run_include};
}

CommandSpec check_command() {
    return {.name = "check",
            .summary = "parse a script without running it; one message per mistake",
            .args = {file_arg("script")},
            .builtin = &Interpreter::run_check};
}

CommandSpec echo_command() {
    return {.name = "echo",
            .summary = "print text (after ${VAR} expansion)",
            .args = {rest(word("TEXT", T::String, "", "words to print"))},
            .builtin = &Interpreter::run_echo};
}

CommandSpec help_command() {
    return {.name = "help",
            .summary = "list commands, or explain one command and its keys",
            .args = {rest(word("COMMAND", T::String, "", "command or parameter name"))},
            .builtin = &Interpreter::run_help};
}

CommandSpec demo_command() {
    return {.name = "demo",
            .summary = "run a demo (default: shear_jamming) into ./jamscope-demo/",
            .args = {word("NAME", T::Enum, "shear_jamming", "which demo",
                          {"shear_jamming", "shear_melting", "teaching", "quick"})},
            .keys = {word("out", T::Path, "jamscope-demo", "output directory"),
                     integer("n", "", "override the number of disks", 16, 1e6)},
            .builtin = &Interpreter::run_demo};
}

CommandSpec dashboard_command() {
    return {.name = "dashboard",
            .summary = "open the full-screen dashboard (interactive only)",
            .builtin = &Interpreter::run_dashboard};
}

}  // namespace jam::tui
