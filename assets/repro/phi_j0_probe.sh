#!/usr/bin/env bash
# Is phi_J(0) > phi_J0 at phi_MAX = 0.8415 caused by the probe compressing the packing
# past its training depth (the sweep probes from the state at phi = 0.843)?
# Per seed: train to phi_MAX (state saved at phi_J0), then three phi_J probes at zero applied strain
# (`phij`, fixed box strain), each from the saved phi_J0 state:
#   from0843: `set phi 0.843` first (compresses past phi_MAX = 0.8415, as the sweep does)
#   fromphimax: `set phi <phi_MAX>` first (back to the training depth, not beyond it)
#   fromj0p : `set phi <phi_J0 + 1e-4>` first (stays below phi_MAX)
#   fromj0  : the phi_J0 state itself (phij compresses in 1e-4 steps until jammed, then decompresses)
# usage: phi_j0_probe.sh OUT.csv N SEED...
#   (JAMSCOPE=path/to/jamscope, PHIMAX=0.8415, PROBES="from0843 fromphimax fromj0p fromj0")
# Seeds that never jam up to phi_MAX are reported on stdout and skipped. Rows are appended.
set -euo pipefail
out=$1; n=$2; shift 2
J=${JAMSCOPE:-build/tui/jamscope}
phimax=${PHIMAX:-0.8415}
tmp=$(mktemp -d)
[ -f "$out" ] || echo "n,seed,phi_max,phi_j0,probe,start_phi,phi_j,phi_j_minus_phi_j0" > "$out"
num() { python3 -c "import json,sys; d=json.loads(sys.stdin.read().strip().splitlines()[-1]); print(repr(d$1))"; }
for seed in "$@"; do
    ck=$tmp/j0_$seed.ck
    tr=$("$J" -c "set progress off; packing random n=$n seed=$seed; train phimax=$phimax --json; save $ck format=checkpoint" | grep '^{' | head -1)
    echo "$tr" > "$tmp/train_$seed.json"
    pj0=$(echo "$tr" | python3 -c "import json,sys; d=json.load(sys.stdin); print(repr(d.get('phi_j0', d.get('phi_J0'))))")
    if [ "$pj0" = "None" ]; then echo "seed $seed: no phi_J0 ($tr)"; continue; fi
    start_p=$(python3 -c "print(repr(round($pj0 + 1e-4, 10)))")
    for probe in ${PROBES:-from0843 fromphimax fromj0p fromj0}; do
        case $probe in
            from0843) pre="set phi 0.843;"; sp=0.843 ;;
            fromphimax) pre="set phi $phimax;"; sp=$phimax ;;
            fromj0p) pre="set phi $start_p;"; sp=$start_p ;;
            fromj0) pre=""; sp=$pj0 ;;
        esac
        r=$("$J" -c "set progress off; load $ck format=checkpoint; $pre phij --json" | grep '^{' | tail -1)
        pj=$(echo "$r" | python3 -c "import json,sys; d=json.load(sys.stdin); print(repr(d.get('phi_j', d.get('phi_J'))))")
        d=$(python3 -c "print('%.3e' % ($pj - $pj0))" 2>/dev/null || echo nan)
        echo "$n,$seed,$phimax,$pj0,$probe,$sp,$pj,$d" | tee -a "$out"
    done
done
rm -rf "$tmp"
