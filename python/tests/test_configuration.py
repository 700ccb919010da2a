"""Configuration from numpy arrays: what is copied, and bad input refused by particle, whole."""
import math

import numpy as np
import pytest

import jamscope


def square_lattice(n_side=4, spacing=1.5):
    xy = np.array([[i * spacing + 0.25, j * spacing + 0.25]
                   for j in range(n_side) for i in range(n_side)], dtype=np.float64)
    return xy, np.ones(len(xy)), n_side * spacing


def test_round_trip_of_every_array():
    xy, d, l = square_lattice()
    d[::2] = 1.4
    species = (d > 1).astype(np.int64)
    images = np.zeros((len(xy), 2), dtype=np.int32)
    images[3] = [1, -2]
    c = jamscope.Configuration(xy, d, lx=l, ly=l + 1, strain=0.25, species=species, images=images)
    assert c.n == len(c) == 16
    assert np.array_equal(c.positions, xy) and c.positions.dtype == np.float64
    assert c.positions.shape == (16, 2)
    assert np.array_equal(c.diameters, d)
    assert np.array_equal(c.species, species)
    assert np.array_equal(c.images, images)
    assert (c.lx, c.ly, c.strain) == (l, l + 1, 0.25)
    area = np.pi / 4 * np.sum(d ** 2)
    assert c.phi == pytest.approx(area / (l * (l + 1)), rel=1e-15)


def test_arrays_read_back_are_copies():
    xy, d, l = square_lattice()
    c = jamscope.Configuration(xy, d, lx=l)
    xy[0, 0] = 3.0  # the input was copied in
    assert c.positions[0, 0] == 0.25
    p = c.positions
    p[1, 1] = 2.0  # and the property gives a copy out
    assert c.positions[1, 1] == 0.25
    c.positions = p  # setting replaces the whole array
    assert c.positions[1, 1] == 2.0


def test_default_species_labels_small_and_large():
    xy, d, l = square_lattice()
    d[5] = 1.4
    c = jamscope.Configuration(xy, d, lx=l)
    expected = np.zeros(16, dtype=np.int32)
    expected[5] = 1
    assert np.array_equal(c.species, expected)


def test_integer_positions_are_accepted():
    c = jamscope.Configuration(np.array([[0, 0], [2, 0], [0, 2], [2, 2]]), np.ones(4), lx=4)
    assert c.positions.dtype == np.float64 and c.positions[3, 1] == 2.0


@pytest.mark.parametrize("positions, message", [
    (np.zeros((16, 3)), "positions: shape (16, 3) is not (N, 2)"),
    (np.zeros(32), "positions: shape (32,) is not (N, 2)"),
    (np.zeros((16, 2), dtype=np.complex128), "positions: dtype complex128 is not a real number"),
    (np.array([["a", "b"]] * 16), "positions: dtype <U1 is not a real number"),
    ("not an array", "positions: dtype <U12 is not a real number"),
])
def test_wrong_shape_or_dtype_of_positions(positions, message):
    _, d, l = square_lattice()
    with pytest.raises(ValueError) as e:
        jamscope.Configuration(positions, d, lx=l)
    assert message in str(e.value)


@pytest.mark.parametrize("value, coordinate", [(math.nan, "x = nan"), (math.inf, "x = inf")])
def test_non_finite_position_names_the_particle(value, coordinate):
    xy, d, l = square_lattice()
    xy[5, 0] = value
    with pytest.raises(ValueError, match=f"positions: particle 5 has {coordinate}"):
        jamscope.Configuration(xy, d, lx=l)
    xy[5, 0] = 1.0
    xy[7, 1] = math.nan
    with pytest.raises(ValueError, match="positions: particle 7 has y = nan"):
        jamscope.Configuration(xy, d, lx=l)


@pytest.mark.parametrize("bad", [-1.0, 0.0, math.nan])
def test_non_positive_diameter_names_the_particle(bad):
    xy, d, l = square_lattice()
    d[2] = bad
    with pytest.raises(ValueError) as e:
        jamscope.Configuration(xy, d, lx=l)
    assert str(e.value).startswith("diameters: particle 2 has diameter ")
    assert "must be finite and > 0" in str(e.value)


def test_length_mismatches_and_labels():
    xy, d, l = square_lattice()
    with pytest.raises(ValueError, match=r"diameters: shape \(15,\) is not \(N,\) with N = 16"):
        jamscope.Configuration(xy, d[:-1], lx=l)
    with pytest.raises(ValueError, match="species: dtype float64 is not an integer type"):
        jamscope.Configuration(xy, d, lx=l, species=np.zeros(16))
    s = np.zeros(16, dtype=int)
    s[9] = -1
    with pytest.raises(ValueError, match="species: particle 9 has species -1"):
        jamscope.Configuration(xy, d, lx=l, species=s)
    with pytest.raises(ValueError, match=r"images: shape \(16,\) is not \(N, 2\)"):
        jamscope.Configuration(xy, d, lx=l, images=np.zeros(16, dtype=int))


def test_box_checks():
    xy, d, l = square_lattice()
    with pytest.raises(ValueError, match="lx = -1 must be finite and > 0"):
        jamscope.Configuration(xy, d, lx=-1)
    with pytest.raises(ValueError, match="strain = nan must be finite"):
        jamscope.Configuration(xy, d, lx=l, strain=math.nan)
    with pytest.raises(ValueError, match="smaller than twice the largest diameter"):
        jamscope.Configuration(xy, d * 4, lx=l)
    with pytest.raises(TypeError):
        jamscope.Configuration(xy, d)  # lx is required


def test_a_refused_change_leaves_the_configuration_as_it_was():
    xy, d, l = square_lattice()
    c = jamscope.Configuration(xy, d, lx=l)
    before = c.copy()
    bad = c.positions
    bad[4, 1] = math.nan
    with pytest.raises(ValueError, match="particle 4"):
        c.positions = bad
    with pytest.raises(ValueError, match=r"shape \(17, 2\)"):
        c.positions = np.zeros((17, 2))
    d_bad = c.diameters
    d_bad[0] = -2
    with pytest.raises(ValueError, match="particle 0"):
        c.diameters = d_bad
    with pytest.raises(ValueError, match="smaller than twice"):
        c.diameters = c.diameters * 10
    assert c == before


def test_copy_and_equality():
    xy, d, l = square_lattice()
    c = jamscope.Configuration(xy, d, lx=l)
    e = c.copy()
    assert e == c and e is not c
    e.strain = 0.5
    assert e != c and c.strain == 0
    assert (c == "text") is False
    w = jamscope.Configuration(xy + [l, 0], d, lx=l).wrapped()
    assert np.allclose(w.positions, xy) and np.array_equal(w.images[:, 0], np.ones(16))


def test_lees_edwards_shift():
    xy, d, l = square_lattice()
    c = jamscope.Configuration(xy, d, lx=l, strain=0.25)
    assert c.shift == 0.25 * l
    c.strain = 1.25  # gamma L_y modulo L_x
    assert c.shift == pytest.approx(0.25 * l, abs=1e-12)
