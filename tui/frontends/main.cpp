// jamscope: the console over the jamscope libraries. All behaviour lives in jam::tui.
#include <iostream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "mpi/mpi_sweep.hpp"
#include "tui/frontends/app.hpp"

int main(int argc, char** argv) {
#if defined(__GLIBC__)
    // Commands run on a worker thread, whose malloc arena otherwise hands the memory of each
    // AQS step's frame back to the system and faults it in again at the next (a 100-step shear
    // at N = 1156: ~19,000 page faults against ~9,100 with the pad, 2-4% of its time). Each
    // heap keeps 64 MB of headroom instead.
    mallopt(M_TOP_PAD, 64 << 20);
#endif
    // Under `mpirun`, MPI lives for the whole process (a plain run never touches it); the
    // `sweep` command then deals its replicas to the ranks.
    jam::par::MpiSession mpi(&argc, &argv);
    return jam::tui::run_app(argc, argv, std::cout, std::cerr);
}
