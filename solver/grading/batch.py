"""Grading a class from a long CSV: student,problem,part,answer (other columns kept).

One output row for every input row, in order, whatever it holds: an unknown problem or
part is *invalid*, an empty answer *missing*, a row naming a broken problem file *error*;
duplicate rows are kept as given. A student's rows for one problem are graded together,
so error carried forward works across parts.

Class files come as spreadsheets write them (:mod:`.classfile`): ``,`` ``;`` or tab
separated, UTF-8 with or without BOM, UTF-16, or cp1258. Rows are streamed: a first pass
checks the file and notes where each student's problem ends, the second grades each group
when its last row is read and writes rows out in order, so memory does not grow with the
class (only with how far one student's rows are spread). The output is written to a
temporary file beside it and renamed over it at the end; an interrupt (Ctrl-C, SIGTERM)
removes the temporary file and leaves any earlier output untouched.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import os
import re
import sys
import tempfile
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ProblemError, SolverError
from ..problem import Problem, load_problem, parse_problem, problem_text
from ..solve import solve
from . import parallel
from .classfile import ClassFile, OutputDialect, neutralise, open_class_file, student_id
from .grade import GradeResult, Grader
from .overrides import apply as apply_override, cell_key, check as check_overrides
from .variants import is_variant_text, make_variant, split_variant_id
from .words import feedback

REQUIRED = ("student", "problem", "part", "answer")
VERDICT_COLUMNS = ("correct", "partial", "incorrect", "invalid", "missing", "error")
ADDED = ("score", "max_score", "verdict", "feedback", "expected", "review")
_NUMBER_COLUMNS = 2      # score and max_score: ours, numbers, never neutralised


# A variant search is up to 200 exact solves, and a variant and its solution are kept: a class
# file naming a new ID@SEED on every row would grade for hours in tens of GB. An exam gives each
# student one variant of each problem and has at most 1000 students (classroom.exam.MAX_STUDENTS).
MAX_VARIANTS_PER_PROBLEM = 1000


class BrokenProblem:
    """Why rows naming this problem cannot be graded (a malformed file, a duplicate id)."""

    def __init__(self, code: str, **params):
        self.code, self.params = code, params

    def result(self, part: str, lang: str) -> GradeResult:
        return GradeResult(part, 0.0, 1.0, "error", feedback(self.code, lang, **self.params), "")


class ProblemSet:
    """Problems by id from a folder; variants ``ID@S`` are read from their files or rebuilt.

    A malformed file does not stop the class: rows naming it (by its id, or its file name
    when even the id cannot be read) are graded *error* with the file and the reason.

    A file whose id is a variant ``ID@S`` (``cgsolve exam`` writes one per variant it chose,
    ``cgsolve variants`` writes them too) is used instead of searching again from the seed, once
    it is checked to be what the generator of ``ID@S`` writes (:func:`variants.is_variant_text`:
    its digest line matches, else byte for byte one of its tries' texts, no solve): a hand-edited
    variant cannot slip in, and
    its rows are *error* saying so; so are a variant file's rows when its original ``ID`` is not
    in the folder to check it against. A variant named without a file is searched for as before.
    """

    def __init__(self, folder: str | Path, *, search_variants: bool = False):
        """``search_variants``: the slow path (the benchmark's baseline): every variant is searched
        for from its seed, its file left unread."""
        folder = Path(folder)
        if not folder.is_dir():
            raise ProblemError(str(folder), "", "no such folder" if not folder.exists() else "not a folder")
        files = sorted(folder.glob("*.toml"))
        if not files:
            raise ProblemError(str(folder), "", "no problem files (*.toml) in this folder")
        self.by_id: dict[str, Problem] = {}
        self.broken: dict[str, BrokenProblem] = {}
        # ID@S -> its file, read when a row first names it (an exam of 1000 has 6000 of them, and a
        # grading process reads only its own students'); a variant file's name is its id
        self._variant_files: dict[str, Path] = {f.stem: f for f in files if split_variant_id(f.stem)}
        self._search = search_variants
        where: dict[str, Path] = {}
        for f in files:
            if f.stem in self._variant_files:
                continue
            try:
                p = load_problem(f)
            except ProblemError as err:
                reason = f"{err.field}: {err.reason}" if err.field else err.reason
                for name in {f.stem, _declared_id(f)} - {None}:
                    self.broken.setdefault(name, BrokenProblem("problem_file_error", file=str(f), reason=reason))
                continue
            if p.id in where or p.id in self._variant_files:
                other = where.get(p.id) or self._variant_files[p.id]
                self.broken[p.id] = BrokenProblem("duplicate_id", problem=p.id, files=f"{other}, {f}")
                continue
            where[p.id] = f
            if split_variant_id(p.id):              # a variant under another file name: checked all the same
                self._variant_files[p.id] = f
            else:
                self.by_id[p.id] = p
        for pid in self.broken:
            self.by_id.pop(pid, None)
            self._variant_files.pop(pid, None)
        self._failed: set[str] = set()
        self._variants_built: Counter = Counter()     # variants per problem, searched or read, found or not
        self._originals: dict[str, object] = {}       # ID -> its exact solution (each search compares with it)

    def get(self, name: str) -> Problem | BrokenProblem | None:
        if name in self.broken:
            return self.broken[name]
        if name in self.by_id:
            return self.by_id[name]
        if name in self._failed:
            return None
        split = split_variant_id(name)
        if split and split[0] in self.broken:
            return self.broken[split[0]]
        if split and name in self._variant_files and split[0] not in self.by_id:
            path = self._variant_files[name]
            return self._refuse(name, BrokenProblem("variant_without_original", file=str(path), problem=split[0]))
        if split and split[0] in self.by_id:
            if self._variants_built[split[0]] >= MAX_VARIANTS_PER_PROBLEM:
                return BrokenProblem("too_many_variants", problem=split[0], limit=MAX_VARIANTS_PER_PROBLEM)
            self._variants_built[split[0]] += 1
            try:
                found = self._variant(name, self.by_id[split[0]], split[1])
            except SolverError:
                found = None
            if found is not None:
                if isinstance(found, BrokenProblem):
                    return self._refuse(name, found)
                self.by_id[name] = found
                return found
        self._failed.add(name)
        return None

    def _variant(self, name: str, original: Problem, seed: int) -> Problem | BrokenProblem:
        """Variant ``name`` from its file when the folder has one (checked), else searched."""
        if name not in self._variant_files or self._search:
            return make_variant(original, seed, self._original_solution(original))
        path = self._variant_files.pop(name)
        try:
            text = problem_text(path)
            problem = parse_problem(text, str(path))
        except ProblemError as err:
            return BrokenProblem("problem_file_error", file=str(path),
                                 reason=f"{err.field}: {err.reason}" if err.field else err.reason)
        if problem.id != name:
            return BrokenProblem("problem_file_error", file=str(path),
                                 reason=f"its id is {problem.id!r}: a variant file is named by its id")
        if not is_variant_text(original, seed, text, lambda: self._original_solution(original), problem):
            return BrokenProblem("variant_edited", file=str(path), problem=original.id, seed=seed)
        return dataclasses.replace(problem, path=name)     # as make_variant names it

    def _original_solution(self, original: Problem):
        solved = self._originals.get(original.id)
        if solved is None:
            solved = self._originals[original.id] = solve(original)
        return solved

    def variants_of(self, names) -> dict:
        """What :meth:`get` made of these variant names (a problem, a refusal, or None)."""
        return {n: self.broken.get(n) or self.by_id.get(n) for n in names
                if split_variant_id(n) and (n in self.broken or n in self.by_id or n in self._failed)}

    def adopt(self, made: dict) -> None:
        """Variants another process's ProblemSet of the same folder made (:meth:`variants_of`)."""
        for name, found in made.items():
            if name in self.by_id or name in self.broken or name in self._failed:
                continue
            split = split_variant_id(name)
            self._variants_built[split[0]] += 1
            self._variant_files.pop(name, None)
            if found is None:
                self._failed.add(name)
            elif isinstance(found, BrokenProblem):
                self.broken[name] = found
            else:
                self.by_id[name] = found

    def _refuse(self, name: str, why: BrokenProblem) -> BrokenProblem:
        self.broken[name] = why
        return why


def _declared_id(path: Path) -> str | None:
    """The id a broken file declares, if its first lines say (for naming it in rows)."""
    import re
    try:
        with open(path, encoding="utf-8-sig", errors="replace") as fh:
            head = fh.read(4096)
    except OSError:
        return None
    m = re.search(r'^\s*id\s*=\s*"([^"\n]{1,200})"', head, re.MULTILINE)
    return m.group(1) if m else None


def read_rows(path: str | Path, encoding: str | None = None) -> tuple[list[str], list[dict]]:
    """Rows of a class file as dicts (all in memory: for small files and tests)."""
    cf = open_class_file(path, REQUIRED, encoding)
    rows = [dict(zip(cf.header, cells)) for cells in cf.rows()]
    return list(cf.header), rows


@dataclass
class Summary:
    students: dict = field(default_factory=lambda: defaultdict(lambda: [0.0, 0.0]))
    parts: dict = field(default_factory=lambda: defaultdict(Counter))
    errors: int = 0          # rows that could not be graded (verdict error)
    warnings: list = field(default_factory=list)
    problems: "ProblemSet | None" = None     # the problems the class was graded against (for its report)
    grader: "Grader | None" = None            # the grader that graded it (its solutions, for the sheets)
    names: dict = field(default_factory=dict)  # student → name, from a `name` column if the file has one

    def add(self, row: dict, r: GradeResult) -> None:
        """Count one graded row (a dict with student, problem and part)."""
        self.add_cells(row.get("student") or "", row.get("problem") or "", row.get("part") or "", r)

    exercises: dict = field(default_factory=lambda: defaultdict(lambda: [0.0, 0.0, Counter()]))

    def add_cells(self, student: str, problem: str, part: str, r: GradeResult) -> None:
        s = self.students[student or "?"]
        s[0] += r.score
        s[1] += r.max_score
        self.parts[(problem or "?", part or "?")][r.verdict] += 1
        # an exercise is a problem without @SEED: a class of variants has one line per problem asked
        split = split_variant_id(problem or "?")
        e = self.exercises[split[0] if split else problem or "?"]
        e[0] += r.score
        e[1] += r.max_score
        e[2][r.verdict] += 1
        self.errors += r.verdict == "error"

    def text(self) -> str:
        """Two CSV tables: per student, then per exercise — its points and the count of each
        verdict over its answers (names quoted where they need it; per part: the report)."""
        verdicts = VERDICT_COLUMNS
        out = io.StringIO()
        w = csv.writer(out, lineterminator="\n")
        w.writerow(["student", "score", "max_score"])
        w.writerows([_on_terminal(name), f"{sc:g}", f"{mx:g}"] for name, (sc, mx) in self.students.items())
        out.write("\n")
        w.writerow(["problem", "answers", "score", "max_score", *verdicts])
        w.writerows([_on_terminal(prob), sum(c.values()), f"{sc:g}", f"{mx:g}", *(c[v] for v in verdicts)]
                    for prob, (sc, mx, c) in self.exercises.items())
        return out.getvalue().rstrip("\n")


def _on_terminal(text: str) -> str:
    """A cell for the summary printed to a terminal: control characters and bidirectional
    overrides shown escaped (\\x1b), as ``solve`` prints a worked solution."""
    from ..report.text import on_terminal
    return on_terminal(text)


def grade_group(problem, rows: list[dict], grader: Grader, pname: str = "") -> list[GradeResult]:
    """Results for one student's rows of one problem (dicts with part and answer), in order."""
    if problem is None:
        return [GradeResult(r.get("part") or "", 0.0, 1.0, "invalid",
                            feedback("unknown_problem", grader.lang, problem=pname), "") for r in rows]
    if isinstance(problem, BrokenProblem):
        return [problem.result(r.get("part") or "", grader.lang) for r in rows]
    first: dict[str, int] = {}
    for i, r in enumerate(rows):
        first.setdefault(r.get("part") or "", i)
    graded = _safe_grade(grader, problem, {p: rows[i].get("answer") for p, i in first.items()})
    out = []
    for i, r in enumerate(rows):
        part = r.get("part") or ""
        if first[part] == i and part in graded:
            out.append(graded[part])
        else:   # a duplicate row: graded on its own
            out.append(_safe_grade(grader, problem, {part: r.get("answer")}).get(part)
                       or GradeResult(part, 0.0, 1.0, "error", feedback("internal_error", grader.lang, name="?"), ""))
    return out


def grade_rows(rows: list[dict], problems: ProblemSet, grader: Grader, progress=None) -> list[GradeResult]:
    """A GradeResult for every row, in order (in memory; grade_file streams)."""
    results: list[GradeResult | None] = [None] * len(rows)
    groups: dict[tuple, list[int]] = defaultdict(list)
    for i, row in enumerate(rows):
        groups[(student_id(row.get("student") or ""), row.get("problem") or "")].append(i)
    for (_, pname), idx in groups.items():
        for i, r in zip(idx, grade_group(problems.get(pname), [rows[i] for i in idx], grader, pname)):
            results[i] = r
        if progress is not None:
            progress.update(len(idx))
    return results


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


class AtomicOutput:
    """A CSV written to ``OUT.<pid>.*.tmp`` beside ``OUT`` and renamed over it on success.

    Errors name ``OUT``, never the temporary file; on any failure or interrupt the
    temporary file is removed. Temporaries left by a killed run (SIGKILL cannot be caught)
    are removed by the next run for the same output.
    """

    def __init__(self, path: str | Path, dialect: OutputDialect):
        self.path, self.dialect = Path(path), dialect

    def __enter__(self):
        folder = self.path.parent
        _remove_stale_temporaries(self.path)
        try:
            fd, self.tmp = tempfile.mkstemp(prefix=f"{self.path.name}.{os.getpid()}.", suffix=".tmp",
                                            dir=folder if str(folder) else ".")
        except OSError as err:
            raise OSError(err.errno, err.strerror, str(self.path)) from None
        self.fh = os.fdopen(fd, "w", encoding=self.dialect.encoding, newline="")
        self.writer = csv.writer(self.fh, delimiter=self.dialect.delimiter, lineterminator="\r\n")
        return self

    def writerow(self, cells: list[str]) -> None:
        try:
            self.writer.writerow(cells)
        except OSError as err:
            raise OSError(err.errno, err.strerror, str(self.path)) from None

    def __exit__(self, kind, exc, tb):
        try:
            self.fh.close()
            if kind is None:
                umask = os.umask(0)
                os.umask(umask)
                os.chmod(self.tmp, 0o666 & ~umask)   # mkstemp makes it private; give it a normal file's mode
                os.replace(self.tmp, self.path)
        except OSError as err:
            _unlink(self.tmp)
            raise OSError(err.errno, err.strerror, str(self.path)) from None
        except BaseException:
            _unlink(self.tmp)
            raise
        if kind is not None:
            _unlink(self.tmp)
        return False


def _unlink(path: str) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def _remove_stale_temporaries(path: Path) -> None:
    """``OUT.<pid>.*.tmp`` files whose process is gone (a run killed while writing)."""
    folder = path.parent if str(path.parent) else Path(".")
    try:
        candidates = list(folder.glob(f"{_glob_escape(path.name)}.*.tmp"))
    except OSError:
        return
    for tmp in candidates:
        pid = tmp.name[len(path.name) + 1:].split(".", 1)[0]
        if pid.isdigit() and int(pid) != os.getpid() and not _alive(int(pid)):
            _unlink(str(tmp))


def _glob_escape(name: str) -> str:
    import glob
    return glob.escape(name)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True
    return True


def write_rows_atomic(path: str | Path, header: list[str], rows: list[dict], results: list[GradeResult],
                      dialect: OutputDialect | None = None) -> None:
    """The graded rows (dicts) to ``path`` (in memory; grade_file streams)."""
    dialect = dialect or OutputDialect()
    kept = [c for c in header if c not in ADDED]
    with AtomicOutput(path, dialect) as out:
        out.writerow(_out_cells(kept + list(ADDED), 0, dialect))
        for row, r in zip(rows, results):
            out.writerow(_out_cells([row.get(c) or "" for c in kept], r, dialect))


def _out_cells(cells: list[str], r: GradeResult | int, dialect: OutputDialect) -> list[str]:
    """Input cells then the grade, formula-neutralised unless told otherwise."""
    added = [] if isinstance(r, int) else [f"{r.score:g}", f"{r.max_score:g}", r.verdict, r.feedback, r.expected,
                                           review_cell(r)]
    if not dialect.neutralise:
        return cells + added
    return [neutralise(c) for c in cells] + added[:_NUMBER_COLUMNS] + [neutralise(c) for c in added[_NUMBER_COLUMNS:]]


def review_cell(r: GradeResult) -> str:
    """The ``review`` column: why a reading wants a teacher's look (the reader's words, or
    "review"), empty when the reading is sure or a teacher has decided the cell."""
    flag = getattr(r, "review", None)
    if not flag or getattr(r, "teacher", False):
        return ""
    return flag if isinstance(flag, str) else "review"


def grade_file(answers_csv: str, problems_dir: str, out_csv: str, lang: str = "vi", show_progress=None,
               *, encoding: str | None = None, bom: bool = True, delimiter: str | None = None,
               neutralise_formulas: bool = True, on_row=None, jobs: int = 1, full: bool = False,
               overrides: dict | None = None, overrides_file: str = "") -> Summary:
    """Grade a class file into ``out_csv`` (streamed; see the module docstring).

    ``on_row``, if given, is called with a :class:`solver.classroom.model.GradedRow` for every
    row, in file order, with the student, problem, part and answer cells as written (for the
    class report and the feedback sheets); without it nothing more is made. ``overrides``: a
    teacher's decisions by cell (:mod:`.overrides`), each checked against the class file
    before any grading and applied to its row.

    ``jobs`` > 1 grades the students in that many processes (:mod:`.parallel`): the rows are
    then held in memory, and the output is the same, byte for byte, as with one.

    ``full``: the slow path, kept for the benchmark's baseline and the same-bytes test: every
    variant searched for again (its file unread), every named mistake a whole re-run, one
    process. Its output is the same as the fast path's, byte for byte."""
    problems = ProblemSet(problems_dir, search_variants=full)     # a missing or empty folder: an error first
    cf = open_class_file(answers_csv, REQUIRED, encoding)
    if overrides:
        check_overrides(overrides, {cell_key(cf.cell(c, "student"), cf.cell(c, "problem"), cf.cell(c, "part"))
                                    for c in cf.rows()}, overrides_file)
    dialect = OutputDialect(delimiter or cf.delimiter, "utf-8-sig" if bom else "utf-8", neutralise_formulas)
    summary = Summary(warnings=list(cf.warnings), problems=problems)
    if on_row is not None:
        from ..classroom.model import GradedRow     # classroom builds on grading: imported only when asked
    grader = summary.grader = Grader(lang, full=full)
    jobs = 1 if full else jobs
    name_at = cf.column("name")
    bar = _progress_bar(cf.count, show_progress)
    try:
        with AtomicOutput(out_csv, dialect) as out:
            out.writerow(_out_cells(cf.out_header(ADDED), 0, dialect))
            graded = (_graded_in_order(cf, problems, grader, bar) if jobs <= 1 else
                      parallel.graded_in_order(cf, problems, grader, bar, problems_dir, lang, jobs))
            for cells, r in graded:
                if overrides:
                    decided = overrides.get(cell_key(cf.cell(cells, "student"), cf.cell(cells, "problem"),
                                                     cf.cell(cells, "part")))
                    r = apply_override(decided, r, lang) if decided is not None else r
                out.writerow(_out_cells(cf.kept_cells(cells, ADDED), r, dialect))
                student = student_id(cf.cell(cells, "student"))    # look-alike ids are one student
                summary.add_cells(student, cf.cell(cells, "problem"), cf.cell(cells, "part"), r)
                if name_at is not None and name_at < len(cells) and cells[name_at].strip():
                    summary.names.setdefault(student, cells[name_at].strip())
                if on_row is not None:
                    on_row(GradedRow(student, cf.cell(cells, "problem"), cf.cell(cells, "part"),
                                     cf.cell(cells, "answer"), r))
    finally:
        if bar is not None:
            bar.close()
    return summary


def _progress_bar(total: int, show_progress):
    from ..progress import bar
    return bar(total, "grade", "row", show_progress)


def _graded_in_order(cf: ClassFile, problems: ProblemSet, grader: Grader, bar):
    """(cells, result) for every row in file order. A group is graded when it ends: where the
    next group starts, or at its last row when its rows are scattered; rows wait only until
    every earlier row is graded."""
    pending: dict[tuple, list[tuple[int, list[str]]]] = {}
    done: dict[int, tuple[list[str], GradeResult]] = {}

    def close(key):
        group = pending.pop(key)
        dicts = [{"part": cf.cell(c, "part"), "answer": cf.cell(c, "answer")} for _, c in group]
        for (j, c), r in zip(group, grade_group(problems.get(key[1]), dicts, grader, key[1])):
            done[j] = (c, r)
        if bar is not None:
            bar.update(len(group))

    next_out, previous = 0, None
    for i, cells in enumerate(cf.rows()):
        key = cf.group_key(cells)
        if key != previous and previous in pending and previous not in cf.scattered:
            close(previous)
        pending.setdefault(key, []).append((i, cells))
        if cf.scattered.get(key) == i:
            close(key)
        previous = key
        while next_out in done:
            yield done.pop(next_out)
            next_out += 1
    for key in list(pending):
        close(key)
    while next_out in done:
        yield done.pop(next_out)
        next_out += 1
