"""Depth buffer (solver/topics/zbuffer.py).

Expected values are hand computations, written out in a comment per case (plane
coefficients from N = (v2 − v1) × (v3 − v1), D = −N · v1, then z = −(Ax + By + D)/C),
built directly as sympy numbers.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from solver import ProblemError, Undefined, parse_problem, solve
from solver.report.jsonout import to_json
from solver.report.text import render_text

R, I = sp.Rational, sp.Integer
MAX = "max"
SIXTEEN = Path(__file__).resolve().parents[1] / "problems" / "zbuffer-three-triangles-16.toml"


def problem(given: str, conventions: str = "", ask: str = "") -> object:
    text = f'id = "t"\ntopic = "zbuffer"\ntitle = {{ vi = "t", en = "t" }}\n{ask}\n[given]\n{given}\n'
    if conventions:
        text += f"[conventions]\n{conventions}\n"
    return parse_problem(text)


def ints(*rows):
    return tuple(tuple(c if c == MAX else I(c) for c in row) for row in rows)


# --------------------------------------------------------------------------- hand-computed cases
TWO_SQUARES = """
points = { A = [0, 0, 5], B = [2, 0, 5], C = [2, 2, 5], D = [0, 2, 5] }
surfaces = { P = "ABCD", Q = [[1, 1, 2], [3, 1, 4], [3, 3, 6], [1, 3, 4]] }
pixels = [[1, 1], [2, 2], [3, 0]]
raster = { x = [0, 3], y = [0, 3] }
"""
# P: AB = (2,0,0), AC = (2,2,0), N = (0·0 − 0·2, −(2·0 − 0·2), 2·2 − 0·2) = (0, 0, 4),
#    D = −(4·5) = −20: z = 5 on x, y in [0, 2].
# Q: v1v2 = (2,0,2), v1v3 = (2,2,4), N = (0·4 − 2·2, −(2·4 − 2·2), 2·2 − 0·2) = (−4, −4, 4),
#    D = −(−4 − 4 + 8) = 0: z = x + y on x, y in [1, 3]; Δz/Δx = −(−4)/4 = 1 = Δz/Δy.
# Raster, P then Q, "<": y=0: 5 5 5 max; y=1: 5, min(5,2)=2, min(5,3)=3, 4;
#                       y=2: 5, 3, min(5,4)=4, 5; y=3: max, 4, 5, 6.
TWO_SQUARES_EXPECTED = {
    "plane.P": ints((0, 0, 4, -20))[0],
    "plane.Q": ints((-4, -4, 4, 0))[0],
    "dzdx.P": I(0), "dzdy.P": I(0), "dzdx.Q": I(1), "dzdy.Q": I(1),
    "z.P.1,1": I(5), "z.Q.1,1": I(2), "visible.1,1": "Q",
    "z.P.2,2": I(5), "z.Q.2,2": I(4), "visible.2,2": "Q",
    "visible.3,0": "background",
    "depth": ints((5, 5, 5, MAX), (5, 2, 3, 4), (5, 3, 4, 5), (MAX, 4, 5, 6)),
    "frame": (("P", "P", "P", "background"), ("P", "Q", "Q", "Q"), ("P", "Q", "Q", "Q"),
              ("background", "Q", "Q", "Q")),
}

SHARED_EDGE = """
points = { A = [0, 0, 1], B = [3, 0, 1], C = [0, 3, 4], D = [3, 3, 0], E = [0, 3, 3], F = [3, 0, 3] }
surfaces = { T1 = "ABC", T2 = "DEF" }
pixels = [[1, 2], [0, 3], [2, 1]]
raster = { x = [0, 3], y = [0, 3] }
"""
# T1: AB = (3,0,0), AC = (0,3,3), N = (0·3 − 0·3, −(3·3 − 0·0), 3·3 − 0·0) = (0, −9, 9), D = −9:
#     z = y + 1 on x, y >= 0, x + y <= 3.
# T2: DE = (−3,0,3), DF = (0,−3,3), N = (0·3 − 3·(−3), −((−3)·3 − 3·0), 9 − 0) = (9, 9, 9), D = −54:
#     z = 6 − x − y on x, y <= 3, x + y >= 3.
# The shared edge x + y = 3 belongs to both: (0,3): T1 4, T2 3 → T2; (1,2): 3 = 3, a tie → T1 with "<",
# T2 with "<="; (2,1): T1 2 < T2 3 → T1; (3,0): T1 1 < 3 → T1.
# Rows: y=0: 1 1 1 1 (T1); y=1: 2 2 2 (T1), x=3 T2 only: 2; y=2: 3, 3 (tie), T2 2, T2 1;
#       y=3: T2 3 (< 4), 2, 1, 0.
SHARED_EDGE_LT = {
    "plane.T1": ints((0, -9, 9, -9))[0], "plane.T2": ints((9, 9, 9, -54))[0],
    "dzdx.T1": I(0), "dzdy.T1": I(1), "dzdx.T2": I(-1), "dzdy.T2": I(-1),
    "z.T1.1,2": I(3), "z.T2.1,2": I(3), "visible.1,2": "T1",
    "z.T1.0,3": I(4), "z.T2.0,3": I(3), "visible.0,3": "T2",
    "z.T1.2,1": I(2), "z.T2.2,1": I(3), "visible.2,1": "T1",
    "depth": ints((1, 1, 1, 1), (2, 2, 2, 2), (3, 3, 2, 1), (3, 2, 1, 0)),
    "frame": (("T1",) * 4, ("T1", "T1", "T1", "T2"), ("T1", "T1", "T2", "T2"), ("T2",) * 4),
}
SHARED_EDGE_LE = {**SHARED_EDGE_LT, "visible.1,2": "T2",
                  "frame": (("T1",) * 4, ("T1", "T1", "T1", "T2"), ("T1", "T2", "T2", "T2"), ("T2",) * 4)}

TIE_PLANES = """
planes = {{ P = {{ A = 0, B = 0, C = 1, D = -2 }}, Q = {{ A = 1, B = 0, C = -1, D = 0 }} }}
draw_order = [{order}]
pixels = [[2, 0], [1, 0]]
raster = {{ x = [0, 3], y = [0, 0] }}
"""
# P: z = −(−2)/1 = 2 everywhere. Q: z = −(x)/(−1) = x. At x = 2 both are 2: an exact tie.
# Row y = 0: x = 0, 1 → Q (0, 1 < 2); x = 2 → tie; x = 3 → P (2 < 3).
TIE_CASES = [
    ('"P", "Q"', 'depth_test = "<"', "P", ("Q", "Q", "P", "P")),    # tie: P drawn first stays
    ('"P", "Q"', 'depth_test = "<="', "Q", ("Q", "Q", "Q", "P")),   # tie: Q drawn later wins
    ('"Q", "P"', 'depth_test = "<"', "Q", ("Q", "Q", "Q", "P")),    # tie: Q drawn first stays
    ('"Q", "P"', 'depth_test = "<="', "P", ("Q", "Q", "P", "P")),   # tie: P drawn later wins
]

EDGE_ON = """
planes = { W = { A = 1, B = 0, C = 0, D = -2 }, F = { A = 0, B = 0, C = 1, D = -3 } }
pixels = [[2, 1]]
raster = { x = [0, 3], y = [0, 1] }
"""
# W: x − 2 = 0, C = 0: edge-on, no z, draws nothing. F: z = 3 everywhere.

SLIDES = """
planes = { S = { A = 1, B = 2, C = 2, D = -12 } }
pixels = [[1, 1], [2, 1], [1, 2]]
raster = { x = [0, 3], y = [1, 1] }
"""
# x + 2y + 2z − 12 = 0: Δz/Δx = −1/2, Δz/Δy = −2/2 = −1. z(1,1) = −(1 + 2 − 12)/2 = 9/2;
# z(2,1) = −(2 + 2 − 12)/2 = 4 = 9/2 − 1/2; z(1,2) = −(1 + 4 − 12)/2 = 7/2 = 9/2 − 1.
# Scan line y = 1 from x = 0: z(0,1) = −(0 + 2 − 12)/2 = 5, then 9/2, 4, 7/2.
SLIDES_EXPECTED = {
    "plane.S": ints((1, 2, 2, -12))[0], "dzdx.S": R(-1, 2), "dzdy.S": I(-1),
    "z.S.1,1": R(9, 2), "z.S.2,1": I(4), "z.S.1,2": R(7, 2),
    "depth": ((I(5), R(9, 2), I(4), R(7, 2)),), "frame": (("S",) * 4,),
}

CASES = [
    pytest.param(TWO_SQUARES, "", TWO_SQUARES_EXPECTED, id="two-squares-4x4"),
    pytest.param(SHARED_EDGE, "", SHARED_EDGE_LT, id="shared-edge-lt"),
    pytest.param(SHARED_EDGE, 'depth_test = "<="', SHARED_EDGE_LE, id="shared-edge-le"),
    pytest.param(SLIDES, "", SLIDES_EXPECTED, id="slides-increments"),
    pytest.param(EDGE_ON, "", {"plane.W": ints((1, 0, 0, -2))[0], "z.F.2,1": I(3), "visible.2,1": "F",
                               "depth": ints((3, 3, 3, 3), (3, 3, 3, 3)), "frame": (("F",) * 4,) * 2},
                 id="edge-on-plane"),
]


@pytest.mark.parametrize("given_text, conv, expected", CASES)
@pytest.mark.parametrize("exact", [True, False])
def test_hand_computed(given_text, conv, expected, exact):
    sol = solve(problem(given_text, conv), exact=exact)
    for part, want in expected.items():
        got = sol.value(part)
        if exact:
            assert got == want, (part, got, want)
        else:
            assert _close(got, want), (part, got, want)


def _close(got, want):
    if isinstance(want, tuple):
        return isinstance(got, tuple) and len(got) == len(want) and all(_close(a, b) for a, b in zip(got, want))
    if isinstance(want, str):
        return got == want
    return abs(got - float(want)) <= 1e-12 * max(1.0, abs(float(want)))


def test_slides_increments_agree_with_direct_formula():
    sol = solve(problem(SLIDES))
    # z(x + 1, y) = z(x, y) − A/C and z(x, y + 1) = z(x, y) − B/C, exactly
    assert sol.value("z.S.2,1") == sol.value("z.S.1,1") + sol.value("dzdx.S")
    assert sol.value("z.S.1,2") == sol.value("z.S.1,1") + sol.value("dzdy.S")
    assert sol.step("z.S.2,1").note == "zb.incremental"
    # the scan line walks by Δz/Δx from the direct value at its first pixel
    assert sol.step("scan.S.1").value == (I(5), R(9, 2), I(4), R(7, 2))


@pytest.mark.parametrize("order, conv, visible, row", TIE_CASES)
@pytest.mark.parametrize("exact", [True, False])
def test_exact_tie_follows_the_convention(order, conv, visible, row, exact):
    sol = solve(problem(TIE_PLANES.format(order=order), conv), exact=exact)
    assert sol.value("visible.2,0") == visible
    assert sol.value("frame") == (row,)
    assert sol.value("visible.1,0") == "Q"                     # z_Q = 1 < z_P = 2
    ties = [w for w in sol.warnings if w[0].startswith("zb.tie")]
    first, later = order.replace('"', "").split(", ")
    assert len(ties) == 1
    code, params = ties[0]
    assert code == ("zb.tie_kept" if conv.endswith('"<"') else "zb.tie_replaced")
    assert params[:3] == ("(2, 0)", later, first) and params[4] == 1


def test_shared_edge_tie_is_reported_once():
    sol = solve(problem(SHARED_EDGE))
    assert sol.warnings == (("zb.tie_kept", ("(1, 2)", "T2", "T1", "(1; 2)", 1)),)
    text = render_text(sol, "en")
    assert "exact depth tie (z = depth) between t2 and t1 at 1 pixel(s), (1, 2)" in text.lower()   # a warning is a sentence


@pytest.mark.parametrize("exact", [True, False])
def test_edge_on_plane_draws_nothing(exact):
    sol = solve(problem(EDGE_ON), exact=exact)
    for part in ("dzdx.W", "dzdy.W", "z.W.2,1"):
        v = sol.value(part)
        assert isinstance(v, Undefined) and v.code == "zb.edge_on_plane", part
    assert ("zb.edge_on_surface", ("W",)) in sol.warnings
    assert not any(s.name.startswith(("scan.W", "test.W")) for s in sol.steps)
    assert "C = 0" in sol.value("z.W.2,1").reason


def test_pixel_outside_a_surface_is_undefined_with_a_reason():
    sol = solve(problem(TWO_SQUARES))
    v = sol.value("z.P.3,0")
    assert isinstance(v, Undefined) and v.code == "zb.outside_surface"
    assert v.reason == "pixel (3, 0) is outside surface P"


def test_first_three_vertices_collinear_uses_the_next_triple():
    # A, B, C collinear on the x axis: the triple is A, B, D. AB = (1,0,0), AD = (0,2,2),
    # N = (0·2 − 0·2, −(1·2 − 0·0), 1·2 − 0·0) = (0, −2, 2), D = 0: z = y; C = (2,0,0) lies on it.
    sol = solve(problem('points = { A = [0, 0, 0], B = [1, 0, 0], C = [2, 0, 0], D = [0, 2, 2] }\n'
                        'surfaces = { S = "ABCD" }\npixels = [[1, 1]]'))
    assert sol.value("plane.S") == (0, -2, 2, 0)
    assert sol.step("plane.S.N").note == "skipped_collinear"
    assert sol.step("plane.S").params["p3"] == "D"
    assert sol.value("z.S.1,1") == 1


# --------------------------------------------------------------------------- errors
ERRORS = [
    # v1, v2, v3 give z = 0 (N = (1,0,0) × (1,1,0) = (0,0,1), D = 0); v4 has z = 1: off the plane by 1
    ('surfaces = { S = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]] }\npixels = [[0, 0]]',
     "given.surfaces.S", "polygon S is not planar: vertex v₄"),
    ('surfaces = { L = [[0, 0, 0], [1, 1, 1], [2, 2, 2]] }\npixels = [[0, 0]]',
     "given.surfaces.L", "all vertices of polygon L are collinear"),
    ('planes = { P = { A = 0, B = 0, C = 0, D = 1 } }\npixels = [[0, 0]]', "given.planes.P", "not a plane"),
    ('planes = { P = { A = 0, B = 0, C = 1, D = 1 } }\ndraw_order = ["Q"]\npixels = [[0, 0]]',
     "given.draw_order", "unknown surface 'Q'"),
    ('planes = { P = { A = 0, B = 0, C = 1, D = 1 } }', "given.pixels", "give pixels"),
    ('planes = { P = { A = 0, B = 0, C = 1, D = 1 } }\nraster = { x = [0, 1.5], y = [0, 1] }',
     "given.raster.x", "integers"),
    ('planes = { P = { A = 0, B = 0, C = 1, D = 1 } }\nbackground = "P"\npixels = [[0, 0]]',
     "given.background", "different"),
]


@pytest.mark.parametrize("given_text, field, reason", ERRORS)
def test_problem_errors_name_the_field(given_text, field, reason):
    with pytest.raises(ProblemError) as err:
        problem(given_text)
    assert err.value.field == field
    assert reason in err.value.reason


# --------------------------------------------------------------------------- skipped work, output
def test_only_the_z_parts_asked_builds_no_tables():
    p = problem(TWO_SQUARES, ask='ask = ["z.Q"]')
    sol = solve(p)
    names = [s.name for s in sol.steps]
    assert not any(n.startswith(("scan.", "test.", "buffers.", "depth", "frame", "visible")) for n in names)
    assert sol.value("z.Q.2,2") == 4 and "dzdx.Q" not in names


def test_text_and_json_render_in_both_languages():
    sol = solve(problem(SLIDES))            # fractional depths next to "max" cells
    for lang in ("vi", "en"):
        text = render_text(sol, lang)
        rows = [[c.strip() for c in line.split("|")] for line in text.splitlines() if "|" in line]
        assert ["y \\ x", "0", "1", "2", "3"] in rows             # the depth grid, columns x = 0…3
        assert ["1", "5", "9/2", "4", "7/2"] in rows
    assert "vùng đệm độ sâu" in render_text(sol, "vi")
    doc = to_json(sol)
    assert doc["answers"]["depth"]["value"] == [[5.0, 4.5, 4.0, 3.5]]
    assert doc["answers"]["z"]["S"]["1,1"]["exact"] == "9/2"
    sol = solve(problem(TWO_SQUARES))
    assert to_json(sol)["answers"]["depth"]["value"][0][3] == "max"


def test_large_raster_is_solved_and_summarized():
    # 17 x 17 > 16 x 16: one summarized step for the algorithm, no per-scan-line steps, no grids.
    text = TWO_SQUARES.replace("x = [0, 3], y = [0, 3]", "x = [0, 16], y = [0, 16]")
    exact, floats = solve(problem(text)), solve(problem(text), exact=False)
    assert not any(s.name.startswith("scan.") for s in exact.steps)
    assert exact.step("depth").note == "zb.table_summary"
    assert exact.value("frame")[:4] == floats.value("frame")[:4]
    assert exact.value("depth")[1][:4] == ints((5, 2, 3, 4))[0]
    assert exact.value("frame")[16][16] == "background"


# --------------------------------------------------------------------------- float path = exact path
coord = st.integers(-3, 8)
zc = st.integers(-9, 9)


def _num(q: Fraction) -> str:
    return str(q.numerator) if q.denominator == 1 else f'"{q.numerator}/{q.denominator}"'


@st.composite
def scenes(draw):
    """2–3 surfaces on an 8 x 7 raster: integer triangles, planes (C = 3, 7 … give non-dyadic
    depths), scaled copies of an earlier plane and triangles lying in an earlier plane (exact ties)."""
    tris, planes, names = {}, {}, []
    for i in range(draw(st.integers(2, 3))):
        name = f"S{i}"
        names.append(name)
        kind = draw(st.sampled_from(["triangle", "plane", "copy", "inside"]))
        if kind in ("copy", "inside") and not planes:
            kind = "plane"
        if kind == "copy":                       # k·(A, B, C, D): the same plane, ties wherever both cover
            A, B, C, D = planes[draw(st.sampled_from(sorted(planes)))]
            k = draw(st.sampled_from([2, 3, -1]))
            planes[name] = (k * A, k * B, k * C, k * D)
        elif kind == "inside":                   # a triangle in an earlier plane: ties with it
            A, B, C, D = planes[draw(st.sampled_from(sorted(planes)))]
            xy = [(draw(coord), draw(coord)) for _ in range(3)]
            tris[name] = [(x, y, Fraction(-(A * x + B * y + D), C)) for x, y in xy]
        elif kind == "plane":
            planes[name] = (draw(zc), draw(zc), draw(st.sampled_from([1, 2, 3, -3, 5, 7, -6])), draw(st.integers(-30, 30)))
        else:
            tris[name] = [(draw(coord), draw(coord), Fraction(draw(zc))) for _ in range(3)]
    lines = []
    if tris:
        lines.append("surfaces = { " + ", ".join(
            f"{k} = [{', '.join(f'[{x}, {y}, {_num(z)}]' for x, y, z in v)}]" for k, v in tris.items()) + " }")
    if planes:
        lines.append("planes = { " + ", ".join(f"{k} = {{ A = {A}, B = {B}, C = {C}, D = {D} }}"
                                               for k, (A, B, C, D) in planes.items()) + " }")
    order = draw(st.permutations(names))
    lines.append("draw_order = [" + ", ".join(f'"{s}"' for s in order) + "]")
    lines.append("raster = { x = [-1, 6], y = [-1, 5] }")
    lines.append("pixels = [[2, 2], [0, 3], [5, 1]]")
    test = draw(st.sampled_from(['depth_test = "<"', 'depth_test = "<="']))
    return "\n".join(lines), test


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
@example(("planes = { P = { A = 1, B = 1, C = 3, D = -7 }, Q = { A = 2, B = 2, C = 6, D = -14 } }\n"
          "raster = { x = [-1, 6], y = [-1, 5] }\npixels = [[2, 2]]", 'depth_test = "<"'))
def test_float_owner_table_equals_exact(scene):
    text, conv = scene
    try:
        p = problem(text, conv)
    except ProblemError:
        return                               # a collinear random triangle: refused, as it should be
    exact, floats = solve(p), solve(p, exact=False)
    assert floats.value("frame") == exact.value("frame")
    assert [w for w in floats.warnings] == [w for w in exact.warnings]
    for part in p.parts():
        if part.startswith("visible."):
            assert floats.value(part) == exact.value(part)
            x, y = (int(c) for c in part.split(".", 1)[1].split(","))
            assert exact.value(part) == exact.value("frame")[y + 1][x + 1]   # pixels agree with the raster
    for re, rf in zip(exact.value("depth"), floats.value("depth")):
        for a, b in zip(re, rf):
            assert (a == b == MAX) or abs(float(a) - b) <= 1e-12 * max(1.0, abs(float(a)))


def test_depth_table_cells_equal_the_direct_formula():
    # incremental (exact) walk == direct evaluation, cell by cell, on the 16 x 16 three-triangle problem
    from solver import load_problem
    p = load_problem(SIXTEEN)
    sol = solve(p)
    planes = {S: sol.value(f"plane.{S}") for S in ("T1", "T2", "T3")}
    for y, (drow, frow) in enumerate(zip(sol.value("depth"), sol.value("frame"))):
        for x, (z, owner) in enumerate(zip(drow, frow)):
            if owner == "background":
                assert z == MAX
            else:
                A, B, C, D = planes[owner]
                assert z == -(A * x + B * y + D) / C


# --------------------------------------------------------------------------- float drift
DRIFT = """
planes = {{ S = {{ A = {A}, B = {B}, C = -10, D = 10000 }} }}
raster = {{ x = [0, {X}], y = [0, {Y}] }}
"""


@pytest.mark.parametrize("A, B, X, Y", [(1, 0, 2999, 0), (0, 1, 0, 2999)], ids=["along-x", "along-y"])
def test_float_drift_of_a_pure_incremental_walk_and_the_solver(A, B, X, Y):
    # z = −(x + 10000)/(−10) = 1000 + x/10 (or 1000 + y/10): Δz = 1/10 per pixel, 3000 pixels.
    walk = 1000.0
    for _ in range(2999):
        walk += 0.1                          # the slides' z(x + 1) = z(x) − A/C, in floats
    exact_last = Fraction(10000 + 2999, 10)
    drift = abs(Fraction(walk) - exact_last)
    assert drift > Fraction(1, 10**11)       # ≈ 2.5e-10: a pure walk accumulates rounding
    sol = solve(problem(DRIFT.format(A=A, B=B, X=X, Y=Y)), exact=False)
    cells = [c for row in sol.value("depth") for c in row]
    assert len(cells) == 3000
    worst = max(abs(Fraction(c) - Fraction(10000 + k, 10)) for k, c in enumerate(cells))
    assert worst <= Fraction(1, 10**12)


def test_sixteen_by_sixteen_worked_solution_is_fast():
    import time

    from sympy.core.cache import clear_cache

    from solver import load_problem
    p = load_problem(SIXTEEN)
    render_text(solve(p), "vi")
    times = []
    for _ in range(5):
        clear_cache()
        t0 = time.perf_counter()
        render_text(solve(p), "vi")
        times.append(time.perf_counter() - t0)
    assert sorted(times)[2] < 0.25           # target 50 ms (measured ≈ 15 ms); generous for slow CI


def test_no_state_is_carried_between_solves():
    a, b = solve(problem(SHARED_EDGE)), solve(problem(SHARED_EDGE))
    assert [s.value for s in a.steps] == [s.value for s in b.steps]
    assert a.warnings == b.warnings


# --- JSON answers nest every level; a pixel is keyed as the problem wrote it (issue 12) -----------

def test_json_answers_nest_every_level_and_keep_pixels_as_written():
    # x + 2y + 2z − 12 = 0; pixels written 0.25 (a TOML float, exactly 1/4),
    # "1/2" (a string) and 1: z(1/4, 1) = −(1/4 + 2 − 12)/2 = 39/8, z(1, 1/2) = −(1 + 1 − 12)/2 = 5.
    sol = solve(problem('planes = { S = { A = 1, B = 2, C = 2, D = -12 } }\npixels = [[0.25, 1], [1, "1/2"]]'))
    assert "z.S.0.25,1" in sol.answers and "visible.1,1/2" in sol.answers
    answers = to_json(sol)["answers"]
    assert answers["z"]["S"]["0.25,1"]["exact"] == "39/8"
    assert answers["z"]["S"]["1,1/2"]["exact"] == "5"
    assert answers["visible"]["0.25,1"]["value"] == "S"
    assert answers["plane"]["S"]["value"] == [1.0, 2.0, 2.0, -12.0]
    assert answers["dzdx"]["S"]["exact"] == "-1/2"


def test_the_same_pixel_written_two_ways_is_refused():
    with pytest.raises(ProblemError, match="listed twice"):
        problem('planes = { S = { A = 1, B = 2, C = 2, D = -12 } }\npixels = [[0.25, 1], ["1/4", 1]]')
