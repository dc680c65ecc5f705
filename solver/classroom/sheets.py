"""A feedback sheet per student after grading: ``DIR/students/<student>.html`` (and ``.pdf``).

A sheet lists, per problem the student answered (titled as the student's own variant), the
score out of the maximum, then per row: the quantity as the lecture names it, the answer as
written, the verdict, the score, the grader's feedback and the expected answer; and, for the
parts not fully correct, the steps of the worked solution that compute them and the steps
they depend on (``Grader.depends_on``), each step once per problem.

A class repeats itself: many students share a variant and get the same parts wrong. So one
:class:`SheetMaker` keeps, per variant, its solution (the grader's cache), its title and each
part's name, and, per variant and set of parts, the step blocks; its renderer lays out each
step block once (:mod:`.sheet_render`). A sheet then costs little more than its own rows.

Everything a student wrote (id, name, answers, and problem or part names that match nothing)
is shown as :class:`~solver.report.document.Verbatim` text: escaped, never read as math.
"""

from __future__ import annotations

import dataclasses
import hashlib
from functools import lru_cache
from pathlib import Path
from typing import Iterable, Mapping

from ..derivation import Undefined
from ..grading.batch import ProblemSet
from ..grading.grade import Grader, GradeResult
from ..grading.words import verdict_word
from ..problem import Problem
from ..report import layout
from ..report.blocks import LABELS, step_block
from ..report.document import (Document, Para, PartResult, PartResults, Section, StepBlock, Table, Text, Verbatim,
                               WorkedSteps)
from ..report.publish import write_atomic
from .files import sheet_name
from .pdfs import PDF_BATCH, Typesetter, per_thread
from .model import GradedRow
from .report import cut

WORDS = {
    "vi": {"sheet": "Phiếu nhận xét bài làm", "student": "Mã sinh viên", "name": "Họ và tên",
           "total": "Tổng điểm", "quantity": "Đại lượng", "answer": "Bài làm", "verdict": "Kết quả",
           "score": "Điểm", "feedback": "Nhận xét", "expected": "Đáp án", "blank": "(để trống)",
           "no_id": "(không có mã)", "steps": "Các bước của lời giải cho các câu chưa đúng",
           "unknown": "(không có trong bộ đề)", "broken": "(tệp bài toán bị lỗi)", "cut": "… (đã cắt bớt; bài làm dài {0} ký tự)",
           "repeat": "(câu trả lời lặp lại: chỉ tính câu trả lời đầu tiên)", "grid_below": "(bảng ở dưới)",
           "as_written": "(như bài làm)",
           "first_only": "Ở đây chỉ có các bước của câu chưa đúng đầu tiên: các câu sau tính tiếp từ nó "
                         "(lời giải đầy đủ của bài có trong sách lời giải).",
           "in_the_book": "Lời giải đầy đủ của bài này có trong sách lời giải.", "others_below": "Các mặt còn lại tính tương tự; kết quả của mọi mặt ở bảng dưới đây."},
    "en": {"sheet": "Feedback sheet", "student": "Student", "name": "Name",
           "total": "Total", "quantity": "Quantity", "answer": "Your answer", "verdict": "Verdict",
           "score": "Score", "feedback": "Feedback", "expected": "Expected answer", "blank": "(blank)",
           "no_id": "(no id)", "steps": "The steps of the worked solution for the parts not fully right",
           "unknown": "(not in the problem set)", "broken": "(its problem file is broken)", "cut": "… (cut short; the answer is {0} characters long)",
           "repeat": "(a repeated answer: only the first one counts)", "grid_below": "(the table below)",
           "as_written": "(as your answer)",
           "first_only": "Only the steps of the first part not fully right are here: the later parts are computed "
                         "from it (the problem's full worked solution is in the solution book).",
           "in_the_book": "The full worked solution of this problem is in the solution book.", "others_below": "The other faces are worked alike; every face's results are in the table below."},
}

# Topics whose answers end with a table the condensed steps refer to ("the other faces alike:
# their values are in the table"): the sheet shows that table after the steps.
_TABLE_OF_ANSWERS = ("backface",)

