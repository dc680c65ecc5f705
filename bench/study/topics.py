"""Finding 1: per topic, four ways to compute, on a typical and an adversarial batch.

exact     the solver, sympy numbers (the reference every error is measured against)
bounded   the solver's error-bounded float path (``exact=False``): decisions it cannot
          settle, and values whose bound is loose, are taken from an exact run
float64   plain numpy float64, vectorized over the batch, no bounds (the thing measured against)
float32   the same numpy code in float32

Problems are TOML texts given to the solver's own loader; the numpy baselines read the same
numbers (nearest float of each decimal, as any float program would). A value's relative error
is |approx − exact| / |exact|, capped at 1 (a wrong sign, or a nonzero answer for an exact 0,
counts as 1). A decision (a face's status, the surface seen at a pixel, the sort order, the
clamp of cos θ, read from the intensity) is wrong when it differs from the exact one. A sign
flip is a value (or vector component) whose sign differs from the exact value's: near a
verdict it would print a number that contradicts it.
"""

from __future__ import annotations

import math
import random
import time
from dataclasses import dataclass

import numpy as np
import sympy as sp
import tomli_w
from sympy.core.cache import clear_cache

from solver import parse_problem, solve
from solver import floatbatch
from solver.solve import derive, derive_many

METHODS = ("exact", "bounded", "float64", "float32")


# --- numbers -----------------------------------------------------------------------------------

def dec(x: float, digits: int = 17) -> float:
    """A float whose shortest decimal (what TOML writes) has at most ``digits`` significant
    digits: the solver reads that decimal exactly, numpy reads its nearest float."""
    return float(f"{x:.{digits}g}")


def rint(rng, lo=-9, hi=9) -> int:
    return rng.randint(lo, hi)


def unit_perp(v):
    """Some vector perpendicular to v (integer components when v's are integers)."""
    a, b, c = v
    return (b, -a, 0) if (a, b) != (0, 0) else (0, c, -b)


def exact_float(v) -> float:
    return float(sp.N(v, 30))


# --- one topic ---------------------------------------------------------------------------------

@dataclass
class Topic:
    name: str
    values: tuple          # part-name templates of numeric values compared
    decisions: tuple       # part-name templates of decisions compared
    typical: object        # rng -> given
    adversarial: tuple     # (label, rng -> given) kinds, cycled
    plain: object          # (list of given, dtype) -> list of {part: value}
    ask: tuple | None = None
    share: float = 1.0      # of the batch size: Phong's exact run costs ~0.3 s a problem (nested radicals)

    def toml(self, i: int, given: dict) -> str:
        doc = {"id": f"{self.name}-{i}", "topic": self.name, "title": {"vi": "t", "en": "t"}, "given": given}
        if self.ask:
            doc["ask"] = list(self.ask)
        return tomli_w.dumps(doc)


def arr(givens, key, dtype):
    return np.array([g[key] for g in givens], dtype=dtype)


def _norm(v):
    return np.sqrt((v * v).sum(-1))


# vectors ---------------------------------------------------------------------------------------

def vec_typical(rng):
    return {"a": [rint(rng) for _ in range(3)] or [1, 0, 0], "b": [rint(rng) for _ in range(3)]}


def vec_nearly_perpendicular(rng):
    a = [rint(rng, 1, 9), rint(rng), rint(rng)]
    b = [c + 1e-15 * rng.uniform(-3, 3) * 10 for c in unit_perp(a)]
    return {"a": a, "b": [dec(c) for c in b]}


def vec_huge(rng):
    base = 1e15
    return {"a": [dec(base + rng.randint(1, 9) / 10) for _ in range(2)] + [dec(rng.uniform(-1, 1), 3)],
            "b": [dec(base + rng.randint(1, 9) / 10) for _ in range(2)] + [dec(rng.uniform(-1, 1), 3)]}


