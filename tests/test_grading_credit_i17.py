"""Issue 17, "credit a teacher would sign": tables of hand-worked cases for each credit rule,
graded in Vietnamese and in English. Every expected value is worked out by hand below (from the
slides and the problem files), never taken from the grader.

Hand values
  vectors-slides-operations: a = (1, 2, 2), b = (2, −1, 2): a·b = 4, |a| = |b| = 3,
    cos θ = 4/9 = 0.4444…, θ = arccos(4/9) = 63.612° = 1.11024 rad = 0.35340π rad.
  lambert-abc: I = (7 + √2)/4 = 2.10355; cos θ = (7 + √2)/9 = 0.93491; n = (1, 1, 1)/√3 = 0.57735 each.
  phong-quad: M(1, 1), AP/PD = BQ/QC = MP/MQ = 1/3 (the slides' ratios), the weights are 3/4.
  gouraud-mesh-two-faces: with the slides' Σ/k not renormalized, N_B = ((0,0,1) + (−3/5,0,4/5))/2 =
    (−3/10, 0, 9/10), I_B = 10 · 1/2 · 9/10 = 4.5 and I(P) = (5 + 4.5)/2 = 4.75 (right: 4.872).
  phong-segment-ratios@8 (issue 21): ratios AP/PD = 1, BQ/QC = 2, MP/MQ = 3, so the weights are
    1/2, 1/3, 1/4; unit normals A = D = (0,0,1), B = (5,0,6)/√61, C = (0,1,6)/√37;
    N_Q = B/3 + 2C/3 = (0.21339, 0.10960, 0.91367), N_M = N_P/4 + 3 N_Q/4 = (0.16005, 0.08220, 0.93525),
    |N_M| = 0.95240, n_M = (0.16805, 0.08631, 0.98199): (0,17; 0,09; 0,98) is it to 2 decimals.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from solver import load_problem
from solver.grading import Grader
from solver.grading import answers as A
from solver.grading import compare as C
from solver.grading.variants import make_variant
from solver.problem import parse_problem

ROOT = Path(__file__).resolve().parents[1]
LANGS = ("vi", "en")
_cache: dict = {}


def _p(name: str):
    if name not in _cache:
        if "@" in name:
            base, seed = name.split("@")
            _cache[name] = make_variant(_p(base), int(seed))
        else:
            _cache[name] = load_problem(ROOT / "problems" / f"{name}.toml")
    return _cache[name]


def _grade(lang, problem, part, answer):
    return Grader(lang).grade_part(_p(problem), part, answer)


# (problem, part, answer, score, what the feedback says in en / vi (or None))
ROUNDING = [
    # one step too coarse: 0.75 (was 0.5)
    ("vectors-slides-operations", "cos", "0,4", 0.75, ("rounded too coarsely", "làm tròn quá thô")),  # 4/9 = 0.444 → 1 decimal
    ("lambert-abc", "I", "2,1", 0.75, ("rounded too coarsely", "làm tròn quá thô")),                 # 2.10355 → 1 decimal
    ("lambert-abc", "I", "2,10", 1.0, None),                                                         # 2 decimals: right
    ("lambert-abc", "cos.1", "0,93", 1.0, None),                                                     # 0.93491 → 0,93
    ("lambert-abc", "cos.1", "0,9", 0.75, None),                                                     # 1 s.f. and 1 decimal
    # an angle rounded to whole degrees: 63.612° → 64° has 2 s.f.: one step too coarse
    ("vectors-slides-operations", "angle_deg", "64°", 0.75, ("rounded too coarsely", "làm tròn quá thô")),
    ("vectors-slides-operations", "angle_deg", "64", 0.75, None),
    ("vectors-slides-operations", "angle_deg", "63°", 0.75, None),          # truncated to whole degrees
    ("vectors-slides-operations", "angle_deg", "63,6°", 1.0, None),         # 3 s.f.
    ("vectors-slides-operations", "angle_deg", "65°", 0.0, None),           # no rounding of 63.612
    ("vectors-slides-operations", "angle_deg", "60°", 0.0, None),
    # two decimals in every component of a vector are right; one decimal is one step too coarse
    ("lambert-abc", "n", "(0,58; 0,58; 0,58)", 1.0, None),
    ("lambert-abc", "n", "(0,6; 0,6; 0,6)", 0.75, None),
    ("lambert-abc", "n", "(0,57; 0,58; 0,59)", 0.0, None),                  # 0,59 is no rounding of 0.57735
    # issue 21: the right value rounded to 2 decimals is right, never the slides' typo rule
    ("phong-segment-ratios@8", "n_M", "(0.17; 0.09; 0.98)", 1.0, None),
    ("phong-segment-ratios@8", "n_M", "(0,17; 0,09; 0,98)", 1.0, None),
    ("phong-segment-ratios@8", "n_M", "(0,2; 0,1; 1,0)", 0.75, None),      # 1 decimal: coarse, not the typo
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("problem, part, answer, score, says", ROUNDING,
                         ids=[f"{r[0]}:{r[1]}={r[2]}" for r in ROUNDING])
def test_rounding_credit(lang, problem, part, answer, score, says):
    r = _grade(lang, problem, part, answer)
    assert r.score == pytest.approx(score), r
    assert r.rule == "", r          # a rounding is never taken for a named mistake
    if says:
        assert says[("en", "vi").index(lang)] in r.feedback, r.feedback


def test_vector_components_at_two_decimals():
    # (1/4; 1/12; 2/3) = (0.25, 0.08333, 0.66667): (0,25; 0,08; 0,67) is each component to 2 decimals
    e, tol = (0.25, 1 / 12, 2 / 3), C.Tolerance()
    assert C.vector(A.vector("(0,25; 0,08; 0,67)", 3), e, tol)[0] == 1.0
    assert C.vector(A.vector("(0,3; 0,1; 0,7)", 3), e, tol)[0] == 0.75       # 1 decimal each
    assert C.vector(A.vector("(0,25; 0,09; 0,67)", 3), e, tol)[:2] == (0.0, "component_wrong")


def test_coarse_credit_is_configurable():
    # lambert-abc with coarse_credit = 0.6: 2,1 for 2.10355 earns 0.6
    body = (ROOT / "problems" / "lambert-abc.toml").read_text(encoding="utf-8")
    p = parse_problem(body.replace("[given]", "[grading]\ncoarse_credit = 0.6\n[given]"), "<coarse>")
    for lang in LANGS:
        assert Grader(lang).grade_part(p, "I", "2,1").score == pytest.approx(0.6)


# --- a radian value for a part in degrees --------------------------------------------------

# θ = 63.612° = 1.11024 rad = 0.35340π: marked with π or rad it is 0.75; unmarked, the named rule (0)
@pytest.mark.parametrize("lang", LANGS)
def test_radians_marked_with_pi(lang):
    r = _grade(lang, "vectors-slides-operations", "angle_deg", "0,353π")
    assert (r.verdict, r.score) == ("partial", 0.75), r
    assert {"vi": "radian", "en": "radians"}[lang] in r.feedback and ("63,61°" if lang == "vi" else "63.61°") in r.feedback
    assert _grade(lang, "vectors-slides-operations", "angle_deg", "1,11").rule == "degrees_as_radians"
    assert _grade(lang, "vectors-slides-operations", "angle_deg", "0,36π").score == 0.0


@pytest.mark.parametrize("text, value, score", [
    ("1,11 rad", 1.11, 0.75), ("1,1102 rad", 1.1102, 0.75), ("1,2 rad", 1.2, 0.0), ("1,11", 1.11, 0.0)])
def test_radians_marked_rad(text, value, score):
    # a Number as the reader gives it for "1,11 rad": the compare sees the mark in its text
    ans = A.Number(text, value, False, 0.005 if "1102" not in text else 0.00005)
    assert C.angle(ans, math.degrees(math.acos(4 / 9)), C.Tolerance())[0] == pytest.approx(score)


# --- the slides' own formulas ---------------------------------------------------------------

@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("problem, part, answer, rule, says", [
    ("phong-quad", "m", "1/3", "ratio_as_weight", ("As the slides write it", "Theo cách viết của bài giảng")),
    ("phong-quad", "n", "1/3", "ratio_as_weight", ("BQ/QC", "BQ/QC")),
    ("phong-quad", "x", "1/3", "ratio_as_weight", ("MP/MQ", "MP/MQ")),
    ("gouraud-mesh-two-faces", "I", "4.75", "mean_normal", ("The slides' formula Σ/k", "Công thức Σ/k của bài giảng")),
])
def test_slides_formulas_earn_half(lang, problem, part, answer, rule, says):
    r = _grade(lang, problem, part, answer)
    assert (r.verdict, r.score, r.rule) == ("partial", 0.5, rule), r
    assert says[("en", "vi").index(lang)] in r.feedback


@pytest.mark.parametrize("lang", LANGS)
def test_other_wrong_rules_still_earn_nothing(lang):
    # lambert-abc: N = (1, 1, 1) used as n is the unnormalized-normal rule: 0
    r = _grade(lang, "lambert-abc", "n", "(1; 1; 1)")
    assert (r.score, r.rule) == (0.0, "unnormalized_normal"), r
