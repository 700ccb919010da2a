#include "batch_util.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

namespace jam::tui::test {

namespace fs = std::filesystem;

const std::string& checkout_tag() {
    static const std::string tag = std::to_string(std::hash<std::string>{}(JAM_SOURCE_DIR) % 1000000);
    return tag;
}

fs::path temp_dir(const std::string& name, const std::string& prefix) {
    const fs::path d = fs::temp_directory_path() / (prefix + name + "_" + checkout_tag());
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

Result jamscope(const std::string& args, const fs::path& dir, const std::string& stdin_text) {
    const fs::path in = dir / "stdin.txt", out = dir / "stdout.txt", err = dir / "stderr.txt";
    std::ofstream(in) << stdin_text;
    const std::string cmd = "cd '" + dir.string() + "' && " JAMSCOPE_EXE " " + args + " < '" +
                            in.string() + "' > '" + out.string() + "' 2> '" + err.string() + "'";
    const int st = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

Json last_json(const std::string& text) {
    std::istringstream is(text);
    std::string l, last;
    while (std::getline(is, l))
        if (!l.empty() && l[0] == '{') last = l;
    return parse_json(last);
}

}  // namespace jam::tui::test
