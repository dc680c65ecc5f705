"""Vietnamese class pages with nothing of the program in them (issue 18): the word list of the book
(``solver/report/words/vi_words.txt``, ``tests/test_book_words.py``) read over what a class gets —
every feedback cell of graded.csv, the report and every sheet (HTML text; the PDF text of the report
and a sheet through pdftotext) for a class wrong on every part of every bundled problem
(``tests/wrong_class.py``), and the papers and the key of an exam (HTML, and one paper and the key
as PDF). What a person writes (answers, ids, names) and the names the teacher types (a file, a
column, a command, set in a code font) are not words of the page."""

import csv
import html
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import wrong_class
from pages import problem_names, unknown_words
from solver import load_problem

ROOT = Path(__file__).resolve().parent.parent
HAS_TEX = shutil.which("lualatex") is not None and shutil.which("pdftotext") is not None
# a symbol set in the math font comes out of pdftotext as Mathematical Alphanumeric Symbols (𝑘𝑑, 𝑁𝑥)
_MATH_LETTERS = re.compile(r"[\U0001D400-\U0001D7FF]+")


def _names(*folders) -> frozenset:
    names = set()
    for folder in folders:
        for p in sorted(Path(folder).glob("*.toml")):
            names |= set(problem_names(load_problem(p)))
    return frozenset(names)


def visible_text(page: str) -> str:
    """An HTML page's words: not its style, a name in a code font, an answer or id as written."""
    page = re.sub(r"(?s)<(style|script|code)\b.*?</\1>", " ", page)
    page = re.sub(r'(?s)<span class="written">.*?</span>|<td class="(student|name)">.*?</td>', " ", page)
    return html.unescape(re.sub(r"<[^>]+>", " ", page))


_IDS = re.compile(r"\b(" + "|".join(sorted((re.escape(p.stem) for p in (ROOT / "problems").glob("*.toml")),
                                             key=len, reverse=True)) + r")(@\d+)?")


_FILES = re.compile(r"[\w.-]+\.csv\b|cgsolve grade --overrides|\breview\b")   # the code font's names


def pdf_text(path: Path) -> str:
    """A PDF's words: not its math symbols, not the problem ids (a code font, as in the HTML)."""
    out = subprocess.run(["pdftotext", "-enc", "UTF-8", str(path), "-"], capture_output=True, text=True, check=True)
    return _FILES.sub(" ", _IDS.sub(" ", _MATH_LETTERS.sub(" ", out.stdout)))


def _unknown(texts, names) -> dict:
    bad = {}
    for where, text in texts:
        for word in unknown_words(text, names):
            at = text.find(word)
            bad.setdefault(word, f"{where}: …{' '.join(text[max(0, at - 60):at + 40].split())}…")
    return bad


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)),
                          capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def wrong_report(tmp_path_factory):
    folder = tmp_path_factory.mktemp("wrong-vi")
    answers = wrong_class.write(folder / "answers.csv")
    extra = ["--report-format", "pdf"] if HAS_TEX else []
    r = run_cli("grade", str(answers), "--problems", str(ROOT / "problems"), "-o", str(folder / "graded.csv"),
                "--report", str(folder / "report"), "--jobs", "1", "--lang", "vi", *extra)
    assert r.returncode == 0, r.stderr
    return folder


def test_every_vietnamese_feedback_cell_has_only_the_lists_words(wrong_report):
    names = _names(ROOT / "problems")
    with open(wrong_report / "graded.csv", encoding="utf-8-sig", newline="") as f:
        rows = list(csv.DictReader(f))
    bad = _unknown(((f"{r['problem']} {r['part']}", r["feedback"] + " " + r["review"]) for r in rows), names)
    assert not bad, f"{len(bad)} words: " + "\n".join(f"{w!r} in {ex}" for w, ex in list(bad.items())[:20])


def test_the_report_and_every_sheet_have_only_the_lists_words(wrong_report):
    names = _names(ROOT / "problems") | {"Sinh", "viên"}
    report = wrong_report / "report"
    pages = [report / "index.html", *sorted((report / "students").glob("*.html"))]
    texts = [(p.name, visible_text(p.read_text(encoding="utf-8"))) for p in pages]
    if HAS_TEX:      # SV02's answers are 0, (0; 0; 0) and "?": what pdftotext reads of its sheet is the program's
        texts += [("index.pdf", pdf_text(report / "index.pdf")), ("SV02.pdf", pdf_text(report / "students" / "SV02.pdf"))]
    bad = _unknown(texts, names)
    assert not bad, f"{len(bad)} words: " + "\n".join(f"{w!r} in {ex}" for w, ex in list(bad.items())[:20])
    # the program's names the teacher types are there, in a code font, not as words of the page
    index = (report / "index.html").read_text(encoding="utf-8")
    assert "<code>graded.csv</code>" in index or "review" not in visible_text(index)


def test_the_review_note_quotes_the_program_only_in_a_code_font():
    from solver.classroom.report import WORDS, _t
    from solver.report.document import Code
    parts = _t(WORDS["review_note"]["vi"])
    assert [p.text for p in parts if isinstance(p, Code)] == ["review", "graded.csv", "cgsolve grade --overrides"]
    assert not unknown_words(" ".join(p.text for p in parts if not isinstance(p, Code)))


@pytest.fixture(scope="module")
def exam(tmp_path_factory):
    import class40
    folder = tmp_path_factory.mktemp("exam") / "exam"
    class40.make_exam(folder, pdf=HAS_TEX, n=3)
    return folder


def test_the_papers_and_the_key_have_only_the_lists_words(exam):
    names = _names(ROOT / "problems", exam / "problems")
    pages = [exam / "key.html", *sorted((exam / "papers").glob("*.html"))]
    texts = [(p.name, visible_text(p.read_text(encoding="utf-8"))) for p in pages]
    if HAS_TEX:
        texts += [("key.pdf", pdf_text(exam / "key.pdf")), ("paper.pdf", pdf_text(sorted((exam / "papers").glob("*.pdf"))[0]))]
    roster = {w for line in (exam.parent / "exam-roster.csv").read_text(encoding="utf-8").splitlines()[1:]
              for w in line.split(",")[1].split()}
    bad = _unknown(texts, names | roster)
    assert not bad, f"{len(bad)} words: " + "\n".join(f"{w!r} in {ex}" for w, ex in list(bad.items())[:20])
    assert "<code>lambert-abc@" in (exam / "key.html").read_text(encoding="utf-8")   # the id answers.csv writes
