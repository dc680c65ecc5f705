"""``cgsolve exam``: a paper per student from seeded variants, the answer key and the
``answers.csv`` template that ``cgsolve grade`` reads once filled in.

The steps, each a short function:

1. **read the roster** (:func:`read_roster`): a class file as spreadsheets write it (the
   encodings and separators of :mod:`solver.grading.classfile`), columns ``student`` and
   optional ``name``; an empty, duplicate, over-long or formula-like id stops the exam with
   one message naming its line (a paper handed to nobody, or two students on one answer
   row, is worse than a fixed roster);
2. **choose the variants** (:func:`plan_exam`): each student's seed comes from the exam's
   seed and the student id alone (SHA-256 of both), so reordering the roster changes nobody's
   paper; a seed with no acceptable variant gives way to the next seed derived the same way;
3. **what is asked** (:func:`asked_parts`): the parts the grader grades — the solution's
   answers minus the records (depth-sort tests and splits), as the Moodle export chooses;
4. **write** (:func:`write_exam`): papers, key, ``answers.csv``, a copy of each problem file
   and each variant chosen (``ID@SEED.toml``, which ``cgsolve grade`` reads instead of searching
   again), every file written whole or not at all, only inside the exam folder.
"""

from __future__ import annotations

import csv
import hashlib
import io
import unicodedata
from dataclasses import dataclass
from pathlib import Path

from ..derivation import Undefined
from ..errors import ProblemError, SolverError
from ..grading.classfile import open_class_file, student_id
from ..grading.grade import Grader
from ..grading.kinds import kind_of
from ..grading.variants import NoVariants, file_text, make_variant, split_variant_id
from ..parts import Kind
from ..problem import MAX_ID_LENGTH, Problem, child_path, load_problem
from ..report import format as fmt
from ..report.blocks import BACKGROUND, LABELS
from ..report.wording import status_text
from ..solve import Solution, solve
from .files import sheet_name

MAX_STUDENTS = 1000              # as ``variants --count``: an exam, not a disk filler
MAX_NAME = 200                   # characters of a name on a paper's header
MAX_ROSTER_BYTES = 4 * 2**20     # 1000 rows of ids, names and an LMS export's other columns
SEED_RANGE = 10**9               # a student's variant is ID@SEED with SEED below this (9 digits on a paper)
MAX_SEED_TRIES = 16              # derived seeds tried before a student's problem is given up
_FORMULA_START = ("=", "+", "-", "@", "'")     # a spreadsheet would run or change such a cell
ANSWERS_HEADER = ("student", "name", "problem", "part", "answer")   # name: the report and sheets show it


@dataclass(frozen=True)
class Student:
    id: str          # as written in the roster, surrounding spaces removed (untrusted text)
    name: str        # may be empty (untrusted text)
    line: int        # where the roster has it, for messages


@dataclass(frozen=True)
class Asked:
    """One box of a paper: the part the grader grades, its name in the lecture's words,
    the answer the grader expects (the key's line for it) and its answer kind."""
    part: str
    label: str
    expected: str
    kind: Kind
    rows: int = 0               # a table's rows (a depth or frame buffer): the room its box needs


@dataclass(frozen=True)
class Variant:
    original: str               # the id of the problem it varies
    problem: Problem            # id ``ID@SEED``
    solution: Solution | None   # exact: the key's worked solution and expected answers; None when
                                # its boxes were made in a search process (the key solves it again)
    asked: tuple                # of Asked, in solution order


