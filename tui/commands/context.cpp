#include "tui/commands/context.hpp"

#include <filesystem>

#include "engine/errors.hpp"
#include "tui/session/session.hpp"

namespace jam::tui {

void CommandContext::run(const Command& c) {
    JAM_ASSERT(c.spec != nullptr, "CommandContext::run: a Command comes from parse_statement");
    const CommandExecutor executor = c.spec->executor(c);
    JAM_ASSERT(executor != nullptr, "CommandContext::run: a command with an executor");
    executor(*this, c);
}

void check_writable(const CommandContext& ctx, const std::string& path, bool force,
                    const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec))  // --force could not replace it either
        throw InputError(what + ": '" + path + "' is a directory; give a file name");
    if (fs::exists(path, ec) && !force && !ctx.params().overwrite)
        throw InputError(what + ": '" + path +
                         "' exists (add --force, or `set overwrite on`, to replace it)");
    const fs::path dir = fs::path(path).parent_path();
    if (!dir.empty() && !fs::is_directory(dir, ec))
        throw InputError(what + ": " +
                         (fs::exists(dir, ec) ? "'" + dir.string() + "' is a file, not a directory"
                                              : "directory '" + dir.string() + "' does not exist"));
}

}  // namespace jam::tui
