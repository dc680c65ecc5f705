"""Phong shading: interpolate the normal, renormalize it, then apply Lambert (+ specular).

N_P = m N_A + (1 − m) N_D,  N_Q = n N_B + (1 − n) N_C,  N_M = x N_P + (1 − x) N_Q.
The ratios are *weights* (see the errata): m is the weight of A, m = PD/AD; the slides'
"AP/PD = m" gives the weight 1/(1 + m) (convention ``phong_ratios = "segment_ratios"``).
Given a point M instead of ratios, P and Q are the ends of the scan line through M
(left and right), and m, n, x are the weights the scan line gives.
Vertex normals are normalized before interpolation.
"""

from __future__ import annotations

from .. import formulas, geometry as g
from ..derivation import Noted
from ..errors import DegenerateGeometry
from . import _span
from .gouraud import crossing_step, span_step
from .lambert import Shader, read_shading
from ..parts import Kind, Part

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("m", Kind.NUMBER, "m (trọng số của A: PD/AD)", "m (the weight of A: PD/AD)", range=(0, 1), symbols=("m",)),
    Part("n", Kind.NUMBER, "n (trọng số của B: QC/BC)", "n (the weight of B: QC/BC)", range=(0, 1), symbols=("n",)),
    Part("x", Kind.NUMBER, "x (trọng số của P: MQ/PQ)", "x (the weight of P: MQ/PQ)", range=(0, 1), symbols=("x",)),
    Part("N_P", Kind.VECTOR, "N_P", "N_P", symbols=("N_P",)),
    Part("N_Q", Kind.VECTOR, "N_Q", "N_Q", symbols=("N_Q",)),
    Part("N_M", Kind.VECTOR, "N_M", "N_M", symbols=("N_M",)),
    Part("n_M", Kind.VECTOR, "n̂_M (N_M chuẩn hoá)", "n̂_M (N_M normalized)", symbols=("n_M", "n̂_M", "n̂", "nM")),
    Part("cos", Kind.NUMBER, "cos θ", "cos θ", range=(-1, 1), symbols=("cos θ", "cos")),
    Part("cos.*", Kind.NUMBER, "cos θ của nguồn sáng {0}", "cos θ of light {0}", range=(-1, 1), symbols=("cos θ", "cos")),
    Part("specular.*", Kind.NUMBER, "phần phản xạ gương của nguồn sáng {0}", "the specular term of light {0}", range=(0, None)),
    Part("I", Kind.NUMBER, "I (Phong)", "I (Phong)", range=(0, None), symbols=("I", "I_M")),
    Part("I_gouraud", Kind.NUMBER, "I theo Gouraud", "I by Gouraud", range=(0, None), symbols=("I_Gouraud",)),
)


def read_given(f) -> dict:
    polygon = f.points("polygon", dims=(2, 3))
    names = list(polygon)
    normals = f.points("normals")
    for n in names:
        if n not in normals:
            f.fail("normals", f"no normal for vertex {n}")
    given = read_shading(f)
    given.update({"polygon": polygon, "names": names, "normals": normals, "ratios": None, "point": None})
    three_d = all(len(v) == 3 for v in polygon.values())
    if f.has("ratios") == f.has("point"):
        f.fail("point", "give exactly one of point = [x, y] or ratios = { m, n, x }")
    if f.has("ratios"):
        if len(names) != 4:
            f.fail("ratios", "ratios m, n, x need a quadrilateral ABCD (P on AD, Q on BC)")
        r = f.sub("ratios")
        given["ratios"] = {k: r.number(k) for k in ("m", "n", "x")}
    else:
        given["point"] = f.vector("point", dims=(2,))
    if f.has("specular"):
        sp_ = f.sub("specular")
        given["specular"] = {"ks": sp_.number("ks"), "shininess": sp_.number("shininess"),
                             "viewer": sp_.vector("viewer") if sp_.has("viewer") else None,
                             "viewer_position": sp_.vector("viewer_position") if sp_.has("viewer_position") else None}
        if (given["specular"]["viewer"] is None) == (given["specular"]["viewer_position"] is None):
            sp_.fail("viewer", "give exactly one of viewer (direction toward the viewer) or viewer_position")
        s = given["specular"]["shininess"]
        if not (s.is_Integer and 0 <= s <= 1000):
            sp_.fail("shininess", "expected a whole number from 0 to 1000")
    needs_3d = any(l.position is not None for l in given["lights"]) or (
        given["specular"] is not None and given["specular"]["viewer_position"] is not None)
    if needs_3d and not three_d:
        f.fail("polygon", "point lights and a viewer position need 3D vertex positions [x, y, z]")
    given["three_d"] = three_d
    return given


