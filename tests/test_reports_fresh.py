"""The committed solution book in reports/ is the one the current code writes.

Regenerate with `cgsolve book problems/ -o reports/` (README)."""

import re
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.report.build import build_book
from solver.report.publish import LANGS
from solver.report.render_html import render_html
from solver.report.render_latex import render_latex, source_digest

ROOT = Path(__file__).resolve().parents[1]
REPORTS = ROOT / "reports"
STALE = "reports/ is stale: regenerate it with `cgsolve book problems/ -o reports/`"


@pytest.fixture(scope="module")
def solutions():
    return [solve(load_problem(f)) for f in sorted((ROOT / "problems").glob("*.toml"))]


@pytest.mark.parametrize("lang", LANGS)
def test_committed_book_is_current(solutions, lang):
    book = build_book(solutions, lang)
    assert (REPORTS / f"book-{lang}.html").read_text(encoding="utf-8") == render_html(book), STALE
    tex, files = render_latex(book, "figures")
    assert (REPORTS / f"book-{lang}.tex").read_text(encoding="utf-8") == tex, STALE
    for rel, data in files.items():
        assert (REPORTS / rel).read_bytes() == data, f"{rel}: {STALE}"
    pdf = (REPORTS / f"book-{lang}.pdf").read_bytes()
    recorded = re.search(rb"source ([0-9a-f]{64})", pdf)
    assert recorded and recorded.group(1).decode() == source_digest(tex), f"book-{lang}.pdf: {STALE}"


def test_no_stray_figure_in_reports(solutions):
    wanted = set()
    for lang in LANGS:
        wanted |= set(render_latex(build_book(solutions, lang), "figures")[1])
    present = {f"figures/{p.name}" for p in (REPORTS / "figures").glob("*")}
    assert present == wanted, STALE
