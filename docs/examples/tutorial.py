#!/usr/bin/env python3
"""The jamscope tutorial, all from Python: train a packing, prepare it just above jamming, shear
it, plot sigma_xy and P against the applied strain, and colour the final frame by rigid cluster.

    PYTHONPATH=build/python /usr/bin/python3 docs/examples/tutorial.py OUT_DIR

writes OUT_DIR/stress_strain.png (matplotlib), OUT_DIR/rigid.png (jamscope's renderer, with the
stress-strain panel), OUT_DIR/d2min.png (the last plastic event's D2_min) and
OUT_DIR/summary.json (the numbers it printed). A training with 10x the paper's steps (dphi_up,
dphi_down 1e-3) and N = 256 keeps it under a minute; the paper's defaults are those of
jamscope.train().
"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import jamscope

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

# 1. A random packing at phi = 0.8395, trained by compression to phi_MAX = 0.9 and
#    decompression to phi_J0 (the first phi with U/N < 1e-16).
c = jamscope.packing(n=256, phi=0.8395, seed=1)
trained = jamscope.train(c, phimax=0.9, dphi_up=1e-3, dphi_down=1e-3)
print(f"phi_J0 = {trained.phi_j0:.6f} after {trained.steps} steps "
      f"({trained.iterations} FIRE iterations)")

# 2. The state at phi_J0 + 1e-2, relaxed with the box strain free (no residual stress).
state = jamscope.prepare(trained, dphi=1e-2)
c = state.configuration
print(f"prepared phi = {state.phi:.6f}, P = {state.pressure:.4g}, "
      f"sigma_xy = {state.sigma_xy:.2g}")

# 3. AQS shear to an applied strain of 0.3 in constant steps; the callback sees each step's
#    record as it is made (returning False would stop the run).
def progress(record):
    if record["step"] % 50 == 0:
        print(f"  step {record['step']:4d}  strain {record['strain']:.3f}  "
              f"sigma_xy {record['sigma_xy']:.4g}")
    return True


run = jamscope.shear(c, to=0.3, dgamma=2e-3, callback=progress)
rec = run.records
print(f"sheared {run.steps} steps: sigma_xy = {rec['sigma_xy'][-1]:.4g}, "
      f"{int(rec['plastic'].sum())} plastic events, sigma_Y = {run.yield_stress:.4g}")

# 4. sigma_xy and P against the applied strain, plastic events marked.
fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
ax.plot(rec["strain"], rec["sigma_xy"], color="C0", label=r"$\sigma_{xy}$")
ax.plot(rec["strain"], rec["pressure"], color="C1", label="$P$")
drops = rec["plastic"]
ax.plot(rec["strain"][drops], rec["sigma_xy"][drops], "v", color="C3", ms=4,
        label="plastic event")
ax.set_xlabel(r"applied strain $\gamma$")
ax.set_ylabel(r"stress ($\epsilon/\sigma_S^2$)")
ax.set_title(f"AQS shear, N = {c.n}, $\\phi$ = {state.phi:.4f} "
             f"($\\phi_J$ + {state.dphi:g})")
ax.legend()
fig.tight_layout()
fig.savefig(out / "stress_strain.png")

# 5. The final frame coloured by rigid cluster, with the run's stress-strain panel.
rigid = jamscope.rigidity(c)
jamscope.render(c, width=1000, height=640, color="rigid", history=run,
                path=str(out / "rigid.png"))
print(f"rigid clusters: {rigid['n_clusters']}, largest {rigid['largest_cluster']} disks "
      f"({rigid['largest_cluster_fraction']:.2f} of N), percolates: {rigid['percolates']}")

# 6. D2_min of one more step from the final state, as a picture and its numbers.
after = c.copy()
jamscope.shear(after, to=2e-3, dgamma=2e-3)
d2 = jamscope.d2min(c, after)
jamscope.render(after, width=640, height=640, color="d2min", reference=c,
                path=str(out / "d2min.png"))
print(f"D2_min of the next step: mean {d2['d2min_mean']:.3g}, max {d2['d2min_max']:.3g}")

summary = {
    "phi_j0": trained.phi_j0, "phi": state.phi, "steps": run.steps,
    "strain": float(rec["strain"][-1]), "sigma_xy": float(rec["sigma_xy"][-1]),
    "pressure": float(rec["pressure"][-1]), "yield_stress": run.yield_stress,
    "plastic_events": int(rec["plastic"].sum()), "n_clusters": rigid["n_clusters"],
    "largest_cluster": rigid["largest_cluster"], "d2min_max": d2["d2min_max"],
}
(out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
