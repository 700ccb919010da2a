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
    with pytest.raises(ValueError, match="render: color must be one of species, pressure"):
        jamscope.render(relaxed, color="d2min")
    with pytest.raises(ValueError, match=r"render: key 'width' must be \[16, 4096\], got 8"):
        jamscope.render(relaxed, width=8)
    with pytest.raises(ValueError, match="zoom=64 is not a particle"):
        jamscope.render(relaxed, zoom=64)
