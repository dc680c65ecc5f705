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


# --- sets: Moodle's multiple-response scoring ------------------------------------------------
# backface-pyramid-p555 (NOTES.md): V·N = 14, 4, 4, −6, −10 for AED, CDE, ABE, BCE, ADCB, so
# visible = {AED, CDE, ABE} (n = 3; wrong candidates BCE, ADCB: m = 2), hidden = {BCE, ADCB}
# (n = 2, m = 3). Score = right/n − wrong/m, floored at 0.
SETS = [
    ("visible", "AED, CDE, ABE", 1.0),
    ("visible", "AED, CDE", 2 / 3),                  # 2/3 − 0
    ("visible", "AED", 1 / 3),
    ("visible", "AED, CDE, ABE, BCE", 1 / 2),        # 1 − 1/2: one slip, about half
    ("visible", "AED, CDE, BCE", 1 / 6),             # 2/3 − 1/2
    ("visible", "AED, CDE, ABE, BCE, ADCB", 0.0),    # every candidate: 1 − 1 = 0
    ("visible", "AED, BCE, ADCB", 0.0),              # 1/3 − 1 < 0: floored
    ("hidden", "BCE, ADCB", 1.0),
    ("hidden", "BCE", 1 / 2),
    ("hidden", "BCE, ADCB, AED", 2 / 3),             # 1 − 1/3
    ("hidden", "AED, CDE, ABE, BCE, ADCB", 0.0),     # 1 − 3/3
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("part, answer, score", SETS, ids=[f"{r[0]}={r[1]}" for r in SETS])
def test_face_sets_score_as_moodle(lang, part, answer, score):
    r = _grade(lang, "backface-pyramid-p555", part, answer)
    assert r.score == pytest.approx(score, abs=1e-6), r
    if 0 < score < 1:
        assert r.verdict == "partial" and {"vi": "thiếu", "en": "missing"}[lang] in r.feedback


def test_face_set_without_candidates_counts_each_slip_as_one():
    ans = A.names("AED, BCE")
    assert C.face_set(ans, ["AED", "CDE"], str)[0] == pytest.approx(1 / 2 - 1 / 2)
    assert C.face_set(ans, ["AED", "CDE"], str, ["AED", "CDE", "BCE", "X", "Y"])[0] == pytest.approx(1 / 2 - 1 / 3)


# --- orders ------------------------------------------------------------------------------------
# depthsort-slides-scene: keys G 10, T (5 + 7 + 6)/3 = 6, S (6 + 6 + 4 + 4)/4 = 5; sorted far to near
# G, T, S; G is behind both, T and S are apart in x: G, T, S and G, S, T paint it right.
# depthsort-max-key: by the largest z P 8, Q 6 (this problem's key), by the average z Q 6, P 4.
# depthsort-piercing: Q (z = 2) cuts P (z from 1 to 5): P.1, Q, P.2.
ORDERS = [
    ("depthsort-slides-scene", "sorted", "S, T, G", 0.0, "", ("decreasing z", "z giảm dần")),   # increasing z
    ("depthsort-slides-scene", "draw_order", "S, T, G", 0.0, "nearest_first", ("far to near", "từ xa đến gần")),
    ("depthsort-max-key", "sorted", "Q, P", 0.0, "average_key", ("largest z", "z lớn nhất")),   # the wrong key
    ("depthsort-slides-scene", "sorted", "G, S", 0.5, "", ("leaves out T", "thiếu T")),         # one missing
    ("depthsort-slides-scene", "draw_order", "G, T", 0.5, "", ("leaves out S", "thiếu S")),
    ("depthsort-slides-scene", "draw_order", "T, S", 0.5, "", ("leaves out G", "thiếu G")),
    ("depthsort-piercing", "draw_order", "P.1, Q", 0.5, "", ("leaves out P.2", "thiếu P.2")),
    ("depthsort-slides-scene", "sorted", "T, G, S", 0.0, "", None),     # by key: wrong from its first name
    ("depthsort-slides-scene", "sorted", "G, S, T", 1 / 3, "", None),   # right up to its first mistake: 1 of 3
    ("depthsort-slides-scene", "draw_order", "G, S, T", 1.0, "", None),
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("problem, part, answer, score, rule, says", ORDERS,
                         ids=[f"{r[0]}:{r[1]}={r[2]}" for r in ORDERS])
def test_orders(lang, problem, part, answer, score, rule, says):
    r = _grade(lang, problem, part, answer)
    assert (r.score, r.rule) == (pytest.approx(score), rule), r
    if says:
        assert says[("en", "vi").index(lang)] in r.feedback, r.feedback


def test_missing_credit_shrinks_with_more_missing():
    # 5 names, an order missing k of them: 0.5 · (5 − k)/4 (one missing: 0.5)
    expected = ["A", "B", "C", "D", "E"]
    assert C.order(A.Names("", ("A", "B", "D", "E")), expected, None)[:2] == (0.5, "order_missing")
    assert C.order(A.Names("", ("A", "E")), expected, None)[0] == pytest.approx(0.5 * 2 / 4)
    assert C.order(A.Names("", ("B", "A", "E")), expected, None)[1] != "order_missing"   # not in order


# --- early rounding and error carried forward at calculator precision ------------------------
# lambert-abc: I = 9 · 0,25 · cos θ with cos θ = (7 + √2)/9 = 0,93491, I = 2,10355. A student who
# rounds cos θ to 0,93 before the last step gets 9 · 0,25 · 0,93 = 2,0925 (2,09 to 2 decimals).
# vectors-slides-operations: a student with the wrong cos θ ≈ 0,4216 (written 0,42; right 4/9)
# who keeps the calculator's digits gets θ = arccos(0,4216) ≈ 65,06°; from 0,42 as written,
# arccos(0,42) = 65,17°. Any value in [0,415; 0,425] written 0,42 gives θ in
# [arccos 0,425; arccos 0,415] = [64,85°; 65,48°].
PAPERS = [
    # (problem, answers, part, score, ecf, code word in en / vi)
    ("lambert-abc", {"cos.1": "0,93", "I": "2,0925"}, "I", 0.8, False, ("rounded too early", "làm tròn sớm")),
    ("lambert-abc", {"cos.1": "0,93", "I": "2,09"}, "I", 0.8, False, ("rounded too early", "làm tròn sớm")),
    ("lambert-abc", {"I": "2,0925"}, "I", 0.8, False, ("rounded too early", "làm tròn sớm")),  # not written: kept 2 decimals
    ("lambert-abc", {"I": "2,03"}, "I", 0.0, False, None),     # cos θ to 1 decimal (2,25 · 0,9): kept too few
    ("lambert-abc", {"cos.1": "0,93", "I": "2,1036"}, "I", 1.0, False, None),
    ("lambert-abc", {"cos.1": "0,93", "I": "2,2"}, "I", 0.0, False, None),
    ("vectors-slides-operations", {"cos": "0,42", "angle_deg": "65,17°"}, "angle_deg", 0.8, True, None),  # as written
    ("vectors-slides-operations", {"cos": "0,42", "angle_deg": "65,06°"}, "angle_deg", 0.8, True, None),  # calculator
    ("vectors-slides-operations", {"cos": "0,42", "angle_deg": "70°"}, "angle_deg", 0.0, False, None),
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("problem, answers, part, score, ecf, says", PAPERS,
                         ids=[f"{r[0]}:{r[2]}={r[1][r[2]]}" for r in PAPERS])
def test_early_rounding_and_calculator_precision(lang, problem, answers, part, score, ecf, says):
    r = Grader(lang).grade(_p(problem), answers)[part]
    assert (r.score, r.ecf) == (pytest.approx(score), ecf), r
    if says:
        assert says[("en", "vi").index(lang)] in r.feedback and "cos θ" in r.feedback, r.feedback


def test_early_rounding_credit_is_configurable():
    body = (ROOT / "problems" / "lambert-abc.toml").read_text(encoding="utf-8")
    p = parse_problem(body.replace("[given]", "[grading]\nearly_rounding_credit = 0.75\n[given]"), "<early>")
    assert Grader("vi").grade(p, {"cos.1": "0,93", "I": "2,0925"})["I"].score == pytest.approx(0.75)


# --- planes: any nonzero multiple, and carried forward --------------------------------------
# zbuffer-two-planes-pixel: P1 is 2x + y + 3z − 12 = 0, so z₁ = (12 − 2x − y)/3, −A/C = −2/3,
# −B/C = −1/3, z₁(1, 1) = 3. A student's wrong plane (2; 1; 2; −12) gives −A/C = −1, −B/C = −1/2,
# z(1, 1) = (12 − 2 − 1)/2 = 4,5; its multiple (4; 2; 4; −24) gives the same three.
PLANES = [
    ({"plane.P1": "(−4; −2; −6; 24)"}, "plane.P1", 1.0, False),          # −2 × the plane
    ({"plane.P1": "(1; 0,5; 1,5; −6)"}, "plane.P1", 1.0, False),         # 1/2 × the plane
    ({"plane.P1": "(2; 1; 2; −12)", "dzdx.P1": "−1"}, "dzdx.P1", 0.8, True),
    ({"plane.P1": "(2; 1; 2; −12)", "dzdy.P1": "−0,5"}, "dzdy.P1", 0.8, True),
    ({"plane.P1": "(2; 1; 2; −12)", "z.P1.1,1": "4,5"}, "z.P1.1,1", 0.8, True),
    ({"plane.P1": "(4; 2; 4; −24)", "z.P1.1,1": "4,5"}, "z.P1.1,1", 0.8, True),
    ({"plane.P1": "(2; 1; 2; −12)", "z.P1.1,1": "5"}, "z.P1.1,1", 0.0, False),
    ({"plane.P1": "(4; 2; 6; −24)", "dzdx.P1": "−1"}, "dzdx.P1", 0.0, False),   # a right plane: −2/3 expected
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("answers, part, score, ecf", PLANES, ids=[f"{r[1]}={r[0][r[1]]}|{r[0].get('plane.P1')}" for r in PLANES])
def test_planes_multiples_and_carried_forward(lang, answers, part, score, ecf):
    r = Grader(lang).grade(_p("zbuffer-two-planes-pixel"), answers)[part]
    assert (r.score, r.ecf) == (pytest.approx(score), ecf), r


# --- depth and frame tables written from the top row -----------------------------------------
# zbuffer-two-rectangles: P is the square [0, 2]² at z = 5, Q the square [1, 3]² on z = x + y,
# drawn P then Q. By hand, rows y = 0 … 3 (x = 0 … 3):
#   depth  y=0: 5 5 5 max | y=1: 5 2 3 4 | y=2: 5 3 4 5 | y=3: max 4 5 6
#   frame  y=0: P P P nền | y=1: P Q Q Q | y=2: P Q Q Q | y=3: nền Q Q Q
TABLES = [
    ("depth", "5 5 5 max; 5 2 3 4; 5 3 4 5; max 4 5 6", 1.0, ""),
    ("depth", "max 4 5 6; 5 3 4 5; 5 2 3 4; 5 5 5 max", 1.0, ("top row", "dòng trên cùng")),
    ("depth", "max 4 5 6; 5 3 4 5; 5 2 3 4; 5 5 5 5", 15 / 16, ("top row", "dòng trên cùng")),
    ("frame", "nền Q Q Q; P Q Q Q; P Q Q Q; P P P nền", 1.0, ("top row", "dòng trên cùng")),
    ("frame", "P P P nền; P Q Q Q; P Q Q Q; nền Q Q Q", 1.0, ""),
    ("depth", "5 5 5; 5 2 3 4; 5 3 4 5; max 4 5 6", 15 / 16, ""),          # a cell left out: 1 of 16 wrong
    ("depth", "5 5 5 max 9; 5 2 3 4; 5 3 4 5; max 4 5 6", 16 / 17, ""),     # one cell too many
    ("depth", "5 5 5 max; 5 2 3 4", 0.0, ""),                               # rows missing: the shape is wrong
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("part, answer, score, says", TABLES, ids=[f"{r[0]}={r[1]}" for r in TABLES])
def test_tables_from_the_top_row(lang, part, answer, score, says):
    r = _grade(lang, "zbuffer-two-rectangles", part, answer)
    assert r.score == pytest.approx(score), r
    if says:
        assert says[("en", "vi").index(lang)] in r.feedback
    else:
        assert "top row" not in r.feedback and "dòng trên cùng" not in r.feedback


# --- any pixel of the raster ---------------------------------------------------------------
# zbuffer-two-rectangles lists the pixels (1, 1), (2, 2), (3, 0); its raster is 0…3 × 0…3.
# (2, 1): z_P = 5, z_Q = 2 + 1 = 3 < 5: Q. (0, 0): only P, z = 5. (0, 3): nothing: background.
# (1, 0) is outside Q: z_Q is undefined there. (9, 9) is outside the raster.
PIXELS = [
    ("z.Q.2,1", "3", 1.0, "correct"),
    ("z.P.2,1", "5", 1.0, "correct"),
    ("visible.2,1", "Q", 1.0, "correct"),
    ("visible.2,1", "P", 0.0, "incorrect"),
    ("z.P.0,0", "5", 1.0, "correct"),
    ("visible.0,3", "nền", 1.0, "correct"),
    ("z.Q.1,0", "2", 0.0, "incorrect"),
    ("z.P.9,9", "5", 0.0, "invalid"),
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("part, answer, score, verdict", PIXELS, ids=[f"{r[0]}={r[1]}" for r in PIXELS])
def test_any_pixel_of_the_raster(lang, part, answer, score, verdict):
    r = _grade(lang, "zbuffer-two-rectangles", part, answer)
    assert (r.score, r.verdict) == (score, verdict), r


def test_any_pixel_on_a_paper_with_listed_ones():
    answers = {"z.Q.1,1": "2", "z.Q.2,1": "3", "visible.2,1": "Q", "visible.3,3": "Q"}
    got = Grader("vi").grade(_p("zbuffer-two-rectangles"), answers)
    assert {k: r.verdict for k, r in got.items()} == dict.fromkeys(answers, "correct")


# --- a slip in the last digit of a rounding ----------------------------------------------------
# 4/9 = 0,4444…: 0,44 is its rounding, 0,45 and 0,43 one unit off in the last place; √14 = 3,7417:
# 3,75 one unit off; 23/4 = 5,75 needs no rounding, so 5,74 is just wrong; 0,46 is two units off.
SLIPS = [
    ("vectors-slides-operations", "cos", "0,45", 0.5),
    ("vectors-slides-operations", "cos", "0,43", 0.5),
    ("vectors-slides-operations", "cos", "0,46", 0.0),
    ("vectors-slides-operations", "cos", "0,4", 0.75),      # coarse, not a slip
    ("gouraud-rectangle", "I", "5,74", 0.0),
    ("gouraud-rectangle", "I", "5,76", 0.0),
]


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("problem, part, answer, score", SLIPS, ids=[f"{r[0]}:{r[1]}={r[2]}" for r in SLIPS])
def test_last_digit_slip(lang, problem, part, answer, score):
    r = _grade(lang, problem, part, answer)
    assert r.score == pytest.approx(score), r
    if score == 0.5:
        assert {"vi": "làm tròn sai ở chữ số cuối", "en": "last digit is wrong"}[lang] in r.feedback


def test_zero_normal_of_a_collinear_face():
    # lambert-collinear-face: A, B, C on a line, AB × AC = (0; 0; 0): the face has no normal
    for lang in LANGS:
        r = _grade(lang, "lambert-collinear-face", "N", "(0; 0; 0)")
        assert (r.verdict, r.score) == ("correct", 1.0), r
        assert _grade(lang, "lambert-collinear-face", "N", "(0; 0; 1)").score == 0.0


@pytest.mark.parametrize("lang", LANGS)
def test_an_angle_written_as_arccos_is_that_angle(lang):
    # θ = arccos(4/9) = 63,61°: the exact form is the angle in degrees for a part in degrees
    assert _grade(lang, "vectors-slides-operations", "angle_deg", "arccos(4/9)").score == 1.0
    assert _grade(lang, "vectors-slides-operations", "angle_deg", "arccos(4/9) = 63,61°").score == 1.0
    assert _grade(lang, "vectors-slides-operations", "angle_deg", "arccos(1/2)").score == 0.0    # 60°


def test_zero_for_a_tiny_nonzero_value_is_wrong():
    # backface-pyramid-tiny-coordinates (the seed pyramid scaled by 10^−20): V·N(AED) = 14·10^−60;
    # 0 loses the sign the visibility test decides on; 14·10^−60 itself is right
    for lang in LANGS:
        assert _grade(lang, "backface-pyramid-tiny-coordinates", "faces.AED.VdotN", "0").score == 0.0
        assert _grade(lang, "backface-pyramid-tiny-coordinates", "faces.AED.VdotN", "14*10^-60").score == 1.0


@pytest.mark.parametrize("answer", ["-", "AED - CDE - ABE", "—"])
def test_a_dash_in_a_face_set_is_no_internal_error(answer):
    # today '-' for a face set was "lỗi nội bộ ValueError" (issue 17): no vertex, no face
    for lang in LANGS:
        assert _grade(lang, "backface-pyramid-p555", "visible", answer).verdict != "error"


# --- the working reaches the right value, the value concluded from it is wrong ----------------
# lambert-abc: 9 · 0,25 · 0,9349 = 2,1035 is I, so concluding 2,2 from it is the last step's slip:
# 0 by default (a teacher's, on the corpus), last_step_credit when the problem gives it.
# vectors: |b| = √(4 + 1 + 4) = √9 = 3, so "= 9" after √9 is the last step, not the rule
# "forgot the square root" (the working takes it) once the step has credit.
LAST_STEP = [
    ("lambert-abc", "I", "I = 9·0,25·0,9349 = 2,2", 0.5, ""),
    ("lambert-abc", "I", "(7 + √2)/4 ≈ 2,5", 0.5, ""),
    ("vectors-slides-operations", "len_b", "|b| = √(4 + 1 + 4) = √9 = 9", 0.5, ""),
    ("vectors-slides-operations", "len_b", "9", 0.0, "length_squared"),
    ("lambert-abc", "I", "I = 9·0,25·0,95 = 2,2", 0.0, ""),     # 2,1375: the working is wrong too
]


def _with_grading(name: str, table: str):
    body = (ROOT / "problems" / f"{name}.toml").read_text(encoding="utf-8")
    return parse_problem(body.replace("[given]", f"[grading]\n{table}\n[given]", 1), f"<{name}>")


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("problem, part, answer, score, rule", LAST_STEP, ids=[f"{r[1]}={r[2]}" for r in LAST_STEP])
def test_last_step_wrong(lang, problem, part, answer, score, rule):
    r = Grader(lang).grade_part(_with_grading(problem, "last_step_credit = 0.5"), part, answer)
    assert (r.score, r.rule) == (pytest.approx(score), rule), r
    assert _grade(lang, problem, part, answer).score == 0.0      # the default: no credit


def test_a_vector_of_the_right_direction_and_another_length_is_said_so():
    # n̂ = (1; 1; 1)/√3 ≈ (0,5774; 0,5774; 0,5774): (1; 1; 1) and (2; 2; 2) point the same way, each
    # component 1,73 or 3,46 times too long; (1; 1; 2) does not point that way (its first component
    # is the first that differs); (−1; −1; −1)/√3 is every sign wrong, not a length
    e, tol = (1 / math.sqrt(3),) * 3, C.Tolerance()
    for text in ("(1; 1; 1)", "(2; 2; 2)"):
        assert C.vector(A.vector(text, 3), e, tol)[:2] == (0.0, "length_wrong")
    assert C.vector(A.vector("(1; 1; 2)", 3), e, tol)[:2] == (0.0, "component_wrong")
    assert C.vector(A.vector("(−0,577; −0,577; −0,577)", 3), e, tol)[:2] == (0.0, "signs_wrong")
    r = Grader("vi").grade_part(load_problem(ROOT / "problems" / "lambert-abc.toml"), "n", "(2; 2; 2)")
    assert r.score == 0 and "đúng hướng nhưng sai độ dài" in r.feedback, r.feedback
