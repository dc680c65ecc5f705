"""A worked solution as a document: the one structure every format renders.

:func:`solver.report.build.build` makes a :class:`Document` from a solution (words resolved in
one language, values printed once as Unicode math text); the text, HTML and LaTeX renderers
(``render_text``, ``render_html``, ``render_latex``) only lay it out. A renderer has one
method per node class (``_render_Table`` …), found along the class's MRO, as sympy's printers
do, so a new format is one subclass and a new node one method per renderer.

Nodes::

    Book(lang, title, documents)
    Document(id, topic, lang, title, source, statement, conventions, sections, warnings,
             answers, figures, labels, group)
      Section(title, blocks)          blocks: Para | StepBlock | Table | Figure (figures.Figure)
      Para(parts)                     parts: Text | Code | Math (inline)
      ExactForm(parts, label)         a Para: exact forms of values shown as decimals (folded in HTML)
      StepBlock(title, lines, note, given, exact)   lines, exact: Math, shown one per line
      Table(header, rows, caption)    cells: tuples of Text | Math
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Union


@dataclass(frozen=True)
class Text:
    """Plain words: escaped for the format, never interpreted."""
    text: str


@dataclass(frozen=True)
class Code(Text):
    """A name the reader types as it is (a file, a column, a command: ``graded.csv``,
    ``grade --overrides``): in a code font, never read as words of the page's language."""


@dataclass(frozen=True)
class Math:
    """Unicode math text (``V · N = 14 > 0``), typeset by each renderer (MathML, LaTeX)."""
    text: str


Inline = Union[Text, Math]
Cell = tuple  # of Inline


@dataclass(frozen=True)
class Para:
    parts: tuple


@dataclass(frozen=True)
class ExactForm(Para):
    """Exact forms too long for a student to write (the page shows their decimals): a folded
    detail in HTML, a note in the PDF; a renderer that knows no better prints it as a Para."""
    label: str = ""         # "Dạng chính xác", "Exact form"


@dataclass(frozen=True)
class StepBlock:
    title: str
    lines: tuple            # of Math
    note: str | None = None
    given: bool = False     # the value was given (error carried forward), not computed
    exact: tuple = ()       # of Math: the exact form of a result shown as a decimal


@dataclass(frozen=True)
class Table:
    header: tuple           # of Cell
    rows: tuple             # of tuples of Cell
    caption: str | None = None


@dataclass(frozen=True)
class Section:
    title: str
    blocks: tuple


@dataclass(frozen=True)
class Document:
    id: str
    topic: str
    lang: str
    title: str
    source: str
    statement: tuple        # of blocks
    conventions: tuple      # of str
    sections: tuple         # of Section
    warnings: tuple         # of str
    answers: tuple          # of blocks
    figures: tuple = ()     # of figures.Figure
    labels: Any = None      # the section words of the language (Problem, Answers …)
    group: str = "exercise"  # the book's part it is in (build.GROUP_TITLES)


@dataclass(frozen=True)
class Book:
    lang: str
    title: str
    documents: tuple        # of Document
    labels: Any = None


class Renderer:
    """Walks a document; a subclass supplies ``_render_<Node>`` methods."""

    def render(self, node) -> str:
        for cls in type(node).__mro__:
            method = getattr(self, f"_render_{cls.__name__}", None)
            if method is not None:
                return method(node)
        raise TypeError(f"{type(self).__name__}: no _render_{type(node).__name__}")

    def inline(self, parts) -> str:
        return "".join(self.render(p) for p in parts)


# The class report (solver/classroom/report.py) -------------------------------------------

@dataclass(frozen=True)
class Link:
    """Words that link to a file beside the page (a student's feedback sheet). ``href`` is a
    relative path the program made from safe characters; ``text`` is untrusted, escaped."""
    text: str
    href: str


@dataclass(frozen=True)
class Chart:
    """A chart drawn beforehand (matplotlib): SVG for HTML, PDF for LaTeX, both deterministic."""
    name: str               # the file stem beside the .tex (safe characters)
    svg: str
    pdf: bytes
    alt: str
    caption: str


@dataclass(frozen=True)
class ClassReport:
    """A page of sections (no steps): the class report after grading."""
    lang: str
    title: str
    sections: tuple         # of Section; blocks: Para | Table | Chart
    contents: str           # the word for the table of contents


# --- nodes of a student's feedback sheet (solver/classroom/sheets.py) -------------------

@dataclass(frozen=True)
class Verbatim(Text):
    """Untrusted text shown exactly as written (a student's answer or id): escaped for the
    format, with no symbol reading (an answer's ``N_A`` stays ``N_A``)."""


@dataclass(frozen=True)
class PartResult:
    """One graded answer as a sheet shows it; every field is already in the reader's language."""
    quantity: Inline        # the lecture's name of the part (Text), or the part as written (Verbatim)
    answer: str             # as written (untrusted)
    verdict: str            # the verdict key (correct, partial …): for the layout only
    verdict_text: str       # the verdict in words
    score: str              # "0,8/1"
    feedback: str
    expected: str
    answer_note: str = ""   # said after the answer (a very long answer is shown cut short)


@dataclass(frozen=True)
class PartResults:
    """A problem's graded answers, one :class:`PartResult` per row, in the class file's order."""
    rows: tuple


@dataclass(frozen=True)
class WorkedSteps(Section):
    """The steps of a worked solution shown on a sheet under a problem's answers (numbered from 1
    under each problem), the same object on every sheet that needs them."""


@dataclass(frozen=True)
class AnswerBox:
    """An empty box a student writes one answer in (an exam paper): its label names the
    quantity as the lecture does (``parts`` of Text | Math), ``lines`` the room to write."""
    parts: tuple
    lines: int = 2
