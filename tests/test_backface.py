"""Topic "backface": the seed example, a table of edge cases, and float-vs-exact properties.

Default conventions (course/NOTES.md): N = (v2 − v1) × (v3 − v1) in listed order,
V = P − v1 (parallel view: V = −direction), visible iff V·N ≥ 0, V·N = 0 is edge-on.
Every expected value below is worked out by hand in the comment beside it.
"""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from solver import Undefined, load_problem, parse_problem, solve

ROOT = Path(__file__).resolve().parents[1]
R, I = sp.Rational, sp.Integer
T = 2**60

PYRAMID = {"A": (1, 0, 0), "B": (0, 0, -1), "C": (-1, 0, 0), "D": (0, 0, 1), "E": (0, 1, 0)}
PYRAMID_FACES = ["AED", "CDE", "ABE", "BCE", "ADCB"]
CUBE = {"O": (0, 0, 0), "X": (1, 0, 0), "Y": (0, 1, 0), "Z": (0, 0, 1),
        "XY": (1, 1, 0), "XZ": (1, 0, 1), "YZ": (0, 1, 1), "XYZ": (1, 1, 1)}
CUBE_FACES = {"x=1": ["X", "XY", "XYZ", "XZ"], "x=0": ["O", "Z", "YZ", "Y"],
              "y=1": ["Y", "YZ", "XYZ", "XY"], "y=0": ["O", "X", "XZ", "Z"],
              "z=1": ["Z", "XZ", "XYZ", "YZ"], "z=0": ["O", "Y", "XY", "X"]}


def _num(c) -> str:
    if isinstance(c, bool):
        raise TypeError(c)
    if isinstance(c, int):
        return str(c)
    if isinstance(c, Fraction):
        return f'"{c.numerator}/{c.denominator}"' if c.denominator != 1 else str(c.numerator)
    if isinstance(c, str):
        return f'"{c}"'
    raise TypeError(c)


def _vec(v) -> str:
    return "[" + ", ".join(_num(c) for c in v) + "]"


def make(points=PYRAMID, faces=PYRAMID_FACES, eye=(5, 5, 5), view_direction=None, conventions=None, ask=None):
    lines = []
    if ask:
        lines.append("ask = [" + ", ".join(f'"{a}"' for a in ask) + "]")
    lines += ['id = "t"', 'topic = "backface"', 'title = { vi = "v", en = "v" }', "[given]"]
    if view_direction is not None:
        lines.append(f"view_direction = {_vec(view_direction)}")
    else:
        lines.append(f"eye = {_vec(eye)}")
    if isinstance(faces, list):
        lines.append("faces = [" + ", ".join(f'"{f}"' if isinstance(f, str) else
                                             "[" + ", ".join(f'"{n}"' for n in f) + "]" for f in faces) + "]")
    lines.append("[given.points]")
    lines += [f'"{k}" = {_vec(v)}' for k, v in points.items()]
    if isinstance(faces, dict):
        lines.append("[given.faces]")
        lines += [f'"{k}" = [' + ", ".join(f'"{n}"' for n in v) + "]" for k, v in faces.items()]
    if conventions:
        lines.append("[conventions]")
        lines += [f'{k} = "{v}"' for k, v in conventions.items()]
    return parse_problem("\n".join(lines) + "\n", "test.toml")


def vec(*xs):
    return tuple(I(x) if isinstance(x, int) else x for x in xs)


def _exactly(x):
    """Float-path values as exact numbers (floats are exact binary rationals), for comparisons."""
    if isinstance(x, tuple):
        return tuple(_exactly(c) for c in x)
    if isinstance(x, float):
        assert math.isfinite(x)
        return sp.Rational(x)
    return x


def val(solution, part):
    return _exactly(solution.value(part))


def check(solution, expected: dict):
    """expected: face -> dict of part -> value ('N', 'V', 'VdotN', 'status')."""
    for F, parts in expected.items():
        for part, want in parts.items():
            got = val(solution, f"faces.{F}.{part}")
            assert got == want, f"faces.{F}.{part}: got {got}, expected {want}"


# --------------------------------------------------------------------------- the seed example
# N by hand (slides' 12 × 13):
#   AED: AE × AD = (−1,1,0) × (−1,0,1) = (1·1 − 0·0, 0·(−1) − (−1)·1, (−1)·0 − 1·(−1)) = (1, 1, 1)
#   CDE: CD × CE = (1,0,1) × (1,1,0)   = (0·0 − 1·1, 1·1 − 1·0, 1·1 − 0·1)            = (−1, 1, 1)
#   ABE: AB × AE = (−1,0,−1) × (−1,1,0) = (0·0 − (−1)·1, (−1)(−1) − (−1)·0, (−1)·1 − 0)  = (1, 1, −1)
#   BCE: BC × BE = (−1,0,1) × (0,1,1)  = (0·1 − 1·1, 1·0 − (−1)·1, (−1)·1 − 0·0)       = (−1, 1, −1)
#   ADCB: AD × AC = (−1,0,1) × (−2,0,0) = (0·0 − 1·0, 1·(−2) − (−1)·0, (−1)·0 − 0·(−2)) = (0, −2, 0)
# V = P − v1: A → (4,5,5), C → (6,5,5), B → (5,5,6)
# V·N: AED 4+5+5 = 14, CDE −6+5+5 = 4, ABE 4+5−5 = 4, BCE −5+5−6 = −6, ADCB −10
SEED = {
    "AED": dict(N=vec(1, 1, 1), V=vec(4, 5, 5), VdotN=14, status="visible"),
    "CDE": dict(N=vec(-1, 1, 1), V=vec(6, 5, 5), VdotN=4, status="visible"),
    "ABE": dict(N=vec(1, 1, -1), V=vec(4, 5, 5), VdotN=4, status="visible"),
    "BCE": dict(N=vec(-1, 1, -1), V=vec(5, 5, 6), VdotN=-6, status="hidden"),
    "ADCB": dict(N=vec(0, -2, 0), V=vec(4, 5, 5), VdotN=-10, status="hidden"),
}