def vec_nearly_parallel(rng):
    a = [rint(rng, 1, 9), rint(rng, 1, 9), rint(rng, 1, 9)]
    return {"a": a, "b": [dec(c * 3 + rng.uniform(-1, 1) * 1e-13) for c in a]}


def vec_plain(givens, dtype):
    a, b = arr(givens, "a", dtype), arr(givens, "b", dtype)
    dot = (a * b).sum(-1)
    cross = np.cross(a, b)
    with np.errstate(all="ignore"):
        cos = dot / (_norm(a) * _norm(b))
        angle = np.degrees(np.arccos(np.clip(cos, -1, 1)))
    return [{"dot": dot[i], "cross": tuple(cross[i]), "cos": cos[i], "angle_deg": angle[i]} for i in range(len(givens))]


# back-face --------------------------------------------------------------------------------------

TETRA_FACES = ("ABC", "ACD", "ADB", "BDC")


def tetra(rng, scale=9):
    while True:
        pts = {k: [rint(rng, -scale, scale) for _ in range(3)] for k in "ABCD"}
        m = np.array([np.subtract(pts[k], pts["A"]) for k in "BCD"], dtype=float)
        if abs(np.linalg.det(m)) > 1:
            return pts


def bf_typical(rng):
    return {"points": tetra(rng), "faces": list(TETRA_FACES), "eye": [rint(rng, -30, 30) for _ in range(3)]}


def bf_eye_near_plane(rng, offset=0.0, fractional=True):
    """The eye within ~1e-16 (relative) of face ABC's plane: V·N nearly 0. With fractional
    plane coordinates the eye is off the plane by its decimals' rounding only (17 digits)."""
    pts = tetra(rng)
    A, B, C = (np.array(pts[k], dtype=float) for k in "ABC")
    N = np.cross(B - A, C - A)
    if fractional:
        s_, t_ = rng.uniform(-3, 3), rng.uniform(-3, 3)
    else:
        s_, t_ = rng.randint(2, 6), rng.randint(2, 6)
    P = A + s_ * (B - A) + t_ * (C - A)
    eye = P + N * offset * rng.choice((-1, 1)) * rng.uniform(0.1, 5)
    return {"points": pts, "faces": list(TETRA_FACES), "eye": [dec(c) for c in eye]}


def bf_eye_in_plane(rng):
    return bf_eye_near_plane(rng, offset=0.0, fractional=False)


def bf_huge(rng):
    """Coordinates at 1e15 with unit features (decimal tenths, not representable)."""
    pts = tetra(rng)
    shift = 1e15
    return {"points": {k: [dec(shift + c + rng.randint(1, 9) / 10) for c in v] for k, v in pts.items()},
            "faces": list(TETRA_FACES), "eye": [dec(shift + rint(rng, -30, 30) + 0.3) for _ in range(3)]}


def bf_collinear(rng):
    """Face ABC nearly collinear: C within 1e-13 of the line AB."""
    pts = tetra(rng)
    A, B = np.array(pts["A"]), np.array(pts["B"])
    C = A + 2 * (B - A) + rng.uniform(-1, 1) * 1e-13
    pts["C"] = [dec(c) for c in C]
    return {"points": pts, "faces": list(TETRA_FACES), "eye": [rint(rng, -30, 30) for _ in range(3)]}


def bf_plain(givens, dtype):
    out = []
    pts = np.array([[g["points"][k] for k in "ABCD"] for g in givens], dtype=dtype)   # n x 4 x 3
    eye = arr(givens, "eye", dtype)
    idx = {k: i for i, k in enumerate("ABCD")}
    res = {}
    for F in TETRA_FACES:
        v1, v2, v3 = (pts[:, idx[c]] for c in F)
        N = np.cross(v2 - v1, v3 - v1)
        vdn = ((eye - v1) * N).sum(-1)
        zero_n = ~N.any(-1)
        status = np.where(zero_n, "degenerate", np.where(vdn > 0, "visible", np.where(vdn == 0, "edge_on", "hidden")))
        res[F] = (N, vdn, status)
    for i in range(len(givens)):
        row = {}
        for F, (N, vdn, status) in res.items():
            row[f"faces.{F}.N"] = tuple(N[i])
            row[f"faces.{F}.VdotN"] = vdn[i]
            row[f"faces.{F}.status"] = str(status[i])
        out.append(row)
    return out


