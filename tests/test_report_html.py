"""The HTML solution book in a real browser: Debian's Chromium driven by Playwright, offline.

Every request other than the book itself is aborted and recorded; the page must load with no
console error and no request attempted, every <math> element must have a rendered box, every
image must decode, and a screenshot of one solution per topic is written to the test's folder."""

import os
import shutil
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.problem import parse_problem
from solver.report.build import TOPIC_ORDER
from solver.report.publish import write_html

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"]
HOSTILE = r"<script>alert(1)</script> & \input{../../secret} \write18{touch x} $ % # _ { } ~ ^ \ "


def _browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        sync_playwright = None
    if sync_playwright is None or not Path(CHROMIUM).exists():
        if os.environ.get("CI"):
            pytest.fail("CI needs playwright and Debian's chromium for the browser tests")
        pytest.skip("playwright or chromium is not installed")
    return sync_playwright


@pytest.fixture(scope="module")
def browser():
    sync_playwright = _browser()
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield b
        b.close()


def _open(browser, path: Path):
    """The page with every request but the file itself aborted; console errors and requests kept."""
    page = browser.new_page(viewport={"width": 1000, "height": 1400})
    seen = {"requests": [], "errors": [], "dialogs": []}
    url = path.resolve().as_uri()

    def route(r):
        if r.request.url == url:
            r.continue_()
        else:
            seen["requests"].append(r.request.url)
            r.abort()
    page.route("**/*", route)
    page.on("console", lambda m: m.type == "error" and seen["errors"].append(m.text))
    page.on("pageerror", lambda e: seen["errors"].append(str(e)))
    page.on("dialog", lambda d: (seen["dialogs"].append(d.message), d.dismiss()))
    page.goto(url, wait_until="load")
    return page, seen


MATH_BOXES = """() => Array.from(document.querySelectorAll('math')).filter(m => {
    const r = m.getBoundingClientRect(); return !(r.width > 0 && r.height > 0); }).length"""
IMAGES = """async () => {
    const hrefs = Array.from(document.querySelectorAll('svg image')).map(i => i.getAttribute('href'));
    const bad = [];
    for (const h of hrefs) { const im = new Image(); im.src = h;
        try { await im.decode(); if (!im.naturalWidth) bad.push(h.slice(0, 40)); } catch (e) { bad.push(h.slice(0, 40)); } }
    return {count: hrefs.length, bad: bad, imgs: Array.from(document.images).filter(i => !i.complete || !i.naturalWidth).length};
}"""


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_the_book_of_every_bundled_problem_renders_offline(browser, lang, tmp_path):
    solutions = [solve(load_problem(f)) for f in sorted((ROOT / "problems").glob("*.toml"))]
    path = write_html(solutions, lang, tmp_path / f"book-{lang}.html")
    page, seen = _open(browser, path)
    assert page.evaluate("document.documentElement.lang") == lang
    assert seen["errors"] == [] and seen["requests"] == []
    n_math = page.evaluate("document.querySelectorAll('math').length")
    assert n_math > 1000
    assert page.evaluate(MATH_BOXES) == 0, "a <math> element has no rendered box"
    images = page.evaluate(IMAGES)
    assert images["bad"] == [] and images["imgs"] == 0
    assert images["count"] >= 30                          # a figure for every problem with a picture
    toc = page.evaluate("Array.from(document.querySelectorAll('nav a')).map(a => a.getAttribute('href'))")
    assert len(toc) == len(solutions) and all(page.query_selector(h) for h in toc)
    shots = tmp_path / "screenshots"
    shots.mkdir()
    for topic in TOPIC_ORDER:
        first = next(s.problem.id for s in solutions if s.problem.topic == topic)
        page.locator(f"article[id='{first}']").screenshot(path=str(shots / f"{lang}-{topic}.png"))
        assert (shots / f"{lang}-{topic}.png").stat().st_size > 5000
    page.close()


def test_text_from_a_problem_file_is_shown_not_run(browser, tmp_path):
    text = (ROOT / "problems" / "lambert-abc.toml").read_text()
    title = HOSTILE.replace("\\", "\\\\").replace('"', '\\"')
    text = text.replace('title = { vi = "Tô bóng Lambert cho tam giác ABC", en = "Lambert shading of triangle ABC" }',
                        f'title = {{ vi = "{title}", en = "{title}" }}')
    p = parse_problem(text)
    assert p.title["vi"] == HOSTILE
    path = write_html([solve(p)], "vi", tmp_path / "hostile.html")
    page, seen = _open(browser, path)
    assert seen["dialogs"] == [] and seen["errors"] == [] and seen["requests"] == []
    assert page.evaluate("document.querySelectorAll('script').length") == 0
    heading = page.evaluate("document.querySelector('article h2').textContent")
    assert heading == HOSTILE
    assert not (tmp_path / "x").exists()
    page.close()
