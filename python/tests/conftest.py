"""Shared fixtures of the jamscope module's tests (run by ctest with PYTHONPATH=build/python)."""
import os
import pathlib

import pytest

import jamscope

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def relaxed():
    """A small minimised packing (do not change it: tests take .copy())."""
    c = jamscope.packing(n=64, phi=0.86, seed=3)
    assert jamscope.minimize(c).converged
    return c


@pytest.fixture(scope="session")
def console():
    """The jamscope executable of this build (ctest sets JAMSCOPE_EXE)."""
    exe = os.environ.get("JAMSCOPE_EXE")
    if exe == "":
        pytest.skip("built without the console (JAM_BUILD_TUI=OFF)")
    if exe is None:  # run by hand from the checkout
        exe = str(ROOT / "build" / "tui" / "jamscope")
        if not os.path.exists(exe):
            pytest.skip("no console executable (build/tui/jamscope) to compare with")
    elif not os.path.exists(exe):
        pytest.fail(f"JAMSCOPE_EXE={exe} does not exist")
    return exe
