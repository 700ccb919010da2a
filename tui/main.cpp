// jamscope: the console over the jamscope libraries. All behaviour lives in jam::tui.
#include <iostream>

#include "tui/app.hpp"

int main(int argc, char** argv) {
    return jam::tui::run_app(argc, argv, std::cout, std::cerr);
}
