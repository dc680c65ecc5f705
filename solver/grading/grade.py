"""Grading answers against the solver: one part, or a student's whole problem with
error carried forward (ECF) and misconception feedback.

The grader never computes a course formula: expected values come from ``solve``; ECF
re-runs ``solve`` with the student's wrong values substituted for the steps they
answered; misconceptions re-run it with one wrong rule (see misconceptions.py).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Mapping

import sympy as sp

from ..derivation import Undefined
from ..errors import AnswerParseError, DegenerateGeometry
from ..expr import parse
from ..problem import Problem, split_names
from ..report import format as fmt
from ..report.wording import reason_text
from ..solve import Solution, solve
from ..topics import topic_module
from . import answers as A
from . import compare as C
from .misconceptions import mistakes_for
from .words import feedback

VERDICTS = ("correct", "partial", "incorrect", "invalid", "missing")
_VECTOR_NAMES = {"N", "n", "V", "L", "sum", "cross", "N_P", "N_Q", "N_M", "n_M", "vertex_normal", "plane", "R"}
_ORDER_PARTS = {"sorted", "draw_order"}
_SET_PARTS = {"visible", "hidden", "edge_on", "degenerate", "flipped"}
_STATUS_WORDS = {
    "visible": {"visible", "nhìn thấy", "thấy", "nhin thay", "thay", "seen", "front"},
    "hidden": {"hidden", "khuất", "bị khuất", "khuat", "bi khuat", "invisible", "không thấy", "back"},
    "edge_on": {"edge_on", "edge-on", "edge on", "theo cạnh", "nhìn theo cạnh", "nhìn thấy theo cạnh"},
    "degenerate": {"degenerate", "suy biến", "suy bien"},
}


@dataclass(frozen=True)
class GradeResult:
    part: str
    score: float
    max_score: float
    verdict: str
    feedback: str
    expected: str


@dataclass(frozen=True)
class GradingConfig:
    """Per-problem settings, from the problem file's optional ``[grading]`` table."""
    tolerance: C.Tolerance = C.Tolerance()
    ecf_credit: float = 0.8
    points: Mapping[str, float] | None = None
    exact_parts: frozenset = frozenset()

    @classmethod
    def of(cls, problem: Problem) -> "GradingConfig":
        g = problem.raw.get("grading", {}) if isinstance(problem.raw, dict) else {}
        if not isinstance(g, dict):
            return cls()
        tol = C.Tolerance(float(g.get("rtol", 1e-3)), float(g.get("atol", 1e-6)), float(g.get("partial", 0.5)))
        form = g.get("form", {})
        exact = frozenset(k for k, v in form.items() if v == "exact") if isinstance(form, dict) else frozenset()
        points = g.get("points") if isinstance(g.get("points"), dict) else None
        return cls(tol, float(g.get("ecf_credit", 0.8)), points, exact)

    def max_score(self, part: str) -> float:
        return float(self.points.get(part, 1)) if self.points else 1.0


def part_kind(part: str, value) -> str:
    """How an answer to ``part`` is read: number, angle, vector, normal, faces, order, status, label, table."""
    head, _, _ = part.partition(".")
    last = part.rsplit(".", 1)[-1]
    if part in _ORDER_PARTS:
        return "order"
    if part in _SET_PARTS:
        return "faces"
    if part in ("depth", "frame"):
        return "table"
    if last == "status":
        return "status"
    if part == "N" or (head == "faces" and last == "N"):
        return "normal"
    if part == "angle_deg":
        return "angle"
    if isinstance(value, tuple) or head in _VECTOR_NAMES or last in _VECTOR_NAMES:
        return "vector"
    if isinstance(value, str):
        return "label"
    if isinstance(value, list):
        return "unsupported"
    return "number"


