"""The same protocol from Python and from `jamscope -c` ends in the same bits."""
import json
import subprocess

import numpy as np
import pytest

import jamscope


def test_packing_minimize_shear_match_the_console_bit_for_bit(tmp_path, console):
    saved = tmp_path / "final.ckpt"
    script = ("packing random n=256 phi=0.86 seed=1; minimize; shear to=0.02 dgamma=1e-3; "
              f"save {saved}; show --json")
    out = subprocess.run([console, "-c", script], check=True, capture_output=True, text=True)
    shown = json.loads(out.stdout.strip().splitlines()[-1])

    c = jamscope.packing(n=256, phi=0.86, seed=1)
    assert jamscope.minimize(c).converged
    run = jamscope.shear(c, to=0.02, dgamma=1e-3)
    assert run.steps == 20 and not run.stopped

    theirs = jamscope.load(str(saved))
    assert np.array_equal(c.positions, theirs.positions)
    assert np.array_equal(c.images, theirs.images)
    assert np.array_equal(c.diameters, theirs.diameters)
    assert np.array_equal(c.species, theirs.species)
    assert (c.lx, c.ly, c.strain) == (theirs.lx, theirs.ly, theirs.strain)
    assert c == theirs

    mine = jamscope.measure(c)
    for key in ("sigma_xy", "pressure", "energy", "z", "n_contacts", "n_rattlers", "gamma"):
        assert mine[key] == shown[key], key  # JSON carries 17 significant digits
    assert run.records["sigma_xy"][-1] == shown["sigma_xy"]
    assert run.records["strain"][-1] == shown["strain"]


def test_measure_reports_the_state_as_the_console_shows_it(console):
    script = ("packing random n=64 phi=0.86 seed=3; show --json; minimize; show --json; "
              "shear to=0.003 dgamma=1e-3; show --json; minimize stabilize=shear; show --json; "
              "shear cyclic amplitude=2e-3 dgamma=1e-3; show --json")
    out = subprocess.run([console, "-c", script], check=True, capture_output=True, text=True)
    shown = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    c = jamscope.packing(n=64, phi=0.86, seed=3)
    mine = [jamscope.measure(c)]
    jamscope.minimize(c)
    mine.append(jamscope.measure(c))
    jamscope.shear(c, to=0.003, dgamma=1e-3)
    mine.append(jamscope.measure(c))
    copied = c.copy()
    jamscope.minimize(c, stabilize="shear")
    mine.append(jamscope.measure(c))
    jamscope.shear(c, cyclic=True, amplitude=2e-3, dgamma=1e-3)
    mine.append(jamscope.measure(c))
    assert len(shown) == len(mine) == 5
    for k, (m, s) in enumerate(zip(mine, shown)):
        for key in ("strain", "strain_origin", "step", "protocol", "iterations", "stop_reason",
                    "gamma", "sigma_xy", "pressure", "energy", "n_contacts"):
            assert m[key] == s[key], (k, key, m[key], s[key])
    assert mine[2]["protocol"] == "shear" and mine[2]["step"] == 3
    assert mine[2]["strain"] == pytest.approx(0.003, abs=1e-15)
    assert mine[3]["strain"] == 0  # a relaxation that moves the box strain: a new state
    assert jamscope.measure(copied)["strain"] == mine[2]["strain"]  # copies keep it


def test_a_loaded_run_frame_reports_what_the_console_shows_after_load(tmp_path, console):
    run = tmp_path / "run.h5"
    script = (f"packing random n=64 phi=0.86 seed=3; minimize; dump {run}; "
              f"shear to=0.004 dgamma=1e-3; dump stop; load {run}; show --json; "
              f"load {run} frame=2; show --json")
    out = subprocess.run([console, "-c", script], check=True, capture_output=True, text=True)
    last, second = [json.loads(l) for l in out.stdout.splitlines() if l.startswith("{")]
    keys = ("strain", "strain_origin", "step", "protocol", "iterations", "stop_reason", "gamma",
            "sigma_xy")
    for mine, theirs in ((jamscope.load(str(run)), last),
                         (jamscope.load(str(run), frame=2), second),
                         (jamscope.RunFile(str(run)).frame(2), second)):
        m = jamscope.measure(mine)
        for key in keys:
            assert m[key] == theirs[key], (key, m[key], theirs[key])
    assert last["step"] == 4 and last["protocol"] == "shear"


def test_save_and_load_keep_the_state_of_the_last_run(tmp_path, relaxed):
    c = relaxed.copy()
    jamscope.shear(c, to=0.003, dgamma=1e-3)
    path = tmp_path / "sheared.h5"
    jamscope.save(c, str(path))
    before, after = jamscope.measure(c), jamscope.measure(jamscope.load(str(path)))
    for key in ("strain", "strain_origin", "step", "protocol", "iterations", "stop_reason"):
        assert after[key] == before[key], key
    assert before["protocol"] == "shear" and before["step"] == 3
