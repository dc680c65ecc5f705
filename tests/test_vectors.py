"""Topic "vectors": one parametrized table of hand-computed exact answers.

cross: a × b = (a2b3 − a3b2, a3b1 − a1b3, a1b2 − a2b1); cos = a·b / (|a||b|);
angle_deg = arccos(cos)·180/π.
"""

from __future__ import annotations

import math

import pytest
import sympy as sp

from solver import ProblemError, Undefined, parse_problem, solve

R, I = sp.Rational, sp.Integer
s2, s3 = sp.sqrt(2), sp.sqrt(3)
UNDEF = "undefined"


def problem(a, b, ask=None):
    fmt = lambda v: "[" + ", ".join(f'"{c}"' if isinstance(c, str) else str(c) for c in v) + "]"
    head = f"ask = {ask!r}\n".replace("'", '"') if ask else ""
    return parse_problem(head + 'id = "t"\ntopic = "vectors"\ntitle = { vi = "v", en = "v" }\n'
                         f"[given]\na = {fmt(a)}\nb = {fmt(b)}\n")


def deg(cos):
    return sp.acos(cos) * 180 / sp.pi


def vec(*xs):
    return tuple(x if isinstance(x, sp.Basic) else I(x) for x in xs)


# (id, a, b, {part: expected}); cross is absent for 2D
CASES = [
    # |a| = √(1+4+4) = 3, |b| = √(4+1+4) = 3, a·b = 2 − 2 + 4 = 4, cos = 4/9
    # a × b = (2·2 − 2·(−1), 2·2 − 1·2, 1·(−1) − 2·2) = (6, 2, −5)
    ("general", [1, 2, 2], [2, -1, 2],
     dict(len_a=I(3), len_b=I(3), sum=vec(3, 1, 4), dot=I(4), cross=vec(6, 2, -5), cos=R(4, 9),
          angle_deg=deg(R(4, 9)))),
    # |a| = √3, |b| = 1, a·b = 1, cos = 1/√3 = √3/3; a × b = (1·0 − 1·0, 1·1 − 1·0, 1·0 − 1·1) = (0, 1, −1)
    ("seed-like", [1, 1, 1], [1, 0, 0],
     dict(len_a=s3, len_b=I(1), sum=vec(2, 1, 1), dot=I(1), cross=vec(0, 1, -1), cos=s3 / 3,
          angle_deg=deg(s3 / 3))),
    # perpendicular axes: i·j = 0, cos 0, 90°, i × j = k
    ("perpendicular", [1, 0, 0], [0, 1, 0],
     dict(len_a=I(1), len_b=I(1), sum=vec(1, 1, 0), dot=I(0), cross=vec(0, 0, 1), cos=I(0), angle_deg=I(90))),
    # perpendicular, not axis aligned: (1,2,3)·(3,0,−1) = 3 − 3 = 0; |a| = √14, |b| = √10
    # a × b = (2·(−1) − 3·0, 3·3 − 1·(−1), 1·0 − 2·3) = (−2, 10, −6)
    ("perpendicular-general", [1, 2, 3], [3, 0, -1],
     dict(len_a=sp.sqrt(14), len_b=sp.sqrt(10), sum=vec(4, 2, 2), dot=I(0), cross=vec(-2, 10, -6),
          cos=I(0), angle_deg=I(90))),
    # antiparallel: b = −2a; a·b = −2 − 8 − 18 = −28; |a| = √14, |b| = 2√14; cos = −28/28 = −1: 180°
    ("antiparallel", [1, 2, 3], [-2, -4, -6],
     dict(len_a=sp.sqrt(14), len_b=2 * sp.sqrt(14), sum=vec(-1, -2, -3), dot=I(-28), cross=vec(0, 0, 0),
          cos=I(-1), angle_deg=I(180))),
    # parallel: b = 2a; a·b = 4; |a| = √2, |b| = 2√2; cos = 4/4 = 1: 0°
    ("parallel", [1, 1, 0], [2, 2, 0],
     dict(len_a=s2, len_b=2 * s2, sum=vec(3, 3, 0), dot=I(4), cross=vec(0, 0, 0), cos=I(1), angle_deg=I(0))),
    # zero vector a: |a| = 0, a·b = 0, a × b = 0; cos and the angle are undefined
    ("zero-a", [0, 0, 0], [1, 2, 3],
     dict(len_a=I(0), len_b=sp.sqrt(14), sum=vec(1, 2, 3), dot=I(0), cross=vec(0, 0, 0), cos=UNDEF,
          angle_deg=UNDEF)),
    ("zero-b", [1, 2, 3], [0, 0, 0],
     dict(len_a=sp.sqrt(14), len_b=I(0), sum=vec(1, 2, 3), dot=I(0), cross=vec(0, 0, 0), cos=UNDEF,
          angle_deg=UNDEF)),
    ("zero-both", [0, 0, 0], [0, 0, 0],
     dict(len_a=I(0), len_b=I(0), sum=vec(0, 0, 0), dot=I(0), cross=vec(0, 0, 0), cos=UNDEF, angle_deg=UNDEF)),
    ("zero-2d", [0, 0], [3, 4],
     dict(len_a=I(0), len_b=I(5), sum=vec(3, 4), dot=I(0), cos=UNDEF, angle_deg=UNDEF)),
    # 2D: |(3,4)| = |(4,3)| = 5, a·b = 12 + 12 = 24, cos = 24/25
    ("2d", [3, 4], [4, 3],
     dict(len_a=I(5), len_b=I(5), sum=vec(7, 7), dot=I(24), cos=R(24, 25), angle_deg=deg(R(24, 25)))),
    # 2D perpendicular: (1,2)·(−2,1) = −2 + 2 = 0; |a| = |b| = √5
    ("2d-perpendicular", [1, 2], [-2, 1],
     dict(len_a=sp.sqrt(5), len_b=sp.sqrt(5), sum=vec(-1, 3), dot=I(0), cos=I(0), angle_deg=I(90))),
    # 45°: (1,0)·(1,1) = 1; |b| = √2; cos = 1/√2 = √2/2
    ("2d-45", [1, 0], [1, 1],
     dict(len_a=I(1), len_b=s2, sum=vec(2, 1), dot=I(1), cos=s2 / 2, angle_deg=I(45))),
    # 120°: (1,0)·(−1,√3) = −1; |b| = √(1+3) = 2; cos = −1/2
    ("2d-120", [1, 0], [-1, "sqrt(3)"],
     dict(len_a=I(1), len_b=I(2), sum=(I(0), s3), dot=I(-1), cos=R(-1, 2), angle_deg=I(120))),
    # 150°: (1,0)·(−√3,1) = −√3; |b| = 2; cos = −√3/2
    ("2d-150", [1, 0], ["-sqrt(3)", 1],
     dict(len_a=I(1), len_b=I(2), sum=(1 - s3, I(1)), dot=-s3, cos=-s3 / 2, angle_deg=I(150))),
    # 60° in 3D: (1,0,0)·(1,√3,0) = 1; |b| = 2; cos = 1/2
    # a × b = (0·0 − 0·√3, 0·1 − 1·0, 1·√3 − 0·1) = (0, 0, √3)
    ("60-degrees", [1, 0, 0], [1, "sqrt(3)", 0],
     dict(len_a=I(1), len_b=I(2), sum=(I(2), s3, I(0)), dot=I(1), cross=(I(0), I(0), s3), cos=R(1, 2),
          angle_deg=I(60))),
    # exact irrational inputs: (√2,1,0)·(1,√2,0) = 2√2; |a| = |b| = √3; cos = 2√2/3
    # a × b = (1·0 − 0·√2, 0·1 − √2·0, √2·√2 − 1·1) = (0, 0, 1)
    ("irrational", ["sqrt(2)", 1, 0], [1, "sqrt(2)", 0],
     dict(len_a=s3, len_b=s3, sum=(1 + s2, 1 + s2, I(0)), dot=2 * s2, cross=vec(0, 0, 1), cos=2 * s2 / 3,
          angle_deg=deg(2 * s2 / 3))),
    # rational inputs from TOML floats: a = (1/2, 1/4, 0): |a| = √(1/4 + 1/16) = √5/4; b = (0, 0, 2)
    # a·b = 0; a × b = (1/4·2 − 0·0, 0·0 − 1/2·2, 1/2·0 − 1/4·0) = (1/2, −1, 0)
    ("rational", [0.5, 0.25, 0], [0, 0, 2],
     dict(len_a=sp.sqrt(5) / 4, len_b=I(2), sum=(R(1, 2), R(1, 4), I(2)), dot=I(0), cross=(R(1, 2), I(-1), I(0)),
          cos=I(0), angle_deg=I(90))),
    # tiny: a = (1e-20, 0, 0), b = (0, 1e-20, 0): perpendicular, |a| = |b| = 10^-20
    ("tiny", ["1e-20", 0, 0], [0, "1e-20", 0],
     dict(len_a=R(1, 10**20), len_b=R(1, 10**20), sum=(R(1, 10**20), R(1, 10**20), I(0)), dot=I(0),
          cross=(I(0), I(0), R(1, 10**40)), cos=I(0), angle_deg=I(90))),
    # beyond 2^53: a = (2^60 + 1, 0, 0), b = (2^60, 0, 0): parallel, dot = 2^120 + 2^60
    ("huge", [2**60 + 1, 0, 0], [2**60, 0, 0],
     dict(len_a=I(2**60 + 1), len_b=I(2**60), sum=vec(2**61 + 1, 0, 0), dot=I(2**120 + 2**60),
          cross=vec(0, 0, 0), cos=I(1), angle_deg=I(0))),
]


