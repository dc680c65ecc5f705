"""The exam's documents: a student's paper and the answer key, built from the document model
(:mod:`solver.report.document`) and laid out by the report's renderers.

A paper holds, per problem of the student's variant, its title, its statement
(:func:`solver.report.layout.statement`: no solution, no answer) and an empty
:class:`~solver.report.document.AnswerBox` per asked part, labelled with the name the
grader gives the part. The key holds first every student's boxes (the answer the grader takes
in each, a table per problem), then one worked solution per distinct variant
(:func:`solver.report.build.build`), headed by the students who have it and followed by the
answer expected in each box. Seeds whose variants have the same numbers are one variant: the
key solves it once. Student ids and names are untrusted: every renderer escapes them.

Nodes (beside the report's)::

    Paper(lang, student, name, problems)        problems: PaperProblem
      PaperProblem(heading, statement, boxes)
    the key, a stream of nodes (each variant's document is built, rendered and let go, so
    a key of thousands of variants never holds them all):
      KeyBoxes(caption, boxes, rows)            every student's answer in some boxes of a problem
      KeyHeading(text)                          a problem of the exam
      KeyEntry(document, expected, label, ids)  a distinct variant's worked solution, its answers
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from markupsafe import Markup

from ..parts import Kind
from ..report import layout
from ..report.build import build
from ..report.document import AnswerBox, Code, Table, Text, Verbatim
from ..report.mathtext import escape_literal_tex, escape_tex
from ..report.render_html import HtmlRenderer, _env as _html_env, esc
from ..report.render_latex import LatexRenderer, _env as _tex_env, compile_pdf
from .sheet_render import breakable_tex, wrapped_step
from .exam import variant_numbers

WORDS = {
    "vi": {"paper": "Bài kiểm tra", "student": "Mã số", "name": "Họ và tên", "problem": "Bài {0}",
           "instructions": "Ghi đáp số của mỗi câu vào ô của nó; có thể ghi kèm các bước tính.",
           "key": "Đáp án", "box": "Ô", "quantity": "Đại lượng", "answer": "Đáp số", "seed": "Đề số",
           "boxes": "Đáp số của từng sinh viên", "boxes_of": "Bài {k}, ô {first}–{last}",
           "solutions": "Lời giải của từng đề",
           "expected": "Đáp số theo từng ô của đề", "variant": "Đề số {seed} ({id}): {who}",
           "page": "trang {page}", "foot": "Bài {k} · đề số {seed}"},
    "en": {"paper": "Exam paper", "student": "Student", "name": "Name", "problem": "Problem {0}",
           "instructions": "Write each answer in its box; working may be shown.",
           "key": "Answer key", "box": "Box", "quantity": "Quantity", "seed": "Variant",
           "answer": "Answer", "expected": "The answer expected in each box of the paper",
           "boxes": "Each student's answers", "boxes_of": "Problem {k}, boxes {first}–{last}",
           "solutions": "The worked solution of each variant",
           "variant": "Variant {seed} ({id}): {who}",
           "page": "page {page}", "foot": "Problem {k} · variant {seed}"},
}
# room to write, in lines: a name or a list fits on one, a number or a vector with its working on two
_ROOM = {Kind.FACES: 1, Kind.ORDER: 1, Kind.STATUS: 1, Kind.LABEL: 1}
BOX_COLUMNS = 4           # boxes side by side in the key's table of answers: a printed page holds four


@dataclass(frozen=True)
class PaperProblem:
    heading: str            # "Bài 1. <the variant's title>" (answers.csv names the variant by id)
    statement: tuple        # of blocks
    boxes: tuple            # of AnswerBox


@dataclass(frozen=True)
class Paper:
    lang: str
    student: str
    name: str
    problems: tuple         # of PaperProblem


@dataclass(frozen=True)
class KeyBoxes:
    """Every student's answer in some boxes of one problem: a row per student (id, name, the
    variant's seed, then the answer the grader takes in each box)."""
    lang: str
    caption: str
    boxes: tuple            # box numbers "2.1" …, the columns after student, name and seed
    rows: tuple             # of (student, name, seed, answers), answers one per box


