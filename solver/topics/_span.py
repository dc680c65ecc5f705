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

from dataclasses import dataclass
from functools import lru_cache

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
    """The span of the scan line through p in polygon pts (2D, exact coordinates)."""
    return _find_span(tuple(tuple(v) for v in pts), tuple(p))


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
            x = x_at(a, b, y)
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