@pytest.mark.parametrize("exact", [True, False])
def test_seed_example(exact):
    s = solve(load_problem(ROOT / "problems/backface-pyramid-p555.toml"), exact=exact)
    check(s, SEED)
    assert val(s, "visible") == ["AED", "CDE", "ABE"]
    assert val(s, "hidden") == ["BCE", "ADCB"]
    assert val(s, "edge_on") == [] and val(s, "degenerate") == []
    assert s.warnings == ()


def test_seed_example_inline_and_list_faces():
    # the same faces given as lists of names give the same answers
    s = solve(make(faces=[list(f) for f in PYRAMID_FACES]))
    check(s, SEED)


def test_seed_exact_values_are_sympy_integers():
    s = solve(make())
    assert all(isinstance(c, sp.Integer) for c in val(s, "faces.AED.N"))
    assert isinstance(val(s, "faces.AED.VdotN"), sp.Integer)


# --------------------------------------------------------------------------- edge-on
# eye P(5, 5, −9) lies on the plane x + y + z = 1 of AED:
#   AED: (4,5,−9)·(1,1,1) = 0;  CDE: (6,5,−9)·(−1,1,1) = −10;  ABE: (4,5,−9)·(1,1,−1) = 18
#   BCE: (5,5,−8)·(−1,1,−1) = 8;  ADCB: (4,5,−9)·(0,−2,0) = −10
EDGE_EYE = (5, 5, -9)
EDGE_VDOTN = {"AED": 0, "CDE": -10, "ABE": 18, "BCE": 8, "ADCB": -10}


@pytest.mark.parametrize("exact", [True, False])
@pytest.mark.parametrize("edge_on, aed_status, visible, hidden, edge", [
    # the slides' rule V·N ≥ 0: AED (V·N = 0) is visible, and also listed as edge-on
    (None, "edge_on", ["AED", "ABE", "BCE"], ["CDE", "ADCB"], ["AED"]),
    ("edge_on", "edge_on", ["AED", "ABE", "BCE"], ["CDE", "ADCB"], ["AED"]),
    ("hidden", "hidden", ["ABE", "BCE"], ["AED", "CDE", "ADCB"], []),      # strict test (Hearn & Baker)
    ("visible", "visible", ["AED", "ABE", "BCE"], ["CDE", "ADCB"], []),    # the slides' ≥
])
def test_edge_on(exact, edge_on, aed_status, visible, hidden, edge):
    s = solve(make(eye=EDGE_EYE, conventions={"edge_on": edge_on} if edge_on else None), exact=exact)
    for F, vn in EDGE_VDOTN.items():
        assert val(s, f"faces.{F}.VdotN") == vn
    assert val(s, "faces.AED.status") == aed_status
    assert (val(s, "visible"), val(s, "hidden"), val(s, "edge_on")) == (visible, hidden, edge)


# --------------------------------------------------------------------------- from_eye
# V = v1 − P: every V·N changes sign (−14, −4, −4, 6, 10) and the test is V·N ≤ 0: same verdicts
@pytest.mark.parametrize("exact", [True, False])
def test_view_vector_from_eye(exact):
    s = solve(make(conventions={"view_vector": "from_eye"}), exact=exact)
    check(s, {F: dict(N=d["N"], V=tuple(-c for c in d["V"]), VdotN=-d["VdotN"], status=d["status"])
              for F, d in SEED.items()})
    assert val(s, "faces.AED.V") == vec(-4, -5, -5)          # A − P = (1−5, 0−5, 0−5)
    assert val(s, "visible") == ["AED", "CDE", "ABE"] and val(s, "hidden") == ["BCE", "ADCB"]


def test_view_vector_from_eye_edge_on():
    # eye on AED's plane: V·N = 0 either way; the others negate: CDE 10, ABE −18, BCE −8, ADCB 10
    s = solve(make(eye=EDGE_EYE, conventions={"view_vector": "from_eye"}))
    assert {F: val(s, f"faces.{F}.VdotN") for F in EDGE_VDOTN} == {F: -v for F, v in EDGE_VDOTN.items()}
    assert val(s, "edge_on") == ["AED"]
    assert val(s, "visible") == ["AED", "ABE", "BCE"] and val(s, "hidden") == ["CDE", "ADCB"]


