"""train, jam, prepare and phi_j: the console's protocols of the same names, with its keys and
checks, the same bits as `jamscope -c`, results as dataclasses of numpy arrays, Ctrl-C honoured."""
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import jamscope

# A short training: coarse steps so a run takes well under a second at n = 64.
FAST = dict(phimax=0.9, dphi_up=1e-3, dphi_down=1e-3, dphi_fine=1e-5)


def trained(seed=2):
    c = jamscope.packing(n=64, phi=0.8395, seed=seed)
    return c, jamscope.train(c, **FAST)


def console_json(console, script):
    out = subprocess.run([console, "-c", script], check=True, capture_output=True, text=True)
    return [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]


def test_train_finds_phi_j0_and_its_curve():
    c, r = trained()
    assert isinstance(r, jamscope.TrainResult) and not r.stopped and r.failure == ""
    assert 0.8 < r.phi_j0 < 0.9 and r.steps == r.curve_points == len(r.curve["phi"])
    curve = r.curve
    assert set(curve) == {"phi", "energy", "pressure", "sigma_xy", "iterations", "compressing"}
    assert curve["compressing"].dtype == np.bool_ and curve["iterations"].dtype == np.int64
    up = curve["phi"][curve["compressing"]]
    assert np.all(np.diff(up) > 0) and 0.9 - 1e-3 < up.max() <= 0.9  # steps of dphi_up
    down = curve["phi"][~curve["compressing"]]
    assert np.all(np.diff(down) < 0) and down[-1] == pytest.approx(r.phi_j0, abs=1e-12)
    assert curve["energy"][-1] < 1e-16 <= curve["energy"][-2]  # U < u_jam first at phi_J0
    assert r.iterations == curve["iterations"].sum() > 0
    assert r.at_phi_j0.phi == pytest.approx(r.phi_j0, abs=1e-12)
    assert r.last_jammed.phi > r.phi_j0
    assert c.phi == pytest.approx(r.phi_j0, abs=1e-12)  # c in place, at phi_J0


def test_train_and_prepare_match_the_console_bit_for_bit(tmp_path, console):
    a, b = tmp_path / "trained.ckpt", tmp_path / "prepared.ckpt"
    keys = " ".join(f"{k}={v}" for k, v in FAST.items())
    tr, pr = console_json(console, f"packing random n=64 phi=0.8395 seed=2; train {keys} --json; "
                                   f"save {a}; prepare dphi=1e-3 --json; save {b}")
    c, r = trained()
    assert r.phi_j0 == tr["phi_j0"]
    for key in ("steps", "iterations", "newton_solves", "stopped", "failure", "curve_points"):
        assert getattr(r, key) == tr[key], key
    assert c == jamscope.load(str(a))
    p = jamscope.prepare(r, dphi=1e-3)
    assert isinstance(p, jamscope.PrepareResult) and p.converged
    for key in ("stop_reason", "iterations", "newton_solves", "minimizer", "mean_force",
                "energy", "pressure", "sigma_xy", "phi", "gamma"):
        assert getattr(p, key) == pr[key], key
    assert p.configuration == jamscope.load(str(b))
    assert p.phi_j0 == r.phi_j0 and p.dphi == 1e-3
    assert p.phi == pytest.approx(r.phi_j0 + 1e-3, abs=1e-12)
    for state, protocol in ((c, "train"), (p.configuration, "prepare")):
        m = jamscope.measure(state)
        assert m["protocol"] == protocol and m["strain"] == 0, m
    assert jamscope.measure(c)["step"] == r.steps


def test_prepare_starts_from_the_same_state_each_time():
    _, r = trained()
    kept = r.at_phi_j0.copy()
    one = jamscope.prepare(r, dphi=1e-3)
    two = jamscope.prepare(r, dphi=1e-2)
    again = jamscope.prepare(r, dphi=1e-3)
    assert one.configuration == again.configuration != two.configuration
    assert r.at_phi_j0 == kept  # the trained state is not changed
    assert two.pressure > one.pressure > 0
    below = jamscope.prepare(r, dphi=-1e-3, stabilize="none")
    assert below.energy < 1e-16 and below.phi < r.phi_j0


