#include "tui/language/demos.hpp"

#include "engine/errors.hpp"
#include "tui_demo_scripts.hpp"  // generated: kDemoScripts[] = {{name, text}, ...}

namespace jam::tui {

std::vector<std::string> demo_names() {
    std::vector<std::string> out;
    for (const auto& d : kDemoScripts) out.emplace_back(d.name);
    return out;
}

std::string demo_script(const std::string& name) {
    for (const auto& d : kDemoScripts)
        if (name == d.name) return d.text;
    std::string known;
    for (const auto& n : demo_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("demo: no demo '" + name + "' (demos: " + known + ")");
}

}  // namespace jam::tui
