"""Where a point sits in a screen polygon, and the scan-line span through it.

Shared by Gouraud (interpolating intensities) and Phong (interpolating normals): both
use the slides' scan-line scheme. The edges crossed by the scan line y = y_P give the
span's two ends (left = smaller x); the value at an end on edge (U, W) is
w·X_U + (1 − w)·X_W with the weight of U

    w = (y − y_W) / (y_U − y_W)        (the slides' I4 = I1 (y4 − y2)/(y1 − y2) + …)

and the point's value is w'·X_left + (1 − w')·X_right with w' = (x_right − x)/(x_right − x_left).

This is decided on the exact given coordinates (a handful of rational comparisons),
so the float path takes the same span by construction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from .. import formulas


@dataclass(frozen=True)
class End:
    """A span end on edge (u, w) (vertex indices, u listed first); ``horizontal`` edges weight by x."""
    u: int
    w: int
    horizontal: bool = False


@dataclass(frozen=True)
class Span:
    kind: str                 # "interior" | "edge" | "vertex" | "outside"
    left: End | None = None
    right: End | None = None
    vertex: int | None = None
    skipped_horizontal: tuple = ()   # horizontal edges lying on the scan line (y1 = y2: 0/0)


def _edges(n: int):
    for i in range(n):
        j = (i + 1) % n
        yield (min(i, j), max(i, j)) if {i, j} != {0, n - 1} else (0, n - 1)


def _on_segment(a, b, p) -> bool:
    cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    if cross != 0:
        return False
    return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


x_at = formulas.edge_x


def find_span(pts, p: tuple) -> Span:
    """The span of the scan line through p in polygon pts (2D, exact coordinates).

    Rational coordinates are first scaled to whole numbers by a common denominator (the
    same picture, so the same span, decided in Python integers: many times faster than
    sympy's numbers, and a problem may shade many points)."""
    pts, p = tuple(tuple(v) for v in pts), tuple(p)
    scaled = _whole((pts, p))
    return _find_span(*scaled) if scaled is not None else _find_span(pts, p)


def _whole(shape):
    """``(pts, p)`` with every coordinate times the common denominator, as ints (None when
    a coordinate is not rational)."""
    pts, p = shape
    coords = [c for v in pts for c in v] + list(p)
    if not all(isinstance(c, (int, sp.Rational)) for c in coords):
        return None
    common = math.lcm(*(1 if isinstance(c, int) else int(c.q) for c in coords))

    def whole(c):
        return c * common if isinstance(c, int) else int(c.p) * (common // int(c.q))
    return tuple(tuple(whole(c) for c in v) for v in pts), tuple(whole(c) for c in p)


def _crossing_x(a, b, y):
    """x where edge a–b meets the scan line y: exact (a Fraction for whole coordinates)."""
    if isinstance(y, int) and all(isinstance(c, int) for c in (*a, *b)):
        return Fraction(a[0] * (b[1] - a[1]) + (b[0] - a[0]) * (y - a[1]), b[1] - a[1])
    return x_at(a, b, y)


@lru_cache(maxsize=1024)
def _find_span(pts: tuple, p: tuple) -> Span:   # cached: re-runs of a problem ask again
    n = len(pts)
    for i, v in enumerate(pts):
        if v[0] == p[0] and v[1] == p[1]:
            return Span("vertex", vertex=i)
    for u, w in _edges(n):
        if _on_segment(pts[u], pts[w], p):
            horizontal = pts[u][1] == pts[w][1]
            end = End(u, w, horizontal)
            return Span("edge", end, end)
    y = p[1]
    crossings, parity, flat = [], 0, []
    for u, w in _edges(n):
        a, b = pts[u], pts[w]
        if a[1] == b[1]:
            if a[1] == y:
                flat.append((u, w))
            continue
        lo, hi = min(a[1], b[1]), max(a[1], b[1])
        if lo <= y <= hi:
            x = _crossing_x(a, b, y)
            crossings.append((x, End(u, w)))
            if lo <= y < hi and x < p[0]:
                parity ^= 1          # half-open rule: a vertex on the line counts once
    lefts = [c for c in crossings if c[0] < p[0]]
    rights = [c for c in crossings if c[0] > p[0]]
    if not parity or not lefts or not rights:
        return Span("outside", skipped_horizontal=tuple(flat))
    left = max(lefts, key=lambda c: c[0])[1]
    right = min(rights, key=lambda c: c[0])[1]
    return Span("interior", left, right, skipped_horizontal=tuple(flat))


def weight(a, b, p, horizontal: bool):
    """Weight of endpoint a for point p on edge a–b: by y (the slides), or by x on a horizontal edge."""
    k = 0 if horizontal else 1
    return formulas.edge_weight(p[k], a[k], b[k])
