#include "engine/errors.hpp"

namespace jam {

void throw_if_problems(const std::vector<std::string>& problems, const std::string& what) {
    if (problems.empty()) return;
    std::string msg = what + ": ";
    for (size_t i = 0; i < problems.size(); ++i) {
        if (i) msg += "; ";
        msg += problems[i];
    }
    throw InputError(msg);
}

}  // namespace jam