@dataclass(frozen=True)
class Exam:
    seed: int
    lang: str
    originals: tuple            # of (Problem, Path): the problems in the order given
    students: tuple             # of Student, in roster order
    assigned: dict              # student id -> variant ids, one per original, in order
    variants: dict              # variant id -> Variant, in order of first use

    def distinct_variants(self) -> dict[str, int]:
        """Per original problem id, how many different variants (by their numbers) the students got."""
        seen: dict[str, set] = {problem.id: set() for problem, _ in self.originals}
        for vid in {v for ids in self.assigned.values() for v in ids}:
            variant = self.variants[vid]
            seen[variant.original].add(variant_numbers(variant.problem))
        return {pid: len(keys) for pid, keys in seen.items()}

    def answer_rows(self):
        """``answers.csv``'s rows: student × problem × asked part, with the roster's name, answer
        empty, roster order."""
        for s in self.students:
            for vid in self.assigned[s.id]:
                for a in self.variants[vid].asked:
                    yield (s.id, s.name, vid, a.part, "")


# --- 1. the roster ---------------------------------------------------------------------

def read_roster(path: str | Path, encoding: str | None = None) -> tuple[list[Student], list[str]]:
    """The students of a roster file and the reader's warnings (a cp1258 guess); raises
    ProblemError naming the file, the line and the reason."""
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_ROSTER_BYTES:
        raise ProblemError(str(path), "", f"roster too large: {size:,} bytes (limit {MAX_ROSTER_BYTES:,})")
    cf = open_class_file(path, ("student",), encoding)
    if cf.count > MAX_STUDENTS:
        raise ProblemError(str(path), "", f"{cf.count:,} students (limit {MAX_STUDENTS:,} per exam)")
    name_at = _name_column(path, cf.header)
    students: list[Student] = []
    seen: dict[str, Student] = {}      # by student_id(): NFC and NFD, fullwidth and ASCII digits are one id
    files: dict[str, Student] = {}     # a paper's file name, case-folded → the student who has it
    for line, cells in _rows_with_lines(cf):
        student = _student(path, line, cf.cell(cells, "student"),
                           cells[name_at] if name_at is not None and name_at < len(cells) else "")
        first = seen.setdefault(student_id(student.id), student)
        if first is not student:
            another = "" if first.id == student.id else f" as {_shown(first.id)} (the same letters, written another way)"
            raise ProblemError(str(path), f"line {line}", f"student {_shown(student.id)} is already on line {first.line}{another}")
        _file_name_free(path, student, files)
        students.append(student)
    if not students:
        raise ProblemError(str(path), "", "no students (a header 'student' and one row per student)")
    return students, list(cf.warnings)


def _name_column(path: Path, header: list[str]) -> int | None:
    found = [k for k, h in enumerate(header) if h.strip().lower() == "name"]
    if len(found) > 1:
        raise ProblemError(str(path), "header", "two columns are named 'name': rename one")
    return found[0] if found else None


def _rows_with_lines(cf):
    """Each non-blank data row with the line it ends on (what a spreadsheet shows as its row)."""
    with open(cf.path, encoding=cf.encoding, newline="") as fh:
        if cf.skip_sep_line:
            next(fh, None)
        reader = csv.reader(fh, delimiter=cf.delimiter)
        next(reader, None)
        offset = 1 if cf.skip_sep_line else 0
        for cells in reader:
            if any(c.strip() for c in cells):      # a spreadsheet's trailing ",,," rows are blank
                yield reader.line_num + offset, cells


def _student(path: Path, line: int, sid: str, name: str) -> Student:
    """One roster row checked: an id a paper, a file name and a CSV cell can all carry."""
    where = f"line {line}"
    sid, name = sid.strip(), name.strip()
    if not sid:
        raise ProblemError(str(path), where, "empty student id")
    if len(sid) > MAX_ID_LENGTH:
        raise ProblemError(str(path), where, f"student id of {len(sid)} characters (limit {MAX_ID_LENGTH})")
    if len(name) > MAX_NAME:
        raise ProblemError(str(path), where, f"name of {len(name)} characters (limit {MAX_NAME})")
    for what, text in (("student id", sid), ("name", name)):
        if any(unicodedata.category(c) == "Cc" for c in text):
            raise ProblemError(str(path), where, f"{what} {_shown(text)} holds a control character")
    hidden = next((c for c in sid if unicodedata.category(c) == "Cf"), None)
    if hidden is not None:
        # a zero-width space, a BOM inside the file, a direction override: the id would look like
        # another's on the paper and in the gradebook while being a different text
        raise ProblemError(str(path), where, f"student id {_shown(sid)} holds an invisible character "
                           f"(U+{ord(hidden):04X}): retype it")
    if sid.startswith(_FORMULA_START):
        # answers.csv must give the grader back the id exactly: a cell a spreadsheet runs (=, +, -, @)
        # or silently changes (a leading ') cannot be written as it is
        raise ProblemError(str(path), where, f"student id {_shown(sid)} starts with {sid[0]!r}, "
                           "which a spreadsheet reads as a formula: rename it")
    return Student(sid, name, line)