# --------------------------------------------------------------------------- parallel view
@pytest.mark.parametrize("exact", [True, False])
def test_parallel_view_toward_origin(exact):
    # direction (−1,−1,−1): V = (1,1,1); V·N = sum of N: 3, 1, 1, −1, −2
    s = solve(make(view_direction=(-1, -1, -1)), exact=exact)
    check(s, {"AED": dict(V=vec(1, 1, 1), VdotN=3, status="visible"),
              "CDE": dict(V=vec(1, 1, 1), VdotN=1, status="visible"),
              "ABE": dict(V=vec(1, 1, 1), VdotN=1, status="visible"),
              "BCE": dict(V=vec(1, 1, 1), VdotN=-1, status="hidden"),
              "ADCB": dict(V=vec(1, 1, 1), VdotN=-2, status="hidden")})


def test_parallel_view_from_eye_convention():
    # V = direction = (−1,−1,−1): V·N = −3, −1, −1, 1, 2 with the test V·N ≤ 0: same verdicts
    s = solve(make(view_direction=(-1, -1, -1), conventions={"view_vector": "from_eye"}))
    assert [val(s, f"faces.{F}.VdotN") for F in PYRAMID_FACES] == [-3, -1, -1, 1, 2]
    assert val(s, "visible") == ["AED", "CDE", "ABE"] and val(s, "hidden") == ["BCE", "ADCB"]


@pytest.mark.parametrize("exact", [True, False])
def test_parallel_view_from_above(exact):
    # direction (0,0,−1): V = (0,0,1); V·N = N_z: AED 1, CDE 1, ABE −1, BCE −1, ADCB 0 (edge-on)
    s = solve(make(view_direction=(0, 0, -1)), exact=exact)
    assert [val(s, f"faces.{F}.VdotN") for F in PYRAMID_FACES] == [1, 1, -1, -1, 0]
    assert val(s, "visible") == ["AED", "CDE", "ADCB"] and val(s, "hidden") == ["ABE", "BCE"]
    assert val(s, "edge_on") == ["ADCB"]
    assert all(val(s, f"faces.{F}.V") == (0, 0, 1) for F in PYRAMID_FACES)


# --------------------------------------------------------------------------- degenerate faces
DEGENERATE_POINTS = {**PYRAMID, "M": (0, 0, 0), "F": (2, 0, 0)}


@pytest.mark.parametrize("exact", [True, False])
def test_collinear_face(exact):
    # A(1,0,0), M(0,0,0), C(−1,0,0), F(2,0,0) all lie on the x axis: AMC and ACF have no normal.
    # "AAE" repeats A: AA × AE = 0, and A, E alone span no plane: degenerate too.
    s = solve(make(points=DEGENERATE_POINTS, faces=["AED", "AMC", "ACF", "AAE"]), exact=exact)
    for F in ("AMC", "ACF", "AAE"):
        N = val(s, f"faces.{F}.N")
        assert isinstance(N, Undefined), N
        assert "collinear" in N.reason and F in N.reason
        vn = val(s, f"faces.{F}.VdotN")
        assert isinstance(vn, Undefined) and "collinear" in vn.reason
        assert val(s, f"faces.{F}.status") == "degenerate"
    assert val(s, "faces.AMC.V") == vec(4, 5, 5)               # V = P − A is still defined
    assert val(s, "degenerate") == ["AMC", "ACF", "AAE"]
    assert val(s, "visible") == ["AED"] and val(s, "hidden") == [] and val(s, "edge_on") == []


def test_first_three_collinear_uses_next_vertex():
    # AMCD: A, M, C collinear, so N = AM × AD = (−1,0,0) × (−1,0,1)
    #   = (0·1 − 0·0, 0·(−1) − (−1)·1, (−1)·0 − 0·(−1)) = (0, 1, 0); V·N = (4,5,5)·(0,1,0) = 5
    s = solve(make(points=DEGENERATE_POINTS, faces=["AED", "AMCD"]))
    assert val(s, "faces.AMCD.N") == vec(0, 1, 0)
    assert val(s, "faces.AMCD.VdotN") == 5 and val(s, "faces.AMCD.status") == "visible"
    assert s.step("faces.AMCD.N").note == "skipped_collinear"


def test_degenerate_problem_file():
    s = solve(load_problem(ROOT / "problems/backface-degenerate-face.toml"))
    assert isinstance(val(s, "faces.AMC.N"), Undefined)
    # CMAD, the base's triangle listed from C through M (counter-clockwise seen from below, outside):
    # C, M, A collinear, so N = CM × CD = (1,0,0) × (1,0,1) = (0·1 − 0·0, −(1·1 − 0·1), 1·0 − 0·1) = (0, −1, 0);
    # V = P − C = (6, 5, 5), V·N = −5 < 0: hidden, as the base of a solid seen from above is
    assert val(s, "faces.CMAD.N") == vec(0, -1, 0) and val(s, "faces.CMAD.VdotN") == -5
    assert val(s, "degenerate") == ["AMC"]
    assert val(s, "visible") == ["AED", "CDE"] and val(s, "hidden") == ["CMAD"]
    # every face is listed outward: the centroid of A, C, D, E, M is (0, 1/5, 1/5); (C − c)·(0,−1,0) = 1/5 > 0
    assert not [w for w in s.warnings if w[0] == "normal_inward"]


# --------------------------------------------------------------------------- wrong vertex order
# ADE is AED backwards: AD × AE = (−1,0,1) × (−1,1,0) = (0·0 − 1·1, 1·(−1) − (−1)·0, (−1)·1 − 0·(−1))
#   = (−1, −1, −1), pointing into the pyramid; V·N = (4,5,5)·(−1,−1,−1) = −14
WRONG = ["ADE", "CDE", "ABE", "BCE", "ADCB"]


