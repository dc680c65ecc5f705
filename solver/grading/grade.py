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

from ..arith import Uncertain
from ..derivation import Undefined
from ..errors import AnswerParseError, DegenerateGeometry, SolverError
from ..expr import parse
from ..problem import Problem, split_names
from ..report import format as fmt
from ..report.wording import reason_text
from ..solve import Solution, derive, solve
from ..topics import topic_module
from . import answers as A
from . import compare as C
from .misconceptions import mistakes_for
from .words import feedback, reason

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
    if head == "plane":
        return "plane"
    if part == "angle_deg":
        return "angle"
    if isinstance(value, tuple):
        return "vector"
    if isinstance(value, str):
        return "label"
    if isinstance(value, list):
        return "unsupported"
    if isinstance(value, Undefined):   # no value to tell by: the part's name says (N, L.1, N_M …)
        return "vector" if head in _VECTOR_NAMES or (last in _VECTOR_NAMES and head != last) else "number"
    return "number"


class Grader:
    """Grades answers; caches solutions, re-runs and parsed answers across calls."""

    def __init__(self, lang: str = "en"):
        self.lang = lang
        self._solutions: dict = {}
        self._deps: dict = {}
        self._expected: dict = {}
        self._floats: dict = {}
        self._memo: dict = {}
        self._bases: dict = {}
        self._parts: dict = {}
        self._default_cfg: dict = {}

    # solutions ----------------------------------------------------------------------
    def solution(self, problem: Problem, substitute: tuple = (), mistake: tuple = (), ask: tuple = ()) -> Solution:
        """The exact solution, or a float re-run with substitutions / a wrong rule (cached).

        A re-run with substitutions reuses every step of a plain float run that none of the
        substituted steps reaches (known from each part's dependencies), so it recomputes
        only what the student's values change."""
        key = (problem.id, id(problem), substitute, mistake, ask)
        sol = self._solutions.get(key)
        if sol is None:
            if len(self._solutions) > 50_000:   # re-runs of a huge class: keep memory bounded
                self._solutions.clear()
                self._floats.clear()
            rerun = bool(substitute or mistake)
            reuse = None
            if substitute and not mistake and len(ask) == 1:
                reuse = (self._base_run(problem), self._unaffected(problem, ask[0], {k for k, _ in substitute}))
            sol = solve(problem, exact=not rerun, substitute=dict(substitute) or None,
                        conventions=dict(mistake) or None, ask=list(ask) or None, trace=not rerun, reuse=reuse)
            self._solutions[key] = sol
        return sol

    def _base_run(self, problem: Problem):
        key = (problem.id, id(problem))
        base = self._bases.get(key)
        if base is None:
            base = self._bases[key] = derive(problem)
        return base

    def _unaffected(self, problem: Problem, part: str, substituted: set) -> frozenset:
        """Steps ``part`` needs that no substituted step reaches: the other parts it uses
        whose own dependencies avoid every substitution, with all they depend on."""
        keep: set = set()
        for q in self.depends_on(problem, part):
            if q == part or q in substituted or q not in self._part_names(problem):
                continue
            deps = self.depends_on(problem, q)
            if not deps & substituted:
                keep |= deps
        return frozenset(keep - substituted)

    def _part_names(self, problem: Problem) -> frozenset:
        key = (problem.id, id(problem))
        names = self._parts.get(key)
        if names is None:
            names = self._parts[key] = frozenset(problem.parts())
        return names

    def depends_on(self, problem: Problem, part: str) -> frozenset:
        """The steps ``part`` is computed from: exactly those a lazy run for it records."""
        key = (problem.id, id(problem), part)
        deps = self._deps.get(key)
        if deps is None:
            deps = frozenset(s.name for s in solve(problem, exact=False, ask=[part], trace=False).steps)
            self._deps[key] = deps
        return deps

    def expected_text(self, problem: Problem, part: str, value) -> str:
        key = (problem.id, id(problem), part)
        text = self._expected.get(key)
        if text is None:
            text = self._expected[key] = fmt.exact(value, self.lang)
        return text

    # one part -----------------------------------------------------------------------
    def grade_part(self, problem: Problem, part: str, text, *, cfg: GradingConfig | None = None) -> GradeResult:
        return self.grade(problem, {part: text}, cfg=cfg)[part]

    def grade(self, problem: Problem, answers: Mapping[str, object], *,
              cfg: GradingConfig | None = None) -> dict[str, GradeResult]:
        """Grade a student's answers to one problem, in solution order, with ECF."""
        if cfg is None:
            cfg = self._default_cfg.get(problem.id)
            if cfg is None:
                cfg = self._default_cfg[problem.id] = GradingConfig.of(problem)
        exact = self.solution(problem)
        results: dict[str, GradeResult] = {}
        subs: dict[str, object] = {}
        order = [p for p in exact.parts if p in answers] + [p for p in answers if p not in exact.answers]
        for part in order:
            results[part] = self._grade_one(problem, part, answers[part], exact, cfg, subs)
        return results

    def _grade_one(self, problem, part, text, exact: Solution, cfg: GradingConfig, subs: dict) -> GradeResult:
        """Grade one answer; the same answer in the same ECF context is graded once (a class
        repeats answers a lot), and a wrong value joins ``subs`` for the parts after it."""
        if part in exact.answers and subs:
            deps = self.depends_on(problem, part)
            relevant = tuple(sorted((k, v) for k, v in subs.items() if k in deps))
        else:
            relevant = ()
        key = (problem.id, id(problem), id(cfg) if cfg is not self._default_cfg.get(problem.id) else 0,
               part, text if isinstance(text, str) else repr(text), relevant)
        hit = self._memo.get(key)
        if hit is None:
            if len(self._memo) > 500_000:   # bound the memory a huge, varied class can take
                self._memo.clear()
            hit = self._memo[key] = self._grade_fresh(problem, part, text, exact, cfg, dict(relevant))
        result, sub = hit
        if sub is not None:
            subs[part] = sub
        return result

    def _grade_fresh(self, problem, part, text, exact, cfg, relevant) -> tuple[GradeResult, object]:
        lang, max_score = self.lang, cfg.max_score(part)
        if part not in exact.answers:
            return GradeResult(part, 0.0, max_score, "invalid",
                               feedback("unknown_part", lang, problem=problem.id, part=part), ""), None
        value = exact.answers[part]
        expected_text = self.expected_text(problem, part, value)
        if text is None or (isinstance(text, str) and not text.strip()):
            return GradeResult(part, 0.0, max_score, "missing", feedback("missing", lang), expected_text), None
        kind = part_kind(part, value)
        if kind == "unsupported":   # a record (tests, splits): shown, not graded, not counted
            return GradeResult(part, 0.0, 0.0, "invalid", feedback("not_graded", lang), expected_text), None
        try:
            ans = self._parse(kind, text, value, problem)
        except AnswerParseError as err:
            msg = feedback("invalid", lang, reason=reason(err.reason, lang), pos=err.offset + 1, pointer=_pointer(err))
            return GradeResult(part, 0.0, max_score, "invalid", msg, expected_text), None
        score, code, params = self._compare(kind, ans, value, problem, cfg, exact, part)
        if score < 1.0 and relevant:
            ecf = self._ecf(problem, part, kind, ans, cfg, relevant)
            if ecf is not None:
                score, code, params = max(score, cfg.ecf_credit), "ecf", {"part": ", ".join(ecf)}
        if score < 1.0 and code != "ecf":
            mist = self._misconception(problem, part, kind, ans, cfg)
            if mist is not None:   # a value from a wrong rule earns nothing; a partly right order keeps its share
                if kind in ("faces", "order", "table"):
                    mist = f"{mist} ({feedback(code, self.lang, **{'expected': expected_text, **params})})"
                else:
                    score = 0.0
                code, params = "misconception", {"message": mist}
        params.setdefault("expected", expected_text)
        if isinstance(value, Undefined):
            params.setdefault("reason", reason_text(value, lang))
        verdict = "correct" if score >= 1.0 else ("partial" if score > 0 else "incorrect")
        result = GradeResult(part, round(score * max_score, 6), max_score, verdict,
                             feedback(code, lang, **params), expected_text)
        return result, (_substitutable(kind, ans, text) if score < 1.0 else None)

    # parsing and comparing -------------------------------------------------------------
    def _parse(self, kind: str, text, value, problem):
        """Read the answer as the part's kind; a name or word the problem does not know is
        *invalid* (not merely wrong), pointing at it."""
        text = text if isinstance(text, str) else str(text)
        if kind in ("number", "angle"):
            return A.number(text, angle=kind == "angle")
        if kind in ("vector", "normal", "plane"):
            dims = len(value) if isinstance(value, tuple) else (4 if kind == "plane" else 3)
            return A.vector(text, dims)
        if kind == "unsupported":
            return None
        if kind == "faces":
            ans = A.names(text)
            canon, faces = _face_canon(problem), set(problem.given.get("faces") or ())
            _known(text, ans.items, lambda x: canon(x) in faces, "unknown face")
            return ans
        if kind == "order":
            ans = A.names(text)
            known = {n.lower() for n in _labels(problem, value)}
            _known(text, ans.items, lambda x: x.lower() in known, "unknown name in the order")
            return ans
        if kind == "table":
            ans = A.table(text)
            labels = {n.lower() for n in _labels(problem, ())}
            for row in ans.rows:
                for cell in row:
                    if cell.lower() not in labels and cell.lower() not in _INF_WORDS:
                        try:
                            A.number(cell)
                        except AnswerParseError as err:
                            raise AnswerParseError(text, max(0, text.find(cell)) + err.offset, err.reason) from None
            return ans
        word = A.word(text)
        if kind == "status" and not any(word in words for words in _STATUS_WORDS.values()):
            raise AnswerParseError(text, 0, "not a verdict: expected visible, hidden, edge-on or degenerate")
        if kind == "label" and word not in {n.lower() for n in _labels(problem, (value,))}:
            raise AnswerParseError(text, 0, f"unknown surface {text.strip()[:40]!r}")
        return word

    def _float(self, sol, part, value):
        """The solver's value in floats, converted once per solution and part."""
        key = (id(sol), part)
        f = self._floats.get(key)
        if f is None:
            f = tuple(float(c) for c in value) if isinstance(value, tuple) else float(value)
            self._floats[key] = f
        return f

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
            f = self._float(sol, part, value)
            return C.number(ans, f, tol, exact_required) if math.isfinite(f) else (0.0, "wrong", {})
        if kind in ("vector", "normal"):
            return C.vector(ans, self._float(sol, part, value), tol, kind == "normal", exact_required)
        if kind == "plane":   # Ax + By + Cz + D = 0 is the same plane for any nonzero multiple
            return C.vector(ans, self._float(sol, part, value), tol, "any_multiple", exact_required)
        if kind == "faces":
            return C.face_set(ans, list(value), _face_canon(problem))
        if kind == "order":
            return C.order(ans, list(value), self._acceptable_order(problem, part, sol))
        if kind == "table":
            return C.table(ans, value, lambda a, e: _cell_equal(a, e, tol))
        if kind == "status":
            ok = ans in _STATUS_WORDS.get(value, {value})
            return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})
        if kind == "label":
            ok = ans == str(value).lower()
            return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})
        return 0.0, "not_graded", {}

    def _acceptable_order(self, problem, part, sol):
        """Which other orders are right: the topic's painting orders for draw_order; for the
        key order, any order with non-increasing keys (ties in any order)."""
        if part == "draw_order":
            check = getattr(topic_module(problem.topic), "is_acceptable", None)
            return (lambda o: check(o, sol)) if check else None
        if part == "sorted":
            keys = {n: self._float(sol, f"key.{n}", sol.answers[f"key.{n}"])
                    for n in sol.answers["sorted"] if f"key.{n}" in sol.answers}
            if len(keys) == len(sol.answers["sorted"]):
                return lambda o: all(keys[a] >= keys[b] for a, b in zip(o, o[1:]))
        return None

    def _matches(self, kind, ans, value, problem, cfg, sol, part) -> bool:
        if isinstance(value, Undefined) or part is None:
            return False
        score, _, _ = self._compare(kind, ans, value, problem, cfg, sol, part)
        return score >= 1.0

    def _ecf(self, problem, part, kind, ans, cfg, subs):
        """Does the answer follow from the student's own earlier values (those it depends on)?"""
        try:
            relevant = tuple(sorted((k, _exact_sub(v)) for k, v in subs.items()))
            rerun = self.solution(problem, substitute=relevant, ask=(part,))
        except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
            return None
        value = rerun.answers.get(part)
        if value is not None and self._matches(kind, ans, value, problem, cfg, rerun, part):
            return [k for k, _ in relevant]
        return None

    def _misconception(self, problem, part, kind, ans, cfg):
        for m in mistakes_for(problem):
            try:
                wrong = self.solution(problem, mistake=m.conventions)
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
                continue
            value = wrong.answers.get(part)
            if value is not None and self._matches(kind, ans, value, problem, cfg, wrong, part):
                return getattr(m, self.lang)
        return None


