"""Grading a class from a long CSV: student,problem,part,answer (other columns kept).

One output row for every input row, in order, whatever it holds: an unknown problem or
part is *invalid*, an empty answer *missing*; duplicate rows are kept as given. A
student's rows for one problem are graded together, so error carried forward works
across parts. The output is written atomically (temporary file, then rename).
"""

from __future__ import annotations

import csv
import io
import os
import sys
import tempfile
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ProblemError, SolverError
from ..problem import Problem, load_problem
from .grade import GradeResult, Grader
from .variants import make_variant, split_variant_id
from .words import feedback

REQUIRED = ("student", "problem", "part", "answer")
VERDICT_COLUMNS = ("correct", "partial", "incorrect", "invalid", "missing", "error")
ADDED = ("score", "max_score", "verdict", "feedback", "expected")


class ProblemSet:
    """Problems by id from a folder; variants ``ID@S`` are rebuilt on first use."""

    def __init__(self, folder: str | Path):
        self.by_id: dict[str, Problem] = {}
        for f in sorted(Path(folder).glob("*.toml")):
            p = load_problem(f)
            self.by_id[p.id] = p
        self._failed: set[str] = set()

    def get(self, name: str) -> Problem | None:
        if name in self.by_id:
            return self.by_id[name]
        if name in self._failed:
            return None
        split = split_variant_id(name)
        if split and split[0] in self.by_id:
            try:
                self.by_id[name] = make_variant(self.by_id[split[0]], split[1])
                return self.by_id[name]
            except SolverError:
                pass
        self._failed.add(name)
        return None


def read_rows(path: str | Path) -> tuple[list[str], list[dict]]:
    """Rows of a UTF-8 CSV (BOM and CRLF accepted; undecodable bytes kept, then refused per answer)."""
    data = Path(path).read_bytes()
    text = data.decode("utf-8-sig", errors="surrogateescape")
    reader = csv.DictReader(io.StringIO(text, newline=""))
    header = reader.fieldnames or []
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise ProblemError(str(path), missing[0], f"missing column {missing[0]!r} (the CSV needs {', '.join(REQUIRED)})")
    rows = [dict(r) for r in reader]
    return list(header), rows


@dataclass
class Summary:
    students: dict = field(default_factory=lambda: defaultdict(lambda: [0.0, 0.0]))
    parts: dict = field(default_factory=lambda: defaultdict(Counter))

    def add(self, row: dict, r: GradeResult) -> None:
        s = self.students[row.get("student") or "?"]
        s[0] += r.score
        s[1] += r.max_score
        self.parts[(row.get("problem") or "?", row.get("part") or "?")][r.verdict] += 1

    def text(self) -> str:
        """Two CSV tables: per student, then per part (names quoted where they need it)."""
        out = io.StringIO()
        w = csv.writer(out, lineterminator="\n")
        w.writerow(["student", "score", "max_score"])
        w.writerows([name, f"{sc:g}", f"{mx:g}"] for name, (sc, mx) in self.students.items())
        out.write("\n")
        w.writerow(["problem", "part", *VERDICT_COLUMNS])
        w.writerows([prob, part, *(c[v] for v in VERDICT_COLUMNS)] for (prob, part), c in self.parts.items())
        return out.getvalue().rstrip("\n")


def grade_rows(rows: list[dict], problems: ProblemSet, grader: Grader, progress=None) -> list[GradeResult]:
    """A GradeResult for every row, in order."""
    results: list[GradeResult | None] = [None] * len(rows)
    groups: dict[tuple, list[int]] = defaultdict(list)
    for i, row in enumerate(rows):
        groups[(row.get("student") or "", row.get("problem") or "")].append(i)
    for (student, pname), idx in groups.items():
        problem = problems.get(pname)
        if problem is None:
            for i in idx:
                results[i] = GradeResult(rows[i].get("part") or "", 0.0, 1.0, "invalid",
                                         feedback("unknown_problem", grader.lang, problem=pname), "")
            continue
        first: dict[str, int] = {}
        for i in idx:
            first.setdefault(rows[i].get("part") or "", i)
        graded = _safe_grade(grader, problem, {p: rows[i].get("answer") for p, i in first.items()})
        for i in idx:
            part = rows[i].get("part") or ""
            if first[part] == i and part in graded:
                results[i] = graded[part]
            else:   # a duplicate row: graded on its own
                results[i] = _safe_grade(grader, problem, {part: rows[i].get("answer")}).get(part)
        if progress is not None:
            progress.update(len(idx))
    return [r if r is not None else GradeResult("", 0.0, 1.0, "error", feedback("internal_error", grader.lang, name="?"), "")
            for r in results]


def _safe_grade(grader: Grader, problem: Problem, answers: dict) -> dict:
    """Grade, and if anything unexpected breaks, grade part by part so one row cannot stop the rest."""
    try:
        return grader.grade(problem, answers)
    except Exception:   # noqa: BLE001 - a bad row must not stop the batch
        out = {}
        for part, text in answers.items():
            try:
                out[part] = grader.grade(problem, {part: text})[part]
            except Exception as err:  # noqa: BLE001
                out[part] = GradeResult(part, 0.0, 1.0, "error",
                                        feedback("internal_error", grader.lang, name=type(err).__name__), "")
        return out


def write_rows_atomic(path: str | Path, header: list[str], rows: list[dict], results: list[GradeResult]) -> None:
    path = Path(path)
    out_header = [c for c in header if c not in ADDED] + list(ADDED)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent or ".")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="", errors="replace") as fh:   # undecodable input bytes become U+FFFD
            w = csv.writer(fh)
            w.writerow(out_header)
            kept = [c for c in header if c not in ADDED]
            for row, r in zip(rows, results):
                w.writerow([row.get(c) or "" for c in kept] + [f"{r.score:g}", f"{r.max_score:g}", r.verdict,
                                                                r.feedback, r.expected])
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)   # mkstemp makes it private; give it a normal file's mode
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def grade_file(answers_csv: str, problems_dir: str, out_csv: str, lang: str = "vi", show_progress=None) -> Summary:
    header, rows = read_rows(answers_csv)
    problems = ProblemSet(problems_dir)
    grader = Grader(lang)
    bar = None
    if show_progress is None:
        show_progress = sys.stderr.isatty()
    if show_progress:
        from tqdm import tqdm
        bar = tqdm(total=len(rows), unit="row", file=sys.stderr)
    try:
        results = grade_rows(rows, problems, grader, bar)
    finally:
        if bar is not None:
            bar.close()
    write_rows_atomic(out_csv, header, rows, results)
    summary = Summary()
    for row, r in zip(rows, results):
        summary.add(row, r)
    return summary
