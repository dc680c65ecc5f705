"""Nothing off the page (issue 18), for the solution book: the PDF of the bundled problems and of a
variant of each has no overfull box over 1 pt, no missing glyph and no table set below 8 pt (the
lualatex log says); the HTML at 1000 px and as printed on A4 by Chromium has no element wider than
its column; a one-problem book has no contents page. Pages are written as PNG screenshots
(Chromium) and pdftoppm renderings into the test's folder, one per topic, to be looked at."""

import shutil
import subprocess
from pathlib import Path

import pytest

from pages import PROBLEMS
from solver import load_problem, solve
from solver.errors import SolverError
from solver.grading.variants import NoVariants, make_variant
from solver.report.build import TOPIC_ORDER, build_book
from solver.report.publish import write_html
from solver.report.render_latex import compile_pdf_and_log, log_problems, render_latex
from test_report_html import browser  # noqa: F401 - the shared offline browser


def _book_problems():
    """The bundled problems and the first variant of each (awkward numbers nobody chose)."""
    out = []
    for path in PROBLEMS:
        p = load_problem(path)
        out.append(p)
        try:
            out.append(make_variant(p, 1))
        except (NoVariants, SolverError):
            pass
    return out


@pytest.fixture(scope="module")
def solutions():
    return [solve(p) for p in _book_problems()]


def _tex_tools():
    if shutil.which("lualatex") is None:
        pytest.skip("lualatex is not installed")


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_the_pdf_book_stays_on_the_page(solutions, lang, tmp_path):
    _tex_tools()
    tex, files = render_latex(build_book(solutions, lang, figures=True))
    pdf, log = compile_pdf_and_log(tex, files, runs=1)
    problems = log_problems(log)
    assert not problems, f"{len(problems)}:\n" + "\n".join(problems[:20])
    (tmp_path / f"book-{lang}.pdf").write_bytes(pdf)
    if shutil.which("pdftoppm") and shutil.which("pdftotext"):
        _render_a_page_per_topic(tmp_path / f"book-{lang}.pdf", solutions, lang, tmp_path)


def _render_a_page_per_topic(pdf: Path, solutions, lang, folder: Path):
    """pdftoppm of the first page of each topic's first problem (found by its title)."""
    pages = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True,
                           check=True).stdout.split("\f")
    for topic in TOPIC_ORDER:
        title = next(s.problem.title[lang] for s in solutions if s.problem.topic == topic)
        number = next(i for i, page in enumerate(pages, 1) if title[:30] in " ".join(page.split()))
        out = folder / f"pdf-{lang}-{topic}"
        subprocess.run(["pdftoppm", "-png", "-r", "60", "-f", str(number), "-l", str(number), str(pdf), str(out)],
                       check=True)
        assert any(p.stat().st_size > 5000 for p in folder.glob(f"pdf-{lang}-{topic}*.png"))


def test_a_one_problem_pdf_has_no_contents_page(tmp_path):
    _tex_tools()
    if shutil.which("pdftotext") is None:
        pytest.skip("pdftotext is not installed")
    p = load_problem(PROBLEMS[0].parent / "lambert-abc.toml")
    tex, files = render_latex(build_book([solve(p)], "vi", figures=False))
    assert r"\tableofcontents" not in tex
    pdf, _ = compile_pdf_and_log(tex, files, runs=1)
    (tmp_path / "one.pdf").write_bytes(pdf)
    first = subprocess.run(["pdftotext", "-f", "1", "-l", "1", str(tmp_path / "one.pdf"), "-"],
                           capture_output=True, text=True, check=True).stdout
    assert "Tô bóng Lambert cho tam giác ABC" in first and "Đề bài" in first and "Mục lục" not in first
    # a book of several problems keeps its contents
    two = render_latex(build_book([solve(p), solve(load_problem(PROBLEMS[0]))], "vi", figures=False))[0]
    assert r"\tableofcontents" in two


# Every element inside an article ends inside the article's column (MathML never wraps by itself).
OVERFLOW = """() => { const out = [];
  for (const art of document.querySelectorAll('article')) {
    const box = art.getBoundingClientRect();
    for (const el of art.querySelectorAll('*')) {
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.right > box.right + 1)
        out.push(art.id + ': ' + el.tagName + ' ' + Math.round(r.right - box.right) + ' px: '
                 + (el.textContent || '').slice(0, 60)); } }
  return out; }"""
A4_CONTENT_PX = 673      # 210 mm − 2 × 16 mm of margin (the print stylesheet's @page) at 96 px an inch


@pytest.mark.parametrize("lang", ["vi"])       # the longer words; the PDF test covers both languages
def test_the_html_book_fits_its_column_on_screen_and_on_a4(browser, solutions, lang, tmp_path):
    path = write_html(solutions, lang, tmp_path / f"book-{lang}.html")
    page = browser.new_page(viewport={"width": 1000, "height": 1400})
    page.set_default_timeout(300_000)           # a book of 90 problems of MathML on a shared machine
    page.route("**/*", lambda r: r.continue_() if r.request.url == path.resolve().as_uri() else r.abort())
    page.goto(path.resolve().as_uri(), wait_until="load", timeout=300_000)     # 90 problems of MathML
    for media, width in (("screen", 1000), ("print", A4_CONTENT_PX)):
        page.set_viewport_size({"width": width, "height": 1400})
        page.emulate_media(media=media)
        bad = page.evaluate(OVERFLOW)
        assert not bad, f"{media} at {width} px: {len(bad)} elements, e.g.\n" + "\n".join(bad[:12])
        if media == "print":
            page.pdf(path=str(tmp_path / f"chromium-{lang}.pdf"), format="A4")
            assert (tmp_path / f"chromium-{lang}.pdf").stat().st_size > 100_000
        else:
            for topic in TOPIC_ORDER:
                first = next(s.problem.id for s in solutions if s.problem.topic == topic and "@" in s.problem.id)
                shot = tmp_path / f"html-{lang}-{topic}.png"
                page.locator(f"article[id='{first}']").screenshot(path=str(shot))
                assert shot.stat().st_size > 5000
    page.close()
