"""Gouraud shading: vertex intensities, then the slides' scan-line interpolation I4, I5, I6.

Three ways to give the vertex intensities:
  intensities   given directly;
  normals       vertex normals given: each vertex is shaded by Lambert (shared Shader);
  mesh          points + faces: each vertex normal is normalize(Σ unit normals of the faces
                that share it) (convention ``vertex_normal = "mean"``: the slides' Σ/k,
                used as it is), then Lambert.
The polygon is interpolated in screen coordinates (x, y): the points' first two
coordinates (orthographic view along z).
"""

from __future__ import annotations

from .. import formulas, geometry as g
from ..derivation import Noted
from ..errors import DegenerateGeometry
from ..problem import select_parts, split_names
from . import _span
from ._common import face_normal, name_path, read_faces
from .lambert import Shader, read_lights, read_shading
from ..parts import Kind, Part

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("vertex_normal.*", Kind.VECTOR, "pháp tuyến đỉnh {0}", "the vertex normal at {0}", symbols=("N",)),
    Part("vertex_I.*", Kind.NUMBER, "I tại đỉnh {0}", "I at vertex {0}", range=(0, None), symbols=("I",)),
    Part("left.x", Kind.NUMBER, "x₄ (đầu trái đoạn quét)", "x₄ (left end of the span)", symbols=("x4", "x₄")),
    Part("left.I", Kind.NUMBER, "I₄ (đầu trái đoạn quét)", "I₄ (left end of the span)", range=(0, None), symbols=("I4", "I₄")),
    Part("right.x", Kind.NUMBER, "x₅ (đầu phải đoạn quét)", "x₅ (right end of the span)", symbols=("x5", "x₅")),
    Part("right.I", Kind.NUMBER, "I₅ (đầu phải đoạn quét)", "I₅ (right end of the span)", range=(0, None), symbols=("I5", "I₅")),
    Part("left.x.*", Kind.NUMBER, "x₄ cho điểm {0}", "x₄ for point {0}", symbols=("x4", "x₄")),
    Part("left.I.*", Kind.NUMBER, "I₄ cho điểm {0}", "I₄ for point {0}", range=(0, None), symbols=("I4", "I₄")),
    Part("right.x.*", Kind.NUMBER, "x₅ cho điểm {0}", "x₅ for point {0}", symbols=("x5", "x₅")),
    Part("right.I.*", Kind.NUMBER, "I₅ cho điểm {0}", "I₅ for point {0}", range=(0, None), symbols=("I5", "I₅")),
    Part("I", Kind.NUMBER, "I tại điểm", "I at the point", range=(0, None), symbols=("I", "I6", "I₆", "IP", "I_P")),
    Part("I.*", Kind.NUMBER, "I tại {0}", "I at {0}", range=(0, None)),
)

# A point outside the polygon has no interpolated intensity.
WORDS = {"undefined": ("ngoài", "ở ngoài", "nằm ngoài", "ngoài đa giác", "ngoài tứ giác", "ngoài tam giác", "outside",
                       "is outside", "lies outside", "không nằm trong", "not inside")}


def read_given(f) -> dict:
    given: dict = {"normals": None, "intensities": None, "mesh": None}
    if f.has("faces"):
        points = f.points("points")
        faces = read_faces(f, points)
        shaded = split_names(f.raw("face"), points, f.file, f.where("face"))
        given["mesh"] = faces
        for n in shaded:
            if not any(n in names for names in faces.values()):
                f.fail("face", f"vertex {n} of the shaded face belongs to no face of the mesh: it has no normal")
        polygon = {n: points[n] for n in shaded}
        given["points3d"] = polygon
        given.update(_mesh_shading(f))
        given["all_points"] = points
    else:
        polygon = f.points("polygon", dims=(2, 3))
        given["points3d"] = polygon if all(len(v) == 3 for v in polygon.values()) else None
        if f.has("intensities"):
            table = f.sub("intensities")
            given["intensities"] = {n: table.number(n) for n in polygon}
        elif f.has("normals"):
            given["normals"] = f.points("normals")
            for n in polygon:
                if n not in given["normals"]:
                    f.fail("normals", f"no normal for vertex {n}")
            given.update(read_shading(f))
        else:
            f.fail("intensities", "give the vertex intensities, or normals with lights and kd, or a mesh (points, faces, face)")
    if len(polygon) < 3:
        f.fail("polygon", "a polygon needs at least 3 vertices")
    given["polygon"] = {n: tuple(v[:2]) for n, v in polygon.items()}
    given["points"] = read_points(f)
    if given.get("lights") and given["points3d"] is None and any(l.position is not None for l in given["lights"]):
        f.fail("lights", "point lights need 3D vertex positions: give the polygon as [x, y, z]")
    return given


