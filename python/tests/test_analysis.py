"""contacts, rigidity, d2min and force_stats as arrays, equal to the console's `analyze
rigidity|d2min|forces --json`."""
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


def sheared_run(tmp_path, console, extra):
    """The frames of a short shear run, written by the console's `dump`, and the console's
    JSON reports of `extra` on that run file."""
    run = tmp_path / "run.h5"
    out = subprocess.run([console, "-c", f"packing random n=256 phi=0.86 seed=1; minimize; "
                          f"dump {run}; shear to=0.004 dgamma=1e-3; dump stop; load {run}; "
                          + extra], check=True, capture_output=True, text=True)
    reports = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    return jamscope.RunFile(str(run)), reports


def test_d2min_equals_the_console(tmp_path, console):
    run, (theirs,) = sheared_run(tmp_path, console, "analyze d2min from=1 to=4 --json")
    a, b = run.frame(1), run.frame(4)
    mine = jamscope.d2min(a, b)
    for key in ("gamma_from", "gamma_to", "radius", "n", "d2min_mean", "d2min_max",
                "d2min_argmax", "nonaffine_mean", "nonaffine_max", "contacts_made",
                "contacts_broken"):
        assert mine[key] == theirs[key], key
    assert [t["index"] for t in theirs["top"]] == list(mine["top"])
    assert [t["d2min"] for t in theirs["top"]] == list(mine["d2min"][mine["top"]])
    assert [list(p) for p in theirs["made"]] == mine["made"].tolist()
    assert [list(p) for p in theirs["broken"]] == mine["broken"].tolist()
    n = a.n
    assert mine["d2min"].shape == (n,) and mine["nonaffine"].shape == (n, 2)
    assert mine["defined"].dtype == np.bool_ and mine["neighbours"].shape == (n,)
    assert mine["d2min"].max() == mine["d2min_max"]
    assert mine["d2min_argmax"] == int(np.argmax(mine["d2min"]))
    # The affine map of simple shear by 3e-3: F = [[1, 3e-3], [0, 1]].
    assert np.allclose(mine["affine"], [[1, b.strain - a.strain], [0, 1]], atol=1e-12)
    same = jamscope.d2min(a, a)
    assert same["d2min_max"] == pytest.approx(0, abs=1e-20) and len(same["made"]) == 0


def test_force_stats_equal_the_console(tmp_path, console):
    run, (theirs,) = sheared_run(tmp_path, console, "frame 4; analyze forces bins=12 --json")
    c = run.frame(4)
    mine = jamscope.force_stats(c, bins=12)
    for key in ("gamma", "n_contacts", "mean_force", "max_force", "max_ratio", "tail_beta",
                "n_strong", "n_weak", "strong_force_share", "strong_pressure_share"):
        assert mine[key] == theirs[key], key
    for key in ("edges", "density", "count"):
        assert list(mine[key]) == theirs[key], key
    assert mine["tail"] == theirs["tail"]
    for name in ("fabric", "fabric_strong", "fabric_weak"):
        for key in ("contacts", "anisotropy", "angle_deg"):
            assert mine[name][key] == theirs[name][key], (name, key)
        assert mine[name]["tensor"].tolist() == theirs[name]["tensor"], name
    per = mine["contacts"]
    assert len(per["force"]) == mine["n_contacts"] == jamscope.measure(c)["n_contacts"]
    assert per["force"].mean() == pytest.approx(mine["mean_force"], rel=1e-12)
    assert np.allclose(per["ratio"], per["force"] / mine["mean_force"], rtol=1e-15)
    assert mine["count"].sum() == mine["n_contacts"] and len(mine["edges"]) == 13


def test_analysis_checks(relaxed):
    with pytest.raises(ValueError, match="analyze: key 'radius' must be > 0, got 0"):
        jamscope.d2min(relaxed, relaxed, radius=0)
    with pytest.raises(ValueError, match="the configurations have 64 and 100 particles"):
        jamscope.d2min(relaxed, jamscope.packing(n=100, phi=0.86))
    with pytest.raises(TypeError, match="expected a jamscope.Configuration"):
        jamscope.d2min(relaxed, None)
    with pytest.raises(ValueError, match=r"analyze: key 'bins' must be \[1, 10000\], got 0"):
        jamscope.force_stats(relaxed, bins=0)
    with pytest.raises(ValueError, match="analyze: key 'max_ratio' must be >= 0, got -1"):
        jamscope.force_stats(relaxed, max_ratio=-1)