@pytest.mark.parametrize("exact", [True, False])
def test_wrong_vertex_order_as_listed(exact):
    s = solve(make(faces=WRONG), exact=exact)
    assert val(s, "faces.ADE.N") == vec(-1, -1, -1)
    assert val(s, "faces.ADE.VdotN") == -14 and val(s, "faces.ADE.status") == "hidden"
    codes = [c for c, _ in s.warnings]
    assert ("normal_inward", ("ADE",)) in s.warnings
    assert codes.count("normal_inward") == 1            # the other four are counter-clockwise
    assert "flipped" not in s.answers


@pytest.mark.parametrize("exact", [True, False])
def test_wrong_vertex_order_outward(exact):
    # interior point: centroid of A..E = (0, 1/5, 0); (A − c)·(−1,−1,−1) = (1,−1/5,0)·(−1,−1,−1) = −4/5 < 0:
    # inward, so N is flipped to (1,1,1) and V·N = 14; the other faces have (v1 − c)·N = 4/5 or 2/5 > 0
    s = solve(make(faces=WRONG, conventions={"orientation": "outward"}), exact=exact)
    assert val(s, "faces.ADE.N") == vec(1, 1, 1)
    assert val(s, "faces.ADE.VdotN") == 14 and val(s, "faces.ADE.status") == "visible"
    assert val(s, "flipped") == ["ADE"]
    assert val(s, "visible") == ["ADE", "CDE", "ABE"] and val(s, "hidden") == ["BCE", "ADCB"]
    assert not any(c == "normal_inward" for c, _ in s.warnings)
    if exact:
        assert s.step("faces.ADE.N").note == "flipped_outward"


def test_two_wrong_faces_outward():
    # ECB is BCE backwards: CE... N = (C − E) × (B − E) = (−1,−1,0) × (0,−1,−1)
    #   = ((−1)(−1) − 0·(−1), 0·0 − (−1)(−1), (−1)(−1) − (−1)·0) = (1, −1, 1); V = P − E = (5,4,5)
    #   as listed: V·N = 5 − 4 + 5 = 6 (wrongly visible); flipped: (−1,1,−1), V·N = −6 (hidden, as BCE)
    faces = ["ADE", "CDE", "ABE", "ECB", "ADCB"]
    listed = solve(make(faces=faces))
    assert val(listed, "faces.ECB.N") == vec(1, -1, 1) and val(listed, "faces.ECB.VdotN") == 6
    assert {p for c, p in listed.warnings if c == "normal_inward"} == {("ADE",), ("ECB",)}
    s = solve(make(faces=faces, conventions={"orientation": "outward"}))
    assert val(s, "faces.ECB.N") == vec(-1, 1, -1) and val(s, "faces.ECB.VdotN") == -6
    assert val(s, "flipped") == ["ADE", "ECB"]
    assert val(s, "hidden") == ["ECB", "ADCB"]


def test_outward_with_correct_faces_flips_nothing():
    s = solve(make(conventions={"orientation": "outward"}))
    check(s, SEED)
    assert val(s, "flipped") == []


def test_wrong_order_problem_file():
    s = solve(load_problem(ROOT / "problems/backface-pyramid-wrong-order.toml"))
    assert val(s, "flipped") == ["ADE"] and val(s, "faces.ADE.VdotN") == 14


# --------------------------------------------------------------------------- eye inside
@pytest.mark.parametrize("exact", [True, False])
def test_eye_inside_pyramid(exact):
    # P(0, 1/4, 0) is on the inner side of every face (x+y+z = 1/4 < 1 …, y > 0):
    #   AED (−1,1/4,0)·(1,1,1) = −3/4; CDE (1,1/4,0)·(−1,1,1) = −3/4; ABE (−1,1/4,0)·(1,1,−1) = −3/4
    #   BCE (0,1/4,1)·(−1,1,−1) = −3/4; ADCB (−1,1/4,0)·(0,−2,0) = −1/2: all hidden
    s = solve(make(eye=(0, Fraction(1, 4), 0)), exact=exact)
    assert [val(s, f"faces.{F}.VdotN") for F in PYRAMID_FACES] == [R(-3, 4)] * 4 + [R(-1, 2)]
    assert val(s, "visible") == [] and val(s, "hidden") == PYRAMID_FACES
    if exact:
        assert val(s, "faces.AED.VdotN") == R(-3, 4)
        assert ("eye_inside", ()) in s.warnings


def test_eye_inside_cube_problem_file():
    # centre (1/2,1/2,1/2): every V·N = −1/2, e.g. x=1: (P − X)·(1,0,0) = −1/2
    s = solve(load_problem(ROOT / "problems/backface-cube-eye-inside.toml"))
    assert [val(s, f"faces.{F}.VdotN") for F in CUBE_FACES] == [R(-1, 2)] * 6
    assert val(s, "hidden") == list(CUBE_FACES)
    assert [c for c, _ in s.warnings] == ["eye_inside"]


def test_eye_inside_with_a_wrong_face_still_warns():
    s = solve(make(faces=WRONG, eye=(0, Fraction(1, 4), 0)))
    codes = [c for c, _ in s.warnings]
    assert "eye_inside" in codes and "normal_inward" in codes


