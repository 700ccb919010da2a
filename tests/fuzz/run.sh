#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (a separate build dir, -DJAM_FUZZ=ON) and runs each
# for a bounded time. Usage: tests/fuzz/run.sh [SECONDS per target, default 30]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
secs="${1:-30}"
build="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DJAM_FUZZ=ON -DJAM_BUILD_VIZ=OFF -DJAM_BUILD_TESTS=OFF -DJAM_MPI=OFF > "$build.log" 2>&1 ||
  { cat "$build.log"; exit 1; }
targets=(fuzz_parser)
[ -n "$(grep -l 'fuzz_importers' "$build/build.ninja" 2>/dev/null)" ] && targets+=(fuzz_importers)
ninja -C "$build" -j2 "${targets[@]}"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus_${t#fuzz_}"
  mkdir -p "$corpus"
  cp -n "$here/corpus/${t#fuzz_}/"* "$corpus/" 2>/dev/null || true
  echo "== $t for ${secs}s"
  "$build/tests/fuzz/$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/" "$corpus" || status=1
done
exit $status
