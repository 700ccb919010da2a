"""The same protocol from Python and from `jamscope -c` ends in the same bits."""
import json
import subprocess

import numpy as np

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