def test_eye_outside_no_warning():
    assert solve(make(eye=(0, 2, 0))).warnings == ()     # above the apex E(0,1,0)


# --------------------------------------------------------------------------- the cube, face table
# outward normals by hand: x=1: (XY−X) × (XYZ−X) = (0,1,0) × (0,1,1) = (1,0,0);
#   x=0: (0,0,1) × (0,1,1) = (−1,0,0); y=1: (0,0,1) × (1,0,1) = (0,1,0); y=0: (1,0,0) × (1,0,1) = (0,−1,0)
#   z=1: (1,0,0) × (1,1,0) = (0,0,1); z=0: (0,1,0) × (1,1,0) = (0,0,−1)
CUBE_N = {"x=1": vec(1, 0, 0), "x=0": vec(-1, 0, 0), "y=1": vec(0, 1, 0),
          "y=0": vec(0, -1, 0), "z=1": vec(0, 0, 1), "z=0": vec(0, 0, -1)}


@pytest.mark.parametrize("exact", [True, False])
def test_cube_face_table(exact):
    # P(3,2,5): x=1 (2,2,5)·(1,0,0) = 2; x=0 (3,2,5)·(−1,0,0) = −3; y=1 (3,1,5)·(0,1,0) = 1
    #           y=0 (3,2,5)·(0,−1,0) = −2; z=1 (3,2,4)·(0,0,1) = 4; z=0 (3,2,5)·(0,0,−1) = −5
    s = solve(make(points=CUBE, faces=CUBE_FACES, eye=(3, 2, 5)), exact=exact)
    for F, N in CUBE_N.items():
        assert val(s, f"faces.{F}.N") == N
    assert [val(s, f"faces.{F}.VdotN") for F in CUBE_FACES] == [2, -3, 1, -2, 4, -5]
    assert val(s, "faces.x=1.V") == vec(2, 2, 5)
    assert val(s, "visible") == ["x=1", "y=1", "z=1"] and val(s, "hidden") == ["x=0", "y=0", "z=0"]
    assert s.warnings == ()


def test_cube_face_table_edge_on():
    # P(3, 1, 1/2) is on the plane y = 1: y=1 (3,0,1/2)·(0,1,0) = 0 (edge-on); x=1 (2,1,1/2)·(1,0,0) = 2;
    # x=0 −3; y=0 (3,1,1/2)·(0,−1,0) = −1; z=1 (3,1,−1/2)·(0,0,1) = −1/2; z=0 −1/2
    s = solve(make(points=CUBE, faces=CUBE_FACES, eye=(3, 1, Fraction(1, 2))))
    assert [val(s, f"faces.{F}.VdotN") for F in CUBE_FACES] == [2, -3, 0, -1, R(-1, 2), R(-1, 2)]
    assert val(s, "edge_on") == ["y=1"] and val(s, "visible") == ["x=1", "y=1"]


def test_cube_problem_file_matches():
    s = solve(load_problem(ROOT / "problems/backface-cube-face-table.toml"))
    assert [val(s, f"faces.{F}.VdotN") for F in CUBE_FACES] == [2, -3, 1, -2, 4, -5]


# --------------------------------------------------------------------------- huge and tiny coordinates
def shifted(points, k):
    return {n: tuple(c + k for c in v) for n, v in points.items()}


def test_huge_coordinates_exact():
    # moving everything by 2^60 leaves every difference, so N, V and V·N are the seed's
    s = solve(load_problem(ROOT / "problems/backface-pyramid-huge-coordinates.toml"))
    check(s, SEED)
    s = solve(make(points=shifted(PYRAMID, T), eye=(T + 5, T + 5, T + 5)))
    check(s, SEED)


def test_huge_coordinates_float_decisions():
    p = make(points=shifted(PYRAMID, T), eye=(T + 5, T + 5, T + 5))
    s = solve(p, exact=False)
    assert [val(s, f"faces.{F}.status") for F in PYRAMID_FACES] == [SEED[F]["status"] for F in PYRAMID_FACES]


@pytest.mark.parametrize("exact", [True, False])
def test_huge_eye_only(exact):
    # the solid stays small, the eye is far away: P = (2^60, 2^60, 2^60)
    # V·N for AED: (2^60 − 1, 2^60, 2^60)·(1,1,1) = 3·2^60 − 1 > 0; CDE: (2^60+1, 2^60, 2^60)·(−1,1,1) = 2^60 − 1
    # ABE: (2^60 − 1)+2^60−2^60 = 2^60 − 1; BCE: (2^60, 2^60, 2^60+1)·(−1,1,−1) = −2^60 − 1; ADCB: −2·2^60
    s = solve(make(eye=(T, T, T)), exact=exact)
    want = [3 * T - 1, T - 1, T - 1, -T - 1, -2 * T]
    got = [s.value(f"faces.{F}.VdotN") for F in PYRAMID_FACES]
    if exact:
        assert got == want
    else:
        assert got == pytest.approx([float(w) for w in want], rel=1e-12)
    assert [val(s, f"faces.{F}.status") for F in PYRAMID_FACES] == ["visible"] * 3 + ["hidden"] * 2


