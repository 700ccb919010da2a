#!/usr/bin/env bash
# Wall-time cost of recording a movie of an AQS run: the same `shear to=0.3` of a
# jammed N = 1156 packing, without a movie, with `record ... width=1280 height=720 forces=on`
# (the default budget, frames=250), and with JAM_BENCH_EVERY=1 also with every frame (frames=0,
# no budget).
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
run() {  # run NAME COMMANDS... -> "wall cpu" (seconds; cpu = user + sys of the process)
    /usr/bin/time -f "%e %U %S" -o "$dir/$1.time" $j -c "load $dir/start.h5; $2" > "$dir/$1.log"
    read -r wall user sys < "$dir/$1.time"
    echo "$wall $(echo "$user + $sys" | bc)"
}
read -r plain plain_cpu <<< "$(run plain "shear to=$strain")"
read -r budget budget_cpu <<< "$(run budget "record $dir/b.mp4 width=1280 height=720 forces=on; shear to=$strain; record stop")"
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
pct() { echo "100 * ($1 - $2) / $2" | bc -l; }
printf "N = %s, shear to=%s, 1280x720 with force chains: wall and CPU (user + sys) seconds\n" \
    "$n" "$strain"
printf "  no movie                  %7.1f s wall         %7.1f s CPU\n" "$plain" "$plain_cpu"
printf "  record (default budget)   %7.1f s wall %+5.0f%%  %7.1f s CPU %+5.0f%%  %s frames\n" \
    "$budget" "$(pct "$budget" "$plain")" "$budget_cpu" "$(pct "$budget_cpu" "$plain_cpu")" \
    "$(frames "$dir/b.mp4")"
if [[ ${JAM_BENCH_EVERY:-0} == 1 ]]; then
    read -r every every_cpu <<< "$(run every "record $dir/e.mp4 width=1280 height=720 forces=on frames=0; shear to=$strain; record stop")"
    printf "  record every frame        %7.1f s wall %+5.0f%%  %7.1f s CPU %+5.0f%%  %s frames\n" \
        "$every" "$(pct "$every" "$plain")" "$every_cpu" "$(pct "$every_cpu" "$plain_cpu")" \
        "$(frames "$dir/e.mp4")"
fi
[[ -n ${JAM_BENCH_KEEP:-} ]] && cp "$dir/b.mp4" "$JAM_BENCH_KEEP"
printf "  (load average %s)\n" "$(cut -d' ' -f1-3 /proc/loadavg)"
