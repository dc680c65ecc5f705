"""The grader's agreement with the teacher-graded corpus (issue 17).

    python bench/agreement.py [--corpus DIR] [--set dev|holdout|all] [--list] [--lang vi|en]

Each row of ``<corpus>/<set>.csv`` (``--corpus``, default ``tests/data/corpus``; the second
teacher's corpus is ``tests/data/corpus2``) is graded as ``cgsolve grade`` grades a class file
(``solver.grading.batch.grade_rows`` over the bundled ``problems/``), each row as its own student,
so no answer carries forward into another. A row agrees when the tool's score and the teacher's,
both as fractions of the part's credit, are within 0.25 of each other; an ``error`` verdict never
agrees. Printed: agreement overall, per topic and per answer kind, and the rows a teacher scored
above 0 that the tool called invalid (unreadable); ``--list`` lists every disagreement.
The holdout is measured only at the end of issue 17's work (see tests/data/corpus/README.md).
"""

from __future__ import annotations

import argparse
import csv
import sys
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from solver.grading import GradeResult, Grader  # noqa: E402
from solver.grading.batch import BrokenProblem, ProblemSet, grade_rows  # noqa: E402
from solver.grading.grade import part_kind  # noqa: E402

CORPUS = ROOT / "tests" / "data" / "corpus"
WITHIN = 0.25


@dataclass(frozen=True)
class Graded:
    row: dict
    topic: str
    kind: str
    result: GradeResult

    @property
    def teacher(self) -> float:
        return float(self.row["teacher_score"])

    @property
    def tool(self) -> float:
        r = self.result
        return r.score / r.max_score if r.max_score else 0.0

    @property
    def agrees(self) -> bool:
        return self.result.verdict != "error" and abs(self.tool - self.teacher) <= WITHIN + 1e-9

    @property
    def refused(self) -> bool:
        """A teacher gave credit; the tool could not read the answer."""
        return self.teacher > 0 and self.result.verdict == "invalid"


def load(which: str, corpus: Path = CORPUS) -> list[dict]:
    names = ("dev", "holdout") if which == "all" else (which,)
    rows = []
    for name in names:
        with open(Path(corpus) / f"{name}.csv", encoding="utf-8", newline="") as fh:
            rows += list(csv.DictReader(fh))
    return rows


def grade_corpus(rows: list[dict], lang: str = "vi") -> list[Graded]:
    """Every row graded on the class-file path; a row that breaks anything is an ``error``."""
    problems, grader = ProblemSet(ROOT / "problems"), Grader(lang)
    as_class = [{"student": r["id"], "problem": r["problem"], "part": r["part"], "answer": r["answer"]} for r in rows]
    try:
        results = grade_rows(as_class, problems, grader)
    except Exception:   # noqa: BLE001 - then row by row, so one row cannot hide the others
        results = [_one(row, problems, grader) for row in as_class]
    return [Graded(row, *_topic_kind(problems, row), result) for row, result in zip(rows, results)]


def _one(row: dict, problems: ProblemSet, grader: Grader) -> GradeResult:
    try:
        return grade_rows([row], problems, grader)[0]
    except Exception as err:  # noqa: BLE001
        return GradeResult(row["part"], 0.0, 1.0, "error", f"{type(err).__name__}: {err}", "")


def _topic_kind(problems: ProblemSet, row: dict) -> tuple[str, str]:
    try:
        problem = problems.get(row["problem"])
        if problem is None or isinstance(problem, BrokenProblem):
            return "?", "?"
        return problem.topic, part_kind(row["part"], None, problem)
    except Exception:   # noqa: BLE001 - an unknown part: counted under "?"
        return "?", "?"


def _line(label: str, graded: list[Graded]) -> str:
    ok = sum(g.agrees for g in graded)
    return f"  {label:<12} {ok:>5}/{len(graded):<5} {100 * ok / len(graded):6.1f} %"


def report(graded: list[Graded], which: str, show_list: bool) -> str:
    out = [f"corpus set: {which}, {len(graded)} rows, agreement = tool within {WITHIN} of the teacher",
           _line("overall", graded)]
    for title, key in (("per topic", lambda g: g.topic), ("per answer kind", lambda g: g.kind)):
        groups = defaultdict(list)
        for g in graded:
            groups[key(g)].append(g)
        out.append(title + ":")
        out += [_line(name, groups[name]) for name in sorted(groups)]
    refused = [g for g in graded if g.refused]
    errors = [g for g in graded if g.result.verdict == "error"]
    out.append(f"teacher scored > 0, tool said invalid: {len(refused)}")
    out.append(f"error verdicts: {len(errors)}")
    if show_list:
        out.append("disagreements (id | problem | part | answer | teacher | tool verdict score | feedback):")
        for g in graded:
            if not g.agrees:
                r = g.result
                out.append(f"  {g.row['id']} | {g.row['problem']} | {g.row['part']} | {g.row['answer']!r} | "
                           f"{g.teacher:g} | {r.verdict} {g.tool:.2f} | {r.feedback}")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--corpus", type=Path, default=CORPUS, help="the corpus folder (dev.csv, holdout.csv)")
    ap.add_argument("--set", choices=("dev", "holdout", "all"), default="dev")
    ap.add_argument("--list", action="store_true", help="list every disagreement")
    ap.add_argument("--lang", choices=("vi", "en"), default="vi", help="the feedback's language (as cgsolve grade)")
    args = ap.parse_args(argv)
    print(report(grade_corpus(load(args.set, args.corpus), args.lang), args.set, args.list))
    return 0


if __name__ == "__main__":
    sys.exit(main())
