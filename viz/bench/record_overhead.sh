#!/usr/bin/env bash
# Wall-time cost of recording a movie of an AQS run (issue 12): the same `shear to=0.3` of a
# jammed N = 1156 packing, without a movie, with `record ... width=1280 height=720 forces=on`
# (the default budget, frames=300), and with JAM_BENCH_EVERY=1 also with every frame (frames=0,
# as before the budget).
# Usage: viz/bench/record_overhead.sh [BUILD_DIR] [N] [STRAIN]
set -euo pipefail
build=${1:-build}
n=${2:-1156}
strain=${3:-0.3}
j="$build/tui/jamscope --no-progress"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
$j -c "packing random n=$n phi=0.86 seed=1; minimize; save $dir/start.h5" > /dev/null
now() { date +%s.%N; }
run() {  # run NAME COMMANDS...
    local t0 t1
    t0=$(now)
    $j -c "load $dir/start.h5; $2" > "$dir/$1.log"
    t1=$(now)
    echo "$1 $(echo "$t1 - $t0" | bc)"
}
plain=$(run plain "shear to=$strain" | cut -d' ' -f2)
budget=$(run budget "record $dir/b.mp4 width=1280 height=720 forces=on; shear to=$strain; record stop" | cut -d' ' -f2)
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
printf "N = %s, shear to=%s, 1280x720 with force chains (wall seconds)\n" "$n" "$strain"
printf "  no movie                  %7.1f s\n" "$plain"
printf "  record (frames=300)       %7.1f s  %+5.0f%%  %s frames\n" "$budget" \
    "$(echo "100 * ($budget - $plain) / $plain" | bc -l)" "$(frames "$dir/b.mp4")"
if [[ ${JAM_BENCH_EVERY:-0} == 1 ]]; then
    every=$(run every "record $dir/e.mp4 width=1280 height=720 forces=on frames=0; shear to=$strain; record stop" | cut -d' ' -f2)
    printf "  record every frame        %7.1f s  %+5.0f%%  %s frames\n" "$every" \
        "$(echo "100 * ($every - $plain) / $plain" | bc -l)" "$(frames "$dir/e.mp4")"
fi
[[ -n ${JAM_BENCH_KEEP:-} ]] && cp "$dir/b.mp4" "$JAM_BENCH_KEEP"
printf "  (load average %s)\n" "$(cut -d' ' -f1-3 /proc/loadavg)"
