"""The float path of the three shading topics agrees with the exact path.

``solve(p, exact=False)`` must give every numeric part within 1e-9 relative (1e-12 absolute
near zero) of ``solve(p)``, the same undefined parts, and the same clamping decisions, also
when cos θ is exactly 0 (a light direction built perpendicular to the normal): there the
float computation of cos is ±1e-17-ish noise and the decision must come from exact arithmetic.

Inputs are small integers and rationals (written as "p/q" strings, read exactly), faces are
non-degenerate, and (for the agreement tests) every cos, at the surface and at the vertices,
is bounded away from 0, so the floats are well conditioned.
"""

from __future__ import annotations

import math
from fractions import Fraction as Fr

import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from support import _key, _toml
from solver import Undefined, parse_problem, solve

REL, ABS = 1e-9, 1e-12
SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                           HealthCheck.filter_too_much])


# --- building problems -----------------------------------------------------------------------

def num(x) -> str | int:
    """An int stays an int; a Fraction becomes "p/q" (the solver reads it exactly)."""
    x = Fr(x)
    return int(x) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def make_problem(topic: str, given: dict, conventions: dict | None = None):
    lines = ['id = "t"', f'topic = "{topic}"', 'title = { vi = "t", en = "t" }', "[given]"]
    lines += [f"{_key(k)} = {_toml(v)}" for k, v in given.items()]
    if conventions:
        lines.append("[conventions]")
        lines += [f"{_key(k)} = {_toml(v)}" for k, v in conventions.items()]
    return parse_problem("\n".join(lines) + "\n")


# --- float vector helpers (for filtering only; the solver's answers are checked elsewhere) ----

def fdot(a, b):
    return sum(float(x) * float(y) for x, y in zip(a, b))


def fnorm(a):
    return math.sqrt(fdot(a, a))


def funit(a):
    n = fnorm(a)
    return tuple(float(x) / n for x in a)


def fsub(a, b):
    return tuple(float(x) - float(y) for x, y in zip(a, b))


def lerp(w, a, b):
    return tuple(float(w) * float(x) + (1 - float(w)) * float(y) for x, y in zip(a, b))


def icross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def isub(a, b):
    return tuple(x - y for x, y in zip(a, b))


# --- the comparison ---------------------------------------------------------------------------

def close(e, f, where: str) -> None:
    if isinstance(e, Undefined):
        assert isinstance(f, Undefined) and f.code == e.code, (where, e, f)
        return
    assert not isinstance(f, Undefined), (where, e, f)
    if isinstance(e, tuple):
        assert isinstance(f, tuple) and len(f) == len(e), (where, e, f)
        for i, (x, y) in enumerate(zip(e, f)):
            close(x, y, f"{where}[{i}]")
        return
    if isinstance(e, sp.Basic) and e.is_number:
        ev = float(sp.N(e, 30))
        assert isinstance(f, float), (where, e, f)
        assert math.isfinite(f), (where, e, f)
        assert abs(f - ev) <= max(REL * abs(ev), ABS), (where, e, ev, f)
        return
    assert e == f, (where, e, f)


def assert_agree(p):
    exact, flo = solve(p), solve(p, exact=False)
    assert set(exact.answers) == set(flo.answers)
    for part, e in exact.answers.items():
        close(e, flo.answers[part], part)
    # every clamping remark (cos = 0, cos < 0, specular off) is the same in both paths
    notes_e = {s.name: s.note for s in exact.steps}
    notes_f = {s.name: s.note for s in flo.steps}
    for name, note in notes_f.items():
        if name in notes_e:
            assert note == notes_e[name], (name, notes_e[name], note)
    return exact, flo


# --- strategies ---------------------------------------------------------------------------------

small = st.integers(-4, 4)
vec3 = st.tuples(small, small, small)
nonzero3 = vec3.filter(lambda v: v != (0, 0, 0))
kd_s = st.fractions(min_value=Fr(1, 8), max_value=1, max_denominator=8)
weight_s = st.fractions(min_value=0, max_value=1, max_denominator=10)
# direction components: (text, float value)
COMPONENTS = [(i, float(i)) for i in range(-3, 4)] + [("sqrt(2)", math.sqrt(2)), ("-sqrt(3)", -math.sqrt(3)),
                                                       ("1/2", 0.5), ("2*sqrt(5)", 2 * math.sqrt(5))]
