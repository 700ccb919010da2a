"""docs/examples/tutorial.py (the tutorial of docs/python.md) runs and writes sane outputs."""
import json
import os
import subprocess
import sys

from conftest import ROOT


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_tutorial_runs_and_its_outputs_are_sane(tmp_path):
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise AssertionError("the tutorial plots with matplotlib: tools/install-deps installs "
                             "python3-matplotlib")
    script = ROOT / "docs" / "examples" / "tutorial.py"
    out = subprocess.run([sys.executable, str(script), str(tmp_path)], capture_output=True,
                         text=True, timeout=240, env=dict(os.environ))
    assert out.returncode == 0, out.stderr
    assert "phi_J0 =" in out.stdout and "rigid clusters:" in out.stdout
    s = json.loads((tmp_path / "summary.json").read_text())
    assert 0.8 < s["phi_j0"] < 0.9
    assert abs(s["phi"] - (s["phi_j0"] + 1e-2)) < 1e-9
    assert s["steps"] == 150 and abs(s["strain"] - 0.3) < 1e-9
    assert 0 < s["yield_stress"] < s["pressure"]  # a flowing packing: sigma_Y below P
    assert s["plastic_events"] > 0 and s["largest_cluster"] >= 0
    assert s["d2min_max"] >= 0
    assert png_size(tmp_path / "stress_strain.png") == (700, 450)
    assert png_size(tmp_path / "rigid.png") == (1000, 640)
    assert png_size(tmp_path / "d2min.png") == (640, 640)
