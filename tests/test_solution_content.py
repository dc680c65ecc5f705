"""The content of worked solutions (issue 8): exact forms a person can read, each quantity
shown once, the key reasoning of each topic, the lecture's notation and Vietnamese wording.

Every expected value here is worked out by hand from the problem data (comments show how).
"""

import sympy as sp
from hypothesis import given, settings, strategies as st

from solver import expr
from solver.report import format as fmt

r2, r3 = sp.sqrt(2), sp.sqrt(3)


# --- exact forms (solver/report/format.py) ---------------------------------------------

def test_phong_quad_intensity_splits_its_rational_part():
    # I = 1/5 + 304√5866/2933, and √5866/2933 = 2/√5866 since 5866 = 2·2933: 1/5 + 608/√5866
    I = (1520 * sp.sqrt(5866) + 2933) / 14665
    assert fmt.exact(I, "vi") == "0,2 + 608/√5866"
    assert fmt.exact(I, "en") == "0.2 + 608/√5866"


def test_negative_quotient_keeps_the_sum_in_lecture_order():
    assert fmt.exact(-(7 + r2) / 9, "en") == "−(7 + √2)/9"
    assert fmt.exact((7 + r2) / 9, "vi") == "(7 + √2)/9"
    assert fmt.exact(r2 - 7, "en") == "√2 − 7"


def test_minus_sign_is_u2212_in_human_text_and_ascii_in_json():
    assert fmt.exact(sp.Rational(-3, 5), "en") == "−3/5"
    assert fmt.approx(sp.Rational(-3, 5), "vi") == "−0,6"
    assert fmt.exact((1, 0, -1), "vi") == "(1; 0; −1)"
    leaf = fmt.json_leaf(-(7 + r2) / 9)
    assert "−" not in leaf["exact"] and sp.sympify(leaf["exact"]) == -(7 + r2) / 9


def test_vector_common_factor_taken_out():
    # n_M = N_M/|N_M| with N_M = (9, 3, 76)/80: |(9, 3, 76)| = √(81 + 9 + 5776) = √5866
    n_M = tuple(c / sp.sqrt(5866) for c in (9, 3, 76))
    assert fmt.exact(n_M, "vi") == "(9; 3; 76)/√5866"
    assert fmt.exact((r3 / 3, r3 / 3, r3 / 3), "en") == "(1, 1, 1)/√3"
    # ℓ = (√2, 3, 4), |ℓ| = √27 = 3√3
    assert fmt.exact(tuple(c / (3 * r3) for c in (r2, 3, 4)), "en") == "(√2, 3, 4)/(3√3)"
    # nothing to take out: printed as it is
    assert fmt.exact((sp.Rational(1, 2), 0, 0), "vi") == "(1/2; 0; 0)"


def test_angle_in_degrees_by_its_arccos():
    # cos θ = 4/9: θ = arccos(4/9) = 63.6122…°
    theta = 180 * sp.acos(sp.Rational(4, 9)) / sp.pi
    assert fmt.exact(theta, "vi") == "arccos(4/9)"
    assert fmt.approx(theta, "vi") == "63,61°"
    assert fmt.json_leaf(theta)["exact"] == "180*acos(4/9)/pi"


def test_coefficient_of_a_root_without_a_dot():
    assert fmt.exact(3 * r3, "en") == "3√3"
    assert fmt.exact(4 * r3 / 9, "en") == "4√3/9"


_small = st.integers(-12, 12)
_root = st.sampled_from([1, 2, 3, 5, 6, 7, 10, 5866])


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(_small, st.integers(1, 30), _root), min_size=1, max_size=3))
def test_printed_exact_form_reads_back_as_the_same_number(terms):
    """Whatever form the printer picks, the safe parser reads it back to the same value."""
    x = sum((sp.Rational(p, q) * sp.sqrt(k) for p, q, k in terms), sp.Integer(0))
    for lang in ("en",):
        text = fmt.exact(x, lang)
        assert sp.simplify(expr.parse(text) - x) == 0, text
