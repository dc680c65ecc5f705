"""Lambert (constant) shading: I = Ia ka + Σ_j Ij kd cos θ_j / d_j².

The light vector L points from the surface toward the light (the slides say "the
reflected ray": see the errata), cos θ = N·L / (|N| |L|), a negative cosine is clamped
to 0 (a stated convention), and d_j is used for point lights only.

:func:`shade` is the one implementation of this formula: Gouraud (vertex intensities)
and Phong (intensity at the interpolated normal) call it with their own step names.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .. import formulas, geometry as g
from ..arith import BoundedFloat
from ..derivation import Noted, Undefined
from ..errors import DegenerateGeometry
from ._common import face_normal, read_face
from ..parts import Kind, Part

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("N", Kind.NORMAL, "N", "N", symbols=("N",)),
    Part("n", Kind.VECTOR, "n (N chuẩn hoá)", "n (the unit normal)", symbols=("n", "N/|N|")),
    Part("L.*", Kind.VECTOR, "L của nguồn sáng {0}", "L of light {0}", symbols=("L",)),
    Part("d.*", Kind.NUMBER, "d của nguồn sáng {0}", "d of light {0}", range=(0, None), symbols=("d",)),
    Part("cos.*", Kind.NUMBER, "cos θ của nguồn sáng {0}", "cos θ of light {0}", range=(-1, 1), symbols=("cos θ", "cos", "cosθ")),
    Part("ambient", Kind.NUMBER, "Ia·ka", "Ia·ka", range=(0, None), symbols=("Ia·ka", "Iaka")),
    Part("diffuse.*", Kind.NUMBER, "phần khuếch tán của nguồn sáng {0}", "the diffuse term of light {0}"),
    Part("I", Kind.NUMBER, "I", "I", range=(0, None), symbols=("I",)),
)


@dataclass(frozen=True)
class Light:
    intensity: object
    direction: tuple | None = None      # toward the light (or along the rays, by convention)
    position: tuple | None = None


def read_lights(f) -> list[Light]:
    spec = f.raw("lights")
    if isinstance(spec, dict):
        spec = [spec]
    if not isinstance(spec, list) or not spec:
        f.fail("lights", "expected a list of lights: { intensity = 9, direction = [x, y, z] } or { intensity, position }")
    lights = []
    for j, item in enumerate(spec, start=1):
        if not isinstance(item, dict):
            f.fail(f"lights[{j - 1}]", "expected a table { intensity, direction } or { intensity, position }")
        lf = type(f)(f.file, f"{f.where('lights')}[{j - 1}]", item)
        if lf.has("direction") == lf.has("position"):
            lf.fail("direction", "give exactly one of direction (far light) or position (point light)")
        lights.append(Light(lf.number("intensity"),
                            lf.vector("direction") if lf.has("direction") else None,
                            lf.vector("position") if lf.has("position") else None))
    return lights


def read_shading(f) -> dict:
    """kd, optional ambient {Ia, ka} and specular {ks, shininess, viewer}, and the lights."""
    out = {"kd": f.number("kd"), "lights": read_lights(f), "ambient": None, "specular": None}
    if f.has("ambient"):
        a = f.sub("ambient")
        out["ambient"] = (a.number("Ia"), a.number("ka"))
    return out


def read_given(f) -> dict:
    given = read_shading(f)
    given.update(read_face(f))
    given["at"] = f.vector("at") if f.has("at") else None
    if given["at"] is None and given["face"] is None and any(l.position is not None for l in given["lights"]):
        f.fail("at", "a point light needs the surface point: give `at` (or a face, whose centroid is used)")
    return given


def used_conventions(problem) -> list[str]:
    names = ["light_vector", "clamp"]
    if any(l.position is not None for l in problem.given["lights"]):
        names.append("attenuation")
    return names


def parts(problem) -> list[str]:
    gv = problem.given
    out = ["N", "n"] if gv["face"] is not None else ["n"]
    for j, light in enumerate(gv["lights"], start=1):
        out.append(f"L.{j}")
        if light.position is not None:
            out.append(f"d.{j}")
        out.append(f"cos.{j}")
    if gv["ambient"] is not None:
        out.append("ambient")
    out += [f"diffuse.{j}" for j in range(1, len(gv["lights"]) + 1)]
    out.append("I")
    return out


def solve_parts(problem, d, wanted) -> None:
    gv, ar = problem.given, d.arith
    if gv["face"] is not None:
        verts = [tuple(ar.num(c) for c in gv["points"][n]) for n in gv["face"]]
        N = face_normal(d, "", "N", "".join(gv["face"]), gv["face"], verts,
                        reverse=problem.conventions.get("mistake") == "reversed_order")
    else:
        verts = None
        N = d.step("N", "given_normal", lambda: tuple(ar.num(c) for c in gv["normal"]))
    surface_point = None
    if any(l.position is not None for l in gv["lights"]):
        if gv["at"] is not None:
            surface_point = tuple(ar.num(c) for c in gv["at"])
        else:
            surface_point = d.step("at", "face_centroid", lambda: g.centroid(verts),
                                   inputs={n: v for n, v in zip(gv["face"], verts)})
    sh = Shader(d, problem.conventions, gv)
    n = sh.unit_normal("n", N)
    if d.has("n_len") and "n" not in d.substitute and not isinstance(n, Undefined):   # |N| = 0: no ratio to divide
        sh.face_normal = (N, d.value("n_len"))   # a student's own n (grading) is used as given
    for part in wanted:
        kind, _, j = part.partition(".")
        if part in ("N", "n"):
            continue
        if kind == "I":
            sh.intensity("", n, surface_point, result="I")
        elif kind in ("L", "d"):
            sh.light_vector("", int(j), surface_point)
        elif kind == "cos":
            sh.cos("", int(j), n, surface_point)
        elif kind == "diffuse":
            sh.diffuse("", int(j), n, surface_point)
        elif kind == "ambient":
            sh.ambient("")


class Shader:
    """The Lambert formula as steps, shared by the three shading topics.

    What does not depend on the shaded point is computed once and named once: the ambient
    term and a far light's L (Gouraud and Phong shade several points with the same light).
    Steps that do depend on the point are titled with it ("… tại đỉnh B", "… tại M").
    """

    def __init__(self, d, conventions, given, point_label: str | None = None):
        self.d, self.ar, self.conv = d, d.arith, conventions
        self.kd = self.ar.num(given["kd"]) if given["kd"] is not None else None   # None: normals only
        self.lights = given["lights"]
        self.amb = given.get("ambient")
        self.spec = given.get("specular")
        self.point_label = point_label      # the one shaded point of prefix "" (Phong's M)
        self.face_normal = None             # (N, |N|): cos θ = N·ℓ / (|N| |ℓ|), as by hand (Lambert)

    def located(self, prefix, rule, params):
        """The rule's variant titled with the shaded point: rule@vertex or rule@point."""
        if prefix.startswith("vertex."):
            return f"{rule}@vertex", {**params, "at": prefix.split(".")[1]}
        if prefix == "" and self.point_label:
            return f"{rule}@point", {**params, "at": self.point_label}
        return rule, params

    def step(self, prefix, name, rule, compute, inputs, params):
        rule, params = self.located(prefix, rule, params)
        return self.d.step(name, rule, compute, inputs=inputs, params=params)

    def unit_normal(self, name, N, label="", zero_code="zero_normal", vertex=True):
        """n̂ = N / |N|, with |N| as a step of its own; ``label`` says whose normal it is.

        A normal of length exactly 1 is not divided by 1: the step says it is already a unit vector.
        ``vertex``: a given or face normal, which the "unnormalized normal" misconception leaves as it is."""
        params = {"of": f" {label}" if label else "", "sub": label[1:] if label.startswith("N_") else ""}
        if vertex and self.conv.get("mistake") == "unnormalized_normal":
            return self.d.step(name, "unit_normal", lambda: N, inputs={"N": N}, params=params)
        length = self.d.step(f"{name}_len", "normal_length", lambda: g.norm(N), inputs={"N": N}, params=params)
        if not isinstance(length, Undefined) and self.d.decide(f"{name}.is_unit", lambda: g.is_zero(length - 1)):
            return self.d.step(name, "unit_normal_already", lambda: N, inputs={"N": N}, params=params)
        if not isinstance(length, Undefined) and self.d.decide(f"{name}.is_zero", lambda: g.is_zero(length)):
            # |N| = 0: no "N / 0" to write out; the result says why there is no unit normal
            return self.d.step(name, "unit_normal_of_zero", lambda: _unit(N, zero_code), inputs={"N": N}, params=params)
        return self.d.step(name, "unit_normal", lambda: _unit(N, zero_code),
                           inputs={"N": N, "|N|": length}, params=params)

    def light_vector(self, prefix, j, at):
        """L_j (unit, toward the light) and, for a point light, its distance d_j.

        A far light's L is the same at every point: one step ``L.j`` for all of them."""
        light = self.lights[j - 1]
        if light.position is None:
            direction = tuple(self.ar.num(c) for c in light.direction)
            toward = self.toward_far_light(j)
            length = self.direction_length(j)
            along = self.conv["light_vector"] == "along_rays"
            rule = "light_unit_along_rays" if along else "light_unit_direction"
            if self.conv.get("mistake") == "unnormalized_light":   # misconception: ℓ used as L
                return self.d.step(f"L.{j}", rule, lambda: toward, inputs={"ℓ": direction, "|ℓ|": length},
                                   params={"j": j}), None
            return self.d.step(f"L.{j}", rule,
                               lambda: _unit(toward, "zero_light_direction", j) if isinstance(length, Undefined)
                               else tuple(c / length for c in toward),
                               inputs={"ℓ": direction, "|ℓ|": length}, params={"j": j},
                               allow_undefined=True), None     # a zero ℓ: its own reason, not "|ℓ| undefined"
        pos = tuple(self.ar.num(c) for c in light.position)
        to_light = self.step(prefix, f"{prefix}toL.{j}", "to_point_light", lambda: g.sub(pos, at),
                             {"S": pos, "P": at}, {"j": j})
        dist = self.step(prefix, f"{prefix}d.{j}", "light_distance", lambda: _distance(to_light, j),
                         {"PS": to_light}, {"j": j})
        unit = self.conv.get("mistake") != "unnormalized_light"      # misconception: PS used as L
        L = self.step(prefix, f"{prefix}L.{j}", "light_unit_point",
                      (lambda: tuple(c / dist for c in to_light)) if unit else (lambda: to_light),
                      {"PS": to_light, "d": dist}, {"j": j})
        return L, dist

    def toward_far_light(self, j):
        """The far light's given direction, turned toward the light under ``along_rays``."""
        direction = tuple(self.ar.num(c) for c in self.lights[j - 1].direction)
        return g.scale(-1, direction) if self.conv["light_vector"] == "along_rays" else direction

    def direction_length(self, j):
        """|ℓ| of a far light's given direction, once."""
        direction = tuple(self.ar.num(c) for c in self.lights[j - 1].direction)
        return self.d.step(f"l_len.{j}", "light_direction_length",
                           lambda: _distance_or(direction, "zero_light_direction", j),
                           inputs={"ℓ": direction}, params={"j": j})

    def cos(self, prefix, j, n, at, name=None):
        done, value = self.d.known(name or f"{prefix}cos.{j}")
        if done:
            return value
        L, dist = self.light_vector(prefix, j, at)
        # a given L (a student's value, re-run for ECF) is used as given: cos θ = n·L
        if self.face_normal is not None and prefix == "" and f"L.{j}" not in self.d.substitute:
            return self._cos_by_ratio(j, name or f"cos.{j}", dist)
        return self.step(prefix, name or f"{prefix}cos.{j}", "cos_incidence", lambda: g.dot(n, L),
                         {"n̂": n, "L": L}, {"j": j})

    def _cos_by_ratio(self, j, name, dist):
        """cos θ = N·ℓ / (|N| |ℓ|): the dot product of the vectors as given, divided once
        (no products of unit-vector radicals), as a student writes it."""
        N, length = self.face_normal
        light = self.lights[j - 1]
        if light.position is None:
            toward, toward_len = self.toward_far_light(j), self.direction_length(j)
            rule = "normal_dot_light_along_rays" if self.conv["light_vector"] == "along_rays" else "normal_dot_light"
        else:
            toward, toward_len, rule = self.d.value(f"toL.{j}"), dist, "normal_dot_point_light"
        dot = self.d.step(f"Ndotl.{j}", rule, lambda: g.dot(N, toward), inputs={"N": N, "ℓ": toward},
                          params={"j": j})
        ratio = {"normal_dot_light": "cos_ratio", "normal_dot_light_along_rays": "cos_ratio_along_rays",
                 "normal_dot_point_light": "cos_ratio_point"}[rule]
        if self.conv.get("mistake") == "unnormalized_light":       # misconception: |ℓ| left out
            toward_len = 1
        return self.d.step(name, ratio, lambda: dot / (length * toward_len),
                           inputs={"N·ℓ": dot, "|N|": length, "|ℓ|": toward_len}, params={"j": j})

    def attenuation(self, prefix, j, at):
        """d_j² for a point light under the inverse-square convention, else None."""
        _, dist = self.light_vector(prefix, j, at)
        if dist is None or self.conv["attenuation"] == "none":
            return None
        return dist

    def diffuse(self, prefix, j, n, at, cos_name=None):
        done, value = self.d.known(f"{prefix}diffuse.{j}")
        if done:
            return value
        c = self.cos(prefix, j, n, at, cos_name)
        dist = self.attenuation(prefix, j, at)
        Ij = self.ar.num(self.lights[j - 1].intensity)
        clamp = self.conv["clamp"]

        def compute():
            # the decision (zero, behind, clamped) first, exactly; then the one formula
            cos, remark = c, None
            if g.is_zero(c):
                cos, remark = (c * 0 if isinstance(c, BoundedFloat) else sp.Integer(0)), ("light_perpendicular", (j,))
            elif c < 0:
                if clamp:
                    cos, remark = c * 0, ("light_behind_clamped", (j,))
                else:
                    remark = ("light_behind_unclamped", (j,))
            value = formulas.lambert_term(Ij, self.kd, cos, dist)
            return Noted(value, *remark) if remark else value

        inputs = {"I_j": Ij, "kd": self.kd, "cos θ": c}
        rule = "diffuse_directional"
        if dist is not None:
            inputs["d"] = dist
            rule = "diffuse_point"
        return self.step(prefix, f"{prefix}diffuse.{j}", rule + ("_clamped" if clamp else ""), compute,
                         inputs, {"j": j})

    def ambient(self, prefix=""):
        """I_a k_a: the same at every point, one step."""
        Ia, ka = (self.ar.num(x) for x in self.amb)
        return self.d.step("ambient", "ambient_term", lambda: Ia * ka, inputs={"Ia": Ia, "ka": ka})

    def intensity(self, prefix, n, at, result, cos_name=None, extra_terms=()):
        """I = Ia ka + Σ diffuse_j (+ any extra terms, e.g. specular), recorded as step ``result``."""
        done, value = self.d.known(result)
        if done:
            return value
        terms = {}
        if self.amb is not None and self.conv.get("mistake") != "no_ambient":   # misconception: Ia·ka forgotten
            terms["Ia·ka"] = self.ambient(prefix)
        for j in range(1, len(self.lights) + 1):
            # named by the lecture's symbols (a reason "… undefined" quotes it in either language)
            terms[f"I{_SUB[j % 10] if j < 10 else j}·kd·cos θ{_SUB[j % 10] if j < 10 else j}"] = \
                self.diffuse(prefix, j, n, at, cos_name(j) if cos_name else None)
        for label, term in extra_terms:
            terms[label] = term(self)
        values = list(terms.values())
        remark = self.missing_terms() if result == "I" else None

        def compute():
            total = values[0]
            for v in values[1:]:
                total = total + v
            return Noted(total, remark) if remark else total
        rule = "intensity_sum_specular" if extra_terms else "intensity_sum"
        return self.step(prefix, result, rule, compute, terms, {})

    def missing_terms(self) -> str | None:
        """The note on the final I saying why its formula has no ambient term (none given)
        or no 1/d² (far lights only, or no attenuation by convention), if it has not."""
        far_only = all(light.position is None for light in self.lights)
        no_d2 = "far" if far_only else ("none" if self.conv["attenuation"] == "none" else "")
        parts = (["no_ambient"] if self.amb is None else []) + ([f"no_d2_{no_d2}"] if no_d2 else [])
        return "I_without." + "+".join(parts) if parts else None


_SUB = "₀₁₂₃₄₅₆₇₈₉"


def _unit(v, code, *params):
    if g.is_zero_vector(v):
        raise DegenerateGeometry(code, *params)
    return g.normalize(v)


def _distance_or(v, code, j):
    if g.is_zero_vector(v):
        raise DegenerateGeometry(code, j)
    return g.norm(v)


def _distance(v, j):
    if g.is_zero_vector(v):
        raise DegenerateGeometry("light_at_surface", j)
    return g.norm(v)


__all__ = ["Light", "Shader", "read_lights", "read_shading", "Undefined"]