class Grader:
    """Grades answers; caches solutions, re-runs and parsed answers across calls."""

    def __init__(self, lang: str = "en"):
        self.lang = lang
        self._solutions: dict = {}

    # solutions ----------------------------------------------------------------------
    def solution(self, problem: Problem, substitute: tuple = (), mistake: tuple = ()) -> Solution:
        key = (problem.id, id(problem), substitute, mistake)
        sol = self._solutions.get(key)
        if sol is None:
            sol = solve(problem, exact=not (substitute or mistake), substitute=dict(substitute) or None,
                        conventions=dict(mistake) or None)
            self._solutions[key] = sol
        return sol

    # one part -----------------------------------------------------------------------
    def grade_part(self, problem: Problem, part: str, text, *, cfg: GradingConfig | None = None) -> GradeResult:
        return self.grade(problem, {part: text}, cfg=cfg)[part]

    def grade(self, problem: Problem, answers: Mapping[str, object], *,
              cfg: GradingConfig | None = None) -> dict[str, GradeResult]:
        """Grade a student's answers to one problem, in solution order, with ECF."""
        cfg = cfg or GradingConfig.of(problem)
        exact = self.solution(problem)
        results: dict[str, GradeResult] = {}
        subs: dict[str, object] = {}
        order = [p for p in exact.parts if p in answers] + [p for p in answers if p not in exact.answers]
        for part in order:
            results[part] = self._grade_one(problem, part, answers[part], exact, cfg, subs)
        return results

    def _grade_one(self, problem, part, text, exact: Solution, cfg: GradingConfig, subs: dict) -> GradeResult:
        lang, max_score = self.lang, cfg.max_score(part)
        if part not in exact.answers:
            return GradeResult(part, 0.0, max_score, "invalid",
                               feedback("unknown_part", lang, problem=problem.id, part=part), "")
        value = exact.answers[part]
        expected_text = fmt.exact(value, lang)
        if text is None or (isinstance(text, str) and not text.strip()):
            return GradeResult(part, 0.0, max_score, "missing", feedback("missing", lang), expected_text)
        kind = part_kind(part, value)
        try:
            ans = self._parse(kind, text, value, problem)
        except AnswerParseError as err:
            msg = feedback("invalid", lang, reason=err.reason, pos=err.offset + 1, pointer=_pointer(err))
            return GradeResult(part, 0.0, max_score, "invalid", msg, expected_text)
        score, code, params = self._compare(kind, ans, value, problem, cfg, exact, part)
        if score < 1.0 and subs:
            ecf = self._ecf(problem, part, kind, ans, cfg, subs)
            if ecf is not None:
                score, code, params = max(score, cfg.ecf_credit), "ecf", {"part": ", ".join(subs)}
        if score == 0.0:
            mist = self._misconception(problem, part, kind, ans, cfg)
            if mist is not None:
                code, params = "misconception", {"message": mist}
        if score < 1.0:
            sub = _substitutable(kind, ans, text)
            if sub is not None:
                subs[part] = sub
        params.setdefault("expected", expected_text)
        if isinstance(value, Undefined):
            params.setdefault("reason", reason_text(value, lang))
        verdict = "correct" if score >= 1.0 else ("partial" if score > 0 else "incorrect")
        return GradeResult(part, round(score * max_score, 6), max_score, verdict,
                           feedback(code, lang, **params), expected_text)

    # parsing and comparing -------------------------------------------------------------
    def _parse(self, kind: str, text, value, problem):
        text = text if isinstance(text, str) else str(text)
        if kind in ("number", "angle"):
            return A.number(text, angle=kind == "angle")
        if kind in ("vector", "normal"):
            dims = len(value) if isinstance(value, tuple) else 3
            return A.vector(text, dims)
        if kind in ("faces", "order"):
            return A.names(text)
        if kind == "table":
            return A.table(text)
        return A.word(text)

    def _compare(self, kind, ans, value, problem, cfg, sol, part):
        tol = cfg.tolerance
        exact_required = part in cfg.exact_parts
        if isinstance(value, Undefined):
            if C.undefined(ans):
                return 1.0, "correct", {}
            return 0.0, "undefined_expected", {}
        if C.undefined(ans):
            return 0.0, "undefined_given", {}
        if kind in ("number", "angle"):
            return C.number(ans, float(value), tol, exact_required) if _finite(value) else (0.0, "wrong", {})
        if kind in ("vector", "normal"):
            return C.vector(ans, tuple(float(c) for c in value), tol, kind == "normal", exact_required)
        if kind == "faces":
            return C.face_set(ans, list(value), _face_canon(problem))
        if kind == "order":
            module = topic_module(problem.topic)
            check = getattr(module, "is_acceptable", None)
            return C.order(ans, list(value), (lambda o: check(o, sol)) if check else None)
        if kind == "table":
            return C.table(ans, value, lambda a, e: _cell_equal(a, e, tol))
        if kind == "status":
            ok = ans in _STATUS_WORDS.get(value, {value})
            return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})
        if kind == "label":
            ok = ans == str(value).lower()
            return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})
        return 0.0, "not_graded", {}

    def _matches(self, kind, ans, value, problem, cfg, sol, part) -> bool:
        if isinstance(value, Undefined) or part is None:
            return False
        score, _, _ = self._compare(kind, ans, value, problem, cfg, sol, part)
        return score >= 1.0

    def _ecf(self, problem, part, kind, ans, cfg, subs):
        """Does the answer follow from the student's own earlier values?"""
        try:
            rerun = self.solution(problem, substitute=tuple(sorted(subs.items(), key=lambda kv: kv[0])))
        except (DegenerateGeometry, ArithmeticError, ValueError, TypeError):
            return None
        value = rerun.answers.get(part)
        return True if value is not None and self._matches(kind, ans, value, problem, cfg, rerun, part) else None

    def _misconception(self, problem, part, kind, ans, cfg):
        for m in mistakes_for(problem):
            try:
                wrong = self.solution(problem, mistake=m.conventions)
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError):
                continue
            value = wrong.answers.get(part)
            if value is not None and self._matches(kind, ans, value, problem, cfg, wrong, part):
                return getattr(m, self.lang)
        return None