# depth buffer -----------------------------------------------------------------------------------

def zb_typical(rng):
    planes = {}
    for S in ("P1", "P2"):
        planes[S] = {"A": rint(rng), "B": rint(rng), "C": rint(rng, 1, 9), "D": rint(rng, -40, 40)}
    return {"planes": planes, "pixels": [[rint(rng, 0, 15), rint(rng, 0, 15)]]}


def zb_nearly_parallel(rng, gap=2.0 ** -50):
    """P2 = P1 moved by ~1e-15 relative in depth (D·(1 ± 2⁻⁵⁰), exact in binary): the two z
    differ in the 15th digit; A and B have 17-digit decimals, so Ax + By rounds."""
    p = {"A": dec(rng.uniform(-9, 9)), "B": dec(rng.uniform(-9, 9)), "C": rint(rng, 1, 9), "D": rint(rng, 10, 40) * rng.choice((-1, 1))}
    q = dict(p, D=p["D"] * (1 + gap * rng.choice((-1, 1))))
    return {"planes": {"P1": p, "P2": q}, "pixels": [[rint(rng, 0, 15), rint(rng, 0, 15)]]}


def zb_tie(rng):
    return zb_nearly_parallel(rng, gap=0.0)


def zb_huge(rng):
    big = 1e15
    planes = {S: {"A": dec(rint(rng) + 0.1), "B": dec(rint(rng) + 0.3), "C": rint(rng, 1, 9),
                  "D": dec(-big + rint(rng, -40, 40) + 0.7)} for S in ("P1", "P2")}
    return {"planes": planes, "pixels": [[rint(rng, 0, 15), rint(rng, 0, 15)]]}


def zb_pixel(g):
    x, y = g["pixels"][0]
    return f"{x},{y}"


def zb_plain(givens, dtype):
    out = []
    xy = np.array([g["pixels"][0] for g in givens], dtype=dtype)
    z = {}
    for S in ("P1", "P2"):
        A, B, C, D = (np.array([g["planes"][S][k] for g in givens], dtype=dtype) for k in "ABCD")
        z[S] = -(A * xy[:, 0] + B * xy[:, 1] + D) / C
    seen = np.where(z["P2"] < z["P1"], "P2", "P1")       # the depth test "<": a tie keeps the first drawn
    for i, g in enumerate(givens):
        px = zb_pixel(g)
        out.append({f"z.P1.{px}": z["P1"][i], f"z.P2.{px}": z["P2"][i], f"visible.{px}": str(seen[i])})
    return out


# depth sort --------------------------------------------------------------------------------------

DS_NAMES = ("R", "S", "T")


def ds_triangle(rng, z0, spread=3, dz=lambda: 0):
    cx, cy = rng.uniform(0, 20), rng.uniform(0, 20)
    return [[dec(cx + rng.uniform(-spread, spread), 4), dec(cy + rng.uniform(-spread, spread), 4), dec(z0 + dz(), 17)]
            for _ in range(3)]


def ds_typical(rng):
    return {"polygons": {S: ds_triangle(rng, rng.uniform(1, 20), dz=lambda: rng.uniform(-2, 2)) for S in DS_NAMES}}


def ds_huge(rng):
    """z at 1e15 with features of a tenth: average keys differ by less than the float spacing."""
    return {"polygons": {S: ds_triangle(rng, 1e15, dz=lambda: rng.randint(0, 9) / 10) for S in DS_NAMES}}


def ds_near_ties(rng):
    base = rng.uniform(1, 20)
    return {"polygons": {S: ds_triangle(rng, base, dz=lambda: rng.choice((-1, 0, 1)) * rng.uniform(0.3, 3) * 1e-16 * base) for S in DS_NAMES}}


