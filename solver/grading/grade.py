"""Grading answers against the solver: one part, or a student's whole problem with
error carried forward (ECF) and misconception feedback.

The grader never computes a course formula: expected values come from ``solve``; ECF
re-runs ``solve`` with the student's wrong values substituted for the steps they
answered; misconceptions re-run it with one wrong rule (see misconceptions.py).
"""

from __future__ import annotations

import bisect
import math
import re
from dataclasses import dataclass, field, replace
from typing import Mapping

import sympy as sp

from ..arith import Uncertain
from ..derivation import Undefined
from ..errors import AnswerParseError, DegenerateGeometry, SolverError
from ..parts import Kind, find_part
from ..expr import parse
from ..problem import Problem
from ..report.mathtext import plain_symbols
from ..report.wording import reason_text
from ..solve import Solution, derive, solve
from ..topics import topic_module
from . import answers as A
from . import compare as C
from . import kinds as K
from . import reader as R
from .kinds import kind_of
from .misconceptions import mistakes_for
from .variants import split_variant_id
from .words import feedback, reason

VERDICTS = ("correct", "partial", "incorrect", "invalid", "missing", "error")
# partial credits that read the answer as the right value: a named wrong rule never replaces them
ACCEPTED_READINGS = ("too_few_digits", "radians_for_degrees", "exact_required",
                     "last_step_wrong")     # the working shows the right value: no wrong rule gave it
# sets of extra parts (pixels beyond a depth buffer's list) one problem is solved for, each an exact
# solve: a class asks the same few; one asking a new set on every row stops being answered
MAX_ASKINGS = 1000
# wrong values that a re-run with the student's own rounded steps may explain
_EARLY_CODES = ("wrong_value", "component_wrong", "length_wrong", "last_digit_wrong")


@dataclass(frozen=True)
class GradeResult:
    part: str
    score: float
    max_score: float
    verdict: str
    feedback: str
    expected: str
    rule: str = ""        # the named wrong rule (misconceptions.Mistake.name) the answer matched, if any
    ecf: bool = False     # credit given because the answer follows from the student's earlier wrong value
    review: str | None = None   # what the reader was unsure of (prose read past, a claim it could not map), for the teacher
    teacher: bool = False  # the score is a teacher's decision (grade --overrides), not the grader's
    code: str = ""        # what the feedback says (a key of words.FEEDBACK: signs_wrong …): the report groups by it


@dataclass(frozen=True)
class GradingConfig:
    """Per-problem settings, from the problem file's optional ``[grading]`` table."""
    tolerance: C.Tolerance = C.Tolerance()
    ecf_credit: float = 0.8
    points: Mapping[str, float] | None = None
    exact_parts: frozenset = frozenset()
    order_credit: str = "picture"      # or "subsequence": partial credit for a wrong painting order
    rule_credit: Mapping[str, float] = field(default_factory=dict)   # credit for a named rule, by its name
    slides_credit: float = 0.5         # a rule that is the slides' own formula (Σ/k, AP/PD as a weight), unless named
    early_credit: float = 0.8          # a value computed from the student's own rounded intermediates
    order_missing_credit: float = 0.5  # an otherwise right order that leaves one name out
    last_step_credit: float = 0.0      # a working that reaches the right value, then a wrong value concluded
    reason_credit: float = 0.5         # a right conclusion beside a wrong claim of its working or justification

    @classmethod
    def of(cls, problem: Problem) -> "GradingConfig":
        g = problem.raw.get("grading", {}) if isinstance(problem.raw, dict) else {}
        if not isinstance(g, dict):
            return cls()
        tol = C.Tolerance(float(g.get("rtol", 1e-3)), float(g.get("atol", 1e-6)), float(g.get("partial", 0.5)),
                          int(g.get("decimals", 2)), int(g.get("sig_figs", 3)),
                          float(g.get("coarse_credit", 0.75)), float(g.get("digit_slip_credit", 0.5)),
                          float(g.get("radians_credit", 0.75)))
        form = g.get("form", {})
        exact = frozenset(k for k, v in form.items() if v == "exact") if isinstance(form, dict) else frozenset()
        points = g.get("points") if isinstance(g.get("points"), dict) else None
        credit = "subsequence" if g.get("order_credit") == "subsequence" else "picture"
        rules = g.get("rule_credit") if isinstance(g.get("rule_credit"), dict) else {}
        rules = {str(k): min(1.0, max(0.0, _credit(v))) for k, v in rules.items()}
        reason = min(1.0, max(0.0, _credit(g.get("reason_credit", 0.5))))
        return cls(tol, float(g.get("ecf_credit", 0.8)), points, exact, credit, rules,
                   float(g.get("slides_credit", 0.5)), float(g.get("early_rounding_credit", 0.8)),
                   float(g.get("order_missing_credit", 0.5)), float(g.get("last_step_credit", 0.0)),
                   reason_credit=reason)

    def max_score(self, part: str) -> float:
        return float(self.points.get(part, 1)) if self.points else 1.0

    def credit_of(self, rule) -> float:
        """What an answer by a named wrong rule earns: ``rule_credit`` for it, else the slides'
        credit for the slides' own formulas, else nothing."""
        if rule.name in self.rule_credit:
            return self.rule_credit[rule.name]
        return self.slides_credit if getattr(rule, "slides", False) else 0.0


def part_kind(part: str, value=None, problem=None) -> str:
    """The answer kind a topic declares for ``part`` (number, vector, faces, order …); without
    a problem, the kind of a part of that name in any topic (for tools and benchmarks)."""
    if problem is not None:
        return kind_of(problem, part)[0].kind.value
    from ..problem import TOPICS
    for topic in TOPICS:
        found = find_part(getattr(topic_module(topic), "ANSWER_PARTS", ()), part)
        if found is not None and (found.kind is not Kind.NUMBER or not isinstance(value, tuple)):
            return found.kind.value
    return "vector" if isinstance(value, tuple) else "number"


