"""Issue 9, credit a teacher would sign: more correct digits never score less; the exam's
rounding (2 decimals or 3 significant figures, rounded or truncated) is right by default."""

from __future__ import annotations

import math
from decimal import ROUND_DOWN, Decimal

from hypothesis import example, given, settings, strategies as st

from solver.grading import answers as A
from solver.grading import compare as C

TOL = C.Tolerance()


def _score(text: str, expected: float) -> float:
    return C.number(A.number(text), expected, TOL)[0]


def _rounded(x: float, d: int) -> str:
    return f"{x:.{d}f}"


def _truncated(x: float, d: int) -> str:
    """Truncate the number as a student reads it, its shortest decimal text: 1.15 to 2 decimals
    is 1.15 (truncating the float, 1.149999…, would give 1.14, rightly wrong)."""
    q = Decimal(repr(x)).quantize(Decimal(1).scaleb(-d), rounding=ROUND_DOWN)
    return f"{q:.{d}f}"


@settings(max_examples=300, deadline=None)
@given(st.floats(min_value=0.05, max_value=500, allow_nan=False), st.integers(0, 5))
@example(1.15, 1)        # found by hypothesis on a fresh clone (issue 19): the test's truncation was wrong
def test_more_digits_never_score_less(x, d):
    for cut in (_rounded, _truncated):
        assert _score(cut(x, d + 1), x) >= _score(cut(x, d), x), (cut.__name__, x, d)


@settings(max_examples=300, deadline=None)
@given(st.floats(min_value=0.1, max_value=1000, allow_nan=False))
def test_two_decimals_is_the_exam_rounding(x):
    assert _score(_rounded(x, 2), x) == 1.0
    assert _score(_truncated(x, 2), x) == 1.0


def test_the_issue_cases():
    e = (7 + math.sqrt(2)) / 4          # 2.1035533…
    assert _score("2.103", e) == 1.0     # truncated to 3 decimals (today 0)
    assert _score("2.10", e) == 1.0      # rounded to 2 decimals
    assert _score("2.1", e) == 0.75      # one decimal: one step too coarse, partial (issue 17: 0.75)
    assert C.number(A.number("2.1"), e, TOL)[1] == "too_few_digits"
    assert _score("2.11", e) == 0.5      # issue 17: the last digit one off the rounding 2,10: a slip, 0.5
    # configurable per problem: 3 decimals demanded
    strict = C.Tolerance(decimals=3, sig_figs=4)
    assert C.number(A.number("2.10"), e, strict)[0] == 0.75


def test_one_unit_below_an_exact_value_is_no_truncation():
    """23/4 = 5,75 truncated to 2 decimals is 5,75 itself, so 5,74 is wrong; 377/100 = 3,77 gives
    no credit to 3,76, nor 3/4 to 0,74, nor 15/2 to 7,4 (found by a teacher's read of the sheets:
    they once scored 1, 1, 1 and 0,5). Truncations that are truncations still count: 5,7 for
    5,75 is one digit short (partial), 2,10 for (7 + √2)/4 ≈ 2,1036 is right."""
    assert _score("5,74", 5.75) == 0.0
    assert _score("3,76", 3.77) == 0.0
    assert _score("0,74", 0.75) == 0.0
    assert _score("7,4", 7.5) == 0.0
    assert _score("5,7", 5.75) == TOL.coarse
    assert _score("2,10", (7 + math.sqrt(2)) / 4) == 1.0
