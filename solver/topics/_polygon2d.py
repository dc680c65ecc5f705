"""Exact 2D polygons for depth sorting: orientation, overlap of interiors, clipping, triangles.

Written with + − × ÷ and comparisons only, so one code runs on sympy numbers (exact) and
on :class:`solver.arith.BoundedFloat` (a comparison too close to call raises ``Uncertain``,
and the caller's step is then taken from the exact run). A polygon is a sequence of
(x, y) points in order, either orientation; simple (not self-intersecting), convex or not.

*Overlap* means the interiors intersect: polygons that only touch along an edge or at a
vertex are disjoint (no painting order between them changes a single pixel's interior).

>>> from sympy import Integer as I
>>> sq = [(I(0), I(0)), (I(2), I(0)), (I(2), I(2)), (I(0), I(2))]
>>> tri = [(I(2), I(0)), (I(4), I(0)), (I(2), I(2))]         # touches sq along x = 2
>>> separation(sq, tri, True, True)       # edge 1 of sq, the line x = 2
('edge', 0, 1)
>>> separation(sq, [(I(1), I(1)), (I(3), I(1)), (I(1), I(3))], True, True) is None
True
"""

from __future__ import annotations

from .. import geometry as g


def sign(x) -> int:
    """−1, 0 or +1 (exactly for sympy numbers; Uncertain for a BoundedFloat too close to 0)."""
    if g.is_zero(x):
        return 0
    return 1 if x > 0 else -1