class Grader:
    """Grades answers; caches solutions, re-runs and parsed answers across calls.

    ``full``: the slow path kept for the benchmark and the same-bytes test: every named
    mistake re-runs the whole problem (otherwise only the part a wrong answer is to)."""

    def __init__(self, lang: str = "en", *, full: bool = False):
        self.lang = lang
        self.full = full
        self._solutions: dict = {}
        self._deps: dict = {}
        self._expected: dict = {}
        self._floats: dict = {}
        self._memo: dict = {}
        self._early_possible: dict = {}     # memo key → may early rounding explain this answer?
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
        """The steps ``part`` is computed from: those a lazy run for it records, up to its own
        step (a step's inputs are computed before it, so a step recorded after it is none of
        them, even where a topic computes a whole scan line at once)."""
        return self._lazy(problem, part)[0]

    def _lazy(self, problem: Problem, part: str) -> tuple[frozenset, frozenset]:
        """(the steps ``part`` is computed from, the conventions its lazy run reads). The fast path
        records both once per structure of an exercise's variants (:meth:`_structure`); the full
        path runs it for every variant, reading no conventions."""
        key = (problem.id, id(problem), part)
        found = self._deps.get(key)
        if found is None:
            shared = None if self.full else (*self._structure(problem), part)
            found = self._deps.get(shared) if shared is not None else None
            if found is None:
                reads = None if self.full else _Reads(problem.conventions)
                try:
                    run = problem if reads is None else replace(problem, conventions=reads)
                    steps = solve(run, exact=False, ask=[part], trace=False).steps
                except Exception:  # noqa: BLE001 - a topic that used the stand-in otherwise: run as it is
                    if reads is None:
                        raise
                    steps = solve(problem, exact=False, ask=[part], trace=False).steps
                    reads.read.update([*problem.conventions, "mistake"])     # every rule re-run
                names = [s.name for s in steps]
                found = (frozenset(names[:names.index(part) + 1] if part in names else names),
                         frozenset(reads.read) if reads is not None else frozenset())
                if shared is not None:
                    self._deps[shared] = found
            self._deps[key] = found
        return found

    def _structure(self, problem: Problem) -> tuple:
        """What a lazy run's recording of the steps depends on, for the variants of one exercise:
        its exact solution's steps in order, each with its rule, its note and what of its value is
        not a number (a verdict, a name, an undefined value, a decision), and its warnings. Two
        variants of one exercise with the same structure record the same steps for a part (their
        numbers differ, their derivation does not): ``depends_on`` is computed once for them. The
        full path (``full``) computes it for every variant."""
        key = (problem.id, id(problem), "structure")
        found = self._parts.get(key)
        if found is None:
            exact = self.solution(problem)
            split = split_variant_id(problem.id)
            steps = tuple((s.name, s.rule, s.note, s.note_params if s.note else (), _shape(s.value)) for s in exact.steps)
            found = self._parts[key] = (split[0] if split else problem.id, problem.topic, exact.parts, steps,
                                        tuple(code for code, _ in exact.warnings))
        return found

    def _plain_lazy(self, problem: Problem, part: str) -> Solution:
        """A float run for ``part`` alone, as a named mistake's re-run is made but with no rule."""
        key = (problem.id, id(problem), (), "plain", (part,))
        sol = self._solutions.get(key)
        if sol is None:
            sol = self._solutions[key] = solve(problem, exact=False, ask=[part], trace=False)
        return sol

    def expected_text(self, problem: Problem, part: str, value) -> str:
        key = (problem.id, id(problem), part)
        text = self._expected.get(key)
        if text is None:
            text = self._expected[key] = kind_of(problem, part)[0].expected(value, self.lang, problem)
        return text

    # one part -----------------------------------------------------------------------
    def grade_part(self, problem: Problem, part: str, text, *, cfg: GradingConfig | None = None) -> GradeResult:
        return self.grade(problem, {part: text}, cfg=cfg)[part]

    def grade(self, problem: Problem, answers: Mapping[str, object], *,
              cfg: GradingConfig | None = None) -> dict[str, GradeResult]:
        """Grade a student's answers to one problem, in solution order, with ECF."""
        problem = self._asking(problem, answers)
        if cfg is None:
            cfg = self._default_cfg.get((problem.id, id(problem)))
            if cfg is None:
                cfg = self._default_cfg[(problem.id, id(problem))] = GradingConfig.of(problem)
        exact = self.solution(problem)
        graded: dict[str, tuple] = {}
        subs: dict[str, object] = {}
        written: dict[str, object] = {}     # right answers as written (rounded), for early rounding
        order = [p for p in exact.parts if p in answers] + [p for p in answers if p not in exact.answers]
        for part in order:
            graded[part] = self._grade_one(problem, part, answers[part], exact, cfg, subs, written)
        return {part: _reviewed(self._on_paper(problem, part, graded, cfg, exact), graded[part][0].review)
                for part in graded}

    def _asking(self, problem: Problem, answers) -> Problem:
        """The problem, asked also at the parts its topic can answer beyond its own list (a
        depth buffer at any pixel of its raster: ``with_parts``); cached per set of parts."""
        extra = tuple(sorted(p for p in answers if isinstance(p, str) and p not in self._part_names(problem)))
        if not extra:
            return problem
        key = (problem.id, id(problem), extra, "asking")
        found = self._parts.get(key)
        if found is None:
            count = (problem.id, id(problem), "askings")
            self._parts[count] = self._parts.get(count, 0) + 1
            if self._parts[count] > MAX_ASKINGS:    # a hostile class asking new pixels on every row
                return problem
            extend = getattr(topic_module(problem.topic), "with_parts", None)
            try:
                wider = extend(problem, extra) if extend else problem
            except Exception:  # noqa: BLE001 - a part no topic can answer stays unknown
                wider = problem
            found = self._parts[key] = (wider, problem)    # the original kept: its id stays its own
        return found[0]

    def _grade_one(self, problem, part, text, exact: Solution, cfg: GradingConfig, subs: dict,
                   written: dict | None = None) -> GradeResult:
        """Grade one answer; the same answer in the same ECF context is graded once (a class
        repeats answers a lot), and a wrong value joins ``subs`` for the parts after it."""
        relevant = ()
        if part in exact.answers and any(wrong for _, wrong in subs.values()):
            deps = self.depends_on(problem, part)
            # every value the student gave that this part uses, right ones too (a right L stays the
            # student's L when a wrong d is substituted), once one of them is wrong
            if any(wrong for k, (_, wrong) in subs.items() if k in deps):
                relevant = tuple(sorted((k, v) for k, (v, _) in subs.items() if k in deps))
        key = (problem.id, id(problem), id(cfg) if cfg is not self._default_cfg.get((problem.id, id(problem))) else 0,
               part, text if isinstance(text, str) else repr(text), relevant)
        hit = self._memo.get(key)
        if hit is None:
            if len(self._memo) > 500_000:   # bound the memory a huge, varied class can take
                self._memo.clear()
                self._early_possible.clear()
            try:
                hit = self._grade_fresh(problem, part, text, exact, cfg, dict(relevant))
            except Exception as err:  # noqa: BLE001 - an internal fault is this row's verdict, not the class's
                hit = (self._error_result(part, cfg, err), None, None, None, None)
            self._memo[key] = hit
            # a wrong value only, near the right one: a coarse rounding of the right value stays that,
            # never "rounded early"; a far one follows from no rounding (known once per answer)
            self._early_possible[key] = hit[2] is not None and hit[2][0][1] in _EARLY_CODES and not hit[2][1] \
                and not hit[0].ecf and self._near_right(problem, part, exact, hit[3])
        if written is not None and self._early_possible.get(key):
            hit = self._early_rounding(problem, part, text, exact, cfg, written, relevant, key, hit)
        result, sub = hit[0], hit[1]
        if sub is not None:   # a right value is kept as the solver's own (one memo key for every student)
            wrong = result.score < result.max_score
            subs[part] = (sub if wrong else ("exact", part), wrong)
            if not wrong and written is not None and _rounded_as_written(hit[3]):
                written[part] = sub
        return hit

    def _near_right(self, problem, part, exact, ans) -> bool:
        """A numeric answer within 5 % of the right value (where early rounding may explain it)."""
        value = exact.answers.get(part)
        if ans is None or value is None or isinstance(value, Undefined) or not kind_of(problem, part)[0].chain:
            return False
        try:
            return _near(ans, self._float(exact, part, value), 0.05)
        except (TypeError, ValueError):
            return False

    def _early_rounding(self, problem, part, text, exact, cfg, written, relevant, key, hit):
        """A wrong value that follows from the student's own rounded intermediates: the right
        ones as written (cos θ = 0,93, then I = 9·0,25·0,93), or the parts it is computed from
        rounded to the decimals a student keeps (2 to 4): ``early_credit``, named "rounded too
        early". Tried only for a value near the right one; cached like a grade."""
        deps = self.depends_on(problem, part)
        mine = tuple(sorted((k, v) for k, v in written.items() if k in deps and k not in dict(relevant)))
        ekey = (*key, "early", mine)
        found = self._memo.get(ekey)
        if found is None:
            try:
                found = self._early_fresh(problem, part, exact, cfg, dict(mine), dict(relevant), hit)
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
                found = hit
            self._memo[ekey] = found
        return found

    def _early_fresh(self, problem, part, exact, cfg, mine: dict, relevant: dict, hit):
        result, sub, _, ans, kind = hit
        if not kind.chain or not isinstance(ans, (A.Number, A.Vector)) or part not in exact.answers:
            return hit
        value = exact.answers[part]
        if isinstance(value, Undefined) or not _near(ans, self._float(exact, part, value), 0.05):
            return hit
        deps = [q for q in exact.parts if q in self.depends_on(problem, part) and q != part and q in exact.answers]
        # the scalars a student rounds on the way (cos θ, I_B), not the vectors they keep whole
        scalars = [q for q in deps if kind_of(problem, q)[0].kind in (Kind.NUMBER, Kind.ANGLE) and q not in relevant]
        base = {k: _exact_sub(v) for k, v in mine.items()}
        base.update({k: (self._right_sub(exact, k) if v[0] == "exact" else _exact_sub(v)) for k, v in relevant.items()})
        tries = [(base, sorted(mine), cfg.early_credit)] if mine else []
        others = [q for q in scalars if q not in mine]
        credit = cfg.early_credit
        for d in (4, 3, 2):     # the decimals a student keeps: every scalar it uses rounded, or one of the last few
            for chosen in [others] + [[q] for q in reversed(others)][:4]:
                rounded = {q: _rounded_value(exact.answers[q], self._float(exact, q, exact.answers[q]), d) for q in chosen}
                if chosen and all(v is not None for v in rounded.values()):
                    tries.append(({**base, **rounded}, sorted(mine) + chosen, credit))
        for substitute, named, credit in tries:
            rerun = self.solution(problem, substitute=tuple(sorted(substitute.items())), ask=(part,))
            other = rerun.answers.get(part)
            if other is not None and self._matches(kind, ans, other, problem, cfg, rerun, part):
                if credit <= result.score / result.max_score:
                    return hit
                names = ", ".join(self.said_name(problem, q) for q in named)
                base_result = (credit, "early_rounding", {"parts": names}, "")
                res = self._result(part, result.max_score, base_result, result.expected)
                return res, sub, None, ans, kind
        return hit

    def _grade_fresh(self, problem, part, text, exact, cfg, relevant) -> tuple:
        """(result, the value for ECF, the diagnosis to settle on the whole paper or None, the
        parsed answer and its kind)."""
        lang, max_score, work = self.lang, cfg.max_score(part), None
        if part not in exact.answers:
            return GradeResult(part, 0.0, max_score, "invalid",
                               feedback("unknown_part", lang, problem=problem.id, part=part), ""), None, None, None, None
        value = exact.answers[part]
        expected_text = self.expected_text(problem, part, value)
        if text is None or (isinstance(text, str) and not text.strip()):
            return GradeResult(part, 0.0, max_score, "missing", feedback("missing", lang), expected_text), None, None, None, None
        kind, declared = kind_of(problem, part)
        if kind.kind is Kind.RECORD:   # a record (tests, splits): shown, not graded, not counted
            return GradeResult(part, 0.0, 0.0, "invalid", feedback("not_graded", lang), expected_text), None, None, None, None
        typed = text if isinstance(text, str) else str(text)
        try:
            cleaned = A.clean(typed)
            if R.is_blank(cleaned):    # "-", "?", "bỏ trống", "không biết": no answer, not an unreadable one
                return GradeResult(part, 0.0, max_score, "missing", feedback("missing", lang), expected_text), \
                    None, None, None, None
            ans, work = kind.take(cleaned, value, problem, declared)
        except R.Blank:                # "không biết làm câu này": no answer
            return GradeResult(part, 0.0, max_score, "missing", feedback("missing", lang), expected_text), \
                None, None, None, None
        except AnswerParseError as err:
            if err.text != typed:   # place the error in the answer as typed (inside it: "ko" was read "không")
                err = AnswerParseError(typed, min(err.offset + _lead_spaces(typed), max(0, len(typed) - 1)), err.reason)
            msg = feedback("invalid", lang, reason=reason(err.reason, lang), pos=err.offset + 1, pointer=_pointer(err))
            return GradeResult(part, 0.0, max_score, "invalid", msg, expected_text), None, None, None, None
        score, code, params = self._compare(kind, ans, value, problem, cfg, exact, part)
        compared = score                 # the answer against this part's value, before any reason
        if work is not None and work.members:
            score, code, params = self._check_working(kind, work, ans, value, (score, code, params), cfg, exact, part)
        wrong_claims, unsure, claimed = self._claims(problem, part, work, exact, cfg)
        if wrong_claims and score >= 1.0:   # right verdict, wrong reason
            claim, target = wrong_claims[0]
            score, code, params = cfg.reason_credit, "wrong_reason", self._claim_params(problem, claim, target, exact)
        false = _false_comparison(work)
        if false and score >= 1.0 and code != "wrong_reason":   # "T1 vì 2 > 3": a reason false by eye
            score, code, params = cfg.reason_credit, "false_comparison", {"claim": false}
        reading = self._reading(problem, part, kind, ans, cfg, value, score) if code != "wrong_reason" else None
        if reading is not None:   # another reading of the lecture, right unless the problem fixes it
            score, code, params = reading
            if wrong_claims and score >= 1.0:   # right by that reading, with a wrong reason
                claim, target = wrong_claims[0]
                score, code, params = cfg.reason_credit, "wrong_reason", self._claim_params(problem, claim, target, exact)
        impossible = self._impossible(problem, part, declared, ans, value) if score < 1.0 else ""
        carried = dict(relevant)
        if claimed and score < 1.0 and code != "wrong_reason":   # a wrong intermediate written in the working is the student's own value
            deps = self.depends_on(problem, part)
            carried.update({k: v for k, v in claimed.items() if k in deps})
            if not any(v[0] != "exact" for v in carried.values()):
                carried = dict(relevant)
        if score < 1.0 and carried and not impossible and code != "wrong_reason":    # a cos θ above 1 earns nothing carried forward
            ecf = self._ecf(problem, part, kind, ans, cfg, carried)
            if ecf is not None:
                names = ", ".join(self.said_name(problem, k) for k in ecf if carried[k][0] != "exact")
                score, code, params = max(score, cfg.ecf_credit), "ecf", {"part": names}
        rules = ()
        if score < 1.0 and code not in ("ecf", "working_slip", "wrong_reason"):
            rules = self._misconceptions(problem, part, kind, ans, cfg, exact)
        params = {"expected": expected_text, **params}
        if isinstance(value, Undefined):
            params.setdefault("reason", reason_text(value, lang))
        note = impossible if score < 1.0 else ""
        misnamed = self._misnamed(problem, part, declared, work)
        wrong_note = ""
        if wrong_claims and code != "wrong_reason":
            claim, target = wrong_claims[0]
            wrong_note = feedback("claim_wrong", lang, **self._claim_params(problem, claim, target, exact))
        note = "; ".join(n for n in (note, misnamed, wrong_note) if n)
        base = (score, code, params, note)
        result = self._result(part, max_score, base, expected_text)
        if rules:
            result = self._with_rule(part, max_score, base, kind, rules[0], cfg, expected_text, possible=True)
        result = _reviewed(result, self._review(work, unsure, self._two_readings(
            problem, part, kind, ans, work, value, cfg, exact, result.score / max_score if max_score else 0.0,
            compared)))
        diagnosis = (base, rules, expected_text) if rules or code in _EARLY_CODES or code == "signs_wrong" else None
        return result, kind.substitutable(ans), diagnosis, ans, kind

    def _result(self, part, max_score, base, expected_text, rule: str = "") -> GradeResult:
        score, code, params, note = base
        verdict = "correct" if score >= 1.0 else ("partial" if score > 0 else "incorrect")
        text = _joined(feedback(code, self.lang, **params), note)
        return GradeResult(part, round(score * max_score, 6), max_score, verdict, text, expected_text,
                           rule, code == "ecf", code=code)

    def _with_rule(self, part, max_score, base, kind, rule, cfg, expected_text, possible: bool) -> GradeResult:
        """The result when wrong rule ``rule`` explains the answer: what the problem gives that
        rule (0 by default; a partly right set or order keeps its share); ``possible``: the
        paper has no other answer it explains, so it is said as a possibility."""
        score, code, params, note = base
        mist = rule.text(self.lang, part)
        credit = cfg.credit_of(rule)
        shares = kind.shares or (kind.rule_decides and cfg.order_credit == "subsequence")
        if kind.shares or (kind.rule_decides and code != "order_reversed"):   # reversed: the rule says it
            mist = f"{mist} ({feedback(code, self.lang, **params)})"
        if shares:
            score = max(score, credit)
        elif score > credit and not kind.rule_decides and code in ACCEPTED_READINGS:
            # a named mistake is never preferred to an accepted credit (a rounding one step
            # too coarse, radians for degrees): the answer is also the right value, read so
            return self._result(part, max_score, base, expected_text)
        else:
            score = credit
        return self._result(part, max_score, (score, "misconception_possible" if possible else "misconception",
                                              {"message": mist}, note), expected_text, rule.name)

    # the whole paper ----------------------------------------------------------------
    def _on_paper(self, problem, part, graded, cfg, exact) -> GradeResult:
        """A diagnosis that fits the whole paper: a wrong rule is named only when no other
        answer of the student contradicts it (a right answer where the rule gives another
        value); of several, the one that explains most answers; said for sure only when it
        explains another answer too. A bare "wrong" names the first wrong step before it."""
        result, _, diagnosis, _, kind = graded[part][:5]
        if diagnosis is None or len(graded) == 1 and not diagnosis[1]:
            return result
        base, rules, expected_text = diagnosis
        max_score = result.max_score
        best, best_support = None, -1
        for rule in rules:
            support = self._support(problem, part, rule, graded, cfg, exact)
            if support is not None and support > best_support:
                best, best_support = rule, support
        if best is not None:
            return self._with_rule(part, max_score, base, kind, best, cfg, expected_text, possible=best_support == 0)
        score, code, params, note = base
        step = self._first_wrong_step(problem, part, graded)
        if step:
            note = f"{note}; {step}" if note else step
        return self._result(part, max_score, (score, code, params, note), expected_text)

    def _support(self, problem, part, rule, graded, cfg, exact) -> int | None:
        """How many other answers the wrong rule explains, or None when one contradicts it."""
        try:
            wrong = self.solution(problem, mistake=rule.conventions)
        except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
            return 0
        support = 0
        for other, (res, _, _, ans, kind) in graded.items():
            if other == part or ans is None or other not in wrong.answers or res.verdict in ("invalid", "missing", "error"):
                continue
            value = wrong.answers[other]
            differs = not self._same_as_right(kind, value, problem, cfg, wrong, exact, other)
            if res.verdict == "correct" and differs:
                return None
            if differs and self._matches(kind, ans, value, problem, cfg, wrong, other):
                support += 1
        return support

    def _first_wrong_step(self, problem, part, graded) -> str:
        """For a wrong value: the first step before it the student got wrong, or that the
        steps before it are right (then the slip is in this one). A wrong step is named only
        when the paper lets it be the cause: no right answer computed from it stands between
        it and this part (N wrong but cos θ right: the slip is after cos θ, not in N)."""
        deps = self.depends_on(problem, part)
        before = [q for q in graded if q != part and q in deps and graded[q][0].verdict not in ("missing", "invalid", "error")]
        right = [q for q in before if graded[q][0].verdict == "correct"]
        wrong = [q for q in before if graded[q][0].verdict == "incorrect"
                 and not any(q in self.depends_on(problem, r) for r in right)]
        if wrong:
            return feedback("first_wrong_step", self.lang, part=self.said_name(problem, wrong[0]))
        screened = all(any(q in self.depends_on(problem, r) for r in right) for q in before if q not in right)
        if right and screened:      # every step the slip could come from is right, or is behind a right one
            return feedback("steps_before_right", self.lang, parts=", ".join(self.said_name(problem, q) for q in right))
        return ""

    def part_name(self, problem, part: str) -> str:
        """The part as the lecture names it (N of face BCE, cos θ of light 1), never its path."""
        _, declared = kind_of(problem, part)
        return declared.name(part, self.lang) if declared else part

    def said_name(self, problem, part: str) -> str:
        """The part's name as feedback (plain text: a CSV cell, a terminal) says it: the lecture's
        symbols without an underscore (N_P → "N tại P", θ₁), see :func:`mathtext.plain_symbols`."""
        return plain_symbols(self.part_name(problem, part), self.lang)

    def _misnamed(self, problem, part, declared, work) -> str:
        """When the working names another quantity of the topic (``cos θ = …`` for I), say so."""
        if work is None or not work.names or declared is None or not declared.symbols:
            return ""
        written = work.names[0]
        if declared.written_as(written):
            return ""
        table = getattr(topic_module(problem.topic), "ANSWER_PARTS", ())
        if not any(p is not declared and p.written_as(written) for p in table):
            return ""
        return feedback("misnamed", self.lang, written=written.strip(), part=plain_symbols(declared.name(part, self.lang), self.lang))

    def _impossible(self, problem, part, declared, ans, value) -> str:
        """Why a value cannot be (I < 0, cos θ > 1, a weight outside [0, 1]), or ""."""
        if declared is None or declared.range is None or not isinstance(ans, A.Number) or isinstance(value, Undefined):
            return ""
        lo, hi = declared.range
        try:
            inside = (lo is None or float(value) >= lo) and (hi is None or float(value) <= hi)
        except (TypeError, ValueError):
            return ""
        if not inside:
            return ""   # the right value itself is outside (an unclamped cos): no rule to state
        name = declared.name(part, self.lang)
        if lo is not None and ans.value < lo - 1e-12:
            code = "impossible_low"
        elif hi is not None and ans.value > hi + 1e-12:
            code = "impossible_high"
        else:
            return ""
        return feedback(code, self.lang, name=name, lo=_bound(lo, self.lang), hi=_bound(hi, self.lang))

    def _error_result(self, part, cfg: GradingConfig, err: Exception) -> GradeResult:
        return GradeResult(part, 0.0, cfg.max_score(part), "error",
                           feedback("internal_error", self.lang, name=type(err).__name__), "")

    # parsing and comparing -------------------------------------------------------------
    def _context(self, problem, sol, part, cfg, declared=None) -> K.Context:
        return K.Context(problem, sol, part, cfg, self, declared)

    def _check_working(self, kind, work, ans, value, judged, cfg, sol, part):
        """Members of the chain that can be evaluated must agree with the answer: a slip in
        the working costs the credit of a right final value (partial) and is named; a right
        working before a wrong final value is named too."""
        score, code, params = judged
        for member, _ in work.members:
            try:
                m = kind.parse(member, value, None)
            except (AnswerParseError, TypeError, AttributeError):
                m = None
            if isinstance(m, A.UndefinedAnswer) or isinstance(ans, A.UndefinedAnswer):
                continue
            if m is None or not _agrees(kind.comparable(m), kind.comparable(ans), cfg.tolerance):
                dotted = _product_dots(kind, member, value, ans, cfg)
                if dotted is not None:
                    continue   # 4.0 + 5.(−2): "." read as the product dot, the working agrees
                if m is None:
                    continue   # a formula with names (Ia·ka): nothing to check
            if _agrees(kind.comparable(m), kind.comparable(ans), cfg.tolerance):
                continue
            if score >= 1.0:
                return cfg.tolerance.partial, "working_slip", {"member": member, "answer": work.answer}
            if isinstance(value, Undefined):
                break
            right = self._compare(kind, m, value, None, cfg, sol, part)[0] >= 1.0
            if right:   # the working reaches the right value; only the value concluded from it is wrong
                return cfg.last_step_credit, "last_step_wrong", {"member": member, "answer": work.answer}
            return 0.0, "working_disagrees", {"member": member, "answer": work.answer}
        return score, code, params

    # claims of the working ---------------------------------------------------------
    def _claims(self, problem, part, work, exact, cfg):
        """The claims of the working and justification, each mapped to the solution's step by
        its symbol and checked: (the wrong ones with their step, those that could not be
        mapped, the values claimed as {step: value for a re-run} for error carried forward)."""
        wrong, unsure, claimed = [], [], {}
        claims = getattr(work, "claims", ()) or ()
        deps = self.depends_on(problem, part) if claims and part in exact.answers else frozenset()
        for claim in claims:
            target = self._claim_part(problem, part, claim, exact)
            if target is None and isinstance(getattr(work, "members_of", None), tuple) and work.members_of:
                found = self._claim_of_members(problem, claim, work.members_of, exact, cfg)
                if found == "right":
                    continue
                if found is not None:        # "AED, CDE, ABE vì V·N âm": false of every face listed
                    wrong.append((claim, found))
                    continue
            if target is None:
                unsure.append(claim)
                continue
            if target == part or target not in deps:
                continue      # a step after the answer is no reason for it
            verdict = self._claim_right(problem, claim, target, exact, cfg)
            if verdict is None:
                unsure.append(claim)
            elif verdict[0] is False:
                wrong.append((claim, target))
            if verdict is not None and verdict[1] is not None and claim.role in ("main", "working"):
                # an intermediate of the working is the student's own value (a reason given after
                # "vì" is no step of theirs to carry forward)
                claimed[target] = verdict[1] if verdict[0] is False else ("exact", target)
        return wrong, unsure, claimed

    def _claim_of_members(self, problem, claim, members, exact, cfg):
        """A claim said of every member of a set (no name written with it): "right" when it holds
        for each, the first member's step when it holds for none, None otherwise."""
        targets = []
        for name in members:
            key = R.name_key(name)
            found = [p for p in exact.answers
                     if any(key in {R.name_key(f) for f in (d.match(p) or ())} for d in claim.parts)]
            if len(found) != 1:
                return None
            targets.append(found[0])
        verdicts = [self._claim_right(problem, claim, t, exact, cfg) for t in targets]
        if not verdicts or any(v is None for v in verdicts):
            return None
        if all(v[0] for v in verdicts):
            return "right"
        return targets[0] if not any(v[0] for v in verdicts) else None

    def _claim_part(self, problem, part, claim, exact):
        """The step a claim names: the solution's parts its symbol's declarations match, narrowed
        by the index or names written with it, else by the asked part's own names (V·N for the
        verdict of face ACD is V·N of ACD); several left: the one whose value it states."""
        found = [p for p in exact.answers if any(d.match(p) is not None for d in claim.parts)]
        if len(found) > 1:
            fields = lambda p: {R.name_key(f) for d in claim.parts for f in (d.match(p) or ())}
            written = {R.name_key(x) for x in ((claim.index,) if claim.index else ()) + claim.names}
            if written:
                # z₂ for P2: an index names the field it ends (when none is written out whole)
                found = [p for p in found if written <= fields(p)] or \
                    [p for p in found if all(any(f.endswith(w) for f in fields(p)) for w in written)] or found
            if len(found) > 1:
                _, asked = kind_of(problem, part)
                mine = {R.name_key(f) for f in (asked.match(part) or ())} if asked else set()
                narrowed = [p for p in found if mine and fields(p) <= mine | fields(p) and fields(p) & mine]
                found = narrowed or found
        if len(found) > 1 and claim.value:
            found = [p for p in found if (self._claim_right(problem, claim, p, exact, None) or (False,))[0] is True][:1]
        return found[0] if len(found) == 1 else None

    def _claim_right(self, problem, claim, target, exact, cfg):
        """(right?, its value for a re-run or None), or None when it cannot be read."""
        kind, _ = kind_of(problem, target)
        value = exact.answers[target]
        if isinstance(value, Undefined) or kind.kind not in (Kind.NUMBER, Kind.ANGLE, Kind.VECTOR, Kind.NORMAL):
            return None
        cfg = cfg or self._default_cfg.get((problem.id, id(problem))) or GradingConfig.of(problem)
        right, sub = True, None
        if claim.value:
            try:
                ans = kind.parse(claim.value, value, problem)
            except (AnswerParseError, TypeError, ValueError):
                ans = self._named_vector(problem, claim.value) if isinstance(value, tuple) else None
                if ans is None:
                    return None
            if isinstance(ans, A.UndefinedAnswer):
                return None
            right = self._compare(kind, ans, value, problem, cfg, exact, target)[0] > 0
            sub = kind.substitutable(ans)
        if claim.relation and right and not isinstance(value, tuple):
            try:
                bound = A.number(claim.relation[1]).value
            except AnswerParseError:
                return None
            f = self._float(exact, target, value)
            right = {"<": f < bound, ">": f > bound, "≤": f <= bound, "≥": f >= bound, "≠": f != bound}[claim.relation[0]]
        return right, sub

    def _named_vector(self, problem, text: str):
        """A vector claimed with the problem's points (V = P − B), or None; the topic may give
        its own names of given vectors (``NAMED_VALUES``: the eye P)."""
        gv = problem.given
        points = dict(gv.get("points") or {}) if isinstance(gv.get("points"), dict) else {}
        for name, key in getattr(topic_module(problem.topic), "NAMED_VALUES", {}).items():
            if isinstance(gv.get(key), tuple) and name not in points:
                points[name] = gv[key]
        try:
            return A.named_vector(text, points)
        except (AnswerParseError, TypeError, ValueError):
            return None

    def _claim_params(self, problem, claim, target, exact) -> dict:
        value = exact.answers[target]
        return {"claim": claim.text, "name": self.said_name(problem, target),
                "value": self.expected_text(problem, target, value)}

    def _review(self, work, unsure, readings: tuple = ()) -> str | None:
        """What the reader was unsure of, said for the teacher, or None."""
        said = []
        for code, detail in tuple(getattr(work, "review", ()) or ()) + tuple(readings):
            said.append(feedback(f"review_{code}", self.lang, words=detail))
        for claim in unsure[:2]:
            said.append(feedback("review_unmapped", self.lang, claim=claim.text))
        return "; ".join(dict.fromkeys(said)) or None

    # two readings of one answer --------------------------------------------------------
    def _two_readings(self, problem, part, kind, ans, work, value, cfg, exact, score: float,
                      compared: float) -> tuple:
        """Another reading of the answer that earns a different credit (and some), for the
        teacher to choose: the score stays the policy's. An angle in degrees written without a
        unit that is right read in radians; a bare number that is not this part's value but
        another asked quantity's (cos θ written where θ is asked)."""
        out = []
        for shown, alt, alt_shown in getattr(work, "alternatives", ()) or ():
            if isinstance(alt, A.UndefinedAnswer):
                alt_shown = "không xác định" if self.lang == "vi" else "undefined"
            other = self._compare(kind, alt, value, problem, cfg, exact, part)[0]
            if abs(other - score) > 1e-9:
                out.append(("two_readings", f"{shown} ({self._credit(score)}) / {alt_shown} ({self._credit(other)})"))
        if not isinstance(ans, A.Number) or isinstance(value, Undefined):
            return tuple(out)
        if kind.kind is Kind.ANGLE and not C.marked_radians(ans) and not ans.unit and "°" not in ans.text:
            alt = A.Number(ans.text, ans.value, ans.exact_form, ans.half_ulp, "rad")
            other = self._compare(kind, alt, value, problem, cfg, exact, part)[0]
            if other > 0 and abs(other - score) > 1e-9:
                out.append(("two_readings", f"{ans.text}° ({self._credit(score)}) / "
                                            f"{ans.text} rad ({self._credit(other)})"))
        if compared < 1.0 and score < 1.0 and ans.value != 0 and not (work is not None and work.names):
            same = self._another_quantity(problem, part, ans, cfg, exact)
            if same is not None:
                out.append(("two_readings", f"{ans.text}: {self.part_name(problem, part)} "
                                            f"({self._credit(score)}) / {self.part_name(problem, same)} (1)"))
        return tuple(out)

    def _credit(self, score: float) -> str:
        text = f"{round(score, 4):g}"
        return text.replace(".", ",") if self.lang == "vi" else text

    def _another_quantity(self, problem, part, ans, cfg, exact):
        """The one other quantity of the problem (another part's declaration: not the same
        quantity of another face or pixel) whose value the number is, or None."""
        _, declared = kind_of(problem, part)
        key = (id(exact), "numbers")
        numbers = self._floats.get(key)
        if numbers is None:          # the numbers of the solution, by value (a wrong answer looks one up)
            numbers = []
            for q, v in exact.answers.items():
                k, d = kind_of(problem, q)
                if k.kind in (Kind.NUMBER, Kind.ANGLE) and not isinstance(v, Undefined):
                    try:
                        f = self._float(exact, q, v)
                    except (TypeError, ValueError, OverflowError):
                        continue
                    if math.isfinite(f):
                        numbers.append((f, q, k, d, v))
            numbers.sort(key=lambda n: n[0])
            self._floats[key] = numbers = (numbers, [n[0] for n in numbers])
        rows, floats = numbers
        near = 0.02 * max(1.0, abs(ans.value))
        found = []
        for f, q, k, d, v in rows[bisect.bisect_left(floats, ans.value - near):bisect.bisect_right(floats, ans.value + near)]:
            if d is declared or q == part:
                continue
            if self._compare(k, ans, v, problem, cfg, exact, q)[0] >= 1.0:
                found.append(q)
                if len(found) > 1:
                    return None
        return found[0] if found else None

    def _float(self, sol, part, value):
        """The solver's value in floats, converted once per solution and part."""
        key = (id(sol), part)
        f = self._floats.get(key)
        if f is None:
            f = tuple(float(c) for c in value) if isinstance(value, tuple) else float(value)
            self._floats[key] = f
        return f

    def _compare(self, kind, ans, value, problem, cfg, sol, part):
        return kind.compare(ans, value, self._context(problem, sol, part, cfg))

    def _order_rules(self, ctx: K.Context):
        """(acceptable, must_precede) for an order part, from the topic: only for the exact
        solution (a wrong rule's or a re-run's order is matched as it stands), and the pairs
        only for a painting order."""
        if ctx.sol is not self.solution(ctx.problem):
            return None, None
        key = (ctx.problem.id, id(ctx.problem), ctx.part, "order_rules")
        rules = self._floats.get(key)
        if rules is None:
            find = getattr(topic_module(ctx.problem.topic), "order_rules", None)
            acceptable, pairs = find(ctx.part, ctx.sol) if find else (None, None)
            _, declared = kind_of(ctx.problem, ctx.part)
            painting = declared is not None and declared.painting
            rules = self._floats[key] = (acceptable, pairs if painting else None)
        return rules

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
            elif kind.kind not in (Kind.NUMBER, Kind.ANGLE, Kind.VECTOR, Kind.NORMAL, Kind.PLANE):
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
            exact = self.solution(problem)
            relevant = tuple(sorted((k, self._right_sub(exact, k) if v[0] == "exact" else _exact_sub(v))
                                    for k, v in subs.items()))
            rerun = self.solution(problem, substitute=relevant, ask=(part,))
        except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
            return None
        value = rerun.answers.get(part)
        if value is not None and self._matches(kind, ans, value, problem, cfg, rerun, part):
            return [k for k, _ in relevant]
        if value is not None and self._between_roundings(problem, part, kind, ans, subs, relevant, value):
            return [k for k, _ in relevant]
        return None

    def _between_roundings(self, problem, part, kind, ans, subs, relevant, value) -> bool:
        """Error carried forward at calculator precision: the student kept more digits of their
        wrong value than they wrote (d ≈ 2,24 written, 2,2360… used). Their unrounded value lies
        within half a unit of the last written place, so the answer follows when it lies between
        the values computed from the two ends of that interval (each within the tolerance)."""
        spread = [(k, v) for k, v in subs.items() if v[0] == "number" and _half_ulp_of(v) is not None]
        if not spread or not isinstance(ans, A.Number) or not _near(ans, _float_or_none(value), 0.05):
            return False    # far from the value as written: no rounding of the student's own reaches it
        ends = []
        for sign in (-1, 1):
            shifted = dict(relevant)
            for k, v in spread:
                shifted[k] = parse(v[1]) + sign * sp.Rational(repr(_half_ulp_of(v)))
            try:
                rerun = self.solution(problem, substitute=tuple(sorted(shifted.items())), ask=(part,))
                end = rerun.answers.get(part)
                ends.append(float(end))
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
                return False
        lo, hi = min(ends + [float(value)]), max(ends + [float(value)])
        slack = self._tolerance_of(ans)
        return lo - slack <= ans.value <= hi + slack

    @staticmethod
    def _tolerance_of(ans) -> float:
        return ans.half_ulp if ans.half_ulp is not None else 1e-3 * abs(ans.value)

    def _right_sub(self, exact, part):
        """A right answer, substituted in a re-run as the rational nearest its float (as a
        student's value is: cheap arithmetic, no radicals), or the exact value if not a number."""
        value = exact.answers[part]
        try:
            f = self._float(exact, part, value)
        except (TypeError, ValueError):
            return value
        return tuple(sp.Rational(repr(c)) for c in f) if isinstance(f, tuple) else sp.Rational(repr(f))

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

    def _misconceptions(self, problem, part, kind, ans, cfg, exact) -> tuple:
        """The wrong rules whose value the answer matches, the nearest value first."""
        found = []
        ask = () if self.full else (part,)      # the rule's value of this part only: what it is compared with
        reads = () if self.full else self._lazy(problem, part)[1]
        for m in mistakes_for(problem):
            try:
                if not self.full and _unread(m, problem, reads):
                    # the part's run reads none of the conventions the rule changes: the rule's run is
                    # the plain one, step for step (computed once for every such rule)
                    wrong = self._plain_lazy(problem, part)
                else:
                    wrong = self.solution(problem, mistake=m.conventions, ask=ask)
            except (DegenerateGeometry, ArithmeticError, ValueError, TypeError, SolverError, Uncertain):
                continue
            value = wrong.answers.get(part)
            if value is None or self._same_as_right(kind, value, problem, cfg, wrong, exact, part):
                continue   # this wrong rule changes nothing here: it explains no wrong answer
            if self._matches(kind, ans, value, problem, cfg, wrong, part):
                found.append((_distance(ans, self._float(wrong, part, value) if kind.chain else None), len(found), m))
        return tuple(m for _, _, m in sorted(found, key=lambda t: t[:2]))