def ds_ties(rng):
    z = rint(rng, 1, 20)
    return {"polygons": {S: ds_triangle(rng, z, dz=lambda: rng.choice((-1, 0, 1))) for S in DS_NAMES}}


def ds_plain(givens, dtype):
    z = np.array([[[v[2] for v in g["polygons"][S]] for S in DS_NAMES] for g in givens], dtype=dtype)
    keys = z.mean(-1)
    order = np.argsort(-keys, axis=1, kind="stable")     # far to near, ties in listed order
    return [{**{f"key.{S}": keys[i, j] for j, S in enumerate(DS_NAMES)}, "sorted": [DS_NAMES[j] for j in order[i]]}
            for i in range(len(givens))]


# Lambert -----------------------------------------------------------------------------------------

def lam_typical(rng):
    pts = tetra(rng)
    return {"points": {k: pts[k] for k in "ABC"}, "face": "ABC", "kd": dec(rng.uniform(0.1, 1), 2),
            "lights": [{"intensity": rint(rng, 1, 10), "direction": [rint(rng) for _ in range(2)] + [rint(rng, 1, 9)]}]}


def lam_grazing(rng, offset=0.0):
    """Light direction within ~1e-16 of the face's plane (its decimals' rounding): cos θ nearly
    0, the clamp undecided."""
    g = lam_typical(rng)
    A, B, C = (np.array(g["points"][k], dtype=float) for k in "ABC")
    N = np.cross(B - A, C - A)
    L = rng.uniform(1, 5) * (B - A) + rng.uniform(-5, 5) * (C - A) + N * offset * rng.choice((-1, 1)) * rng.uniform(0.1, 9)
    g["lights"][0]["direction"] = [dec(c) for c in L]
    return g


def lam_huge(rng):
    g = lam_typical(rng)
    g["points"] = {k: [dec(1e15 + c + rng.randint(1, 9) / 10) for c in v] for k, v in g["points"].items()}
    return g


def lam_collinear(rng):
    g = lam_typical(rng)
    A, B = np.array(g["points"]["A"]), np.array(g["points"]["B"])
    g["points"]["C"] = [dec(c) for c in A + 3 * (B - A) + rng.uniform(-1, 1) * 1e-12]
    return g


def lam_plain(givens, dtype):
    P = np.array([[g["points"][k] for k in "ABC"] for g in givens], dtype=dtype)
    L = np.array([g["lights"][0]["direction"] for g in givens], dtype=dtype)
    kd, Il = arr(givens, "kd", dtype), np.array([g["lights"][0]["intensity"] for g in givens], dtype=dtype)
    N = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    with np.errstate(all="ignore"):
        n = N / _norm(N)[:, None]
        cos = (n * L).sum(-1) / _norm(L)
        I = Il * kd * np.maximum(cos, 0)
    return [{"n": tuple(n[i]), "cos.1": cos[i], "I": I[i], "clamp": _clamp(I[i])} for i in range(len(givens))]


def _sign(x) -> int:
    return 0 if x == 0 else (1 if x > 0 else -1) if x == x else 99


def _clamp(I) -> str:
    """The clamp's verdict as the intensity shows it (no ambient term in these batches):
    I = 0 when max(0, cos θ) clamped the diffuse term (or cos θ = 0)."""
    if hasattr(I, "code") or I is None or (isinstance(I, float) and I != I):
        return "undefined"
    return "clamped" if I == 0 else "lit"


# Gouraud -----------------------------------------------------------------------------------------

def gou_triangle(rng, shift=0.0):
    while True:
        V = {k: [rint(rng, 0, 20), rint(rng, 0, 20)] for k in "ABC"}
        a, b, c = (np.array(V[k], dtype=float) for k in "ABC")
        area = np.cross(b - a, c - a)
        ys = sorted(v[1] for v in V.values())
        if abs(area) >= 4 and ys[0] < ys[1] < ys[2]:
            break
    w = np.array([rng.uniform(0.1, 1) for _ in range(3)])
    w /= w.sum()
    pt = w[0] * a + w[1] * b + w[2] * c
    return V, pt