def _mesh_shading(f) -> dict:
    """kd, lights and ambient of the mesh form, each read when given: the vertex normals
    alone need none of them (:func:`require` asks for them when an asked part does)."""
    out = {"kd": f.number("kd") if f.has("kd") else None,
           "lights": read_lights(f) if f.has("lights") else None, "ambient": None, "specular": None}
    if f.has("ambient"):
        a = f.sub("ambient")
        out["ambient"] = (a.number("Ia"), a.number("ka"))
    return out


def read_points(f) -> dict:
    """``point = [x, y]`` (parts I, left.x …) or ``points = {P = [x, y]}`` (parts I.P …);
    the mesh form's ``shade_points`` may be left out when no asked part needs them."""
    if f.has("point") == f.has("points") and not f.has("faces"):
        f.fail("point", "give exactly one of point = [x, y] or points = { P = [x, y], … }")
    if f.has("point"):
        return {"": f.vector("point", dims=(2,))}
    key = "shade_points" if f.has("faces") else "points"
    if key == "shade_points" and not f.has(key):
        return {}
    return f.points(key, dims=(2,))


def require(problem, asked: list[str], fail) -> None:
    """Refuse a mesh problem missing an input that an asked part depends on: the vertex
    normals need the mesh only, the vertex intensities kd and lights too, and the
    interpolated intensities the points to shade (``fail(field, reason)`` raises)."""
    gv = problem.given
    if gv["mesh"] is None:
        return
    if not gv["points"] and (not problem.ask or any(not select_parts(asked, [a]) for a in problem.ask)):
        fail("shade_points", "missing: the points where the intensity is interpolated, "
                             "e.g. shade_points = { P = [x, y] }")
    if any(not part.startswith("vertex_normal.") for part in asked):
        for key in ("kd", "lights"):
            if gv[key] is None:
                fail(key, "missing (the vertex intensities need it)")


def used_conventions(problem) -> list[str]:
    gv = problem.given
    names = ["interpolation"]
    if gv["intensities"] is None:
        names = _lambert_conventions(gv) + names
    if gv["mesh"] is not None:
        names.insert(-1, "vertex_normal")
    return names


def _lambert_conventions(gv) -> list[str]:
    """clamp and the light vector always matter; attenuation only with a point light."""
    if gv["lights"] is None:            # a mesh problem asking only for vertex normals
        return []
    names = ["light_vector", "clamp"]
    if any(l.position is not None for l in gv["lights"]):
        names.append("attenuation")
    return names


def _suffix(name: str) -> str:
    return f".{name}" if name else ""


def parts(problem) -> list[str]:
    gv = problem.given
    out = []
    if gv["mesh"] is not None:
        out += [f"vertex_normal.{v}" for v in gv["polygon"]]
    if gv["intensities"] is None:
        out += [f"vertex_I.{v}" for v in gv["polygon"]]
    for name in gv["points"]:
        s = _suffix(name)
        out += [f"left.x{s}", f"left.I{s}", f"right.x{s}", f"right.I{s}", f"I{s}"]
    return out


def part_path(problem, part) -> tuple[str, ...]:
    """Vertex and point names kept whole: ``vertex_I.<V>``, ``left.x.<P>``, ``I.<P>``."""
    return name_path(part, 2 if part.startswith(("left.", "right.")) else 1)