_UNSET = object()      # a convention the problem does not set (a rule's "mistake")


class _Reads(Mapping):
    """A problem's conventions that note which of them a run reads (every one, when it
    iterates over them): a named mistake changing none of those leaves that run as it is.

    A rule's ``mistake``, which a problem never sets, is read as ``conventions.get("mistake")``
    and compared with a rule's name (``== "no_ambient"``): the run gets a stand-in for None that
    notes each name it is compared with (``("mistake", name)`` in ``read``), so a rule of another
    name leaves the run as it is; anything else done with it (its truth, its hash) notes the key
    itself, as any rule may change that."""

    def __init__(self, data: Mapping):
        self._data, self.read = data, set()

    def __getitem__(self, key):
        self.read.add(key)
        return self._data[key]

    def get(self, key, default=None):
        if key == "mistake" and key not in self._data and default is None:
            return _NoMistake(self.read)
        return super().get(key, default)

    def __contains__(self, key):
        self.read.add(key)
        return key in self._data

    def __iter__(self):
        self.read.update(self._data)
        return iter(self._data)

    def __len__(self):
        return len(self._data)


class _NoMistake:
    """None, as ``conventions.get("mistake")`` gives it, noting what the run compares it with."""

    __slots__ = ("_read",)

    def __init__(self, read: set):
        self._read = read

    def __eq__(self, other):
        if isinstance(other, str):
            self._read.add(("mistake", other))
        else:
            self._read.add("mistake")
        return other is None

    def __ne__(self, other):
        return not self.__eq__(other)

    def __bool__(self):
        self._read.add("mistake")
        return False

    def __hash__(self):
        self._read.add("mistake")
        return hash(None)


