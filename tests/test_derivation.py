"""The derivation spine: ask limits the work, substitution re-runs, undefined propagation,
the exact fallback of the float path, and rendering of every bundled problem."""

import re
from pathlib import Path

import pytest
import sympy as sp

from solver import Undefined, load_problem, parse_problem, solve
from solver.derivation import Derivation
from solver.report.jsonout import to_json
from solver.report.text import render_text

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = sorted((ROOT / "problems").glob("*.toml"))

LAMBERT = """
id = "t"
topic = "lambert"
title = { vi = "t", en = "t" }
[given]
points = { A = [0, 0, 1], B = [1, 0, 0], C = [0, 1, 0] }
face = "ABC"
kd = 0.25
lights = [ { intensity = 9, direction = ["sqrt(2)", 3, 4] } ]
"""


def test_ask_limits_the_work_to_what_the_part_needs():
    sol = solve(parse_problem(LAMBERT), ask=["cos.1"])
    names = [s.name for s in sol.steps]
    assert "cos.1" in names and "N" in names
    assert "I" not in names and "diffuse.1" not in names
    assert list(sol.answers) == ["cos.1"]


def test_substituted_step_is_used_and_not_computed():
    # with N = (1, 1, 0): n = (1, 1, 0)/√2, L = (√2, 3, 4)/√27, cos = (√2 + 3)/(√2·√27)
    # I = 9 · 1/4 · cos = 9(√2 + 3)/(4√54) = (√2 + 3)·9/(4·3√6) = 3(√2 + 3)/(4√6)
    sol = solve(parse_problem(LAMBERT), substitute={"N": (sp.Integer(1), sp.Integer(1), sp.Integer(0))})
    expected = 3 * (sp.sqrt(2) + 3) / (4 * sp.sqrt(6))
    assert sp.simplify(sol.value("I") - expected) == 0
    assert sol.step("N").substituted
    assert not any(s.name in ("e1", "e2") for s in sol.steps)   # the edge vectors are not needed


def test_substitution_works_in_the_float_path_too():
    sol = solve(parse_problem(LAMBERT), exact=False, substitute={"cos.1": sp.Rational(1, 2)})
    assert sol.value("I") == pytest.approx(9 * 0.25 * 0.5)


def test_undefined_input_makes_the_step_undefined_with_a_reason():
    text = LAMBERT.replace('B = [1, 0, 0], C = [0, 1, 0]', 'B = [0, 0, 2], C = [0, 0, 3]')
    sol = solve(parse_problem(text))
    assert isinstance(sol.value("I"), Undefined)
    assert "collinear" in sol.value("I").reason


def test_float_decision_too_close_to_call_comes_from_the_exact_run(monkeypatch):
    # eye on the plane of face ABC (x + y + z = 1 through thirds): V·N = 0 exactly, but the
    # float coordinates 1/3 are inexact, so the float sign cannot be trusted: exact decides,
    # already at V·N (a value whose bound contains 0 is taken from the exact run, so the
    # 0 shown beside "edge-on" is the exact 0, not a float ±1e-17).
    text = """
id = "t"
topic = "backface"
title = { vi = "t", en = "t" }
[given]
points = { A = ["1/3", "1/3", "1/3"], B = ["2/3", "1/3", 0], C = ["1/3", "2/3", 0] }
faces = ["ABC"]
eye = ["1/7", "3/7", "3/7"]
"""
    calls = []
    original = Derivation._from_exact_twin

    def spy(self, name):
        calls.append(name)
        return original(self, name)
    monkeypatch.setattr(Derivation, "_from_exact_twin", spy)
    p = parse_problem(text)
    assert solve(p).value("faces.ABC.status") == "edge_on"
    fl = solve(p, exact=False)
    assert fl.value("faces.ABC.status") == "edge_on"
    assert "faces.ABC.VdotN" in calls
    assert fl.value("faces.ABC.VdotN") == 0.0


@pytest.mark.parametrize("path", PROBLEMS, ids=lambda p: p.stem)
def test_every_bundled_problem_renders_in_both_languages(path):
    sol = solve(load_problem(path))
    for lang in ("vi", "en"):
        text = render_text(sol, lang)
        assert not re.search(r"[=≈(;,]\s*-?(nan|inf)\b", text.lower()), "a NaN or inf value was printed"
        assert sol.problem.title[lang] in text
    doc = to_json(sol)
    assert doc["id"] == sol.problem.id and doc["answers"]


@pytest.mark.parametrize("path", PROBLEMS, ids=lambda p: p.stem)
def test_float_path_gives_the_same_decisions_on_bundled_problems(path):
    p = load_problem(path)
    exact, floats = solve(p), solve(p, exact=False)
    for part, v in exact.answers.items():
        f = floats.answers[part]
        if isinstance(v, (str, list)):
            assert f == v, part
        elif isinstance(v, Undefined):
            assert isinstance(f, Undefined), part