def test_jam_and_phi_j_match_the_console(tmp_path, console):
    s = tmp_path / "sheared.ckpt"
    keys = " ".join(f"{k}={v}" for k, v in FAST.items())
    jm, ph, shown = console_json(console, f"packing random n=64 phi=0.8395 seed=2; train {keys}; "
                                   "prepare dphi=1e-2; jam dphi_down=1e-3 --json; "
                                   f"prepare dphi=1e-2; shear to=0.01 dgamma=1e-3; "
                                   f"phij dphi=1e-3 --json; save {s}; show --json")
    _, r = trained()
    p = jamscope.prepare(r, dphi=1e-2).configuration
    j = jamscope.jam(p, dphi_down=1e-3)
    assert j.curve["compressing"].sum() == 0 and not j.stopped
    for key in ("phi_j0", "steps", "iterations", "newton_solves", "stopped", "curve_points"):
        assert getattr(j, key) == jm[key], key
    c = jamscope.prepare(j, dphi=1e-2).configuration
    jamscope.shear(c, to=0.01, dgamma=1e-3)
    f = jamscope.phi_j(c, dphi=1e-3)
    assert isinstance(f, jamscope.PhiJResult)
    for key in ("found", "phi_j", "gamma", "steps", "stopped"):
        assert getattr(f, key) == ph[key], key
    assert f.found and 0.8 < f.phi_j < 0.9 and f.gamma == c.strain
    assert c == jamscope.load(str(s))
    mine = jamscope.measure(c)
    for key in ("strain", "strain_origin", "step", "protocol", "iterations", "stop_reason",
                "phi", "pressure"):
        assert mine[key] == shown[key], key


@pytest.mark.parametrize("call, message", [
    (lambda c: jamscope.train(c, phimax=5), "train: key 'phimax' must be (0, 4], got 5"),
    (lambda c: jamscope.train(c, phimax=0.8), "train: phimax = 0.8 must be above the current phi"),
    (lambda c: jamscope.train(c, dphi_up=0), "train: key 'dphi_up' must be > 0, got 0"),
    (lambda c: jamscope.train(c, stabilize="yes"),
     "train: stabilize must be one of shear, none, got 'yes'"),
    (lambda c: jamscope.train(c, frame_every=-1), "train: key 'frame_every' must be >= 0"),
    (lambda c: jamscope.jam(c, u_jam=0), "jam: key 'u_jam' must be > 0, got 0"),
    (lambda c: jamscope.phi_j(c, dphi_fine=-1), "phij: key 'dphi_fine' must be > 0, got -1"),
    (lambda c: jamscope.prepare(c, dphi=1), "prepare: key 'dphi' must be [-0.5, 0.5], got 1"),
    (lambda c: jamscope.prepare(c, dphi=1e-3),
     "prepare: expected the result of jamscope.train() or jam()"),
])
def test_bad_keys_are_refused_before_anything_runs(call, message):
    c = jamscope.packing(n=64, phi=0.8395, seed=2)
    start = c.copy()
    with pytest.raises((ValueError, TypeError)) as e:
        call(c)
    assert message in str(e.value)
    assert c == start


def test_prepare_needs_a_phi_j0():
    c = jamscope.packing(n=64, phi=0.8395, seed=2)
    stopped = jamscope.train(c, **FAST, frame_every=1, callback=lambda record: False)
    assert stopped.stopped and stopped.at_phi_j0 is None
    with pytest.raises(ValueError, match="prepare: phi_J0 unknown"):
        jamscope.prepare(stopped, dphi=1e-3)
    with pytest.raises(TypeError):
        jamscope.prepare(stopped)  # dphi is required, as in the console


def test_train_callback_sees_the_frames():
    c = jamscope.packing(n=64, phi=0.8395, seed=2)
    seen = []
    r = jamscope.train(c, **FAST, frame_every=50, callback=seen.append)
    steps = [s["step"] for s in seen]
    assert steps == list(range(50, r.steps, 50)) + [r.steps]  # every 50th, and the end
    for s in seen:  # the state of that step of the curve
        assert s["phi"] == pytest.approx(r.curve["phi"][s["step"] - 1], abs=1e-12)
        assert s["energy"] == pytest.approx(r.curve["energy"][s["step"] - 1], rel=1e-12)


def test_ctrl_c_stops_a_training():
    c = jamscope.packing(n=1000, phi=0.8395, seed=5)
    start = c.copy()
    timer = threading.Timer(0.5, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        jamscope.train(c)  # the paper's training: minutes at this size
    timer.join()
    assert c != start and np.isfinite(c.positions).all()
    assert start.phi <= c.phi < 1.2  # compressed part of the way, a consistent state
    assert np.isfinite(jamscope.measure(c)["pressure"])