direction_s = st.lists(st.sampled_from(COMPONENTS), min_size=3, max_size=3).filter(
    lambda c: any(v != 0 for _, v in c))
COS_MIN = 0.05


def shading_extras(draw, given):
    given["kd"] = draw(kd_s)
    if draw(st.booleans()):
        given["ambient"] = {"Ia": draw(st.integers(0, 5)), "ka": draw(weight_s)}


def conventions_s(draw):
    return {"clamp": draw(st.booleans()),
            "light_vector": draw(st.sampled_from(["toward_light", "along_rays"])),
            "attenuation": draw(st.sampled_from(["inverse_square", "none"]))}


def light_vec(light, at, along):
    """Float unit vector toward the light (as the solver defines it), for filtering."""
    if "direction" in light:
        d = funit([v for _, v in light["_dir"]])
        return tuple(-c for c in d) if along else d
    return funit(fsub(light["position"], at))


def draw_light(draw, allow_point=True):
    I = draw(st.integers(1, 20))
    if allow_point and draw(st.booleans()):
        return {"intensity": I, "position": list(draw(vec3))}
    comps = draw(direction_s)
    return {"intensity": I, "direction": [t for t, _ in comps], "_dir": comps}


def public(light):
    return {k: v for k, v in light.items() if not k.startswith("_")}


@st.composite
def lambert_problems(draw):
    given: dict = {}
    if draw(st.booleans()):
        A, B, C = draw(vec3), draw(vec3), draw(vec3)
        N = icross(isub(B, A), isub(C, A))
        assume(N != (0, 0, 0))
        given.update(points={"A": list(A), "B": list(B), "C": list(C)}, face="ABC")
        at = tuple(Fr(a + b + c, 3) for a, b, c in zip(A, B, C))
        if draw(st.booleans()):
            at = draw(vec3)
            given["at"] = list(at)
    else:
        N = draw(nonzero3)
        at = draw(vec3)
        given.update(normal=list(N), at=list(at))
    shading_extras(draw, given)
    conv = conventions_s(draw)
    n = funit(N)
    lights = []
    for _ in range(draw(st.integers(1, 3))):
        light = draw_light(draw)
        if "position" in light:
            assume(fnorm(fsub(light["position"], at)) > 0)
        assume(abs(fdot(n, light_vec(light, at, conv["light_vector"] == "along_rays"))) > COS_MIN)
        lights.append(public(light))
    given["lights"] = lights
    return make_problem("lambert", given, conv)


def draw_vertex_lights(draw, normals: dict, positions: dict | None, conv, max_lights=2):
    """Lights whose cos at every vertex normal is bounded away from 0."""
    lights = []
    for _ in range(draw(st.integers(1, max_lights))):
        light = draw_light(draw, allow_point=positions is not None)
        for v, nv in normals.items():
            at = positions[v] if positions else None
            if "position" in light:
                assume(fnorm(fsub(light["position"], at)) > 0)
            assume(abs(fdot(funit(nv), light_vec(light, at, conv["light_vector"] == "along_rays"))) > COS_MIN)
        lights.append(light)
    return lights


