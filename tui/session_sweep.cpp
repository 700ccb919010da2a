#include "tui/session_internal.hpp"

namespace jam::tui {

void Session::cmd_sweep(const Command&) { throw InputError("sweep: not yet"); }

}  // namespace jam::tui
