"""packing, minimize, shear, measure: the console's defaults and checks, the engine's field
tables, the GIL released and Ctrl-C honoured."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import jamscope


def test_packing_is_the_console_packing():
    c = jamscope.packing(n=100, phi=0.84, seed=7)
    assert c.n == 100 and c.phi == pytest.approx(0.84, rel=1e-14)
    assert np.count_nonzero(c.species) == 50
    assert set(np.unique(c.diameters)) == {1.0, 1.4}
    assert c == jamscope.packing(n=100, phi=0.84, seed=7)  # same seed, same bits
    assert c != jamscope.packing(n=100, phi=0.84, seed=8)
    default = jamscope.packing()
    assert default.n == 1156 and default.phi == pytest.approx(0.8395, rel=1e-14)


@pytest.mark.parametrize("kwargs, message", [
    (dict(n=3), "packing: key 'n' must be [6, 1e+07], got 3"),
    (dict(phi=5), "packing: key 'phi' must be (0, 4], got 5"),
    (dict(phi=0), "packing: key 'phi' must be (0, 4], got 0"),
    (dict(ratio=0.5), "packing: key 'ratio' must be [1, 100], got 0.5"),
    (dict(seed=-1), "packing: key 'seed' must be [0, 9e+18], got -1"),
])
def test_packing_ranges_in_the_console_words(kwargs, message, console):
    with pytest.raises(ValueError) as e:
        jamscope.packing(**kwargs)
    assert str(e.value) == message
    import subprocess
    line = "packing random " + " ".join(f"{k}={v}" for k, v in kwargs.items())
    out = subprocess.run([console, "-c", line], capture_output=True, text=True)
    assert out.returncode != 0
    assert message.replace("packing:", "packing random:") in out.stderr


def test_minimize_converges_and_reports(relaxed):
    c = jamscope.packing(n=64, phi=0.86, seed=3)
    r = jamscope.minimize(c)
    assert r.reason == r.stop_reason == "converged" and r.converged
    assert r.iterations > 0 and r.minimizer == "fire+newton"
    assert r.mean_force < 1e-14
    assert r.energy == jamscope.measure(c)["energy"] > 0
    assert c == relaxed  # in place, and deterministic
    again = jamscope.minimize(c)  # already at the minimum
    assert again.converged and again.iterations <= 1


def test_minimize_checks():
    c = jamscope.packing(n=64, phi=0.86, seed=3)
    with pytest.raises(ValueError, match="minimize: algorithm must be one of fire2"):
        jamscope.minimize(c, algorithm="sgd")
    with pytest.raises(ValueError, match="minimize: key 'tolerance' must be > 0, got -1"):
        jamscope.minimize(c, tolerance=-1)
    with pytest.raises(ValueError, match="stabilize must be one of none, shear"):
        jamscope.minimize(c, stabilize="yes")
    with pytest.raises(TypeError, match="expected a jamscope.Configuration"):
        jamscope.minimize("c")
    assert c == jamscope.packing(n=64, phi=0.86, seed=3)  # nothing ran


def test_minimize_at_max_iterations_and_with_fire_alone():
    c = jamscope.packing(n=64, phi=0.86, seed=3)
    r = jamscope.minimize(c, max_iterations=5)
    assert r.stop_reason == "max_iterations" and r.iterations == 5
    r = jamscope.minimize(c, minimizer="fire")
    assert r.converged and r.newton_solves == 0 and not r.newton_finish


def test_shear_records_are_the_engine_field_table(relaxed):
    c = relaxed.copy()
    run = jamscope.shear(c, to=0.005, dgamma=1e-3)
    assert run.steps == 5 and not run.stopped and run.failure == "" and run.mode == "shear"
    table = [f["name"] for f in jamscope.observable_fields() if f["record"]]
    assert list(run.records) == ["step"] + table + ["strain"]
    for name in ("strain", "gamma", "sigma_xy", "pressure", "energy", "z", "plastic"):
        assert len(run.records[name]) == 6, name
    assert run.records["plastic"].dtype == np.bool_
    assert run.records["step"].dtype == np.int64
    assert np.allclose(run.records["strain"], np.arange(6) * 1e-3, rtol=0, atol=1e-15)
    assert c.strain == pytest.approx(0.005, abs=1e-15)
    last = jamscope.measure(c)
    assert run.records["sigma_xy"][-1] == last["sigma_xy"]
    assert run.records["pressure"][-1] == last["pressure"]
    assert run.g_slope is None and run.yield_stress is None


def test_shear_paper_schedule_gives_the_slope(relaxed):
    c = relaxed.copy()
    run = jamscope.shear(c, to=2e-7)
    assert run.records["strain"][1] == pytest.approx(1e-7, rel=1e-12)
    assert run.g_slope == pytest.approx(
        (run.records["sigma_xy"][1] - run.records["sigma_xy"][0]) / 1e-7, rel=1e-12)


def test_cyclic_shear_returns_to_zero_strain(relaxed):
    c = relaxed.copy()
    run = jamscope.shear(c, cyclic=True, amplitude=2e-3, dgamma=1e-3)
    assert run.mode == "cyclic" and run.steps == 8
    assert run.records["strain"].max() == pytest.approx(2e-3)
    assert run.records["strain"][-1] == pytest.approx(0, abs=1e-15)


@pytest.mark.parametrize("kwargs, message", [
    (dict(), "shear: needs to=STRAIN"),
    (dict(to=-1), "shear: key 'to' must be > 0, got -1"),
    (dict(to=0.1, amplitude=0.1), "shear: amplitude= needs cyclic=True"),
    (dict(cyclic=True), "shear: cyclic shear needs amplitude=A"),
    (dict(to=0.1, per_decade=0), "shear: key 'per_decade' must be [1, 1000], got 0"),
])
def test_shear_checks(relaxed, kwargs, message):
    c = relaxed.copy()
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace("[", r"\[")):
        jamscope.shear(c, **kwargs)
    assert c == relaxed


def test_measure_keys_are_the_show_fields(relaxed):
    m = jamscope.measure(relaxed)
    shown = [f["name"] for f in jamscope.observable_fields() if f["show"]]
    assert list(m) == shown + ["strain", "strain_origin", "step", "protocol", "stress", "lx",
                               "ly"]
    assert m["n"] == 64 and m["phi"] == relaxed.phi
    s = m["stress"]
    assert s.shape == (2, 2) and s[0, 1] == m["sigma_xy"] == s[1, 0]
    assert m["pressure"] == pytest.approx(-(s[0, 0] + s[1, 1]) / 2, rel=1e-14)
    assert m["z"] > 3 and m["pressure"] > 0


def test_long_calls_release_the_gil():
    c = jamscope.packing(n=2000, phi=0.86, seed=1)
    worker = threading.Thread(target=jamscope.minimize, args=(c,), kwargs=dict(minimizer="fire"))
    ticks = 0
    worker.start()
    t0 = time.perf_counter()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.perf_counter() - t0
    worker.join()
    assert elapsed > 0.2, "the minimisation was too short to tell"
    assert ticks > 0.2 * elapsed / 0.001  # this thread ran while the engine did


def test_ctrl_c_stops_a_long_call_and_leaves_a_consistent_state():
    c = jamscope.packing(n=4000, phi=0.86, seed=2)
    start = c.copy()
    timer = threading.Timer(0.3, os.kill, args=(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        jamscope.minimize(c, minimizer="fire")
    elapsed = time.perf_counter() - t0
    timer.join()
    assert elapsed < 5, f"the stop took {elapsed:.1f} s"
    assert c != start  # where the run stopped ...
    assert np.isfinite(c.positions).all()
    m = jamscope.measure(c)  # ... a state that measures and relaxes on
    assert m["energy"] < jamscope.measure(start)["energy"]
    assert jamscope.minimize(c, max_iterations=10).iterations == 10


def test_ctrl_c_during_shear():
    c = jamscope.packing(n=1500, phi=0.86, seed=4)
    jamscope.minimize(c)
    start = c.copy()
    timer = threading.Timer(0.3, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        jamscope.shear(c, to=10, dgamma=1e-3)
    timer.join()
    assert 0 < c.strain < 10 and c != start
    assert np.isfinite(jamscope.measure(c)["sigma_xy"])


def test_shear_callback_sees_every_record(relaxed):
    c = relaxed.copy()
    seen = []
    run = jamscope.shear(c, to=0.004, dgamma=1e-3, callback=seen.append)
    assert [r["step"] for r in seen] == list(range(5))
    assert [r["sigma_xy"] for r in seen] == list(run.records["sigma_xy"])
    assert [r["strain"] for r in seen] == list(run.records["strain"])
    assert set(seen[0]) == {f["name"] for f in jamscope.observable_fields()
                            if f["record"]} | {"step", "strain"}
    every = []
    jamscope.shear(relaxed.copy(), to=0.005, dgamma=1e-3, frame_every=2, callback=every.append)
    assert [r["step"] for r in every] == [0, 2, 4, 5]


def test_shear_callback_can_stop_the_run_and_its_errors_are_raised(relaxed):
    c = relaxed.copy()
    run = jamscope.shear(c, to=0.01, dgamma=1e-3, callback=lambda r: r["step"] < 3)
    assert run.stopped and run.steps == 3
    assert c.strain == pytest.approx(0.003, abs=1e-15)

    def broken(record):
        if record["step"] == 2:
            raise RuntimeError("my observable failed")

    c = relaxed.copy()
    with pytest.raises(RuntimeError, match="my observable failed"):
        jamscope.shear(c, to=0.01, dgamma=1e-3, callback=broken)
    assert c.strain == pytest.approx(0.002, abs=1e-15)  # where it stopped
    with pytest.raises(TypeError, match="callback must be callable"):
        jamscope.shear(relaxed.copy(), to=0.01, callback=3)
