#!/usr/bin/env python3
"""sigma_xy against the applied strain from a jamscope run file, with h5py and matplotlib.

    jamscope -c "packing random n=256 phi=0.86 seed=1; minimize; dump run.h5; \
                 shear to=0.05 dgamma=1e-3; dump stop"
    python3 docs/examples/plot_stress_strain.py run.h5 stress_strain.png

A run file is H5MD: each observable is a group with `step`, `time` and `value` datasets, one
row per recorded state (observables/NAME/value), particle data under particles/disks/, the
session's settings under parameters/. The applied strain of a row is its box strain `gamma`
minus the `strain_origin` of the run it belongs to; `protocol` says which command made it.
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np


def last_run(path, protocols=("shear", "npshear", "cyclic")):
    """Rows of the file's last shear-like run: applied strain, sigma_xy, pressure, plastic."""
    with h5py.File(path, "r") as f:
        obs = f["observables"]
        protocol = np.array([p.decode().rstrip("\0") for p in obs["protocol/value"][:]])
        origin = obs["strain_origin/value"][:]
        gamma = obs["gamma/value"][:]
        sigma = obs["sigma_xy/value"][:]
        pressure = obs["pressure/value"][:]
        plastic = obs["plastic_event/value"][:].astype(bool)
        settings = {k: f["parameters"][k][()] for k in ("alpha", "ftol", "minimizer")}
    sheared = np.isin(protocol, protocols)
    if not sheared.any():
        sys.exit(f"{path}: no shear run in the file (protocols: {sorted(set(protocol))})")
    # The last run: the trailing rows with one protocol and one strain origin.
    last = np.flatnonzero(sheared)[-1]
    first = last
    while (first > 0 and protocol[first - 1] == protocol[last]
           and origin[first - 1] == origin[last]):
        first -= 1
    rows = slice(first, last + 1)
    return gamma[rows] - origin[rows], sigma[rows], pressure[rows], plastic[rows], settings


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_stress_strain.py RUN.h5 OUT.png")
    strain, sigma, pressure, plastic, settings = last_run(sys.argv[1])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(strain, sigma, "-", lw=1, label=r"$\sigma_{xy}$")
    ax.plot(strain[plastic], sigma[plastic], "v", ms=4, label="plastic events")
    ax.plot(strain, pressure, "--", lw=1, label="$P$")
    ax.set_xlabel(r"applied strain $\gamma$")
    ax.set_ylabel(r"stress ($\epsilon/\sigma_S^2$)")
    ax.set_title(f"{sys.argv[1]}: {len(strain) - 1} steps, "
                 f"minimizer {settings['minimizer'].decode()}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)
    print(f"{sys.argv[2]}: {len(strain)} rows, {plastic.sum()} plastic events, "
          f"final sigma_xy = {sigma[-1]:.6g}")


if __name__ == "__main__":
    main()
