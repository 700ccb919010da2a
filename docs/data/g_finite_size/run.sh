#!/bin/sh
# G finite-size test (issue 14): phi_MAX = 0.86, dphi 1e-6..1e-2, N = 256, 4096, 1156.
B=/work/runs/bin
D=/work/runs/gfs
L=1e-6,1e-5,1e-4,1e-3,1e-2
$B/repro_sweep $D/n256 --n 256 --seeds 15 --phimax 0.86 --dphi $L --threads 1 > $D/n256.log 2>&1
$B/repro_sweep $D/n4096 --n 4096 --seeds 8 --phimax 0.86 --dphi $L --threads 1 > $D/n4096.log 2>&1
$B/repro_sweep $D/n1156 --n 1156 --seeds 15 --phimax 0.86 --dphi $L --threads 1 > $D/n1156.log 2>&1
