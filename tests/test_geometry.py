"""Vectors and planes (solver/geometry.py) and error-bounded floats (solver/arith.py).

Expected values are hand computations (comment per case), built directly as sympy
numbers or Python Fractions.
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from solver import DegenerateGeometry
from solver import geometry as g
from solver.arith import BoundedFloat, Uncertain

R = sp.Rational
I = sp.Integer
s2, s3 = sp.sqrt(2), sp.sqrt(3)


def ints(*xs):
    return tuple(I(x) for x in xs)


def same_vec(got, expected):
    assert len(got) == len(expected)
    for a, b in zip(got, expected):
        assert a == b or sp.simplify(a - b) == 0, (got, expected)


# --------------------------------------------------------------------------- dot
DOT = [
    (ints(1, 2, 3), ints(4, -5, 6), I(12)),          # 4 - 10 + 18
    (ints(1, 0, 0), ints(0, 1, 0), I(0)),            # perpendicular axes
    (ints(3, 4), ints(4, 3), I(24)),                 # 2D: 12 + 12
    ((s2, I(1), I(0)), (I(1), s2, I(0)), 2 * s2),    # √2 + √2
    ((R(1, 2), R(1, 3), I(0)), ints(6, 6, 5), I(5)),  # 3 + 2 + 0
]


@pytest.mark.parametrize("a, b, expected", DOT)
def test_dot_exact(a, b, expected):
    got = g.dot(a, b)
    assert got == expected or sp.simplify(got - expected) == 0


def test_dot_float():
    assert g.dot((1.5, 2.0, -1.0), (2.0, 0.25, 4.0)) == pytest.approx(3.0 + 0.5 - 4.0)   # -0.5


# --------------------------------------------------------------------------- cross
# a × b = (|ay az; by bz|, -|ax az; bx bz|, |ax ay; bx by|)
CROSS = [
    (ints(1, 0, 0), ints(0, 1, 0), ints(0, 0, 1)),       # i × j = k
    (ints(0, 1, 0), ints(0, 0, 1), ints(1, 0, 0)),       # j × k = i
    (ints(0, 0, 1), ints(1, 0, 0), ints(0, 1, 0)),       # k × i = j
    (ints(0, 1, 0), ints(1, 0, 0), ints(0, 0, -1)),      # j × i = -k
    # (2·6 - 3·5, -(1·6 - 3·4), 1·5 - 2·4) = (-3, 6, -3)
    (ints(1, 2, 3), ints(4, 5, 6), ints(-3, 6, -3)),
    # (-3·2 - 1·9, -(3·2 - 1·4), 3·9 - (-3)·4) = (-15, -2, 39)
    (ints(3, -3, 1), ints(4, 9, 2), ints(-15, -2, 39)),
    # seed AED: AE × AD = (-1,1,0) × (-1,0,1) = (1·1 - 0·0, -((-1)·1 - 0·(-1)), (-1)·0 - 1·(-1)) = (1, 1, 1)
    (ints(-1, 1, 0), ints(-1, 0, 1), ints(1, 1, 1)),
    # (1·0 - 0·√2, -(√2·0 - 0·1), √2·√2 - 1·1) = (0, 0, 1)
    ((s2, I(1), I(0)), (I(1), s2, I(0)), ints(0, 0, 1)),
    # (1/3·1 - 0·0, -(1/2·1 - 0·0), 1/2·0 - 1/3·0) = (1/3, -1/2, 0)
    ((R(1, 2), R(1, 3), I(0)), ints(0, 0, 1), (R(1, 3), R(-1, 2), I(0))),
    # parallel vectors: zero
    (ints(1, 2, 3), ints(-2, -4, -6), ints(0, 0, 0)),
]


@pytest.mark.parametrize("a, b, expected", CROSS)
def test_cross_exact(a, b, expected):
    same_vec(g.cross(a, b), expected)
    # anti-commutative, and perpendicular to both factors
    same_vec(g.cross(b, a), tuple(-c for c in expected))
    assert sp.simplify(g.dot(g.cross(a, b), a)) == 0
    assert sp.simplify(g.dot(g.cross(a, b), b)) == 0


def test_cross_float():
    # (2·6 - 3·5, -(1·6 - 3·4), 1·5 - 2·4) = (-3, 6, -3)
    assert g.cross((1.0, 2.0, 3.0), (4.0, 5.0, 6.0)) == (-3.0, 6.0, -3.0)
    # (0.5·0 - 0·0.25, -(0·0 - 0·4), 0·0.25 - 0.5·4) = (0, 0, -2)
    assert g.cross((0.0, 0.5, 0.0), (4.0, 0.25, 0.0)) == (0.0, 0.0, -2.0)


# --------------------------------------------------------------------------- norm, normalize
NORM = [
    (ints(3, 4, 12), I(13)),               # 9 + 16 + 144 = 169
    (ints(1, 1, 1), s3),
    (ints(1, 2), sp.sqrt(5)),              # 2D
    (ints(0, 0, 0), I(0)),
    ((R(1, 2), R(1, 4), I(0)), sp.sqrt(5) / 4),   # 1/4 + 1/16 = 5/16
    ((s2, I(1), I(0)), s3),                # 2 + 1
]


@pytest.mark.parametrize("v, expected", NORM)
def test_norm_exact(v, expected):
    got = g.norm(v)
    assert got == expected or sp.simplify(got - expected) == 0


def test_norm_float():
    assert g.norm((3.0, 4.0)) == 5.0
    assert g.norm((1.0, 2.0, 2.0)) == 3.0


NORMALIZE = [
    (ints(0, 3, 4), (I(0), R(3, 5), R(4, 5))),        # |v| = 5
    (ints(1, 1, 1), (s3 / 3, s3 / 3, s3 / 3)),        # 1/√3 = √3/3
    (ints(2, 0, 0), ints(1, 0, 0)),
    (ints(-1, 1), (-s2 / 2, s2 / 2)),                 # 2D
]


@pytest.mark.parametrize("v, expected", NORMALIZE)
def test_normalize_exact(v, expected):
    got = g.normalize(v)
    same_vec(got, expected)
    assert sp.simplify(g.dot(got, got) - 1) == 0


def test_normalize_float():
    got = g.normalize((0.0, 3.0, 4.0))
    assert got == pytest.approx((0.0, 0.6, 0.8))


@pytest.mark.parametrize("v", [
    ints(0, 0, 0), ints(0, 0), (0.0, 0.0, 0.0),
    (s2 * s3 - sp.sqrt(6), I(0), I(0)),          # √2·√3 - √6 = 0: exactly zero, not structurally
    ((1 + s2) ** 2 - 3 - 2 * s2, I(0), I(0)),     # (1+√2)² = 3 + 2√2
])
def test_normalize_zero_vector_raises(v):
    with pytest.raises(DegenerateGeometry) as info:
        g.normalize(v)
    assert info.value.code == "zero_vector"
    assert "zero vector" in info.value.reason


# --------------------------------------------------------------------------- planes, centroid
PLANES = [
    # N = (0,1,0)-(1,0,0) × (0,0,1)-(1,0,0) = (-1,1,0) × (-1,0,1) = (1,1,1); D = -(1·1) = -1
    (ints(1, 0, 0), ints(0, 1, 0), ints(0, 0, 1), ints(1, 1, 1, -1)),
    # (1,0,0) × (0,1,0) = (0,0,1); D = -(1·2) = -2: the plane z = 2
    (ints(0, 0, 2), ints(1, 0, 2), ints(0, 1, 2), ints(0, 0, 1, -2)),
    # reversed order flips N: (0,1,0) × (1,0,0) = (0,0,-1); D = +2
    (ints(0, 0, 2), ints(0, 1, 2), ints(1, 0, 2), ints(0, 0, -1, 2)),
    # (1/2,0,0) × (0,1/2,0) = (0,0,1/4); D = -(1/4·1) = -1/4
    (ints(0, 0, 1), (R(1, 2), I(0), I(1)), (I(0), R(1, 2), I(1)), (I(0), I(0), R(1, 4), R(-1, 4))),
]


@pytest.mark.parametrize("p1, p2, p3, expected", PLANES)
def test_plane_through_exact(p1, p2, p3, expected):
    plane = g.plane_through(p1, p2, p3)
    same_vec(plane, expected)
    for p in (p1, p2, p3):
        assert g.plane_value(plane, p) == 0


def test_plane_through_float():
    # same as the first exact row
    assert g.plane_through((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)) == (1.0, 1.0, 1.0, -1.0)


def test_plane_value_sign():
    # x + y + z - 1 at (1,1,1) is 2, at the origin -1
    plane = ints(1, 1, 1, -1)
    assert g.plane_value(plane, ints(1, 1, 1)) == 2
    assert g.plane_value(plane, ints(0, 0, 0)) == -1


@pytest.mark.parametrize("pts", [
    (ints(0, 0, 0), ints(1, 1, 1), ints(2, 2, 2)),
    (ints(1, 0, 0), ints(-1, 0, 0), ints(3, 0, 0)),
    (ints(1, 2, 3), ints(1, 2, 3), ints(4, 5, 6)),       # repeated point
])
def test_plane_through_collinear_raises(pts):
    with pytest.raises(DegenerateGeometry) as info:
        g.plane_through(*pts)
    assert info.value.code == "collinear"


CENTROIDS = [
    # (0+2+0+0)/4 = 1/2 on each axis
    ([ints(0, 0, 0), ints(2, 0, 0), ints(0, 2, 0), ints(0, 0, 2)], (R(1, 2), R(1, 2), R(1, 2))),
    # the seed pyramid A..E: x (1+0-1+0+0)/5 = 0, y 1/5, z (0-1+0+1+0)/5 = 0
    ([ints(1, 0, 0), ints(0, 0, -1), ints(-1, 0, 0), ints(0, 0, 1), ints(0, 1, 0)], (I(0), R(1, 5), I(0))),
    # a triangle with a radical: ((√2+1+0)/3, (0+0+3)/3)
    ([(s2, I(0)), (I(1), I(0)), (I(0), I(3))], ((s2 + 1) / 3, I(1))),
]


@pytest.mark.parametrize("pts, expected", CENTROIDS)
def test_centroid_exact(pts, expected):
    same_vec(g.centroid(pts), expected)


def test_centroid_float():
    assert g.centroid([(0.0, 0.0), (3.0, 0.0), (0.0, 3.0)]) == (1.0, 1.0)


def test_face_normal_and_first_noncollinear():
    A, M, C, D = ints(1, 0, 0), ints(0, 0, 0), ints(-1, 0, 0), ints(0, 0, 1)
    # (0,0,1)-(1,0,0) = (-1,0,1); (-1,0,0)-(1,0,0) = (-2,0,0); (-1,0,1) × (-2,0,0) = (0, -2, 0)
    same_vec(g.face_normal(A, D, C), ints(0, -2, 0))
    # A, M, C are collinear: the first spanning triple is (A, M, D)
    assert g.first_noncollinear([A, M, C, D]) == (0, 1, 3)
    assert g.first_noncollinear([A, M, C]) is None
    assert g.first_noncollinear([A, A, C, D]) == (0, 2, 3)


def test_geometry_on_bounded_floats():
    # the same functions run on BoundedFloats: i × j = k with no error
    i = tuple(BoundedFloat.of(c) for c in ints(1, 0, 0))
    j = tuple(BoundedFloat.of(c) for c in ints(0, 1, 0))
    k = g.cross(i, j)
    assert [c.v for c in k] == [0.0, 0.0, 1.0] and all(c.e == 0 for c in k)
    n = g.norm(tuple(BoundedFloat.of(c) for c in ints(3, 4, 12)))
    assert n.v == 13.0 and n.e < 1e-12


# --------------------------------------------------------------------------- BoundedFloat
def F(x) -> Fraction:
    return Fraction(x)


def sound(bf: BoundedFloat, exact: Fraction) -> bool:
    assert not math.isnan(bf.e)
    return abs(Fraction(bf.v) - exact) <= Fraction(bf.e) if math.isfinite(bf.e) else True


_rationals = st.one_of(
    st.integers(-2**70, 2**70).map(Fraction),
    st.tuples(st.integers(-2**62, 2**62), st.integers(1, 2**40)).map(lambda t: Fraction(*t)),
    st.tuples(st.integers(-1000, 1000), st.integers(1, 1000)).map(lambda t: Fraction(*t)),
    st.sampled_from([Fraction(1, 3), Fraction(1, 5), Fraction(1, 10), Fraction(2**60 + 1),
                     Fraction(1, 10**20), Fraction(-7, 3), Fraction(0), Fraction(1, 2**60)]),
)


def _leaf(q: Fraction):
    return BoundedFloat.of(sp.Rational(q.numerator, q.denominator)), q


_OPS = ("+", "-", "*", "/")


def _apply(op, x, y):
    (bx, qx), (by, qy) = x, y
    if op == "+":
        return bx + by, qx + qy
    if op == "-":
        return bx - by, qx - qy
    if op == "*":
        return bx * by, qx * qy
    if qy == 0:
        return None
    try:
        return bx / by, qx / qy
    except Uncertain:
        return None


_exprs = st.recursive(
    _rationals.map(lambda q: ("leaf", q)),
    lambda kids: st.tuples(st.sampled_from(_OPS), kids, kids),
    max_leaves=8,
)


def _eval(tree, check):
    if tree[0] == "leaf":
        node = _leaf(tree[1])
    else:
        op, left, right = tree
        x, y = _eval(left, check), _eval(right, check)
        if x is None or y is None:
            return None
        node = _apply(op, x, y)
        if node is None:
            return None
    bf, q = node
    if not math.isfinite(bf.v) or abs(q) > 2**900:
        return None          # overflow is outside what these tests cover
    check(bf, q)
    return node


def _exact_operands_quotient(tree) -> bool:
    """A quotient of two error-free operands somewhere in the tree (the known bug's branch)."""
    if tree[0] == "leaf":
        return False
    op, left, right = tree
    if op == "/":
        x, y = _eval(left, lambda *a: None), _eval(right, lambda *a: None)
        if x is not None and y is not None and x[0].e == 0 and y[0].e == 0:
            return True
    return _exact_operands_quotient(left) or _exact_operands_quotient(right)


def _check_sound(bf, q):
    assert sound(bf, q), f"{bf!r} vs exact {q} (error {abs(Fraction(bf.v) - q)})"


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_exprs)
def test_bounded_float_bound_is_sound(tree):
    """|float value - exact| <= e at every node of a random + - * / expression
    (quotients of two error-free operands are tested below: a known bug)."""
    assume(not _exact_operands_quotient(tree))
    _eval(tree, _check_sound)


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_exprs)
@example(("/", ("leaf", Fraction(1)), ("leaf", Fraction(3))))     # 1/3: always reproduces
def test_bounded_float_bound_is_sound_with_exact_quotients(tree):
    _eval(tree, _check_sound)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_exprs)
