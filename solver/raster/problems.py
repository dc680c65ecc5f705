"""Scenes from problem files: the figure of each course problem, drawn from its own data.

* backface — the solid seen from the problem's eye (perspective) or along its viewing
  direction (orthographic), culled by the solver's rule; faces the solver re-oriented
  (``orientation = "outward"``) are drawn re-oriented. Coordinates are moved to the centroid
  and scaled *exactly* (sympy) before they become floats, so the 2^60 and 1e-20 pyramids
  draw like the seed one (the back-face decisions do not change under either).
* lambert — the face seen from the side its listed normal points to (a face given only by a
  normal is a square around ``at``), flat-shaded; probe ``I`` at the centroid (or ``at``).
* gouraud, phong — the polygon in its screen coordinates with the course's parallel view,
  scaled by a power of two so that every probe point lands on a pixel centre; probes: the
  problem's points (``P`` for a single ``point``; for Phong ``ratios``, the point M they name).
* zbuffer — the surfaces (a plane becomes a rectangle over the raster; C = 0 draws nothing),
  in the problem's drawing order and depth test; probes: every sample pixel "x,y".
* depthsort — the polygons, drawn by the painter's algorithm in the solver's order with its
  split pieces (:func:`solver.topics.depthsort.pieces`).

Probes are world points; :func:`probe_pixel` gives the pixel whose centre they map to.
"""

from __future__ import annotations

import math
import re

import numpy as np
import sympy as sp

from .. import formulas, geometry as g
from ..problem import Problem
from .scene import (DEFAULT_CONVENTIONS, Camera, Light, Mesh, RenderError, Scene, ScreenCamera,
                    Specular)

PALETTE = np.array([[1.0, 0.55, 0.35], [0.35, 0.7, 1.0], [0.55, 0.9, 0.45], [1.0, 0.85, 0.3],
                    [0.8, 0.5, 1.0], [0.3, 0.9, 0.85], [1.0, 0.5, 0.7], [0.75, 0.75, 0.75]])
NO_PICTURE_PARTS = ("plane.", "dzdx.", "dzdy.")
MAX_GRID_PROBES = 65536      # a depth-buffer grid up to 256 x 256 gets a probe per pixel
_PIECE = re.compile(r"(\.\d+)+$")        # "P.1.2" is a piece of P


def needs_picture(problem: Problem) -> bool:
    """False for a problem whose question needs no figure: vector algebra, or a depth-buffer
    question about plane equations and increments only. Nothing is rasterized for it."""
    if problem.topic == "vectors":
        return False
    if problem.topic == "zbuffer":
        wanted = problem.wanted_parts()
        return not all(p.startswith(NO_PICTURE_PARTS) for p in wanted)
    return True


def scene_from_problem(problem: Problem, size: tuple | None = None, solution=None) -> Scene:
    """The figure of ``problem`` (a scene to hand to :func:`solver.raster.render`).

    ``solution``: the problem's exact solution when the caller has it already (the solution
    book): the scenes that need the solver's decisions (re-oriented faces, the depth-sort
    order, Phong's point M) take them from it instead of solving again."""
    builder = {"backface": _backface, "lambert": _lambert, "gouraud": _gouraud, "phong": _phong,
               "zbuffer": _zbuffer, "depthsort": _depthsort}.get(problem.topic)
    if builder is None or not needs_picture(problem):
        raise RenderError(f"{problem.path}: a {problem.topic} problem has no picture to draw")
    field = _too_large(problem.given, "given")
    if field:
        # the solver is exact at any size; the renderer works in floats, where the camera's
        # squared distances of 1e308 coordinates overflow
        raise RenderError(f"{problem.path}: {field}: too large to draw (the figure is drawn in floats: "
                          f"each number must be at most {MAX_COORDINATE:g} in size)")
    if builder in (_backface, _phong, _depthsort):
        return builder(problem, size, solution)
    return builder(problem, size)


MAX_COORDINATE = 1e100