def _pointer(err: AnswerParseError) -> str:
    start = max(0, err.offset - 10)
    shown = "".join(c if c.isprintable() else "?" for c in err.text[start:err.offset + 10])
    return f"«{shown}»"


def _substitutable(kind, ans, text):
    """The student's value, to substitute for ECF: kept as text or floats (cheap, hashable)
    and made exact only when a later part needs it (:func:`_exact_sub`)."""
    if kind in ("number", "angle") and isinstance(ans, A.Number):
        return ("number", ans.text)
    if kind in ("vector", "normal") and isinstance(ans, A.Vector):
        return ("vector", tuple(c.value for c in ans.components))
    return None


def _exact_sub(desc):
    kind, data = desc
    if kind == "number":
        return parse(data)
    return tuple(sp.Rational(repr(c)) for c in data)


def _face_canon(problem: Problem):
    """A face named by any rotation or reversal of its vertices is the same face."""
    faces = problem.given.get("faces") or {}
    points = problem.given.get("points") or {}
    by_key = {}
    for name, verts in faces.items():
        by_key[name.upper()] = name
        by_key[_cyclic_key([v.upper() for v in verts])] = name
    upper_points = {k.upper(): k for k in points}
    longest = max((sum(map(len, verts)) for verts in faces.values()), default=0)

    def canon(token: str) -> str:
        t = token.upper()
        if t in by_key:
            return by_key[t]
        if sum(c not in " ,-" for c in t) > longest:
            return token        # longer than every face: no rotation can match (and none is tried)
        try:
            verts = split_names(t, upper_points, "", "")
        except Exception:
            return token
        return by_key.get(_cyclic_key(verts), token)
    return canon


def _labels(problem: Problem, extra) -> set[str]:
    """Every name an answer may use: faces, surfaces, polygons and pieces, the background."""
    gv = problem.given
    names = set(extra) | {str(gv.get("background", "background"))}
    for key in ("faces", "surfaces", "planes", "polygons"):
        if isinstance(gv.get(key), dict):
            names |= set(gv[key])
    return names


def _known(text: str, items, ok, reason_text: str) -> None:
    for x in items:
        if not ok(x):
            raise AnswerParseError(text, max(0, text.find(x)), f"{reason_text} {x[:40]!r}")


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