def gou_given(V, pt, rng, shift=0.0, digits=6):
    return {"polygon": {k: [dec(shift + c) for c in v] for k, v in V.items()},
            "intensities": {k: rint(rng, 0, 10) for k in V},
            "point": [dec(shift + pt[0], digits), dec(shift + pt[1], digits)]}


def gou_typical(rng):
    V, pt = gou_triangle(rng)
    return gou_given(V, pt, rng)


def gou_near_vertex(rng):
    """The scan line within ~1e-15 (relative) of the middle vertex's y."""
    V, pt = gou_triangle(rng)
    ymid = sorted(v[1] for v in V.values())[1]
    mid = next(v for v in V.values() if v[1] == ymid)
    xs = [v[0] for v in V.values()]
    g = gou_given(V, pt, rng)
    g["point"] = [dec((min(xs) + max(xs) + mid[0]) / 3, 6), dec(ymid * (1 + rng.choice((-1, 1)) * 3e-15))]
    return g


def gou_huge(rng):
    V, pt = gou_triangle(rng)
    return gou_given(V, pt, rng, shift=1e15 + 0.1, digits=17)


def gou_plain(givens, dtype):
    P = np.array([[g["polygon"][k] for k in "ABC"] for g in givens], dtype=dtype)
    I = np.array([[g["intensities"][k] for k in "ABC"] for g in givens], dtype=dtype)
    p = arr(givens, "point", dtype)
    a, b, c = P[:, 0], P[:, 1], P[:, 2]
    # the linear interpolation over a triangle (what the slides' scan line gives, in barycentric form)
    area = np.cross(b - a, c - a)
    with np.errstate(all="ignore"):
        wb = np.cross(p - a, c - a) / area
        wc = np.cross(b - a, p - a) / area
        val = I[:, 0] * (1 - wb - wc) + I[:, 1] * wb + I[:, 2] * wc
    return [{"I": val[i]} for i in range(len(givens))]


# Phong -------------------------------------------------------------------------------------------

QUAD = {"A": [0, 0], "B": [4, 0], "C": [4, 4], "D": [0, 4]}


def ph_typical(rng):
    normals = {k: [rint(rng, -3, 3), rint(rng, -3, 3), rint(rng, 1, 9)] for k in "ABCD"}
    return {"polygon": QUAD, "normals": normals, "kd": dec(rng.uniform(0.1, 1), 2),
            "lights": [{"intensity": rint(rng, 1, 10), "direction": [rint(rng) for _ in range(2)] + [rint(rng, 1, 9)]}],
            "ratios": {k: dec(rng.uniform(0.05, 0.95), 2) for k in ("m", "n", "x")}}


def ph_grazing(rng):
    """All four normals equal: N_M is that normal; the light within ~1e-16 of the surface."""
    g = ph_typical(rng)
    nrm = np.array([rint(rng, -3, 3), rint(rng, -3, 3), rint(rng, 1, 9)], dtype=float)
    g["normals"] = {k: [int(c) for c in nrm] for k in "ABCD"}
    u = np.cross(nrm, [1.0, 0.0, 0.0] if abs(nrm[0]) < abs(nrm[2]) else [0.0, 0.0, 1.0])
    v = np.cross(nrm, u)
    L = rng.uniform(1, 5) * u + rng.uniform(-5, 5) * v          # in the surface up to its decimals' rounding
    g["lights"][0]["direction"] = [dec(c) for c in L]
    return g


