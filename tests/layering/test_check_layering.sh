#!/usr/bin/env bash
# tools/check-layering passes on the checkout, and fails, naming the file, on a copy of its
# sources with one violation put in at a time: file I/O in the engine, an include that points up
# a layer or sideways, a "../" include, an external library outside its layer, a CMake link
# against the table, a library folder the table does not know. A comment that names a stream
# class is not a violation. Usage: test_check_layering.sh ROOT
set -euo pipefail
root=$(cd "$1" && pwd)
check="$root/tools/check-layering"
work=$(mktemp -d "${TMPDIR:-/tmp}/jam_layering.XXXXXX")
trap 'rm -rf "$work"' EXIT

"$check" "$root" >/dev/null || { echo "FAIL: the checkout itself does not pass"; "$check" "$root"; exit 1; }

# A copy of the sources and CMake files of every top-level folder (no data, no build trees).
copy="$work/src"
mkdir -p "$copy"
cp "$root/CMakeLists.txt" "$copy/"
(cd "$root" && for d in */; do
   d=${d%/}
   [ -f "$d/CMakeLists.txt" ] || continue
   find "$d" -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.inc' \
     -o -name CMakeLists.txt -o -name "*.cmake" \) -exec cp --parents -t "$copy/" {} +
 done)
"$check" "$copy" >/dev/null || { echo "FAIL: the copy does not pass"; "$check" "$copy"; exit 1; }

failures=0
# expect STATUS FILE TEXT EXPECTED: appends TEXT to FILE of the copy, runs the check, restores.
# STATUS is fail (the check must exit 1 and print EXPECTED) or pass.
expect() {
  local status=$1 file=$2 text=$3 expected=${4:-}
  local target="$copy/$file" saved="$work/saved" out rc=0
  if [ -e "$target" ]; then cp "$target" "$saved"; else mkdir -p "$(dirname "$target")"; rm -f "$saved"; fi
  printf '%s\n' "$text" >>"$target"
  out=$("$check" "$copy" 2>&1) || rc=$?
  if [ -e "$saved" ]; then mv "$saved" "$target"; else rm -f "$target"; fi
  if [ "$status" = fail ] && { [ "$rc" != 1 ] || [[ "$out" != *"$expected"* ]]; }; then
    echo "FAIL: '$text' in $file: exit $rc, expected 1 and '$expected'; output:"; echo "$out"
    failures=$((failures + 1))
  elif [ "$status" = pass ] && [ "$rc" != 0 ]; then
    echo "FAIL: '$text' in $file was refused:"; echo "$out"
    failures=$((failures + 1))
  else
    echo "ok: $status: $file += $text"
  fi
}
# The first source file of a folder of the copy (whatever the other branches rename), or of its
# subfolders when it has none of its own (tui/ keeps its sources in folders by role).
first() {
  (cd "$copy" && {
    f=$(find "$1" -maxdepth 1 -type f -name "*.$2" | sort | head -n 1)
    [ -n "$f" ] || f=$(find "$1" -type f -name "*.$2" | sort | head -n 1)
    echo "$f"
  })
}

eng=$(first engine cpp); engh=$(first engine hpp); prot=$(first engine/protocols cpp)
sto=$(first storage cpp); viz=$(first viz cpp); mpi=$(first mpi cpp); tui=$(first tui cpp)
swp=$(first sweep cpp); fig=$(first figures cpp)

expect fail "$eng" '#include <fstream>' "$eng:"
expect fail "$prot" '#include <filesystem>' "engine/ includes <filesystem>"
expect fail "$engh" '#include <zlib.h>' "belongs to storage/"
expect fail "$eng" '#include <sys/stat.h>' "the physics core does no file I/O"
expect fail "$eng" 'static std::FILE* f = std::fopen("x", "r");' "engine/ does file I/O"
expect fail "$eng" 'static std::ifstream in("x");' "engine/ does file I/O"
expect fail "$eng" 'namespace fs = std::filesystem;' "engine/ does file I/O"
expect pass "$eng" '// a comment may name std::ifstream and fopen('
expect fail "$engh" '#include "viz/renderer.hpp"' "engine/ includes viz/renderer.hpp"
expect fail "$eng" '#include <storage/checkpoint.hpp>' "engine/ includes storage/checkpoint.hpp"
expect fail "$prot" '#include "../../tui/session/session.hpp"' "a relative path that leaves its folder"
expect fail "$sto" '#include "tui/session/session.hpp"' "storage/ includes tui/session/session.hpp"
expect fail "$sto" '#include "viz/renderer.hpp"' "storage/ includes viz/renderer.hpp"
expect fail "$viz" '#include "storage/checkpoint.hpp"' "viz/ includes storage/checkpoint.hpp"
expect fail "$viz" '#include <hdf5.h>' "belongs to storage/"
expect fail "$mpi" '#include "tui/session/session.hpp"' "mpi/ includes tui/session/session.hpp"
expect fail "$tui" '#include <GL/osmesa.h>' "belongs to viz/"
expect pass "$tui" '#include "storage/checkpoint.hpp"'
expect pass "$mpi" '#include "viz/renderer.hpp"'
expect pass "$mpi" '#include "sweep/ensemble.hpp"'
expect pass "$swp" '#include "storage/checkpoint.hpp"'
expect fail "$swp" '#include "viz/plot.hpp"' "sweep/ includes viz/plot.hpp"
expect fail "$swp" '#include "mpi/mpi_sweep.hpp"' "sweep/ includes mpi/mpi_sweep.hpp"
expect fail "$swp" '#include <mpi.h>' "belongs to mpi/"
expect fail "$sto" '#include "sweep/ensemble.hpp"' "storage/ includes sweep/ensemble.hpp"
expect fail "$viz" '#include "sweep/curves.hpp"' "viz/ includes sweep/curves.hpp"
expect fail "$viz" '#include "figures/figures.hpp"' "viz/ includes figures/figures.hpp"
expect pass "$fig" '#include "viz/renderer.hpp"'
expect pass "$fig" '#include "sweep/fits.hpp"'
expect fail "$fig" '#include "tui/session/session.hpp"' "figures/ includes tui/session/session.hpp"
expect fail "$fig" '#include "mpi/mpi_sweep.hpp"' "figures/ includes mpi/mpi_sweep.hpp"
expect pass "bench/$(cd "$copy" && ls bench | grep -m1 '\.cpp$')" '#include "tui/session/session.hpp"'
expect fail engine/CMakeLists.txt 'target_link_libraries(jam_engine PUBLIC jam_io)' "jam_engine links jam_io"
expect fail CMakeLists.txt 'target_link_libraries(jam_viz PRIVATE
  jam_tui)' "jam_viz links jam_tui"
expect fail sweep/CMakeLists.txt 'target_link_libraries(jam_sweep PUBLIC jam_viz)' "jam_sweep links jam_viz"
expect fail viz/CMakeLists.txt 'target_link_libraries(jam_viz PUBLIC jam_figures)' "jam_viz links jam_figures"
expect fail extras/CMakeLists.txt 'add_library(jam_extras STATIC x.cpp)' "extras/: a folder with a CMakeLists.txt"

[ "$failures" = 0 ] || { echo "$failures case(s) failed"; exit 1; }
echo "all cases behaved"