def test_bounded_float_sqrt_is_sound(tree):
    """(v - e)² <= exact <= (v + e)² for √ of positive results."""
    def check(bf, q):
        if q <= 0:
            return
        try:
            r = bf.sqrt()
        except Uncertain:
            assert Fraction(bf.v) <= 2 * Fraction(bf.e) or q <= 3 * Fraction(bf.e)
            return
        lo, hi = Fraction(r.v) - Fraction(r.e), Fraction(r.v) + Fraction(r.e)
        assert (max(lo, Fraction(0))) ** 2 <= q <= hi ** 2, f"sqrt({bf!r}) = {r!r}, exact² {q}"
    _eval(tree, check)


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_exprs, _exprs)
def test_comparisons_uncertain_only_when_close(t1, t2):
    """A decided comparison equals the exact one; Uncertain only within 3e of each other."""
    x, y = _eval(t1, lambda *a: None), _eval(t2, lambda *a: None)
    assume(x is not None and y is not None)
    (bx, qx), (by, qy) = x, y
    d = bx - by
    assume(math.isfinite(d.v) and math.isfinite(d.e))
    for name, op, exact in (("<", lambda a, b: a < b, qx < qy), ("<=", lambda a, b: a <= b, qx <= qy),
                            (">", lambda a, b: a > b, qx > qy), (">=", lambda a, b: a >= b, qx >= qy),
                            ("==", lambda a, b: a == b, qx == qy), ("!=", lambda a, b: a != b, qx != qy)):
        try:
            got = op(bx, by)
        except Uncertain:
            assert abs(qx - qy) <= Fraction(3.001) * Fraction(d.e), (name, bx, by, qx, qy)
            continue
        assert got == exact, f"{bx!r} {name} {by!r}: got {got}, exact {exact} ({qx} vs {qy})"


