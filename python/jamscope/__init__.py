"""jamscope from Python: the engine, storage and renderer of jamscope on numpy arrays.

    import jamscope
    c = jamscope.packing(n=256, phi=0.86, seed=1)     # the console's `packing random`
    r = jamscope.minimize(c)                          # FIRE + Newton, in place
    run = jamscope.shear(c, to=0.02, dgamma=1e-3)     # athermal quasi-static shear, in place
    run.records["sigma_xy"], run.records["strain"]    # numpy arrays, one entry per step
    jamscope.measure(c)["pressure"]
    jamscope.save(c, "sheared.h5"); jamscope.render(c, path="sheared.png")

Parameters, defaults and checks are those of the console's commands of the same names.
minimize and shear change the Configuration they are given and run with the GIL released;
Ctrl-C stops them at the engine's next safe point, leaves the configuration where the run
stopped (a consistent state) and raises KeyboardInterrupt. Engine input errors raise
jamscope.InputError (a ValueError) with the console's message.
"""
from dataclasses import dataclass
from typing import Dict, Optional

import numpy as _np

from ._core import (Configuration, InputError, ProtocolError, RunFile, contacts, load, measure,
                    observable_fields, packing, render, rigidity, save, version)
from . import _core

__all__ = ["Configuration", "RunFile", "InputError", "ProtocolError", "MinimizeResult", "ShearResult",
           "packing", "minimize", "shear", "measure", "observable_fields", "contacts", "rigidity",
           "load", "save", "render", "version"]


@dataclass(frozen=True)
class MinimizeResult:
    """How a minimisation ended (the fields of the console's `minimize --json`)."""
    stop_reason: str      # converged, max_iterations, stalled, non_finite, stopped
    iterations: int       # FIRE iterations
    newton_solves: int    # Newton linear solves of the finish (0: FIRE alone)
    minimizer: str        # fire+newton or fire
    newton_finish: bool   # a Newton finish reached the minimum
    mean_force: float     # mean |f_j| at the end (eps/sigma_S)
    energy: float         # U_tot / N (eps)
    pressure: float       # eps/sigma_S^2
    sigma_xy: float       # eps/sigma_S^2
    phi: float
    gamma: float          # box strain

    @property
    def reason(self) -> str:
        return self.stop_reason

    @property
    def converged(self) -> bool:
        return self.stop_reason == "converged"


@dataclass(frozen=True)
class ShearResult:
    """An AQS run. records: one numpy array per record field (the engine's shear record table:
    step, then the observables, e.g. gamma, sigma_xy, pressure, energy, z, plastic), plus
    strain (the applied strain, gamma - strain_origin); entry 0 is the relaxed start state."""
    records: Dict[str, _np.ndarray]
    steps: int
    stopped: bool
    failure: str                  # first non-converged step, if any
    strain_origin: float          # box strain the run started from
    g_slope: Optional[float]      # paper schedule only: sigma_xy slope at the first point
    yield_stress: Optional[float]  # runs longer than 0.2: mean sigma_xy past strain 0.2
    mode: str                     # shear, npshear or cyclic


def minimize(c, *, tolerance=1e-14, algorithm="fire2", stabilize="none", pressure=None,
             max_iterations=20000000, minimizer="fire+newton") -> MinimizeResult:
    """Relaxes c in place (the console's `minimize`): FIRE 2.0 with a Newton finish until the
    mean |f_j| < tolerance; stabilize="shear" relaxes the box strain too, pressure=P0 the area."""
    return MinimizeResult(**_core._minimize(
        c, tolerance=tolerance, algorithm=algorithm, stabilize=stabilize, pressure=pressure,
        max_iterations=max_iterations, minimizer=minimizer))


def shear(c, *, to=None, dgamma=None, dgamma_first=1e-7, gamma_switch=1e-3, dgamma_max=1e-3,
          per_decade=10, cyclic=False, amplitude=None, cycles=1, pressure=None,
          frame_every=1, callback=None) -> ShearResult:
    """Athermal quasi-static simple shear of c in place (the console's `shear`): to= applied
    strain; dgamma= constant steps, else the paper's schedule (log-spaced from dgamma_first to
    gamma_switch, then dgamma_max); cyclic=True with amplitude=, cycles=; pressure=P0 for
    constant-pressure AQS. callback(record), if given, is called with a dict of the record
    fields (step, strain, gamma, sigma_xy, ...) of the start state, every frame_every-th step and
    the last; returning False stops the run (result.stopped), an exception stops it and is
    raised."""
    return ShearResult(**_core._shear(
        c, to=to, dgamma=dgamma, dgamma_first=dgamma_first, gamma_switch=gamma_switch,
        dgamma_max=dgamma_max, per_decade=per_decade, cyclic=cyclic, amplitude=amplitude,
        cycles=cycles, pressure=pressure, frame_every=frame_every, callback=callback))