def ph_near_zero_normal(rng):
    """N_A and N_D nearly opposite with m = 1/2: N_P (and N_M) nearly zero, its direction ill-defined."""
    g = ph_typical(rng)
    nA = [rint(rng, -3, 3), rint(rng, -3, 3), rint(rng, 1, 9)]
    g["normals"]["A"] = nA
    g["normals"]["D"] = [dec(-c * (1 + 1e-14 * rng.uniform(-1, 1))) for c in nA]
    g["normals"]["B"], g["normals"]["C"] = list(nA), [dec(-c * (1 + 1e-14 * rng.uniform(-1, 1))) for c in nA]
    g["ratios"] = {"m": 0.5, "n": 0.5, "x": dec(rng.uniform(0.05, 0.95), 2)}
    return g


def ph_plain(givens, dtype):
    nrm = np.array([[g["normals"][k] for k in "ABCD"] for g in givens], dtype=dtype)
    L = np.array([g["lights"][0]["direction"] for g in givens], dtype=dtype)
    kd, Il = arr(givens, "kd", dtype), np.array([g["lights"][0]["intensity"] for g in givens], dtype=dtype)
    m, n, x = (np.array([g["ratios"][k] for g in givens], dtype=dtype)[:, None] for k in "mnx")
    with np.errstate(all="ignore"):
        u = nrm / _norm(nrm)[..., None]               # vertex normals normalized first (the solver's rule)
        NP = m * u[:, 0] + (1 - m) * u[:, 3]
        NQ = n * u[:, 1] + (1 - n) * u[:, 2]
        NM = x * NP + (1 - x) * NQ
        nM = NM / _norm(NM)[:, None]
        cos = (nM * L).sum(-1) / _norm(L)
        I = Il * kd * np.maximum(cos, 0)
    return [{"n_M": tuple(nM[i]), "cos": cos[i], "I": I[i], "clamp": _clamp(I[i])} for i in range(len(givens))]


TOPICS = [
    Topic("vectors", ("dot", "cross", "cos", "angle_deg"), (), vec_typical,
          (("nearly perpendicular", vec_nearly_perpendicular), ("coordinates at 1e15", vec_huge),
           ("nearly parallel", vec_nearly_parallel)), vec_plain),
    Topic("backface", tuple(f"faces.{F}.{p}" for F in TETRA_FACES for p in ("N", "VdotN")),
          tuple(f"faces.{F}.status" for F in TETRA_FACES), bf_typical,
          (("eye within 1e-15 of a face plane", bf_eye_near_plane), ("eye exactly in a face plane", bf_eye_in_plane),
           ("coordinates at 1e15", bf_huge), ("nearly collinear face", bf_collinear)), bf_plain),
    Topic("zbuffer", ("z.P1.{px}", "z.P2.{px}"), ("visible.{px}",), zb_typical,
          (("nearly parallel planes", zb_nearly_parallel), ("exact depth tie", zb_tie),
           ("coefficients at 1e15", zb_huge)), zb_plain),
    Topic("depthsort", tuple(f"key.{S}" for S in DS_NAMES), ("sorted",), ds_typical,
          (("z at 1e15, features of 0.1", ds_huge), ("keys within 1e-15", ds_near_ties), ("exact key ties", ds_ties)),
          ds_plain, ask=tuple(f"key.{S}" for S in DS_NAMES) + ("sorted",)),
    Topic("lambert", ("n", "cos.1", "I"), ("clamp",), lam_typical,
          (("grazing light (1e-16)", lam_grazing), ("coordinates at 1e15", lam_huge),
           ("nearly collinear face", lam_collinear)), lam_plain),
    Topic("gouraud", ("I",), (), gou_typical,
          (("scan line within 1e-15 of a vertex", gou_near_vertex), ("coordinates at 1e15", gou_huge)), gou_plain),
    Topic("phong", ("n_M", "cos", "I"), ("clamp",), ph_typical,
          (("grazing light (1e-16)", ph_grazing), ("nearly zero interpolated normal", ph_near_zero_normal)), ph_plain,
          share=0.5),
]


# --- running and scoring -------------------------------------------------------------------------