def _file_name_free(path: Path, student: Student, files: dict[str, Student]) -> None:
    """Refuses a student whose paper would be another's file: ids that reduce to one name (an id
    written as another's digest-suffixed name) or differ only in case (one file on Windows, macOS
    or a FAT stick): one paper would be written over the other and handed to nobody."""
    key = sheet_name(student.id).casefold()
    other = files.setdefault(key, student)
    if other is not student:
        raise ProblemError(str(path), f"line {student.line}",
                           f"student {_shown(student.id)} and {_shown(other.id)} on line {other.line} would get the "
                           f"same paper file {sheet_name(student.id)}.html (names are compared ignoring case): rename one")


def _shown(text: str) -> str:
    return repr(text if len(text) <= 60 else text[:57] + "...")


# --- 2. the variants -------------------------------------------------------------------

def student_seed(exam_seed: int, student: str, attempt: int = 0, problem: str = "") -> int:
    """The seed of ``student``'s variant of ``problem``: from the exam's seed, the problem and
    the id only (never the roster's order), so each problem draws its own; ``attempt`` 1, 2 …
    are the next seeds when one has no usable variant or repeats another student's.

    >>> student_seed(7, "SV001") == student_seed(7, "SV001") != student_seed(8, "SV001")
    True
    >>> student_seed(7, "SV001", problem="a") != student_seed(7, "SV001", problem="b")
    True
    """
    text = f"{exam_seed}\n{attempt}\n{problem}\n{student}"     # the id last: no two inputs give one text
    digest = hashlib.sha256(text.encode("utf-8", "surrogatepass")).digest()
    return int.from_bytes(digest[:8], "big") % SEED_RANGE


def variant_numbers(problem: Problem) -> str:
    """What makes two variants the same paper: their data and conventions, whatever their seeds."""
    return repr((problem.topic, problem.given, problem.conventions, problem.ask, problem.statement))


def variant_for(problem: Problem, exam_seed: int, student: str, made: dict, taken: set | None = None,
                original=None, judged: dict | None = None) -> Problem:
    """``problem``'s variant for ``student``: the first derived seed with a usable variant whose
    numbers no other student has (``taken``); when every seed tried repeats one (a problem with
    fewer variants than students), the first usable. ``made`` caches the variants by seed.
    ``original``: the problem's exact solution, which every search of it compares with (solved
    once per exam); ``judged``: the tries of this problem judged so far (see
    :func:`~solver.grading.variants.variant_text`)."""
    last, usable = None, None
    for attempt in range(MAX_SEED_TRIES):
        seed = student_seed(exam_seed, student, attempt, problem.id)
        key = (problem.id, seed)
        if key not in made:
            try:
                made[key] = make_variant(problem, seed, original, judged)
            except NoVariants:          # none of its numbers can move: no seed will do, say it once
                raise
            except SolverError as err:
                made[key] = err
        if isinstance(made[key], Problem):
            usable = usable or made[key]
            if taken is None or variant_numbers(made[key]) not in taken:
                return made[key]
        else:
            last = made[key]
    if usable is not None:
        return usable
    raise SolverError(f"{problem.id}: no usable variant for student {_shown(student)} "
                      f"in {MAX_SEED_TRIES} seeds ({last})")