def _too_large(value, where: str) -> str | None:
    """The first field of ``given`` holding a number beyond MAX_COORDINATE (None: all fit)."""
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, (list, tuple)):
        items = ((f"[{i}]", v) for i, v in enumerate(value))
    else:
        if isinstance(value, sp.Basic) and value.is_number:
            try:
                big = abs(float(value)) > MAX_COORDINATE
            except (TypeError, OverflowError):
                big = True
            return where if big else None
        return None
    for key, v in items:
        hit = _too_large(v, f"{where}{key}" if key.startswith("[") else f"{where}.{key}")
        if hit:
            return hit
    return None


def probe_pixel(scene: Scene, name: str) -> tuple[int, int]:
    """(column, row) of the pixel whose sample the probe point falls on."""
    p = np.asarray(scene.probes[name], dtype=np.float64)
    p3 = np.append(p, [0.0] * (3 - len(p)))
    h = scene.camera.matrix(*scene.size) @ np.append(p3, 1.0)
    return int(math.floor(h[0] / h[3])), int(math.floor(h[1] / h[3]))


# --- helpers --------------------------------------------------------------------------------

def _f(v) -> tuple:
    return tuple(float(c) for c in v)


def _conventions(problem: Problem) -> dict:
    return {**DEFAULT_CONVENTIONS, **problem.conventions}


def _lights(gv) -> tuple:
    return tuple(Light(float(l.intensity), _f(l.direction) if l.direction is not None else None,
                       _f(l.position) if l.position is not None else None) for l in gv["lights"])


def _shading(gv) -> dict:
    amb = gv.get("ambient")
    out = {"lights": _lights(gv), "kd": float(gv["kd"]),
           "ambient": (float(amb[0]), float(amb[1])) if amb is not None else None}
    spec = gv.get("specular")
    if spec is not None:
        out["specular"] = Specular(float(spec["ks"]), int(spec["shininess"]),
                                   _f(spec["viewer"]) if spec["viewer"] is not None else None,
                                   _f(spec["viewer_position"]) if spec["viewer_position"] is not None else None)
    return out


def _colors(n: int) -> np.ndarray:
    return PALETTE[np.arange(n) % len(PALETTE)]


def _dyadic_exponent(x) -> int | None:
    """k with x·2^k an integer (x a rational with a power-of-two denominator), else None."""
    x = sp.nsimplify(x) if not isinstance(x, sp.Basic) else x
    if not x.is_Rational:
        return None
    q = int(x.q)
    return q.bit_length() - 1 if q & (q - 1) == 0 else None


def _fit_screen(points_xy, probes_xy, zs, size, margin=2) -> tuple[ScreenCamera, tuple]:
    """The course's parallel view scaled by a power of two (exact in floats), with every
    dyadic probe on a pixel centre; the picture is about ``size`` (or 128) pixels across."""
    xs = [float(p[0]) for p in points_xy]
    ys = [float(p[1]) for p in points_xy]
    extent = max(max(xs) - min(xs), max(ys) - min(ys)) or 1.0
    target = min(size) - 2 * margin - 1 if size else 128
    k = math.floor(math.log2(max(target, 1) / extent))
    need = [_dyadic_exponent(c) for p in probes_xy for c in p]
    need_k = max([n for n in need if n is not None], default=k)
    if not size:
        k = max(k, need_k)
    s = 2.0 ** k
    x_lo, x_hi = math.floor(s * min(xs)), math.ceil(s * max(xs))
    y_lo, y_hi = math.floor(s * min(ys)), math.ceil(s * max(ys))
    W, H = size if size else (x_hi - x_lo + 2 * margin + 1, y_hi - y_lo + 2 * margin + 1)
    ox = 0.5 + margin - x_lo + math.floor((W - (x_hi - x_lo + 2 * margin + 1)) / 2)
    oy = 0.5 + margin + y_hi + math.floor((H - (y_hi - y_lo + 2 * margin + 1)) / 2)
    z_lo, z_hi = math.floor(min(zs)) - 1, math.ceil(max(zs)) + 1
    zscale = 2.0 ** -math.ceil(math.log2(z_hi - z_lo))
    return ScreenCamera(s, ox, oy, float(z_lo), zscale), (int(W), int(H))


