"""What a reader sees of the book's pages, for the page tests: every problem of ``problems/`` and
20 seeded variants of each (``solver.grading.variants``: awkward data is an exam's normal case),
and every piece of text of a built document with where it stands."""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from solver import load_problem, solve
from solver.errors import SolverError
from solver.grading.variants import NoVariants, make_variant
from solver.report.build import build
from solver.report.document import ExactForm, Math, StepBlock, Table, Text
from solver.report.mathtext import SUBSCRIPTS, SUPERSCRIPTS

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
            if name not in ("labels", "figures", "id", "topic", "lang", "group"):     # keys, not words
                _walk(getattr(node, name), out, where or name)


def pages(lang: str):
    """(problem, document) of every bundled problem and variant in ``lang``."""
    for p in bundled_and_variants():
        yield p, build(solved(p), lang)


# --- the Vietnamese word list -----------------------------------------------------------

WORDS_FILE = Path(__file__).resolve().parent.parent / "solver" / "report" / "words" / "vi_words.txt"
_INDEX = re.compile(r"_(\{[^{}]*\}|[a-z0-9]+|[A-Z][a-z]{2,}|[A-Z]+|\w)")
_SCRIPTS = re.compile("[" + SUBSCRIPTS + SUPERSCRIPTS + "]")


@lru_cache(maxsize=1)
def vi_words() -> frozenset:
    lines = WORDS_FILE.read_text(encoding="utf-8").splitlines()
    return frozenset(w.strip() for w in lines if w.strip() and not w.startswith("#"))


def problem_names(problem) -> frozenset:
    """The names a problem gives (points, faces, polygons, surfaces: every key and string of its data)."""
    out: set = set()

    def walk(v):
        if isinstance(v, dict):
            for k, x in v.items():
                out.update(re.findall(r"[^\W\d_]+", str(k)))
                walk(x)
        elif isinstance(v, (list, tuple)):
            for x in v:
                walk(x)
        elif isinstance(v, str):
            out.update(re.findall(r"[^\W\d_]+", v))
    walk(problem.raw.get("given", {}))
    return frozenset(out)


def unknown_words(text: str, names=frozenset()) -> list[str]:
    """The words of ``text`` that are neither in the word list, nor symbols (one letter, an index,
    names in capitals: AB, AED), nor the problem's own names."""
    text = _SCRIPTS.sub(" ", _INDEX.sub(" ", text))
    words = vi_words()
    return [w for w in re.findall(r"[^\W\d_]+", text)
            if len(w) > 1 and not w.isupper() and w.lower() not in words and w not in names]
