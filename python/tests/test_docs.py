"""The example of docs/python.md runs as written."""
import os
import pathlib
import re

from conftest import ROOT


def test_the_documented_example_runs(tmp_path):
    text = (ROOT / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "docs/python.md has no python example"
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        exec(compile(blocks[0], "docs/python.md", "exec"), {})
    finally:
        os.chdir(cwd)
    assert (tmp_path / "sheared.h5").stat().st_size > 0
    assert pathlib.Path(tmp_path / "sheared.png").read_bytes()[:4] == b"\x89PNG"
