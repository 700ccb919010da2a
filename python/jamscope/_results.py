"""The results the module's protocols return (made by jamscope._core from the engine's)."""
from dataclasses import dataclass
from typing import Any, Dict, Optional

import numpy as _np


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
        """The stop reason (stop_reason)."""
        return self.stop_reason

    @property
    def converged(self) -> bool:
        """The relaxation reached the tolerance."""
        return self.stop_reason == "converged"


@dataclass(frozen=True)
class PrepareResult(MinimizeResult):
    """The state at phi_J0 + dphi made by prepare(), and how its relaxation ended."""
    configuration: Any    # the new jamscope.Configuration
    phi_j0: float         # of the train/jam result it started from
    dphi: float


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


@dataclass(frozen=True)
class TrainResult:
    """A training (train) or decompression (jam) run: the fields of the console's
    `train --json`, the U(phi) curve (numpy arrays phi, energy, pressure, sigma_xy, iterations,
    compressing, one entry per relaxed state) and the states either side of phi_J0 (None when
    the run stopped or never reached phi_J0)."""
    phi_j0: float
    steps: int                    # relaxations
    iterations: int               # FIRE iterations
    newton_solves: int
    stopped: bool
    failure: str                  # a minimisation that did not converge, if any
    curve_points: int
    curve: Dict[str, _np.ndarray]
    at_phi_j0: Any                # Configuration: the first state with U < u_jam
    last_jammed: Any              # Configuration: the last state with U >= u_jam


@dataclass(frozen=True)
class PhiJResult:
    """phi_J(gamma) at fixed strain (the console's `phij --json`)."""
    found: bool
    phi_j: float
    gamma: float                  # the box strain it was found at
    steps: int
    stopped: bool


@dataclass(frozen=True)
class SweepResult:
    """An ensemble (sweep()): numpy records. points: one row per state point of each replica
    (replica, seed_index, seed, phi_max, phi_j0, dphi, phi, energy, pressure, sigma_xy, z,
    n_rattlers, g_hessian, bulk_hessian, g_slope, yield_stress, gamma_s); aggregate: one row
    per (phi_max, dphi), means and standard errors over the seeds (count, phi_j0, phi_j0_err,
    pressure, pressure_err, g_hessian, ...); replicas: one row per replica (replica,
    seed_index, seed, phi_max, phi_j0, seconds, stopped, failure)."""
    points: Dict[str, _np.ndarray]
    aggregate: Dict[str, _np.ndarray]
    replicas: Dict[str, _np.ndarray]
    workers: int                  # replicas run side by side
    threads_per_replica: int      # threads of each replica's force pass (cores beyond the replicas)
    stopped: bool
