"""The exam's documents: a student's paper and the answer key, built from the document model
(:mod:`solver.report.document`) and laid out by the report's renderers.

A paper holds, per problem of the student's variant, its title, its statement
(:func:`solver.report.layout.statement`: no solution, no answer) and an empty
:class:`~solver.report.document.AnswerBox` per asked part, labelled with the name the
grader gives the part. The key holds who got which variant, then every variant's worked
solution (:func:`solver.report.build.build`) followed by the answer the grader expects in
each box of the paper. Student ids and names are untrusted: every renderer escapes them.

Nodes (beside the report's)::

    Paper(lang, student, name, problems)        problems: PaperProblem
      PaperProblem(heading, statement, boxes)
    the key, a stream of nodes (each variant's document is built, rendered and let go, so
    a key of thousands of variants never holds them all):
      KeyRoster(tables)                         who got which variant
      KeyHeading(text)                          a problem of the exam
      KeyEntry(document, expected)              a variant's worked solution, its Table of answers
"""

from __future__ import annotations

from dataclasses import dataclass

from markupsafe import Markup

from ..parts import Kind
from ..report import layout
from ..report.build import build
from ..report.document import AnswerBox, Table, Text, Verbatim
from ..report.mathtext import escape_literal_tex, escape_tex
from ..report.render_html import HtmlRenderer, _env as _html_env, esc
from ..report.render_latex import LatexRenderer, _env as _tex_env, compile_pdf

WORDS = {
    "vi": {"paper": "Bài kiểm tra", "student": "Mã số", "name": "Họ và tên", "problem": "Bài {0}",
           "instructions": "Ghi đáp số của mỗi câu vào ô của nó; có thể ghi kèm các bước tính.",
           "key": "Đáp án", "roster": "Đề của từng người", "box": "Ô", "quantity": "Đại lượng", "answer": "Đáp số",
           "expected": "Đáp số theo từng ô của đề", "variant": "Đề số {seed} ({id}): {who}"},
    "en": {"paper": "Exam paper", "student": "Student", "name": "Name", "problem": "Problem {0}",
           "instructions": "Write each answer in its box; working may be shown.",
           "key": "Answer key", "roster": "Each student's variants", "box": "Box", "quantity": "Quantity",
           "answer": "Answer", "expected": "The answer expected in each box of the paper",
           "variant": "Variant {seed} ({id}): {who}"},
}
# room to write, in lines: a name or a list fits on one, a number or a vector with its working on two
_ROOM = {Kind.FACES: 1, Kind.ORDER: 1, Kind.STATUS: 1, Kind.LABEL: 1}
ROSTER_ROWS = 40          # rows of one roster table: a LaTeX table does not break across pages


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
class KeyRoster:
    tables: tuple           # of Table


@dataclass(frozen=True)
class KeyHeading:
    text: str


@dataclass(frozen=True)
class KeyEntry:
    document: object        # the report's Document
    expected: Table
    label: str = ""         # the variant and whose it is: its variants can share one title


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
    """The key, node by node: the roster with each student's variants, then per problem every
    variant used, its worked solution and the answer expected in each box."""
    lang, t = exam.lang, WORDS[exam.lang]
    header = tuple((Text(x),) for x in (t["student"], t["name"], *(t["problem"].format(k) for k in
                                                                     range(1, len(exam.originals) + 1))))
    # a variant by its seed (its id is on its entry): five long ids a row shrink the table unreadably
    rows = [tuple((Verbatim(x),) for x in (s.id, s.name, *(_seed(v) for v in exam.assigned[s.id])))
            for s in exam.students]
    yield KeyRoster(tuple(Table(header, tuple(rows[i:i + ROSTER_ROWS]), t["roster"] if i == 0 else None)
                          for i in range(0, len(rows), ROSTER_ROWS)))
    for k, (original, _) in enumerate(exam.originals, 1):
        yield KeyHeading(f"{t['problem'].format(k)}. {original.title[lang]}")
        for v in exam.variants.values():
            if v.original == original.id:
                # no picture cache: each variant is drawn once, and a cache would keep every frame
                yield KeyEntry(build(v.solution, lang, figures), _expected_table(v, k, lang), _whose(exam, v))


def _seed(variant_id: str) -> str:
    return variant_id.rpartition("@")[2]


def _whose(exam, variant) -> str:
    """"Đề số 494679 (backface-cube-eye-inside@494679): SV04 Phạm Thu Dung"."""
    vid = variant.problem.id
    who = ", ".join(f"{s.id} {s.name}".strip() for s in exam.students if vid in exam.assigned[s.id])
    return WORDS[exam.lang]["variant"].format(seed=_seed(vid), id=vid, who=who)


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

    def _render_KeyRoster(self, r: KeyRoster) -> str:
        return '<section class="roster">' + "".join(self.render(x) for x in r.tables) + "</section>"

    def _render_KeyHeading(self, h: KeyHeading) -> str:
        return f'<h1 class="exercise">{esc(h.text)}</h1>'

    def _render_KeyEntry(self, e: KeyEntry) -> str:
        label = f'<p class="variant"><strong>{esc(e.label)}</strong></p>' if e.label else ""
        return label + self.render(e.document) + self.render(e.expected)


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
        return escape_literal_tex(v.text)     # an id or name as written: no TeX ligature

    def _render_KeyRoster(self, r: KeyRoster) -> str:
        return "".join(self.render(x) for x in r.tables) + "\\clearpage\n"

    def _render_KeyHeading(self, h: KeyHeading) -> str:
        return f"\\section{{{escape_tex(h.text)}}}\n"

    def _render_KeyEntry(self, e: KeyEntry) -> str:
        text = self.render(e.document)      # ends with \clearpage: the expected answers come before it
        label = f"\\noindent\\textbf{{{escape_tex(e.label)}}}\\par\n" if e.label else ""
        return label + text.removesuffix("\\clearpage\n") + self.render(e.expected) + "\\clearpage\n"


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
