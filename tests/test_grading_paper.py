"""Issue 9: a diagnosis must fit the whole paper, the new wrong rules, impossible values,
error carried forward with every value the student gave, the lecture's names in feedback.

Hand values: backface-pyramid-p555, BCE: N = (−1, 1, −1), V = (5, 5, 6), V·N = −6 → hidden.
lambert-abc: ℓ = (√2, 3, 4), |ℓ| = √27, N = (1, 1, 1); ℓ not normalized: cos = N·ℓ/|N| =
(7 + √2)/√3 ≈ 4.858 > 1. lambert-point-light-ambient: n = (0, 0, 1), light 1 at (1, 2, 3)
from (1, 2, 0): d = 3, L = (0, 0, 1), diffuse 9 · 0.5 · 1/9 = 1/2; light 2 diffuse 2 · 0.5 = 1;
ambient 1 · 0.25: I = 7/4; without the ambient I = 3/2; with a wrong d = 2 and the right L:
diffuse 9 · 0.5 / 4 = 1.125. phong-quad: I_Gouraud = 39/5 = 7.8.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from solver import load_problem
from solver.grading import Grader

ROOT = Path(__file__).resolve().parents[1]


def P(name):
    return load_problem(ROOT / "problems" / f"{name}.toml")


PYRAMID, LAMBERT, POINT, PHONG, VECTORS = (P("backface-pyramid-p555"), P("lambert-abc"), P("lambert-point-light-ambient"),
                                           P("phong-quad"), P("vectors-slides-operations"))


def test_a_rule_the_paper_contradicts_is_not_named():
    # the student wrote the right N and V·N = −6, then "visible": not 13 × 12 (their N is 12 × 13),
    # but −6 < 0 misread
    for lang, said, not_said in (("en", "sign of V·N", "Reversed vertex order"),
                                 ("vi", "dấu của V·N", "Thứ tự đỉnh bị đảo")):
        res = Grader(lang).grade(PYRAMID, {"faces.BCE.N": "(−1; 1; −1)", "faces.BCE.VdotN": "−6",
                                           "faces.BCE.status": "nhìn thấy"})
        r = res["faces.BCE.status"]
        assert r.verdict == "incorrect" and said in r.feedback and not_said not in r.feedback, r


def test_a_rule_the_paper_supports_is_said_for_sure():
    # 13 × 12 for BCE: N = (1, −1, 1), V·N = 6, visible — every answer follows the reversed order
    res = Grader("en").grade(PYRAMID, {"faces.BCE.N": "(1; −1; 1)", "faces.BCE.VdotN": "6",
                                       "faces.BCE.status": "visible"})
    r = res["faces.BCE.N"]
    assert r.feedback.startswith("Reversed vertex order"), r


def test_one_answer_alone_is_a_possibility():
    r = Grader("en").grade_part(PYRAMID, "faces.BCE.status", "visible")
    assert r.feedback.startswith("possibly: ")


@pytest.mark.parametrize("problem, part, answer, words", [
    (VECTORS, "cross", "(−6; −2; 5)", "b × a"),
    (LAMBERT, "cos.1", "4,858", "not normalized"),
    (POINT, "I", "1,5", "ambient term"),
    (PHONG, "I", "7,8", "renormalized"),          # 0.2 + 8 · 0.95 = 7.8 too: the nearer rule first
    (LAMBERT, "I", "(7 - sqrt(2))/4", None),
])
def test_new_wrong_rules(problem, part, answer, words):
    r = Grader("en").grade_part(problem, part, answer)
    assert r.verdict == "incorrect"
    if words:
        assert words in r.feedback, r.feedback


def test_gouraud_value_for_a_phong_part_with_the_papers_support():
    # the student's N_M is right (renormalized), so the 7.8 is the Gouraud value, not N_M unnormalized
    res = Grader("en").grade(PHONG, {"N_M": "(9/80; 3/80; 19/20)", "n_M": "(0,1174; 0,0391; 0,9923)", "I": "7,8"})
    assert "Gouraud" in res["I"].feedback, res["I"]


@pytest.mark.parametrize("problem, part, answer, words", [
    (LAMBERT, "cos.1", "4,858", "cannot exceed 1"),
    (LAMBERT, "I", "-2,1", "cannot be below 0"),
    (PHONG, "m", "1,25", "cannot exceed 1"),
])
def test_impossible_values_get_their_reason(problem, part, answer, words):
    r = Grader("en").grade_part(problem, part, answer)
    assert r.verdict == "incorrect" and words in r.feedback, r.feedback


def test_ecf_keeps_every_value_the_student_gave():
    res = Grader("en").grade(POINT, {"d.1": "2", "L.1": "(0; 0; 1)", "diffuse.1": "1,125"})
    assert res["d.1"].verdict == "incorrect"
    r = res["diffuse.1"]
    assert (r.verdict, r.score) == ("partial", 0.8) and "d of light 1" in r.feedback and "L of light" not in r.feedback


def test_first_wrong_step_is_named():
    # N wrong, cos not given, I wrong and not following from N: the first wrong step is N
    res = Grader("vi").grade(LAMBERT, {"N": "(1; 2; 4)", "I": "3"})
    assert "bước sai đầu tiên là N" in res["I"].feedback, res["I"]
    res = Grader("en").grade(LAMBERT, {"N": "(1; 1; 1)", "cos.1": "0,9345", "I": "3"})
    assert "the slip is in this step" in res["I"].feedback, res["I"]


def test_steps_after_a_part_are_never_called_its_earlier_steps():
    """gouraud-rectangle (NOTES.md): the scan line y = 0,5 meets AD at x₄ = 0 (I₄ = 6) and BC at
    x₅ = 1 (I₅ = 11/2); I at P = 23/4. A wrong x₅ with everything else right: the steps before
    x₅ are x₄ and I₄, never I at P, which is computed from x₅ (the topic computes the whole
    scan line at once, so its lazy run records I after x₅)."""
    problem = P("gouraud-rectangle")
    g = Grader("en")
    r = g.grade(problem, {"left.x": "0", "left.I": "6", "right.x": "3.2", "right.I": "5.5", "I": "5.75"})
    assert r["right.x"].verdict == "incorrect"
    said = r["right.x"].feedback
    assert "x₄" in said and "I₄" in said and "I at" not in said and "point" not in said
    assert g.depends_on(problem, "left.x") == {"span", "left.x"}


def test_an_impossible_value_earns_nothing_carried_forward():
    """lambert-abc, ℓ = (√2, 3, 4) left unnormalized: cos θ = N·ℓ/|N| = (7 + √2)/√3 ≈ 4,858 follows
    from that wrong L, but a cosine above 1 is impossible: 0, not the 0,8 of error carried
    forward, and the two messages read as two sentences."""
    r = Grader("en").grade(LAMBERT, {"n": "(1,1,1)/sqrt(3)", "L.1": "(sqrt(2),3,4)", "cos.1": "4.8580"})
    assert r["cos.1"].score == 0.0 and not r["cos.1"].ecf
    assert "|ℓ|)). Impossible: cos θ of light 1 cannot exceed 1" in r["cos.1"].feedback


def test_a_wrong_step_behind_a_right_one_is_not_blamed():
    # lambert-abc (module docstring): N = (1, 1, 1), ℓ = (√2, 3, 4), cos θ₁ = (7 + √2)/(√3·√27)
    # = (7 + √2)/9 ≈ 0,9349. N written (1; 1; 2), wrong, cos θ₁ right: whatever went wrong in I came
    # after cos θ₁, so N is not "the first wrong step"; the steps before I that are right are said
    res = Grader("vi").grade(LAMBERT, {"N": "(1; 1; 2)", "cos.1": "0,9349", "I": "3"})
    assert res["N"].verdict == "incorrect" and res["cos.1"].verdict == "correct"
    fb = res["I"].feedback
    assert "bước sai đầu tiên" not in fb and "cos θ" in fb and "lỗi nằm ở bước này" in fb, fb


def test_a_step_only_rounded_coarsely_is_not_blamed():
    # cos θ₁ ≈ 0,9349 written 0,9 (one step too coarse: partial, the value is right), I = 3 wrong:
    # the rounding is no cause of a wrong I, and nothing before I is both right and its source
    res = Grader("vi").grade(LAMBERT, {"cos.1": "0,9", "I": "3"})
    assert res["cos.1"].verdict == "partial"
    assert "bước sai đầu tiên" not in res["I"].feedback, res["I"].feedback