@dataclass(frozen=True)
class KeyHeading:
    text: str


@dataclass(frozen=True)
class KeyEntry:
    document: object        # the report's Document
    expected: Table
    label: tuple = ()       # the variant and whose it is (Text, Code, Verbatim): its variants can share one title
    ids: tuple = ()         # the variant ids (ID@SEED) this one solution answers
    number: int = 0         # the exam's problem number k (the PDF's section k)
    index: int = 1          # its place among the problem's worked solutions (subsection k.index)
    heading: str = ""       # the problem's heading, which the PDF prints on its first solution's page


# --- building ---------------------------------------------------------------------------

def box_number(problem_number: int, box: int) -> str:
    return f"{problem_number}.{box}"


def _room(asked) -> int:
    if asked.kind is Kind.TABLE:                       # a depth or frame buffer: a row per y, and a header
        return asked.rows + 2
    return _ROOM.get(asked.kind, 2)


def paper_document(exam, student) -> Paper:
    """``student``'s paper: each problem of their variants with its statement and boxes."""
    t = WORDS[exam.lang]
    problems = []
    for k, vid in enumerate(exam.assigned[student.id], 1):
        v = exam.variants[vid]
        boxes = tuple(AnswerBox((Text(f"{box_number(k, j)}  {a.label}"),), _room(a))
                      for j, a in enumerate(v.asked, 1))
        problems.append(PaperProblem(f"{t['problem'].format(k)}. {v.problem.title[exam.lang]}",
                                     tuple(layout.statement(v.problem, exam.lang)), boxes))
    return Paper(exam.lang, student.id, student.name, tuple(problems))


def key_nodes(exam, figures: bool = True):
    """The key, node by node: every student's boxes, then per problem one worked solution per
    distinct variant, headed by whose it is, and the answer expected in each box."""
    for item in _key_items(exam, figures):
        yield _entry(item.variant, item) if isinstance(item, EntryTask) else item


@dataclass(frozen=True)
class EntryTask:
    """A distinct variant's worked solution in the key, to be built (here or in a process):
    what :class:`KeyEntry` needs, the variant's problem instead of its solution (a solution
    holds functions, which a process cannot be sent)."""
    lang: str
    figures: bool
    original: str           # the id of the problem it varies
    problem: object         # the variant's Problem
    number: int             # the exam's problem number k
    label: str
    ids: tuple
    index: int = 1          # its place among the problem's worked solutions
    heading: str = ""       # the problem's heading, before its first worked solution
    variant: object = None  # the exam's Variant, in this process only (not sent)


def _key_items(exam, figures: bool):
    """The key's nodes, each worked solution as an :class:`EntryTask`."""
    lang, t = exam.lang, WORDS[exam.lang]
    for k in range(1, len(exam.originals) + 1):
        yield from _boxes_tables(exam, k)
    for k, (original, _) in enumerate(exam.originals, 1):
        heading = f"{t['problem'].format(k)}. {original.title[lang]}"
        yield KeyHeading(heading)
        for j, group in enumerate(distinct_variants(exam, original.id), 1):
            v = exam.variants[group[0]]
            yield EntryTask(lang, figures, v.original, v.problem, k, _whose(exam, group), tuple(group), j,
                            heading if j == 1 else "", v)


def _entry(variant, task: EntryTask) -> KeyEntry:
    if variant.solution is None:            # its boxes were made in a search process
        variant = _solved_variant(task)
    first = task.index == 1
    # no picture cache: each variant is drawn once, and a cache would keep every frame
    document = compact(build(variant.solution, task.lang, task.figures and first), first)
    return KeyEntry(document, _expected_table(variant, task.number, task.lang),
                    task.label, task.ids, task.number, task.index, task.heading)


def compact(document, first: bool):
    """A variant's worked solution as the key prints it, the book's steps without what the key says
    elsewhere: its answers are the table of boxes under it (the same values, box by box), and its
    conventions and figure are the first variant's (the variants of a problem share the conventions,
    and their pictures differ only by the numbers the steps give)."""
    from dataclasses import replace
    return replace(document, answers=(), conventions=document.conventions if first else (),
                   figures=document.figures if first else ())


