"""Issue 17: the teacher-graded corpus (tests/data/corpus) is well formed.

Only its form is checked here: every row names a bundled problem (or a variant of one) and a
graded part of it, scores are fractions of the part's credit, ids are unique, every topic and
answer kind is there, the holdout is a fifth, and the CSVs are what build.py lays out from the
hand-written sources. The grader's agreement with it is measured by bench/agreement.py; no
threshold is asserted here.
"""

from __future__ import annotations

import csv
import importlib.util
import sys
from collections import Counter
from functools import lru_cache
from pathlib import Path

import pytest

from solver import solve
from solver.grading.batch import ProblemSet
from solver.grading.grade import part_kind
from solver.parts import Kind
from solver.problem import TOPICS

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "data" / "corpus"
COLUMNS = ["id", "problem", "part", "answer", "teacher_score", "reason"]


def _read(name: str) -> list[dict]:
    with open(CORPUS / f"{name}.csv", encoding="utf-8", newline="") as fh:
        reader = csv.DictReader(fh)
        assert reader.fieldnames == COLUMNS, (name, reader.fieldnames)
        return list(reader)


DEV, HOLDOUT = _read("dev"), _read("holdout")
ROWS = DEV + HOLDOUT
PROBLEMS = ProblemSet(ROOT / "problems")


@lru_cache(maxsize=None)
def _graded_parts(problem_id: str) -> dict[str, str]:
    """part → answer kind, for every part the problem's solution answers and the grader grades."""
    problem = PROBLEMS.get(problem_id)
    assert problem is not None and hasattr(problem, "topic"), f"{problem_id}: no such problem or variant"
    answers = solve(problem, exact=False).answers
    kinds = {part: part_kind(part, None, problem) for part in answers}
    return {part: kind for part, kind in kinds.items() if kind != Kind.RECORD.value}


def _topic(problem_id: str) -> str:
    return PROBLEMS.get(problem_id).topic


def test_ids_are_unique():
    counts = Counter(r["id"] for r in ROWS)
    assert not [i for i, n in counts.items() if n > 1]


def test_every_problem_and_part_exists():
    missing = [(r["id"], r["problem"], r["part"]) for r in ROWS if r["part"] not in _graded_parts(r["problem"])]
    assert not missing, missing[:20]


def test_scores_are_fractions_of_the_credit_and_each_row_has_a_reason():
    bad = [r["id"] for r in ROWS if not 0 <= float(r["teacher_score"]) <= 1 or not r["reason"].strip()]
    assert not bad, bad[:20]


def test_every_topic_and_answer_kind_is_present():
    topics = Counter(_topic(r["problem"]) for r in ROWS)
    kinds = Counter(_graded_parts(r["problem"])[r["part"]] for r in ROWS)
    assert set(topics) == set(TOPICS), topics
    assert set(kinds) == {k.value for k in Kind} - {Kind.RECORD.value}, kinds


def test_at_least_1500_rows():
    assert len(ROWS) >= 1500, len(ROWS)


def test_the_holdout_is_a_fifth_of_each_topic():
    assert 0.18 <= len(HOLDOUT) / len(ROWS) <= 0.22, (len(HOLDOUT), len(ROWS))
    dev, held = Counter(_topic(r["problem"]) for r in DEV), Counter(_topic(r["problem"]) for r in HOLDOUT)
    for topic in TOPICS:
        assert 0.15 <= held[topic] / (dev[topic] + held[topic]) <= 0.25, (topic, dev[topic], held[topic])


def test_the_csvs_are_built_from_the_sources():
    spec = importlib.util.spec_from_file_location("corpus_build", CORPUS / "build.py")
    build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build)
    dev, holdout = build.build()
    assert dev == DEV and holdout == HOLDOUT, "run python tests/data/corpus/build.py"


@pytest.mark.parametrize("topic", TOPICS)
def test_each_topic_has_wrong_and_right_answers(topic):
    scores = [float(r["teacher_score"]) for r in ROWS if _topic(r["problem"]) == topic]
    assert scores.count(1.0) >= 20 and scores.count(0.0) >= 20, (topic, len(scores))


def _agreement_tool():
    spec = importlib.util.spec_from_file_location("bench_agreement", ROOT / "bench" / "agreement.py")
    tool = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = tool        # its dataclasses look their module up there
    spec.loader.exec_module(tool)
    return tool


