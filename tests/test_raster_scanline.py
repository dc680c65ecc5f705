"""The renderer's scan-line interpolation (a compiled loop) against the rule written out plainly,
one point at a time: the course's I4, I5 on the nearest edges crossed left and right of the
point, I6 along the span (solver/raster/pipeline.py documents the rule). Same formulas, same
order of operations: the results must be equal to the bit."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from solver import formulas
from solver.raster.pipeline import Polygons, scanline_interpolate


def reference(xy, var, px, py):
    """The varyings at (px, py) in the polygon xy (its vertices in order), plainly."""
    ys = [p[1] for p in xy]
    y = min(max(py, min(ys)), max(ys))           # a sample just off the polygon: its nearest row
    crossings = []                               # (x, varyings) on each edge the line crosses
    for k in range(len(xy)):
        a, b = xy[k], xy[(k + 1) % len(xy)]
        if a[1] == b[1] or not (min(a[1], b[1]) <= y <= max(a[1], b[1])):
            continue
        w = formulas.edge_weight(y, a[1], b[1])
        va, vb = var[k], var[(k + 1) % len(xy)]
        crossings.append((formulas.edge_x(a, b, y), [formulas.lerp(w, s, t) for s, t in zip(va, vb)]))
    if not crossings:
        return list(var[0])
    left = right = None
    for x, v in crossings:                       # the first of equal crossings wins
        if x <= px and (left is None or x > left[0]):
            left = (x, v)
        if x >= px and (right is None or x < right[0]):
            right = (x, v)
    left = left or min(crossings, key=lambda c: c[0])      # outside: the outermost crossing
    right = right or max(crossings, key=lambda c: c[0])
    s = 1.0
    if right[0] > left[0]:
        s = min(max(formulas.span_weight(px, left[0], right[0]), 0.0), 1.0)
    return [formulas.lerp(s, a, b) for a, b in zip(left[1], right[1])]


coord = st.floats(-50, 50, allow_nan=False, width=32).map(float)
small = st.integers(-8, 8).map(float)          # on a lattice: vertices on the scan line, equal x


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.one_of(coord, small), st.one_of(coord, small)), min_size=3, max_size=6),
       st.lists(st.tuples(st.one_of(coord, small), st.one_of(coord, small)), min_size=1, max_size=12),
       st.integers(1, 4), st.randoms(use_true_random=False))
def test_compiled_scan_line_equals_the_rule(vertices, points, channels, rnd):
    n = len(vertices)
    var = np.array([[rnd.uniform(-5, 5) for _ in range(channels)] for _ in range(n)])
    xyz = np.array([(x, y, 0.0) for x, y in vertices])
    polys = Polygons(xyz, var, np.arange(n)[None, :], np.array([n]), np.array([0]))
    px = np.array([p[0] for p in points])
    py = np.array([p[1] for p in points])
    got = scanline_interpolate(polys, np.zeros(len(points), dtype=np.int64), px, py)
    want = np.array([reference(vertices, var, x, y) for x, y in points])
    np.testing.assert_array_equal(got, want)


def test_two_polygons_and_the_gouraud_seed():
    """Pixels of two polygons interleaved (the kept crossings must follow the polygon), and
    seed 3: the rectangle A(0,0) B(1,0) C(1,1) D(0,1), I 8, 9, 2, 4, reads 23/4 at (0.5, 0.5)."""
    xyz = np.array([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 0), (2, 0, 0), (0, 2, 0)], float)
    var = np.array([[8.0], [9.0], [2.0], [4.0], [0.0], [2.0], [4.0]])
    polys = Polygons(xyz, var, np.array([[0, 1, 2, 3], [4, 5, 6, -1]]), np.array([4, 3]), np.array([0, 1]))
    pid = np.array([0, 1, 0, 1])
    got = scanline_interpolate(polys, pid, np.array([0.5, 0.5, 0.5, 1.0]), np.array([0.5, 0.5, 0.5, 0.5]))
    assert got[0, 0] == got[2, 0] == 23 / 4
    # the triangle (0,0) 0, (2,0) 2, (0,2) 4: I = x + 2y (linear), 1.5 at (0.5, 0.5), 2 at (1, 0.5)
    np.testing.assert_allclose(got[[1, 3], 0], [1.5, 2.0], rtol=1e-15)
