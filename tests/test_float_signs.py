"""No value the float path shows has a sign the exact value does not have.

A float value whose error bound contains 0 (V·N = −1e-17 ± 1e-15) is taken from the exact
run, as a decision too close to call is; an exact 0 stays an exact 0 (0 / x, exact sums);
an exact value that underflows is not claimed to be an exact 0; and an angle between nearly
parallel vectors is positive (sympy's evalf of acos rounds its argument to 1 first).
Expected values are worked out by hand, not read from the code under test.
"""

from __future__ import annotations

import math
import sys
from fractions import Fraction as Fr
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st

from solver import parse_problem, solve
from solver.arith import BoundedFloat, loose
from solver.numeric import to_float

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.study import topics as study  # noqa: E402


def _covers(b: BoundedFloat, exact: Fr) -> bool:
    return abs(Fr(b.v) - exact) <= Fr(b.e)


finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e300, max_value=1e300)


@settings(max_examples=300, deadline=None)
@given(finite, finite)
@example(0.1, 0.2)                  # 0.30000000000000004: inexact, the bound covers it
@example(0.25, 0.5)                 # 0.75: exact, bound 0
@example(2.0 ** 60, 1.0)            # 2^60 + 1 rounds: a bound, though both are integers
@example(5e-324, 5e-324)            # subnormals add exactly
def test_a_sum_and_difference_of_exact_floats_are_covered_and_exact_when_they_can_be(a, b):
    for got, want in ((BoundedFloat(a, 0.0) + BoundedFloat(b, 0.0), Fr(a) + Fr(b)),
                      (BoundedFloat(a, 0.0) - BoundedFloat(b, 0.0), Fr(a) - Fr(b))):
        assert _covers(got, want)
        assert (got.e == 0.0) == (Fr(got.v) == want)     # bound 0 exactly when the float is exact


def test_exact_sums_keep_a_zero_bound():
    assert (BoundedFloat(0.25, 0.0) + BoundedFloat(0.5, 0.0)).e == 0.0
    assert (BoundedFloat(3.0, 0.0) - BoundedFloat(3.0, 0.0)).e == 0.0
    assert (BoundedFloat(0.1, 0.0) + BoundedFloat(0.2, 0.0)).e > 0.0


def test_zero_over_a_nonzero_is_an_exact_zero():
    q = BoundedFloat(0.0, 0.0) / BoundedFloat(3.0, 1e-16)
    assert (q.v, q.e) == (0.0, 0.0)
    assert not loose(q)


def test_an_underflowing_exact_value_is_not_an_exact_zero():
    # 14·10^-360 is below the smallest double (about 4.9·10^-324): the float is 0, its sign unknown
    b = BoundedFloat.of(sp.Rational(14, 10 ** 360))
    assert b.v == 0.0 and b.e > 0.0
    assert loose(b)
    tiny = BoundedFloat.of(sp.sqrt(2) / sp.Integer(10) ** 400)
    assert tiny.v == 0.0 and tiny.e > 0.0
    zero = sp.sqrt(2) + sp.sqrt(3) - sp.sqrt(5 + 2 * sp.sqrt(6))     # 0 in disguise: exact 0
    assert (BoundedFloat.of(zero).v, BoundedFloat.of(zero).e) == (0.0, 0.0)


def test_a_value_whose_bound_contains_zero_is_loose():
    assert loose(BoundedFloat(-1e-17, 1e-15))
    assert loose(BoundedFloat(0.0, 1e-300))
    assert not loose(BoundedFloat(0.0, 0.0))
    assert not loose(BoundedFloat(1e-10, 1e-20))


def test_the_angle_near_one_is_positive():
    # acos(1 − δ) = √(2δ)·(1 + δ/12 + …). c = 13799999999999986·√q / q, q = 190439999999999613600000000001081
    # (two nearly parallel vectors of the study): c² = 13799999999999986² / q, so
    # 1 − c² = (q − 13799999999999986²) / q = 885 / q, δ = (1 − c²) / (1 + c) = 2.3235664776…·10^-30
    # and θ = √(2δ) = 2.155721…·10^-15 (sympy's own evalf gives 0)
    q = 190439999999999613600000000001081
    k = 13799999999999986
    c = k * sp.sqrt(q) / q
    delta = Fr(q - k * k, q) / 2               # (1 − c²)/(1 + c) with 1 + c = 2 to 10^-30
    assert to_float(sp.acos(c)) == pytest.approx(math.sqrt(2 * delta), rel=1e-12, abs=0)
    # and ordinary values stay: the tetrahedral angles acos(±1/3) = 70.528779…°, 109.471220…°
    assert to_float(sp.acos(sp.Rational(1, 3))) == pytest.approx(1.2309594173407747, rel=1e-15)
    assert to_float(sp.acos(sp.Rational(-1, 3))) == pytest.approx(1.9106332362490186, rel=1e-15)


def test_nearly_parallel_vectors_have_a_positive_angle_in_floats():
    # b = 3a + (0, 0, ε), ε = 1e-13: a × b = (2ε, −ε, 0), so sin θ = ε√5 / (√14 · 3√14) and
    # θ = 1e-13 · √5 / 42 rad = 3.0504e-13° (not 0: the vectors are not parallel)
    text = """
id = "t"
topic = "vectors"
title = { vi = "t", en = "t" }
[given]
a = [1, 2, 3]
b = [3, 6, "9.0000000000001"]
"""
    p = parse_problem(text)
    for s in (solve(p), solve(p, exact=False)):
        assert to_float(s.value("angle_deg")) == pytest.approx(3.0504e-13, rel=1e-4, abs=0)


@pytest.mark.parametrize("topic", study.TOPICS, ids=lambda t: t.name)
@pytest.mark.parametrize("kind", ["typical", "adversarial"])
def test_no_shown_float_value_has_the_wrong_sign_on_the_studys_batches(topic, kind):
    n = 4 if topic.name == "phong" else 12          # Phong's exact run costs ~0.1 s a problem
    givens, labels, problems = study.batch(topic, kind, n, seed=7)
    exact = [study.solver_answers(solve(p).steps, topic) for p in problems]
    bounded = [study.solver_answers(solve(p, exact=False).steps, topic) for p in problems]
    s = study.score(topic, givens, labels, exact, bounded)
    assert s["sign_flips"] == 0
    assert s["wrong_decisions"] == 0