class _Gouraud:
    def __init__(self, problem, d):
        self.p, self.d, self.ar, self.gv = problem, d, d.arith, problem.given
        self.names = list(self.gv["polygon"])
        self.exact_pts = [self.gv["polygon"][n] for n in self.names]
        self.pts = [tuple(self.ar.num(c) for c in v) for v in self.exact_pts]
        self.shader = Shader(d, problem.conventions, self.gv) if self.gv["intensities"] is None else None

    # vertex intensities ---------------------------------------------------------------
    def face_unit_normal(self, F):
        pts = self.gv["all_points"]
        names = self.gv["mesh"][F]
        verts = [tuple(self.ar.num(c) for c in pts[n]) for n in names]
        N = face_normal(self.d, f"faces.{F}.", f"faces.{F}.N", F, names, verts)
        return self.shader.unit_normal(f"faces.{F}.n", N, f"N_{F}")

    def vertex_normal(self, v):
        if self.gv["mesh"] is None:
            N = tuple(self.ar.num(c) for c in self.gv["normals"][v])
            return self.shader.unit_normal(f"vertex.{v}.n", N, f"N_{v}")
        done, value = self.d.known(f"vertex_normal.{v}")
        if done:
            return value
        adjacent = [F for F, names in self.gv["mesh"].items() if v in names]
        units = {f"n̂_{F}": self.face_unit_normal(F) for F in adjacent}
        params = {"v": v, "k": len(units), "faces": " + ".join(units)}
        if len(units) == 1:     # one face: its unit normal is the vertex normal, nothing to average
            (only,) = units.values()
            return self.d.step(f"vertex_normal.{v}", "vertex_normal_single", lambda: only, inputs=units, params=params)
        total = self.d.step(f"vertex.{v}.sum", "vertex_normal_sum_vector", lambda: _vector_sum(units.values()),
                            inputs=units, params=params)
        length = self.d.step(f"vertex.{v}.sum_len", "vertex_sum_length", lambda: g.norm(total),
                             inputs={"S": total}, params=params)
        mean = self.p.conventions["vertex_normal"] == "mean"
        k = len(units)

        def compute():
            if g.is_zero_vector(total):
                raise DegenerateGeometry("vertex_normal_zero", v)
            value = tuple(c / k for c in total) if mean else tuple(c / length for c in total)
            if g.is_zero(length / k - 1):
                return value
            # the slides' Σ/k has length |S|/k: say it is not a unit vector (Lambert needs one)
            mean_length = length / k if self.ar.exact else float(length / k)
            return Noted(value, "mean_kept_not_unit" if mean else "mean_not_unit", (k, mean_length))
        rule = "vertex_normal_mean" if mean else "vertex_normal_sum"
        return self.d.step(f"vertex_normal.{v}", rule, compute, inputs={"S": total, "|S|": length, "k": k},
                           params=params)

    def vertex_intensity(self, v):
        if self.gv["intensities"] is not None:
            return self.ar.num(self.gv["intensities"][v])
        done, value = self.d.known(f"vertex_I.{v}")
        if done:
            return value
        n = self.vertex_normal(v)
        at = tuple(self.ar.num(c) for c in self.gv["points3d"][v]) if self.gv["points3d"] else None
        return self.shader.intensity(f"vertex.{v}.", n, at, result=f"vertex_I.{v}")

    # interpolation --------------------------------------------------------------------
    def _step(self, point, name, rule, compute, **kw):
        """A step of the interpolation at ``point``: with several points, its title names it."""
        if point:
            rule, kw["params"] = f"{rule}@for", {**kw.get("params", {}), "at": point}
        return self.d.step(name, rule, compute, **kw)

    def end(self, side, name, end: _span.End, p):
        """One end of the span: its x on the scan line and its intensity (the slides' I4 / I5)."""
        s = _suffix(name)
        U, W = self.names[end.u], self.names[end.w]
        a, b = self.pts[end.u], self.pts[end.w]
        y = p[1]
        given = self.gv["points"][name]
        label = "x4" if side == "left" else "x5"
        if end.horizontal:
            x = self._step(name, f"{side}.x{s}", "on_horizontal_edge", lambda: p[0],
                            inputs={"x_P": p[0]}, params={"edge": U + W, "xs": label})
        else:
            x = crossing_step(self.d, f"{side}.x{s}", a, b, y, given[1], U, W, label, at=name)
        done, value = self.d.known(f"{side}.I{s}")
        if done:
            return x, value
        IU, IW = self.vertex_intensity(U), self.vertex_intensity(W)
        rule = "edge_interp_x" if end.horizontal else "edge_interp_y"
        k = 0 if end.horizontal else 1
        t = x if end.horizontal else y
        if self.p.conventions.get("mistake") == "swapped_weights":
            IU, IW = IW, IU        # each end weighted by the other end's distance
        return x, self._step(name, f"{side}.I{s}", rule,
                              lambda: formulas.lerp(formulas.edge_weight(t, a[k], b[k]), IU, IW),
                              inputs={f"I_{U}": IU, f"I_{W}": IW, f"{'x' if k == 0 else 'y'}_{U}": a[k],
                                      f"{'x' if k == 0 else 'y'}_{W}": b[k], "t": t},
                              params={"edge": U + W, "U": U, "W": W, "side": side,
                                      "label": "I4" if side == "left" else "I5",
                                      "tP": given[0] if end.horizontal else given[1]})

    def point(self, name):
        s = _suffix(name)
        p_exact = self.gv["points"][name]
        p = tuple(self.ar.num(c) for c in p_exact)
        if self.p.conventions["interpolation"] == "bilinear":
            return self.bilinear(name, p_exact, p)
        span = _span.find_span(self.exact_pts, p_exact)
        span_step(self.d, f"span{s}", span, self.names, p[1], p_exact[1], name or "P")
        if span.kind == "outside":
            return self._step(name, f"I{s}", "gouraud_point", lambda: _raise("point_outside", name or "P"),
                               inputs={"P": p})
        if span.kind == "vertex":
            v = self.names[span.vertex]
            I = self.vertex_intensity(v)
            self.point_span(name, p[0], I)
            return self._step(name, f"I{s}", "gouraud_at_vertex", lambda: Noted(I, "on_vertex", (name or "P", v)),
                               inputs={f"I_{v}": I})
        x4, I4 = self.end("left", name, span.left, p)
        if span.kind == "edge":
            self.point_span(name, x4, I4, sides=("right",))
            return self._step(name, f"I{s}", "gouraud_on_edge", lambda: Noted(I4, "on_edge", (name or "P",)),
                               inputs={"I_edge": I4})
        x5, I5 = self.end("right", name, span.right, p)
        x6 = p[0]
        return self._step(name, f"I{s}", "span_interp", lambda: formulas.lerp(formulas.span_weight(x6, x4, x5), I4, I5),
                           inputs={"I4": I4, "I5": I5, "x4": x4, "x5": x5, "x6": x6}, params={"xP": p_exact[0]})

    def point_span(self, name, x, I, sides=("left", "right")):
        """The span shrinks to the point itself (on a vertex or an edge): both ends are the point."""
        s = _suffix(name)
        for side in sides:
            self._step(name, f"{side}.x{s}", "degenerate_span_x", lambda: x, inputs={"x_P": x}, params={"side": side})
            self._step(name, f"{side}.I{s}", "degenerate_span_I", lambda: I, inputs={"I_P": I}, params={"side": side})

    def bilinear(self, name, p_exact, p):
        s = _suffix(name)
        box = _axis_rectangle(self.exact_pts)
        if box is None:
            return self._step(name, f"I{s}", "bilinear", lambda: _raise("bilinear_needs_rectangle"), inputs={})
        (x0, y0, x1, y1) = box
        if not (x0 <= p_exact[0] <= x1 and y0 <= p_exact[1] <= y1):
            return self._step(name, f"I{s}", "bilinear", lambda: _raise("point_outside", name or "P"), inputs={})
        corner = {}
        for i, v in enumerate(self.exact_pts):
            corner[(v[0] == x1, v[1] == y1)] = self.vertex_intensity(self.names[i])
        u = (p[0] - self.ar.num(x0)) / self.ar.num(x1 - x0)
        w = (p[1] - self.ar.num(y0)) / self.ar.num(y1 - y0)
        I00, I10, I01, I11 = corner[(False, False)], corner[(True, False)], corner[(False, True)], corner[(True, True)]
        return self._step(name, f"I{s}", "bilinear",
                           lambda: (1 - u) * (1 - w) * I00 + u * (1 - w) * I10 + (1 - u) * w * I01 + u * w * I11,
                           inputs={"u": u, "v": w, "I00": I00, "I10": I10, "I01": I01, "I11": I11})