# --- back-face --------------------------------------------------------------------------------

def _normalized(points: dict, extra: list):
    """Points (and extra points) moved to their centroid and scaled to about ±1, exactly."""
    exact = list(points.values())
    c = g.centroid(exact)
    r = max((abs(x) for v in exact for x in g.sub(v, c)), default=sp.Integer(1)) or sp.Integer(1)
    f = lambda v: tuple(float(x) for x in g.scale(1 / r, g.sub(v, c)))  # noqa: E731
    return {k: f(v) for k, v in points.items()}, [f(e) for e in extra], r


def _backface(problem: Problem, size, solution=None) -> Scene:
    gv = problem.given
    eye_exact = [gv["eye"]] if "eye" in gv else []
    pts, extra, r = _normalized(gv["points"], eye_exact)
    names = list(gv["points"])
    index = {n: i for i, n in enumerate(names)}
    faces = []
    flipped = set()
    if problem.conventions.get("orientation") == "outward":
        flipped = set(_answer(problem, solution, "flipped", exact=False))
    for F, vs in gv["faces"].items():
        ids = [index[v] for v in vs]
        faces.append(ids[::-1] if F in flipped else ids)
    # reversing a face's order keeps its first vertex last: the solver's v1 is the listed one
    faces = [f[-1:] + f[:-1] if F in flipped else f for f, F in zip(faces, gv["faces"])]
    P = np.array([pts[n] for n in names])
    mesh = Mesh.from_faces(P, faces, names=tuple(gv["faces"]), colors=_colors(len(faces)))
    radius = float(np.max(np.linalg.norm(P, axis=1))) or 1.0
    W, H = size or (256, 256)
    if extra:
        eye = np.array(extra[0])
        target = np.zeros(3) if np.any(eye) else np.array([0.0, 0.0, -1.0])   # an eye at the centre looks along −z
        camera = _look_from(eye, target, P, W / H)
        light_dir = tuple(eye) if np.any(eye) else (0.0, 0.0, 1.0)
    else:
        d = np.array(_f(gv["view_direction"]))
        d = d / np.linalg.norm(d)
        eye = -d * (3 * radius + 1)
        camera = Camera(tuple(eye), (0.0, 0.0, 0.0), _up_for(d), projection="orthographic",
                        height=2.6 * radius, near=0.0, far=6 * radius + 2)
        light_dir = tuple(-d)
    return Scene(mesh, camera, size=(W, H), lights=(Light(1.0, direction=light_dir),), kd=0.75,
                 ambient=(1.0, 0.25), conventions=_conventions(problem), cull=True, shading="flat",
                 title=problem.title.get("en", ""))


def _up_for(d) -> tuple:
    d = np.asarray(d, dtype=np.float64)
    d = d / np.linalg.norm(d)
    return (0.0, 1.0, 0.0) if abs(d[1]) < 0.95 else (0.0, 0.0, -1.0 if d[1] < 0 else 1.0)


def look_from(eye, target, points, aspect: float) -> Camera:
    """A perspective camera at ``eye`` looking at ``target`` with every one of ``points`` in view
    (the figures' oblique views use it too)."""
    return _look_from(np.asarray(eye, dtype=np.float64), np.asarray(target, dtype=np.float64),
                      np.asarray(points, dtype=np.float64), aspect)


def _look_from(eye, target, P, aspect) -> Camera:
    """A perspective camera at ``eye`` looking at ``target`` with every point in view."""
    d = target - eye
    dist = float(np.linalg.norm(d))
    if dist == 0:
        d, dist = np.array([0.0, 0.0, -1.0]), 1.0
    f = d / dist
    rel = P - eye
    along = rel @ f
    near = max(float(along.min()) * 0.5, 1e-3 * dist) if (along > 0).all() else 1e-3 * max(dist, 1.0)
    ang = np.arctan2(np.linalg.norm(np.cross(rel, f), axis=1), along)
    fov = math.degrees(2 * float(np.max(ang))) * 1.15 if (along > 0).all() else 100.0
    fov = min(max(fov, 5.0), 120.0) / (min(aspect, 1.0))
    far = float(np.max(np.linalg.norm(rel, axis=1))) * 2 + 1
    return Camera(tuple(eye), tuple(target), _up_for(f), fov=min(fov, 150.0), near=near, far=far)