def test_comparisons_deterministic():
    third = BoundedFloat.of(sp.Rational(1, 3))
    half = BoundedFloat.of(sp.Rational(1, 2))
    assert third < half and half > third and third != half       # far apart: decided
    with pytest.raises(Uncertain):
        (third * 3) == 1          # exactly equal but inexact floats: too close to call
    big = BoundedFloat.of(sp.Integer(2**60 + 1))
    with pytest.raises(Uncertain):
        (big - BoundedFloat.of(sp.Integer(2**60))) > 0             # 1 is lost in rounding
    assert BoundedFloat.of(sp.Integer(2**60 + 1)).e > 0            # beyond 2^53: not exact
    assert BoundedFloat.of(sp.Integer(0)) == 0


_small_ints = st.integers(-(2**26), 2**26)
_int_exprs = st.recursive(
    _small_ints.map(lambda n: ("leaf", n)),
    lambda kids: st.tuples(st.sampled_from(("+", "-", "*")), kids, kids),
    max_leaves=8,
)


def _int_eval(tree):
    if tree[0] == "leaf":
        n = tree[1]
        return BoundedFloat.of(sp.Integer(n)), n
    op, left, right = tree
    x, y = _int_eval(left), _int_eval(right)
    if x is None or y is None:
        return None
    (bx, nx), (by, ny) = x, y
    b, n = {"+": (bx + by, nx + ny), "-": (bx - by, nx - ny), "*": (bx * by, nx * ny)}[op]
    if abs(n) >= 2**53:
        return None
    assert b.e == 0.0 and b.v == n, f"{b!r} for exact integer {n}"
    return b, n


