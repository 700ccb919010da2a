"""render: an RGB array of the requested size whose picture is the packing."""
import numpy as np
import pytest

import jamscope


def test_rgb_array_and_png(relaxed, tmp_path):
    path = tmp_path / "state.png"
    img = jamscope.render(relaxed, width=240, height=200, path=str(path))
    assert img.shape == (200, 240, 3) and img.dtype == np.uint8
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_disk_area_fraction_is_phi(relaxed):
    # No overlay, no images outside the cell, no bonds: the share of disk-coloured pixels inside
    # the drawn cell is close to phi (disks overlap by ~1e-3, antialiased edges).
    img = jamscope.render(relaxed, width=400, height=400, overlay=False, forces=False,
                          rattlers=True, color="fixed", images=True).astype(int)
    fixed = np.array([120, 160, 210])
    grey = np.array([200, 200, 200])
    disk = (np.abs(img - fixed).sum(axis=2) < 40) | (np.abs(img - grey).sum(axis=2) < 40)
    white = (img == 255).all(axis=2)
    inside = disk.sum() / (disk.sum() + white.sum())
    assert inside == pytest.approx(relaxed.phi, abs=0.08)


def test_colourings_differ_and_checks(relaxed):
    a = jamscope.render(relaxed, width=64, height=64, overlay=False)
    b = jamscope.render(relaxed, width=64, height=64, overlay=False, color="pressure")
    assert not np.array_equal(a, b)
    assert np.array_equal(a, jamscope.render(relaxed, width=64, height=64, overlay=False))
    with pytest.raises(ValueError, match="render: color must be one of species, pressure, z, "
                                         "nonaffine, fixed, rigid, d2min, got 'heat'"):
        jamscope.render(relaxed, color="heat")
    with pytest.raises(ValueError, match="render: color='d2min' compares with an earlier state"):
        jamscope.render(relaxed, color="d2min")
    with pytest.raises(ValueError, match=r"render: key 'width' must be \[16, 4096\], got 8"):
        jamscope.render(relaxed, width=8)
    with pytest.raises(ValueError, match="zoom=64 is not a particle"):
        jamscope.render(relaxed, zoom=64)


def test_history_panel_and_the_two_state_colourings(relaxed, tmp_path):
    c = relaxed.copy()
    before = c.copy()
    run = jamscope.shear(c, to=0.02, dgamma=1e-3)
    plain = jamscope.render(c, width=480, height=320)
    panel = jamscope.render(c, width=480, height=320, history=run)
    assert panel.shape == plain.shape and not np.array_equal(plain, panel)
    # A dict of arrays draws the same panel as the result it came from.
    same = jamscope.render(c, width=480, height=320,
                           history={k: run.records[k] for k in ("strain", "sigma_xy", "plastic")})
    assert np.array_equal(panel, same)
    species = jamscope.render(c, width=96, height=96, overlay=False)
    for color in ("d2min", "nonaffine"):
        img = jamscope.render(c, width=96, height=96, overlay=False, color=color,
                              reference=before, path=str(tmp_path / f"{color}.png"))
        assert not np.array_equal(img, species), color
        assert (tmp_path / f"{color}.png").read_bytes()[:4] == b"\x89PNG"
    # Against itself nothing moved: a different picture from the sheared comparison.
    still = jamscope.render(c, width=96, height=96, overlay=False, color="d2min", reference=c)
    moved = jamscope.render(c, width=96, height=96, overlay=False, color="d2min",
                            reference=before)
    assert not np.array_equal(still, moved)


def test_history_and_reference_checks(relaxed):
    with pytest.raises(ValueError, match="render: history has no 'sigma_xy'"):
        jamscope.render(relaxed, history={"strain": np.zeros(3)})
    with pytest.raises(ValueError, match=r"history\['sigma_xy'\] has 2 entries, strain has 3"):
        jamscope.render(relaxed, history={"strain": np.zeros(3), "sigma_xy": np.zeros(2)})
    with pytest.raises(ValueError, match="history entry 1 is not finite"):
        jamscope.render(relaxed, history={"strain": [0, np.nan], "sigma_xy": [0, 0]})
    other = jamscope.packing(n=100, phi=0.86, seed=1)
    with pytest.raises(ValueError, match="reference has 100 particles, c has 64"):
        jamscope.render(relaxed, color="d2min", reference=other)
    with pytest.raises(TypeError, match="expected a jamscope.Configuration"):
        jamscope.render(relaxed, color="d2min", reference="before")
