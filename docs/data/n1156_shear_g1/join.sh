#!/bin/bash
# Joins the partial tables of sweep directories (header once) into the kept tables here:
# replicas.csv, phij.csv and shear.csv.gz. The gamma = 1 ensemble ran in two directories
# (seeds 0-1 before progress files existed, the rest resumable):
#   docs/data/n1156_shear_g1/join.sh /work/runs/shear12 /work/runs/shear12b
set -euo pipefail
out=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ $# -ge 1 ] || { echo "usage: join.sh SWEEPDIR..." >&2; exit 2; }
for pair in ":replicas.csv" "_phij:phij.csv" "_shear:shear.csv"; do
  part=${pair%%:*} name=${pair#*:}
  tmp=$(mktemp)
  first=1
  for d in "$@"; do
    f="$d/partial$part.csv"
    [ -s "$f" ] || continue
    if [ $first = 1 ]; then head -1 "$f" > "$tmp"; first=0; fi
    tail -n +2 "$f" >> "$tmp"
  done
  sed -E 's/,""$/,/' "$tmp" > "$out/$name"   # an empty failure cell, as the other kept tables
  rm -f "$tmp"
done
gzip -f -9 "$out/shear.csv"
