// A small fixed sweep for the MPI test: `sweep_probe OUTDIR` (under mpirun or alone).
#include <cstdio>

#include "mpi/mpi_sweep.hpp"

int main(int argc, char** argv) {
    jam::par::MpiSession mpi(&argc, &argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: sweep_probe OUTDIR\n");
        return 2;
    }
    jam::sweep::SweepParams p;
    p.packing.n = 48;
    p.packing.seed = 77;
    p.seeds = 3;
    p.phi_maxes = {0.86, 0.9};
    p.dphis = {1e-3, 1e-2};
    p.do_shear = true;
    p.shear.schedule.gamma_max = 0.005;
    const auto out = jam::par::run_sweep_distributed(p, 1, nullptr, argv[1]);
    std::printf("rank %d of %d: %zu results\n", out.rank, out.ranks, out.results.size());
    return 0;
}
