// Running the jamscope executable from tests: a scratch directory, the command's exit code and
// output, and the JSON reports it printed.
#pragma once

#include <filesystem>
#include <string>

#include "json_reader.hpp"

namespace jam::tui::test {

struct Result {
    int code = -1;
    std::string out, err;
};

// A short tag of this checkout's path: tests of two checkouts run at once on one machine
// never share a directory or a tmux session.
const std::string& checkout_tag();
// A fresh, empty directory `prefix + name + "_" + checkout_tag()` under the system's temporary
// directory (each test file has its own prefix, so parallel tests of different files never
// share one).
std::filesystem::path temp_dir(const std::string& name,
                               const std::string& prefix = "jamscope_batch_");
std::string slurp(const std::filesystem::path& p);
// Runs `args` (a shell fragment) after the jamscope path, in `dir`, with stdin_text as input.
Result jamscope(const std::string& args, const std::filesystem::path& dir,
                const std::string& stdin_text = "");
// The last line of `text` that starts with '{', parsed.
Json last_json(const std::string& text);

}  // namespace jam::tui::test
