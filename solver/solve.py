"""Run a topic's solver on a problem: exactly (worked solutions) or in floats (speed)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, Mapping

import sympy as sp

from .arith import Exact, Float
from .derivation import Derivation, Step
from .errors import ProblemError
from .problem import Problem, select_parts
from .topics import topic_module


@dataclass(frozen=True)
class Solution:
    problem: Problem
    exact: bool
    parts: tuple[str, ...]
    steps: tuple[Step, ...]
    answers: Mapping[str, Any]
    warnings: tuple[tuple[str, tuple], ...]

    @property
    def conventions(self) -> Mapping[str, Any]:
        return self.problem.conventions

    def value(self, part: str):
        """The answer to ``part`` (floats are plain floats in the float path)."""
        return self.answers[part]

    def step(self, name: str) -> Step:
        return next(s for s in self.steps if s.name == name)

    def _repr_html_(self) -> str:
        """The worked solution in Jupyter (English; ``solver.report`` for Vietnamese)."""
        from .report.build import build
        from .report.render_html import document_html
        return document_html(build(self, "en"))


def used_conventions(problem: Problem) -> dict:
    """The conventions this problem's solution depends on (a topic may narrow the list)."""
    module = topic_module(problem.topic)
    names = module.used_conventions(problem) if hasattr(module, "used_conventions") else problem.conventions
    return {k: problem.conventions[k] for k in names if k in problem.conventions}


def solve(problem: Problem, *, exact: bool = True, ask=None,
          substitute: Mapping[str, Any] | None = None,
          conventions: Mapping[str, Any] | None = None, trace: bool = True,
          reuse: tuple["Derivation", frozenset] | None = None) -> Solution:
    """Solve ``problem``.

    exact       sympy numbers (worked solutions) or bounded floats (fast; same decisions)
    ask         part names or patterns limiting the work (default: the problem's ``ask``)
    substitute  step name -> exact value, used instead of computing that step
                (error-carried-forward grading re-runs with a student's value)
    conventions overrides of the problem's conventions (misconception checks)
    trace       record every step's inputs (False: answers only, for fast re-runs)
    reuse       (float derivation, step names): steps known to be unaffected by
                ``substitute``, taken from an earlier float run instead of recomputed
    """
    problem, parts, d = _derive(problem, exact, ask, substitute, conventions, trace, reuse)
    return solution_of(problem, exact, parts, d)


def derive(problem: Problem, *, ask=None) -> Derivation:
    """A whole float run kept as a derivation (its values keep their error bounds), for
    re-runs that reuse the steps a substitution does not reach."""
    return _derive(problem, False, ask, None, None, False, None)[2]


def _derive(problem, exact, ask, substitute, conventions, trace, reuse):
    if conventions:
        problem = dataclasses.replace(problem, conventions={**problem.conventions, **conventions})
    module = topic_module(problem.topic)
    parts = select_parts(module.parts(problem), ask if ask is not None else problem.ask)

    def run(arith, twin=None, seed=None) -> Derivation:
        d = Derivation(arith, substitute, twin, trace)
        if seed is not None:
            d.seed(*seed)
        module.solve_parts(problem, d, parts)
        return d

    if exact:
        return problem, parts, run(Exact)
    try:
        return problem, parts, run(Float, lambda: run(Exact), reuse)
    except OverflowError:
        # a value beyond floats (10^300 · 10^300): the float path cannot hold it at all
        raise ProblemError(problem.path, f"given.{_widest_field(problem.given)}",
                           "numbers beyond the float range (about 10^308) of --float; "
                           "solve it exactly, without --float") from None


def _widest_field(given, prefix: str = "") -> str:
    """The field of ``given`` holding the number farthest from 1 in size (10^300 or
    10^-300): the one to name when floats overflow."""
    best, where = -1.0, ""
    for path, x in _numbers(given, prefix):
        size = abs(math.log10(abs(float(sp.Abs(x).evalf(5))))) if x != 0 else 0.0
        if size > best:
            best, where = size, path
    return where


def _numbers(value, path: str):
    if isinstance(value, Mapping):
        for k, v in value.items():
            yield from _numbers(v, f"{path}.{k}" if path else str(k))
    elif isinstance(value, (tuple, list)):
        for v in value:
            yield from _numbers(v, path)
    elif isinstance(value, sp.Basic) and value.is_number:
        yield path, value


def solution_of(problem: Problem, exact: bool, parts, d: Derivation) -> Solution:
    answers = {p: d.steps[p].value for p in parts if p in d.steps}
    return Solution(problem, exact, tuple(parts), tuple(d.steps.values()), answers, tuple(d.warnings))


def derive_many(problems, *, ask=None) -> list[Derivation]:
    """``[derive(p, ask=ask) for p in problems]``, the same derivations bit for bit, with the
    variants of one exercise run as one batch over numpy arrays (see solver.floatbatch)."""
    from .floatbatch import derive_many as batched
    return batched(problems, ask=ask)