def used_conventions(problem) -> list[str]:
    from .lambert import used_conventions as lambert_conventions
    names = lambert_conventions(problem)
    # stated with a point M too: the scan line's m = PD/AD and x = MQ/PQ are the weights (errata)
    if problem.given["ratios"] is not None or problem.conventions["phong_ratios"] == "weights":
        return names + ["phong_ratios"]
    return names


def _cos_name(problem):
    single = len(problem.given["lights"]) == 1
    return lambda j: "cos" if single else f"cos.{j}"


def parts(problem) -> list[str]:
    gv = problem.given
    out = ["m", "n", "x", "N_P", "N_Q", "N_M", "n_M"]
    out += ["cos"] if len(gv["lights"]) == 1 else [f"cos.{j}" for j in range(1, len(gv["lights"]) + 1)]
    if gv["specular"] is not None:
        out += [f"specular.{j}" for j in range(1, len(gv["lights"]) + 1)]
    return out + ["I", "I_gouraud"]


class _Phong:
    def __init__(self, problem, d):
        self.p, self.d, self.ar, self.gv = problem, d, d.arith, problem.given
        self.names = self.gv["names"]
        self.shader = Shader(d, problem.conventions, self.gv, point_label="M")
        self._ends = None

    def num(self, v):
        return tuple(self.ar.num(c) for c in v)

    def unit_vertex_normal(self, v):
        return self.shader.unit_normal(f"vertex.{v}.n", self.num(self.gv["normals"][v]), f"N_{v}")

    # the three weights and the edges they lie on -------------------------------------
    def ends(self):
        """((U, W) of P, (U, W) of Q): the edges carrying P and Q (vertex names)."""
        if self._ends is None:
            if self.gv["ratios"] is not None:
                A, B, C, D = self.names
                self._ends = ((A, D), (B, C))
            else:
                self._ends = self._span_ends()
        return self._ends

    def _span_ends(self):
        pts = [tuple(self.gv["polygon"][n][:2]) for n in self.names]
        self.span = _span.find_span(pts, tuple(self.gv["point"]))
        sp_ = self.span
        span_step(self.d, "span", sp_, self.names, self.ar.num(self.gv["point"][1]), self.gv["point"][1], "M")
        if sp_.kind == "outside":
            return None
        if sp_.kind == "vertex":
            v = self.names[sp_.vertex]
            return ((v, v), (v, v))
        left = (self.names[sp_.left.u], self.names[sp_.left.w])
        right = (self.names[sp_.right.u], self.names[sp_.right.w])
        return (left, right)

    def weight(self, which):
        """m (P on its edge), n (Q on its edge) or x (M between P and Q)."""
        if self.p.conventions.get("mistake") != "ratio_as_weight":
            return self._weight(which, which)
        # the misconception: the segment ratio (AP/PD = (1 − w)/w) used as the weight itself
        w = self._weight(which, f"{which}.true")
        return self.d.step(which, "weight_from_segment_ratio",
                           lambda: _raise("zero_weight") if w == 0 else (1 - w) / w, inputs={"w": w},
                           params={"w": which})

    def _weight(self, which, name):
        if self.gv["ratios"] is not None:
            r = self.ar.num(self.gv["ratios"][which])
            if self.p.conventions["phong_ratios"] == "segment_ratios":
                return self.d.step(name, "weight_from_segment_ratio",
                                   lambda: _raise("ratio_minus_one", which) if g.is_zero(1 + r) else 1 / (1 + r),
                                   inputs={"r": r}, params={"w": which})
            exact_r = self.gv["ratios"][which]          # decided on the exact given number
            if exact_r < 0 or exact_r > 1:
                self.d.warn("weight_outside", which)
            return self.d.step(name, "given_weight", lambda: r, inputs={which: r}, params={"w": which})
        ends = self.ends()
        if ends is None:
            return self.d.step(name, "weight_on_scanline", lambda: _raise("point_outside", "M"), inputs={})
        if ends[0][0] == ends[0][1]:
            return self.d.step(name, "weight_on_scanline", lambda: Noted(self.ar.num(1), "m_on_vertex"), inputs={})
        M = self.num(self.gv["point"])
        if which in ("m", "n"):
            end = self.span.left if which == "m" else self.span.right
            a, b = self.num(self.gv["polygon"][self.names[end.u]][:2]), self.num(self.gv["polygon"][self.names[end.w]][:2])
            k = 0 if end.horizontal else 1
            U, W = self.names[end.u], self.names[end.w]
            return self.d.step(name, "weight_on_edge_x" if end.horizontal else "weight_on_edge_y",
                               lambda: _span.weight(a, b, M, end.horizontal),
                               inputs={"M": M[k], U: a[k], W: b[k]},
                               params={"w": which, "U": U, "W": W, "X": "P" if which == "m" else "Q"})
        if self.span.kind == "edge":
            return self.d.step(name, "weight_on_scanline", lambda: Noted(self.ar.num(1), "m_on_edge"), inputs={})
        xP, xQ = self.end_x("P"), self.end_x("Q")
        return self.d.step(name, "weight_between", lambda: formulas.span_weight(M[0], xP, xQ),
                           inputs={"x_Q": xQ, "x_M": M[0], "x_P": xP})

    def end_x(self, label):
        end = self.span.left if label == "P" else self.span.right
        a = self.num(self.gv["polygon"][self.names[end.u]][:2])
        b = self.num(self.gv["polygon"][self.names[end.w]][:2])
        y = self.ar.num(self.gv["point"][1])
        if end.horizontal:
            return self.ar.num(self.gv["point"][0])
        return crossing_step(self.d, f"x_{label}", a, b, y, self.gv["point"][1],
                             self.names[end.u], self.names[end.w], f"x_{label}")

    # normals -------------------------------------------------------------------------
    def N_end(self, label):
        done, value = self.d.known(f"N_{label}")
        if done:
            return value
        ends = self.ends()
        w = self.weight("m" if label == "P" else "n")
        if ends is None:
            return self.d.step(f"N_{label}", "normal_interp", lambda: _raise("point_outside", "M"), inputs={"w": w})
        U, W = ends[0] if label == "P" else ends[1]
        NU, NW = self.unit_vertex_normal(U), self.unit_vertex_normal(W)
        return self.d.step(f"N_{label}", "normal_interp", lambda: _lerp(w, NU, NW),
                           inputs={"w": w, f"n_{U}": NU, f"n_{W}": NW},
                           params={"X": label, "w": "m" if label == "P" else "n", "u": f"n̂_{U}", "v": f"n̂_{W}"})

    def N_M(self):
        done, value = self.d.known("N_M")
        if done:
            return value
        NP, NQ = self.N_end("P"), self.N_end("Q")
        x = self.weight("x")
        if self.p.conventions.get("mistake") == "slides_typo" and self.ends() is not None:
            return self._N_M_typo(x)
        return self.d.step("N_M", "normal_interp", lambda: _lerp(x, NP, NQ),
                           inputs={"x": x, "N_P": NP, "N_Q": NQ}, params={"X": "M", "w": "x", "u": "N_P", "v": "N_Q"})

    def _N_M_typo(self, x):
        """The slides' expansion with its typo: x n N_A in place of x m N_A."""
        (A, D), (B, C) = self.ends()
        m, n = self.weight("m"), self.weight("n")
        nA, nD, nB, nC = (self.unit_vertex_normal(v) for v in (A, D, B, C))
        return self.d.step("N_M", "normal_interp", lambda: g.add(
            g.add(g.scale(x * n, nA), g.scale(x * (1 - m), nD)),
            g.add(g.scale(n * (1 - x), nB), g.scale((1 - x) * (1 - n), nC))), inputs={"x": x},
            params={"X": "M", "w": "x", "u": "N_P", "v": "N_Q"})

    def n_M(self):
        done, value = self.d.known("n_M")
        if done:
            return value
        N = self.N_M()
        if self.p.conventions.get("mistake") == "no_renormalize":
            return self.d.step("n_M", "unit_interpolated_normal", lambda: N, inputs={"N_M": N})
        return self.shader.unit_normal("n_M", N, "N_M", zero_code="interpolated_normal_zero", vertex=False)

    # the point M in 3D (point lights, viewer position) -----------------------------
    def position(self, label):
        if not self.gv["three_d"]:
            return None
        if label == "M":
            P, Q, x = self.position("P"), self.position("Q"), self.weight("x")
            return self.d.step("M3", "position_interp", lambda: _lerp(x, P, Q), inputs={"x": x, "P": P, "Q": Q})
        U, W = self.ends()[0] if label == "P" else self.ends()[1]
        w = self.weight("m" if label == "P" else "n")
        a, b = self.num(self.gv["polygon"][U]), self.num(self.gv["polygon"][W])
        return self.d.step(f"{label}3", "position_interp", lambda: _lerp(w, a, b), inputs={"w": w, U: a, W: b})

    # intensities ---------------------------------------------------------------------
    def intensity(self):
        if self.p.conventions.get("mistake") == "gouraud_for_phong":   # misconception: Gouraud's I for Phong's
            I_g = self.gouraud()
            return self.d.step("I", "substituted", lambda: I_g, inputs={"I_Gouraud": I_g}, params={"name": "I"})
        n = self.n_M()
        at = self.position("M") if self.gv["three_d"] else None
        return self.shader.intensity("", n, at, result="I", cos_name=_cos_name(self.p),
                                     extra_terms=self.specular_terms("", n, at))

    def specular_terms(self, prefix, n, at):
        """The specular term of each light, as extra terms of the intensity (none without ``specular``)."""
        if self.gv["specular"] is None:
            return ()
        return tuple((f"specular_{j}", lambda sh, j=j: self.specular(prefix, j, n, at))
                     for j in range(1, len(self.gv["lights"]) + 1))

    def viewer(self, prefix, at):
        spec = self.gv["specular"]
        if spec["viewer"] is not None:     # a direction: the same V at every point
            v = self.num(spec["viewer"])
            return self.d.step("V", "viewer_unit", lambda: _unit(v, "zero_viewer"), inputs={"v": v})
        pos = self.num(spec["viewer_position"])
        rule, params = self.shader.located(prefix, "viewer_unit_position", {})
        return self.d.step(f"{prefix}V", rule, lambda: _unit(g.sub(pos, at), "zero_viewer"),
                           inputs={"E": pos, "M": at}, params=params)

    def specular(self, prefix, j, n, at):
        spec = self.gv["specular"]
        ks, s = self.ar.num(spec["ks"]), int(spec["shininess"])
        cos_name = _cos_name(self.p)(j) if prefix == "" else None
        c = self.shader.cos(prefix, j, n, at, cos_name)
        L, _ = self.shader.light_vector(prefix, j, at)
        V = self.viewer(prefix, at)
        R = self.shader.step(prefix, f"{prefix}R.{j}", "reflect", lambda: formulas.reflect(n, L, c),
                             {"cos θ": c, "n": n, "L": L}, {"j": j})
        rv = self.shader.step(prefix, f"{prefix}RdotV.{j}", "reflect_dot_viewer", lambda: g.dot(R, V),
                              {"R": R, "V": V}, {"j": j})
        dist = self.shader.attenuation(prefix, j, at)
        Ij = self.ar.num(self.gv["lights"][j - 1].intensity)

        def compute():
            if not c > 0:
                return Noted(rv * 0, "specular_light_behind", (j,))
            if not rv > 0:
                return Noted(rv * 0, "specular_away", (j,))
            return formulas.specular_term(ks, Ij, rv, s, dist)
        inputs = {"ks": ks, "I_j": Ij, "R·V": rv, "s": self.ar.num(s)}
        if dist is not None:
            inputs["d"] = dist
        name = f"{prefix}specular.{j}" if prefix else f"specular.{j}"
        return self.shader.step(prefix, name, "specular_term", compute, inputs, {"j": j})

    def gouraud(self):
        """For comparison: interpolate vertex intensities with the same weights, each vertex
        lit by the same model as M (ambient, diffuse and, when given, specular)."""
        ends = self.ends()
        vals = {}
        for label, (U, W) in zip("PQ", ends or ()):
            w = self.weight("m" if label == "P" else "n")
            IU, IW = self.vertex_intensity(U), self.vertex_intensity(W)
            vals[label] = self.d.step(f"gouraud.I_{label}", "intensity_interp", lambda w=w, IU=IU, IW=IW: formulas.lerp(w, IU, IW),
                                      inputs={"w": w, f"I_{U}": IU, f"I_{W}": IW},
                                      params={"X": label, "w": "m" if label == "P" else "n", "U": U, "W": W,
                                              "sym": f"I_{label}"})
        if ends is None:
            return self.d.step("I_gouraud", "intensity_interp", lambda: _raise("point_outside", "M"), inputs={})
        x = self.weight("x")
        return self.d.step("I_gouraud", "intensity_interp", lambda: formulas.lerp(x, vals["P"], vals["Q"]),
                           inputs={"x": x, "I_P": vals["P"], "I_Q": vals["Q"]},
                           params={"X": "M", "w": "x", "U": "P", "W": "Q", "sym": "I_Gouraud"})

    def vertex_intensity(self, v):
        at = self.num(self.gv["polygon"][v]) if self.gv["three_d"] else None
        prefix = f"vertex.{v}."
        n = self.unit_vertex_normal(v)
        return self.shader.intensity(prefix, n, at, result=f"vertex_I.{v}",
                                     extra_terms=self.specular_terms(prefix, n, at))


_lerp = formulas.lerp


def _unit(v, code):
    if g.is_zero_vector(v):
        raise DegenerateGeometry(code)
    return g.normalize(v)


def _raise(code, *params):
    raise DegenerateGeometry(code, *params)


def solve_parts(problem, d, wanted) -> None:
    s = _Phong(problem, d)
    for part in wanted:
        if part in ("m", "n", "x"):
            s.weight(part)
        elif part in ("N_P", "N_Q"):
            s.N_end(part[-1])
        elif part == "N_M":
            s.N_M()
        elif part == "n_M":
            s.n_M()
        elif part == "I_gouraud":
            s.gouraud()
        else:   # cos, cos.j, specular.j, I: all come with the intensity at M
            s.intensity()
