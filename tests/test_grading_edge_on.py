"""Issue 9: the lecture's rule is the default (visible iff V·N ≥ 0) and both readings of an
exactly edge-on face are accepted unless the problem fixes ``edge_on``.

Pyramid A(1,0,0) B(0,0,−1) C(−1,0,0) D(0,0,1) E(0,1,0), eye P(0,5,4); by hand, with
N = 12 × 13 and V = P − v₁:
  AED (−1,5,4)·(1,1,1) = 8;  CDE (1,5,4)·(−1,1,1) = 8;  ABE (−1,5,4)·(1,1,−1) = 0;
  BCE (0,5,5)·(−1,1,−1) = 0;  ADCB (−1,5,4)·(0,−2,0) = −10.
So by V·N ≥ 0: visible AED, CDE, ABE, BCE (ABE and BCE edge-on), hidden ADCB;
by the strict test V·N > 0: visible AED, CDE, hidden ABE, BCE, ADCB.
"""

from __future__ import annotations

import pytest

from solver.grading import Grader
from support import make_problem

GIVEN = {"points": {"A": [1, 0, 0], "B": [0, 0, -1], "C": [-1, 0, 0], "D": [0, 0, 1], "E": [0, 1, 0]},
         "faces": ["AED", "CDE", "ABE", "BCE", "ADCB"], "eye": [0, 5, 4]}
OPEN = make_problem(GIVEN, topic="backface")
SLIDES = make_problem(GIVEN, {"edge_on": "edge_on"}, topic="backface")
STRICT = make_problem(GIVEN, {"edge_on": "hidden"}, topic="backface")


@pytest.mark.parametrize("part, answer, score", [
    ("visible", "AED, CDE, ABE, BCE", 1.0),        # the slides' V·N ≥ 0
    ("visible", "AED, CDE", 1.0),                  # the strict test
    ("visible", "mặt AED, CDE, ABE, BCE", 1.0),
    # sets score as Moodle's multiple response (issue 17): +1/n per right face, −1/m per wrong one
    ("visible", "AED, CDE, ADCB", 2 / 3),          # strict reading: 2/2 − 1/3 (ADCB extra); slides': < 0
    ("hidden", "ADCB", 1.0),
    ("hidden", "ABE, BCE, ADCB", 1.0),
    ("hidden", "BCE, ADCB", 3 / 4),                # slides': 1 − 1/4 (BCE extra); strict: 2/3 (ABE missing)
    ("faces.ABE.status", "nhìn thấy", 1.0),
    ("faces.ABE.status", "khuất", 1.0),
    ("faces.ABE.status", "theo cạnh", 1.0),
    ("faces.AED.status", "khuất", 0.0),            # V·N = 8 > 0 in both readings
    ("edge_on", "ABE, BCE", 1.0),
])
def test_both_readings_accepted_when_the_problem_is_silent(part, answer, score):
    r = Grader("en").grade_part(OPEN, part, answer)
    assert r.score == pytest.approx(score, abs=0.01), r
    if score == 1.0 and part != "edge_on":
        assert "edge-on" in r.feedback                 # says what edge-on means


def test_the_issue_example_is_not_a_misconception():
    r = Grader("en").grade_part(OPEN, "visible", "AED, CDE, ABE, BCE")
    assert r.verdict == "correct" and "P's coordinates" not in r.feedback


@pytest.mark.parametrize("problem, answer, verdict", [
    (SLIDES, "AED, CDE, ABE, BCE", "correct"),
    (SLIDES, "AED, CDE", "partial"),
    (STRICT, "AED, CDE", "correct"),
    (STRICT, "AED, CDE, ABE, BCE", "partial"),
])
def test_a_fixed_convention_decides(problem, answer, verdict):
    assert Grader("en").grade_part(problem, "visible", answer).verdict == verdict


def test_vietnamese_feedback_explains_edge_on():
    r = Grader("vi").grade_part(OPEN, "faces.BCE.status", "khuất")
    assert r.verdict == "correct" and "song song với tia nhìn" in r.feedback and "edge" not in r.feedback
