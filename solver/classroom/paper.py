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
           "expected": "Đáp số theo từng ô của đề", "variant": "Đề số {seed} ({id}): {who}"},
    "en": {"paper": "Exam paper", "student": "Student", "name": "Name", "problem": "Problem {0}",
           "instructions": "Write each answer in its box; working may be shown.",
           "key": "Answer key", "box": "Box", "quantity": "Quantity", "seed": "Variant",
           "answer": "Answer", "expected": "The answer expected in each box of the paper",
           "boxes": "Each student's answers", "boxes_of": "Problem {k}, boxes {first}–{last}",
           "solutions": "The worked solution of each variant",
           "variant": "Variant {seed} ({id}): {who}"},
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


# --- building ---------------------------------------------------------------------------

def box_number(problem_number: int, box: int) -> str:
    return f"{problem_number}.{box}"


def _room(asked, solution) -> int:
    if asked.kind is Kind.TABLE:                       # a depth or frame buffer: a row per y, and a header
        return len(solution.answers[asked.part]) + 2
    return _ROOM.get(asked.kind, 2)


def paper_document(exam, student) -> Paper:
    """``student``'s paper: each problem of their variants with its statement and boxes."""
    t = WORDS[exam.lang]
    problems = []
    for k, vid in enumerate(exam.assigned[student.id], 1):
        v = exam.variants[vid]
        boxes = tuple(AnswerBox((Text(f"{box_number(k, j)}  {a.label}"),), _room(a, v.solution))
                      for j, a in enumerate(v.asked, 1))
        problems.append(PaperProblem(f"{t['problem'].format(k)}. {v.problem.title[exam.lang]}",
                                     tuple(layout.statement(v.problem, exam.lang)), boxes))
    return Paper(exam.lang, student.id, student.name, tuple(problems))


def key_nodes(exam, figures: bool = True):
    """The key, node by node: every student's boxes, then per problem one worked solution per
    distinct variant, headed by whose it is, and the answer expected in each box."""
    lang, t = exam.lang, WORDS[exam.lang]
    for k in range(1, len(exam.originals) + 1):
        yield from _boxes_tables(exam, k)
    for k, (original, _) in enumerate(exam.originals, 1):
        yield KeyHeading(f"{t['problem'].format(k)}. {original.title[lang]}")
        for n, group in enumerate(distinct_variants(exam, original.id)):
            v = exam.variants[group[0]]
            # no picture cache: each variant is drawn once, and a cache would keep every frame
            document = compact(build(v.solution, lang, figures and n == 0), first=n == 0)
            yield KeyEntry(document, _expected_table(v, k, lang), _whose(exam, group), tuple(group))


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
        return f"\\clearpage\n\\section{{{escape_tex(h.text)}}}\n"      # the boxes' tables end on a page

    def _render_KeyEntry(self, e: KeyEntry) -> str:
        text = self.render(e.document)      # ends with \clearpage: the expected answers come before it
        # breakable: an id such as zbuffer-two-rectangles@803957 is one long word
        label = f"{{\\raggedright\\noindent\\textbf{{{self.inline(e.label)}}}\\par}}\n" if e.label else ""
        # the variants follow one another on the page (a new one only when little room is left): a
        # solution on a new page each was 3 pages, the third often its table of boxes alone
        text = text.removesuffix("\\clearpage\n")
        title = text.find("\n", text.find("\\subsection{")) + 1        # whose it is, under its title
        return (_CONDITIONAL_BREAK + text[:title] + label + text[title:] + self.render(e.expected)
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


def write_paper_pdfs(batch: list) -> list[str]:
    """The PDF of each paper of ``batch`` ((PDF path, paper) pairs), PDF_BATCH to a TeX run
    (:mod:`solver.classroom.pdfs`); the students whose paper TeX could not typeset."""
    from .pdfs import PDF_BATCH, typeset_each
    latex, failed = ExamLatexRenderer(), []
    for k in range(0, len(batch), PDF_BATCH):
        failed += typeset_each(latex.pages, batch[k:k + PDF_BATCH], lambda p: p.student)
    return failed


def render_key(exam, figures: bool = True, latex: bool = True, progress=None) -> tuple[str, str | None, dict]:
    """The key's HTML page, its LaTeX source (None unless ``latex``) and the figure files the
    source includes: one pass over the key's nodes renders each in both formats."""
    t = WORDS[exam.lang]
    html_r, tex_r = ExamHtmlRenderer(), ExamLatexRenderer("figures")
    html_parts, tex_parts = [], []
    done = 0
    for node in key_nodes(exam, figures):
        html_parts.append(html_r.render(node))
        if progress is not None and isinstance(node, KeyEntry):
            done += 1
            progress(done)
        if latex:
            tex_parts.append(tex_r.render(node))
    page = _html_page(exam.lang, t["key"], f"<h1>{esc(t['key'])}</h1>", "".join(html_parts))
    if not latex:
        return page, None, {}
    header = f"\\begin{{center}}{{\\LARGE\\bfseries {escape_tex(t['key'])}}}\\end{{center}}\n"
    return page, _tex_page(exam.lang, header, "".join(tex_parts)), tex_r.files


def write_key(exam, html_path, pdf_path=None, figures: bool = True, progress=None) -> None:
    """``key.html`` (and ``key.pdf``: one TeX run, the key has no contents); ``progress(done)``
    is told each variant's worked solution rendered."""
    from ..report.publish import write_atomic
    page, tex, files = render_key(exam, figures, latex=pdf_path is not None, progress=progress)
    write_atomic(html_path, page.encode("utf-8"))
    if pdf_path is not None:
        write_atomic(pdf_path, compile_pdf(tex, files, runs=1))