def _unread(rule, problem: Problem, reads) -> bool:
    """Whether a part's plain run reads nothing a named rule changes (then it is the rule's run)."""
    for k, v in rule.conventions:
        if problem.conventions.get(k, _UNSET) == v:
            continue
        if k in reads or (k == "mistake" and ("mistake", v) in reads):
            return False
    return True


def _shape(value):
    """A step's value with its numbers left out (a structure: see ``Grader._structure``)."""
    if isinstance(value, (str, bool)) or value is None:
        return value
    if isinstance(value, Undefined):
        return ("undefined", value.code)
    if isinstance(value, (tuple, list)):
        return (type(value).__name__, tuple(_shape(v) for v in value))
    if isinstance(value, (int, float, sp.Basic)):
        return "number"
    return type(value).__name__


def _bound(x, lang: str) -> str:
    if x is None:
        return ""
    return f"{x:g}".replace(".", ",") if lang == "vi" else f"{x:g}"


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


def _false_comparison(work) -> str:
    """The first comparison of two bare numbers written in the answer that is false, or ""."""
    for written, left, rel, right in getattr(work, "comparisons", ()) or ():
        try:
            a, b = A.number(left).value, A.number(right).value
        except AnswerParseError:
            continue
        holds = {"<": a < b, ">": a > b, "≤": a <= b, "≥": a >= b, "≠": a != b}.get(rel, True)
        if not holds:
            return written
    return ""


