// jamscope: the console over the jamscope libraries. All behaviour lives in jam::tui.
#include <iostream>

#include "mpi/mpi_sweep.hpp"
#include "tui/frontends/app.hpp"

int main(int argc, char** argv) {
    // Under `mpirun`, MPI lives for the whole process (a plain run never touches it); the
    // `sweep` command then deals its replicas to the ranks.
    jam::par::MpiSession mpi(&argc, &argv);
    return jam::tui::run_app(argc, argv, std::cout, std::cerr);
}