# --- Lambert ----------------------------------------------------------------------------------

def _lambert(problem: Problem, size) -> Scene:
    gv = problem.given
    W, H = size or (128, 128)
    if gv["face"] is not None:
        P = np.array([_f(gv["points"][n]) for n in gv["face"]])
        names = ("".join(gv["face"]),)
        probe = tuple(float(c) for c in g.centroid([gv["points"][n] for n in gv["face"]]))
    else:   # a face given by its normal: a square around `at` (or the origin), listed so N points along it
        n = np.array(_f(gv["normal"]))
        c = np.array(_f(gv["at"])) if gv["at"] is not None else np.zeros(3)
        a = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 * np.linalg.norm(n) else [0, 1.0, 0])
        a /= np.linalg.norm(a)
        b = np.cross(n / np.linalg.norm(n), a)
        P = np.array([c - a - b, c + a - b, c + a + b, c - a + b])
        names = ("N",)
        probe = tuple(c)
    mesh = Mesh.from_faces(P, [list(range(len(P)))], names=names)
    N = np.cross(P[1] - P[0], P[2] - P[0])
    centre = np.array(probe)
    size_ = float(np.max(np.linalg.norm(P - centre, axis=1))) or 1.0
    n_hat = N / np.linalg.norm(N) if np.any(N) else np.array([0.0, 0.0, 1.0])
    camera = _look_from(centre + n_hat * 3 * size_, centre, P, W / H)
    face_points = np.array([_f(gv["at"])]) if gv["at"] is not None else None
    return Scene(mesh, camera, size=(W, H), conventions=_conventions(problem), cull=True, shading="flat",
                 probes={"I": probe}, face_points=face_points, title=problem.title.get("en", ""),
                 **_shading(gv))


# --- Gouraud and Phong --------------------------------------------------------------------------

def _polygon_mesh(gv, names, intensities=None, normals=None) -> tuple[np.ndarray, list]:
    three = gv.get("points3d") if gv.get("points3d") is not None else None
    pts = []
    for n in names:
        v = (three or gv["polygon"])[n]
        pts.append(tuple(v) + (0,) * (3 - len(v)))
    return pts


def _gouraud(problem: Problem, size) -> Scene:
    gv = problem.given
    probes = {name or "P": tuple(p) for name, p in gv["points"].items()}
    if gv["mesh"] is not None:
        all_names = list(gv["all_points"])
        index = {n: i for i, n in enumerate(all_names)}
        exact = [gv["all_points"][n] for n in all_names]
        faces = [[index[v] for v in vs] for vs in gv["mesh"].values()]
        mesh_kw = {"names": tuple(gv["mesh"])}
    else:
        all_names = list(gv["polygon"])
        exact = _polygon_mesh(gv, all_names)
        faces = [list(range(len(all_names)))]
        mesh_kw = {"names": ("".join(all_names),)}
        if gv["intensities"] is not None:
            mesh_kw["intensities"] = np.array([float(gv["intensities"][n]) for n in all_names])
        else:
            mesh_kw["normals"] = np.array([_f(gv["normals"][n]) for n in all_names])
    camera, (W, H) = _fit_screen([p[:2] for p in exact], list(probes.values()), [float(p[2]) for p in exact], size)
    mesh = Mesh.from_faces([_f(p) for p in exact], faces, **mesh_kw)
    shading = _shading(gv) if gv["intensities"] is None else {}
    return Scene(mesh, camera, size=(W, H), conventions=_conventions(problem), cull=False, shading="gouraud",
                 probes=probes, title=problem.title.get("en", ""), **shading)