def distinct_variants(exam, original: str) -> list[list[str]]:
    """The variants of ``original`` the exam uses, those with the same numbers together (seeds
    that moved the numbers alike): each list one variant to solve, its ids in order of first use."""
    groups: dict[str, list[str]] = {}
    for vid, v in exam.variants.items():
        if v.original == original:
            groups.setdefault(variant_numbers(v.problem), []).append(vid)
    return list(groups.values())


def _boxes_tables(exam, k: int):
    """Problem ``k``'s boxes for every student, BOX_COLUMNS boxes a table."""
    t = WORDS[exam.lang]
    n = max(len(exam.variants[exam.assigned[s.id][k - 1]].asked) for s in exam.students)
    for first in range(0, n, BOX_COLUMNS):
        last = min(n, first + BOX_COLUMNS)
        rows = []
        for s in exam.students:
            v = exam.variants[exam.assigned[s.id][k - 1]]
            answers = tuple(a.expected for a in v.asked[first:last])
            rows.append((s.id, s.name, _seed(v.problem.id), answers + ("",) * (last - first - len(answers))))
        caption = t["boxes_of"].format(k=k, first=box_number(k, first + 1), last=box_number(k, last))
        yield KeyBoxes(exam.lang, caption if first or last < n else t["problem"].format(k),
                       tuple(box_number(k, j) for j in range(first + 1, last + 1)), tuple(rows))


def _seed(variant_id: str) -> str:
    return variant_id.rpartition("@")[2]


def _whose(exam, group: list[str]) -> tuple:
    """"Đề số 494679, 120034 (backface-cube-eye-inside@494679, …): SV04 Phạm Thu Dung, SV09 …": the
    seeds as the table of boxes shows them, the first id as answers.csv writes it (in a code font:
    the name the teacher finds in that file), the students as they are written."""
    ids = set(group)
    who = ", ".join(f"{s.id} {s.name}".strip() for s in exam.students if ids & set(exam.assigned[s.id]))
    more = ", …" if len(group) > 1 else ""
    before, _, rest = WORDS[exam.lang]["variant"].partition("{id}")
    middle, _, after = rest.partition("{who}")
    return (Text(before.format(seed=", ".join(_seed(v) for v in group))), Code(group[0]), Text(more + middle),
            Verbatim(who), Text(after))


def _expected_table(variant, k: int, lang: str) -> Table:
    """Box, quantity, the answer the grader takes, as a student writes it."""
    t = WORDS[lang]
    rows = tuple(((Text(box_number(k, j)),), (Text(a.label),), (Text(a.expected),))
                 for j, a in enumerate(variant.asked, 1))
    return Table(((Text(t["box"]),), (Text(t["quantity"]),), (Text(t["answer"]),)), rows, t["expected"])


# --- HTML -------------------------------------------------------------------------------