def asked_parts(solution: Solution) -> list[str]:
    """The parts a paper asks: those the grader grades (records such as the depth sort's
    tests and splits are shown in the worked solution, not graded)."""
    problem = solution.problem
    return [p for p in solution.parts
            if p in solution.answers and kind_of(problem, p)[0].kind is not Kind.RECORD]


def plan_exam(originals, students, exam_seed: int, lang: str, jobs: int = 1, progress=None) -> Exam:
    """Every student's variant of every problem, with what each paper asks and the key expects.
    Problems that have no variants at all are named together, one line each (NoVariants).
    ``jobs`` > 1: the students' first seeds are searched in that many processes (the same
    variants: a search depends on its ID and seed only). ``progress(stage, total)``, if given,
    makes the step (:mod:`solver.progress`) told each student done."""
    grader, made = Grader(lang), {}
    assigned: dict[str, tuple] = {}
    variants: dict[str, Variant] = {}
    taken: dict[str, set] = {problem.id: set() for problem, _ in originals}   # numbers given out, per problem
    _check_variants(originals, exam_seed, students[0].id, made)
    solved = {problem.id: solve(problem) for problem, _ in originals}    # once, not once per search
    judged: dict[str, dict] = {problem.id: {} for problem, _ in originals}   # tries met again are not solved again
    boxes: dict = {}            # variant id -> its Asked boxes, made where it was searched
    if jobs > 1:
        _search_in_processes(originals, students, exam_seed, lang, made, boxes, jobs)
    with (progress or _silent)("variants", len(students)) as tick:
        for done, s in enumerate(sorted(students, key=lambda s: s.id), 1):   # by id: the roster's order changes nobody's paper
            ids = []
            for problem, _ in originals:
                v = variant_for(problem, exam_seed, s.id, made, taken[problem.id], solved[problem.id],
                                judged[problem.id])
                taken[problem.id].add(variant_numbers(v))
                if v.id in boxes:       # its exact solution is made again where the key needs it
                    variants.setdefault(v.id, Variant(problem.id, v, None, boxes[v.id]))
                elif v.id not in variants:
                    variants[v.id] = _variant(grader, problem.id, v)
                ids.append(v.id)
            assigned[s.id] = tuple(ids)
            tick(done)
    in_roster_order = {vid: variants[vid] for s in students for vid in assigned[s.id]}
    return Exam(exam_seed, lang, tuple(originals), tuple(students), {s.id: assigned[s.id] for s in students},
                in_roster_order)


def _silent(stage: str, total: int):
    from ..progress import silent
    return silent(total)


MIN_SEARCHES_PER_JOB = 6        # fewer: a process costs more to start than it saves


