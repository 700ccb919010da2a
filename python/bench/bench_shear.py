#!/usr/bin/env python3
"""A 300-step AQS run from Python against the same run through the console, side by side.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_shear.py [--repeats 5]
        [--console build/tui/jamscope] [--n 1156] [--phi 0.90] [--steps 300]

The start state (a random packing at phi, minimised) is made once and saved as a checkpoint;
every run starts from it: the console as `jamscope -c "load START; shear to=S dgamma=1e-3
--json"`, Python as `jamscope.shear(jamscope.load(START), to=S, dgamma=1e-3)`, in turn, so a
load on the shared box falls on both. The console's time of the shear is its process time
minus that of `load START` alone (startup and the load; the median of as many runs); Python's
is the call itself (perf_counter), and once more with a per-step callback that reads
sigma_xy. Printed: every run, the medians, the ratios, and the FIRE iteration counts and final
sigma_xy of each, which must agree (the same work, the same bits).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import jamscope


def console_run(exe, script):
    t0 = time.perf_counter()
    out = subprocess.run([exe, "-c", script], check=True, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    reports = [json.loads(l) for l in out.stdout.splitlines() if l.startswith("{")]
    return elapsed, (reports[-1] if reports else None)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--console", default=os.path.join(here, "..", "..", "build", "tui",
                                                      "jamscope"))
    ap.add_argument("--n", type=int, default=1156)
    ap.add_argument("--phi", type=float, default=0.90)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--dgamma", type=float, default=1e-3)
    a = ap.parse_args()
    exe = os.path.abspath(a.console)
    if not os.access(exe, os.X_OK):
        sys.exit(f"bench_shear: no console executable at {exe} (build it, or --console PATH)")
    to = a.steps * a.dgamma

    with tempfile.TemporaryDirectory() as tmp:
        start = os.path.join(tmp, "start.ckpt")
        c = jamscope.packing(n=a.n, phi=a.phi, seed=1)
        r = jamscope.minimize(c)
        if not r.converged:
            sys.exit(f"bench_shear: the start state did not converge ({r.stop_reason})")
        jamscope.save(c, start)
        shear_line = f"load {start}; shear to={to:g} dgamma={a.dgamma:g} --json"
        print(f"AQS shear: N = {a.n}, phi = {a.phi}, {a.steps} steps of {a.dgamma:g} "
              f"(start minimised: {r.iterations} FIRE iterations); {a.repeats} repeats; "
              f"console {exe}")
        print(f"{'run':>4} {'console s':>10} {'load-only s':>11} {'python s':>9} "
              f"{'python+cb s':>11} {'iters con':>10} {'iters py':>9} {'iters cb':>9}")
        rows = []
        for k in range(a.repeats):
            base, _ = console_run(exe, f"load {start}")
            total, rep = console_run(exe, shear_line)
            x = jamscope.load(start)
            t0 = time.perf_counter()
            run = jamscope.shear(x, to=to, dgamma=a.dgamma)
            t_py = time.perf_counter() - t0
            seen = []
            y = jamscope.load(start)
            t0 = time.perf_counter()
            run_cb = jamscope.shear(y, to=to, dgamma=a.dgamma,
                                    callback=lambda rec: seen.append(rec["sigma_xy"]))
            t_cb = time.perf_counter() - t0
            it_py = int(run.records["iterations"].sum())
            it_cb = int(run_cb.records["iterations"].sum())
            if rep["iterations"] != it_py or rep["sigma_xy"] != run.records["sigma_xy"][-1]:
                print(f"  MISMATCH: console {rep['iterations']} iterations, sigma_xy "
                      f"{rep['sigma_xy']!r}; python {it_py}, {run.records['sigma_xy'][-1]!r}")
            if len(seen) != run_cb.steps + 1 or it_cb != it_py:
                print(f"  MISMATCH with the callback: {len(seen)} records, {it_cb} iterations")
            rows.append((total, base, t_py, t_cb))
            print(f"{k:>4} {total:>10.3f} {base:>11.3f} {t_py:>9.3f} {t_cb:>11.3f} "
                  f"{rep['iterations']:>10} {it_py:>9} {it_cb:>9}")

    med = [statistics.median(col) for col in zip(*rows)]
    console_shear = med[0] - med[1]
    print(f"medians: console {med[0]:.3f} s - load-only {med[1]:.3f} s = shear "
          f"{console_shear:.3f} s; python {med[2]:.3f} s; python with callback {med[3]:.3f} s")
    print(f"python / console = {med[2] / console_shear:.3f} (target <= 1.05); "
          f"callback overhead = {100 * (med[3] / med[2] - 1):+.1f}% (target < 5%)")


if __name__ == "__main__":
    main()
