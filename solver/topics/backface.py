"""Back-face removal: face normals from vertex order, the view vector, the sign of V·N.

Default (the slides): N = (v2 − v1) × (v3 − v1) for vertices in listed order,
V = P − v1 from the face toward the eye P (parallel view: V = −direction),
visible iff V·N ≥ 0: a face with V·N = 0 is in ``visible`` and also listed in ``edge_on``.

The interior reference point of the solid is the centroid of all its vertices
(exact for convex solids, which the course uses): a normal pointing toward it
points inward, and an eye on the inner side of every face is inside the solid.
"""

from __future__ import annotations

from .. import geometry as g
from ..arith import Uncertain
from ..derivation import Noted, Undefined
from ..parts import Kind, Part, Reading
from ._common import face_normal, name_path, read_faces

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("faces.*.N", Kind.NORMAL, "N của mặt {0}", "N of face {0}", symbols=("N",)),
    Part("faces.*.V", Kind.VECTOR, "V của mặt {0}", "V of face {0}", symbols=("V",)),
    Part("faces.*.VdotN", Kind.NUMBER, "V·N của mặt {0}", "V·N of face {0}", symbols=("V·N", "V.N", "VN")),
    Part("faces.*.status", Kind.STATUS, "kết luận cho mặt {0}", "the verdict for face {0}"),
    Part("visible", Kind.FACES, "các mặt nhìn thấy", "the visible faces", about="visible"),
    Part("hidden", Kind.FACES, "các mặt khuất", "the hidden faces", about="hidden"),
    Part("edge_on", Kind.FACES, "các mặt nhìn theo cạnh", "the faces seen edge-on", about="edge_on"),
    Part("degenerate", Kind.FACES, "các mặt suy biến", "the degenerate faces", about="degenerate"),
    Part("flipped", Kind.FACES, "các mặt đã đảo thứ tự đỉnh", "the faces whose vertex order was reversed",
         about="flipped"),
)

# The words that say a verdict (the reader takes the longest phrase: "không nhìn thấy" is
# hidden, "nhìn thấy" visible). By the slides' V·N ≥ 0 a face seen edge-on is visible.
WORDS = {
    "visible": ("visible", "nhìn thấy", "thấy", "nhin thay", "thay", "seen", "front", "thấy được", "nhìn thấy được",
                "mặt trước", "front face", "is visible", "được nhìn thấy", "hiện", "hiển thị", "không bị khuất",
                "không khuất", "không bị che", "không bị che khuất", "giữ lại", "được giữ lại", "được vẽ", "kept",
                "drawn", "not hidden", "nhìn được", "vẫn thấy", "vẫn nhìn thấy"),
    "hidden": ("hidden", "khuất", "bị khuất", "khuat", "bi khuat", "invisible", "không thấy", "back", "bị che",
               "bị che khuất", "che khuất", "không nhìn thấy", "không thấy được", "mặt sau", "back face", "back-face",
               "is hidden", "culled", "bị loại", "ẩn", "bị ẩn", "loại bỏ", "bị loại bỏ", "loại", "không vẽ",
               "không được vẽ", "removed", "not visible", "không nhìn thấy được", "bị cull", "cull", "mặt khuất"),
    "edge_on": ("edge_on", "edge-on", "edge on", "theo cạnh", "nhìn theo cạnh", "nhìn thấy theo cạnh",
                "song song với hướng nhìn", "song song hướng nhìn", "song song với tia nhìn", "song song tia nhìn",
                "nhìn đúng theo cạnh", "parallel to the view", "seen edge-on", "v·n = 0", "v.n = 0", "song song",
                "parallel", "tiếp tuyến với tia nhìn"),
    "degenerate": ("degenerate", "suy biến", "suy bien", "thoái hoá"),
    "flipped": ("đảo thứ tự", "đổi thứ tự", "bị đảo", "đã đảo", "đảo", "reversed", "flipped"),
}
# A yes or a no written as the whole answer to "is the face visible?" (the slides ask it so):
# the verdict it says, read for the teacher to confirm (never a word inside a sentence).
ANSWER_ALONE = {
    "visible": ("có", "co", "yes", "y", "true", "t", "đúng", "✓", "✔", "☑", "có thấy", "thấy được"),
    "hidden": ("không", "khong", "ko", "no", "n", "false", "f", "sai", "✗", "✘", "☒"),
}
# The lecture's names of given vectors a claim may use (V = P − v₁: P is the eye).
NAMED_VALUES = {"P": "eye"}

# A verdict that a part's value accepts besides its own: the edge-on face is visible.
ALSO_MEANS = {"edge_on": ("visible",)}

FACE_PARTS = ("N", "V", "VdotN", "status")