@st.composite
def gouraud_problems(draw):
    given: dict = {}
    conv = conventions_s(draw)
    if draw(st.booleans()):
        A, B, C = (draw(st.tuples(st.integers(-5, 5), st.integers(-5, 5))) for _ in range(3))
        assume((B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]) != 0)
        poly = {"A": A, "B": B, "C": C}
        pts = {}
        for i in range(draw(st.integers(1, 3))):
            a, b, c = draw(st.integers(0, 5)), draw(st.integers(0, 5)), draw(st.integers(0, 5))
            assume(a + b + c > 0)
            pts[f"P{i}"] = [Fr(a * A[k] + b * B[k] + c * C[k], a + b + c) for k in range(2)]
    else:
        x0, y0 = draw(small), draw(small)
        w, h = draw(st.integers(1, 5)), draw(st.integers(1, 5))
        poly = {"A": (x0, y0), "B": (x0 + w, y0), "C": (x0 + w, y0 + h), "D": (x0, y0 + h)}
        pts = {f"P{i}": [x0 + w * draw(weight_s), y0 + h * draw(weight_s)] for i in range(draw(st.integers(1, 3)))}
        if draw(st.booleans()):
            conv["interpolation"] = "bilinear"
    given["polygon"] = {k: list(v) for k, v in poly.items()}
    if draw(st.booleans()):
        given["intensities"] = {k: draw(st.fractions(min_value=0, max_value=10, max_denominator=8)) for k in poly}
    else:
        normals = {k: draw(nonzero3) for k in poly}
        given["normals"] = {k: list(v) for k, v in normals.items()}
        shading_extras(draw, given)
        given["lights"] = [public(l) for l in draw_vertex_lights(draw, normals, None, conv)]
    if len(pts) == 1:
        given["point"] = pts["P0"]
    else:
        given["points"] = pts
    return make_problem("gouraud", given, conv)


@st.composite
def gouraud_mesh_problems(draw):
    """A strip of two quads ABCD, BEFC with random heights; shade ABCD at a few points."""
    z = {k: draw(st.integers(0, 3)) for k in "ABCDEF"}
    xy = {"A": (0, 0), "B": (2, 0), "C": (2, 2), "D": (0, 2), "E": (4, 0), "F": (4, 2)}
    points = {k: (x, y, z[k]) for k, (x, y) in xy.items()}
    faces = ["ABC", "ACD", "BEF", "BFC"]
    conv = conventions_s(draw)
    mean = draw(st.booleans())
    if mean:
        conv["vertex_normal"] = "mean"
    # the vertex normals, in floats, to keep every vertex cos away from 0
    units = {F: funit(icross(isub(points[F[1]], points[F[0]]), isub(points[F[2]], points[F[0]]))) for F in faces}
    vn = {}
    for v in "ABCD":
        adj = [units[F] for F in faces if v in F]
        s = tuple(sum(u[i] for u in adj) for i in range(3))
        vn[v] = tuple(c / len(adj) for c in s) if mean else funit(s)
    lights = []
    for _ in range(draw(st.integers(1, 2))):
        light = draw_light(draw, allow_point=True)
        for v in "ABCD":
            if "position" in light:
                assume(fnorm(fsub(light["position"], points[v])) > 0)
            L = light_vec(light, points[v], conv["light_vector"] == "along_rays")
            assume(abs(fdot(vn[v], L)) > COS_MIN)
        lights.append(public(light))
    shade = {f"P{i}": [2 * draw(weight_s), 2 * draw(weight_s)] for i in range(draw(st.integers(1, 3)))}
    given = {"points": {k: list(v) for k, v in points.items()}, "faces": faces, "face": "ABCD",
             "lights": lights, "shade_points": shade}
    shading_extras(draw, given)
    return make_problem("gouraud", given, conv)