@pytest.mark.allow_error          # builds an `error` result on purpose: it must not count as agreeing
def test_agreement_counts_within_a_quarter_and_never_an_error():
    tool = _agreement_tool()
    from solver.grading import GradeResult
    row = {"id": "x", "problem": "lambert-abc", "part": "I", "answer": "2,1", "teacher_score": "0.75", "reason": ""}

    def graded(score, verdict, teacher="0.75"):
        return tool.Graded({**row, "teacher_score": teacher}, "lambert", "number",
                           GradeResult("I", score, 1.0, verdict, "", ""))
    assert graded(0.5, "partial").agrees and graded(1.0, "correct").agrees
    assert not graded(0.0, "incorrect").agrees
    assert not graded(0.0, "error", teacher="0").agrees
    assert graded(0.0, "invalid").refused and not graded(0.0, "invalid", teacher="0").refused


def test_agreement_tool_grades_rows_it_cannot_read_without_stopping():
    tool = _agreement_tool()
    rows = [dict(r) for r in DEV[:3]]
    rows += [{**DEV[0], "id": "odd-1", "answer": "\x00" * 5000}, {**DEV[0], "id": "odd-2", "answer": "="}]
    graded = tool.grade_corpus(rows)
    assert len(graded) == len(rows)
    text = tool.report(graded, "dev", True)
    assert "overall" in text and "per answer kind:" in text


# The second teacher's corpus (tests/data/corpus2, written blind to the first and to the reader):
# the same form checks, a quarter of each topic in the holdout; agreement is not asserted here.
CORPUS2 = ROOT / "tests" / "data" / "corpus2"


def _read2(name: str) -> list[dict]:
    with open(CORPUS2 / f"{name}.csv", encoding="utf-8", newline="") as fh:
        reader = csv.DictReader(fh)
        assert reader.fieldnames == COLUMNS, (name, reader.fieldnames)
        return list(reader)


DEV2, HOLDOUT2 = _read2("dev"), _read2("holdout")
ROWS2 = DEV2 + HOLDOUT2


def test_corpus2_ids_are_unique_and_it_has_800_rows():
    counts = Counter(r["id"] for r in ROWS2)
    assert not [i for i, n in counts.items() if n > 1]
    assert len(ROWS2) >= 800, len(ROWS2)


def test_corpus2_every_problem_and_part_exists():
    missing = [(r["id"], r["problem"], r["part"]) for r in ROWS2 if r["part"] not in _graded_parts(r["problem"])]
    assert not missing, missing[:20]


def test_corpus2_scores_are_fractions_and_each_row_has_a_reason():
    bad = [r["id"] for r in ROWS2 if not 0 <= float(r["teacher_score"]) <= 1 or not r["reason"].strip()]
    assert not bad, bad[:20]


def test_corpus2_covers_every_topic_answer_kind_and_some_variants():
    topics = Counter(_topic(r["problem"]) for r in ROWS2)
    kinds = Counter(_graded_parts(r["problem"])[r["part"]] for r in ROWS2)
    assert set(topics) == set(TOPICS), topics
    assert set(kinds) == {k.value for k in Kind} - {Kind.RECORD.value}, kinds
    assert any("@" in r["problem"] for r in ROWS2)


def test_corpus2_holdout_is_a_quarter_of_each_topic():
    assert 0.22 <= len(HOLDOUT2) / len(ROWS2) <= 0.28, (len(HOLDOUT2), len(ROWS2))
    dev, held = Counter(_topic(r["problem"]) for r in DEV2), Counter(_topic(r["problem"]) for r in HOLDOUT2)
    for topic in TOPICS:
        assert 0.2 <= held[topic] / (dev[topic] + held[topic]) <= 0.3, (topic, dev[topic], held[topic])


def test_corpus2_csvs_are_built_from_the_sources():
    spec = importlib.util.spec_from_file_location("corpus2_build", CORPUS2 / "build.py")
    build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build)
    dev, holdout = build.build()
    assert dev == DEV2 and holdout == HOLDOUT2, "run python tests/data/corpus2/build.py"


def test_agreement_tool_reads_another_corpus_folder():
    tool = _agreement_tool()
    assert tool.load("dev", CORPUS2) == DEV2 and tool.load("holdout", CORPUS2) == HOLDOUT2
    assert tool.load("dev") == DEV              # the default stays tests/data/corpus
