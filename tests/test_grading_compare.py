"""Comparison and credit through the Grader (tracker issue 4).

Tolerance with the student's own precision, exact-form demands, answers near zero,
vectors component by component, normals up to a positive multiple, sets with partial
credit, error carried forward (ECF), and misconception feedback: for each named wrong
rule of solver/grading/misconceptions.py, the wrong answer it produces is computed by
hand below and the feedback must be that rule's message, in Vietnamese and English.
Nothing here evaluates text: expected numbers are written as Python floats.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from solver import load_problem, parse_problem
from solver.grading import Grader, VERDICTS
from solver.grading.misconceptions import MISTAKES

ROOT = Path(__file__).resolve().parents[1]
S2, S3 = math.sqrt(2), math.sqrt(3)
TITLE = 'title = { vi = "bài tập", en = "exercise" }\n'


def bundled(name: str):
    return load_problem(ROOT / "problems" / f"{name}.toml")


def inline(pid: str, topic: str, body: str):
    return parse_problem(f'id = "{pid}"\ntopic = "{topic}"\n' + TITLE + body, f"<{pid}>")


def message(topic: str, name: str, lang: str) -> str:
    rule = next(m for m in MISTAKES[topic] if m.name == name)
    return getattr(rule, lang)


@pytest.fixture(scope="module")
def en():
    return Grader("en")


@pytest.fixture(scope="module")
def vi():
    return Grader("vi")


# --- the problems ----------------------------------------------------------------------------

LAMBERT = bundled("lambert-abc")                   # I = (7 + √2)/4 ≈ 2.103553
PYRAMID = bundled("backface-pyramid-p555")         # V·N = 14, 4, 4, −6, −10
GOURAUD = bundled("gouraud-rectangle")             # I = 23/4
PHONG = bundled("phong-quad")
VECTORS = bundled("vectors-slides-operations")     # a = (1, 2, 2), b = (2, −1, 2)
ZERO = bundled("vectors-zero-vector")              # a = 0: dot 0, cos undefined

LAMBERT_EXACT = inline("lambert-exact", "lambert", """
[given]
points = { A = [0, 0, 1], B = [1, 0, 0], C = [0, 1, 0] }
face = "ABC"
kd = 0.25
lights = [ { intensity = 9, direction = ["sqrt(2)", 3, 4] } ]

[grading]
form = { I = "exact", n = "exact" }
points = { I = 2 }
""")

# Back-face with orientation = "outward": ADE is listed clockwise and re-oriented, so its
# normal is (1, 1, 1) and reversing the vertex order changes nothing (no misconception).
OUTWARD = inline("pyramid-outward", "backface", """
[given]
points = { A = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0], D = [0, 0, 1], E = [0, 1, 0] }
faces = ["ADE", "CDE", "ABE", "BCE", "ADCB"]
eye = [5, 5, 5]