class ExamHtmlRenderer(HtmlRenderer):
    def _render_Paper(self, p: Paper) -> str:
        t = WORDS[p.lang]
        header = (f'<h1>{esc(t["paper"])}</h1><table class="who">'
                  f'<tr><th>{esc(t["student"])}</th><td class="student">{esc(p.student)}</td></tr>'
                  f'<tr><th>{esc(t["name"])}</th><td class="name">{esc(p.name)}</td></tr></table>'
                  f'<p class="instructions">{esc(t["instructions"])}</p>')
        body = "".join(self.render(q) for q in p.problems)
        return _html_page(p.lang, f"{t['paper']}: {p.student}", header, body)

    def _render_PaperProblem(self, q: PaperProblem) -> str:
        return (f'<section class="problem"><h2>{esc(q.heading)}</h2>'
                + "".join(self.render(b) for b in q.statement)
                + "".join(self.render(b) for b in q.boxes) + "</section>")

    def _render_Verbatim(self, v: Verbatim) -> str:
        return esc(v.text)          # an id or a name as written: no symbol reading (N_A stays N_A)

    def _render_KeyBoxes(self, b: KeyBoxes) -> str:
        t = WORDS[b.lang]
        head = "".join(f"<th>{esc(x)}</th>" for x in (t["student"], t["name"], t["seed"], *b.boxes))
        body = "".join("<tr>" + "".join(f"<td>{esc(x)}</td>" for x in (sid, name, seed))
                       + "".join(f"<td>{self.inline((Text(a),))}</td>" for a in answers) + "</tr>"
                       for sid, name, seed, answers in b.rows)
        return (f'<table class="boxes"><caption>{esc(b.caption)}</caption><thead><tr>{head}</tr></thead>'
                f"<tbody>{body}</tbody></table>")

    def _render_StepBlock(self, s) -> str:
        return wrapped_step(self, s)

    def _render_KeyHeading(self, h: KeyHeading) -> str:
        return f'<h1 class="exercise">{esc(h.text)}</h1>'

    def _render_KeyEntry(self, e: KeyEntry) -> str:
        label = f'<p class="variant"><strong>{self.inline(e.label)}</strong></p>' if e.label else ""
        return (f'<section class="key-entry" data-variants="{esc(" ".join(e.ids))}">' + label
                + self.render(e.document) + self.render(e.expected) + "</section>")


def _html_page(lang: str, title: str, header: str, body: str) -> str:
    return _html_env().get_template("paper.html.j2").render(lang=lang, title=title, header=Markup(header),
                                                            body=Markup(body))


def paper_html(p: Paper) -> str:
    return ExamHtmlRenderer().render(p)


# --- LaTeX and PDF ----------------------------------------------------------------------

