#!/usr/bin/env bash
# The paper's Eq. 3 taken literally (r^a r^b / r^2 times U') drops one factor of the
# contact length r from the virial, so its P would be ours divided by the force-weighted mean
# contact length <r>_f = sum f r / sum f. This prints <r>_f of a quenched jammed packing.
# usage: force_weighted_contact_length.sh [N] [SEED] [PHI]   (JAMSCOPE=path/to/jamscope)
set -euo pipefail
n=${1:-1156}; seed=${2:-2}; phi=${3:-0.845}
J=${JAMSCOPE:-build/tui/jamscope}
tmp=$(mktemp -d)
"$J" -c "set progress off; packing random n=$n seed=$seed phi=$phi; minimize; export $tmp/s.txt format=contacts --force" >/dev/null
python3 - "$tmp/s.txt" "$tmp/s.contacts.dump" <<'PY'
import sys
atoms = open(sys.argv[1]).read().split('ITEM: ATOMS')[1].splitlines()[1:]
diam = {p[0]: float(p[6]) for p in (l.split() for l in atoms) if len(p) > 6}
ent = open(sys.argv[2]).read().split('ITEM: ENTRIES')[1].splitlines()[1:]
sf = sfr = 0.0
for p in (l.split() for l in ent):
    if len(p) < 5: continue
    s = (diam[p[1]] + diam[p[2]]) / 2  # contact length r = s (1 - overlap) ~ s near jamming
    f = float(p[3])
    sf += f; sfr += f * s * (1 - float(p[4]))
print(f"contacts {len(ent)}, force-weighted mean contact length <r>_f = {sfr / sf:.4f}")
PY
rm -rf "$tmp"
