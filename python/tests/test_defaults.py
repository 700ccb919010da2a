"""The module's keys, defaults and ranges are the console's. Both are built from one key table
(engine/keys.hpp); this reads them back from `help COMMAND` and `show params --json` of the
console executable, so a key the module adds, drops or checks differently shows here."""
import inspect
import json
import re
import subprocess

import pytest

import jamscope

# Python function, console command, console keys the function does not take (and why).
CHECKPOINTS = {"checkpoint": "files are written with save()", "checkpoint_every": "",
               "continue": ""}
COMMANDS = [
    (jamscope.packing, "packing random", {}),
    (jamscope.minimize, "minimize", {}),
    (jamscope.shear, "shear", CHECKPOINTS),
    (jamscope.train, "train", CHECKPOINTS),
    (jamscope.jam, "jam", {}),
    (jamscope.prepare, "prepare", {}),
    (jamscope.phi_j, "phij", {}),
    (jamscope.render, "render", {}),
    (jamscope.sweep, "sweep", {"out": "files are written with save()", "states": "",
                               "trained": "", "resume": ""}),
    (jamscope.rigidity, "analyze rigidity", {}),
    (jamscope.d2min, "analyze d2min", {"from": "the configurations are the arguments",
                                       "to": ""}),
    (jamscope.force_stats, "analyze forces", {"plot": "a terminal or PNG plot: matplotlib",
                                              "log": "", "width": "", "height": ""}),
]
# What the range test passes before the keys: the configurations (a trained state for prepare
# is not needed, the keys are checked first).
ARGS = {"analyze d2min": 2, "packing random": 0, "sweep": 0}


def console_keys(console, command):
    """{key: (default text or None, range text or None, required)} of `help COMMAND`."""
    out = subprocess.run([console, "-c", f"help {command}"], check=True, capture_output=True,
                         text=True).stdout
    keys = {}
    for name, spec in re.findall(r"^  (\w+)=\S+  \((.*)\)$", out, re.M):
        parts = [p.strip() for p in spec.split(",")]
        default = next((p[len("default "):] for p in parts if p.startswith("default ")), None)
        rng = re.search(r"(\[[^]]*\]|\([^]]*\]|[<>]=? ?[-\d.e+]+)", spec)
        keys[name] = (default, rng.group(1) if rng else None, "required" in parts)
    assert keys, out
    return keys


NO_DEFAULT = object()


def python_keywords(f):
    """{keyword: default, or NO_DEFAULT} of f's keyword-only arguments."""
    try:
        return {k: (NO_DEFAULT if p.default is inspect.Parameter.empty else p.default)
                for k, p in inspect.signature(f).parameters.items()
                if p.kind == inspect.Parameter.KEYWORD_ONLY}
    except ValueError:  # a compiled function: its signature line in the docstring
        line = f.__doc__.splitlines()[0]
        keywords = line[line.index("*, ") + 3:line.rindex(")")]
        out = {}
        for name, default in re.findall(r"(\w+): [\w.\[\]:<> ]+?(?: = ([^,]+))?(?:, |$)",
                                        keywords):
            out[name] = eval(default) if default else NO_DEFAULT
        return out


def same(console_text, value):
    if isinstance(value, (list, tuple)):  # the console's comma-separated lists
        return [float(x) for x in console_text.split(",")] == list(value)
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
    mine = python_keywords(f)
    assert mine, f.__doc__
    for key, (default, _, required) in keys.items():
        if key in skipped:
            continue
        assert key in mine, f"{command}: key {key} has no keyword in jamscope.{f.__name__}"
        if required:
            assert mine[key] is NO_DEFAULT, (command, key, mine[key])
        elif default is None:  # no default in the table: absent, or the session parameter's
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
    for key, (_, rng, _) in console_keys(console, command).items():
        if rng is None or key in skipped:
            continue
        for bad in outside(rng):
            if abs(bad) >= 1e15:  # seed's 9e18 + 1 is 9e18 in a double: not testable
                continue
            value = int(bad) if float(bad).is_integer() else bad
            args = tuple(relaxed.copy() for _ in range(ARGS.get(command, 1)))
            with pytest.raises(ValueError) as e:
                f(*args, **{key: value})
            assert f"{short}: key '{key}' must be {rng}, got" in str(e.value), (key, str(e.value))
            checked += 1
    assert checked >= 1