_DIGIT_DOT = re.compile(r"(?<=[\d)])\.(?=[\d(])")


def _product_dots(kind, member: str, value, ans, cfg):
    """A working member read with every "." between operands as the product dot (Vietnamese
    writes 4.0 for 4·0 and 1.2 for 1·2), when so it agrees with the answer; else None. Tried
    only on a member that does not agree as written, so a decimal point that agrees stays one."""
    if not _DIGIT_DOT.search(member):
        return None
    try:
        m = kind.parse(_DIGIT_DOT.sub("·", member), value, None)
    except (AnswerParseError, TypeError, AttributeError):
        return None
    if isinstance(m, A.UndefinedAnswer) or not _agrees(kind.comparable(m), kind.comparable(ans), cfg.tolerance):
        return None
    return m


def _reviewed(result: GradeResult, review: str | None) -> GradeResult:
    return result if result.review == review else replace(result, review=review)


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


def _half_ulp_of(desc):
    """Half a unit of the last written place of a substituted number (None: not a decimal)."""
    try:
        n = A.number(desc[1])
    except AnswerParseError:
        return None
    return getattr(n, "half_ulp", None)


def _float_or_none(value):
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def _rounded_as_written(ans) -> bool:
    """A right answer written as a rounded decimal (0,93 for 0,93491…): its digits may have fed
    the student's later steps."""
    if isinstance(ans, A.Number):
        return ans.half_ulp is not None
    if isinstance(ans, A.Vector):
        return any(c.half_ulp is not None for c in ans.components)
    return False