[conventions]
orientation = "outward"
""")

# Lambert, point light: A(0,0,0) B(1,0,0) C(0,1,0): N = AB × AC = (0, 0, 1), unit already.
# At the origin, light at (0, 3, 4): d = 5, L = (0, 3/5, 4/5), cos = 4/5.
# I = 50 · 0.5 · (4/5) / 5² = 4/5.  Without 1/d²: 50 · 0.5 · 4/5 = 20.
LAMBERT_POINT = inline("lambert-point", "lambert", """
[given]
points = { A = [0, 0, 0], B = [1, 0, 0], C = [0, 1, 0] }
face = "ABC"
kd = 0.5
at = [0, 0, 0]
lights = [ { intensity = 50, position = [0, 3, 4] } ]
""")

# Lambert, light behind: N = (0, 0, 1); toward the light (0, 3, −4)/5: cos = −4/5.
# I = Ia ka + 10 · 0.5 · max(0, −4/5) = 0.2.  Unclamped: 0.2 − 4 = −3.8.
# Reversed vertex order: N = (0, 0, −1), cos = 4/5, I = 0.2 + 4 = 4.2.
LAMBERT_BEHIND = inline("lambert-behind", "lambert", """
[given]
points = { A = [0, 0, 0], B = [1, 0, 0], C = [0, 1, 0] }
face = "ABC"
kd = 0.5
ambient = { Ia = 1, ka = 0.2 }
lights = [ { intensity = 10, direction = [0, 3, -4] } ]
""")

# The same with the normal given (no vertex order to reverse): L along the rays instead of
# toward the light is (0, −3, 4)/5, cos = 4/5, I = 0.2 + 4 = 4.2.
LAMBERT_NORMAL = inline("lambert-normal", "lambert", """
[given]
normal = [0, 0, 1]
kd = 0.5
ambient = { Ia = 1, ka = 0.2 }
lights = [ { intensity = 10, direction = [0, 3, -4] } ]
""")

# Gouraud at P(1/4, 1/4) in the seed rectangle: AD (A 8, D 4): I4 = 8·3/4 + 4·1/4 = 7;
# BC (B 9, C 2): I5 = 9·3/4 + 2·1/4 = 29/4; I = 7·3/4 + (29/4)·1/4 = 113/16.
# Swapped weights on the edges: I4 = 8/4 + 4·3/4 = 5, I5 = 9/4 + 2·3/4 = 15/4,
# I = 5·3/4 + (15/4)/4 = 75/16.
GOURAUD_QUARTER = inline("gouraud-quarter", "gouraud", """
[given]
polygon = { A = [0, 0], B = [1, 0], C = [1, 1], D = [0, 1] }
intensities = { A = 8, B = 9, C = 2, D = 4 }
point = [0.25, 0.25]
""")

# Gouraud from vertex normals, light (0,0,1) of 10, kd 1/2, at P(1, 1) in the square of side 2:
# A's normal (0,0,2) is not unit: I_A = 5 (normalized), 10 if not; D faces away: I_D = 0, −5 unclamped.
# I4 (on AD, midway) = (5 + 0)/2, I5 (on BC) = 5, I = 15/4.
# Unclamped: I4 = (5 − 5)/2 = 0, I = 5/2.  Unnormalized: I4 = (10 + 0)/2 = 5, I = 5.
GOURAUD_NORMALS = inline("gouraud-normals", "gouraud", """
[given]
polygon = { A = [0, 0], B = [2, 0], C = [2, 2], D = [0, 2] }
normals = { A = [0, 0, 2], B = [0, 0, 1], C = [0, 0, 1], D = [0, 0, -1] }
kd = 0.5
lights = [ { intensity = 10, direction = [0, 0, 1] } ]
point = [1, 1]
""")

# Gouraud on a mesh (tests/test_gouraud.py MESH): ABCD in z = 0 (n = (0,0,1)), BEFC with
# n = (−3/5, 0, 4/5). B: Σ = (−3/5, 0, 9/5) → (−1, 0, 3)/√10; the mean Σ/2 = (−3/10, 0, 9/10)
# is not unit. I_B = 10 · 1/2 · 3/√10 = 3√10/2 (right) or 5 · 9/10 = 9/2 (mean);
# at P(1,1): I = (5 + I_B)/2 → 19/4 with the mean.
GOURAUD_MESH = inline("gouraud-mesh", "gouraud", """
[given]
points = { A = [0, 0, 0], B = [2, 0, 0], C = [2, 2, 0], D = [0, 2, 0], E = [6, 0, 3], F = [6, 2, 3] }
faces = ["ABCD", "BEFC"]
face = "ABCD"
kd = "1/2"
lights = [ { intensity = 10, direction = [0, 0, 1] } ]
point = [1, 1]
""")

# Phong with given weights m = 1/2, n = 1/4, x = 1/2 (P on AD, Q on BC), n_A = (1,0,0) from
# the non-unit (2,0,0), n_B = (0,1,0), n_C = n_D = (0,0,1):
#   N_P = ½(1,0,0) + ½(0,0,1) = (1/2, 0, 1/2);  N_Q = ¼(0,1,0) + ¾(0,0,1) = (0, 1/4, 3/4)
#   N_M = ½ N_P + ½ N_Q = (1/4, 1/8, 5/8), |N_M| = √30/8, cos = (5/8)/(√30/8) = 5/√30
# The slides' typo x n N_A + x(1−m) N_D + n(1−x) N_B + (1−x)(1−n) N_C:
#   (1/8)(1,0,0) + (1/4)(0,0,1) + (1/8)(0,1,0) + (3/8)(0,0,1) = (1/8, 1/8, 5/8)
# Not normalizing n_A: N_P = ½(2,0,0) + ½(0,0,1) = (1, 0, 1/2), N_M = (1/2, 1/8, 5/8)
# Not renormalizing N_M: cos = 5/8, I = 10 · 0.8 · 5/8 = 5.
PHONG_WEIGHTS = inline("phong-weights", "phong", """
[given]
polygon = { A = [0, 0], B = [4, 0], C = [4, 4], D = [0, 4] }
normals = { A = [2, 0, 0], B = [0, 1, 0], C = [0, 0, 1], D = [0, 0, 1] }
kd = 0.8
lights = [ { intensity = 10, direction = [0, 0, 1] } ]
ratios = { m = 0.5, n = 0.25, x = 0.5 }
""")

# a = (1, 0, 0), b = (1, √3, 0): |b| = 2, cos = 1/2, angle 60° (π/3 = 1.0472 rad).
VECTORS_60 = inline("v60", "vectors", '[given]\na = [1, 0, 0]\nb = [1, "sqrt(3)", 0]\n')

# Depth sorting: average z of P = 7/2, of Q = 4; sorted far to near: Q, P; drawn: P, Q.
DEPTHSORT = inline("ds", "depthsort", """
[given]
polygons = { P = [[0, 0, 1], [10, 0, 6], [10, 2, 6], [0, 2, 1]], Q = [[8, 0, 4], [10, 0, 4], [10, 2, 4], [8, 2, 4]] }
""")


# --- numeric tolerance and the student's precision -------------------------------------------

PRECISION = [
    # I = (7 + √2)/4 = 2.1035533…
    ("2.1036", "correct", 1.0),       # right to the last written place
    ("2.10355", "correct", 1.0),
    ("2.104", "correct", 1.0),        # 2.1035533 rounds to 2.104
    ("2,1036", "correct", 1.0),
    ("2.1", "partial", 0.75),         # rounded to 1 decimal only, one step too coarse (issue 17: 0.75)
    ("2.10", "correct", 1.0),         # rounded to 2 decimals: the exam's rounding (issue 9)
    ("2.1030", "correct", 1.0),       # within 0.1 %: never below the coarser 2.10 (issue 9)
    ("2.103", "correct", 1.0),        # truncated to 3 decimals, and within 0.1 %
    ("2.11", "partial", 0.5),         # no rounding of 2.1035533: its last digit is one off 2.10 (issue 17: a slip)
    ("2.13", "incorrect", 0.0),       # neither a rounding nor a value from rounded steps, 1.3 % off
    ("2.2", "incorrect", 0.0),
    ("2", "incorrect", 0.0),
    ("-2.1036", "incorrect", 0.0),
    ("1.75 + 0.354", "correct", 1.0),  # an expression, 2.104: within 0.1 %
]


@pytest.mark.parametrize("text,verdict,score", PRECISION, ids=[r[0] for r in PRECISION])
def test_precision_of_the_lambert_intensity(en, text, verdict, score):
    r = en.grade_part(LAMBERT, "I", text)
    assert (r.verdict, r.score, r.max_score) == (verdict, score, 1.0), r
    assert r.verdict in VERDICTS


def test_too_few_digits_says_so(en, vi):
    assert "2 decimals or 3 significant figures" in en.grade_part(LAMBERT, "I", "2.1").feedback
    assert "2 chữ số thập phân hoặc 3 chữ số có nghĩa" in vi.grade_part(LAMBERT, "I", "2.1").feedback
    wrong = en.grade_part(LAMBERT, "I", "2.2")
    assert wrong.verdict == "incorrect" and "(7 + √2)/4" in wrong.feedback


def test_gouraud_seed_example(en):
    # I4 = 6, I5 = 11/2, I = 23/4; splitting into triangles gives 5 or 6.5 (wrong)
    assert en.grade_part(GOURAUD, "I", "23/4").verdict == "correct"
    assert en.grade_part(GOURAUD, "I", "5.75").verdict == "correct"
    assert en.grade_part(GOURAUD, "I", "5,75").verdict == "correct"
    assert en.grade_part(GOURAUD, "left.I", "6").verdict == "correct"
    assert en.grade_part(GOURAUD, "right.I", "5.5").verdict == "correct"
    for wrong in ("5", "6.5", "5.6"):
        assert en.grade_part(GOURAUD, "I", wrong).verdict == "incorrect", wrong


# --- exact form ------------------------------------------------------------------------------

@pytest.mark.parametrize("text,verdict,score", [
    ("(7+sqrt(2))/4", "correct", 2.0),
    ("7/4 + √2/4", "correct", 2.0),
    ("(14 + 2√2)/8", "correct", 2.0),
    ("2.1036", "partial", 1.0),          # right value, decimal: half of the 2 points
    ("1.75 + sqrt(2)/4", "partial", 1.0),
    ("2.1", "partial", 1.5),             # one step too coarse: 0.75 of the 2 points (issue 17)
    ("2.2", "incorrect", 0.0),
    ("(7+sqrt(3))/4", "incorrect", 0.0),
])
def test_exact_form_demanded(en, text, verdict, score):
    r = en.grade_part(LAMBERT_EXACT, "I", text)
    assert (r.verdict, r.score, r.max_score) == (verdict, score, 2.0), r


def test_exact_form_feedback(en, vi):
    assert "exact form" in en.grade_part(LAMBERT_EXACT, "I", "2.1036").feedback
    assert "dạng chính xác" in vi.grade_part(LAMBERT_EXACT, "I", "2.1036").feedback
    # a part without the demand takes decimals
    assert en.grade_part(LAMBERT_EXACT, "cos.1", "0.9349").verdict == "correct"


def test_exact_form_on_a_vector_part(en):
    # n = (1,1,1)/√3 ≈ (0.57735, …)
    assert en.grade_part(LAMBERT_EXACT, "n", "(1,1,1)/sqrt(3)").verdict == "correct"
    assert en.grade_part(LAMBERT_EXACT, "n", "(√3/3; √3/3; √3/3)").verdict == "correct"
    r = en.grade_part(LAMBERT_EXACT, "n", "(0.5774; 0.5774; 0.5774)")
    assert (r.verdict, r.score) == ("partial", 0.5)


# --- near zero -------------------------------------------------------------------------------

@pytest.mark.parametrize("text,verdict", [
    ("0", "correct"), ("0.0", "correct"), ("0,000", "correct"), ("-0", "correct"),
    ("2^-30", "correct"),       # 9.3e-10: no relative tolerance around 0, the absolute floor (1e-6) applies
    ("1/10^7", "correct"),
    ("0.001", "incorrect"), ("1/100", "incorrect"), ("1", "incorrect"),
])
def test_answers_near_zero(en, text, verdict):
    # a = (0, 0, 0): a·b = 0
    r = en.grade_part(ZERO, "dot", text)
    assert r.verdict == verdict, r


def test_zero_vector_with_absolute_floor(en):
    # a × b = (0, 0, 0)
    assert en.grade_part(ZERO, "cross", "(0; 0; 0)").verdict == "correct"
    assert en.grade_part(ZERO, "cross", "(2^-30; 0; -2^-30)").verdict == "correct"
    assert en.grade_part(ZERO, "cross", "(0.01; 0; 0)").verdict == "incorrect"


def test_undefined_quantities(en, vi):
    # cos θ with a = 0 is undefined; a·b = 0 exists
    assert en.grade_part(ZERO, "cos", "undefined").verdict == "correct"
    assert vi.grade_part(ZERO, "cos", "không xác định").verdict == "correct"
    r = en.grade_part(ZERO, "cos", "0")
    assert r.verdict == "incorrect" and "undefined" in r.feedback
    r = en.grade_part(ZERO, "dot", "undefined")
    assert r.verdict == "incorrect" and "exists" in r.feedback


# --- vectors, component by component ---------------------------------------------------------

@pytest.mark.parametrize("part,text,verdict,component", [
    # a + b = (3, 1, 4); a × b = (2·2 − 2·(−1), 2·2 − 1·2, 1·(−1) − 2·2) = (6, 2, −5)
    ("sum", "(3, 1, 4)", "correct", None),
    ("sum", "(3; 1; 4)", "correct", None),
    ("sum", "[3 1 4]", "correct", None),
    ("sum", "(3.0, 1.0, 4.0)", "correct", None),
    ("sum", "(3, 1, 5)", "incorrect", 3),
    ("sum", "(4, 1, 3)", "incorrect", 1),
    ("sum", "(3.1, 1, 4)", "incorrect", 1),
    ("cross", "(6, 2, -5)", "correct", None),
    ("cross", "(6; 2; −5)", "correct", None),
    ("cross", "(-6, -2, 5)", "incorrect", None),    # not a normal part: the sign matters (b × a, named)
    ("cross", "(12, 4, -10)", "incorrect", None),      # nor is a multiple right (said: right direction, wrong length)
    ("cross", "(6, 2, -5.01)", "incorrect", 3),
])
def test_vector_parts_component_wise(en, part, text, verdict, component):
    r = en.grade_part(VECTORS, part, text)
    assert r.verdict == verdict, r
    if component is not None:
        assert f"component {component}" in r.feedback, r.feedback


@pytest.mark.parametrize("text,component", [("(5, 1, 4.0)", 1), ("(3.0, 1, 5)", 3)])
def test_wrong_integer_component_next_to_a_decimal_one(en, text, component):
    r = en.grade_part(VECTORS, "sum", text)
    assert (r.verdict, r.score) == ("incorrect", 0.0), r
    assert f"component {component}" in r.feedback


def test_unit_vector_part(en):
    # n = (1,1,1)/√3 = (0.57735, 0.57735, 0.57735)
    assert en.grade_part(LAMBERT, "n", "(0.577; 0.577; 0.577)").verdict == "correct"
    assert en.grade_part(LAMBERT, "n", "(0,5774; 0,5774; 0,5774)").verdict == "correct"
    assert en.grade_part(LAMBERT, "n", "(1,1,1)/sqrt(3)").verdict == "correct"
    r = en.grade_part(LAMBERT, "n", "(0,58; 0,58; 0,58)")       # rounded to 2 decimals: the exam's rounding
    assert (r.verdict, r.score) == ("correct", 1.0)
    r = en.grade_part(LAMBERT, "n", "(0,6; 0,6; 0,6)")          # 1 decimal only: one step too coarse
    assert (r.verdict, r.score) == ("partial", 0.75)


# --- normals: any positive multiple ----------------------------------------------------------

@pytest.mark.parametrize("problem,part,text", [
    (LAMBERT, "N", "(1, 1, 1)"), (LAMBERT, "N", "(2; 2; 2)"), (LAMBERT, "N", "(1,1,1)/sqrt(3)"),
    (LAMBERT, "N", "(0,58; 0,58; 0,58)"), (LAMBERT, "N", "3(1, 1, 1)"),
    (PYRAMID, "faces.AED.N", "(1, 1, 1)"), (PYRAMID, "faces.ADCB.N", "(0, -2, 0)"),
    (PYRAMID, "faces.ADCB.N", "(0; -1; 0)"), (PYRAMID, "faces.BCE.N", "(-5, 5, -5)"),
])
def test_positive_multiples_of_a_normal(en, problem, part, text):
    r = en.grade_part(problem, part, text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


def test_multiple_says_any_positive_multiple(en):
    assert "positive multiple" in en.grade_part(LAMBERT, "N", "(2, 2, 2)").feedback


@pytest.mark.parametrize("lang,words", [("en", "opposite orientation"), ("vi", "ngược hướng")])
def test_negative_multiple_opposite_orientation(lang, words):
    # orientation = "outward": the normal of ADE is (1, 1, 1) whatever the vertex order, so no
    # misconception explains (−1, −1, −1): the feedback names the orientation
    r = Grader(lang).grade_part(OUTWARD, "faces.ADE.N", "(-1, -1, -1)")
    assert (r.verdict, r.score) == ("incorrect", 0.0), r
    assert words in r.feedback


@pytest.mark.parametrize("problem,part,text", [
    (LAMBERT, "N", "(-1, -1, -1)"), (PYRAMID, "faces.AED.N", "(-2; -2; -2)"), (PYRAMID, "faces.ADCB.N", "(0, 2, 0)"),
])
def test_negative_multiple_is_the_reversed_order_misconception(problem, part, text):
    # With the listed order a negative multiple is exactly what 13 × 12 gives: that message wins.
    for lang in ("en", "vi"):
        r = Grader(lang).grade_part(problem, part, text)
        assert (r.verdict, r.score) == ("incorrect", 0.0)
        assert r.feedback == {"en": "possibly: ", "vi": "có thể: "}[lang] + message(problem.topic, "reversed_order", lang)


@pytest.mark.parametrize("text", ["(1, 1, 2)", "(0, 0, 0)", "(1, -1, 1)"])
def test_not_a_multiple(en, text):
    r = en.grade_part(PYRAMID, "faces.AED.N", text)
    assert (r.verdict, r.score) == ("incorrect", 0.0)


# --- sets ------------------------------------------------------------------------------------

@pytest.mark.parametrize("text,score,missing,extra", [
    # visible = {AED, CDE, ABE} of the 5 faces; Moodle's multiple response (issue 17):
    # +1/3 per right face, −1/2 per wrong one (BCE, ADCB), floored at 0
    ("ABE, AED", 2 / 3, "CDE", "—"),
    ("ABE, AED, CDE, BCE", 1 - 1 / 2, "—", "BCE"),      # was 3/4
    ("ABE, AED, BCE", 2 / 3 - 1 / 2, "CDE", "BCE"),
    ("AED", 1 / 3, "CDE, ABE", "—"),
])
def test_face_set_partial_credit(en, vi, text, score, missing, extra):
    r = en.grade_part(PYRAMID, "visible", text)
    assert r.verdict == "partial" and r.score == pytest.approx(score, abs=1e-6)
    assert f"missing: {missing}" in r.feedback and f"extra: {extra}" in r.feedback
    r = vi.grade_part(PYRAMID, "visible", text)
    assert f"thiếu: {missing}" in r.feedback and f"thừa: {extra}" in r.feedback


def test_hidden_set_partial(en):
    # hidden = {BCE, ADCB}
    r = en.grade_part(PYRAMID, "hidden", "BCE")
    assert r.verdict == "partial" and r.score == pytest.approx(1 / 2) and "ADCB" in r.feedback


def test_face_statuses(en):
    # V·N: AED 14, CDE 4, ABE 4 (visible), BCE −6, ADCB −10 (hidden)
    for face, status in [("AED", "visible"), ("CDE", "visible"), ("ABE", "nhìn thấy"),
                         ("BCE", "hidden"), ("ADCB", "khuất")]:
        assert en.grade_part(PYRAMID, f"faces.{face}.status", status).verdict == "correct"
    for face, vdotn in [("AED", "14"), ("CDE", "4"), ("ABE", "4"), ("BCE", "-6"), ("ADCB", "-10")]:
        assert en.grade_part(PYRAMID, f"faces.{face}.VdotN", vdotn).verdict == "correct"
    # V = P − v1 = (5,5,5) − A = (4, 5, 5) for AED
    assert en.grade_part(PYRAMID, "faces.AED.V", "(4, 5, 5)").verdict == "correct"


# --- orders ----------------------------------------------------------------------------------

def test_wrong_painting_order_scores_zero_and_names_the_pair(en):
    # P has z = 1 + x/2: over Q's x in [8, 10] z_P is 5 to 6 > 4 = z_Q, so P lies behind Q there and
    # must be drawn first; Q, P paints P over Q (issue 9: a wrong picture scores 0)
    r = en.grade_part(DEPTHSORT, "draw_order", "Q, P")
    assert (r.verdict, r.score) == ("incorrect", 0.0) and "Q is drawn before P" in r.feedback


def test_subsequence_credit_for_painting_orders_is_an_option(en):
    p = inline("ds-lcs", "depthsort", """