@pytest.mark.parametrize("exact", [True, False])
def test_tiny_coordinates(exact):
    # scaling by 10^-20: N scales by 10^-40, V by 10^-20, V·N by 10^-60: 14e-60, 4e-60, 4e-60, −6e-60, −10e-60
    s = solve(load_problem(ROOT / "problems/backface-pyramid-tiny-coordinates.toml"), exact=exact)
    want = [R(14, 10**60), R(4, 10**60), R(4, 10**60), R(-6, 10**60), R(-10, 10**60)]
    got = [s.value(f"faces.{F}.VdotN") for F in PYRAMID_FACES]
    if exact:
        assert got == want
        assert s.value("faces.AED.N") == (R(1, 10**40),) * 3
    else:
        assert got == pytest.approx([float(w) for w in want], rel=1e-9)
    assert [val(s, f"faces.{F}.status") for F in PYRAMID_FACES] == [SEED[F]["status"] for F in PYRAMID_FACES]
    assert s.warnings == ()          # the seed pyramid has none: no face is taken as inward, the eye is outside


@pytest.mark.parametrize("exact", [True, False])
def test_underflowing_coordinates(exact):
    # scaling by 10^-120: V·N = 14·10^-360, below the smallest double (~4.9e-324): the float
    # product underflows, so the decision must come from exact arithmetic — same verdicts
    pts = {n: tuple(f"{c}e-120" if c else 0 for c in v) for n, v in PYRAMID.items()}
    s = solve(make(points=pts, eye=("5e-120", "5e-120", "5e-120")), exact=exact)
    if exact:
        assert val(s, "faces.AED.VdotN") == R(14, 10**360)
    assert [val(s, f"faces.{F}.status") for F in PYRAMID_FACES] == [SEED[F]["status"] for F in PYRAMID_FACES]


# --------------------------------------------------------------------------- property tests
def _fr_cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _fr_sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def _fr_dot(a, b):
    return sum(x * y for x, y in zip(a, b))


_coord = st.integers(-20, 20)
_point = st.tuples(_coord, _coord, _coord)
_ratio = st.one_of(st.integers(-20, 20).map(Fraction),
                   st.tuples(st.integers(-60, 60), st.integers(1, 12)).map(lambda t: Fraction(*t)))


def _tetra_faces(pts):
    """A non-degenerate tetrahedron P0..P3 with its four faces listed counter-clockwise from outside."""
    names = ["P0", "P1", "P2", "P3"]
    c = tuple(sum(Fraction(p[i]) for p in pts) / 4 for i in range(3))
    faces = []
    for tri in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
        a, b, d = (pts[i] for i in tri)
        n = _fr_cross(_fr_sub(b, a), _fr_sub(d, a))
        out = _fr_dot(n, _fr_sub(a, c)) > 0
        faces.append("".join(names[i] for i in (tri if out else (tri[0], tri[2], tri[1]))))
    return dict(zip(names, pts)), faces


def _assert_float_matches_exact(p):
    ex, fl = solve(p, exact=True), solve(p, exact=False)
    for F in p.given["faces"]:
        Ne, Nf = ex.value(f"faces.{F}.N"), fl.value(f"faces.{F}.N")
        assert isinstance(Ne, Undefined) == isinstance(Nf, Undefined), (F, Ne, Nf)
        assert ex.value(f"faces.{F}.status") == fl.value(f"faces.{F}.status"), F
        if isinstance(Ne, Undefined):
            continue
        Ve = ex.value(f"faces.{F}.V")
        scale = max(abs(float(c)) for c in Ne) or 1.0
        for e_, f_ in zip(Ne, Nf):
            assert isinstance(f_, float)
            assert abs(f_ - float(e_)) <= 1e-9 * scale, (F, Ne, Nf)
        vn_e, vn_f = ex.value(f"faces.{F}.VdotN"), fl.value(f"faces.{F}.VdotN")
        # relative to the size of the terms of V·N (a cancelling sum has no relative accuracy)
        size = max(abs(float(vn_e)), sum(abs(float(v) * float(n)) for v, n in zip(Ve, Ne)), 1e-300)
        assert abs(vn_f - float(vn_e)) <= 1e-9 * size, (F, vn_e, vn_f)
    for part in ("visible", "hidden", "edge_on", "degenerate"):
        assert ex.value(part) == fl.value(part), part
    return ex, fl


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_point, min_size=4, max_size=4), st.tuples(_ratio, _ratio, _ratio),
       st.sampled_from(["to_eye", "from_eye"]), st.sampled_from(["as_listed", "outward"]))
def test_float_path_agrees_with_exact_integer_solids(pts, eye, view, orientation):
    """(a) integer vertices, rational eye: float N and V·N within 1e-9 (relative) of exact."""
    a, b, c, d = pts
    assume(_fr_dot(_fr_cross(_fr_sub(b, a), _fr_sub(c, a)), _fr_sub(d, a)) != 0)   # a real tetrahedron
    points, faces = _tetra_faces(pts)
    _assert_float_matches_exact(make(points=points, faces=faces, eye=eye,
                                     conventions={"view_vector": view, "orientation": orientation}))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(_ratio, _ratio, _ratio), min_size=3, max_size=3), st.tuples(_ratio, _ratio, _ratio))