class ExamLatexRenderer(LatexRenderer):
    def _render_Paper(self, p: Paper) -> str:
        return _tex_page(p.lang, "", self._paper_body(p))

    def pages(self, papers) -> str:
        """Several papers in one LaTeX file: one TeX run typesets them all, and
        :func:`solver.classroom.pdfs.split_pages` cuts the PDF back into one file per student."""
        lang = papers[0].lang if papers else "en"
        return _tex_page(lang, "", "".join(f"\\cgsheet\n{self._paper_body(p)}" for p in papers))

    def _paper_body(self, p: Paper) -> str:
        t = WORDS[p.lang]
        header = (f"\\begin{{center}}{{\\Large\\bfseries {escape_tex(t['paper'])}}}\\end{{center}}\n"
                  f"\\noindent\\begin{{tabular}}{{@{{}}l p{{0.7\\linewidth}}@{{}}}}\n"
                  f"{escape_tex(t['student'])}: & \\textbf{{{escape_literal_tex(p.student)}}} \\\\[4pt]\n"
                  f"{escape_tex(t['name'])}: & {escape_literal_tex(p.name)} \\\\\n\\end{{tabular}}\n\n"
                  f"{{\\itshape {escape_tex(t['instructions'])}}}\n\n")
        return header + "".join(self.render(q) for q in p.problems)

    def _render_PaperProblem(self, q: PaperProblem) -> str:
        return (f"\\subsection*{{{escape_tex(q.heading)}}}\n"
                + "".join(self.render(b) for b in q.statement)
                + "".join(self.render(b) for b in q.boxes))

    def _render_Verbatim(self, v: Verbatim) -> str:
        return breakable_tex(v.text)     # an id or name as written: no TeX ligature, broken where it must

    def _render_Code(self, c) -> str:
        return f"\\texttt{{{breakable_tex(c.text)}}}"   # zbuffer-two-rectangles@803957 is one long word

    def _render_KeyBoxes(self, b: KeyBoxes) -> str:
        """A long table (it breaks across pages, its head repeated) in columns of fixed widths
        at the text's size: it is never shrunk to fit."""
        t = WORDS[b.lang]
        n, left = len(b.boxes), "\\raggedright\\arraybackslash"
        width = f"\\dimexpr(\\linewidth-6.6cm-{2 * (n + 2)}\\tabcolsep)/{n}\\relax"
        cols = f">{{{left}}}p{{1.6cm}}>{{{left}}}p{{3.3cm}}p{{1.7cm}}" + f">{{{left}}}p{{{width}}}" * n   # a seed has 9 digits
        head = " & ".join(f"\\textbf{{{escape_tex(x)}}}" for x in (t["student"], t["name"], t["seed"], *b.boxes))
        body = "".join(" & ".join((escape_literal_tex(sid), escape_literal_tex(name), seed,
                                   *(self.inline((Text(a),)) for a in answers))) + " \\tabularnewline\\hline\n"
                       for sid, name, seed, answers in b.rows)
        return (f"{{\\small\\begin{{longtable}}{{@{{}}{cols}@{{}}}}\n"
                f"\\multicolumn{{{n + 3}}}{{@{{}}l}}{{\\textbf{{{escape_tex(b.caption)}}}}}\\tabularnewline\n"
                f"{head} \\tabularnewline\\hline\n\\endhead\n{body}\\end{{longtable}}}}\n")

    def _render_KeyHeading(self, h: KeyHeading) -> str:
        return ""             # printed on the page of the problem's first worked solution (KeyEntry)

    def _render_KeyEntry(self, e: KeyEntry) -> str:
        """A worked solution, its section numbers set and its footer naming the problem and the
        variant (a mark: a page's footer names the first solution on it). The variants follow one
        another (a solution on a new page each was 3 pages, the third often its table of boxes
        alone); a problem starts a new page, and so does each part :func:`key_pdf` typesets alone,
        in the whole key as in its parts (:func:`key_source`), which therefore read the same."""
        text = self.render(e.document)      # ends with \clearpage: the expected answers come before it
        t = WORDS[e.document.lang]
        foot = escape_tex(t["foot"].format(k=e.number, seed=e.ids[0].rpartition("@")[2] if e.ids else ""))
        start = (("\\clearpage\n" if e.heading else _CONDITIONAL_BREAK)
                 + f"\\cgkeyentry{{{foot}}}{{{e.number}}}{{{e.index - 1}}}\n")
        if e.heading:
            start += f"\\setcounter{{section}}{{{e.number - 1}}}\\section{{{escape_tex(e.heading)}}}\n"
        # breakable: an id such as zbuffer-two-rectangles@803957 is one long word
        label = f"{{\\raggedright\\noindent\\textbf{{{self.inline(e.label)}}}\\par}}\n" if e.label else ""
        text = text.removesuffix("\\clearpage\n")
        title = text.find("\n", text.find("\\subsection{")) + 1        # whose it is, under its title
        return (start + text[:title] + label + text[title:] + self.render(e.expected)
                + "\\par\\medskip\\hrule\\bigskip\n")


# A new page only when fewer than about 8 lines are left on this one (a heading and a statement
# without their steps): glue that stretches that far before the break and shrinks back after it.
_CONDITIONAL_BREAK = ("\\par\\vspace{0pt plus 8\\baselineskip}\\penalty-100"
                      "\\vspace{0pt plus -8\\baselineskip}\n")


def _tex_page(lang: str, header: str, body: str) -> str:
    return _tex_env().get_template("paper.tex.j2").render(
        babel="vietnamese" if lang == "vi" else "english", header=header, body=body)


def paper_latex(p: Paper) -> str:
    return ExamLatexRenderer().render(p)


def paper_pdf(p: Paper) -> bytes:
    """One TeX run: a paper has no contents and no cross-reference to settle."""
    return compile_pdf(paper_latex(p), {}, runs=1)


def write_paper_pdfs(batch: list, jobs: int = 1) -> list[str]:
    """The PDF of each paper of ``batch`` ((PDF path, paper) pairs), PDF_BATCH to a TeX run and
    ``jobs`` runs at once (:mod:`solver.classroom.pdfs`); the students whose paper TeX could not
    typeset."""
    from .pdfs import Typesetter, per_thread
    with Typesetter(per_thread(ExamLatexRenderer), lambda p: p.student, jobs) as tex:
        for path, doc in batch:
            tex.add(path, doc)
        return tex.finish()


