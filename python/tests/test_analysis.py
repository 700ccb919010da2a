"""contacts and rigidity as arrays, equal to the console's `analyze rigidity`."""
import json
import subprocess

import numpy as np
import pytest

import jamscope


def test_contacts_are_the_measured_network(relaxed):
    k = jamscope.contacts(relaxed)
    m = jamscope.measure(relaxed)
    assert len(k["i"]) == m["n_contacts"]
    assert (k["i"] < k["j"]).all() and (k["force"] > 0).all() and (k["overlap"] > 0).all()
    # The contact separation is the minimum image of r_j - r_i, shorter than the contact distance.
    d = relaxed.diameters
    s = (d[k["i"]] + d[k["j"]]) / 2
    assert np.allclose(np.linalg.norm(k["rij"], axis=1), s * (1 - k["overlap"]), rtol=1e-12)
    # The virial from the contacts is the stress: sigma_xy = -(1/A) sum f x y / r.
    r = np.linalg.norm(k["rij"], axis=1)
    sxy = -np.sum(k["force"] * k["rij"][:, 0] * k["rij"][:, 1] / r) / (relaxed.lx * relaxed.ly)
    assert abs(sxy - m["sigma_xy"]) <= 1e-12 * m["pressure"]


def test_rigidity_equals_the_console(relaxed, console):
    out = subprocess.run([console, "-c", "packing random n=64 phi=0.86 seed=3; minimize; "
                          "analyze rigidity --json"], check=True, capture_output=True, text=True)
    theirs = json.loads(out.stdout.strip().splitlines()[-1])
    mine = jamscope.rigidity(relaxed)
    for key in ("n", "n_rattlers", "n_network", "n_bonds", "independent_bonds",
                "redundant_bonds", "n_clusters", "largest_cluster", "largest_cluster_fraction",
                "percolates", "floppy_modes", "free_dof"):
        assert mine[key] == theirs[key], key
    assert mine["free_dof"] == 2 * mine["n_network"] - mine["independent_bonds"]
    assert mine["rattler"].sum() == mine["n_rattlers"] == jamscope.measure(relaxed)["n_rattlers"]
    assert len(mine["cluster_of"]) == relaxed.n
    assert len(mine["bond_cluster"]) == len(mine["contacts"]["i"])
    if mine["n_clusters"]:
        largest = np.count_nonzero(mine["cluster_of"] == 0)
        assert largest <= mine["cluster_sizes"][0] == mine["largest_cluster"]
    assert (mine["cluster_of"][mine["rattler"]] == -1).all()


def test_rigidity_of_a_dilute_packing_has_no_cluster():
    c = jamscope.packing(n=64, phi=0.5, seed=1)
    jamscope.minimize(c)
    r = jamscope.rigidity(c)
    assert r["n_clusters"] == 0 and not r["percolates"]
    assert (r["cluster_of"] == -1).all()
    with pytest.raises(ValueError, match="analyze: key 'min_force' must be >= 0, got -1"):
        jamscope.rigidity(c, min_force=-1)