[grading]
order_credit = "subsequence"
[given]
polygons = { P = [[0, 0, 1], [10, 0, 6], [10, 2, 6], [0, 2, 1]], Q = [[8, 0, 4], [10, 0, 4], [10, 2, 4], [8, 2, 4]] }
""")
    r = en.grade_part(p, "draw_order", "Q, P")
    assert r.verdict == "partial" and r.score == pytest.approx(0.5)


def test_sorted_by_key_is_not_a_painting_order(en):
    # 'sorted' is the order by average z (far to near: Q 4, P 7/2), not a painting order:
    # the painting order P, Q is acceptable for draw_order only. For 'sorted' it is the order
    # by the largest z (P 6, Q 4), a wrong key: 0 and the rule named (issue 17; was LCS 1/2)
    r = en.grade_part(DEPTHSORT, "sorted", "P, Q")
    assert (r.verdict, r.score, r.rule) == ("incorrect", 0.0, "max_key"), r
    assert "largest z" in r.feedback
    assert en.grade_part(DEPTHSORT, "draw_order", "P, Q").verdict == "correct"


# --- error carried forward -------------------------------------------------------------------

def test_ecf_backface_wrong_normal_then_consistent_vdotn(en, vi):
    # N = (1, 2, 3) is wrong; with V = (4, 5, 5): V·N = 4 + 10 + 15 = 29
    res = en.grade(PYRAMID, {"faces.AED.N": "(1, 2, 3)", "faces.AED.VdotN": "29"})
    assert (res["faces.AED.N"].verdict, res["faces.AED.N"].score) == ("incorrect", 0.0)
    r = res["faces.AED.VdotN"]
    assert (r.verdict, r.score) == ("partial", 0.8)
    assert "error carried forward" in r.feedback and "N of face AED" in r.feedback and "faces." not in r.feedback
    r = vi.grade(PYRAMID, {"faces.AED.N": "(1, 2, 3)", "faces.AED.VdotN": "29"})["faces.AED.VdotN"]
    assert (r.verdict, r.score) == ("partial", 0.8) and "tính tiếp từ lỗi trước" in r.feedback


def test_ecf_needs_the_earlier_answer(en):
    # 29 alone follows from nothing the student wrote
    r = en.grade_part(PYRAMID, "faces.AED.VdotN", "29")
    assert (r.verdict, r.score) == ("incorrect", 0.0)


def test_ecf_right_answer_stays_correct(en):
    res = en.grade(PYRAMID, {"faces.AED.N": "(1, 2, 3)", "faces.AED.VdotN": "14"})
    assert (res["faces.AED.VdotN"].verdict, res["faces.AED.VdotN"].score) == ("correct", 1.0)


def test_ecf_chain_to_the_status(en):
    # N = (−1, −1, −1): V·N = −14, hence hidden; both follow from the student's N
    res = en.grade(PYRAMID, {"faces.AED.N": "(-1, -1, -1)", "faces.AED.VdotN": "-14",
                             "faces.AED.status": "hidden"})
    assert res["faces.AED.N"].verdict == "incorrect"
    for part in ("faces.AED.VdotN", "faces.AED.status"):
        assert (res[part].verdict, res[part].score) == ("partial", 0.8), res[part]


def test_ecf_order_of_the_answers_does_not_matter(en):
    # graded in solution order whatever the order given
    res = en.grade(PYRAMID, {"faces.AED.VdotN": "29", "faces.AED.N": "(1, 2, 3)"})
    assert res["faces.AED.VdotN"].score == 0.8


def test_ecf_lambert_normal_to_intensity(en):
    # N = (1, 2, 3): cos = (√2 + 6 + 12)/(√14 · √27) = 0.998559; I = 9 · 0.25 · cos = 2.246759
    res = en.grade(LAMBERT, {"N": "(1, 2, 3)", "I": "2.2468"})
    assert res["N"].verdict == "incorrect"
    assert (res["I"].verdict, res["I"].score) == ("partial", 0.8)
    # a decimal cos to too few places is partial, and I computed from it follows: 9 · 0.25 · 0.9 = 2.025
    res = en.grade(LAMBERT, {"cos.1": "0.9", "I": "2.025"})
    assert (res["cos.1"].verdict, res["cos.1"].score) == ("partial", 0.75)
    assert (res["I"].verdict, res["I"].score) == ("partial", 0.8)


def test_ecf_credit_from_the_problem_file(en):
    p = inline("pyramid-ecf", "backface", """
