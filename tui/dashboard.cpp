#include "tui/dashboard.hpp"

namespace jam::tui {

int run_dashboard(Interpreter&, std::ostream& err) {
    err << "dashboard: not yet\n";
    return 1;
}

}  // namespace jam::tui
