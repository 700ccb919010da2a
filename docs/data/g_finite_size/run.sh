#!/bin/sh
# G finite-size test: phi_MAX = 0.86, dphi 1e-6..1e-2, N = 256, 4096, 1156, one
# thread each. OUT defaults to ./g_finite_size; a cut-short run resumes with
# `repro_sweep ... --skip OUT/nN/partial.csv` into a new directory.
B=${B:-build/bench}
OUT=${OUT:-g_finite_size}
L=1e-6,1e-5,1e-4,1e-3,1e-2
$B/repro_sweep $OUT/n256 --n 256 --seeds 15 --phimax 0.86 --dphi $L --threads 1
$B/repro_sweep $OUT/n4096 --n 4096 --seeds 8 --phimax 0.86 --dphi $L --threads 1
# N = 1156 at dphi >= 1e-5 is the main ensemble (docs/data/n1156_phi_j0); only 1e-6 is run here.
$B/repro_sweep $OUT/n1156 --n 1156 --seeds 15 --phimax 0.86 --dphi 1e-6 --threads 1