# A face seen exactly edge-on (V·N = 0) is visible by the slides' V·N ≥ 0 and hidden by the
# strict textbook test: both are right unless the problem fixes ``edge_on``.
READINGS = (
    Reading({"edge_on": "hidden"},
            vi="V·N = 0: mặt song song với tia nhìn; theo bài giảng (V·N ≥ 0) mặt nhìn thấy, "
               "theo kiểm tra chặt (V·N > 0) mặt khuất — cả hai cách hiểu đều được chấp nhận",
            en="V·N = 0: the face is seen exactly edge-on; by the slides' V·N ≥ 0 it is visible, "
               "by the strict test V·N > 0 it is hidden — both readings are accepted",
            parts=("visible", "hidden", "faces.*.status")),
)
SET_PARTS = ("visible", "hidden", "edge_on", "degenerate")


def read_given(f) -> dict:
    points = f.points("points")
    faces = read_faces(f, points)
    for name, names in faces.items():
        _check_planar(f, name, names, points)
    has_eye, has_dir = f.has("eye"), f.has("view_direction")
    if has_eye == has_dir:
        f.fail("eye", "give exactly one of eye (a point) or view_direction (parallel view)")
    given = {"points": points, "faces": faces}
    if has_eye:
        given["eye"] = f.vector("eye")
    else:
        given["view_direction"] = f.vector("view_direction")
        if g.is_zero_vector(given["view_direction"]):
            f.fail("view_direction", "the zero vector is not a direction")
    return given


def _check_planar(f, face: str, names: list[str], points) -> None:
    """A face's vertices must lie in one plane: its normal is taken from its first
    non-collinear triple, which says nothing about a vertex off that plane (a face whose
    vertices are all collinear is degenerate, and solved as such)."""
    verts = [points[n] for n in names]
    tri = g.first_noncollinear(verts)
    if tri is None or len(verts) == 3:
        return
    plane = g.plane_through(*(verts[i] for i in tri))
    for label, v in zip(names, verts):
        if not g.is_zero(g.plane_value(plane, v)):
            on = ", ".join(names[i] for i in tri)
            f.fail(f"faces.{face}", f"face {face} is not planar: vertex {label} is off the plane through {on}")


def parts(problem) -> list[str]:
    out = [f"faces.{F}.{p}" for F in problem.given["faces"] for p in FACE_PARTS]
    out += list(SET_PARTS)
    if problem.conventions["orientation"] == "outward":
        out.append("flipped")
    return out


def part_path(problem, part) -> tuple[str, ...]:
    """``faces.<F>.<what>``: the face name whole (``faces.x=1.5.N``)."""
    return name_path(part, 1, 1) if part.startswith("faces.") else (part,)


