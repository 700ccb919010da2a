// Error handling for all of jamscope.
// - Programmer errors (broken invariants): JAM_ASSERT(cond, "message naming the likely fix").
//   These throw jam::InternalError so a console session survives and reports them.
// - Input errors (bad files, bad parameters, bad commands): throw jam::InputError with what was
//   wrong and where. Library code never exits the process.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace jam {

class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class InternalError : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

// Joins a list of problems (from a validate()) into one InputError message, or does nothing.
void throw_if_problems(const std::vector<std::string>& problems, const std::string& what);

}  // namespace jam

#define JAM_ASSERT(cond, msg)                                            \
    do {                                                                 \
        if (!(cond)) {                                                   \
            std::ostringstream jam_assert_os_;                           \
            jam_assert_os_ << __FILE__ << ":" << __LINE__                \
                           << ": assertion '" #cond "' failed: " << msg; \
            throw ::jam::InternalError(jam_assert_os_.str());            \
        }                                                                \
    } while (0)
