"""sweep: the engine's ensemble runner on threads, its records as numpy arrays, the same
numbers as the console's `sweep --json` and the same bits on any number of threads."""
import json
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import jamscope

SMALL = dict(seeds=2, n=32, phimax=[0.9], dphi=[1e-3, 1e-2])


@pytest.fixture(scope="module")
def small():
    return jamscope.sweep(**SMALL, threads=2)


def test_records_are_numpy_rows(small):
    assert isinstance(small, jamscope.SweepResult) and not small.stopped
    assert small.workers == 2 and small.threads_per_replica == 1  # 4 replicas on 2 cores
    p = small.points
    assert len(p["replica"]) == 4  # 2 seeds x 1 phimax x 2 dphi
    assert sorted(set(p["dphi"])) == [1e-3, 1e-2]
    assert np.allclose(p["phi"], p["phi_j0"] + p["dphi"], atol=1e-12)
    assert (p["pressure"] > 0).all() and (p["g_hessian"] > 0).all()
    assert p["seed"].dtype == np.uint64 and p["n_rattlers"].dtype == np.int32
    r = small.replicas
    assert list(r["replica"]) == [0, 1] and (r["failure"] == "").all()
    assert (r["seconds"] > 0).all() and not r["stopped"].any()
    a = small.aggregate
    assert list(a["count"]) == [2, 2]
    for k, d in enumerate(a["dphi"]):
        rows = p["dphi"] == d
        assert a["pressure"][k] == pytest.approx(p["pressure"][rows].mean(), rel=1e-12)


def test_equals_the_console(small, console):
    out = subprocess.run([console, "-c", "sweep seeds=2 n=32 phimax=0.9 dphi=1e-3,1e-2 "
                          "threads=2 --json"], check=True, capture_output=True, text=True)
    theirs = [json.loads(l) for l in out.stdout.splitlines() if l.startswith("{")][-1]
    a = small.aggregate
    assert len(theirs["points"]) == len(a["dphi"])
    for k, t in enumerate(theirs["points"]):
        assert (a["phi_max"][k], a["dphi"][k], a["count"][k]) == (t["phimax"], t["dphi"],
                                                                   t["count"])
        for mine, key in (("phi_j0", "phi_j0"), ("phi_j0_err", "phi_j0_err"),
                          ("pressure", "pressure"), ("pressure_err", "pressure_err"),
                          ("g_hessian", "g"), ("g_hessian_err", "g_err"), ("z", "z"),
                          ("z_err", "z_err")):
            assert a[mine][k] == t[key], (k, key)


def test_the_thread_count_does_not_change_the_bits(small):
    one = jamscope.sweep(**SMALL, threads=1)
    for key in small.points:
        assert np.array_equal(one.points[key], small.points[key], equal_nan=True), key


@pytest.mark.parametrize("kwargs, message", [
    (dict(seeds=0), "sweep: key 'seeds' must be [1, 100000], got 0"),
    (dict(threads=-1), "sweep: key 'threads' must be [0, 1024], got -1"),
    (dict(phimax=[]), "sweep: phimax= needs at least one value"),
    (dict(phimax=[0.8]), "phimax 0.800000 must be above the start density"),
    (dict(dphi=[0.7]), "dphi 0.700000 must be in (-0.5, 0.5)"),
    (dict(np=1e-3), "sweep: np= shears at constant pressure: give to=GAMMA"),
    (dict(dgamma=0), "sweep: key 'dgamma' must be > 0, got 0"),
])
def test_checks(kwargs, message):
    with pytest.raises(ValueError) as e:
        jamscope.sweep(**{**SMALL, **kwargs})
    assert message in str(e.value)
    with pytest.raises(TypeError):
        jamscope.sweep(phimax="1.2")  # a list of numbers


def test_ctrl_c_stops_the_sweep():
    timer = threading.Timer(0.5, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        jamscope.sweep(seeds=4, n=400, threads=2)  # the paper's training: minutes
    timer.join()