[given]
points = { A = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0], D = [0, 0, 1], E = [0, 1, 0] }
faces = ["AED", "CDE", "ABE", "BCE", "ADCB"]
eye = [5, 5, 5]

[grading]
ecf_credit = 0.5
""")
    r = en.grade(p, {"faces.AED.N": "(1, 2, 3)", "faces.AED.VdotN": "29"})["faces.AED.VdotN"]
    assert (r.verdict, r.score) == ("partial", 0.5)


# --- misconceptions: hand-computed wrong answers → that rule's message -----------------------

MISCONCEPTIONS = [
    # vectors: a = (1, 2, 2), b = (2, −1, 2)
    (VECTORS, "len_a", "9", "length_squared"),                 # 1 + 4 + 4 without the root
    (VECTORS, "cos", "4", "cos_unnormalized"),                 # a·b = 2 − 2 + 4, not divided by |a||b| = 9
    (VECTORS, "angle_deg", "1.1102", "degrees_as_radians"),    # acos(4/9) = 1.110242 rad
    (VECTORS_60, "len_b", "4", "length_squared"),              # 1 + 3
    (VECTORS_60, "cos", "1", "cos_unnormalized"),              # a·b = 1
    (VECTORS_60, "angle_deg", "1.0472", "degrees_as_radians"),
    # back-face, eye P(5, 5, 5)
    (PYRAMID, "faces.AED.N", "(-1, -1, -1)", "reversed_order"),        # AD × AE instead of AE × AD
    (PYRAMID, "faces.AED.VdotN", "-14", "reversed_order"),             # (4,5,5)·(−1,−1,−1)
    (PYRAMID, "visible", "BCE, ADCB", "reversed_order"),               # every V·N changes sign
    (PYRAMID, "faces.AED.V", "(-4, -5, -5)", "from_eye_with_ge"),      # v1 − P = (1,0,0) − (5,5,5)
    (PYRAMID, "faces.AED.V", "(5, 5, 5)", "eye_as_view"),              # P itself
    (PYRAMID, "faces.AED.VdotN", "15", "eye_as_view"),                 # (5,5,5)·(1,1,1)
    (PYRAMID, "faces.BCE.VdotN", "-5", "eye_as_view"),                 # (5,5,5)·(−1,1,−1)
    # Lambert
    (LAMBERT, "n", "(1, 1, 1)", "unnormalized_normal"),                # N used as n
    (LAMBERT, "cos.1", "(7*sqrt(3) + sqrt(6))/9", "unnormalized_normal"),   # (7 + √2)/(3√3) ≈ 1.6193
    (LAMBERT, "cos.1", "1.6193", "unnormalized_normal"),
    (LAMBERT, "I", "3.6435", "unnormalized_normal"),                   # 9 · 0.25 · 1.61931 = 3.64345
    (LAMBERT, "N", "(-1, -1, -1)", "reversed_order"),                  # AC × AB
    (LAMBERT, "I", "0", "reversed_order"),                             # cos = −(7 + √2)/9 clamped
    (LAMBERT_POINT, "I", "20", "missing_attenuation"),                 # 50 · 0.5 · 4/5, no /25
    (LAMBERT_POINT, "diffuse.1", "20", "missing_attenuation"),
    (LAMBERT_BEHIND, "I", "-3.8", "unclamped"),                        # 0.2 + 10 · 0.5 · (−4/5)
    (LAMBERT_BEHIND, "diffuse.1", "-4", "unclamped"),
    (LAMBERT_BEHIND, "I", "4.2", "reversed_order"),                    # N = (0,0,−1): cos = 4/5
    (LAMBERT_NORMAL, "I", "4.2", "light_reversed"),                    # L = (0,−3,4)/5: cos = 4/5
    (LAMBERT_NORMAL, "L.1", "(0; -0.6; 0.8)", "light_reversed"),
    (LAMBERT_NORMAL, "cos.1", "0.8", "light_reversed"),
    # Gouraud
    (GOURAUD_QUARTER, "left.I", "5", "swapped_weights"),
    (GOURAUD_QUARTER, "right.I", "15/4", "swapped_weights"),
    (GOURAUD_QUARTER, "I", "75/16", "swapped_weights"),
    (GOURAUD_NORMALS, "vertex_I.A", "10", "unnormalized_normal"),
    (GOURAUD_NORMALS, "I", "5", "unnormalized_normal"),
    (GOURAUD_NORMALS, "vertex_I.D", "-5", "unclamped"),
    (GOURAUD_NORMALS, "I", "2.5", "unclamped"),
    # Phong (phong-quad: M(1,1) in the square of side 4; P = (0,1) on AD, Q = (4,1) on BC;
    # AP/PD = BQ/QC = MP/MQ = 1/3, weights 3/4). The ratio 1/3 as the weight of B:
    # N_Q = (1/3)(0.6, 0, 0.8) + (2/3)(0, 0.6, 0.8) = (0.2, 0.4, 0.8).
    # N_M = (9/80, 3/80, 19/20) not renormalized: cos = n_M·(0,0,1) = 19/20, I = 0.2 + 8 · 0.95 = 7.8
    (PHONG, "cos", "0.95", "no_renormalize"),
    (PHONG, "I", "7.8", "no_renormalize"),
    (PHONG, "n_M", "(9/80; 3/80; 19/20)", "no_renormalize"),
    (PHONG_WEIGHTS, "N_M", "(1/8, 1/8, 5/8)", "slides_typo"),
    (PHONG_WEIGHTS, "N_M", "(0.125; 0.125; 0.625)", "slides_typo"),
    (PHONG_WEIGHTS, "N_M", "(1/2, 1/8, 5/8)", "unnormalized_normal"),
    (PHONG_WEIGHTS, "cos", "0.625", "no_renormalize"),
    (PHONG_WEIGHTS, "I", "5", "no_renormalize"),
]


@pytest.mark.parametrize("lang", ["en", "vi"])
@pytest.mark.parametrize("problem,part,text,rule", MISCONCEPTIONS,
                         ids=[f"{r[0].id}:{r[1]}={r[2]}" for r in MISCONCEPTIONS])
def test_misconception_feedback(lang, problem, part, text, rule):
    r = Grader(lang).grade_part(problem, part, text)
    assert (r.verdict, r.score) == ("incorrect", 0.0), r
    # the rule's message, then (for sets and orders) what is missing or misplaced; one answer
    # alone (no paper to confirm it) says it as a possibility (issue 9)
    possibly = {"en": "possibly: ", "vi": "có thể: "}[lang]
    assert r.feedback.startswith(possibly + message(problem.topic, rule, lang)), r.feedback


def test_misconceptions_cover_every_topic_rule():
    # at least three rules per shading / vector / back-face topic are exercised above
    used = {(p.topic, rule) for p, _, _, rule in MISCONCEPTIONS}
    for topic in ("vectors", "backface", "lambert", "gouraud", "phong"):
        names = {m.name for m in MISTAKES[topic]}
        tested = {r for t, r in used if t == topic}
        assert len(tested) >= 3 and tested <= names, (topic, tested, names)


def test_misconception_messages_differ_by_language():
    for rules in MISTAKES.values():
        for m in rules:
            assert m.vi and m.en and m.vi != m.en


@pytest.mark.parametrize("lang", ["en", "vi"])
def test_ratio_used_as_the_weight_on_the_weight_itself(lang):
    # P = (0, 1) on AD from A(0,0) to D(0,4): AP/PD = 1/3 (the weight of A is PD/AD = 3/4)
    r = Grader(lang).grade_part(PHONG, "m", "1/3")
    assert r.feedback == {"en": "possibly: ", "vi": "có thể: "}[lang] + message("phong", "ratio_as_weight", lang)


# --- the phong weight n is a number, not a vector --------------------------------------------

@pytest.mark.parametrize("text", ["3/4", "0.75"])
def test_phong_weight_n_is_a_number(en, text):
    assert en.grade_part(PHONG, "n", text).verdict == "correct"


def test_phong_weight_n_with_a_vector_answer_does_not_raise(en):
    r = en.grade_part(PHONG, "n", "(1; 2; 3)")
    # a vector where the weight n (a number) is asked: unreadable as a number, said so, no credit
    assert (r.verdict, r.score) == ("invalid", 0.0) and r.feedback.startswith("cannot read the answer"), r


# --- points ----------------------------------------------------------------------------------

def test_points_scale_scores(en):
    r = en.grade_part(LAMBERT_EXACT, "I", "(7+sqrt(2))/4")
    assert (r.score, r.max_score) == (2.0, 2.0)
    r = en.grade_part(LAMBERT_EXACT, "I", "")
    assert (r.verdict, r.score, r.max_score) == ("missing", 0.0, 2.0)
    r = en.grade_part(LAMBERT_EXACT, "cos.1", "(7+sqrt(2))/9")
    assert (r.score, r.max_score) == (1.0, 1.0)


def test_expected_is_always_given(en):
    for problem, part in [(LAMBERT, "I"), (PYRAMID, "visible"), (GOURAUD, "I"), (VECTORS, "cross")]:
        for text in ("", "zzz", "1"):
            assert en.grade_part(problem, part, text).expected


def test_the_slides_formula_gets_the_credit_the_problem_gives(en):
    # gouraud-mesh-two-faces with Σ/k not renormalized: N_B = ((0,0,1) + (−3/5,0,4/5))/2 = (−3/10, 0, 9/10),
    # cos = 9/10, I_B = 10 · 1/2 · 9/10 = 4.5; I at P(1, 1) = (5 + 4.5)/2 = 4.75 (right: 5/2 + 3√10/4 ≈ 4.872)
    body = (ROOT / "problems" / "gouraud-mesh-two-faces.toml").read_text(encoding="utf-8")
    plain = parse_problem(body, "<mesh>")
    given = parse_problem(body.replace("[given]", "[grading]\nrule_credit = { mean_normal = 0.5 }\n[given]"), "<mesh2>")
    none = parse_problem(body.replace("[given]", "[grading]\nrule_credit = { mean_normal = 0 }\n[given]"), "<mesh3>")
    low = parse_problem(body.replace("[given]", "[grading]\nslides_credit = 0.25\n[given]"), "<mesh4>")
    # the slides' own formula earns 0.5 by default (issue 17: was 0 unless given), named as the slides'
    r0, r1 = en.grade_part(plain, "I", "4.75"), en.grade_part(given, "I", "4.75")
    assert (r0.verdict, r0.score) == ("partial", 0.5) and "renormalize" in r0.feedback and "slides" in r0.feedback
    assert (r1.verdict, r1.score) == ("partial", 0.5) and "renormalize" in r1.feedback
    assert (en.grade_part(none, "I", "4.75").score, en.grade_part(low, "I", "4.75").score) == (0.0, 0.25)


def test_cross_product_in_the_wrong_order_is_named(en):
    # a = (1, 2, 2), b = (2, −1, 2): a × b = (6, 2, −5), b × a = (−6, −2, 5)
    r = en.grade_part(VECTORS, "cross", "(-6, -2, 5)")
    assert r.verdict == "incorrect" and "b × a" in r.feedback


@pytest.mark.parametrize("part, ratio", [("m", "AP/PD"), ("n", "BQ/QC"), ("x", "MP/MQ")])
def test_the_ratio_rule_names_the_quantity_of_each_weight(part, ratio):
    # phong-quad, M(1, 1) in the square (0,0)-(4,4): P(0, 1) on AD, Q(4, 1) on BC; AP/PD = BQ/QC =
    # MP/MQ = 1/3 while the weights m = PD/AD, n = QC/BC, x = MQ/PQ are 3/4
    for lang in ("en", "vi"):
        r = Grader(lang).grade_part(PHONG, part, "1/3")
        assert (r.verdict, r.score) == ("partial", 0.5) and ratio in r.feedback   # the slides' rule: 0.5
        assert all(other not in r.feedback for other in {"AP/PD", "BQ/QC", "MP/MQ"} - {ratio}), r.feedback