def render_key(exam, figures: bool = True, latex: bool = True, progress=None, jobs: int = 1
               ) -> tuple[str, str | None, dict]:
    """The key's HTML page, its LaTeX source as one file (None unless ``latex``) and the figure
    files the source includes (see :func:`render_key_parts`)."""
    page, parts, files = render_key_parts(exam, figures, latex, progress, jobs)
    if not latex:
        return page, None, {}
    return page, key_source(exam.lang, parts, whole=True), {k: v for f in files for k, v in f.items()}


def render_key_parts(exam, figures: bool = True, latex: bool = True, progress=None, jobs: int = 1
                     ) -> tuple[str, list[str], list[dict]]:
    """The key's HTML page, and its LaTeX in parts with the figure files of each: the title and
    every student's boxes, then one part per worked solution (empty lists unless ``latex``).
    One pass over the key's nodes renders each in both formats; ``progress(done)`` is told each
    variant's worked solution rendered. ``jobs`` > 1: the worked solutions are built and rendered
    in that many processes (the same text)."""
    t = WORDS[exam.lang]
    html_parts, parts, files = [], [], []
    if latex:
        boxes = escape_tex(t["boxes"]) + " · " + escape_tex(t["page"].format(page="@@")).replace("@@", "\\thepage")
        parts.append(f"\\begin{{center}}{{\\LARGE\\bfseries {escape_tex(t['key'])}}}\\end{{center}}\n"
                     f"\\gdef\\cgfoot{{{boxes}}}\n")
        files.append({})
    done = 0
    for entry, (html, tex, figure_files) in _key_rendered(exam, figures, latex, jobs):
        html_parts.append(html)
        if latex and entry:
            parts.append(tex)
            files.append(figure_files)
        elif latex:
            parts[0] += tex                   # the boxes' tables (a problem's heading renders as nothing)
        if entry and progress is not None:
            done += 1
            progress(done)
    page = _html_page(exam.lang, t["key"], f"<h1>{esc(t['key'])}</h1>", "".join(html_parts))
    return page, parts, files


# A page's footer is \cgfoot; \cgkeyentry{footer}{section}{subsection} starts a worked solution:
# its footer a mark (the first solution on a page names the page), its section numbers set, so
# that a part typeset alone numbers its solutions as the whole key does.
KEY_MACROS = r"""\makeatletter
\def\@oddfoot{\hfil{\small\cgfoot}\hfil}\let\@evenfoot\@oddfoot
\makeatother
\newcommand{\cgkeyentry}[3]{\markright{#1}\gdef\cgfoot{\rightmark}%
  \setcounter{section}{#2}\setcounter{subsection}{#3}}
"""


def key_source(lang: str, parts: list[str], whole: bool = False) -> str:
    """The LaTeX file of some of the key's parts; ``whole``: all of them, the key as one file,
    a new page where :func:`key_pdf` starts a TeX run (so both read the same)."""
    if whole:
        parts = [("\\clearpage\n" if i > 1 and (i - 1) % KEY_CHUNK == 0 else "") + part
                 for i, part in enumerate(parts)]
    return _tex_page(lang, "", KEY_MACROS + "".join(parts))


MIN_ENTRIES_PER_JOB = 8       # fewer: a process costs more to start than it saves


