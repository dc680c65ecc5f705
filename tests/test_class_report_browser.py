"""The class report in a real browser (Debian's Chromium driven by Playwright, offline, as the
solution book's test) and as a PDF built by lualatex: hostile student ids and answers shown
literally, the histogram decoded, every formula with a box."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from test_class_report import (HOSTILE_PATH, HOSTILE_SCRIPT, HOSTILE_TEX, PROBLEMS, write_class)  # noqa: E402

from solver.cli import main  # noqa: E402
from test_report_html import MATH_BOXES, _open, browser  # noqa: E402,F401 - the shared offline browser

HOSTILE_ANSWER = r"<img src=x onerror=alert(2)> \input{/etc/passwd}"


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class-browser")
    src = write_class(tmp / "answers.csv")
    with src.open("a", newline="", encoding="utf-8") as fh:       # a hostile wrong answer (partly read: wrong)
        import csv
        csv.writer(fh).writerow([HOSTILE_SCRIPT, "lambert-abc", "N", HOSTILE_ANSWER])
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp / "g.csv"), "--lang", "en",
                 "--report", str(tmp / "rep")]) == 0
    return tmp / "rep" / "index.html"


def test_the_class_report_renders_offline_and_shows_hostile_text_literally(browser, report):
    page, seen = _open(browser, report)
    assert seen == {"requests": [], "errors": [], "dialogs": []}
    images = page.evaluate("""async () => {
        const out = [];
        for (const im of Array.from(document.images)) {
            try { await im.decode(); } catch (e) { out.push('undecodable'); continue; }
            const r = im.getBoundingClientRect();
            out.push(im.naturalWidth > 0 && r.width > 0 && r.height > 0 ? 'ok' : 'no box'); }
        return out; }""")
    assert images == ["ok"]                                            # the histogram
    unboxed = page.evaluate(MATH_BOXES)
    assert page.locator("math").count() >= 1 and unboxed == 0
    text = page.inner_text("body")
    for hostile in (HOSTILE_SCRIPT, HOSTILE_TEX, HOSTILE_PATH, HOSTILE_ANSWER):
        assert hostile in text
    assert page.locator("script").count() == 0
    page.close()


def test_the_class_report_pdf_prints_the_numbers_and_hostile_names(tmp_path):
    if shutil.which("lualatex") is None or shutil.which("pdftotext") is None:
        pytest.skip("lualatex or pdftotext is not installed")
    src = write_class(tmp_path / "answers.csv")
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"), "--lang", "vi",
                 "--report", str(tmp_path / "rep"), "--report-format", "pdf"]) == 0
    assert (tmp_path / "rep" / "index.html").exists()
    text = subprocess.run(["pdftotext", "-layout", str(tmp_path / "rep" / "index.pdf"), "-"],
                          capture_output=True, text=True, check=True).stdout
    # the hand values of test_class_report: mean 1,52, SD √1,252 ≈ 1,12, α ≈ 0,464, discrimination 0,120
    for number in ("1,52", "1,12", "0,464", "0,120"):
        assert number in text
    for hostile in (HOSTILE_SCRIPT, HOSTILE_TEX, HOSTILE_PATH):
        assert hostile in text
    assert not list(tmp_path.rglob("x")) and sorted(p.name for p in (tmp_path / "rep").iterdir()) == [
        ".cgsolve-report", "gradebook.csv", "index.html", "index.pdf", "stats.csv", "students"]
    sheets = sorted(p.suffix for p in (tmp_path / "rep" / "students").iterdir())
    assert sheets == [".html"] * 5 + [".pdf"] * 5          # a PDF sheet beside each HTML one