@st.composite
def phong_problems(draw):
    conv = conventions_s(draw)
    w, h = draw(st.integers(1, 5)), draw(st.integers(1, 5))
    three_d = draw(st.booleans())
    xy = {"A": (0, 0), "B": (w, 0), "C": (w, h), "D": (0, h)}
    poly = {k: (x, y, 0) if three_d else (x, y) for k, (x, y) in xy.items()}
    normals = {k: (draw(st.integers(-3, 3)), draw(st.integers(-3, 3)), draw(st.integers(1, 4))) for k in poly}
    given = {"polygon": {k: list(v) for k, v in poly.items()}, "normals": {k: list(v) for k, v in normals.items()}}
    if draw(st.booleans()):
        if draw(st.booleans()):
            conv["phong_ratios"] = "segment_ratios"
            ratios = {k: draw(st.fractions(min_value=0, max_value=5, max_denominator=6)) for k in "mnx"}
            wts = {k: 1 / (1 + r) for k, r in ratios.items()}
        else:
            ratios = {k: draw(weight_s) for k in "mnx"}
            wts = dict(ratios)
        given["ratios"] = ratios
    else:
        fx, fy = draw(weight_s), draw(weight_s)
        given["point"] = [w * fx, h * fy]
        # rectangle: m = n = weight of A (resp. B) = 1 − fy; x = MQ/PQ = 1 − fx
        # (on a vertex or an edge the solver shrinks the span; the agreement must hold anyway)
        wts = {"m": 1 - fy, "n": 1 - fy, "x": 1 - fx}
    un = {k: funit(v) for k, v in normals.items()}
    nP, nQ = lerp(wts["m"], un["A"], un["D"]), lerp(wts["n"], un["B"], un["C"])
    nM = funit(lerp(wts["x"], nP, nQ))
    pos = {k: tuple(map(float, v)) for k, v in poly.items()} if three_d else None
    M3 = None
    if three_d:
        M3 = lerp(wts["x"], lerp(wts["m"], pos["A"], pos["D"]), lerp(wts["n"], pos["B"], pos["C"]))
    lights = draw_vertex_lights(draw, normals, pos, conv)
    for light in lights:
        if "position" in light:
            assume(fnorm(fsub(light["position"], M3)) > 1e-3)
        assume(abs(fdot(nM, light_vec(light, M3, conv["light_vector"] == "along_rays"))) > COS_MIN)
    if draw(st.booleans()):
        viewer = draw(nonzero3)
        V = funit(viewer)
        for light in lights:
            L = light_vec(light, M3, conv["light_vector"] == "along_rays")
            c = fdot(nM, L)
            Rv = tuple(2 * c * a - b for a, b in zip(nM, L))
            assume(abs(fdot(Rv, V)) > COS_MIN)
        given["specular"] = {"ks": draw(weight_s), "shininess": draw(st.integers(1, 5)), "viewer": list(viewer)}
    given["lights"] = [public(l) for l in lights]
    shading_extras(draw, given)
    return make_problem("phong", given, conv)


# --- agreement -----------------------------------------------------------------------------------

@SETTINGS
@given(lambert_problems())
def test_lambert_float_agrees(p):
    assert_agree(p)


@SETTINGS
@given(gouraud_problems())
def test_gouraud_float_agrees(p):
    assert_agree(p)


@SETTINGS
@given(gouraud_mesh_problems())
def test_gouraud_mesh_float_agrees(p):
    assert_agree(p)


@SETTINGS
@given(phong_problems())
def test_phong_float_agrees(p):
    assert_agree(p)


# --- decisions at cos exactly 0 ------------------------------------------------------------------

def _is_exact_zero(x) -> bool:
    return x == 0 or sp.simplify(x) == 0


@SETTINGS
@given(A=vec3, B=vec3, C=vec3, u=nonzero3, sign=st.sampled_from([1, -1]), clamp=st.booleans(),
       point=st.booleans(), along=st.booleans())
def test_lambert_cos_exactly_zero(A, B, C, u, sign, clamp, point, along):
    # The light direction N × u (or a point light at centroid + N × u) is perpendicular to N.
    N = icross(isub(B, A), isub(C, A))
    assume(N != (0, 0, 0))
    d = tuple(sign * c for c in icross(N, u))
    assume(d != (0, 0, 0))
    given = {"points": {"A": list(A), "B": list(B), "C": list(C)}, "face": "ABC", "kd": "1/2"}
    if point:
        at = [Fr(a + b + c, 3) for a, b, c in zip(A, B, C)]
        light = {"intensity": 7, "position": [a + x for a, x in zip(at, d)]}
    else:
        light = {"intensity": 7, "direction": list(d)}
    # a second, well-lit light keeps I away from 0
    given["lights"] = [light, {"intensity": 3, "direction": [(-1 if along else 1) * c for c in N]}]
    p = make_problem("lambert", given, {"clamp": clamp, "light_vector": "along_rays" if along else "toward_light"})
    exact, flo = assert_agree(p)
    assert _is_exact_zero(exact.value("cos.1"))
    assert exact.value("diffuse.1") == 0 and flo.value("diffuse.1") == 0.0
    assert exact.step("diffuse.1").note == flo.step("diffuse.1").note == "light_perpendicular"