def phong_point(problem: Problem, solution=None):
    """The point M a Phong problem asks about: ``point``, or the one its ratios name
    (P on AD, Q on BC, M on PQ, with the problem's weights), exactly; and whether that point is
    on the scan line through P and Q (the renderer interpolates along scan lines)."""
    gv = problem.given
    if gv["point"] is not None:
        return tuple(gv["point"]), True
    points = phong_points(problem, solution)
    P, Q, M = points["P"], points["Q"], points["M"]
    return M, sp.simplify(P[1] - Q[1]) == 0


def phong_points(problem: Problem, solution=None) -> dict:
    """P (on its edge), Q (on its edge) and M, exactly, as the solution places them:
    with ``ratios``, P = m·A + (1 − m)·D, Q = n·B + (1 − n)·C, M = x·P + (1 − x)·Q with the
    solver's weights; with ``point``, P and Q are the ends of the solver's scan line through
    M (its x_P, x_Q; an end on a horizontal edge, a vertex or an edge is M itself). None for
    P and Q when the solver found no span (M outside the polygon)."""
    gv = problem.given
    if gv["point"] is None:
        A, B, C, D = (tuple(gv["polygon"][n][:2]) for n in gv["names"])
        m, n, x = (_answer(problem, solution, k) for k in ("m", "n", "x"))
        P = tuple(sp.nsimplify(c) for c in formulas.lerp(m, A, D))
        Q = tuple(sp.nsimplify(c) for c in formulas.lerp(n, B, C))
        return {"P": P, "Q": Q, "M": tuple(sp.nsimplify(c) for c in formulas.lerp(x, P, Q))}
    M = tuple(gv["point"])
    steps = _steps(problem, solution, ["m", "n", "x"])
    span = steps.get("span")
    if span is None or span.rule == "scanline_span.outside":     # the step's value is the scan line's y
        return {"P": None, "Q": None, "M": M}
    ends = {k: steps[f"x_{k}"].value if f"x_{k}" in steps else M[0] for k in ("P", "Q")}
    return {"P": (ends["P"], M[1]), "Q": (ends["Q"], M[1]), "M": M}


def _steps(problem: Problem, solution, ask) -> dict:
    """The solution's steps by name (solving exactly when no solution is given)."""
    from ..solve import solve
    steps = {} if solution is None else {s.name: s for s in solution.steps}
    if not all(k in steps for k in ask):
        steps = {s.name: s for s in solve(problem, ask=ask).steps}
    return steps


def _answer(problem: Problem, solution, part: str, exact: bool = True):
    """One step's value: from ``solution`` when it holds it, else from a run asking for it."""
    from ..solve import solve
    if solution is not None:
        for s in solution.steps:
            if s.name == part:
                return s.value
    return solve(problem, exact=exact, ask=[part]).answers[part]


def _phong(problem: Problem, size, solution=None) -> Scene:
    gv = problem.given
    names = gv["names"]
    pts = [tuple(gv["polygon"][n]) + (0,) * (3 - len(gv["polygon"][n])) for n in names]
    M, _ = phong_point(problem, solution)
    camera, (W, H) = _fit_screen([p[:2] for p in pts], [M], [float(p[2]) for p in pts], size)
    mesh = Mesh.from_faces([_f(p) for p in pts], [list(range(len(pts)))], names=("".join(names),),
                           normals=np.array([_f(gv["normals"][n]) for n in names]))
    return Scene(mesh, camera, size=(W, H), conventions=_conventions(problem), cull=False, shading="phong",
                 probes={"M": M}, title=problem.title.get("en", ""), **_shading(gv))


# --- depth buffer and depth sort ----------------------------------------------------------------

def zbuffer_grid(problem: Problem) -> tuple[int, int, int, int]:
    """(x0, x1, y0, y1): the pixels a depth-buffer figure shows: the raster and every pixel
    asked about (one may lie outside the raster)."""
    gv = problem.given
    xs = [p[0] for p in gv["pixels"].values()]
    ys = [p[1] for p in gv["pixels"].values()]
    if gv["raster"] is not None:
        (rx0, rx1), (ry0, ry1) = gv["raster"]
        xs, ys = xs + [rx0, rx1], ys + [ry0, ry1]
    return (int(math.floor(min(xs))), int(math.ceil(max(xs))),
            int(math.floor(min(ys))), int(math.ceil(max(ys))))


