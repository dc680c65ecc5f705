"""The JSON output: what `cgsolve solve --format json` writes is the document of DESIGN.md,
whatever the writer's shortcuts (remembered leaves, steps encoded as they are written)."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.report.format import json_leaf
from solver.report.jsonout import to_json, write_json

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = sorted((ROOT / "problems").glob("*.toml"))


def _reference_steps(solution) -> list:
    """The steps as the output contract spells them, each leaf made on its own."""
    return [{"name": s.name, "rule": s.rule, "inputs": {k: json_leaf(v) for k, v in s.inputs.items()},
             **json_leaf(s.value), **({"note": s.note} if s.note else {}),
             **({"substituted": True} if s.substituted else {})} for s in solution.steps if not s.internal]


@pytest.mark.parametrize("exact", [True, False], ids=["exact", "float"])
@pytest.mark.parametrize("path", PROBLEMS, ids=lambda p: p.stem)
def test_written_json_is_the_contract_document(path, exact):
    sol = solve(load_problem(path), exact=exact)
    out = io.StringIO()
    write_json(to_json(sol, for_writing=True), out)
    doc = json.loads(out.getvalue())
    assert doc["steps"] == json.loads(json.dumps(_reference_steps(sol)))
    assert doc["id"] == sol.problem.id and doc["exact"] is exact
    assert doc == json.loads(json.dumps(to_json(sol)))


def test_negative_zero_and_integer_leaves_are_not_merged():
    # Remembered leaves are keyed by type and bits: −0.0, 0.0, 1.0 and sympy's 1 stay apart.
    import sympy as sp
    from solver.report.jsonout import _leaves
    leaves = _leaves()
    assert leaves(-0.0)[1] != leaves(0.0)[1]
    assert leaves((1.0, -0.0))[0]["exact"] == "(1.0, -0.0)"
    assert leaves(sp.Integer(1))[0]["exact"] == "1" and leaves(1.0)[0]["exact"] == "1.0"


def test_several_documents_and_empty_lists_are_valid_json():
    sol = solve(load_problem(PROBLEMS[0]))
    out = io.StringIO()
    write_json([to_json(sol, for_writing=True), to_json(sol)], out)
    first, second = json.loads(out.getvalue())
    assert first == second
    out = io.StringIO()
    write_json({"steps": [], "answers": {}, "warnings": []}, out)
    assert json.loads(out.getvalue()) == {"steps": [], "answers": {}, "warnings": []}