def _key_rendered(exam, figures: bool, latex: bool, jobs: int):
    """(whether a worked solution, (HTML, LaTeX or None, figure files)) of each node of the key,
    in order; the worked solutions in ``jobs`` processes when there are enough of them."""
    items = list(_key_items(exam, figures))
    tasks = [dataclasses.replace(i, variant=None) for i in items if isinstance(i, EntryTask)]
    jobs = min(jobs, len(tasks) // MIN_ENTRIES_PER_JOB)
    html_r, tex_r = ExamHtmlRenderer(), ExamLatexRenderer("figures")
    if jobs <= 1:
        for item in items:
            if isinstance(item, EntryTask):
                yield True, _render_entry(_entry(item.variant, item), latex)
            else:
                yield False, (html_r.render(item), tex_r.render(item) if latex else None, {})
        return
    from ..grading import parallel
    with parallel.running(parallel.pool(jobs)) as pool:
        rendered = pool.map(_entry_in_process, tasks, [latex] * len(tasks),
                            chunksize=max(1, len(tasks) // (jobs * 8)))
        for item in items:
            if isinstance(item, EntryTask):
                yield True, next(rendered)
            else:
                yield False, (html_r.render(item), tex_r.render(item) if latex else None, {})


def _render_entry(entry: KeyEntry, latex: bool) -> tuple[str, str | None, dict]:
    """A worked solution's HTML and LaTeX, with renderers of its own (as in a process)."""
    tex_r = ExamLatexRenderer("figures")
    return ExamHtmlRenderer().render(entry), tex_r.render(entry) if latex else None, tex_r.files


_graders: dict = {}       # a process's grader for the key's solutions, by language


def _solved_variant(task: EntryTask):
    """The variant solved as :func:`~solver.classroom.exam.plan_exam` solves it."""
    from ..grading.grade import Grader
    from .exam import _variant
    if task.lang not in _graders:
        _graders[task.lang] = Grader(task.lang)
    return _variant(_graders[task.lang], task.original, task.problem)


def _entry_in_process(task: EntryTask, latex: bool) -> tuple[str, str | None, dict]:
    """In a process: the variant solved and its key entry rendered, as :func:`plan_exam` and
    :func:`_render_entry` do in the exam's own process."""
    return _render_entry(_entry(_solved_variant(task), task), latex)


def write_key(exam, html_path, pdf_path=None, figures: bool = True, progress=None, jobs: int = 1) -> None:
    """``key.html`` and ``key.pdf`` (:func:`key_pdf`); ``progress(done)`` is told each
    variant's worked solution rendered."""
    from ..report.publish import write_atomic
    page, parts, files = render_key_parts(exam, figures, latex=pdf_path is not None, progress=progress, jobs=jobs)
    write_atomic(html_path, page.encode("utf-8"))
    if pdf_path is not None:
        write_atomic(pdf_path, key_pdf(exam.lang, parts, files, jobs))


KEY_CHUNK = 400     # worked solutions a TeX run: 1.75 s to start against some 0.09 s each (3.7 pages)


def key_pdf(lang: str, parts: list[str], files: list[dict], jobs: int = 1) -> bytes:
    """The key's PDF, typeset in parts: its boxes in one TeX run, its worked solutions KEY_CHUNK
    a run, ``jobs`` runs at once, the PDFs then joined (pypdf). The parts are cut the same way
    whatever ``jobs`` is, and each worked solution's pages depend on nothing before them
    (:data:`KEY_MACROS`): the same bytes with one job or many, the text of one run."""
    from concurrent.futures import ThreadPoolExecutor
    chunks = [(0, 1)] + [(k, min(k + KEY_CHUNK, len(parts))) for k in range(1, len(parts), KEY_CHUNK)]

    def typeset(chunk) -> bytes:
        first, end = chunk
        return compile_pdf(key_source(lang, parts[first:end]), {k: v for f in files[first:end] for k, v in f.items()},
                           runs=1)
    with ThreadPoolExecutor(max(1, jobs), thread_name_prefix="cgsolve-key") as pool:
        pdfs = list(pool.map(typeset, chunks))
    return _joined(pdfs, key_source(lang, parts, whole=True))


def _joined(pdfs: list[bytes], source: str) -> bytes:
    """One PDF of ``pdfs``' pages in order, its info entry as TeX writes one (the source's digest)."""
    import io

    from pypdf import PdfReader, PdfWriter

    from ..report.render_latex import source_digest
    writer = PdfWriter()
    for pdf in pdfs:
        writer.append(PdfReader(io.BytesIO(pdf)))
    writer.add_metadata({"/Title": "cgsolve", "/Subject": f"source {source_digest(source)}"})
    out = io.BytesIO()
    writer.write(out)
    return out.getvalue()
