"""Issue 9, no crash: every order a student may write for a depth-sort problem gets a
verdict, and an internal fault in one row is that row's verdict ``error`` (in the row's
language), counted in the summary, never the end of the batch."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.grading import Grader
from solver.grading import batch

ROOT = Path(__file__).resolve().parents[1]
DEPTHSORT = sorted((ROOT / "problems").glob("depthsort-*.toml"))


def _order_parts(problem):
    sol = solve(problem)
    return [(p, sol.answers[p]) for p in ("sorted", "draw_order") if isinstance(sol.answers.get(p), list)]


@pytest.mark.parametrize("path", DEPTHSORT, ids=lambda p: p.stem)
def test_every_permutation_of_every_order_part_gets_a_verdict(path):
    problem = load_problem(path)
    grader = Grader("vi")
    for part, names in _order_parts(problem):
        for perm in itertools.permutations(names):
            r = grader.grade_part(problem, part, ", ".join(perm))
            assert r.verdict in ("correct", "partial", "incorrect"), (part, perm, r)


@pytest.mark.parametrize("path, part, answer", [
    ("depthsort-slides-scene", "draw_order", "T, S, G"),
    ("depthsort-piercing", "draw_order", "Q, P"),
    ("depthsort-cycle", "draw_order", "A, B.1, C, B.2"),
])
def test_the_orders_that_crashed_are_graded(path, part, answer):
    problem = load_problem(ROOT / "problems" / f"{path}.toml")
    r = Grader("en").grade_part(problem, part, answer)
    assert r.verdict in ("partial", "incorrect") and "TypeError" not in r.feedback


def test_slides_scene_orders_by_hand():
    """G (z = 10) is behind T and S everywhere; T and S have disjoint x-extents ([1, 4] and
    [5, 7]), so after G they may come in either order: exactly G, T, S and G, S, T paint it right."""
    problem = load_problem(ROOT / "problems" / "depthsort-slides-scene.toml")
    grader = Grader("en")
    right = {("G", "T", "S"), ("G", "S", "T")}
    for perm in itertools.permutations("GTS"):
        r = grader.grade_part(problem, "draw_order", ", ".join(perm))
        assert (r.verdict == "correct") == (perm in right), perm


class _Broken(Grader):
    """A grader whose comparison fails on one answer, as an unforeseen bug would."""

    def _compare(self, kind, ans, value, problem, cfg, sol, part):
        if getattr(ans, "text", None) == "999":
            raise ZeroDivisionError("simulated bug")
        return super()._compare(kind, ans, value, problem, cfg, sol, part)


@pytest.mark.allow_error
@pytest.mark.parametrize("lang, words", [("vi", "lỗi nội bộ"), ("en", "internal error")])
def test_internal_error_is_the_rows_verdict(lang, words):
    problem = load_problem(ROOT / "problems" / "lambert-abc.toml")
    results = _Broken(lang).grade(problem, {"N": "(1; 1; 1)", "I": "999"})
    assert results["I"].verdict == "error" and words in results["I"].feedback
    assert results["N"].verdict == "correct"
    if lang == "vi":
        assert "cannot" not in results["I"].feedback and "grade" not in results["I"].feedback


@pytest.mark.allow_error
def test_error_rows_are_counted_and_the_batch_goes_on(tmp_path):
    (tmp_path / "p").mkdir()
    (tmp_path / "p" / "lambert-abc.toml").write_bytes((ROOT / "problems" / "lambert-abc.toml").read_bytes())
    rows = [{"student": "s1", "problem": "lambert-abc", "part": "I", "answer": "999"},
            {"student": "s2", "problem": "lambert-abc", "part": "I", "answer": "(7+sqrt(2))/4"}]
    results = batch.grade_rows(rows, batch.ProblemSet(tmp_path / "p"), _Broken("vi"))
    assert [r.verdict for r in results] == ["error", "correct"]
    summary = batch.Summary()
    for row, r in zip(rows, results):
        summary.add(row, r)
    assert "error" in summary.text().splitlines()[4] and summary.parts[("lambert-abc", "I")]["error"] == 1


def test_a_class_file_of_realistic_answers_gets_a_verdict_per_row_and_no_error(tmp_path):
    """`cgsolve grade` on the teacher's table as a class file (each row its own student, then
    each paper as one student): one verdict per row, none `error`."""
    import csv

    from test_grading_teacher import PAPERS, TABLE

    rows = [{"student": f"S{i}", "problem": p, "part": part, "answer": a} for i, (p, part, a, _, _) in enumerate(TABLE)]
    for j, (p, answers, _, _, _) in enumerate(PAPERS):
        rows += [{"student": f"P{j}", "problem": p, "part": part, "answer": a} for part, a in answers.items()]
    src = tmp_path / "class.csv"
    with src.open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, ["student", "problem", "part", "answer"])
        w.writeheader()
        w.writerows(rows)
    summary = batch.grade_file(str(src), str(ROOT / "problems"), str(tmp_path / "out.csv"), lang="vi",
                               show_progress=False)
    with (tmp_path / "out.csv").open(encoding="utf-8") as fh:
        out = list(csv.DictReader(fh))
    assert len(out) == len(rows)
    assert all(r["verdict"] in ("correct", "partial", "incorrect", "invalid", "missing") for r in out)
    assert sum(c["error"] for c in summary.parts.values()) == 0