@settings(max_examples=500, deadline=None)
@given(_int_exprs)
def test_exact_integer_arithmetic_below_2_53_has_no_error(tree):
    _int_eval(tree)


def test_exact_integer_arithmetic_with_python_ints():
    # mixed with plain ints (lifted): 3·(2^52 - 1) is too big, but 2^52 - 1 + 0 stays exact
    x = BoundedFloat.of(sp.Integer(2**52 - 1))
    assert (x + 0).e == 0 and (x + 0).v == 2**52 - 1
    assert (x * 1).e == 0
    assert (BoundedFloat.of(sp.Integer(12345)) * 6789).e == 0      # 83810205 < 2^53


def test_inexact_quotient_has_an_error_bound():
    # 1/3 is not a binary float, so the quotient of exact 1.0 by 3.0 cannot carry e == 0
    q = BoundedFloat.of(sp.Integer(1)) / BoundedFloat.of(sp.Integer(3))
    assert sound(q, Fraction(1, 3))
    # and it must not be declared equal to the float 0.3333333333333333 (a different rational)
    with pytest.raises(Uncertain):
        q == BoundedFloat(0.3333333333333333, 0.0)


def test_underflowing_product_is_not_exactly_zero():
    # 1e-200 · 3e-200 = 3e-400 ≠ 0, below the smallest subnormal: the float is 0.0, so e must be > 0
    x, y = BoundedFloat(1e-200, 0.0), BoundedFloat(3e-200, 0.0)
    p = x * y
    assert sound(p, Fraction(1e-200) * Fraction(3e-200))
    with pytest.raises(Uncertain):
        p == 0


@pytest.mark.parametrize("x, angle", [(1.0, 0.0), (-1.0, math.pi)])
def test_float_acos_bound_at_plus_minus_one(x, angle):
    # arccos(1) = 0 and arccos(−1) = π: the input is exact, so the bound is finite (rounding of π only)
    from solver.arith import Float
    r = Float.acos(BoundedFloat(x, 0.0))
    assert r.v == angle and math.isfinite(r.e) and r.e <= 1e-15