def _vector_sum(vectors):
    vectors = list(vectors)
    total = vectors[0]
    for u in vectors[1:]:
        total = g.add(total, u)
    return total


def _axis_rectangle(pts):
    xs, ys = sorted({v[0] for v in pts}), sorted({v[1] for v in pts})
    if len(pts) != 4 or len(xs) != 2 or len(ys) != 2:
        return None
    if {(v[0], v[1]) for v in pts} != {(x, y) for x in xs for y in ys}:
        return None
    return xs[0], ys[0], xs[1], ys[1]


def span_step(d, name, span: _span.Span, names, y, y_given, label):
    """The scan line y = y_P through the point, and the edges it crosses (left, right)."""
    params = {"P": label, "y": y_given}
    if span.kind == "interior":
        params.update(left=names[span.left.u] + names[span.left.w], right=names[span.right.u] + names[span.right.w])
    elif span.kind == "edge":
        params["edge"] = names[span.left.u] + names[span.left.w]
    elif span.kind == "vertex":
        params["v"] = names[span.vertex]
    return d.step(name, f"scanline_span.{span.kind}", lambda: y, inputs={"y_P": y}, params=params)


def crossing_step(d, name, a, b, y, y_given, U, W, label, at=""):
    """x where the scan line y meets edge UW, with y put into the formula (``at``: the point's
    name when a problem shades several)."""
    params = {"edge": U + W, "U": U, "W": W, "xs": label, "y": y_given}
    rule = "edge_crossing_x@for" if at else "edge_crossing_x"
    return d.step(name, rule, lambda: _span.x_at(a, b, y),
                  inputs={f"x_{U}": a[0], f"y_{U}": a[1], f"x_{W}": b[0], f"y_{W}": b[1]},
                  params={**params, "at": at} if at else params)


def _raise(code, *params):
    raise DegenerateGeometry(code, *params)


def solve_parts(problem, d, wanted) -> None:
    s = _Gouraud(problem, d)
    done = set()
    for part in wanted:
        kind, _, rest = part.partition(".")
        if kind == "vertex_normal":
            s.vertex_normal(rest)
        elif kind == "vertex_I":
            s.vertex_intensity(rest)
        else:
            name = rest.split(".", 1)[1] if kind in ("left", "right") and "." in rest else (rest if kind == "I" else "")
            if name not in done:
                done.add(name)
                s.point(name)
