"""A teacher's decisions: ``cgsolve grade … --overrides FILE``.

The file is read like a class file (any encoding and separator :mod:`.classfile` reads) with
the columns ``student``, ``problem``, ``part``, ``score`` and, optionally, ``comment``; the
score is in the cell's points, as ``graded.csv`` writes them (``0,5`` or ``0.5``). Each row
replaces the grader's score of that cell on every run, and says so on the row, the sheets
and the class report; the grader's own verdict stays in the feedback. A row that names no
cell of the class file, a score that is no number or below 0, or a cell named twice is
refused before any grading (one line: the file, the row and why).
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import ProblemError
from .classfile import open_class_file

REQUIRED = ("student", "problem", "part", "score")
_SCORE = re.compile(r"[+]?\d{1,6}(?:[.,]\d{1,6})?")

WORDS = {
    "teacher": {"en": "teacher's decision: {score} of {max}{comment} (the grader gave {was}: {feedback})",
                "vi": "giáo viên chấm: {score}/{max}{comment} (máy chấm {was}: {feedback})"},
}


@dataclass(frozen=True)
class Decision:
    score: float
    comment: str
    row: int            # the data row of the overrides file (1: the first after the header)


def cell_key(student: str, problem: str, part: str) -> tuple[str, str, str]:
    """A graded cell as both files name it (surrounding spaces aside)."""
    return student.strip(), problem.strip(), part.strip()


def read_overrides(path: str | Path, encoding: str | None = None) -> dict[tuple, Decision]:
    """The decisions by cell, or ProblemError naming the file, the row and the reason."""
    cf = open_class_file(path, REQUIRED, encoding)
    comment_at = cf.column("comment")
    out: dict[tuple, Decision] = {}
    for n, cells in enumerate(cf.rows(), start=1):
        key = cell_key(cf.cell(cells, "student"), cf.cell(cells, "problem"), cf.cell(cells, "part"))
        text = cf.cell(cells, "score").strip()
        if not _SCORE.fullmatch(text):
            raise ProblemError(str(path), f"row {n}", f"score {text[:40]!r} is not a number of points (e.g. 0,5)")
        score = float(text.replace(",", "."))
        if not math.isfinite(score):
            raise ProblemError(str(path), f"row {n}", f"score {text[:40]!r} is not a number of points")
        if key in out:
            raise ProblemError(str(path), f"row {n}", f"the cell {_shown(key)} is already decided in row {out[key].row}")
        comment = cells[comment_at].strip() if comment_at is not None and comment_at < len(cells) else ""
        out[key] = Decision(score, comment, n)
    return out


def check(decisions: dict[tuple, Decision], cells: set, path: str | Path) -> None:
    """Every decision names a cell of the class file (student, problem, part), or ProblemError."""
    for key, d in sorted(decisions.items(), key=lambda kv: kv[1].row):
        if key not in cells:
            raise ProblemError(str(path), f"row {d.row}", f"no graded cell {_shown(key)} in the class file")


def apply(decision: Decision, result, lang: str):
    """The result as the teacher decided it: their score (at most the cell's points), the verdict
    that score means, the teacher's comment, and what the grader had said."""
    score = min(max(decision.score, 0.0), result.max_score)
    verdict = "correct" if score >= result.max_score > 0 else ("partial" if score > 0 else "incorrect")
    comment = f" — {decision.comment}" if decision.comment else ""
    text = WORDS["teacher"][lang].format(score=_points(score, lang), max=_points(result.max_score, lang),
                                         comment=comment, was=_points(result.score, lang), feedback=result.feedback)
    return dataclasses.replace(result, score=score, verdict=verdict, feedback=text, teacher=True)


def _points(x: float, lang: str) -> str:
    s = f"{x:g}"
    return s.replace(".", ",") if lang == "vi" else s


def _shown(key: tuple) -> str:
    student, problem, part = (k[:60] for k in key)
    return f"(student {student!r}, problem {problem!r}, part {part!r})"
