// The ordered registry: every console command, in the order help and docs/console.md list them.
// Each name N stands for the entry `CommandSpec N_command()` in the file of its group
// (tui/commands/*.cpp), which holds the command's keys, checks, executor and report together.
// Adding a command: its entry in a group's file, and its name on one line here.
#include <algorithm>

#include "tui/language/command_table.hpp"

// clang-format off
#define JAM_COMMANDS(X)                                                                     \
    /* state */          X(packing) X(load) X(save) X(export)                               \
    /* protocols */      X(minimize) X(set_phi) X(train) X(jam) X(prepare) X(shear) X(phij) \
                         X(modulus) X(sweep)                                                \
    /* reports */        X(show) X(inspect_particle) X(inspect_contact) X(inspect_rattlers) \
                         X(analyze_rigidity) X(analyze_d2min) X(analyze_forces) X(frame)    \
    /* pictures, files */X(render) X(record) X(dump) X(plot)                                \
    /* job control */    X(pause) X(resume) X(stop) X(wait) X(status)                       \
    /* language */       X(set_var) X(set) X(include) X(check) X(echo) X(help) X(demo)      \
                         X(dashboard) X(quit)
// clang-format on

namespace jam::tui {

#define JAM_DECLARE(name) CommandSpec name##_command();
JAM_COMMANDS(JAM_DECLARE)
#undef JAM_DECLARE

const std::vector<CommandSpec>& command_table() {
#define JAM_ENTRY(name) name##_command(),
    static const std::vector<CommandSpec> table = {JAM_COMMANDS(JAM_ENTRY)};
#undef JAM_ENTRY
    return table;
}

const std::vector<std::string>& result_variable_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const CommandSpec& c : command_table())
            for (const std::string& r : c.results)
                if (std::find(v.begin(), v.end(), r) == v.end()) v.push_back(r);
        return v;
    }();
    return names;
}

}  // namespace jam::tui