@example([(Fraction(1, 3), Fraction(0), Fraction(0)), (Fraction(1, 3), Fraction(1), Fraction(0)),
          (Fraction(0), Fraction(0), Fraction(1))], (Fraction(1), Fraction(1), Fraction(1)))
def test_float_path_agrees_with_exact_rational_vertices(tri, eye):
    """(a) with rational vertices: A(1/3,0,0), B(1/3,1,0), C(0,0,1) is well conditioned but crashes."""
    points = {"A": tri[0], "B": tri[1], "C": tri[2]}
    _assert_float_matches_exact(make(points=points, faces=["ABC"], eye=eye))


_deltas = st.sampled_from([Fraction(0), Fraction(1, 2**60), Fraction(-1, 2**60), Fraction(1, 3**40),
                           Fraction(-1, 3**40), Fraction(1, 10**30), Fraction(-1, 10**30), Fraction(1, 7)])


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_point, min_size=4, max_size=4), st.integers(0, 3), _ratio, _ratio, _deltas,
       st.sampled_from(["to_eye", "from_eye"]), st.sampled_from(["edge_on", "hidden", "visible"]),
       st.sampled_from(["as_listed", "outward"]))
def test_float_decisions_equal_exact_near_edge_on(pts, which, s_, t_, delta, view, edge_on, orientation):
    """(b) eye exactly on a face's plane, or off it by a tiny rational: float status = exact status."""
    a, b, c, d = pts
    assume(_fr_dot(_fr_cross(_fr_sub(b, a), _fr_sub(c, a)), _fr_sub(d, a)) != 0)
    points, faces = _tetra_faces(pts)
    F = faces[which]
    v1, v2, v3 = (points[F[i:i + 2]] for i in (0, 2, 4))
    e1, e2 = _fr_sub(v2, v1), _fr_sub(v3, v1)
    n = _fr_cross(e1, e2)
    # P = v1 + s·e1 + t·e2 + δ·n: V = P − v1 and V·N = δ|n|² exactly (the in-plane parts are ⊥ n)
    eye = tuple(Fraction(v1[i]) + s_ * e1[i] + t_ * e2[i] + delta * n[i] for i in range(3))
    p = make(points=points, faces=faces, eye=eye,
             conventions={"view_vector": view, "edge_on": edge_on, "orientation": orientation})
    ex, fl = solve(p, exact=True), solve(p, exact=False)
    vn = val(ex, f"faces.{F}.VdotN")
    expected_vn = delta * _fr_dot(n, n) * (1 if view == "to_eye" else -1)   # the faces are outward already
    assert vn == sp.Rational(expected_vn.numerator, expected_vn.denominator)
    want = ({"edge_on": "edge_on", "hidden": "hidden", "visible": "visible"}[edge_on] if delta == 0
            else "visible" if delta > 0 else "hidden")
    assert val(ex, f"faces.{F}.status") == want
    for G in faces:
        assert val(fl, f"faces.{G}.status") == val(ex, f"faces.{G}.status"), (G, val(ex, f"faces.{G}.VdotN"))
    assert val(fl, "edge_on") == val(ex, "edge_on")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_point, min_size=4, max_size=4), st.integers(0, 3), _deltas, st.integers(-1000, 1000))
@example([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], 0, Fraction(0), 0)
def test_float_decisions_equal_exact_beyond_2_53(pts, which, delta, k):
    """(b) the same with every coordinate moved by 2^60 + k."""
    a, b, c, d = pts
    assume(_fr_dot(_fr_cross(_fr_sub(b, a), _fr_sub(c, a)), _fr_sub(d, a)) != 0)
    points, faces = _tetra_faces(pts)
    F = faces[which]
    v1, v2, v3 = (points[F[i:i + 2]] for i in (0, 2, 4))
    n = _fr_cross(_fr_sub(v2, v1), _fr_sub(v3, v1))
    eye = tuple(Fraction(v1[i]) + delta * n[i] + T + k for i in range(3))
    p = make(points=shifted(points, T + k), faces=faces, eye=eye)
    ex, fl = solve(p, exact=True), solve(p, exact=False)
    for G in faces:
        assert val(fl, f"faces.{G}.status") == val(ex, f"faces.{G}.status")


@pytest.mark.parametrize("k", [0, 1, -1, 12345])
@pytest.mark.parametrize("delta", [Fraction(0), Fraction(1, 2**60), Fraction(-1, 2**60)])
def test_far_eye_on_plane_float_decision(k, delta):
    """The eye beyond 2^53 (the solid small): the plane x + y + z = 1 of AED, moved off by δ·(1,1,1).

    P = (T + k + 1 + δ, −T − k + δ, δ): x + y + z = 1 + 3δ, so V·N(AED) = (P − A)·(1,1,1) = 3δ.
    """
    eye = (Fraction(T + k + 1) + delta, Fraction(-T - k) + delta, delta)
    p = make(eye=eye)
    ex, fl = solve(p), solve(p, exact=False)
    assert val(ex, "faces.AED.VdotN") == sp.Rational(3 * delta.numerator, delta.denominator)
    want = "edge_on" if delta == 0 else ("visible" if delta > 0 else "hidden")
    assert val(ex, "faces.AED.status") == want
    for F in PYRAMID_FACES:
        assert val(fl, f"faces.{F}.status") == val(ex, f"faces.{F}.status"), F


