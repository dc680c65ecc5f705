"""From a solution to its document: the one place that reads the words and the steps.

Every format (text, HTML, LaTeX) renders what :func:`build` returns and decides nothing.
A topic's own layout — its statement, its answers as a student writes them, the tables the
lecture uses — lives in :mod:`solver.report.layout`; the blocks every topic's page is made of
(a step, a buffer table, an answer line) in :mod:`solver.report.blocks`.
"""

from __future__ import annotations

from ..solve import Solution, used_conventions
from . import format as fmt, layout
from .blocks import LABELS
from .document import Book, Document
from .wording import convention_text, warning_text

TOPIC_TITLES = {
    "vectors": {"vi": "Véc tơ", "en": "Vectors"},
    "backface": {"vi": "Loại bỏ mặt sau", "en": "Back-face removal"},
    "zbuffer": {"vi": "Vùng đệm độ sâu", "en": "Depth buffer (z-buffer)"},
    "depthsort": {"vi": "Sắp xếp theo độ sâu", "en": "Depth sorting"},
    "lambert": {"vi": "Tô bóng Lambert", "en": "Lambert shading"},
    "gouraud": {"vi": "Tô bóng Gouraud", "en": "Gouraud shading"},
    "phong": {"vi": "Tô bóng Phong", "en": "Phong shading"},
}
TOPIC_ORDER = tuple(TOPIC_TITLES)
# The book's parts (a problem file's ``group``, solver.problem.GROUPS), in the book's order: the
# slides' own worked examples first, in the lecture's order, then the exercises by topic, then
# the special cases (degenerate data, ties, huge and tiny numbers) in a part of their own.
GROUP_TITLES = {
    "lecture": {"vi": "Ví dụ trong bài giảng", "en": "The lecture's examples"},
    "exercise": {"vi": "Bài tập", "en": "Exercises"},
    "edge": {"vi": "Trường hợp đặc biệt và trường hợp biên", "en": "Edge and stress cases"},
}


def build(solution: Solution, lang: str = "en", figures: bool = False, cache: dict | None = None) -> Document:
    """The document of one worked solution, in ``lang`` ("vi" or "en").

    ``figures`` draws the topic's figures (the raster renderer and its overlay); the text
    format leaves them out. ``cache`` lets the languages of one book share their pictures."""
    with fmt.given_decimals(solution.problem):   # k_d = 0,25 stays 0,25 in every line, not 1/4
        return _document(solution, lang, figures, cache)


def _document(solution: Solution, lang: str, figures: bool, cache: dict | None) -> Document:
    p = solution.problem
    return Document(
        # a file's source note is its author's (file paths, convention keys): no page prints it
        id=p.id, topic=p.topic, lang=lang, title=p.title[lang], source="",
        statement=tuple(layout.statement(p, lang)),
        conventions=tuple(convention_text(k, v, lang) for k, v in used_conventions(p).items()),
        sections=tuple(layout.sections(solution, lang)),
        warnings=tuple(_sentence_case(warning_text(code, lang, params)) for code, params in solution.warnings),
        answers=tuple(layout.answers(solution, lang)),
        figures=_figures(solution, lang, cache) if figures else (),
        labels=LABELS[lang],
        group=p.group,
    )


def build_book(solutions, lang: str = "en", figures: bool = True, cache: dict | None = None) -> Book:
    """The solution book in the lecture's order: by part (the lecture's examples, exercises, edge
    cases), then by the lecture's topics, then by each file's ``order``, then file order."""
    docs = [build(s, lang, figures, cache) for s in sorted(solutions, key=book_order)]
    return Book(lang, LABELS[lang]["book"], tuple(docs), LABELS[lang])


def book_order(solution: Solution) -> tuple:
    """The sort key of a solution in the book (Python's sort is stable: file order breaks ties)."""
    p = solution.problem
    group = tuple(GROUP_TITLES).index(p.group) if p.group in GROUP_TITLES else len(GROUP_TITLES)
    topic = TOPIC_ORDER.index(p.topic) if p.topic in TOPIC_ORDER else len(TOPIC_ORDER)
    return group, topic, p.order is None, p.order or 0


def outline(book: Book) -> list[tuple[str | None, list[tuple[str, list]]]]:
    """The book's headings: [(part title, [(topic title, [documents])])], the part title None
    when the book holds one part only (a heading over everything says nothing)."""
    out: list = []
    for d in book.documents:
        if not out or out[-1][0] != d.group:
            out.append((d.group, []))
        topics = out[-1][1]
        if not topics or topics[-1][0] != d.topic:
            topics.append((d.topic, []))
        topics[-1][1].append(d)
    one_part = len(out) == 1
    return [(None if one_part else GROUP_TITLES.get(g, {}).get(book.lang, g),
             [(TOPIC_TITLES.get(t, {}).get(book.lang, t), docs) for t, docs in topics]) for g, topics in out]


def _sentence_case(text: str) -> str:
    return text[:1].upper() + text[1:]


def _figures(solution: Solution, lang: str, cache: dict | None) -> tuple:
    from .figures import figures
    return tuple(figures(solution, lang, cache))
