"""Vector algebra of the slides: length, sum, dot product, cross product, angle."""

from __future__ import annotations

from .. import geometry as g
from ..errors import DegenerateGeometry
from ..parts import Kind, Part

# How an answer to each part is read and named (the grader reads this; see solver/parts.py).
ANSWER_PARTS = (
    Part("len_a", Kind.NUMBER, "|a|", "|a|", range=(0, None), symbols=("|a|",)),
    Part("len_b", Kind.NUMBER, "|b|", "|b|", range=(0, None), symbols=("|b|",)),
    Part("sum", Kind.VECTOR, "a + b", "a + b", symbols=("a + b",)),
    Part("dot", Kind.NUMBER, "a · b", "a · b", symbols=("a·b", "a · b")),
    Part("cross", Kind.VECTOR, "a × b", "a × b", symbols=("a × b", "axb", "a×b")),
    Part("cos", Kind.NUMBER, "cos θ", "cos θ", range=(-1, 1), symbols=("cos θ", "cos", "cos(a, b)")),
    Part("angle_deg", Kind.ANGLE, "góc θ (độ)", "the angle θ (degrees)", range=(0, 180), symbols=("θ", "góc")),
)

PARTS = ("len_a", "len_b", "sum", "dot", "cross", "cos", "angle_deg")


def read_given(f) -> dict:
    a = f.vector("a", dims=(2, 3))
    b = f.vector("b", dims=(2, 3))
    if len(a) != len(b):
        f.fail("b", f"a has {len(a)} components and b has {len(b)}: they must match")
    return {"a": a, "b": b}


def parts(problem) -> list[str]:
    dims = len(problem.given["a"])
    return [p for p in PARTS if p != "cross" or dims == 3]


def solve_parts(problem, d, wanted) -> None:
    ar = d.arith
    a = tuple(ar.num(c) for c in problem.given["a"])
    b = tuple(ar.num(c) for c in problem.given["b"])

    mistake = problem.conventions.get("mistake")

    def length(name, v, label):
        if mistake == "length_squared":
            return d.step(name, "length", lambda: g.dot(v, v), inputs={label: v}, params={"v": label})
        return d.step(name, "length", lambda: g.norm(v), inputs={label: v}, params={"v": label})

    def cos():
        dot_ab = d.step("dot", "dot", lambda: g.dot(a, b), inputs={"a": a, "b": b})
        la, lb = length("len_a", a, "a"), length("len_b", b, "b")

        def compute():
            for label, n in (("a", la), ("b", lb)):
                if n == 0:
                    raise DegenerateGeometry("zero_vector_named", label)
            return dot_ab if mistake == "cos_unnormalized" else dot_ab / (la * lb)
        return d.step("cos", "cos_angle", compute, inputs={"a·b": dot_ab, "|a|": la, "|b|": lb})

    def angle(c):
        if mistake == "degrees_as_radians":
            return d.step("angle_deg", "angle_from_cos", lambda: ar.acos(c), inputs={"cos": c})
        return d.step("angle_deg", "angle_from_cos", lambda: ar.degrees(ar.acos(c)), inputs={"cos": c})

    compute = {
        "len_a": lambda: length("len_a", a, "a"),
        "len_b": lambda: length("len_b", b, "b"),
        "sum": lambda: d.step("sum", "vector_sum", lambda: g.add(a, b), inputs={"a": a, "b": b}),
        "dot": lambda: d.step("dot", "dot", lambda: g.dot(a, b), inputs={"a": a, "b": b}),
        "cross": lambda: d.step("cross", "cross",
                                (lambda: g.cross(b, a)) if mistake == "cross_reversed" else (lambda: g.cross(a, b)),
                                inputs={"a": a, "b": b}),
        "cos": cos,
        "angle_deg": lambda: angle(cos()),
    }
    for p in wanted:
        compute[p]()
