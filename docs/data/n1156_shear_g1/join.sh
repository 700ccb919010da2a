#!/bin/bash
# Joins the partial tables of sweep directories (header once) into kept tables: replicas.csv,
# phij.csv and shear.csv.gz, here or in the directory given with --into. The phi_MAX = 1.2
# gamma = 1 ensemble ran in two directories (seeds 0-1 before progress files existed, the rest
# resumable); the phi_MAX = 0.8415 one in one:
#   docs/data/n1156_shear_g1/join.sh /work/runs/shear12 /work/runs/shear12b
#   docs/data/n1156_shear_g1/join.sh --into docs/data/n1156_shear08_g1 /work/runs/shear08
set -euo pipefail
out=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ "${1:-}" = --into ]; then
  [ $# -ge 2 ] && [ -d "$2" ] || { echo "join.sh: --into needs an existing directory" >&2; exit 2; }
  out=$(cd "$2" && pwd)
  shift 2
fi
[ $# -ge 1 ] || { echo "usage: join.sh [--into DIR] SWEEPDIR..." >&2; exit 2; }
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
  if [ $first = 1 ]; then rm -f "$tmp"; continue; fi  # no sweep wrote this table
  sed -E 's/,""$/,/' "$tmp" > "$out/$name"   # an empty failure cell, as the other kept tables
  rm -f "$tmp"
done
if [ -f "$out/shear.csv" ]; then gzip -f -9 "$out/shear.csv"; fi
