// The demo scripts, compiled into the program from assets/demos/*.jam (tui/CMakeLists.txt), so
// `jamscope demo` works from any directory.
#pragma once

#include <string>
#include <vector>

namespace jam::tui {

std::vector<std::string> demo_names();
// Throws InputError for an unknown name (listing the known ones).
std::string demo_script(const std::string& name);

}  // namespace jam::tui
