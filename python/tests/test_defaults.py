"""The module's keys, defaults and ranges are the console's: read from `help COMMAND` and
`show params --json` of the console executable, so the two cannot drift apart unnoticed."""
import inspect
import json
import re
import subprocess

import pytest

import jamscope

# Python function, console command, console keys the function does not take (and why).
COMMANDS = [
    (jamscope.packing, "packing random", {}),
    (jamscope.minimize, "minimize", {}),
    (jamscope.shear, "shear", {"checkpoint": "files are written with save()",
                               "checkpoint_every": "", "continue": ""}),
    (jamscope.render, "render", {}),
]


def console_keys(console, command):
    """{key: (default text or None, range text or None)} of `help COMMAND`."""
    out = subprocess.run([console, "-c", f"help {command}"], check=True, capture_output=True,
                         text=True).stdout
    keys = {}
    for name, spec in re.findall(r"^  (\w+)=\S+  \((.*)\)$", out, re.M):
        parts = [p.strip() for p in spec.split(",")]
        default = next((p[len("default "):] for p in parts if p.startswith("default ")), None)
        rng = re.search(r"(\[[^]]*\]|\([^]]*\]|[<>]=? ?[-\d.e+]+)", spec)
        keys[name] = (default, rng.group(1) if rng else None)
    assert keys, out
    return keys


def python_defaults(f):
    try:
        return {k: p.default for k, p in inspect.signature(f).parameters.items()
                if p.default is not inspect.Parameter.empty}
    except ValueError:  # a compiled function: its signature line in the docstring
        line = f.__doc__.splitlines()[0]
        return {k: eval(v) for k, v in re.findall(r"(\w+): [\w.\[\]:<> ]+ = ([^,)]+)", line)}


def same(console_text, value):
    if isinstance(value, bool):
        return console_text == ("on" if value else "off")
    if isinstance(value, (int, float)):
        return float(console_text) == value
    return console_text == value


@pytest.mark.parametrize("f, command, skipped", COMMANDS, ids=[c[1] for c in COMMANDS])
def test_keys_and_defaults(console, f, command, skipped):
    keys = console_keys(console, command)
    params = json.loads(subprocess.run([console, "-c", "show params --json"], check=True,
                                       capture_output=True, text=True).stdout)
    mine = python_defaults(f)
    for key, (default, _) in keys.items():
        if key in skipped:
            continue
        assert key in mine, f"{command}: key {key} has no keyword in jamscope.{f.__name__}"
        if default is None:  # no default in the table: absent, or the session parameter's
            expected = params.get(key)
            assert mine[key] is None or same(expected, mine[key]), (key, mine[key], expected)
        elif command == "render" and key == "forces":
            assert mine[key] is None  # on, except over the colourings they would hide
        else:
            assert same(default, mine[key]), (command, key, default, mine[key])


def outside(rng):
    """Values just outside a console range text."""
    m = re.fullmatch(r"([\[(])([-\d.e+]+), ([-\d.e+]+)\]", rng)
    if m:
        lo, hi = float(m.group(2)), float(m.group(3))
        return [lo if m.group(1) == "(" else lo - 1, hi + 1]
    m = re.fullmatch(r"(>=?) ?([-\d.e+]+)", rng)
    lo = float(m.group(2))
    return [lo if m.group(1) == ">" else lo - 1]


@pytest.mark.parametrize("f, command, skipped", COMMANDS, ids=[c[1] for c in COMMANDS])
def test_ranges(console, relaxed, f, command, skipped):
    short = command.split()[0]
    checked = 0
    for key, (_, rng) in console_keys(console, command).items():
        if rng is None or key in skipped:
            continue
        for bad in outside(rng):
            if abs(bad) >= 1e15:  # seed's 9e18 + 1 is 9e18 in a double: not testable
                continue
            value = int(bad) if float(bad).is_integer() else bad
            args = () if f is jamscope.packing else (relaxed.copy(),)
            with pytest.raises(ValueError) as e:
                f(*args, **{key: value})
            assert f"{short}: key '{key}' must be {rng}, got" in str(e.value), (key, str(e.value))
            checked += 1
    assert checked >= 3
