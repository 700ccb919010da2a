"""load and save: every format storage writes, read back; errors as the console words them."""
import subprocess

import numpy as np
import pytest

import jamscope


@pytest.fixture
def sheared(relaxed):
    c = relaxed.copy()
    jamscope.shear(c, to=0.003, dgamma=1e-3)
    return c


@pytest.mark.parametrize("name", ["state.h5", "state.ckpt", "state.data", "state.xyz"])
def test_round_trip(sheared, tmp_path, name):
    path = tmp_path / name
    jamscope.save(sheared, str(path))
    back = jamscope.load(str(path))
    if name.endswith(".ckpt"):
        assert back == sheared  # a checkpoint is exact, images and unwrapped positions too
    else:  # the other forms store the wrapped cell
        w = sheared.wrapped()
        assert np.array_equal(back.positions, w.positions)
        assert np.array_equal(back.diameters, w.diameters)
        assert np.array_equal(back.species, w.species)
        assert (back.lx, back.ly, back.strain) == (w.lx, w.ly, w.strain)
    assert jamscope.measure(back)["sigma_xy"] == pytest.approx(
        jamscope.measure(sheared)["sigma_xy"], rel=1e-12)


def test_existing_files_are_kept_unless_overwrite(sheared, tmp_path):
    for name in ["a.h5", "a.ckpt", "a.data", "a.xyz"]:
        path = str(tmp_path / name)
        jamscope.save(sheared, path)
        with pytest.raises(jamscope.InputError):
            jamscope.save(sheared, path)
        jamscope.save(sheared, path, overwrite=True)


def test_run_file_frames(relaxed, tmp_path, console):
    path = tmp_path / "run.h5"
    script = (f"packing random n=64 phi=0.86 seed=3; minimize; dump {path}; "
              "shear to=0.003 dgamma=1e-3; dump stop")
    subprocess.run([console, "-c", script], check=True, capture_output=True)
    first = jamscope.load(str(path), frame=0)
    assert first == relaxed.wrapped()
    last = jamscope.load(str(path))
    assert last.strain == pytest.approx(0.003, abs=1e-15)
    with pytest.raises(jamscope.InputError, match="frame=99 does not exist"):
        jamscope.load(str(path), frame=99)


def test_load_errors_are_the_console_messages(tmp_path, console):
    bad = tmp_path / "bad.xyz"
    bad.write_text('3\nLattice="5 0 0 0 5 0 0 0 1" Properties=species:S:1:pos:R:3\nS 0 0 0\n')
    for path in [str(bad), str(tmp_path / "missing.xyz"), str(tmp_path / "x.unknown"),
                 str(tmp_path)]:
        with pytest.raises(jamscope.InputError) as e:
            jamscope.load(path)
        assert isinstance(e.value, ValueError)
        out = subprocess.run([console, "-c", f"load {path}"], capture_output=True, text=True)
        assert out.returncode != 0
        message = str(e.value)
        if "give format=" in message:  # the console adds where to read about it
            message = message.split("; give format=")[0]
        assert message in out.stderr, (message, out.stderr)


def test_format_checks(sheared, tmp_path):
    with pytest.raises(jamscope.InputError, match="format must be one of auto, h5, checkpoint"):
        jamscope.save(sheared, str(tmp_path / "a.csv"), format="csv")
    jamscope.save(sheared, str(tmp_path / "plain"), format="xyz")
    assert jamscope.load(str(tmp_path / "plain"), format="xyz").n == sheared.n


def test_lammps_atomic_needs_type_diameters(tmp_path):
    path = tmp_path / "atomic.data"
    path.write_text("LAMMPS data\n\n4 atoms\n1 atom types\n\n0 4 xlo xhi\n0 4 ylo yhi\n"
                    "-0.5 0.5 zlo zhi\n\nAtoms # atomic\n\n1 1 0.5 0.5 0\n2 1 2.5 0.5 0\n"
                    "3 1 0.5 2.5 0\n4 1 2.5 2.5 0\n")
    with pytest.raises(jamscope.InputError):
        jamscope.load(str(path))
    c = jamscope.load(str(path), diameters={1: 1.0})
    assert c.n == 4 and np.array_equal(c.diameters, np.ones(4))


def test_run_file_series_and_frames(relaxed, tmp_path, console):
    path = tmp_path / "run.h5"
    script = (f"packing random n=64 phi=0.86 seed=3; minimize; dump {path} every=2; "
              "shear to=0.004 dgamma=1e-3; dump stop")
    subprocess.run([console, "-c", script], check=True, capture_output=True)
    c = relaxed.copy()
    run = jamscope.shear(c, to=0.004, dgamma=1e-3)
    f = jamscope.RunFile(str(path))
    assert f.rows == 6 and f.frames == 3  # minimize, then shear steps 0..4 (every 2nd frame)
    assert {"gamma", "sigma_xy", "pressure", "strain_origin"} <= set(f.observables)
    shear_rows = slice(1, None)
    assert np.array_equal(f.series("sigma_xy")[shear_rows], run.records["sigma_xy"])
    strain = f.series("gamma") - f.series("strain_origin")
    assert np.array_equal(strain[shear_rows], run.records["strain"])
    assert f.text_series("protocol")[-1] == "shear"
    assert f.stress().shape == (6, 2, 2)
    assert np.array_equal(f.stress()[:, 0, 1], f.series("sigma_xy"))
    assert f.frame(-1) == c.wrapped() and f.frame(0) == relaxed.wrapped()
    with pytest.raises(IndexError, match="has 3 particle frames; frame 3 does not exist"):
        f.frame(3)
    with pytest.raises(KeyError, match="no series 'nonsense'"):
        f.series("nonsense")
    with pytest.raises(jamscope.InputError):
        jamscope.RunFile(str(tmp_path / "missing.h5"))
