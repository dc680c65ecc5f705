"""What a reader sees of the book's pages, for the page tests: every problem of ``problems/`` and
20 seeded variants of each (``solver.grading.variants``: awkward data is an exam's normal case),
and every piece of text of a built document with where it stands."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from solver import load_problem, solve
from solver.errors import SolverError
from solver.grading.variants import NoVariants, make_variant
from solver.report.build import build
from solver.report.document import ExactForm, Math, StepBlock, Table, Text

PROBLEMS = sorted((Path(__file__).resolve().parent.parent / "problems").glob("*.toml"))
VARIANTS_PER_PROBLEM = 20


@lru_cache(maxsize=1)
def bundled_and_variants() -> tuple:
    """The bundled problems, then up to 20 variants of each (seeds 1–20; a seed without a
    variant of the same kind is skipped, a problem without variants has none)."""
    out = []
    for path in PROBLEMS:
        p = load_problem(path)
        out.append(p)
        for seed in range(1, VARIANTS_PER_PROBLEM + 1):
            try:
                out.append(make_variant(p, seed))
            except NoVariants:
                break
            except SolverError:
                continue
    return tuple(out)


_SOLVED: dict = {}


def solved(problem):
    """The exact solution of a bundled problem or variant (ids are unique among them), once."""
    if problem.id not in _SOLVED:
        _SOLVED[problem.id] = solve(problem)
    return _SOLVED[problem.id]


def texts(node, where: str = "") -> list[tuple[str, str, str]]:
    """(kind, text, where) of every Text and Math of a document: ``where`` is "title", "line",
    "note", "detail" (an exact form folded away), "cell" or the document field it is in."""
    out: list = []
    _walk(node, out, where)
    return out


def _walk(node, out, where):
    if isinstance(node, (Text, Math)):
        out.append((type(node).__name__, node.text, where))
    elif isinstance(node, str):
        out.append(("Text", node, where))
    elif isinstance(node, (tuple, list)):
        for n in node:
            _walk(n, out, where)
    elif isinstance(node, ExactForm):
        _walk(node.parts, out, "detail")
    elif isinstance(node, StepBlock):
        out.append(("Text", node.title, "title"))
        _walk(node.lines, out, "line")
        if node.note:
            out.append(("Text", node.note, "note"))
        _walk(node.exact, out, "detail")
    elif isinstance(node, Table):
        _walk(node.header, out, "cell")
        _walk(node.rows, out, "cell")
        if node.caption:
            out.append(("Text", node.caption, "caption"))
    elif hasattr(node, "__dataclass_fields__"):
        for name in node.__dataclass_fields__:
            if name not in ("labels", "figures", "id", "topic", "lang", "source"):
                _walk(getattr(node, name), out, where or name)


def pages(lang: str):
    """(problem, document) of every bundled problem and variant in ``lang``."""
    for p in bundled_and_variants():
        yield p, build(solved(p), lang)
