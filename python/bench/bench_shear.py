#!/usr/bin/env python3
"""A 300-step AQS run from Python against the same run through the console, side by side.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_shear.py [--repeats 5]
        [--console build/tui/jamscope] [--n 1156] [--phi 0.90] [--steps 300]

The start state (a random packing at phi, minimised) is made once and saved as a checkpoint;
every run starts from it: the console as `jamscope -c "load START; shear to=S dgamma=1e-3
--json"`, Python as `jamscope.shear(jamscope.load(START), to=S, dgamma=1e-3)`, in turn (the
order reversed every other repeat), so a load on the shared box falls on both. The console's time of the shear is its process time
minus that of `load START` alone (startup and the load; the median of as many runs); Python's
is the call itself (perf_counter), and once more with a per-step callback that reads
sigma_xy. On a shared box the wall clock includes waiting for a core; the CPU time (user +
system of every thread: the console's process, Python's process_time()) does not, and is
printed beside it. Printed: every run, the medians, the ratios, and the FIRE iteration counts and final
sigma_xy of each, which must agree (the same work, the same bits).
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import jamscope


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def console_run(exe, script):
    """(wall s, CPU s (user + system, every thread), the last JSON report)."""
    c0, t0 = children_cpu(), time.perf_counter()
    out = subprocess.run([exe, "-c", script], check=True, capture_output=True, text=True)
    elapsed, cpu = time.perf_counter() - t0, children_cpu() - c0
    reports = [json.loads(l) for l in out.stdout.splitlines() if l.startswith("{")]
    return elapsed, cpu, (reports[-1] if reports else None)


def timed(f):
    """(wall s, CPU s of this process (every thread: the engine's worker and the thread that
    waits for it), f())."""
    c0, t0 = time.process_time(), time.perf_counter()
    out = f()
    return time.perf_counter() - t0, time.process_time() - c0, out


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
        print("wall-clock seconds, then CPU seconds (user + system, all threads) in brackets")
        print(f"{'run':>4} {'console':>15} {'load-only':>13} {'python':>15} "
              f"{'python+cb':>15} {'iters con':>10} {'iters py':>9} {'iters cb':>9}")
        rows = []
        for k in range(a.repeats):
            def console():
                return console_run(exe, f"load {start}"), console_run(exe, shear_line)

            def python():
                x = jamscope.load(start)
                return timed(lambda: jamscope.shear(x, to=to, dgamma=a.dgamma))

            def python_cb(seen):
                y = jamscope.load(start)
                return timed(lambda: jamscope.shear(
                    y, to=to, dgamma=a.dgamma, callback=lambda rec: seen.append(rec["sigma_xy"])))

            seen = []
            # Odd repeats run Python first, so a drift of the box's load favours neither.
            if k % 2 == 0:
                con = console()
                t_py, c_py, run = python()
                t_cb, c_cb, run_cb = python_cb(seen)
            else:
                t_cb, c_cb, run_cb = python_cb(seen)
                t_py, c_py, run = python()
                con = console()
            (base, c_base, _), (total, c_total, rep) = con
            it_py = int(run.records["iterations"].sum())
            it_cb = int(run_cb.records["iterations"].sum())
            if rep["iterations"] != it_py or rep["sigma_xy"] != run.records["sigma_xy"][-1]:
                print(f"  MISMATCH: console {rep['iterations']} iterations, sigma_xy "
                      f"{rep['sigma_xy']!r}; python {it_py}, {run.records['sigma_xy'][-1]!r}")
            if len(seen) != run_cb.steps + 1 or it_cb != it_py:
                print(f"  MISMATCH with the callback: {len(seen)} records, {it_cb} iterations")
            rows.append((total, base, t_py, t_cb, c_total, c_base, c_py, c_cb))
            print(f"{k:>4} {total:>6.2f} [{c_total:>6.2f}] {base:>5.2f} [{c_base:>5.2f}] "
                  f"{t_py:>6.2f} [{c_py:>6.2f}] {t_cb:>6.2f} [{c_cb:>6.2f}] "
                  f"{rep['iterations']:>10} {it_py:>9} {it_cb:>9}")

    med = [statistics.median(col) for col in zip(*rows)]
    for what, (total, base, py, cb) in (("wall", med[:4]), ("CPU", med[4:])):
        shear = total - base
        print(f"{what} medians: console {total:.3f} s - load-only {base:.3f} s = shear "
              f"{shear:.3f} s; python {py:.3f} s; python with callback {cb:.3f} s")
        print(f"  {what}: python / console = {py / shear:.3f} (target <= 1.05); callback "
              f"overhead = {100 * (cb / py - 1):+.1f}% (target < 5%)")


if __name__ == "__main__":
    main()