def orient(o, a, b):
    """Twice the signed area of triangle o a b: > 0 when o → a → b turns left (counter-clockwise)."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def area2(poly):
    """Twice the signed area (shoelace formula): > 0 for a counter-clockwise polygon."""
    s = 0
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        s = s + (x1 * y2 - x2 * y1)
    return s


def same_point(p, q) -> bool:
    return sign(p[0] - q[0]) == 0 and sign(p[1] - q[1]) == 0


def ccw(poly) -> list:
    """The polygon counter-clockwise ([] if it has no area); its vertices must be distinct."""
    pts = list(poly)
    s = sign(area2(pts)) if len(pts) >= 3 else 0
    if s == 0:
        return []
    return pts if s > 0 else pts[::-1]


def centroid(poly) -> tuple:
    """The average of the vertices: an interior point of a convex polygon with area."""
    k = len(poly)
    return (sum((p[0] for p in poly[1:]), poly[0][0]) / k, sum((p[1] for p in poly[1:]), poly[0][1]) / k)


def is_convex(poly) -> bool:
    """True for a simple polygon whose turns all go the same way (straight angles allowed)."""
    n = len(poly)
    turns = {sign(orient(poly[i - 1], poly[i], poly[(i + 1) % n])) for i in range(n)}
    return not (1 in turns and -1 in turns)


# --- pieces and separation ---------------------------------------------------------------

def _in_closed_triangle(p, a, b, c) -> bool:
    """p inside or on triangle a b c (counter-clockwise)."""
    return sign(orient(a, b, p)) >= 0 and sign(orient(b, c, p)) >= 0 and sign(orient(c, a, p)) >= 0


def triangulate(poly) -> list:
    """Ear clipping: counter-clockwise triangles of positive area covering a simple polygon."""
    pts = ccw(poly)
    tris = []
    while len(pts) > 3:
        n = len(pts)
        for i in range(n):
            a, b, c = pts[i - 1], pts[i], pts[(i + 1) % n]
            turn = sign(orient(a, b, c))
            if turn == 0:                 # a straight angle: b adds nothing
                del pts[i]
                break
            if turn < 0:
                continue
            others = (pts[j] for j in range(n) if j not in (i, (i - 1) % n, (i + 1) % n))
            if any(_in_closed_triangle(p, a, b, c) for p in others):
                continue
            tris.append((a, b, c))
            del pts[i]
            break
        else:
            raise ValueError("not a simple polygon")
    if len(pts) == 3 and sign(area2(pts)) > 0:
        tris.append(tuple(pts))
    return tris


def convex_pieces(poly, convex: bool) -> list:
    """The polygon as convex counter-clockwise pieces: itself, or its triangles."""
    if convex:
        pts = ccw(poly)
        return [pts] if pts else []
    return triangulate(poly)


def separating_edge(a, b):
    """(0, i) or (1, i): edge i of a (0) or of b (1) with the other polygon on its closed outer side.

    Both polygons convex, counter-clockwise, with area. None when the interiors overlap
    (the separating-axis theorem: the edges of the two polygons give every axis needed).
    """
    for which, p, q in ((0, a, b), (1, b, a)):
        n = len(p)
        for i in range(n):
            u, v = p[i], p[(i + 1) % n]
            if all(sign(orient(u, v, w)) <= 0 for w in q):
                return (which, i)
    return None


def separation(a, b, a_convex: bool, b_convex: bool):
    """Why the interiors of a and b are disjoint, or None if they overlap.

    ("no_area", 0 or 1)   polygon a (0) or b (1) has no area (seen edge-on)
    ("edge", which, i)    edge i of the counter-clockwise polygon (a: which = 0) separates them
    ("triangles",)        a non-convex polygon: no triangle of one overlaps a triangle of the other
    """
    pa, pb = convex_pieces(a, a_convex), convex_pieces(b, b_convex)
    if not pa:
        return ("no_area", 0)
    if not pb:
        return ("no_area", 1)
    if a_convex and b_convex:
        hit = separating_edge(pa[0], pb[0])
        return None if hit is None else ("edge", *hit)
    for ta in pa:
        for tb in pb:
            if separating_edge(ta, tb) is None:
                return None
    return ("triangles",)


def clip(subject, clipper) -> list:
    """Sutherland–Hodgman: the part of ``subject`` inside the convex counter-clockwise ``clipper``."""
    out = list(subject)
    m = len(clipper)
    for i in range(m):
        if not out:
            break
        u, v = clipper[i], clipper[(i + 1) % m]
        pts, out = out, []
        n = len(pts)
        for j in range(n):
            p, q = pts[j], pts[(j + 1) % n]
            sp_, sq_ = orient(u, v, p), orient(u, v, q)
            s_p, s_q = sign(sp_), sign(sq_)
            if s_p >= 0:
                out.append(p)
            if s_p * s_q < 0:
                t = sp_ / (sp_ - sq_)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out      # no repeated points: a crossing point is added only between strictly opposite sides


def overlap_regions(a, b, a_convex: bool, b_convex: bool) -> list:
    """Convex counter-clockwise polygons of positive area whose union is the overlap of the interiors."""
    regions = []
    for ta in convex_pieces(a, a_convex):
        for tb in convex_pieces(b, b_convex):
            r = clip(ta, tb)
            if len(r) >= 3 and sign(area2(r)) > 0:
                regions.append(r)
    return regions


def _on_segment(p, a, b) -> bool:
    """p on the closed segment a b, given that the three points are collinear."""
    return (sign(p[0] - a[0]) * sign(p[0] - b[0]) <= 0) and (sign(p[1] - a[1]) * sign(p[1] - b[1]) <= 0)


def segments_meet(a, b, c, d) -> bool:
    """The closed segments a b and c d have a common point."""
    d1, d2 = sign(orient(c, d, a)), sign(orient(c, d, b))
    d3, d4 = sign(orient(a, b, c)), sign(orient(a, b, d))
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True
    return ((d1 == 0 and _on_segment(a, c, d)) or (d2 == 0 and _on_segment(b, c, d))
            or (d3 == 0 and _on_segment(c, a, b)) or (d4 == 0 and _on_segment(d, a, b)))


def is_simple(poly) -> bool:
    """No repeated vertex, no edge meeting a non-adjacent edge, no edge folding back on the next."""
    n = len(poly)
    for i in range(n):
        for j in range(i + 1, n):
            if same_point(poly[i], poly[j]):
                return False
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        c = poly[(i + 2) % n]
        if n > 3 and sign(orient(a, b, c)) == 0 and not _on_segment(b, a, c):
            return False          # b c doubles back over a b
        for j in range(i + 2, n):
            if (j + 1) % n == i:
                continue          # adjacent through the closing edge
            if segments_meet(a, b, poly[j], poly[(j + 1) % n]):
                return False
    return True


def strictly_inside(p, poly) -> bool:
    """p in the interior of a convex counter-clockwise polygon."""
    n = len(poly)
    return all(sign(orient(poly[i], poly[(i + 1) % n], p)) > 0 for i in range(n))
