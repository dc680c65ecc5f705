"""Variants of one exercise solved as one batch (solver.floatbatch.derive_many) give what the
float path gives one problem at a time: the same steps, values, error bounds, warnings and
fallbacks, bit for bit, on the study's typical and adversarial batches (decisions that differ
split the batch). Expected numbers in the hand-worked cases are worked out by hand."""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import pytest

from solver import parse_problem
from solver import floatbatch
from solver.arith import BoundedFloat
from solver.derivation import Undefined
from solver.solve import derive, derive_many

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.study import topics as study  # noqa: E402


def _text(x) -> str:
    return re.sub(r" at 0x[0-9a-f]+", "", repr(x))


def _live(v):
    if isinstance(v, BoundedFloat):
        return ("bf", v.v.hex(), v.e.hex())
    if isinstance(v, tuple):
        return tuple(_live(c) for c in v)
    return _text(v)


def _record(d):
    steps = [(n, s.rule, _text(s.value), _text(s.params), s.note, _text(s.note_params), s.substituted, s.internal)
             for n, s in d.steps.items()]
    return steps, [(n, _live(v)) for n, v in d._live.items()], _text(d.warnings), d.used_exact_run


@pytest.fixture
def built(monkeypatch):
    """How many derivations were filled from a tape (so a test is not passed by the
    one-at-a-time path alone)."""
    count = [0]
    real = floatbatch._build

    def counting(*args):
        count[0] += 1
        return real(*args)
    monkeypatch.setattr(floatbatch, "_build", counting)
    return count


@pytest.mark.parametrize("topic", study.TOPICS, ids=lambda t: t.name)
@pytest.mark.parametrize("kind", ["typical", "adversarial"])
def test_batch_equals_one_at_a_time(topic, kind):
    _, _, problems = study.batch(topic, kind, 24 if topic.name != "phong" else 12, seed=3)
    one = [_record(derive(p)) for p in problems]
    many = [_record(d) for d in derive_many(problems)]
    for p, a, b in zip(problems, one, many):
        assert a == b, p.id


def _vectors(pairs) -> list:
    return [parse_problem(f'id = "v{i}"\ntopic = "vectors"\ntitle = {{vi = "t", en = "t"}}\n'
                          f'[given]\na = {list(a)}\nb = {list(b)}\n') for i, (a, b) in enumerate(pairs)]


def test_hand_worked_vectors_in_one_batch(built):
    # a = (1, 2, 3), b = (4, 5, 6): a·b = 4 + 10 + 18 = 32, a × b = (2·6 − 3·5, 3·4 − 1·6, 1·5 − 2·4)
    # = (−3, 6, −3), |a| = √14; a = (2, 0, 0), b = (0, 3, 0): a·b = 0, cos θ = 0, θ = 90°;
    # a = (0, 0, 0): no direction, so cos θ is undefined (the batch's other decision).
    pairs = [((1, 2, 3), (4, 5, 6)), ((2, 0, 0), (0, 3, 0)), ((0, 0, 0), (1, 1, 1))] + \
            [((k, 1, 2), (3, k, 1)) for k in range(1, 10)]
    ds = derive_many(_vectors(pairs))
    assert built[0] >= 8                       # the batch went through a tape
    first = ds[0].steps
    assert first["dot"].value == 32.0 and first["cross"].value == (-3.0, 6.0, -3.0)
    la = ds[0]._live["len_a"]
    assert abs(la.v - math.sqrt(14)) <= la.e and la.e < 1e-14
    assert ds[1].steps["dot"].value == 0.0 and ds[1].steps["cos"].value == 0.0
    angle = ds[1]._live["angle_deg"]
    assert abs(angle.v - 90.0) <= angle.e < 1e-9
    assert isinstance(ds[2].steps["cos"].value, Undefined)
    # (k, 1, 2)·(3, k, 1) = 3k + k + 2 = 4k + 2
    assert [d.steps["dot"].value for d in ds[3:]] == [4.0 * k + 2 for k in range(1, 10)]


def test_a_number_used_as_a_name_is_structure():
    # the pixel's coordinates name the parts (z.P1.3,4): variants are grouped by pixel
    def zb(i, px):
        return parse_problem(f'id = "z{i}"\ntopic = "zbuffer"\ntitle = {{vi = "t", en = "t"}}\n'
                             f'[given]\npixels = [{list(px)}]\n'
                             f'[given.planes.P1]\nA = 1\nB = 2\nC = 4\nD = {-10 - i}\n'
                             f'[given.planes.P2]\nA = 0\nB = 0\nC = 1\nD = -3\n')
    problems = [zb(i, (i % 2, 1)) for i in range(20)]
    many = derive_many(problems)
    # z = −(A·x + B·y + D)/C: P1 at (1, 1) for i = 1 is −(1 + 2 − 11)/4 = 2
    assert many[1].steps["z.P1.1,1"].value == 2.0
    assert [_record(d) for d in many] == [_record(derive(p)) for p in problems]


def test_an_exact_square_root_has_no_bound():
    # |(0, 0, 1)| = 1 and |(1, 2, 2)| = √9 = 3 exactly; √2 is irrational, √(1/4) = 1/2 exactly
    from solver import geometry as g
    one = g.norm(tuple(BoundedFloat(float(c), 0.0) for c in (0, 0, 1)))
    three = g.norm(tuple(BoundedFloat(float(c), 0.0) for c in (1, 2, 2)))
    assert (one.v, one.e, three.v, three.e) == (1.0, 0.0, 3.0, 0.0)
    assert BoundedFloat(0.25, 0.0).sqrt().e == 0.0
    r2 = BoundedFloat(2.0, 0.0).sqrt()
    assert r2.e > 0 and abs(r2.v - math.sqrt(2)) <= r2.e
    # so "N_B = (0, 0, 1) is already of length 1" is decided in floats, without an exact run
    problem = parse_problem('id = "ph"\ntopic = "phong"\ntitle = {vi = "t", en = "t"}\n'
                            '[given]\npolygon = { A = [0, 0], B = [4, 0], C = [4, 4], D = [0, 4] }\n'
                            'normals = { A = [-1, 3, 1], B = [0, 0, 1], C = [-2, 0, 6], D = [-2, 1, 9] }\n'
                            'kd = 0.5\nlights = [ { intensity = 10, direction = [6, 1, 4] } ]\n'
                            'ratios = { m = 0.54, n = 0.13, x = 0.43 }\n')
    assert not derive(problem).used_exact_run


@pytest.mark.parametrize("pid", ["backface-cube-face-table", "lambert-abc", "vectors-slides-operations"])
def test_an_exams_variants_batch_as_they_derive(pid):
    # an exam moves some numbers and keeps others (the cube, not the eye): the steps whose
    # numbers every variant shares are built once; every variant still equals its own derive()
    from solver import load_problem, solve
    from solver.grading.variants import make_variant
    problem = load_problem(ROOT / "problems" / f"{pid}.toml")
    original = solve(problem)
    variants = [make_variant(problem, seed, original) for seed in range(1, 11)]
    floatbatch.forget()
    many = derive_many(variants)
    assert floatbatch.STATS["from_tape"] >= 8
    assert [_record(d) for d in many] == [_record(derive(v)) for v in variants]
