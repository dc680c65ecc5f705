"""Grading answers against the solver: one part, or a student's whole problem with
error carried forward (ECF) and misconception feedback.

The grader never computes a course formula: expected values come from ``solve``; ECF
re-runs ``solve`` with the student's wrong values substituted for the steps they
answered; misconceptions re-run it with one wrong rule (see misconceptions.py).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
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
from . import working
from .misconceptions import mistakes_for
from .words import feedback, reason

VERDICTS = ("correct", "partial", "incorrect", "invalid", "missing", "error")
_VECTOR_NAMES = {"N", "n", "V", "L", "sum", "cross", "N_P", "N_Q", "N_M", "n_M", "vertex_normal", "plane", "R"}
_ORDER_PARTS = {"sorted", "draw_order"}
_SET_PARTS = {"visible", "hidden", "edge_on", "degenerate", "flipped"}
_VISIBLE_WORDS = {"visible", "nhìn thấy", "thấy", "nhin thay", "thay", "seen", "front", "thấy được", "nhìn thấy được",
                  "mặt trước", "front face", "is visible", "được nhìn thấy", "hiện", "hiển thị"}
_STATUS_WORDS = {
    "visible": _VISIBLE_WORDS,
    "hidden": {"hidden", "khuất", "bị khuất", "khuat", "bi khuat", "invisible", "không thấy", "back", "bị che",
               "bị che khuất", "che khuất", "không nhìn thấy", "không thấy được", "mặt sau", "back face", "back-face",
               "is hidden", "culled", "bị loại", "ẩn", "bị ẩn"},
    # by the slides' V·N ≥ 0 a face seen edge-on is visible: "visible" is right for it
    "edge_on": {"edge_on", "edge-on", "edge on", "theo cạnh", "nhìn theo cạnh", "nhìn thấy theo cạnh",
                "song song với hướng nhìn", "song song hướng nhìn", "song song với tia nhìn", "song song tia nhìn", "nhìn đúng theo cạnh", "parallel to the view",
                "seen edge-on", "v·n = 0", "v.n = 0"} | _VISIBLE_WORDS,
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
    order_credit: str = "picture"      # or "subsequence": partial credit for a wrong painting order
    rule_credit: Mapping[str, float] = field(default_factory=dict)   # credit for a named rule (the slides' Σ/k …)

    @classmethod
    def of(cls, problem: Problem) -> "GradingConfig":
        g = problem.raw.get("grading", {}) if isinstance(problem.raw, dict) else {}
        if not isinstance(g, dict):
            return cls()
        tol = C.Tolerance(float(g.get("rtol", 1e-3)), float(g.get("atol", 1e-6)), float(g.get("partial", 0.5)),
                          int(g.get("decimals", 2)), int(g.get("sig_figs", 3)))
        form = g.get("form", {})
        exact = frozenset(k for k, v in form.items() if v == "exact") if isinstance(form, dict) else frozenset()
        points = g.get("points") if isinstance(g.get("points"), dict) else None
        credit = "subsequence" if g.get("order_credit") == "subsequence" else "picture"
        rules = g.get("rule_credit") if isinstance(g.get("rule_credit"), dict) else {}
        rules = {str(k): min(1.0, max(0.0, _credit(v))) for k, v in rules.items()}
        return cls(tol, float(g.get("ecf_credit", 0.8)), points, exact, credit, rules)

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
            cfg = self._default_cfg.get((problem.id, id(problem)))
            if cfg is None:
                cfg = self._default_cfg[(problem.id, id(problem))] = GradingConfig.of(problem)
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
        key = (problem.id, id(problem), id(cfg) if cfg is not self._default_cfg.get((problem.id, id(problem))) else 0,
               part, text if isinstance(text, str) else repr(text), relevant)
        hit = self._memo.get(key)
        if hit is None:
            if len(self._memo) > 500_000:   # bound the memory a huge, varied class can take
                self._memo.clear()
            try:
                hit = self._grade_fresh(problem, part, text, exact, cfg, dict(relevant))
            except Exception as err:  # noqa: BLE001 - an internal fault is this row's verdict, not the class's
                hit = (self._error_result(part, cfg, err), None)
            self._memo[key] = hit
        result, sub = hit
        if sub is not None:
            subs[part] = sub
        return result

    def _grade_fresh(self, problem, part, text, exact, cfg, relevant) -> tuple[GradeResult, object]:
        lang, max_score, work = self.lang, cfg.max_score(part), None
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
        typed = text if isinstance(text, str) else str(text)
        try:
            work = working.read(A.clean(typed), chain=kind in _CHAIN_KINDS) if kind != "table" else None
            ans = self._parse(kind, work.answer if work else typed, value, problem)
        except AnswerParseError as err:
            if work is not None:   # place the error in the answer as typed
                err = AnswerParseError(typed, err.offset + work.offset + _lead_spaces(typed), err.reason)
            msg = feedback("invalid", lang, reason=reason(err.reason, lang), pos=err.offset + 1, pointer=_pointer(err))
            return GradeResult(part, 0.0, max_score, "invalid", msg, expected_text), None
        score, code, params = self._compare(kind, ans, value, problem, cfg, exact, part)
        if work is not None and work.members:
            score, code, params = self._check_working(kind, work, ans, value, (score, code, params), cfg, exact, part)
        reading = self._reading(problem, part, kind, ans, cfg, value, score)
        if reading is not None:   # another reading of the lecture, right unless the problem fixes it
            score, code, params = reading
        if score < 1.0 and relevant:
            ecf = self._ecf(problem, part, kind, ans, cfg, relevant)
            if ecf is not None:
                score, code, params = max(score, cfg.ecf_credit), "ecf", {"part": ", ".join(ecf)}
        if score < 1.0 and code not in ("ecf", "working_slip"):
            rule = self._misconception(problem, part, kind, ans, cfg, exact)
            if rule is not None:   # a value from a wrong rule earns what the problem gives that rule (0 by default)
                mist = getattr(rule, self.lang)
                if kind in ("faces", "order", "table"):
                    mist = f"{mist} ({feedback(code, self.lang, **{'expected': expected_text, **params})})"
                    score = max(score, cfg.rule_credit.get(rule.name, 0.0))
                else:
                    score = cfg.rule_credit.get(rule.name, 0.0)
                code, params = "misconception", {"message": mist}
        params.setdefault("expected", expected_text)
        if isinstance(value, Undefined):
            params.setdefault("reason", reason_text(value, lang))
        verdict = "correct" if score >= 1.0 else ("partial" if score > 0 else "incorrect")
        result = GradeResult(part, round(score * max_score, 6), max_score, verdict,
                             feedback(code, lang, **params), expected_text)
        return result, (_substitutable(kind, ans, text) if score < 1.0 else None)

    def _error_result(self, part, cfg: GradingConfig, err: Exception) -> GradeResult:
        return GradeResult(part, 0.0, cfg.max_score(part), "error",
                           feedback("internal_error", self.lang, name=type(err).__name__), "")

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
            known = {_name_key(n): n for n in _labels(problem, value)}
            _known(text, ans.items, lambda x: _name_key(x) in known, "unknown name in the order")
            return A.Names(ans.text, tuple(known[_name_key(x)] for x in ans.items))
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
        if kind == "status":
            word = word.rstrip(".!")
            if not any(word in words for words in _STATUS_WORDS.values()):
                raise AnswerParseError(text, 0, "not a verdict: expected visible, hidden, edge-on or degenerate")
        if kind == "label":
            known = {_name_key(n): n.lower() for n in _labels(problem, (value,))}
            named = A.names(text).items     # "mặt P2", "face P_2", "P2."
            if len(named) != 1 or _name_key(named[0]) not in known:
                raise AnswerParseError(text, 0, f"unknown surface {text.strip()[:40]!r}")
            return known[_name_key(named[0])]
        return word

    def _check_working(self, kind, work, ans, value, judged, cfg, sol, part):
        """Members of the chain that can be evaluated must agree with the answer: a slip in
        the working costs the credit of a right final value (partial) and is named; a right
        working before a wrong final value is named too."""
        score, code, params = judged
        for member, _ in work.members:
            try:
                m = self._parse(kind, member, value, None)
            except (AnswerParseError, TypeError, AttributeError):
                continue   # a formula with names (Ia·ka): nothing to check
            if isinstance(m, A.UndefinedAnswer) or isinstance(ans, A.UndefinedAnswer):
                continue
            if _agrees(m, ans, cfg.tolerance):
                continue
            if score >= 1.0:
                return cfg.tolerance.partial, "working_slip", {"member": member, "answer": work.answer}
            if isinstance(value, Undefined):
                break
            right = self._compare(kind, m, value, None, cfg, sol, part)[0] >= 1.0
            return 0.0, "last_step_wrong" if right else "working_disagrees", {"member": member, "answer": work.answer}
        return score, code, params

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
            return C.order(ans, list(value), self._acceptable_order(problem, part, sol),
                           self._painting_pairs(problem, part, sol), cfg.order_credit)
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
            if sol is not self.solution(problem):
                return None   # a wrong rule's or a re-run's order is matched as it stands
            check = getattr(topic_module(problem.topic), "is_acceptable", None)
            return (lambda o: check(o, sol)) if check else None
        if part == "sorted":
            keys = {n: self._float(sol, f"key.{n}", sol.answers[f"key.{n}"])
                    for n in sol.answers["sorted"] if f"key.{n}" in sol.answers}
            if len(keys) == len(sol.answers["sorted"]):
                return lambda o: all(keys[a] >= keys[b] for a, b in zip(o, o[1:]))
        return None

    def _painting_pairs(self, problem, part, sol):
        """For a painting order of the exact solution: the pairs (a, b) where a must be drawn
        before b (a lies behind b where they overlap), from the topic; else None."""
        if part != "draw_order" or sol is not self.solution(problem):
            return None
        key = (problem.id, id(problem), part, "pairs")
        pairs = self._floats.get(key)
        if pairs is None:
            find = getattr(topic_module(problem.topic), "constraints", None)
            pairs = self._floats[key] = tuple(find(sol)) if find else ()
        return pairs

    def _matches(self, kind, ans, value, problem, cfg, sol, part) -> bool:
        if isinstance(value, Undefined) or part is None:
            return False
        score, _, _ = self._compare(kind, ans, value, problem, cfg, sol, part)
        return score >= 1.0

    def _same_as_right(self, kind, value, problem, cfg, wrong, exact, part) -> bool:
        """Does a wrong rule give the right value for ``part`` (a directional light has no 1/d²)?"""
        key = (id(wrong), part, "same")
        same = self._floats.get(key)
        if same is None:
            right = exact.answers.get(part)
            if isinstance(value, Undefined) or isinstance(right, Undefined):
                same = isinstance(value, Undefined) and isinstance(right, Undefined)
            elif kind not in ("number", "angle", "vector", "normal", "plane"):
                same = value == right
            else:
                a, b = self._float(wrong, part, value), self._float(exact, part, right)
                a, b = (a if isinstance(a, tuple) else (a,)), (b if isinstance(b, tuple) else (b,))
                scale = max(1e-300, max(abs(x) for x in b))
                same = len(a) == len(b) and all(abs(x - y) <= 1e-9 * scale for x, y in zip(a, b))
            self._floats[key] = same
        return same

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

    def _readings(self, problem):
        key = (problem.id, id(problem), "readings")
        found = self._parts.get(key)
        if found is None:
            declared = getattr(topic_module(problem.topic), "READINGS", ())
            found = self._parts[key] = tuple(r for r in declared if r.applies_to(problem))
        return found

    def _reading(self, problem, part, kind, ans, cfg, value, score: float):
        """(score, code, params) by an accepted reading that gives this part another value:
        a right answer hears that both readings are accepted, a wrong one gets the better
        score of the two (None when no reading concerns the part or none does better)."""
        for r in self._readings(problem):
            if not r.concerns(part):
                continue
            try:
                other = self.solution(problem, mistake=tuple(r.conventions.items()))
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
                continue
            alt = other.answers.get(part)
            if alt is None or _same_value(alt, value):
                continue
            if score >= 1.0:
                return 1.0, "reading", {"message": getattr(r, self.lang)}
            found = self._compare(kind, ans, alt, problem, cfg, other, part)
            if found[0] >= 1.0:
                return 1.0, "reading", {"message": getattr(r, self.lang)}
            if found[0] > score:
                return found
        return None

    def _misconception(self, problem, part, kind, ans, cfg, exact):
        """The wrong rule whose value the answer matches; of several, the nearest value."""
        found = []
        for m in mistakes_for(problem):
            try:
                wrong = self.solution(problem, mistake=m.conventions)
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
                continue
            value = wrong.answers.get(part)
            if value is None or self._same_as_right(kind, value, problem, cfg, wrong, exact, part):
                continue   # this wrong rule changes nothing here: it explains no wrong answer
            if self._matches(kind, ans, value, problem, cfg, wrong, part):
                found.append((_distance(ans, self._float(wrong, part, value) if kind in _CHAIN_KINDS else None), len(found), m))
        return min(found)[2] if found else None


_CHAIN_KINDS = {"number", "angle", "vector", "normal"}


def _credit(v) -> float:
    """A credit from the problem file (a TOML number, read exactly); anything else is no credit."""
    try:
        return 0.0 if isinstance(v, (bool, str)) else float(v)
    except (TypeError, ValueError):
        return 0.0


def _distance(ans, value) -> float:
    """How far a numeric answer is from a value (0 for names, orders and verdicts)."""
    if value is None:
        return 0.0
    if isinstance(ans, A.Number) and not isinstance(value, tuple):
        return abs(ans.value - value)
    if isinstance(ans, A.Vector) and isinstance(value, tuple):
        return sum(abs(c.value - v) for c, v in zip(ans.components, value))
    return 0.0


def _lead_spaces(text: str) -> int:
    return len(text) - len(text.lstrip())


def _agrees(member, ans, tol: C.Tolerance) -> bool:
    """A member equals the answer it leads to: within tolerance, or the answer is the member
    rounded to the digits written (2,1036 after 9·0,25·0,9349 = 2,103525)."""
    if isinstance(member, A.Number) and isinstance(ans, A.Number):
        pair = [(member, ans)]
    elif isinstance(member, A.Vector) and isinstance(ans, A.Vector) and len(member.components) == len(ans.components):
        pair = list(zip(member.components, ans.components))
    else:
        return False
    return all(C.close(m.value, a.value, tol) or (a.half_ulp is not None and abs(m.value - a.value) <= a.half_ulp * 1.000001)
               for m, a in pair)


def _same_value(a, b) -> bool:
    """Equal as answers (floats of a re-run against the exact values: names and lists only)."""
    if isinstance(a, (str, list)) or isinstance(b, (str, list)):
        return a == b
    return True   # numbers and vectors: readings differ in decisions, not in values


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


def _name_key(name: str) -> str:
    """P2, p2 and P_2 are one name (and P.1, P_1 one piece)."""
    return name.lower().replace("_", "").replace(".", "")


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