def _near(ans, value, rel: float) -> bool:
    """Is a numeric answer within ``rel`` of the value (by the vector's length for vectors)?"""
    if value is None:
        return False
    if isinstance(ans, A.Number) and not isinstance(value, tuple):
        return abs(ans.value - value) <= rel * max(abs(value), 1e-12)
    if isinstance(ans, A.Vector) and isinstance(value, tuple) and len(value) == len(ans.components):
        scale = max(sum(v * v for v in value) ** 0.5, 1e-12)
        return all(abs(c.value - v) <= rel * scale for c, v in zip(ans.components, value))
    return False


def _rounded_value(value, f, d: int):
    """The value rounded to ``d`` decimals, as an exact rational (a vector component-wise)."""
    try:
        if isinstance(f, tuple):
            return tuple(sp.Rational(f"{c:.{d}f}") for c in f)
        return sp.Rational(f"{f:.{d}f}")
    except (TypeError, ValueError):
        return None


def _exact_sub(desc):
    kind, data = desc
    if kind == "number":
        return parse(data)
    return tuple(sp.Rational(repr(c)) for c in data)


__all__ = ["Grader", "GradeResult", "GradingConfig", "VERDICTS", "part_kind"]


def _joined(text: str, note: str) -> str:
    """A feedback and the note after it: "…; note", or a sentence of its own after a full stop."""
    if not note:
        return text
    if text.rstrip().endswith("."):
        return f"{text.rstrip()} {note[:1].upper()}{note[1:]}"
    return f"{text}; {note}"
