"""Issue 9: answers read as students write them (working, chains, leading names, Unicode
fractions, i/j/k, verdict words, justifications), with the verdict of the bare value.

Values by hand: lambert-abc N = AB × AC = (1, 1, 1), cos θ = (7 + √2)/9 = 0,93450,
I = 9 · 0,25 · cos θ = (7 + √2)/4 = 2,10355; gouraud-rectangle I = 23/4 = 5,75 (NOTES.md);
backface-pyramid-p555 BCE: N = (−1, 1, −1), V = P − B = (5, 5, 6), V·N = −6 < 0: hidden;
visible AED, CDE, ABE (NOTES.md); zbuffer-two-planes-pixel at (1, 1): z(P1) = (12 − 3)/3 = 3,
z(P2) = (4 + 1 − 1)/2 = 2, smaller z nearer: P2.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from solver import load_problem
from solver.grading import Grader

ROOT = Path(__file__).resolve().parents[1]


def P(name):
    return load_problem(ROOT / "problems" / f"{name}.toml")


LAMBERT, GOURAUD, PYRAMID, PLANES = P("lambert-abc"), P("gouraud-rectangle"), P("backface-pyramid-p555"), P("zbuffer-two-planes-pixel")
PIERCING, VECTORS = P("depthsort-piercing"), P("vectors-slides-operations")


@pytest.mark.parametrize("problem, part, answer", [
    (LAMBERT, "N", "N = (1; 1; 1)"),
    (LAMBERT, "I", "I = 2,1036"),
    (LAMBERT, "cos.1", "cos θ = 0,9349"),
    (GOURAUD, "I", "23/4 = 5,75"),
    (LAMBERT, "N", "1, 1, 1"),
    (LAMBERT, "N", "i + j + k"),
    (LAMBERT, "I", "I = 9·0,25·0,9349 = 2,1036"),
    (LAMBERT, "I", "I ≈ 2,1036"),
    (LAMBERT, "n", "|N| = √3 ⇒ n = (0,577; 0,577; 0,577)"),
    (GOURAUD, "I", "I = 0,5·6 + 0,5·5,5 = 5,75"),
    (GOURAUD, "I", "vậy I = 23/4"),
    (PYRAMID, "visible", "mặt AED, CDE, ABE"),
    (PYRAMID, "visible", "AED, CDE, ABE."),
    (PYRAMID, "faces.BCE.status", "khuất (V·N = −6 < 0)"),
    (PYRAMID, "faces.BCE.status", "-6 < 0 nên bị khuất"),
    (PYRAMID, "faces.BCE.status", "bị che"),
    (PYRAMID, "faces.BCE.status", "không nhìn thấy"),
    (PYRAMID, "faces.BCE.status", "mặt sau"),
    (PYRAMID, "faces.BCE.status", "Khuất vì V·N = -6 < 0"),
    (PYRAMID, "faces.AED.status", "thấy được"),
    (PYRAMID, "faces.BCE.N", "N = (−1; 1; −1)"),
    (PYRAMID, "faces.BCE.VdotN", "V·N = 5·(−1) + 5·1 + 6·(−1) = −6"),
    (PLANES, "visible.1,1", "face P2"),
    (PLANES, "visible.1,1", "P_2"),
    (PLANES, "visible.1,1", "P2."),
    (PIERCING, "draw_order", "P_1, Q, P_2"),
    (VECTORS, "dot", "a·b = 1·2 + 2·(−1) + 2·2 = 4"),
])
def test_read_as_written_is_correct(problem, part, answer):
    for lang in ("vi", "en"):
        r = Grader(lang).grade_part(problem, part, answer)
        assert r.verdict == "correct", (lang, r)


def test_unicode_fractions():
    # a = (1, 2, 2), b = (2, −1, 2): a·b = 2 − 2 + 4 = 4, |a| = |b| = 3, cos = 4/9
    assert Grader("en").grade_part(VECTORS, "cos", "4⁄9").verdict == "correct"
    half = load_problem_text_half()
    assert Grader("en").grade_part(half, "cos", "−½").verdict == "correct"


def load_problem_text_half():
    from support import make_problem
    # a = (1, 0, 0), b = (−1, √3, 0): a·b = −1, |a| = 1, |b| = 2, cos = −1/2
    return make_problem({"a": [1, 0, 0], "b": [-1, "sqrt(3)", 0]}, topic="vectors")


def test_a_slip_in_the_working_is_named():
    r = Grader("en").grade_part(LAMBERT, "I", "I = 9·0,25·0,8 = 2,1036")      # 9·0,25·0,8 = 1,8
    assert r.verdict == "partial" and "9·0,25·0,8" in r.feedback


def test_a_chain_that_disagrees_is_wrong_and_says_so():
    r = Grader("en").grade_part(GOURAUD, "I", "23/4 = 6,75")
    assert r.verdict == "incorrect" and "23/4" in r.feedback


def test_right_working_wrong_conclusion():
    r = Grader("vi").grade_part(LAMBERT, "I", "I = 9·0,25·0,9349 = 2,5")
    assert r.verdict == "incorrect" and "9·0,25·0,9349" in r.feedback


@pytest.mark.parametrize("problem, part, answer, at", [
    (LAMBERT, "I", "z - 1/2", 1),
    (LAMBERT, "I", "I = z", 5),
    (PYRAMID, "faces.BCE.status", "có lẽ", 1),
    (PLANES, "visible.1,1", "P3", 1),
])
def test_what_is_not_an_answer_stays_invalid(problem, part, answer, at):
    r = Grader("en").grade_part(problem, part, answer)
    assert r.verdict == "invalid" and f"character {at}" in r.feedback, r


def test_vietnamese_tolerance_uses_a_decimal_comma():
    # I = 23/4 = 5,75: 5,751 is within the tolerance (10⁻³ · 5,75 ≈ 0,00575) with its comma read as
    # the decimal point, 5,76 is not; 5,8 is one decimal short: partial (coarse_credit 0.75), saying what it needs
    g = Grader("vi")
    assert g.grade_part(GOURAUD, "I", "5,751").verdict == "correct"
    assert g.grade_part(GOURAUD, "I", "5,76").verdict == "incorrect"
    r = g.grade_part(GOURAUD, "I", "5,8")
    assert (r.verdict, r.score) == ("partial", 0.75) and "2 chữ số thập phân hoặc 3 chữ số có nghĩa" in r.feedback


def test_working_that_names_another_quantity_is_said():
    # cos θ = 0,9349 is the right cos θ, given for I (2,10355): wrong, and the misnaming said
    r = Grader("en").grade_part(LAMBERT, "I", "cos θ = 0,9349")
    assert r.verdict == "incorrect" and "you wrote cos θ" in r.feedback
    r = Grader("vi").grade_part(LAMBERT, "cos.1", "I = 0,9349")      # right value, wrong name: said
    assert r.verdict == "correct" and "bạn viết I" in r.feedback
    assert "bạn viết" not in Grader("vi").grade_part(LAMBERT, "I", "I = 2,1036").feedback


def test_an_order_with_its_justification():
    # P = (0,0,1) (10,0,6) (10,2,6) (0,2,1): average z 7/2; Q at z = 4: sorted far to near Q, P
    from support import make_problem
    ds = make_problem({"polygons": {"P": [[0, 0, 1], [10, 0, 6], [10, 2, 6], [0, 2, 1]],
                                    "Q": [[8, 0, 4], [10, 0, 4], [10, 2, 4], [8, 2, 4]]}}, topic="depthsort")
    assert Grader("vi").grade_part(ds, "sorted", "Q, P (z tb 4 > 3,5)").verdict == "correct"
    assert Grader("vi").grade_part(ds, "sorted", "thứ tự: Q, P").verdict == "correct"
