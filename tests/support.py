"""Helpers shared by the test tables: TOML problems from Python values, exact comparison."""

import math
import re
from fractions import Fraction

import sympy as sp

from solver import Undefined, parse_problem, solve


def _toml(v) -> str:
    """A Python value as one-line TOML (strings stay strings: the solver's safe syntax)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)          # a TOML float: the solver reads its decimal text exactly (0.1 = 1/10)
    if isinstance(v, Fraction):  # exact: an integer, or the string "p/q" in the safe syntax
        return str(v.numerator) if v.denominator == 1 else f'"{v.numerator}/{v.denominator}"'
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_toml(x)}" for k, x in v.items()) + " }"
    raise TypeError(type(v))


def _key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _toml(k)


def make_problem(given: dict, conventions: dict | None = None, topic: str = "lambert", extra: str = ""):
    lines = ['id = "t"', f'topic = "{topic}"', 'title = { vi = "t", en = "t" }', extra, "[given]"]
    lines += [f"{_key(k)} = {_toml(v)}" for k, v in given.items()]
    if conventions:
        lines.append("[conventions]")
        lines += [f"{_key(k)} = {_toml(v)}" for k, v in conventions.items()]
    return parse_problem("\n".join(lines) + "\n")


class UND:
    """Expected: an Undefined value (optionally with this reason code)."""

    def __init__(self, code: str | None = None):
        self.code = code

    def __repr__(self):
        return f"UND({self.code!r})"


def same(got, expected) -> bool:
    if isinstance(expected, UND):
        return isinstance(got, Undefined) and (expected.code is None or got.code == expected.code)
    if isinstance(expected, tuple):
        return isinstance(got, tuple) and len(got) == len(expected) and all(map(same, got, expected))
    if isinstance(got, (Undefined, float, tuple)) or not isinstance(got, sp.Basic):
        return False
    if isinstance(expected, int):
        expected = sp.Integer(expected)
    if got == expected:
        return True
    return sp.simplify(got - expected) == 0


def _floats(v):
    if isinstance(v, tuple):
        for c in v:
            yield from _floats(c)
    elif isinstance(v, (int, float)):
        yield float(v)


def assert_exact(problem, expected: dict) -> None:
    """Every expected part (a hand-worked exact value, or UND) equals the exact solution's."""
    sol = solve(problem)
    for part, want in expected.items():
        got = sol.value(part)
        assert same(got, want), f"{part}: got {got!r}, expected {want!r}"


def assert_float_path_like_exact(problem) -> None:
    """The float path has the same parts, the same undefined ones, and no NaN or inf."""
    exact, flo = solve(problem), solve(problem, exact=False)
    assert set(exact.answers) == set(flo.answers)
    for part, v in flo.answers.items():
        assert isinstance(v, Undefined) == isinstance(exact.value(part), Undefined), part
        assert all(math.isfinite(x) for x in _floats(v)), (part, v)