def _finite(value) -> bool:
    try:
        return math.isfinite(float(value))
    except (TypeError, ValueError):
        return False


def _pointer(err: AnswerParseError) -> str:
    start = max(0, err.offset - 10)
    shown = "".join(c if c.isprintable() else "?" for c in err.text[start:err.offset + 10])
    return f"«{shown}»"


def _substitutable(kind, ans, text):
    """The student's value as an exact number (or vector) to substitute for ECF, if any."""
    if kind in ("number", "angle") and isinstance(ans, A.Number):
        try:
            return parse(ans.text)
        except Exception:   # graded in floats but too costly to rebuild exactly: no ECF
            return None
    if kind in ("vector", "normal") and isinstance(ans, A.Vector):
        return tuple(sp.Rational(repr(c.value)) for c in ans.components)
    return None


def _face_canon(problem: Problem):
    """A face named by any rotation or reversal of its vertices is the same face."""
    faces = problem.given.get("faces") or {}
    points = problem.given.get("points") or {}
    by_key = {}
    for name, verts in faces.items():
        by_key[name.upper()] = name
        by_key[_cyclic_key([v.upper() for v in verts])] = name
    upper_points = {k.upper(): k for k in points}

    def canon(token: str) -> str:
        t = token.upper()
        if t in by_key:
            return by_key[t]
        try:
            verts = split_names(t, upper_points, "", "")
        except Exception:
            return token
        return by_key.get(_cyclic_key(verts), token)
    return canon


def _cyclic_key(verts: list[str]) -> tuple:
    rots = [tuple(verts[i:] + verts[:i]) for i in range(len(verts))]
    rev = list(reversed(verts))
    rots += [tuple(rev[i:] + rev[:i]) for i in range(len(rev))]
    return min(rots)


_INF_WORDS = {"max", "inf", "∞", "+inf", "+∞", "infinity", "vô cùng"}


def _cell_equal(a: str, e, tol: C.Tolerance) -> bool:
    a_l = a.lower()
    if isinstance(e, str):
        if e.lower() in _INF_WORDS:
            return a_l in _INF_WORDS
        return a_l == e.lower()
    try:
        n = A.number(a)
    except AnswerParseError:
        return False
    return isinstance(n, A.Number) and C.close(n.value, float(e), tol)


__all__ = ["Grader", "GradeResult", "GradingConfig", "VERDICTS", "part_kind", "re"]