def batch(topic: Topic, kind: str, n: int, seed: int):
    rng = random.Random(f"{topic.name}/{kind}/{seed}")
    givens, labels = [], []
    for i in range(n):
        if kind == "typical":
            label, make = "typical", topic.typical
        else:
            label, make = topic.adversarial[i % len(topic.adversarial)]
        givens.append(make(rng))
        labels.append(label)
    problems = [parse_problem(topic.toml(i, g)) for i, g in enumerate(givens)]
    return givens, labels, problems


def part_names(templates, given):
    px = zb_pixel(given) if "pixels" in given else ""
    return [t.format(px=px) for t in templates]


def solver_answers(steps, topic: Topic):
    """{part: value} of a run's steps (a Solution's tuple or a Derivation's dict), with the
    clamp's verdict read from the solver's own intensity (shading topics)."""
    steps = steps.values() if isinstance(steps, dict) else steps
    out = {s.name: s.value for s in steps}
    if "clamp" in topic.decisions and "I" in out:
        out["clamp"] = _clamp(out["I"])
    return out


def value_sign(v) -> int | None:
    """The sign of a scalar (exact or float); None for what has none (undefined, text)."""
    if hasattr(v, "code") or v is None or isinstance(v, (str, tuple, list)):
        return None
    if isinstance(v, (float, np.floating)):
        return _sign(float(v))
    if v == 0:
        return 0
    return 1 if exact_float(v) > 0 else -1


def sign_flips(approx, exact) -> int:
    """Components whose sign differs from the exact one (a value printed beside a verdict
    should not contradict it: V·N = −1e-16 printed for an exact +1e-20)."""
    if isinstance(exact, tuple):
        if not isinstance(approx, tuple):
            return 0
        return sum(sign_flips(a, e) for a, e in zip(approx, exact))
    e, a = value_sign(exact), value_sign(approx)
    return int(e is not None and a is not None and a != e)


def rel_err(approx, exact, floor: float = 0.0) -> float:
    """|approx − exact| / max(|exact|, floor) capped at 1; vectors: the largest over components
    (each against the vector's norm); an undefined exact value must be undefined (NaN) in floats.
    floor = 1 gives the bounded path's own guarantee (relative above 1, absolute below)."""
    if hasattr(exact, "code"):                  # Undefined in the exact run
        return 0.0 if (approx is None or hasattr(approx, "code") or _nan(approx)) else 1.0
    if isinstance(exact, tuple):
        if hasattr(approx, "code") or approx is None:
            return 1.0
        e = [exact_float(c) for c in exact]
        scale = max(math.sqrt(sum(c * c for c in e)), floor)
        if scale == 0:
            return 0.0 if all(float(a) == 0 for a in approx) else 1.0
        diffs = [abs(float(a) - c) for a, c in zip(approx, e)]
        if any(d != d for d in diffs):          # a NaN component (a zero normal normalized)
            return 1.0
        return min(1.0, max(diffs) / scale)
    if hasattr(approx, "code") or approx is None:
        return 1.0
    e, a = exact_float(exact), float(approx)
    if a != a:
        return 1.0
    scale = max(abs(e), floor)
    if scale == 0:
        return 0.0 if a == 0 else 1.0
    return min(1.0, abs(a - e) / scale)


def _nan(x) -> bool:
    try:
        return isinstance(x, tuple) and any(float(c) != float(c) for c in x) or (not isinstance(x, tuple) and float(x) != float(x))
    except (TypeError, ValueError):
        return False


def timed(fn):
    """CPU seconds of this process (the work is single-threaded): on a machine shared with other
    work, wall time measures the others too (a load average of 12 on 2 cores made it 3–10× CPU)."""
    clear_cache()                            # sympy's cache: each batch starts cold
    t0 = time.process_time()
    out = fn()
    return out, time.process_time() - t0


def timed_plain(topic: Topic, givens, dtype):
    """The numpy baseline on the whole batch, best of 3 (it takes milliseconds: one hiccup of
    a shared machine would dominate a single try)."""
    best, out = math.inf, None
    for _ in range(3):
        t0 = time.process_time()
        out = topic.plain(givens, dtype)
        best = min(best, time.process_time() - t0)
    return out, best


