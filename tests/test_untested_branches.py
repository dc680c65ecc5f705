"""Issue 19, tests that see a crash: the branches mutation testing found untested, each with a
value worked out by hand, and the worked solution's step names and inputs guarded by more than
the snapshot of reports/."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from solver import load_problem, parse_problem, solve
from solver.classroom import stats as S
from solver.derivation import Undefined
from solver.grading import Grader
from solver.grading import answers as A
from solver.grading import compare as C

ROOT = Path(__file__).resolve().parents[1]
LAMBERT = load_problem(ROOT / "problems" / "lambert-abc.toml")
TOL = C.Tolerance()


# --- the class statistics --------------------------------------------------------------------

def test_an_empty_class_has_no_statistics_but_no_nan():
    m = S.score_matrix([])
    assert m.students == () and m.items == () and m.totals().shape == (0,)
    d = S.describe(m.totals())
    assert d.n == 0 and all(isinstance(v, S.Undefined) and v.reason == "no_students" for v in (d.mean, d.median, d.sd))
    assert S.cronbach_alpha(m).reason == "no_students"


def test_an_item_worth_0_points_has_no_facility():
    # two students score 0 of 0 on item "x" and 1, 2 of 2 on "y": x's facility is undefined (no points),
    # y's is (1 + 2)/2 / 2 = 0,75
    m = S.score_matrix([("s1", "x", 0, 0), ("s1", "y", 1, 2), ("s2", "x", 0, 0), ("s2", "y", 2, 2)])
    x, y = S.item_stats(m, m.items.index("x")), S.item_stats(m, m.items.index("y"))
    assert isinstance(x.facility, S.Undefined) and x.facility.reason == "no_points" and x.flags() == ()
    assert y.facility == 0.75


def test_a_facility_of_exactly_0_3_is_not_flagged():
    # ten students, three with 1 of 1: facility 3/10 = 0,3, which is not below 0,3; two of ten: 0,2 is
    item = lambda k: [(f"s{i}", "q", 1 if i < k else 0, 1) for i in range(10)] + [(f"s{i}", "r", i % 2, 1) for i in range(10)]  # noqa: E731
    at = S.score_matrix(item(3))
    assert S.item_stats(at, 0).facility == pytest.approx(0.3) and "low_facility" not in S.item_stats(at, 0).flags()
    below = S.score_matrix(item(2))
    assert "low_facility" in S.item_stats(below, 0).flags()


# --- numbers as a student writes them ----------------------------------------------------------

def test_a_value_below_0_1_written_to_2_decimals_is_one_digit_short():
    # 0,0523 to 2 decimals is 0,05: one significant figure, one short of the two the rule asks
    # with 2 decimals: one step too coarse, coarse_credit 0.75 (issue 17); 0,052 (3 decimals, 2
    # figures) is right; 0,06 is no rounding: wrong
    assert C.number(A.number("0,05"), 0.0523, TOL)[:2] == (0.75, "too_few_digits")
    assert C.number(A.number("0,052"), 0.0523, TOL)[:2] == (1.0, "correct")
    assert C.number(A.number("0,06"), 0.0523, TOL)[:2] == (0.0, "wrong_value")


def test_a_number_written_to_the_tens_has_two_significant_figures():
    # 1,2e2 (= 120) is 123,4 to 2 significant figures: one short of 3, partial (it was taken as 3
    # figures, the units place, and scored right), one step too coarse: 0.75; 1,23e2 is 3 figures: right
    assert C.number(A.number("1,2e2"), 123.4, TOL)[:2] == (0.75, "too_few_digits")
    assert C.number(A.number("12e1"), 123.4, TOL)[:2] == (0.75, "too_few_digits")
    assert C.number(A.number("1,23e2"), 123.4, TOL)[:2] == (1.0, "correct")


# --- working and chains ---------------------------------------------------------------------------

def test_nested_brackets_in_working_are_evaluated():
    # I = 9 · 0,25 · cos θ with cos θ = (7 + √2)/9 ≈ 0,934929: 9·(0,25·(0,934929)) = 2,10359 ≈ (7 + √2)/4
    r = Grader("en").grade_part(LAMBERT, "I", "I = 9·(0,25·(0,934929)) = 2,1036")
    assert (r.verdict, r.score) == ("correct", 1.0), r
    r = Grader("en").grade_part(LAMBERT, "I", "I = 9·(0,25·(0,5)) = 2,1036")      # 1,125: a slip, named
    assert r.verdict != "correct" and "9·(0,25·(0,5))" in r.feedback, r


def test_a_bare_number_inside_a_chain_must_agree():
    # (7 + √2)/4 = 2,10355…: "2,1036 = 2,10" agrees (both right roundings), the final member graded;
    # "2,5 = 2,1036": the members disagree and the slip is said
    assert Grader("en").grade_part(LAMBERT, "I", "I = 2,1036 = 2,10").verdict == "correct"
    r = Grader("en").grade_part(LAMBERT, "I", "I = 2,5 = 2,1036")
    assert r.verdict != "correct" and "2,5" in r.feedback, r


# --- a depth table that does not start at x = 0 ---------------------------------------------------

SHIFTED = parse_problem('''id = "zb-shifted"
topic = "zbuffer"
title = { vi = "t", en = "t" }
[given]
planes = { P = { A = 1, B = 0, C = 1, D = -10 } }
raster = { x = [2, 3], y = [1, 2] }
''')


def test_a_depth_table_from_x_2_is_graded_at_its_own_pixels():
    # x + z − 10 = 0: z = 10 − x, 8 at x = 2 and 7 at x = 3, on both rows (it is 10 and 9 at x = 0, 1)
    g = Grader("en")
    assert g.grade_part(SHIFTED, "depth", "8 7 / 8 7").verdict == "correct"
    assert g.grade_part(SHIFTED, "depth", "10 9 / 10 9").verdict == "incorrect"


# --- the worked solution's steps: names and inputs, worked by hand from the slides' example ----------

def test_lambert_abc_steps_and_their_inputs():
    # A(0,0,1), B(1,0,0), C(0,1,0): AB = (1, 0, −1), AC = (0, 1, −1), N = AB × AC = (1, 1, 1), |N| = √3;
    # ℓ = (√2, 3, 4), |ℓ| = √27 = 3√3; N·ℓ = 7 + √2; cos θ = (7 + √2)/(√3 · 3√3) = (7 + √2)/9;
    # I = 9 · 1/4 · cos θ = (7 + √2)/4
    sol = solve(LAMBERT)
    names = [s.name for s in sol.steps if not s.internal]
    for name in ("N", "n_len", "l_len.1", "Ndotl.1", "cos.1", "diffuse.1", "I"):
        assert name in names, (name, names)
    assert names.index("N") < names.index("Ndotl.1") < names.index("cos.1") < names.index("I")
    r2 = sp.sqrt(2)
    assert sol.step("N").value == (1, 1, 1) and sol.step("n_len").value == sp.sqrt(3)
    assert sol.step("l_len.1").value == 3 * sp.sqrt(3)
    assert sol.step("Ndotl.1").inputs == {"N": (1, 1, 1), "ℓ": (r2, 3, 4)}
    assert sol.step("cos.1").inputs == {"N·ℓ": 7 + r2, "|N|": sp.sqrt(3), "|ℓ|": 3 * sp.sqrt(3)}
    assert sp.simplify(sol.step("cos.1").value - (7 + r2) / 9) == 0
    assert sp.simplify(sol.value("I") - (7 + r2) / 4) == 0
    assert math.isclose(float(sol.value("I")), (7 + math.sqrt(2)) / 4, rel_tol=1e-15)
    assert np.isfinite(float(sol.value("I")))


# --- survivors of the sampled mutation run (bench/mutation.py) that could change a result -------------

PYRAMID = load_problem(ROOT / "problems" / "backface-pyramid-p555.toml")
CUBE_TEXT = (ROOT / "problems" / "backface-cube-eye-inside.toml").read_text(encoding="utf-8")


def test_the_from_eye_misconception_takes_v_from_the_eye_to_the_face():
    # V = v₁ − P = A − P = (1, 0, 0) − (5, 5, 5) = (−4, −5, −5); N(AED) = AE × AD = (1, 1, 1):
    # V · N = −14, and the test kept as V · N ≥ 0 calls AED hidden (it is visible)
    sol = solve(PYRAMID, conventions={"mistake": "from_eye_with_ge"})
    assert sol.value("faces.AED.V") == (-4, -5, -5) and sol.value("faces.AED.VdotN") == -14
    assert sol.value("faces.AED.status") == "hidden"


def test_an_eye_on_a_face_plane_is_not_inside_the_solid():
    # the unit cube seen from (1, ½, ½), the centre of the face x = 1: on that face's plane
    # (V · N = 0, edge-on), inside the five others: not "inside the solid" (it is on its surface)
    on_face = parse_problem(CUBE_TEXT.replace("eye = [0.5, 0.5, 0.5]", "eye = [1, 0.5, 0.5]"))
    sol = solve(on_face)
    assert sol.value("faces.x=1.VdotN") == 0 and "eye_inside" not in [c for c, _ in sol.warnings]
    inside = solve(parse_problem(CUBE_TEXT))
    assert "eye_inside" in [c for c, _ in inside.warnings]


def test_the_tenth_light_is_named_10_not_0():
    # ten far lights along +z, each 1 with kd 1/10 on the normal (0, 0, 1): I = 10 · 1/10 · 1 = 1;
    # the terms are named I₁·kd·cos θ₁ … I₉·kd·cos θ₉, then I10·kd·cos θ10 (no subscript digit "10")
    lights = ", ".join("{ intensity = 1, direction = [0, 0, 1] }" for _ in range(10))
    p = parse_problem(f'id = "l10"\ntopic = "lambert"\ntitle = {{ vi = "t", en = "t" }}\n[given]\n'
                      f'normal = [0, 0, 1]\nkd = 0.1\nlights = [{lights}]\n')
    sol = solve(p)
    assert sol.value("I") == 1
    names = list(sol.step("I").inputs)
    assert names[8] == "I₉·kd·cos θ₉" and names[9] == "I10·kd·cos θ10", names


def test_a_record_part_is_not_graded_and_earns_nothing():
    # the depth sort's tests are shown in the worked solution, never scored: 0 of 0
    r = Grader("en").grade_part(load_problem(ROOT / "problems" / "depthsort-slides-scene.toml"), "tests", "x")
    assert (r.score, r.max_score, r.verdict) == (0.0, 0.0, "invalid") and "not graded" in r.feedback


def test_an_unreadable_verdict_points_at_its_first_character():
    r = Grader("en").grade_part(PYRAMID, "faces.AED.status", "xyz")
    assert r.verdict == "invalid" and "expected visible, hidden, edge-on or degenerate at character 1:" in r.feedback


def test_an_unknown_surface_is_quoted_cut_to_40_characters():
    r = Grader("en").grade_part(load_problem(ROOT / "problems" / "zbuffer-two-rectangles.toml"), "visible.1,1", "Q" * 50)
    assert r.verdict == "invalid" and f"unknown surface {'Q' * 40!r} " in r.feedback, r.feedback


def test_a_column_named_but_never_answered_is_worth_0():
    # items fixes the columns: "y" has no entry, so no maximum: 0 points, scores 0
    m = S.score_matrix([("s1", "x", 1, 2)], items=["x", "y"])
    assert m.items == ("x", "y") and m.max_scores == (2.0, 0.0) and m.scores.tolist() == [[1.0, 0.0]]


def test_a_column_that_varies_only_below_rounding_has_no_discrimination():
    # 0 and 10⁻²⁰⁰ differ, but their deviations squared (2,5·10⁻⁴⁰¹) are 0 in floats: as good as constant,
    # and the reason names the side that does not vary
    assert S.pearson([0.0, 1e-200], [0.0, 1.0]).reason == "constant_item"
    assert S.pearson([0.0, 1.0], [0.0, 1e-200]).reason == "constant_rest"


def test_a_depth_table_with_a_row_missing_is_the_wrong_shape():
    # one row of the two asked, itself right (8 7): not right, and said as the table's shape
    r = Grader("en").grade_part(SHIFTED, "depth", "8 7")
    assert (r.verdict, r.score) == ("incorrect", 0.0) and "2 rows of 2 cells" in r.feedback


def test_a_normal_asked_exactly_and_written_in_decimals_is_partial():
    # N(ABC) = (1, 1, 1): "(1,0; 1,0; 1,0)" is that direction in decimals, form = "exact": half credit
    exact_n = parse_problem((ROOT / "problems" / "lambert-abc.toml").read_text(encoding="utf-8")
                            + '\n[grading]\nform = { N = "exact" }\n')
    r = Grader("en").grade_part(exact_n, "N", "(1,0; 1,0; 1,0)")
    assert (r.verdict, r.score) == ("partial", 0.5) and "exact form" in r.feedback
    assert Grader("en").grade_part(exact_n, "N", "(2; 2; 2)").verdict == "correct"


def test_a_chains_members_keep_their_place_in_the_text():
    from solver.grading.working import Working, read
    # "I = " is 4 characters: the member starts at 4; it is 13 long, then " = ": the answer at 20
    # (without a problem the reader knows no symbols: the leading name is not recorded)
    assert read("I = 9·0,25·0,9349 = 2,1036") == Working("2,1036", 20, (("9·0,25·0,9349", 4),), ())