# A sheet is at most 4 printed pages: about this many lines (measured: an A4 page of a sheet holds
# about 39 of the lines :func:`_lines` counts); past it, a problem shows the steps of its first part
# not fully right only (SheetMaker._within_budget).
SHEET_LINES = 4 * 36


def _lines(section, steps: bool = True) -> int:
    """About how many printed lines a problem's section takes (its heading, its table's rows and
    their feedback, its steps when ``steps``)."""
    n = 3
    for b in section.blocks:
        if isinstance(b, PartResults):
            n += 2 + sum(1 + (r.feedback != r.verdict_text) * (1 + len(r.feedback) // 110)
                         + (r.expected.count("\n") + 2 if "\n" in r.expected and r.verdict != "correct" else 0)
                         for r in b.rows)
        elif steps and isinstance(b, WorkedSteps):
            n += 2 + sum(_block_lines(x) for x in b.blocks)
        elif steps:
            n += _block_lines(b)
    return n


def _block_lines(b) -> int:
    if isinstance(b, StepBlock):
        return 1 + len(b.lines) + (1 + len(b.note) // 110 if b.note else 0)
    if isinstance(b, Table):
        return 2 + len(b.rows)
    return 1 + len(getattr(b, "parts", ())) // 3 + 1

# A class file's cells may be of any size (a very long answer is graded invalid): a sheet shows
# the beginning of such an answer and its length, so a page stays readable and quick to typeset.
MAX_SHOWN = 2000


def number_text(x: float, lang: str) -> str:
    """A score as a person reads it: 0,8 in Vietnamese, 0.8 in English.

    >>> number_text(0.8, "vi"), number_text(2.0, "en"), number_text(1 / 3, "vi")
    ('0,8', '2', '0,3333')
    """
    text = f"{round(x, 4):g}"
    return text.replace(".", ",") if lang == "vi" else text


@lru_cache(maxsize=4096)        # a class has few distinct scores, and every row shows one
def score_text(score: float, max_score: float, lang: str) -> str:
    return f"{number_text(score, lang)}/{number_text(max_score, lang)}"


class SheetMaker:
    """Builds the sheets of one class in one language, sharing each variant's work."""

    def __init__(self, problems: ProblemSet, lang: str, grader: Grader | None = None):
        self.problems, self.lang = problems, lang
        self.grader = grader if grader is not None else Grader(lang)   # pass the class's grader to reuse its solutions
        self.words = WORDS[lang]
        self.labels = {**LABELS[lang], **self.words}
        self._found: dict[str, Problem | None] = {}
        self._missing: dict[str, str] = {}        # why a row's problem has no solution: unknown or broken
        self._solutions: dict[str, object] = {}
        self._names: dict[tuple, object] = {}
        self._steps: dict[tuple, tuple] = {}
        self._step_blocks: dict[tuple, tuple] = {}

    # a student's sheet -------------------------------------------------------------------
    def sheet(self, student: str, rows: Iterable[GradedRow], name: str | None = None,
              points: tuple[Mapping, Mapping] | None = None) -> Document:
        """``points``: (exercise → the student's points, exercise → its points) as the class report
        counts them (a part never answered scores 0 of its points), so both show the same totals."""
        by_problem: dict[str, list[GradedRow]] = {}
        first: dict[tuple, GradedRow] = {}
        for r in rows:
            by_problem.setdefault(r.problem, []).append(r)
            first.setdefault((r.exercise, r.part), r)
        counted = {id(r) for r in first.values()}     # as the gradebook: a repeated row counts once, the first
        sections = self._within_budget(
            [lambda full, p=pname, g=group: self._problem_section(p, g, counted, points, full)
             for pname, group in by_problem.items()])
        score = sum(r.result.score for r in first.values())
        top = sum(r.result.max_score for r in first.values())
        if points is not None:
            score, top = sum(points[0].values()), sum(points[1].values())
        w = self.words
        student = cut(student)      # as the report shows it: a cell of any size, TeX typesets no 300,000-letter word
        who = [Para((Text(f"{w['student']}: "), Verbatim(student) if student else Text(w["no_id"])))]
        if name:
            who.append(Para((Text(f"{w['name']}: "), Verbatim(cut(name)))))
        return Document(
            id=student, topic="sheet", lang=self.lang, title=w["sheet"], source="",
            statement=tuple(who), conventions=(), sections=sections, warnings=(),
            answers=(Para((Text(f"{w['total']}: {score_text(score, top, self.lang)}"),)),),
            labels=self.labels)

    def _within_budget(self, make) -> tuple:
        """The problems' sections (``make[k](steps)``), each with the steps of every part not fully
        right ("all") or, while the sheet would be longer than SHEET_LINES, for the problems with
        the most steps first, the steps of only its first such part, where the later mistakes start
        ("first"), and past that none ("none"), a line saying where the full solution is."""
        full = [m("all") for m in make]
        sections = list(full)
        order = sorted(range(len(make)), key=lambda k: _lines(full[k], steps=False) - _lines(full[k]))
        for level in ("first", "none"):
            for k in order:
                if sum(map(_lines, sections)) <= SHEET_LINES:
                    return tuple(sections)
                sections[k] = make[k](level)
        return tuple(sections)

    def _problem_section(self, pname: str, rows: list[GradedRow], counted: set, points=None,
                         steps: str = "all") -> Section:
        problem = self._problem(pname)
        solution = self._solution(pname, problem)
        score = sum(r.result.score for r in rows if id(r) in counted)
        top = sum(r.result.max_score for r in rows if id(r) in counted)
        exercise = rows[0].exercise
        if points is not None and exercise in points[1]:
            score, top = points[0].get(exercise, 0.0), points[1][exercise]
        title = problem.title[self.lang] if problem is not None else f"{pname} {self.words[self._missing[pname]]}"
        parts = PartResults(tuple(self._part_result(pname, problem, solution, r, id(r) not in counted) for r in rows))
        blocks: tuple = (parts,)
        solved = [r for r in rows if solution is not None and r.part in solution.answers]
        to_explain = frozenset(r.part for r in solved if r.result.score < r.result.max_score)
        right = frozenset(r.part for r in solved if 0 < r.result.max_score <= r.result.score) - to_explain
        shown = to_explain
        if steps == "first" and to_explain:          # the first of them in the solution's order
            shown = frozenset({next(p for p in solution.parts if p in to_explain)})
        worked = self._relevant_steps(pname, problem, solution, shown, right) if to_explain else None
        if steps == "none" and worked is not None and worked.blocks:
            blocks += (Para((Text(self.words["in_the_book"]),)),)
        elif worked is not None and worked.blocks:
            blocks += (worked,)
            if shown != to_explain:
                blocks += (Para((Text(self.words["first_only"]),)),)
        return Section(f"{title} — {score_text(score, top, self.lang)}", blocks)

    def _part_result(self, pname: str, problem, solution, row: GradedRow, repeated: bool = False) -> PartResult:
        r: GradeResult = row.result
        answer, cut = self._answer_shown(row.answer or "")
        if repeated:
            cut = f"{cut} {self.words['repeat']}".strip()
        return PartResult(
            quantity=self._quantity(pname, problem, solution, row.part), answer=answer, answer_note=cut,
            verdict=r.verdict, verdict_text=verdict_word(r.verdict, self.lang),
            score=score_text(r.score, r.max_score, self.lang), feedback=r.feedback, expected=r.expected)

    def _answer_shown(self, answer: str) -> tuple[str, str]:
        """(the answer as written, or its first MAX_SHOWN characters; a note saying it was cut)."""
        if len(answer) <= MAX_SHOWN:
            return answer, ""
        return answer[:MAX_SHOWN], self.words["cut"].format(len(answer))

    # what is shared across students ---------------------------------------------------------
    def _problem(self, pname: str) -> Problem | None:
        """The problem (or variant) a row names, or None when it is unknown or broken."""
        if pname not in self._found:
            found = self.problems.get(pname)
            self._found[pname] = found if isinstance(found, Problem) else None
            if not isinstance(found, Problem):
                self._missing[pname] = "unknown" if found is None else "broken"
        return self._found[pname]

    def _solution(self, pname: str, problem: Problem | None):
        """The exact solution (the grader's cached one), or None when there is none to show."""
        if problem is None:
            return None
        if pname not in self._solutions:
            try:
                self._solutions[pname] = self.grader.solution(problem)
            except Exception:  # noqa: BLE001 - a problem that cannot be solved still gets its rows shown
                self._solutions[pname] = None
        return self._solutions[pname]

    def _quantity(self, pname: str, problem, solution, part: str):
        """The part as the lecture names it; a part the problem does not have, as written."""
        key = (pname, part)
        if key not in self._names:
            if solution is not None and part in solution.answers:
                self._names[key] = Text(self.grader.part_name(problem, part))
            else:
                self._names[key] = Verbatim(part)
        return self._names[key]

    def _relevant_steps(self, pname: str, problem: Problem, solution, parts: frozenset,
                        right: frozenset = frozenset()) -> WorkedSteps:
        """The steps that compute ``parts`` and the steps they depend on, in the solution's
        order, each once, but not those of a part the student got ``right`` and what it is made of,
        when no wrong part is among them (the mistake is not there; the table of answers shows
        their values): one object per variant and sets of parts, shared by the sheets."""
        key = (pname, parts, right)
        if key not in self._steps:
            needed: set = set()
            for part in parts:
                needed |= self._depends_on(problem, part)
            for part in right:       # a right part vouches for what it is made of, unless a wrong part is in it
                made_of = self._depends_on(problem, part)
                if not made_of & parts:
                    needed -= made_of
            kept = tuple(s for s in solution.steps if s.name in needed)
            blocks = self._condensed(solution, kept, needed)
            if blocks is None:
                blocks = tuple(b for s in kept if _printed(s) for b in self._blocks_of(pname, s))
            self._steps[key] = WorkedSteps(self.words["steps"], blocks)
        return self._steps[key]

    def _depends_on(self, problem: Problem, part: str) -> frozenset:
        try:
            return self.grader.depends_on(problem, part)
        except Exception:  # noqa: BLE001 - a sheet still shows the part's own step
            return frozenset({part})

    def _condensed(self, solution, kept: tuple, needed: set) -> tuple | None:
        """These steps as the book lays them out (a depth buffer's first scan line per surface,
        the first face of a solid in full and the others in a table, …), or None if the topic
        cannot lay out this subset."""
        try:
            answers = {k: v for k, v in solution.answers.items() if k in needed}
            subset = dataclasses.replace(solution, steps=kept, answers=answers)
            blocks = tuple(b for section in layout.sections(subset, self.lang) for b in section.blocks)
            if solution.problem.topic in _TABLE_OF_ANSWERS:      # the table of every face, right below
                others = Para((Text(layout.w("other_faces", self.lang)),))
                blocks = tuple(b for b in blocks if b != others)
                table = tuple(b for b in layout.answers(solution, self.lang) if isinstance(b, Table))
                blocks += (Para((Text(self.words["others_below"]),)),) + table if table else ()
            return blocks
        except Exception:  # noqa: BLE001 - then the steps one by one
            return None

    def _blocks_of(self, pname: str, step) -> tuple:
        key = (pname, step.name)
        if key not in self._step_blocks:
            self._step_blocks[key] = tuple(step_block(step, self.lang))
        return self._step_blocks[key]


def _printed(step) -> bool:
    """A step a worked solution prints: not a hidden decision, and not one undefined only because
    an input is (the root cause is shown where it arises)."""
    inherited = isinstance(step.value, Undefined) and step.value.code == "depends_on_undefined"
    return not step.internal and not inherited


def sheet(student: str, rows: Iterable[GradedRow], problems: ProblemSet, lang: str,
          name: str | None = None, grader: Grader | None = None) -> Document:
    """The feedback sheet of one student (their rows of a graded class) as a document."""
    return SheetMaker(problems, lang, grader).sheet(student, rows, name)


def write_sheets(rows: Iterable[GradedRow], problems: ProblemSet, lang: str, folder: Path, pdf: bool = False,
                 *, names: Mapping[str, str] | None = None, grader: Grader | None = None,
                 points: tuple[Mapping, Mapping] | None = None, progress=None, jobs: int = 1) -> dict[str, Path]:
    """Every student's sheet as ``folder/students/<sheet_name(student)>.html`` (and ``.pdf``
    beside it when ``pdf``); returns student → HTML path. Each file is written whole or not at
    all, and nothing is written outside ``folder/students/``. ``names`` (student → name) adds
    the names a roster knows; ``grader`` (the one that graded the class) shares its solutions;
    ``points`` (student → exercise → points, exercise → points): the report's totals;
    ``progress(done)`` is told each sheet written; ``jobs``: TeX runs at once (PDF_BATCH sheets
    a run, the same bytes as one at a time). Once the first sheets are written, their
    size times the students must fit on the disk, or nothing more is written (OutputRefused)."""
    from . import sheet_render

    if pdf:
        from ..report.render_latex import lualatex
        lualatex()                        # no TeX: say so before any work
    students_dir = _students_folder(Path(folder))
    by_student: dict[str, list[GradedRow]] = {}
    for r in rows:
        by_student.setdefault(r.student, []).append(r)
    maker = SheetMaker(problems, lang, grader)
    html = sheet_render.SheetHtml()
    written: dict[str, Path] = {}
    stems: dict[str, str] = {}
    n = len(by_student)
    with Typesetter(per_thread(sheet_render.SheetLatex), _sheet_id, jobs) as tex:
        for done, (student, own) in enumerate(by_student.items(), 1):
            doc = maker.sheet(student, own, (names or {}).get(student),
                              None if points is None else (points[0].get(student, {}), points[1]))
            path = students_dir / f"{_unique_stem(student, stems)}.html"
            write_atomic(path, html.page(doc).encode("utf-8"))
            written[student] = path
            if pdf:
                tex.add(path.with_suffix(".pdf"), doc)
            if done == min(n, PDF_BATCH):
                tex.wait_first()             # the first PDFs written: their size tells the rest's
                _enough_space(students_dir, done, n)
            if progress is not None:
                progress(done)
        failed = tex.finish()
    if failed:
        from ..report.render_latex import TexFailed
        shown = ", ".join(repr(s[:40]) for s in failed[:5]) + (f" and {len(failed) - 5} more" if len(failed) > 5 else "")
        raise TexFailed(f"lualatex could not typeset the sheets of {shown}; every other sheet is written")
    return written


def _sheet_id(doc) -> str:
    return doc.id


def _enough_space(students_dir: Path, done: int, n: int) -> None:
    """The other sheets fit on the disk: the ``done`` written so far tell their size."""
    from ..outfolder import check_free_space
    written = sum(p.stat().st_size for p in students_dir.iterdir())
    check_free_space(students_dir, written * (n - done) // done, f"the sheets of {n:,} students")


def _students_folder(folder: Path) -> Path:
    """``folder/students``, created; refused when it is a link that would lead elsewhere."""
    target = folder / "students"
    if target.is_symlink():
        raise OSError(f"{target}: is a symbolic link; refusing to write sheets through it")
    target.mkdir(parents=True, exist_ok=True)
    return target


def _unique_stem(student: str, taken: dict[str, str]) -> str:
    """``sheet_name(student)``, or, in the unlikely case another id of this class already has
    that name, one made longer by a digest of the id (two students never share a file). Names
    are compared case-folded: on Windows, macOS or a FAT stick ``SV01.html`` and ``sv01.html``
    are one file, and one student would read the other's sheet."""
    stem, tries = sheet_name(student), 0
    while taken.get(stem.casefold(), student) != student:     # a crafted id may hold the longer name too
        tries += 1
        digest = hashlib.sha256(f"{student}\0{tries}".encode("utf-8", "surrogatepass")).hexdigest()[:20]
        stem = f"{sheet_name(student)[:40]}-{digest}"
    taken[stem.casefold()] = student
    return stem
