"""What a person reads after grading has the lecture's symbols, not the program's (issue 18): a
class that gets every part of every bundled problem wrong, in every way the grader names
(``tests/wrong_class.py``), is graded with its report and sheets; no feedback cell of graded.csv,
no sheet and no report says ``n_M``, ``N_Q`` or ``I_A`` with an underscore. In plain text (a CSV
cell) a point's index is said as the lecture says it, "pháp tuyến tại P": N_P is "N tại P"; in
HTML and PDF the part's name is set with its subscript (n̂ with M below)."""

import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import wrong_class
from solver.grading.grade import Grader
from solver.grading.misconceptions import MISTAKES
from solver.report.mathtext import plain_symbols

ROOT = Path(__file__).resolve().parent.parent


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)),
                          capture_output=True, text=True, timeout=600)
UNDERSCORED = re.compile(r"[A-Za-zθ]\u0302?_[{A-Za-z0-9]")


def test_plain_symbols_say_the_index_as_the_lecture_does():
    # by hand, from the slides' wording "vectơ pháp tuyến tại P và Q" and their subscripts
    assert plain_symbols("N_P, N_Q", "vi") == "N tại P, N tại Q"
    assert plain_symbols("n̂_M (N_M normalized)", "en") == "n̂ at M (N at M normalized)"
    assert plain_symbols("cos θ_1 + I_a k_a + k_d", "vi") == "cos θ₁ + Iₐ kₐ + kd"
    assert plain_symbols("N_ABCD", "vi") == "N của ABCD" and plain_symbols("I_Gouraud", "en") == "I (Gouraud)"
    assert plain_symbols("V·N = 14, x=1", "vi") == "V·N = 14, x=1"          # nothing else is touched


def test_no_named_wrong_rule_says_a_symbol_with_an_underscore():
    for topic, rules in MISTAKES.items():
        for m in rules:
            for lang in ("vi", "en"):
                for part in ("", *[p for p, *_ in m.per_part]):
                    assert not UNDERSCORED.search(m.text(lang, part)), (topic, m.name, m.text(lang, part))


@pytest.fixture(scope="module", params=["vi", "en"])
def graded(request, tmp_path_factory):
    lang = request.param
    folder = tmp_path_factory.mktemp(f"wrong-{lang}")
    answers = wrong_class.write(folder / "answers.csv")
    r = run_cli("grade", str(answers), "--problems", str(ROOT / "problems"), "-o", str(folder / "graded.csv"),
                "--report", str(folder / "report"), "--jobs", "1", "--lang", lang)
    assert r.returncode == 0, r.stderr
    with open(folder / "graded.csv", encoding="utf-8-sig", newline="") as f:
        return lang, list(csv.DictReader(f)), folder / "report"


def test_every_feedback_cell_uses_the_lectures_symbols(graded):
    lang, rows, _ = graded
    assert len(rows) > 3000 and {r["verdict"] for r in rows} >= {"incorrect", "partial", "missing", "invalid"}
    # the class reaches the sentences that name parts: error carried forward and the named rules
    assert sum("tính tiếp từ lỗi trước" in r["feedback"] or "error carried forward" in r["feedback"] for r in rows) > 50
    bad = [(r["problem"], r["part"], field, r[field]) for r in rows for field in ("feedback", "expected", "review")
           if UNDERSCORED.search(r[field])]
    assert not bad, f"{len(bad)} cells, e.g. {bad[:5]}"
    said = "N tại P" if lang == "vi" else "N at P"
    assert any(said in r["feedback"] for r in rows if r["problem"].startswith("phong"))


def _visible_text(html: str) -> str:
    html = re.sub(r"(?s)<(style|script|code)\b.*?</\1>", " ", html)
    return re.sub(r"<[^>]+>", " ", html)


def test_no_sheet_or_report_page_shows_an_underscore(graded):
    _, _, report = graded
    pages = [report / "index.html", *sorted((report / "students").glob("*.html"))]
    assert len(pages) == 1 + len(wrong_class.STUDENTS)
    bad = []
    for page in pages:
        text = _visible_text(page.read_text(encoding="utf-8"))
        bad += [(page.name, text[max(0, m.start() - 30):m.end() + 20]) for m in UNDERSCORED.finditer(text)]
    assert not bad, bad[:10]


def test_the_unit_normal_is_named_with_its_hat_on_pages():
    from solver import load_problem
    g = Grader("vi")
    p = load_problem(ROOT / "problems" / "phong-quad.toml")
    assert g.part_name(p, "n_M") == "n̂_M (N_M chuẩn hoá)"
    from solver.report.render_html import prose as html
    from solver.report.render_latex import prose as tex
    assert html(g.part_name(p, "n_M")).startswith("<i>n̂</i><sub>M</sub>")
    assert tex(g.part_name(p, "n_M")).startswith(r"$\hat{n}_{M}$")