def _zbuffer(problem: Problem, size) -> Scene:
    gv = problem.given
    x0, x1, y0, y1 = zbuffer_grid(problem)
    polys, names = [], []
    for S in gv["order"]:
        spec = gv["surfaces"][S]
        if spec["verts"] is not None:
            polys.append([tuple(v) for v in spec["verts"]])
        else:
            A, B, C, D = spec["plane"]
            if g.is_zero(C):
                continue         # seen edge-on (C = 0): covers no pixel, as in the solver
            corners = [(x0 - 2, y0 - 2), (x1 + 2, y0 - 2), (x1 + 2, y1 + 2), (x0 - 2, y1 + 2)]
            polys.append([(sp.Integer(x), sp.Integer(y), formulas.plane_depth((A, B, C, D), x, y))
                          for x, y in corners])
        names.append(S)
    pts = [v for p in polys for v in p]
    zs = [float(v[2]) for v in pts] or [0.0]
    W0, H0 = x1 - x0 + 1, y1 - y0 + 1
    margin = 1
    fit = size or (128, 128)      # an integer scale keeps every sample on a pixel centre
    s = max(1, min(fit[0] // (W0 + 2 * margin), fit[1] // (H0 + 2 * margin)))
    W, H = size or ((W0 + 2 * margin) * s, (H0 + 2 * margin) * s)
    z_lo, z_hi = math.floor(min(zs)) - 1, math.ceil(max(zs)) + 1
    c = margin * s + s // 2 + 0.5             # the sample of pixel (x0, y1) of the problem: a pixel centre
    camera = ScreenCamera(float(s), c - s * x0, c + s * y1, float(z_lo), 2.0 ** -math.ceil(math.log2(z_hi - z_lo)))
    faces, start = [], 0
    for p in polys:
        faces.append(list(range(start, start + len(p))))
        start += len(p)
    mesh = Mesh.from_faces([_f(v) for v in pts] or np.zeros((0, 3)), faces, names=tuple(names),
                           colors=_colors(len(names)))
    # every pixel of a small grid is a probe; a large one (up to the solver's million) keeps
    # only the asked pixels: a million probes cost seconds and no figure reads them
    probes = ({f"{x},{y}": (x, y) for y in range(y0, y1 + 1) for x in range(x0, x1 + 1)}
              if W0 * H0 <= MAX_GRID_PROBES else {})
    for key, (x, y) in gv["pixels"].items():
        probes[key] = (x, y)
    return Scene(mesh, camera, size=(W, H), ambient=(1.0, 1.0), conventions=_conventions(problem), cull=False,
                 shading="flat", probes=probes, title=problem.title.get("en", ""))


def _depthsort(problem: Problem, size, solution=None) -> Scene:
    from ..solve import solve
    from ..topics.depthsort import pieces
    gv = problem.given
    names = list(gv["polygons"])
    polys = [list(gv["polygons"][n]) for n in names]
    pts = [v for p in polys for v in p]
    camera, (W, H) = _fit_screen([v[:2] for v in pts], [], [float(v[2]) for v in pts], size)
    faces, start = [], 0
    for p in polys:
        faces.append(list(range(start, start + len(p))))
        start += len(p)
    mesh = Mesh.from_faces([_f(v) for v in pts], faces, names=tuple(names), colors=_colors(len(names)))
    index = {n: i for i, n in enumerate(names)}
    drawn = pieces(solution if solution is not None else solve(problem))
    notes = ()
    painter = tuple((index[name] if name in index else index[_PIECE.sub("", name)],
                     np.array([_f(v) for v in verts])) for name, verts in drawn.items())
    if not drawn:
        notes = ("the depth sort gives no drawing order (see the worked solution)",)
    return Scene(mesh, camera, size=(W, H), ambient=(1.0, 1.0), conventions=_conventions(problem), cull=False,
                 shading="flat", hidden="painter" if drawn else "zbuffer", painter=painter if drawn else None,
                 title=problem.title.get("en", ""), notes=notes)