@SETTINGS
@given(A=vec3, B=vec3, C=vec3, u=nonzero3, sign=st.sampled_from([1, -1]), clamp=st.booleans(),
       k=st.integers(1, 3))
def test_lambert_cos_tiny_sign_matches(A, B, C, u, sign, clamp, k):
    # direction = (N × u)·10^6 ± k·N: cos = ±k|N|²/(|N||d|), tiny but not 0; the sign decides clamping.
    N = icross(isub(B, A), isub(C, A))
    assume(N != (0, 0, 0))
    perp = icross(N, u)
    assume(perp != (0, 0, 0))
    d = tuple(10**6 * a + sign * k * b for a, b in zip(perp, N))
    given = {"points": {"A": list(A), "B": list(B), "C": list(C)}, "face": "ABC", "kd": 1,
             "lights": [{"intensity": 1, "direction": list(d)}]}
    exact, flo = assert_agree(make_problem("lambert", given, {"clamp": clamp}))
    c = exact.value("cos.1")
    assert (c > 0) == (sign > 0)
    if clamp and sign < 0:
        assert exact.value("diffuse.1") == 0 and flo.value("diffuse.1") == 0.0
    else:
        assert (flo.value("diffuse.1") > 0) == (sign > 0)


@SETTINGS
@given(N=nonzero3, u=nonzero3, others=st.lists(nonzero3, min_size=2, max_size=2), clamp=st.booleans())
def test_gouraud_vertex_cos_exactly_zero(N, u, others, clamp):
    # Normals form on the triangle A(0,0) B(4,0) C(0,4): vertex A's normal N is perpendicular
    # to the light N × u, so vertex_I.A = 0 exactly (no ambient); vertex B, C as they come.
    d = icross(N, u)
    assume(d != (0, 0, 0))
    for v in others:
        assume(abs(fdot(funit(v), funit(d))) > COS_MIN)
    given = {"polygon": {"A": [0, 0], "B": [4, 0], "C": [0, 4]},
             "normals": {"A": list(N), "B": list(others[0]), "C": list(others[1])}, "kd": 1,
             "lights": [{"intensity": 2, "direction": list(d)}], "points": {"P": [1, 1], "Q": [0, 0]}}
    exact, flo = assert_agree(make_problem("gouraud", given, {"clamp": clamp}))
    assert exact.value("vertex_I.A") == 0 and flo.value("vertex_I.A") == 0.0
    assert flo.value("I.Q") == 0.0
    assert exact.step("vertex.A.diffuse.1").note == flo.step("vertex.A.diffuse.1").note == "light_perpendicular"


# unit vectors with rational components: normalization is exact, so N_M is rational
PYTH = [(3, 0, 4), (0, 3, 4), (2, 3, 6), (1, 4, 8), (2, 6, 9), (4, 4, 7), (1, 2, 2), (2, 1, 2), (6, 2, 3),
        (-2, 3, 6), (3, -4, 12), (0, 0, 1)]
PYTH_LEN = {v: math.isqrt(sum(c * c for c in v)) for v in PYTH}


@SETTINGS
@given(normals=st.lists(st.sampled_from(PYTH), min_size=4, max_size=4),
       m=weight_s, n=weight_s, x=weight_s, u=nonzero3, spec=st.booleans(), clamp=st.booleans())
