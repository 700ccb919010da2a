#!/bin/bash
# Joins sweep tables (header once) into kept tables: replicas.csv, phij.csv, shear.csv.gz and
# np_shear.csv.gz, here or in the directory given with --into. A source is a sweep directory
# (its partial tables, or its final ones) or a kept directory like this one (which is how a new
# sweep's seeds are added to the kept ones when the earlier sweep directories are gone).
# A replica (id and phi_MAX) found in two sources is taken once if its rows are the same in both
# (a resumed sweep lists again the replicas already kept) and refused if they
# differ: run the new seeds with --skip on the kept replicas.csv, so that their ids follow on.
# Nothing is written unless every table joins.
#   docs/data/n1156_shear_g1/join.sh docs/data/n1156_shear_g1 /work/runs/shear12c
#   docs/data/n1156_shear_g1/join.sh --into docs/data/n1156_shear08_g1 \
#       docs/data/n1156_shear08_g1 /work/runs/shear08
set -euo pipefail
out=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ "${1:-}" = --into ]; then
  [ $# -ge 2 ] && [ -d "$2" ] || { echo "join.sh: --into needs an existing directory" >&2; exit 2; }
  out=$(cd "$2" && pwd)
  shift 2
fi
[ $# -ge 1 ] || { echo "usage: join.sh [--into DIR] SOURCEDIR..." >&2; exit 2; }
for d in "$@"; do [ -d "$d" ] || { echo "join.sh: $d: not a directory" >&2; exit 2; }; done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The table NAME of a source directory on stdout: its partial table, else its final one (plain
# or gzipped); nothing if it has neither.
table_of() {
  local d=$1 name=$2 partial
  if [ "$name" = replicas ]; then partial=$d/partial.csv; else partial=$d/partial_$name.csv; fi
  if [ -s "$partial" ]; then cat "$partial"
  elif [ -s "$d/$name.csv" ]; then cat "$d/$name.csv"
  elif [ -s "$d/$name.csv.gz" ]; then gzip -dc "$d/$name.csv.gz"
  fi
}

# The rows of replica KEY ("id,phi_max") in a table FILE (- for stdin) whose phi_max is column PM.
rows_of() { awk -F, -v key="$1" -v pm="$3" '$1 "," $pm == key' "$2"; }

for name in replicas phij shear np_shear; do
  first=1
  : > "$work/ids_$name"
  for d in "$@"; do
    table_of "$d" "$name" > "$work/part"
    [ -s "$work/part" ] || continue
    if [ $first = 1 ]; then head -1 "$work/part" > "$work/$name.csv"; first=0
    elif ! cmp -s <(head -1 "$work/part") <(head -1 "$work/$name.csv"); then
      echo "join.sh: $d: its $name table has other columns than the first source's" >&2; exit 1
    fi
    # A resumed sweep repeats the header inside its partial table: drop every header line.
    header=$(head -1 "$work/part")
    # An empty failure cell is written as in the kept tables, so that rows compare.
    tail -n +2 "$work/part" | grep -vxF -- "$header" | sed -E 's/,""$/,/' > "$work/rows" || true
    # A replica is its id and its phi_MAX (sweeps of other depths reuse the ids).
    pm=$(echo "$header" | tr ',' '\n' | grep -nx phi_max | cut -d: -f1)
    [ -n "$pm" ] || { echo "join.sh: $d: its $name table has no phi_max column" >&2; exit 1; }
    cut -d, -f1,"$pm" "$work/rows" | sort -u > "$work/ids"
    comm -12 "$work/ids" "$work/ids_$name" > "$work/dups"
    if [ -s "$work/dups" ]; then
      # Rows of one replica, in table order: the same in both sources, or refused.
      while read -r key; do
        if ! cmp -s <(rows_of "$key" "$work/rows" "$pm") \
          <(tail -n +2 "$work/$name.csv" | rows_of "$key" - "$pm"); then
          echo "join.sh: $d: replica (id,phi_MAX) $key of its $name table is already in an" \
            "earlier source, with other rows" >&2
          exit 1
        fi
      done < "$work/dups"
      awk -F, -v pm="$pm" 'NR == FNR { dup[$0]; next } !(($1 "," $pm) in dup)' \
        "$work/dups" "$work/rows" > "$work/new"
      mv "$work/new" "$work/rows"
      echo "join.sh: $d: $(wc -l < "$work/dups") replica(s) of its $name table already joined" \
        "from an earlier source, with the same rows: taken once"
    fi
    sort -u "$work/ids" "$work/ids_$name" -o "$work/ids_$name"
    cat "$work/rows" >> "$work/$name.csv"
  done
  [ $first = 0 ] || continue  # no source has this table
done

for name in replicas phij; do
  [ -f "$work/$name.csv" ] || continue
  # A table kept as a link to another directory's (n1156_np08/phij.csv) stays a link.
  if [ -L "$out/$name.csv" ]; then echo "join.sh: $out/$name.csv is a link: left as it is"; continue; fi
  cp "$work/$name.csv" "$out/$name.csv.new"
done
for name in shear np_shear; do
  [ -f "$work/$name.csv" ] && gzip -9 -c "$work/$name.csv" > "$out/$name.csv.gz.new"
done
for f in "$out"/*.new; do [ -e "$f" ] && mv "$f" "${f%.new}"; done
echo "join.sh: joined $# source(s) into $out"