class _Backface:
    def __init__(self, problem, d):
        self.p, self.d, self.ar = problem, d, d.arith
        self.conv = problem.conventions
        gv = problem.given
        self.points = {k: tuple(self.ar.num(c) for c in v) for k, v in gv["points"].items()}
        self.faces = gv["faces"]
        self.eye = tuple(self.ar.num(c) for c in gv["eye"]) if "eye" in gv else None
        self.direction = tuple(self.ar.num(c) for c in gv["view_direction"]) if self.eye is None else None
        self._centroid = None

    def verts(self, F):
        return [self.points[n] for n in self.faces[F]]

    # normals ----------------------------------------------------------------------
    def listed_normal(self, F):
        """N from the first three vertices (or the first non-collinear triple)."""
        name = f"faces.{F}.N_listed" if self.conv["orientation"] == "outward" else f"faces.{F}.N"
        return face_normal(self.d, f"faces.{F}.", name, F, self.faces[F], self.verts(F),
                           reverse=self.conv.get("mistake") == "reversed_order")

    def interior(self):
        used = sorted({n for vs in self.faces.values() for n in vs}, key=list(self.p.given["points"]).index)
        return self.d.step("interior", "interior_point", lambda: g.centroid([self.points[n] for n in used]),
                           inputs={n: self.points[n] for n in used})

    def outward_side(self, F, N):
        """+1 if N points away from the interior reference point, −1 toward it, 0 unknown."""
        if self.conv["orientation"] == "outward":
            c = self.interior()
        else:   # only for warnings: not a step of the solution
            if self._centroid is None:
                self._centroid = g.centroid(list(self.points.values()))
            c = self._centroid
        s = g.dot(N, g.sub(self.verts(F)[0], c))
        return 1 if s > 0 else (-1 if s < 0 else 0)

    def normal(self, F):
        if self.d.has(f"faces.{F}.N"):      # asked again by every set part: no second inward check
            return self.d.value(f"faces.{F}.N")
        N0 = self.listed_normal(F)
        if self.conv["orientation"] != "outward":
            if not isinstance(N0, Undefined):
                self._check_inward(F, N0)
            return N0

        def compute():
            side = self.outward_side(F, N0)
            if side < 0:
                return Noted(g.scale(-1, N0), "flipped_outward")
            if side == 0:
                self.d.warn("orientation_unknown", F)
            return N0
        return self.d.step(f"faces.{F}.N", "orient_outward", compute,
                           inputs={"N": N0, "c": self.interior()}, params={"face": F})

    def _check_inward(self, F, N0):
        try:
            side = self.outward_side(F, N0)
        except Uncertain:   # too close to call in floats: the exact run decides
            self.d.warnings_from_exact("normal_inward")
            return
        if side < 0:
            self.d.warn("normal_inward", F)

    # view and test ----------------------------------------------------------------
    def view(self, F):
        if self.d.has(f"faces.{F}.V"):
            return self.d.value(f"faces.{F}.V")
        v1 = self.verts(F)[0]
        to_eye = self.conv["view_vector"] == "to_eye"
        mistake = self.conv.get("mistake")
        if mistake == "eye_as_view" and self.eye is not None:
            return self.d.step(f"faces.{F}.V", "view_vector_to_eye", lambda: self.eye, inputs={"P": self.eye},
                               params={"face": F, "v1": self.faces[F][0]})
        if mistake == "from_eye_with_ge":
            to_eye = not to_eye        # V from the eye to the face, but the test kept for V toward the eye
        if self.eye is not None:
            rule = "view_vector_to_eye" if to_eye else "view_vector_from_eye"
            compute = (lambda: g.sub(self.eye, v1)) if to_eye else (lambda: g.sub(v1, self.eye))
            inputs = {"P": self.eye, "v1": v1}
        else:
            rule = "view_vector_parallel_to_eye" if to_eye else "view_vector_parallel_from_eye"
            compute = (lambda: g.scale(-1, self.direction)) if to_eye else (lambda: self.direction)
            inputs = {"d": self.direction}
        return self.d.step(f"faces.{F}.V", rule, compute, inputs=inputs,
                           params={"face": F, "v1": self.faces[F][0]})

    def vdotn(self, F):
        if self.d.has(f"faces.{F}.VdotN"):
            return self.d.value(f"faces.{F}.VdotN")
        V, N = self.view(F), self.normal(F)
        return self.d.step(f"faces.{F}.VdotN", "view_dot_normal", lambda: g.dot(V, N), inputs={"V": V, "N": N},
                           params={"face": F})

    def status(self, F):
        if self.d.has(f"faces.{F}.status"):
            return self.d.value(f"faces.{F}.status")
        vn = self.vdotn(F)
        sign = 1 if self.conv["view_vector"] == "to_eye" else -1
        if self.conv.get("mistake") == "sign_misread":   # misconception: −6 read as positive, or the test flipped
            sign = -sign

        def compute():
            if isinstance(vn, Undefined):
                return Noted("degenerate", "degenerate_face", (F,))
            if vn == 0:
                verdict = self.conv["edge_on"]
                return Noted(verdict, f"edge_on_face.{verdict}", (F,))
            return "visible" if sign * vn > 0 else "hidden"
        rule = f"backface_test.{self.conv['view_vector']}.{self.conv['edge_on']}"
        return self.d.step(f"faces.{F}.status", rule, compute, inputs={"V·N": vn},
                           params={"face": F}, allow_undefined=True)

    def collect(self, which):
        statuses = {F: self.status(F) for F in self.faces}
        # the slides' test is V·N ≥ 0: by default an edge-on face is visible and also listed as edge-on
        members = {which} | ({"edge_on"} if which == "visible" and self.conv["edge_on"] == "edge_on" else set())
        return self.d.step(which, "collect_faces", lambda: [F for F, s in statuses.items() if s in members],
                           inputs={}, params={"which": which})

    def flipped(self):
        for F in self.faces:
            self.normal(F)
        return self.d.step("flipped", "collect_flipped",
                           lambda: [F for F in self.faces if self.d.steps[f"faces.{F}.N"].note == "flipped_outward"],
                           inputs={})

    def eye_inside_check(self):
        """Warn when the eye is on the inner side of every face (inside a convex solid)."""
        if self.eye is None:
            return
        faces = 0
        try:
            for F in self.faces:
                N = self.normal(F)
                if isinstance(N, Undefined):
                    continue
                faces += 1
                outward = N if self.outward_side(F, N) >= 0 else g.scale(-1, N)
                if not g.dot(g.sub(self.eye, self.verts(F)[0]), outward) < 0:
                    return
        except Uncertain:   # too close to call in floats: the exact run decides
            self.d.warnings_from_exact("eye_inside")
            return
        if faces >= 4:      # fewer planes enclose no solid: one degenerate face (no normal) says nothing
            self.d.warn("eye_inside")


def solve_parts(problem, d, wanted) -> None:
    s = _Backface(problem, d)
    for part in wanted:
        if part.startswith("faces."):
            F, what = part[len("faces."):].rsplit(".", 1)
            {"N": s.normal, "V": s.view, "VdotN": s.vdotn, "status": s.status}[what](F)
        elif part == "flipped":
            s.flipped()
        else:
            s.collect(part)
    if len(wanted) == len(parts(problem)) or any(p in SET_PARTS for p in wanted):
        s.eye_inside_check()   # a whole-solid warning: only when the whole solid is asked about
