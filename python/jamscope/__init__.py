"""jamscope from Python: the engine, storage and renderer of jamscope on numpy arrays.

    import jamscope
    c = jamscope.packing(n=256, phi=0.86, seed=1)     # the console's `packing random`
    r = jamscope.minimize(c)                          # FIRE + Newton, in place
    run = jamscope.shear(c, to=0.02, dgamma=1e-3)     # athermal quasi-static shear, in place
    run.records["sigma_xy"], run.records["strain"]    # numpy arrays, one entry per step
    jamscope.measure(c)["pressure"]
    jamscope.save(c, "sheared.h5"); jamscope.render(c, path="sheared.png")

Keyword names, defaults and range checks are those of the console's commands of the same
names (one key table, engine/keys.hpp). minimize, shear, train, jam and phi_j change the
Configuration they are given; they and prepare run with the GIL released. Ctrl-C stops them at the engine's next safe point, leaves the configuration where the run
stopped (a consistent state) and raises KeyboardInterrupt. Engine input errors raise
jamscope.InputError (a ValueError) with the console's message.
"""
from ._core import (Configuration, InputError, ProtocolError, RunFile, contacts, d2min,
                    force_stats, jam, load, measure, minimize, observable_fields, packing, phi_j,
                    prepare, render, rigidity, save, shear, sweep, train, version)
from ._results import (MinimizeResult, PhiJResult, PrepareResult, ShearResult, SweepResult,
                       TrainResult)

__all__ = ["Configuration", "RunFile", "InputError", "ProtocolError", "MinimizeResult",
           "PrepareResult", "ShearResult", "TrainResult", "PhiJResult", "SweepResult",
           "packing", "minimize", "shear", "train", "jam", "prepare", "phi_j", "sweep", "measure",
           "observable_fields", "contacts", "rigidity", "d2min", "force_stats", "load", "save",
           "render", "version"]