def score(topic: Topic, givens, labels, exact, answers) -> dict:
    """Errors, wrong decisions and sign flips of one method's answers against the exact ones."""
    worst, worst_label, worst_abs, wrong, decided, flips, signed = 0.0, None, 0.0, 0, 0, 0, 0
    for g, label, ex, got in zip(givens, labels, exact, answers):
        for part in (p for p in part_names(topic.values, g) if p in ex):
            e = rel_err(got.get(part), ex[part])
            if e > worst:
                worst, worst_label = e, label
            worst_abs = max(worst_abs, rel_err(got.get(part), ex[part], floor=1.0))
            flips += sign_flips(got.get(part), ex[part])
            signed += len(ex[part]) if isinstance(ex[part], tuple) else 1
        for part in (p for p in part_names(topic.decisions, g) if p in ex):
            decided += 1
            wrong += got.get(part) != ex[part]
    return {"max_rel_err": worst, "max_err_floor1": worst_abs, "worst_case": worst_label,
            "wrong_decisions": wrong, "decisions": decided, "sign_flips": flips, "signed_values": signed}


def run_batch(topic: Topic, kind: str, n: int, seed: int = 1) -> dict:
    givens, labels, problems = batch(topic, kind, n, seed)
    exact, t_exact = timed(lambda: [solver_answers(solve(p).steps, topic) for p in problems])
    # the bounded path as grading runs a batch (variants of one structure through one tape), and
    # one problem at a time (derive), for the ratio between them; the two are the same derivations
    # best of 3 each, taken in turn (at a load average of 9 one batch's CPU time varied 2-3x),
    # each batch cold: nothing learnt about a structure by an earlier run is kept
    t_bounded = t_one = math.inf
    for _ in range(3):
        floatbatch.forget()
        runs, t = timed(lambda: derive_many(problems))
        t_bounded, from_tape = min(t_bounded, t), floatbatch.STATS["from_tape"] / n
        _, t = timed(lambda: [derive(p) for p in problems])
        t_one = min(t_one, t)
    results = {"exact": (exact, t_exact), "bounded": ([solver_answers(d.steps, topic) for d in runs], t_bounded)}
    for name, dtype in (("float64", np.float64), ("float32", np.float32)):
        results[name] = timed_plain(topic, givens, dtype)
    fell_back = [d.used_exact_run for d in runs]
    row = {"topic": topic.name, "batch": kind, "n": n, "kinds": sorted(set(labels)), "methods": {}, "by_kind": {}}
    for method, (answers, seconds) in results.items():
        row["methods"][method] = {"us_per_problem": seconds / n * 1e6, **score(topic, givens, labels, exact, answers),
                                  "fallback_rate": sum(fell_back) / n if method == "bounded" else None}
    row["methods"]["bounded"].update(us_one_at_a_time=t_one / n * 1e6, from_tape=from_tape)
    for label in row["kinds"]:                # the same scores, one adversarial kind at a time
        pick = [i for i, lab in enumerate(labels) if lab == label]
        sub = lambda xs: [xs[i] for i in pick]  # noqa: E731
        row["by_kind"][label] = {"n": len(pick), "fallback_rate": sum(sub(fell_back)) / len(pick), **{
            method: score(topic, sub(givens), sub(labels), sub(exact), sub(answers))
            for method, (answers, _) in results.items()}}
    return row


def run(n: int = 100, seed: int = 1, log=print) -> list[dict]:
    rows = []
    for topic in TOPICS:
        for kind in ("typical", "adversarial"):
            t0 = time.perf_counter()
            rows.append(run_batch(topic, kind, max(8, round(n * topic.share)), seed))
            log(f"  finding 1: {topic.name} {kind}: {time.perf_counter() - t0:.1f} s")
    return rows
