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


def public_names():
    import jamscope
    return [n for n in jamscope.__all__ if n != "version"]


def test_every_public_name_has_a_docstring():
    import jamscope
    for name in public_names():
        obj = getattr(jamscope, name)
        doc = (obj.__doc__ or "").strip()
        # A compiled function's docstring starts with its signature line; the text is after it.
        lines = [l for l in doc.splitlines() if l.strip() and not l.startswith(name + "(")]
        assert len(" ".join(lines)) > 40, f"jamscope.{name} has no docstring beyond its signature"


def test_the_reference_mentions_every_public_name():
    text = (ROOT / "docs" / "python.md").read_text()
    missing = [n for n in public_names() if f"`{n}" not in text]
    assert not missing, f"docs/python.md does not mention {missing}"