def test_phong_cos_exactly_zero(normals, m, n, x, u, spec, clamp):
    # N_M = x(m nA + (1−m) nD) + (1−x)(n nB + (1−n) nC) is rational; the light N_M' × u (N_M' = N_M
    # scaled to integers) is perpendicular to it: cos = 0, diffuse 0, specular 0.
    un = {k: tuple(Fr(c, PYTH_LEN[v]) for c in v) for k, v in zip("ABCD", normals)}
    NP = tuple(m * a + (1 - m) * b for a, b in zip(un["A"], un["D"]))
    NQ = tuple(n * a + (1 - n) * b for a, b in zip(un["B"], un["C"]))
    NM = tuple(x * a + (1 - x) * b for a, b in zip(NP, NQ))
    assume(any(c != 0 for c in NM))
    den = math.lcm(*(c.denominator for c in NM))
    NMi = tuple(int(c * den) for c in NM)
    d = icross(NMi, u)
    assume(d != (0, 0, 0))
    given = {"polygon": {"A": [0, 0], "B": [4, 0], "C": [4, 4], "D": [0, 4]},
             "normals": {k: list(v) for k, v in zip("ABCD", normals)}, "kd": "1/2",
             "ratios": {"m": m, "n": n, "x": x}, "lights": [{"intensity": 5, "direction": list(d)}]}
    if spec:
        given["specular"] = {"ks": "1/2", "shininess": 3, "viewer": [-c for c in d]}   # R = −L: R·V > 0
    exact, flo = assert_agree(make_problem("phong", given, {"clamp": clamp}))
    assert _is_exact_zero(exact.value("cos"))
    assert exact.value("I") == 0 and flo.value("I") == 0.0
    assert exact.step("diffuse.1").note == flo.step("diffuse.1").note == "light_perpendicular"
    if spec:
        assert exact.value("specular.1") == 0 and flo.value("specular.1") == 0.0


# --- known bugs and regressions (deterministic reproductions) -------------------------------------------------

def test_float_perpendicular_with_radicals_is_zero():
    # N = (1,1,1), ℓ = (√2, √3, −√2−√3): N·ℓ = 0 exactly.
    p = make_problem("lambert", {"points": {"A": [0, 0, 1], "B": [1, 0, 0], "C": [0, 1, 0]}, "face": "ABC",
                                 "kd": "1/4", "lights": [{"intensity": 9, "direction": ["sqrt(2)", "sqrt(3)",
                                                                                        "-sqrt(2)-sqrt(3)"]}]})
    flo = solve(p, exact=False)
    assert flo.value("diffuse.1") == 0.0 and flo.value("I") == 0.0
    assert flo.step("diffuse.1").note == "light_perpendicular"


def test_float_face_beyond_2_53():
    """Regression: solver.arith.Uncertain used to escape from solve(exact=False) (first_noncollinear ran
    outside any step, so there was no exact fallback)."""
    # A(2^60,0,0) B(2^60+1,0,0) C(2^60,1,1): AB = (1,0,0), AC = (0,1,1), N = (0,−1,1); light +z:
    # cos = 1/√2, I = √2/2.
    big = 2**60
    p = make_problem("lambert", {"points": {"A": [big, 0, 0], "B": [big + 1, 0, 0], "C": [big, 1, 1]},
                                 "face": "ABC", "kd": 1, "lights": [{"intensity": 1, "direction": [0, 0, 1]}]})
    assert solve(p).value("N") == (0, -1, 1)
    assert solve(p, exact=False).value("I") == pytest.approx(math.sqrt(2) / 2)


def test_float_gouraud_mesh_beyond_2_53():
    """Regression: the same Uncertain escape in the Gouraud mesh form."""
    # The two-face mesh of tests/test_gouraud.py shifted by 2^60 in x (normals unchanged):
    # P = (2^60 + 1, 1): I = 5/2 + 3√10/4.
    big = 2**60
    pts = {"A": [big, 0, 0], "B": [big + 2, 0, 0], "C": [big + 2, 2, 0], "D": [big, 2, 0],
           "E": [big + 6, 0, 3], "F": [big + 6, 2, 3]}
    p = make_problem("gouraud", {"points": pts, "faces": ["ABCD", "BEFC"], "face": "ABCD", "kd": "1/2",
                                 "lights": [{"intensity": 10, "direction": [0, 0, 1]}], "point": ["2^60+1", 1]})
    assert solve(p, exact=False).value("I") == pytest.approx(2.5 + 3 * math.sqrt(10) / 4)
