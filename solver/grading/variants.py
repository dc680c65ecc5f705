"""Seeded exam variants: the same problem with perturbed numbers, deterministic per seed.

Variant ``ID@S`` is built from ``random.Random("ID@S")``: integers move by up to ±2 and
decimals by up to ±2 units in their last written place; number strings (``"sqrt(2)"``)
and names are kept. A candidate is kept only if its exact solution has no undefined
answer, no degenerate or edge-on face and no warning the original did not have;
otherwise the next candidate of the same generator is tried (so the result depends only
on ID and S). A grading CSV may name ``ID@S`` as its problem: it is rebuilt from here.
"""

from __future__ import annotations

import random
import re
from fractions import Fraction

import sympy as sp
import tomli_w

from ..derivation import Undefined
from ..errors import SolverError
from ..problem import Problem, parse_problem
from ..solve import solve

MAX_TRIES = 60

# The [given] keys perturbed per topic: numbers whose change keeps the figure valid
# (a pyramid's vertices moved one by one would no longer have planar faces).
PERTURBED = {
    "vectors": ("a", "b"),
    "backface": ("eye", "view_direction"),
    "lambert": ("points", "kd", "lights", "ambient", "at", "normal"),
    "gouraud": ("intensities", "point", "points", "kd", "lights", "ambient", "normals"),
    "phong": ("normals", "kd", "lights", "ambient", "point", "ratios", "specular"),
    "zbuffer": (),             # moved vertices break coplanarity, moved pixels leave the raster
    "depthsort": (),
}
_VARIANT = re.compile(r"^(?P<id>.+)@(?P<seed>\d+)$")


def split_variant_id(name: str) -> tuple[str, int] | None:
    m = _VARIANT.match(name)
    return (m["id"], int(m["seed"])) if m else None


def _keeps_kind(old, new) -> bool:
    """A coefficient stays in [0, 1] and an intensity stays positive: same sign, same range."""
    if (old > 0) != (new > 0) or (old < 0) != (new < 0):
        return False
    return not (0 <= old <= 1) or 0 <= new <= 1


def _perturb(value, rng: random.Random):
    if isinstance(value, bool):
        return value
    if isinstance(value, int):
        new = value + rng.randint(-2, 2)
        return new if _keeps_kind(value, new) else value
    if isinstance(value, sp.Rational):
        new = value + _last_place(value) * rng.randint(-2, 2)
        return new if _keeps_kind(value, new) else value
    if isinstance(value, list):
        return [_perturb(v, rng) for v in value]
    if isinstance(value, dict):
        return {k: _perturb(v, rng) for k, v in value.items()}
    return value


def _last_place(r: sp.Rational) -> sp.Rational:
    """The unit of the last decimal place of a TOML float read exactly (0.25 → 1/100)."""
    k = 1
    while (r * 10 ** k).q != 1 and k < 12:
        k += 1
    return sp.Rational(1, 10 ** k)


def _plain(value):
    """TOML-writable data: exact rationals as decimals when they terminate, else "p/q"."""
    if isinstance(value, sp.Integer):
        return int(value)
    if isinstance(value, sp.Rational):
        f = Fraction(int(value.p), int(value.q))
        d = f.denominator
        while d % 2 == 0:
            d //= 2
        while d % 5 == 0:
            d //= 5
        return float(f) if d == 1 and abs(f.numerator) < 2 ** 53 else f"{f.numerator}/{f.denominator}"
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def _profile(sol) -> tuple[set, ...]:
    """What makes a solution special: its warnings, its steps' notes, its zero, undefined
    and degenerate or edge-on answers."""
    zeros = {p for p, v in sol.answers.items() if hasattr(v, "is_zero") and v.is_zero}
    odd = {p for p, v in sol.answers.items() if isinstance(v, Undefined) or v in ("degenerate", "edge_on")}
    return ({c for c, _ in sol.warnings}, {s.note for s in sol.steps if s.note}, zeros, odd)


def _acceptable(problem: Problem, baseline: tuple[set, ...]) -> bool:
    """Nothing special (an undefined answer, a degenerate or edge-on face, a clamped light,
    a warning, a zero answer) that the original problem does not have too: a problem built
    around a point outside its polygon keeps that point outside, and no other."""
    try:
        sol = solve(problem)
    except SolverError:
        return False
    return all(new <= old for new, old in zip(_profile(sol), baseline))


def variant_text(problem: Problem, seed: int) -> str:
    """The TOML text of variant ``problem.id@seed`` (deterministic)."""
    if not PERTURBED.get(problem.topic):
        raise SolverError(f"{problem.id}: variants are not made for topic {problem.topic}")
    rng = random.Random(f"{problem.id}@{seed}")
    baseline = _profile(solve(problem))
    for _ in range(MAX_TRIES):
        raw = dict(problem.raw)
        keys = PERTURBED.get(problem.topic, ())
        raw["given"] = {k: (_perturb(v, rng) if k in keys else v) for k, v in problem.raw["given"].items()}
        raw["id"] = f"{problem.id}@{seed}"
        raw["title"] = {"vi": f"{problem.title['vi']} (biến thể {seed})", "en": f"{problem.title['en']} (variant {seed})"}
        raw["source"] = f"variant {seed} of {problem.id}"
        raw.pop("statement", None)      # its numbers are the original's: the variant's is generated
        text = tomli_w.dumps(_plain(raw))
        try:
            candidate = parse_problem(text, f"{problem.id}@{seed}")
        except SolverError:
            continue
        if _acceptable(candidate, baseline):
            return text
    raise SolverError(f"{problem.id}: no non-degenerate variant found for seed {seed} in {MAX_TRIES} tries")


def make_variant(problem: Problem, seed: int) -> Problem:
    return parse_problem(variant_text(problem, seed), f"{problem.id}@{seed}")
