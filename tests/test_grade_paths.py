"""Issue 20: the grader's fast path (variant files read, a named mistake re-run for one part,
N processes) writes the bytes its full path writes (every variant searched again, every
mistake a whole re-run, one process): graded.csv and the class report with every sheet, on the
bundled problems and on a small variant exam. Not timed: bench/grade_speed.py times them."""

import csv
import random
import sys
from pathlib import Path

import pytest

from solver.classroom.report import write_report
from solver.grading import Grader
from solver.grading.batch import grade_file
from solver.problem import load_problem
from solver.solve import solve

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import exam_class  # noqa: E402


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _graded(src: Path, problems: Path, out: Path, **kwargs) -> tuple[bytes, dict]:
    rows = []
    summary = grade_file(str(src), str(problems), str(out / "graded.csv"), "vi", show_progress=False,
                         on_row=rows.append, **kwargs)
    write_report(rows, summary.problems, "vi", out / "report", grader=summary.grader, names=summary.names)
    return (out / "graded.csv").read_bytes(), _files(out / "report")


def _bundled_class(path: Path) -> Path:
    """Three students answering every part of every bundled problem: the expected answer, that
    answer with a digit changed, or a text the reader cannot take (so ECF, named mistakes and
    invalid answers all happen)."""
    rng = random.Random(20)
    grader = Grader("vi")
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        for f in sorted((ROOT / "problems").glob("*.toml")):
            problem = load_problem(f)
            sol = solve(problem)
            for student in ("A", "B", "C"):
                for part in sol.parts:
                    if part not in sol.answers:
                        continue
                    right = grader.grade_part(problem, part, "").expected
                    r = rng.random()
                    answer = (right if r < 0.5 else exam_class.mistaken(right, rng) if r < 0.9 else "(1;")
                    w.writerow([student, problem.id, part, answer])
    return path


def test_the_bundled_problems_grade_to_the_same_bytes_on_both_paths(tmp_path):
    src = _bundled_class(tmp_path / "class.csv")
    (tmp_path / "full").mkdir()
    (tmp_path / "fast").mkdir()
    full = _graded(src, ROOT / "problems", tmp_path / "full", full=True)
    fast = _graded(src, ROOT / "problems", tmp_path / "fast", jobs=2)
    assert full[0] == fast[0]
    assert full[1] == fast[1] and len(full[1]) == 3 + 3 + 1     # index, stats, gradebook, 3 sheets, the record


@pytest.fixture(scope="module")
def variant_exam(tmp_path_factory):
    return exam_class.build(tmp_path_factory.mktemp("vexam"), students=4)


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_variant_exam_grades_to_the_same_bytes_on_both_paths(variant_exam, tmp_path, jobs):
    folder, filled = variant_exam
    (tmp_path / "full").mkdir()
    (tmp_path / "fast").mkdir()
    full = _graded(filled, folder / "problems", tmp_path / "full", full=True)
    fast = _graded(filled, folder / "problems", tmp_path / "fast", jobs=jobs)
    assert full[0] == fast[0]
    assert full[1] == fast[1] and len(full[1]) == 3 + 4 + 1     # index, stats, gradebook, 4 sheets, the record
    verdicts = {row["verdict"] for row in csv.DictReader((tmp_path / "fast" / "graded.csv").open(encoding="utf-8-sig"))}
    assert {"correct", "incorrect"} <= verdicts


# one problem per topic with variants, and the special cases a variant keeps (a light behind the
# face, a point on an edge, a zero normal)
_SHARED = ("lambert-abc", "lambert-behind-unclamped", "phong-quad", "phong-segment-ratios", "gouraud-rectangle",
           "gouraud-triangle-scanline-vertex", "backface-pyramid-p555", "vectors-slides-operations",
           "zbuffer-two-planes-pixel", "zbuffer-shared-edge")


@pytest.mark.parametrize("name", _SHARED)
def test_variants_of_one_structure_share_what_each_part_is_computed_from(name):
    """The fast path computes a part's steps (``depends_on``) once per structure of an exercise's
    variants; every variant's own lazy run (the full path's) records the same steps."""
    from solver.grading.variants import make_variant
    original = load_problem(ROOT / "problems" / f"{name}.toml")
    fast, full = Grader("vi"), Grader("vi", full=True)
    variants = []
    for seed in range(1, 7):
        try:
            variants.append(make_variant(original, seed))
        except Exception:  # noqa: BLE001 - a seed without a variant is no variant to compare
            continue
    assert len(variants) >= 4
    structures = {fast._structure(v) for v in variants}
    for v in variants:
        for part in v.parts():
            assert fast.depends_on(v, part) == full.depends_on(v, part), (v.id, part)
    assert len(structures) < len(variants) or name.startswith("zbuffer")      # shared, so computed fewer times


@pytest.mark.parametrize("name", _SHARED + ("depthsort-slides-scene", "lambert-point-light-ambient", "phong-specular"))
def test_a_rule_whose_conventions_a_part_never_reads_is_the_plain_run_there(name):
    """The fast path takes a part's plain float run for a named rule whose conventions that run
    never reads (nor compares its ``mistake`` with the rule's name); the rule's own re-run (the
    full path's) gives the same value there, and a rule the run does read is re-run."""
    from solver.grading.grade import _unread
    from solver.grading.misconceptions import mistakes_for
    problem = load_problem(ROOT / "problems" / f"{name}.toml")
    grader = Grader("vi")
    taken = rerun = 0
    for part in problem.parts():
        reads = grader._lazy(problem, part)[1]
        plain = solve(problem, exact=False, ask=[part], trace=False).answers.get(part)
        for rule in mistakes_for(problem):
            if not _unread(rule, problem, reads):
                rerun += 1
                continue
            taken += 1
            try:
                own = solve(problem, exact=False, ask=[part], trace=False, conventions=dict(rule.conventions))
            except Exception:  # noqa: BLE001 - the plain run succeeded: the rule's must too
                pytest.fail(f"{rule.name} fails on {part} where the plain run does not")
            assert repr(own.answers.get(part)) == repr(plain), (part, rule.name)
    assert taken and rerun


def test_a_topic_that_cannot_use_the_stand_in_for_no_mistake_is_run_as_it_is(monkeypatch):
    """Should a topic do with ``conventions.get("mistake")`` what None allows and the stand-in
    does not, its part is run untracked, every rule is re-run, and the grade is the full path's."""
    from solver.grading import grade as G

    def refuse(self, other):
        raise TypeError("not None")
    monkeypatch.setattr(G._NoMistake, "__eq__", refuse)
    problem = load_problem(ROOT / "problems" / "lambert-abc.toml")
    fast, full = Grader("en"), Grader("en", full=True)
    assert {"mistake", "clamp"} <= fast._lazy(problem, "I")[1]
    # right; wrong; |N| left in (N = (1; 1; 1), no ambient: I·√3 = 3,6435); N reversed (cos θ < 0, clamped: 0)
    for answer, rule in (("(7 + sqrt(2))/4", ""), ("2,2", ""), ("3,6435", "unnormalized_normal"),
                         ("0", "reversed_order")):
        graded = fast.grade_part(problem, "I", answer)
        assert graded == full.grade_part(problem, "I", answer) and graded.rule == rule
