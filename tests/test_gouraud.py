"""Gouraud shading: exact answers worked out by hand.

The slides' scan line: on the scan line y = y_P, I4 on the left edge, I5 on the right edge
(I4 = I1 (y4 − y2)/(y1 − y2) + I2 (y1 − y4)/(y1 − y2)), then I6 = I4 (x5 − x6)/(x5 − x4) +
I5 (x6 − x4)/(x5 − x4). Vertex normals of a mesh: normalize(Σ unit face normals), or
(vertex_normal = "mean") Σ/k used as it is. Each row's comment is the hand computation.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from support import UND, same
import support
from solver import ProblemError, Undefined, load_problem, solve

R = sp.Rational
s10 = sp.sqrt(10)


# --- helpers (the shared ones are in tests/support.py) -------------------------------

def make_problem(given: dict, conventions: dict | None = None, topic: str = "gouraud", extra: str = ""):
    return support.make_problem(given, conventions, topic, extra)



# --- the table -----------------------------------------------------------------------------

RECT = {"A": [0, 0], "B": [1, 0], "C": [1, 1], "D": [0, 1]}
SEED_I = {"A": 8, "B": 9, "C": 2, "D": 4}
SEED = {"polygon": RECT, "intensities": SEED_I, "point": [0.5, 0.5]}

# Trapezoid-like convex quad, not a parallelogram: A(0,0) B(6,0) C(4,4) D(1,4).
QUAD = {"A": [0, 0], "B": [6, 0], "C": [4, 4], "D": [1, 4]}

# Two faces sharing edge BC: ABCD in z = 0 and BEFC rising with x.
#   ABCD: AB = (2,0,0), AC = (2,2,0): N = (0·0−0·2, 0·2−2·0, 2·2−0·2) = (0,0,4), n = (0,0,1).
#   BEFC: BE = (4,0,3), BF = (4,2,3): N = (0·3−3·2, 3·4−4·3, 4·2−0·4) = (−6,0,8), n = (−3/5,0,4/5).
#   B, C: Σ = (−3/5, 0, 9/5), |Σ| = √90/5 = 3√10/5 → (−1,0,3)/√10;  mean Σ/2 = (−3/10, 0, 9/10).
#   A, D: only ABCD → (0,0,1) both ways.
MESH = {"points": {"A": [0, 0, 0], "B": [2, 0, 0], "C": [2, 2, 0], "D": [0, 2, 0], "E": [6, 0, 3], "F": [6, 2, 3]},
        "faces": ["ABCD", "BEFC"], "face": "ABCD", "kd": "1/2",
        "lights": [{"intensity": 10, "direction": [0, 0, 1]}]}

CASES = [
    # Seed: y = 1/2; AD: I4 = 8·(1/2−1)/(0−1) + 4·(0−1/2)/(0−1) = 4 + 2 = 6, x4 = 0;
    # BC: I5 = 9·1/2 + 2·1/2 = 11/2, x5 = 1; I6 = 6·(1−1/2)/1 + (11/2)·(1/2)/1 = 3 + 11/4 = 23/4.
    ("seed", SEED, None, {"left.x": 0, "left.I": 6, "right.x": 1, "right.I": R(11, 2), "I": R(23, 4)}),
    # Bilinear on the same rectangle, u = v = 1/2: (8 + 9 + 4 + 2)/4 = 23/4.
    ("seed-bilinear", SEED, {"interpolation": "bilinear"}, {"I": R(23, 4)}),
    # Bilinear at (1/4, 3/4): (3/4)(1/4)·8 + (1/4)(1/4)·9 + (3/4)(3/4)·4 + (1/4)(3/4)·2
    #   = (24 + 9 + 36 + 6)/16 = 75/16 (scan line gives the same on a rectangle, see "rect-quarter").
    ("bilinear-quarter", {**SEED, "point": [0.25, 0.75]}, {"interpolation": "bilinear"}, {"I": R(75, 16)}),
    # Scan line at (1/4, 3/4): y = 3/4; I4 = 8·(3/4−1)/(−1) + 4·(−3/4)/(−1) = 2 + 3 = 5;
    # I5 = 9/4 + 2·3/4 = 15/4; I6 = 5·(1 − 1/4) + (15/4)·(1/4) = 15/4 + 15/16 = 75/16.
    ("rect-quarter", {**SEED, "point": [0.25, 0.75]}, None,
     {"left.x": 0, "left.I": 5, "right.x": 1, "right.I": R(15, 4), "I": R(75, 16)}),
    # The seed rectangle listed from another corner and clockwise: A(1,1)=2, B(0,1)=4, C(0,0)=8, D(1,0)=9
    # (the same intensities at the same places): 23/4 at the centre and 75/16 at (1/4, 3/4), both ways.
    ("rect-relisted", {"polygon": {"A": [1, 1], "B": [0, 1], "C": [0, 0], "D": [1, 0]},
                       "intensities": {"A": 2, "B": 4, "C": 8, "D": 9}, "points": {"P": [0.5, 0.5], "Q": [0.25, 0.75]}},
     None, {"I.P": R(23, 4), "I.Q": R(75, 16), "left.x.Q": 0, "left.I.Q": 5, "right.I.Q": R(15, 4)}),
    ("rect-relisted-bilinear", {"polygon": {"A": [1, 1], "B": [0, 1], "C": [0, 0], "D": [1, 0]},
                                "intensities": {"A": 2, "B": 4, "C": 8, "D": 9},
                                "points": {"P": [0.5, 0.5], "Q": [0.25, 0.75]}},
     {"interpolation": "bilinear"}, {"I.P": R(23, 4), "I.Q": R(75, 16)}),
    # Bilinear on a non-rectangle → I undefined.
    ("bilinear-not-rectangle", {"polygon": QUAD, "intensities": {"A": 1, "B": 1, "C": 1, "D": 1}, "point": [2, 2]},
     {"interpolation": "bilinear"}, {"I": UND("bilinear_needs_rectangle")}),
    # Triangle A(0,0) B(4,2) C(0,4), I = 2, 10, 6; P(2,2): the scan line y = 2 passes through vertex B.
    # Left AC at x = 0: I4 = 2·(2−4)/(0−4) + 6·(0−2)/(0−4) = 1 + 3 = 4; right end is B itself: x5 = 4, I5 = 10;
    # I6 = 4·(4−2)/4 + 10·(2−0)/4 = 2 + 5 = 7.
    ("triangle-through-vertex", {"polygon": {"A": [0, 0], "B": [4, 2], "C": [0, 4]},
                                 "intensities": {"A": 2, "B": 10, "C": 6}, "point": [2, 2]}, None,
     {"left.x": 0, "left.I": 4, "right.x": 4, "right.I": 10, "I": 7}),
    # Diamond A(2,0) B(4,2) C(2,4) D(0,2), I = 1, 8, 3, 4; P(1,2): the scan line passes through D (left) and
    # B (right): I4 = 4, I5 = 8; I6 = 4·(4−1)/4 + 8·(1−0)/4 = 3 + 2 = 5.
    ("diamond-two-vertices", {"polygon": {"A": [2, 0], "B": [4, 2], "C": [2, 4], "D": [0, 2]},
                              "intensities": {"A": 1, "B": 8, "C": 3, "D": 4}, "point": [1, 2]}, None,
     {"left.x": 0, "left.I": 4, "right.x": 4, "right.I": 8, "I": 5}),
    # Triangle with a horizontal edge: A(0,0) B(4,0) C(0,4), I = 4, 8, 12 (the linear function 4 + x + 2y);
    # P(1,1): AC: x4 = 0, weight of A = (1−4)/(0−4) = 3/4, I4 = 3 + 3 = 6; BC: x5 = 4 − 4·(1/4) = 3,
    # I5 = 8·3/4 + 12/4 = 9; I6 = 6·(3−1)/3 + 9·(1−0)/3 = 4 + 3 = 7 = 4 + 1 + 2.
    ("triangle-linear", {"polygon": {"A": [0, 0], "B": [4, 0], "C": [0, 4]},
                         "intensities": {"A": 4, "B": 8, "C": 12}, "point": [1, 1]}, None,
     {"left.x": 0, "left.I": 6, "right.x": 3, "right.I": 9, "I": 7}),
    # On the horizontal edge AB at (1/4, 0): by x, I = 8·(1/4−1)/(0−1) + 9·(0−1/4)/(0−1) = 6 + 9/4 = 33/4;
    # the span is the point itself.
    ("on-horizontal-edge-AB", {**SEED, "point": [0.25, 0]}, None,
     {"left.x": R(1, 4), "right.x": R(1, 4), "left.I": R(33, 4), "right.I": R(33, 4), "I": R(33, 4)}),
    # On the horizontal edge DC at (1/2, 1): I = (4 + 2)/2 = 3.
    ("on-horizontal-edge-DC", {**SEED, "point": [0.5, 1]}, None, {"I": 3}),
    # On the vertical edge BC at (1, 1/4): weight of B = (1/4 − 1)/(0 − 1) = 3/4; I = 9·3/4 + 2/4 = 29/4.
    ("on-vertical-edge", {**SEED, "point": [1, 0.25]}, None, {"left.x": 1, "right.x": 1, "I": R(29, 4)}),
    # Exactly on vertex C(1,1): I = I_C = 2; both span ends are the point.
    ("on-vertex", {**SEED, "point": [1, 1]}, None,
     {"left.x": 1, "right.x": 1, "left.I": 2, "right.I": 2, "I": 2}),
    # Outside (right of the rectangle, above it, left of it): I undefined.
    ("outside-right", {**SEED, "point": [2, 0.5]}, None, {"I": UND("point_outside")}),
    ("outside-above", {**SEED, "point": [0.5, 1.5]}, None, {"I": UND("point_outside")}),
    ("outside-left", {**SEED, "point": [-1, 0.5]}, None, {"I": UND("point_outside")}),
    # Non-rectangular quad A(0,0) B(6,0) C(4,4) D(1,4), I = 10, 2, 6, 4, P(3,1): y = 1;
    # AD: x4 = 0 + 1·(1/4) = 1/4, weight of A = (1−4)/(0−4) = 3/4, I4 = 30/4 + 4/4 = 17/2;
    # BC: x5 = 6 − 2·(1/4) = 11/2, weight of B = 3/4, I5 = 6/4 + 6/4 = 3;
    # I6 = (17/2)·(11/2 − 3)/(11/2 − 1/4) + 3·(3 − 1/4)/(21/4) = (17/2)(10/21) + 33/21 = 85/21 + 33/21 = 118/21.
    ("convex-quad", {"polygon": QUAD, "intensities": {"A": 10, "B": 2, "C": 6, "D": 4}, "point": [3, 1]}, None,
     {"left.x": R(1, 4), "left.I": R(17, 2), "right.x": R(11, 2), "right.I": 3, "I": R(118, 21)}),
    # Same quad at P(2,2): x4 = 1/2, I4 = (10 + 4)/2 = 7; x5 = 5, I5 = (2 + 6)/2 = 4;
    # I6 = 7·(5−2)/(9/2) + 4·(2 − 1/2)/(9/2) = 14/3 + 4/3 = 6.
    ("convex-quad-middle", {"polygon": QUAD, "intensities": {"A": 10, "B": 2, "C": 6, "D": 4}, "point": [2, 2]}, None,
     {"left.x": R(1, 2), "left.I": 7, "right.x": 5, "right.I": 4, "I": 6}),
    # 3D polygon coordinates: the screen is (x, y); z is ignored. Seed rectangle at z = 7, 3, 5, 1 → 23/4.
    ("polygon-3d-coordinates", {"polygon": {"A": [0, 0, 7], "B": [1, 0, 3], "C": [1, 1, 5], "D": [0, 1, 1]},
                                "intensities": SEED_I, "point": [0.5, 0.5]}, None, {"I": R(23, 4)}),
    # Several points on the seed rectangle: P(1/2,1/2) → 23/4; Q(1/4,3/4) → 75/16 (ends 5 and 15/4);
    # R = vertex C → 2; S(2,2) outside.
    ("several-points", {"polygon": RECT, "intensities": SEED_I,
                        "points": {"P": [0.5, 0.5], "Q": [0.25, 0.75], "R": [1, 1], "S": [2, 2]}}, None,
     {"I.P": R(23, 4), "left.x.P": 0, "right.x.P": 1, "left.I.P": 6, "right.I.P": R(11, 2),
      "I.Q": R(75, 16), "left.I.Q": 5, "right.I.Q": R(15, 4), "I.R": 2, "I.S": UND("point_outside")}),
    # Normals form: square A(0,0) B(2,0) C(2,2) D(0,2); normals A (0,0,1), B (0,0,2) → (0,0,1), C (0,0,1),
    # D (0,3,4) → (0,3/5,4/5); light 10 toward (0,0,1), kd 1/2, ambient 1·(1/2).
    # vertex I: A = B = C = 1/2 + 5 = 11/2, D = 1/2 + 10·(1/2)·(4/5) = 9/2.
    # P(1/2, 3/2): weight of A on AD = (3/2 − 2)/(0 − 2) = 1/4: I4 = 11/8 + 27/8 = 19/4; I5 = 11/2;
    # I6 = (19/4)·(2 − 1/2)/2 + (11/2)·(1/2)/2 = 57/16 + 22/16 = 79/16.
    ("normals-form", {"polygon": {"A": [0, 0], "B": [2, 0], "C": [2, 2], "D": [0, 2]},
                      "normals": {"A": [0, 0, 1], "B": [0, 0, 2], "C": [0, 0, 1], "D": [0, 3, 4]},
                      "kd": 0.5, "ambient": {"Ia": 1, "ka": 0.5},
                      "lights": [{"intensity": 10, "direction": [0, 0, 1]}], "point": [0.5, 1.5]}, None,
     {"vertex_I.A": R(11, 2), "vertex_I.B": R(11, 2), "vertex_I.C": R(11, 2), "vertex_I.D": R(9, 2),
      "left.x": 0, "left.I": R(19, 4), "right.x": 2, "right.I": R(11, 2), "I": R(79, 16)}),
    # Normals form with a vertex facing away: D normal (0,0,−1) → cos −1, clamped: vertex_I.D = 0;
    # A = B = C = 10·(1/2) = 5; at (1, 1): I4 = (5 + 0)/2 = 5/2, I5 = 5, I6 = (5/2 + 5)/2 = 15/4.
    ("normals-form-vertex-behind", {"polygon": {"A": [0, 0], "B": [2, 0], "C": [2, 2], "D": [0, 2]},
                                    "normals": {"A": [0, 0, 1], "B": [0, 0, 1], "C": [0, 0, 1], "D": [0, 0, -1]},
                                    "kd": 0.5, "lights": [{"intensity": 10, "direction": [0, 0, 1]}],
                                    "point": [1, 1]}, None,
     {"vertex_I.D": 0, "vertex_I.A": 5, "I": R(15, 4)}),
    # Mesh, normalized sum (default): vertex_I.A = vertex_I.D = 10·(1/2)·1 = 5;
    # vertex_I.B = vertex_I.C = 5·(3/√10) = 3√10/2. P(1,1): I4 = 5 (on AD), I5 = 3√10/2 (on BC);
    # I6 = (5 + 3√10/2)/2 = 5/2 + 3√10/4.
    ("mesh-normalized-sum", {**MESH, "point": [1, 1]}, None,
     {"vertex_normal.A": (0, 0, 1), "vertex_normal.D": (0, 0, 1),
      "vertex_normal.B": (-1 / s10, 0, 3 / s10), "vertex_normal.C": (-1 / s10, 0, 3 / s10),
      "vertex_I.A": 5, "vertex_I.B": 3 * s10 / 2, "vertex_I.C": 3 * s10 / 2, "vertex_I.D": 5,
      "left.x": 0, "right.x": 2, "left.I": 5, "right.I": 3 * s10 / 2, "I": R(5, 2) + 3 * s10 / 4}),
    # Mesh, mean: vertex_normal.B = (−3/10, 0, 9/10), used as it is: vertex_I.B = 5·9/10 = 9/2;
    # P(1,1): I = (5 + 9/2)/2 = 19/4.
    ("mesh-mean", {**MESH, "point": [1, 1]}, {"vertex_normal": "mean"},
     {"vertex_normal.A": (0, 0, 1), "vertex_normal.B": (R(-3, 10), 0, R(9, 10)),
      "vertex_normal.C": (R(-3, 10), 0, R(9, 10)), "vertex_I.B": R(9, 2), "vertex_I.C": R(9, 2),
      "vertex_I.D": 5, "I": R(19, 4)}),
    # Mesh with shade_points: P(1/2, 1) → (3/4)·5 + (1/4)·3√10/2 = 15/4 + 3√10/8; Q = vertex B → 3√10/2.
    ("mesh-shade-points", {**MESH, "shade_points": {"P": [0.5, 1], "Q": [2, 0]}}, None,
     {"I.P": R(15, 4) + 3 * s10 / 8, "I.Q": 3 * s10 / 2}),
]


@pytest.mark.parametrize("given,conventions,expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_exact(given, conventions, expected):
    support.assert_exact(make_problem(given, conventions), expected)


@pytest.mark.parametrize("given,conventions,expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_float_path_never_nan(given, conventions, expected):
    """The float path has the same undefined parts and no NaN/inf anywhere."""
    support.assert_float_path_like_exact(make_problem(given, conventions))


def test_outside_has_reason():
    sol = solve(make_problem({**SEED, "point": [2, 0.5]}))
    assert "outside" in sol.value("I").reason


def test_parts_listed():
    assert make_problem(SEED).parts() == ["left.x", "left.I", "right.x", "right.I", "I"]
    mesh = make_problem({**MESH, "point": [1, 1]})
    assert mesh.parts() == ["vertex_normal.A", "vertex_normal.B", "vertex_normal.C", "vertex_normal.D",
                            "vertex_I.A", "vertex_I.B", "vertex_I.C", "vertex_I.D",
                            "left.x", "left.I", "right.x", "right.I", "I"]


def test_split_into_triangles_is_not_the_answer():
    # NOTES: splitting the seed rectangle into two triangles gives 5 (diagonal AC: P on it,
    # (8 + 2)/2) or 6.5 (diagonal BD: (9 + 4)/2); the scan line gives 23/4.
    got = solve(make_problem(SEED)).value("I")
    assert got == R(23, 4) and got not in (5, R(13, 2))


# --- the problem files ------------------------------------------------------------------------

ROOT = Path(__file__).resolve().parents[1]

PROBLEM_FILES = [
    # the seed (slides): I4 = 6, I5 = 11/2, I = 23/4
    ("gouraud-rectangle.toml", {"left.I": 6, "right.I": R(11, 2), "I": R(23, 4)}),
    # y = 2 through vertex B: I4 = 4 on AC, I5 = I_B = 10, I = 7
    ("gouraud-triangle-scanline-vertex.toml", {"left.x": 0, "left.I": 4, "right.x": 4, "right.I": 10, "I": 7}),
    # P inside → 118/21; Q → 6; R on the horizontal edge AB → (10 + 2)/2 = 6; S = vertex C → 6; T outside
    ("gouraud-quad-several-points.toml", {"I.P": R(118, 21), "I.Q": 6, "I.R": 6, "left.x.R": 3, "I.S": 6,
                                          "I.T": UND("point_outside")}),
    # normalized sum: vertex_I.B = 3√10/2, I = 5/2 + 3√10/4
    ("gouraud-mesh-two-faces.toml", {"vertex_normal.B": (-1 / s10, 0, 3 / s10), "vertex_I.B": 3 * s10 / 2,
                                     "I": R(5, 2) + 3 * s10 / 4}),
    # mean: (−3/10, 0, 9/10), vertex_I.B = 9/2; P: (5 + 9/2)/2 = 19/4; Q(1/2, 1): 5·3/4 + (9/2)/4 = 39/8
    ("gouraud-mesh-mean.toml", {"vertex_normal.C": (R(-3, 10), 0, R(9, 10)), "vertex_I.C": R(9, 2),
                                "I.P": R(19, 4), "I.Q": R(39, 8)}),
    # vertex I 11/2, 11/2, 11/2, 9/2; bilinear at u = 1/4, v = 3/4: 79/16
    ("gouraud-normals-bilinear.toml", {"vertex_I.A": R(11, 2), "vertex_I.D": R(9, 2), "I": R(79, 16)}),
]


@pytest.mark.parametrize("name,expected", PROBLEM_FILES, ids=[f[0] for f in PROBLEM_FILES])
def test_problem_files(name, expected):
    sol = solve(load_problem(ROOT / "problems" / name))
    for part, want in expected.items():
        assert same(sol.value(part), want), (part, sol.value(part), want)


# --- known bugs ---------------------------------------------------------------------------------

def test_mesh_vertex_on_no_face():
    # Shade "ABCG" with G(0,4,0) on no face of ["ABCD", "BEFC"].
    try:
        p = make_problem({**MESH, "points": {**MESH["points"], "G": [0, 4, 0]}, "face": "ABCG", "point": [1, 1]},
                         {"vertex_normal": "mean"})
    except ProblemError:
        return
    sol = solve(p)
    assert isinstance(sol.value("vertex_normal.G"), Undefined)


@pytest.mark.parametrize("point", [[2, 0.5], [0.5, -1]])
def test_bilinear_point_outside(point):
    sol = solve(make_problem({**SEED, "point": point}, {"interpolation": "bilinear"}))
    assert isinstance(sol.value("I"), Undefined)


def test_json_answers_nest_every_level_with_dotted_point_names():
    # Seed rectangle, points "P.1" (1/2, 1/2) → I = 23/4 with ends 0 (I = 6) and 1 (I = 11/2),
    # and "Q" (1/4, 3/4) → 75/16: each level of a part's name is one level of the JSON answers.
    from solver.report.jsonout import to_json
    p = make_problem({"polygon": RECT, "intensities": SEED_I, "points": {"P.1": [0.5, 0.5], "Q": [0.25, 0.75]}})
    answers = to_json(solve(p))["answers"]
    assert answers["I"]["P.1"]["exact"] == "23/4" and answers["I"]["Q"]["exact"] == "75/16"
    assert answers["left"]["x"]["P.1"]["exact"] == "0" and answers["right"]["I"]["P.1"]["exact"] == "11/2"


# --- ask for less, pay for less (issue 12) ---------------------------------------------------

def test_mesh_asking_only_vertex_normals_needs_no_shading_inputs():
    # The lecture's vertex-normal averaging on its own: no kd, lights or shade_points given.
    # B: faces ABCD (n = (0,0,1)) and BEFC (n = (−3/5,0,4/5)): Σ = (−3/5, 0, 9/5), |Σ| = 3√10/5,
    # n_B = (−1, 0, 3)/√10; A: ABCD only → (0, 0, 1) (worked out beside MESH above).
    given = {k: v for k, v in MESH.items() if k not in ("kd", "lights")}
    s = solve(make_problem(given, extra='ask = ["vertex_normal.*"]'))
    assert same(s.value("vertex_normal.A"), (0, 0, 1))
    assert same(s.value("vertex_normal.B"), (-1 / sp.sqrt(10), 0, 3 / sp.sqrt(10)))
    assert not any(p.startswith(("vertex_I", "I")) for p in s.parts)
    assert solve(s.problem, exact=False).value("vertex_normal.B") == pytest.approx((-10 ** -0.5, 0, 3 * 10 ** -0.5))


@pytest.mark.parametrize("ask, missing", [
    ('ask = ["vertex_I.*"]', "kd"),                 # intensities need kd and lights, not the points
    ("", "shade_points"),                           # the whole problem: the points are needed too
    ('ask = ["I.P"]', "shade_points"),
])
def test_mesh_missing_what_the_asked_parts_need_is_refused(ask, missing):
    given = {k: v for k, v in MESH.items() if k not in ("kd", "lights")}
    with pytest.raises(ProblemError, match=missing):
        make_problem(given, extra=ask)


def test_mesh_asking_vertex_intensities_needs_no_shade_points():
    # A: n = (0, 0, 1), light 10 toward (0, 0, 1), kd = 1/2: I_A = (1/2)·10·1 = 5.
    s = solve(make_problem(MESH, extra='ask = ["vertex_I.A"]'))
    assert s.value("vertex_I.A") == 5