def _same(got, expected):
    if isinstance(expected, tuple):
        assert isinstance(got, tuple) and len(got) == len(expected), (got, expected)
        for g_, e_ in zip(got, expected):
            _same(g_, e_)
        return
    assert not isinstance(got, Undefined), got
    assert isinstance(got, sp.Basic) and not got.has(sp.Float), got
    assert got == expected or sp.simplify(got - expected) == 0, (got, expected)


@pytest.mark.parametrize("a, b, expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_vectors_exact(a, b, expected):
    p = problem(a, b)
    s = solve(p)
    dims = len(a)
    assert list(s.answers) == [k for k in ("len_a", "len_b", "sum", "dot", "cross", "cos", "angle_deg")
                               if k != "cross" or dims == 3]
    assert set(expected) == set(s.answers)
    for part, want in expected.items():
        got = s.value(part)
        if want == UNDEF:
            assert isinstance(got, Undefined), (part, got)
            assert "zero vector" in got.reason, got.reason
        else:
            _same(got, want)


@pytest.mark.parametrize("a, b, expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_vectors_float_path(a, b, expected):
    """solve(p, exact=False) gives the same values as plain floats; undefined stays undefined."""
    s = solve(problem(a, b), exact=False)
    for part, want in expected.items():
        got = s.value(part)
        if want == UNDEF:
            assert isinstance(got, Undefined), (part, got)
            continue
        wants = want if isinstance(want, tuple) else (want,)
        gots = got if isinstance(got, tuple) else (got,)
        for g_, w_ in zip(gots, wants):
            assert isinstance(g_, float) and math.isfinite(g_), (part, got)
            # arccos is ill-conditioned at ±1: cos = 1 − 2^-52 gives 1.2e-6°, so angles get 1e-5° slack
            tol = 1e-5 if part == "angle_deg" else 1e-12 * max(1.0, abs(float(w_)))
            assert g_ == pytest.approx(float(w_), rel=1e-9, abs=tol), (part, got, want)


def test_zero_vector_reason_names_the_vector():
    s = solve(problem([0, 0, 0], [1, 2, 3]))
    cos = s.value("cos")
    assert cos.code == "zero_vector_named" and cos.params == ("a",)
    assert cos.reason.startswith("a ") and "zero vector" in cos.reason
    angle = s.value("angle_deg")
    assert isinstance(angle, Undefined) and "zero vector" in angle.reason
    s = solve(problem([1, 2, 3], [0, 0, 0]))
    assert s.value("cos").params == ("b",)


def test_no_nan_anywhere():
    for _, a, b, _ in CASES:
        for exact in (True, False):
            s = solve(problem(a, b), exact=exact)
            for v in s.answers.values():
                for x in (v if isinstance(v, tuple) else (v,)):
                    if isinstance(x, float):
                        assert math.isfinite(x)
                    elif isinstance(x, sp.Basic):
                        assert not x.has(sp.nan, sp.zoo, sp.oo)


def test_2d_has_no_cross_part():
    p = problem([3, 4], [4, 3])
    assert "cross" not in p.parts()
    with pytest.raises(KeyError):
        solve(p).value("cross")
    with pytest.raises(ProblemError):
        problem([3, 4], [4, 3], ask=["cross"])


def test_ask_limits_the_work():
    # only the dot product is asked: no length or angle step is computed
    s = solve(problem([1, 2, 2], [2, -1, 2], ask=["dot"]))
    assert list(s.answers) == ["dot"] and s.value("dot") == 4          # 2 − 2 + 4
    assert {st.name for st in s.steps} == {"dot"}


def test_angle_steps_record_their_inputs():
    s = solve(problem([1, 2, 2], [2, -1, 2]))
    step = s.step("cos")
    # cos = a·b / (|a||b|) = 4 / (3·3)
    assert step.inputs == {"a·b": 4, "|a|": 3, "|b|": 3}
    assert s.warnings == ()