def _search_in_processes(originals, students, exam_seed: int, lang: str, made: dict, boxes: dict, jobs: int) -> None:
    """Each student's first seed of each problem searched in ``jobs`` processes, into ``made``
    as :func:`variant_for` would put it (a seed with no variant gives way to the next in
    :func:`variant_for`, here, as without processes), and the boxes of each variant found into
    ``boxes`` (its exact solution, which cannot be sent back, is left to the key)."""
    from ..grading import parallel
    from ..problem import parse_problem
    # by problem: a process's chunk is of one problem, whose tries it judged already
    wanted = list(dict.fromkeys((p.id, student_seed(exam_seed, s.id, 0, p.id)) for p, _ in originals for s in students))
    wanted = [key for key in wanted if key not in made]
    if len(wanted) < MIN_SEARCHES_PER_JOB * 2:
        return
    by_id = {p.id: p for p, _ in originals}
    tasks = [(by_id[pid], seed, lang) for pid, seed in wanted]
    with parallel.running(parallel.pool(min(jobs, len(wanted) // MIN_SEARCHES_PER_JOB))) as pool:
        for (pid, seed), (text, error, asked) in zip(wanted, pool.map(_search, tasks,
                                                                      chunksize=max(1, len(tasks) // (jobs * 8)))):
            made[(pid, seed)] = parse_problem(text, f"{pid}@{seed}") if error is None else SolverError(error)
            if error is None:
                boxes[f"{pid}@{seed}"] = asked


_solved: dict = {}      # a search process's exact solutions of the originals, by id
_judged: dict = {}      # and the tries it judged, by id (variants.variant_text)
_graders: dict = {}     # its grader, by language


def _search(task) -> tuple:
    """(variant text, None, its boxes) or (None, why there is none, None), in a search process."""
    from ..grading.variants import variant_text
    from ..problem import parse_problem
    problem, seed, lang = task
    try:
        if problem.id not in _solved:
            _solved[problem.id] = solve(problem)
        text = variant_text(problem, seed, _solved[problem.id], _judged.setdefault(problem.id, {}))
    except SolverError as err:
        return None, str(err), None
    if lang not in _graders:
        _graders[lang] = Grader(lang)
    variant = parse_problem(text, f"{problem.id}@{seed}")
    return text, None, _asked(_graders[lang], variant, _graders[lang].solution(variant))


def _check_variants(originals, exam_seed: int, student: str, made: dict) -> None:
    """Every problem can make variants (tried for the first student), or one error whose lines
    name each problem that cannot."""
    refused = []
    for problem, _ in originals:
        try:
            variant_for(problem, exam_seed, student, made)
        except NoVariants as err:
            refused.append(str(err))
    if refused:
        raise NoVariants("\n".join(refused))


def _variant(grader: Grader, original: str, problem: Problem) -> Variant:
    solution = grader.solution(problem)        # exact, every step traced: the key's solution too
    return Variant(original, problem, solution, _asked(grader, problem, solution))


def _asked(grader: Grader, problem: Problem, solution: Solution) -> tuple:
    asked = []
    for part in asked_parts(solution):
        kind, value = kind_of(problem, part)[0].kind, solution.answers[part]
        asked.append(Asked(part, grader.part_name(problem, part), _key_answer(grader, problem, part, kind, value), kind,
                           len(value) if kind is Kind.TABLE else 0))
    return tuple(asked)


def _key_answer(grader: Grader, problem: Problem, part: str, kind: Kind, value) -> str:
    """The answer as the key states it, written as a student would: what the grader shows as
    expected, except where that text is an explanation rather than an answer — an undefined
    quantity is "không xác định" (the reason is in the worked solution above), a verdict is
    its word without the gloss ("song song với tia nhìn", not "… (V·N = 0)"), an angle is its
    degrees (63,61°): its exact form ``arccos(4/9)`` would be read as radians, and a buffer is
    its rows on one line (the grid with its x and y headers is in the worked solution)."""
    lang = grader.lang
    if isinstance(value, Undefined):
        return LABELS[lang]["undefined"]
    if kind is Kind.ANGLE:
        return fmt.approx(value, lang)
    if kind is Kind.STATUS:
        return status_text(value, lang).split(" (")[0]
    if kind is Kind.TABLE:
        return table_answer(value, lang)
    return grader.expected_text(problem, part, value)


def table_answer(table, lang: str) -> str:
    """A depth or frame buffer on one line as a student may write it: rows by y separated by
    " / ", cells by spaces (+∞ where nothing was drawn, the background by its word)."""
    def cell(c) -> str:
        if c == "max":
            return "+∞"
        if c == "background":
            return BACKGROUND[lang]
        return c if isinstance(c, str) else fmt.exact(c, lang)
    return " / ".join(" ".join(cell(c) for c in row) for row in table)


def load_originals(paths) -> tuple[list, list[str]]:
    """(problem, path) for each file, and one message per file that does not load, per id
    given twice (two students' rows could not tell the problems apart)."""
    loaded, errors, where = [], [], {}
    for path in map(Path, paths):
        try:
            p = load_problem(path)
        except SolverError as err:
            errors.append(str(err))
            continue
        if split_variant_id(p.id):
            errors.append(f"{path}: {p.id!r} is a variant already: give the problem it varies")
            continue
        if p.id in where:
            errors.append(f"{path}: id {p.id!r} is also the id of {where[p.id]}: an exam asks each problem once")
            continue
        where[p.id] = path
        loaded.append((p, path))
    return loaded, errors


# --- 4. writing ------------------------------------------------------------------------

def answers_csv(exam: Exam) -> bytes:
    """The template as ``cgsolve grade`` writes its output: UTF-8 with a BOM (Excel shows
    Vietnamese right), comma-separated, CRLF line ends."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    w.writerow(ANSWERS_HEADER)
    w.writerows(exam.answer_rows())
    return buf.getvalue().encode("utf-8-sig")


def _not_beside_originals(exam: Exam, problems: Path) -> None:
    """Refuses an exam folder whose ``problems/`` is where a given problem file lives: the copy
    ``<id>.toml`` beside ``foo.toml`` (another name, the same id) would give that folder two files
    of one id, and the grader an error for every row of it."""
    for problem, path in exam.originals:
        source, copy = Path(path).resolve(), (problems / f"{problem.id}.toml").resolve()
        if source.parent == copy.parent and source != copy:     # the same file: rewritten as it is
            raise ProblemError(str(path), "", f"the exam's {problems} is this file's own folder: the exam would "
                               "copy the problems beside their originals; choose another -o")


EXAM_FILES = ("answers.csv", "key.html", "key.pdf")
EXAM_NAMES = (*EXAM_FILES, "papers", "problems")    # the exam's own names in its folder (outfolder)


def check_folder(out: str | Path) -> None:
    """Refuses (OutputRefused) an ``out`` the exam may not fill: before any work."""
    from ..outfolder import check
    check(out, "exam", EXAM_NAMES)


def write_exam(exam: Exam, out: str | Path, pdf: bool = True, figures: bool = True,
               progress=None, jobs: int = 1) -> dict[str, int]:
    """Everything into ``out``: ``papers/<student>.html`` (and ``.pdf``), ``key.html`` (and
    ``.pdf``), ``answers.csv``, ``problems/<id>.toml`` and each variant chosen as
    ``problems/<id>@<seed>.toml``; how many files of each were written.
    The files are made beside ``out`` and replace the exam's earlier ones at the end
    (:mod:`solver.outfolder`); ``progress(stage, total)``, if given, makes the step
    (:mod:`solver.progress`) told each paper (stage "papers"), each paper typeset ("PDF"),
    then each variant's worked solution in the key ("key"), done. ``jobs``: TeX runs at once
    and processes for the key's worked solutions (the same bytes as one)."""
    from ..outfolder import building

    out = Path(out)
    _not_beside_originals(exam, out / "problems")
    with building(out, "exam", EXAM_NAMES) as folder:
        failed = _write_files(exam, folder, out, pdf, figures, progress or _silent, jobs)
    if failed:
        from ..report.render_latex import TexFailed
        raise TexFailed(f"lualatex could not typeset the papers of {', '.join(repr(s[:40]) for s in failed[:5])}"
                        f"{f' and {len(failed) - 5} more' if len(failed) > 5 else ''}; every other paper is written")
    n = len(exam.students)
    return {"papers": n * (2 if pdf else 1), "key": 2 if pdf else 1, "rows": sum(1 for _ in exam.answer_rows()),
            "problems": len(exam.originals), "variants": len(exam.variants)}


def _write_files(exam: Exam, folder: Path, out: Path, pdf: bool, figures: bool, progress, jobs: int) -> list[str]:
    """The exam's files into the fresh ``folder``; the students whose PDF paper TeX could not
    typeset."""
    from ..report.publish import write_atomic

    papers, problems = folder / "papers", folder / "problems"
    papers.mkdir()
    problems.mkdir()
    for problem, path in exam.originals:        # what the grader checks each ID@SEED file against
        write_atomic(child_path(problems, f"{problem.id}.toml"), Path(path).read_bytes())
    by_id = {problem.id: problem for problem, _ in exam.originals}
    for vid, v in exam.variants.items():         # read by the grader instead of searching again
        write_atomic(child_path(problems, f"{vid}.toml"), file_text(v.problem, by_id[v.original]).encode("utf-8"))
    write_atomic(folder / "answers.csv", answers_csv(exam))
    failed = _write_papers(exam, papers, out, folder, pdf, figures, progress, jobs)
    from . import paper
    with progress("key", sum(len(paper.distinct_variants(exam, p.id)) for p, _ in exam.originals)) as tick:
        paper.write_key(exam, folder / "key.html", folder / "key.pdf" if pdf else None, figures, tick, jobs=jobs)
    return failed


def _write_papers(exam: Exam, papers: Path, out: Path, folder: Path, pdf: bool, figures: bool, progress,
                  jobs: int) -> list[str]:
    """Each student's paper as HTML and, PDF_BATCH papers a TeX run and ``jobs`` runs at once
    while the next papers are made, as PDF. The free space is checked once the first papers are
    written (their size times the students), before the long part."""
    from ..report.publish import write_atomic
    from . import paper
    from .pdfs import PDF_BATCH, Typesetter, per_thread

    n = len(exam.students)
    with Typesetter(per_thread(paper.ExamLatexRenderer), _student_of, jobs) as tex:
        with progress("papers", n) as tick:
            for done, student in enumerate(exam.students, 1):
                doc = paper.paper_document(exam, student)
                stem = sheet_name(student.id)
                write_atomic(child_path(papers, f"{stem}.html"), paper.paper_html(doc).encode("utf-8"))
                if pdf:
                    tex.add(child_path(papers, f"{stem}.pdf"), doc)
                if done == min(n, PDF_BATCH):
                    tex.wait_first()             # the first PDFs written: their size tells the rest's
                    _enough_space(exam, out, folder, done, pdf, figures)
                tick(done)
        with progress("papers PDF", n if pdf else 0) as tick:     # the TeX runs still going
            return tex.finish(tick)


def _student_of(document) -> str:
    return document.student


def _enough_space(exam: Exam, out: Path, folder: Path, done: int, pdf: bool, figures: bool) -> None:
    """The rest of the exam fits on the disk: the other papers as big as the ``done`` written,
    and the key as big as the first student's part of it times the variants (measured on two
    problems: the key's HTML 34 kB a student against 5 kB a paper, its PDF 17 kB against 45)."""
    from dataclasses import replace

    from ..outfolder import check_free_space
    from .paper import render_key
    written = sum(p.stat().st_size for p in (folder / "papers").iterdir())
    first = exam.students[0]
    ids = exam.assigned[first.id]
    one = replace(exam, students=(first,), assigned={first.id: ids}, variants={v: exam.variants[v] for v in ids})
    key = len(render_key(one, figures, latex=False)[0].encode("utf-8")) * (1.5 if pdf else 1)
    rest = written * (len(exam.students) - done) // done + int(key * len(exam.variants) / len(ids))
    check_free_space(out, rest, "the exam")


def overwrites(out: str | Path, path: str | Path, originals=()) -> bool:
    """Whether writing the exam into ``out`` would replace ``path`` (the roster): one of the exam's
    own files, a file in ``papers/``, or a problem's copy ``problems/<id>.toml``. A roster kept as
    ``exam/answers.csv`` was replaced by the template made from it."""
    out, target = Path(out).resolve(), Path(path).resolve()
    own = {out / name for name in EXAM_FILES} | {out / "problems" / f"{p.id}.toml" for p, _ in originals}
    if target.parent == out / "problems" and (split := split_variant_id(target.stem)):
        return target.suffix == ".toml" and split[0] in {p.id for p, _ in originals}   # a variant's file
    return target in own or target.parent == out / "papers"
