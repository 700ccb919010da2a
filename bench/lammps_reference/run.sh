#!/usr/bin/env bash
# Reference minima from LAMMPS `min_style fire` (all defaults) for tests/engine/test_fire_lammps.cpp.
#   bench/lammps_reference/run.sh [OUTDIR]     (default tests/data/lammps_minima)
# Needs Debian's `lammps` (20220106; apt-get install lammps) and a built jamscope ($JAMSCOPE, default
# build/tui/jamscope). Each start is jamscope's `packing random` exported as a LAMMPS data file;
# LAMMPS minimises it with pair_style python (harmonic_disks.py: jamscope's harmonic contact),
# unit masses, timestep 0.05 (jamscope's dt), `minimize 0 FTOL ...` with FTOL = 1e-14 sqrt(N) on
# the force 2-norm (so rms, hence mean, |f_j| < 1e-14: jamscope's tolerance is implied).
# One file per start: the start (id species diameter x y), LAMMPS' minimum (x y, wrapped into
# the box), its energy, force norm, virial pressure tensor, iterations and force evaluations, and
# the energy and force 2-norm every 25 steps (trace step U |F|_2).
# Extra starts: STARTS="n:phi:seed ..." run.sh DIR (the N = 1156 comparison of the report).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$root/tests/data/lammps_minima}
jamscope=${JAMSCOPE:-$root/build/tui/jamscope}
starts=${STARTS:-"64:0.90:1 128:0.90:2 256:0.90:3 256:0.90:4 128:0.85:5"}
command -v lmp >/dev/null || { echo "run.sh: lmp not found (apt-get install lammps)" >&2; exit 1; }
[ -x "$jamscope" ] || { echo "run.sh: $jamscope not built (JAMSCOPE=...)" >&2; exit 1; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/harmonic_disks.py" "$here/in.fire_minimum" "$work/"
version=$(lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -1)
for s in $starts; do
    IFS=: read -r n phi seed <<<"$s"
    name=$(printf 'n%d_phi%s_seed%d' "$n" "$phi" "$seed")
    ftol=$(python3 -c "import math; print('%.17g' % (1e-14 * math.sqrt($n)))")
    "$jamscope" -c "packing random n=$n phi=$phi seed=$seed; export $work/$name.data --force" >/dev/null
    (cd "$work" && lmp -in in.fire_minimum -var start "$name.data" -var out "$name" \
        -var ftol "$ftol" -log "$name.log" -screen none)
    log=$work/$name.log
    stop=$(sed -n 's/^ *Stopping criterion = //p' "$log")
    read -r iters evals < <(sed -n 's/^ *Iterations, force evaluations = //p' "$log")
    f=$out/$name.txt
    {
        echo "# LAMMPS min_style fire minimum: bench/lammps_reference/run.sh (LAMMPS $version)"
        echo "# atom lines: id species diameter x_start y_start x_min y_min"
        echo "start $n $phi $seed"
        awk '/xlo xhi/ {lx = $2} /ylo yhi/ {ly = $2} END {print "box", lx, ly}' "$work/$name.data"
        echo "ftol_two $ftol"
        echo "stop $stop" | tr ' ' '_' | sed 's/^stop_/stop /'
        echo "iterations $iters"
        echo "force_evaluations $evals"
        cat "$work/$name.values"
        # the energy every 25 steps (thermo): how far the trajectories agree step for step
        awk '/^ *Step PotEng/ {on = 1; next} /^Loop time/ {on = 0} on && NF >= 3 {print "trace", $1, $2, $3}' "$log"
        echo "atoms $n"
        # start atoms (data file) joined with the minimum (dump) by id
        awk 'FNR == 1 {file++} file == 1 && /^Atoms/ {atoms = 1; next}
             file == 1 && atoms && NF >= 7 {sp[$1] = $2 - 1; d[$1] = $3; x[$1] = $5; y[$1] = $6}
             file == 2 && dump && NF == 3 {print $1, sp[$1], d[$1], x[$1], y[$1], $2, $3}
             file == 2 && /^ITEM: ATOMS/ {dump = 1}' "$work/$name.data" "$work/$name.dump"
    } >"$f"
    echo "$name: $stop, $iters iterations, $evals force evaluations, U = $(sed -n 's/^energy //p' "$f")"
done
