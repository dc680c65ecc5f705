"""Vectors and planes, written once for exact (sympy) and float numbers alike.

A vector is a tuple of numbers. Every function uses only + - * / and
:func:`sqrt`, so it works on sympy numbers, on Python floats and on the
error-bounded floats of :mod:`solver.arith`.

>>> cross((1, 0, 0), (0, 1, 0))
(0, 0, 1)
>>> import sympy as sp
>>> normalize((sp.Integer(1), sp.Integer(1), sp.Integer(1)))
(sqrt(3)/3, sqrt(3)/3, sqrt(3)/3)
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Sequence

import sympy as sp

from .arith import Uncertain
from .errors import DegenerateGeometry
from .numeric import is_zero_exact

Vec = tuple


def sqrt(x):
    """Square root in the number's own kind: exact for sympy, float for floats."""
    if isinstance(x, float):
        return math.sqrt(x)
    if isinstance(x, sp.Basic):
        return sp.sqrt(x)
    return x.sqrt()  # error-bounded float (solver.arith.BoundedFloat)


def is_zero(x) -> bool:
    """x == 0, deciding exactly for sympy numbers with radicals (structural == is not enough)."""
    if isinstance(x, sp.Basic) and not x.is_Rational:
        return _sympy_is_zero(x)
    return x == 0


@lru_cache(maxsize=4096)
def _sympy_is_zero(x: sp.Basic) -> bool:
    """Cheap answers first (a strict evaluation, assumptions); simplification only for a
    value that looks like 0. Cached: re-runs of one problem meet the same expressions again."""
    return is_zero_exact(x)


def is_zero_vector(v: Sequence) -> bool:
    """All components zero. One component surely nonzero settles it, even when another is
    too close to zero for a float to tell (that would only force an exact re-run)."""
    undecided = False
    for c in v:
        try:
            if not is_zero(c):
                return False
        except Uncertain:
            undecided = True
    if undecided:
        raise Uncertain("a vector too close to zero to tell in floats")
    return True


def add(a: Sequence, b: Sequence) -> Vec:
    return tuple(x + y for x, y in zip(a, b))


def sub(a: Sequence, b: Sequence) -> Vec:
    return tuple(x - y for x, y in zip(a, b))


def scale(k, v: Sequence) -> Vec:
    return tuple(k * x for x in v)


def dot(a: Sequence, b: Sequence):
    """a · b = Σ a_i b_i (for exact values with sin² + cos² taken as 1: :func:`_pythagoras`)."""
    s = products_sum(a, b)
    return _pythagoras(s) if isinstance(s, sp.Add) else s


def products_sum(a: Sequence, b: Sequence):
    """Σ a_i b_i as written: the dot product that the renderer's kernels compile (numba),
    which know no sympy."""
    s = a[0] * b[0]
    for x, y in zip(a[1:], b[1:]):
        s = s + x * y
    return s


def _pythagoras(s: sp.Add) -> sp.Expr:
    """k sin²(t) + k cos²(t) → k in a sum: a direction given as (sind(a), cosd(a)) then has
    length 1 exactly, and a grazing light's (R · V)²⁰⁰ stays 1²⁰⁰ (sympy keeps sin² + cos²,
    whose strict decimal it may fail to certify). One pass over the terms: no simplification."""
    squares: dict[tuple, sp.Expr] = {}
    for term in s.args:
        k, rest = term.as_coeff_Mul()
        if rest.is_Pow and rest.exp == 2 and isinstance(rest.base, (sp.sin, sp.cos)):
            squares[(type(rest.base), rest.base.args[0], k)] = term
    pairs = [(key, squares.get((sp.cos, key[1], key[2]))) for key in squares if key[0] is sp.sin]
    found = [(squares[key], other, key[2]) for key, other in pairs if other is not None]
    if not found:
        return s
    dropped = {t for sin2, cos2, _ in found for t in (sin2, cos2)}
    return sp.Add(*[t for t in s.args if t not in dropped], *[k for _, _, k in found])


def cross(a: Sequence, b: Sequence) -> Vec:
    """a × b by the slides' 2x2 determinants: (|ay az; by bz|, -|ax az; bx bz|, |ax ay; bx by|)."""
    ax, ay, az = a
    bx, by, bz = b
    return (ay * bz - az * by, -(ax * bz - az * bx), ax * by - ay * bx)


def norm(v: Sequence):
    """|v| = √(v · v)."""
    return sqrt(dot(v, v))


def normalize(v: Sequence) -> Vec:
    """v / |v|; a zero vector has no direction and raises DegenerateGeometry."""
    if is_zero_vector(v):
        raise DegenerateGeometry("zero_vector")
    n = norm(v)
    return tuple(x / n for x in v)


def centroid(points: Sequence[Sequence]) -> Vec:
    """The average of the points."""
    k = len(points)
    total = points[0]
    for p in points[1:]:
        total = add(total, p)
    return tuple(c / k for c in total)


def face_normal(v1: Sequence, v2: Sequence, v3: Sequence) -> Vec:
    """N = (v2 - v1) × (v3 - v1): the slides' "12 x 13" for vertices in listed order."""
    return cross(sub(v2, v1), sub(v3, v1))


def first_noncollinear(points: Sequence[Sequence]) -> tuple[int, int, int] | None:
    """Indices (0, j, k) of the first three vertices that span a plane, or None."""
    p0 = points[0]
    for j in range(1, len(points)):
        if is_zero_vector(sub(points[j], p0)):
            continue
        for k in range(j + 1, len(points)):
            if not is_zero_vector(face_normal(p0, points[j], points[k])):
                return (0, j, k)
    return None


def plane_through(p1: Sequence, p2: Sequence, p3: Sequence) -> tuple:
    """(A, B, C, D) of the plane Ax + By + Cz + D = 0 through three points; N = (p2-p1)×(p3-p1)."""
    a, b, c = face_normal(p1, p2, p3)
    if is_zero_vector((a, b, c)):
        raise DegenerateGeometry("collinear")
    return (a, b, c, -(a * p1[0] + b * p1[1] + c * p1[2]))


def plane_value(plane: Sequence, p: Sequence):
    """A x + B y + C z + D at p: zero on the plane, its sign tells the side."""
    a, b, c, d = plane
    return a * p[0] + b * p[1] + c * p[2] + d