def test_single_triangle_outward_exact():
    # one triangle has no interior: the centroid of its vertices lies in its own plane.
    # A(−3,−2,2), B(1,−3,2), C(2,2,3): N = AB × AC = (4,−1,0) × (5,4,1)
    #   = ((−1)·1 − 0·4, 0·5 − 4·1, 4·4 − (−1)·5) = (−1, −4, 21); c = (0, −1, 7/3)
    #   (A − c)·N = (−3, −1, −1/3)·(−1, −4, 21) = 3 + 4 − 7 = 0: the outward side is unknown, N is kept
    #   V = P − A = (8, 7, 3): V·N = −8 − 28 + 63 = 27: visible
    p = make(points={"A": (-3, -2, 2), "B": (1, -3, 2), "C": (2, 2, 3)}, faces=["ABC"],
             conventions={"orientation": "outward"})
    s = solve(p)
    assert val(s, "faces.ABC.N") == vec(-1, -4, 21)
    assert val(s, "faces.ABC.VdotN") == 27 and val(s, "faces.ABC.status") == "visible"
    assert val(s, "flipped") == []
    assert s.warnings == (("orientation_unknown", ("ABC",)),)


def test_single_triangle_outward_float_matches_exact():
    p = make(points={"A": (-3, -2, 2), "B": (1, -3, 2), "C": (2, 2, 3)}, faces=["ABC"],
             conventions={"orientation": "outward"})
    ex, fl = solve(p), solve(p, exact=False)
    assert val(fl, "flipped") == val(ex, "flipped") == []
    assert val(fl, "faces.ABC.status") == val(ex, "faces.ABC.status") == "visible"


# --- float worked solutions agree with their verdicts near zero (issue 12) ---------------------

def _float_text(problem) -> str:
    from solver.report.text import render_text
    return render_text(solve(problem, exact=False), "en")


def test_float_solution_near_zero_dot_shows_the_exact_numbers():
    # A = 0, B = (1, −1, 0), C = (0, 1, −1): N = AB × AC = (1, 1, 1). P = (0.7, 0.1, −4/5 + 10⁻²⁰):
    # V·N = 0.7 + 0.1 − 0.8 + 10⁻²⁰ = 10⁻²⁰ > 0, visible. In floats 0.7 + 0.1 − 0.8 = −1.11e-16,
    # a sign the bound cannot trust: the verdict and the V·N shown with it both come from the exact run.
    p = make(points={"A": (0, 0, 0), "B": (1, -1, 0), "C": (0, 1, -1)}, faces=["ABC"],
             eye=("0.7", "0.1", "-4/5 + 1e-20"))
    s = solve(p, exact=False)
    assert s.value("faces.ABC.status") == "visible"
    assert s.value("faces.ABC.VdotN") == 1e-20
    assert s.step("faces.ABC.status").inputs["V·N"] == 1e-20
    text = _float_text(p).replace("−", "-")      # the human text prints U+2212 for minus
    assert "1·10⁻²⁰ > 0" in text and "10⁻¹⁶" not in text and "e-16" not in text     # a power of ten as the lecture writes it


def test_float_solution_near_zero_normal_shows_the_exact_normal():
    # A = 0, B = (1, 1, 1), C = (1, 1 + 10⁻¹⁷, 1): N = AB × AC = (1·1 − 1·(1 + 10⁻¹⁷), 1·1 − 1·1,
    # 1·(1 + 10⁻¹⁷) − 1·1) = (−10⁻¹⁷, 0, 10⁻¹⁷); eye (0, 0, 1): V = (0, 0, 1), V·N = 10⁻¹⁷ > 0, visible.
    # In floats 1 + 10⁻¹⁷ rounds to 1 and N to (0, 0, 0): the normal shown is the exact one.
    p = make(points={"A": (0, 0, 0), "B": (1, 1, 1), "C": (1, "1 + 1e-17", 1)}, faces=["ABC"], eye=(0, 0, 1))
    s = solve(p, exact=False)
    assert s.value("faces.ABC.status") == "visible"
    assert s.value("faces.ABC.N") == (-1e-17, 0.0, 1e-17)
    assert s.value("faces.ABC.VdotN") == 1e-17
    assert s.step("faces.ABC.VdotN").inputs["N"] == (-1e-17, 0.0, 1e-17)
    text = _float_text(p).replace("−", "-")
    assert "N = (0, 0, 0)" not in text and "1·10⁻¹⁷ > 0" in text


def test_json_answers_nest_face_names_holding_dots():
    # Unit cube seen from (5, 5, 5): the face named "x=1.0" (X, XY, XYZ, XZ) has N = (0,1,0) × (0,1,1)
    # = (1·1 − 0·1, −(0·1 − 0·0), 0·1 − 1·0) = (1, 0, 0), V = P − X = (4, 5, 5), V·N = 4: visible.
    from solver.report.jsonout import to_json
    faces = {("x=1.0" if k == "x=1" else k): v for k, v in CUBE_FACES.items()}
    answers = to_json(solve(make(points=CUBE, faces=faces, eye=(5, 5, 5))))["answers"]
    assert answers["faces"]["x=1.0"]["N"]["exact"] == "(1, 0, 0)"
    assert answers["faces"]["x=1.0"]["VdotN"]["exact"] == "4"
    assert answers["faces"]["x=1.0"]["status"]["value"] == "visible"
