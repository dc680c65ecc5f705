"""Issue 18's class pages and issue 20's key, on a 40-student exam of variants (tests/class40.py:
lambert-abc, backface-pyramid-p555, zbuffer-two-rectangles and depthsort-slides-scene, every
student their own variant, answered from the key with some answers wrong), run as a teacher
runs it: ``exam``, then ``grade --report`` (``--report-format pdf`` when lualatex exists).

What a teacher hands out as it is: the key's table of every student's boxes and one worked
solution per distinct variant; sheets of at most 4 pages; a report whose flags and mistakes one
can act on; a summary per exercise on the terminal; no overfull box over 1 pt in any TeX log, no
text below 8 pt (math's sub- and superscripts aside), nothing past the right edge of an A4 page
in Chromium. Screenshots of a paper, the key, the report and a sheet (Chromium, and the PDFs'
first pages by pdftoppm) are written to $CGSOLVE_SCREENSHOTS, or to the test's temporary folder.

Slow (about three minutes on a quiet 2-core machine, most of it lualatex): one module-scoped run.
"""

from __future__ import annotations

import contextlib
import csv
import io
import os
import re
import shutil
import statistics
import subprocess
from collections import Counter, defaultdict
from pathlib import Path
from types import SimpleNamespace

import pytest
from lxml import html as lxml_html

import class40
from solver.cli import main
from solver.grading.batch import ProblemSet
from test_report_html import browser  # noqa: F401 - the shared offline browser

TEX = all(shutil.which(t) for t in ("lualatex", "pdftotext", "pdftoppm"))
SHEET_PAGES = 4
A4_CONTENT_PX = round((210 - 2 * 16) / 25.4 * 96)     # the templates' @page margins: 16 mm left and right
NBSP = "\u00a0"


def _rows(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_bytes().decode("utf-8-sig"))))


@pytest.fixture(scope="module")
def cycle(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class40")
    logs = tmp / "logs"
    logs.mkdir()
    out = io.StringIO()
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CGSOLVE_TEX_LOGS", str(logs))          # every lualatex run leaves its log there
        exam = class40.make_exam(tmp / "exam", pdf=TEX)
        (tmp / "filled.csv").write_text(class40.answers_text(exam), encoding="utf-8")
        args = ["grade", str(tmp / "filled.csv"), "--problems", str(tmp / "exam" / "problems"),
                "-o", str(tmp / "graded.csv"), "--report", str(tmp / "report")]
        with contextlib.redirect_stdout(out):
            code = main(args + (["--report-format", "pdf"] if TEX else []))
    assert code == 0
    shots = Path(os.environ.get("CGSOLVE_SCREENSHOTS") or tmp / "screenshots")
    shots.mkdir(parents=True, exist_ok=True)
    return SimpleNamespace(tmp=tmp, exam=exam, logs=logs, stdout=out.getvalue(), shots=shots,
                           graded=_rows(tmp / "graded.csv"), key=tmp / "exam" / "key.html",
                           report=tmp / "report" / "index.html", sheets=tmp / "report" / "students")


def _page(path: Path):
    return lxml_html.fromstring(path.read_bytes())


def _totals(graded) -> dict[str, float]:
    out: dict[str, float] = defaultdict(float)
    for r in graded:
        out[r["student"]] += float(r["score"])
    return out


def _pdf_pages(path: Path) -> int:
    from pypdf import PdfReader
    return len(PdfReader(path).pages)


# --- answers.csv and the terminal -------------------------------------------------------------------

def test_answers_csv_carries_the_rosters_names(cycle):
    roster = {r["student"]: r["name"] for r in _rows(cycle.tmp / "exam-roster.csv")}
    rows = _rows(cycle.tmp / "exam" / "answers.csv")
    assert list(rows[0]) == ["student", "name", "problem", "part", "answer"]
    assert {(r["student"], r["name"]) for r in rows} == set(roster.items()) and len(roster) == 40
    sheet = (cycle.sheets / "SV02.html").read_text(encoding="utf-8")     # the name reaches the sheets
    assert roster["SV02"] in sheet


def test_grade_prints_a_line_per_student_and_per_exercise(cycle):
    lines = cycle.stdout.splitlines()
    assert len(lines) == 1 + 40 + 1 + 1 + 4                   # not one per variant and part (2,123 before)
    head = lines.index("problem,answers,score,max_score,correct,partial,incorrect,invalid,missing,error")
    by_exercise = {line.split(",")[0]: line.split(",") for line in lines[head + 1:]}
    assert list(by_exercise) == [p.stem for p in class40.PROBLEMS]
    for exercise, cells in by_exercise.items():             # the same counts as graded.csv's rows
        mine = [r for r in cycle.graded if r["problem"].split("@")[0] == exercise]
        verdicts = Counter(r["verdict"] for r in mine)
        assert int(cells[1]) == len(mine)
        assert [int(c) for c in cells[4:]] == [verdicts[v] for v in
                                               ("correct", "partial", "incorrect", "invalid", "missing", "error")]


# --- the key ----------------------------------------------------------------------------------------------

def _boxes(page) -> dict[int, dict[str, list[str]]]:
    """Problem number → student → (seed, the answer of each box), from the key's tables of boxes."""
    out: dict[int, dict[str, list[str]]] = defaultdict(dict)
    for table in page.find_class("boxes"):
        k = int(re.search(r"\d+", table.find("caption").text_content()).group())
        for tr in table.find("tbody"):
            cells = [td.text_content() for td in tr.findall("td")]
            row = out[k].setdefault(cells[0], [cells[2]])
            row += [c for c in cells[3:] if c]
    return out


def test_the_key_lists_every_students_boxes_then_one_solution_per_distinct_variant(cycle):
    page = _page(cycle.key)
    rows = _rows(cycle.tmp / "exam" / "answers.csv")
    problems = ProblemSet(cycle.tmp / "exam" / "problems")
    entries = {vid: entry for entry in page.find_class("key-entry") for vid in entry.get("data-variants").split()}
    boxes = _boxes(page)
    for k, original in enumerate(class40.PROBLEMS, 1):
        asked = defaultdict(list)
        for r in rows:
            if r["problem"].split("@")[0] == original.stem:
                asked[(r["student"], r["problem"])].append(r["part"])
        assert list(boxes[k]) == [s.id for s in cycle.exam.students]        # every student, in roster order
        for (student, vid), parts in asked.items():
            seed, *answers = boxes[k][student]
            assert seed == vid.split("@")[1] and len(answers) == len(parts)
            # the same answers as the worked solution's table of expected answers for that variant
            expected = [tr.findall("td")[2].text_content() for tr in entries[vid].find("table").find("tbody")]
            assert answers == expected
        # one worked solution per distinct variant: seeds that moved the numbers alike share one
        used = {vid for _, vid in asked}
        distinct = {repr(problems.get(vid).given) for vid in used}
        solved = {id(entries[vid]) for vid in used}
        assert len(solved) == len(distinct) < len(used) + (len(distinct) == len(used))
    assert len(page.findall(".//article")) == len(page.find_class("key-entry"))


@pytest.mark.skipif(not TEX, reason="lualatex or poppler is not installed")
def test_the_keys_pdf_is_a_solution_per_distinct_variant_long(cycle):
    solutions = len(_page(cycle.key).find_class("key-entry"))
    pages = _pdf_pages(cycle.tmp / "exam" / "key.pdf")
    print(f"key.pdf: {pages} pages, {solutions} worked solutions for {len(cycle.exam.variants)} variants")
    # 16 pages of boxes (40 rows, four boxes a table) and at most 2 pages a worked solution in the
    # book's compact form, one after another (228 pages for 129 solutions; 425 with a page per
    # variant and its answers twice, 561 with a solution per student and problem)
    assert pages <= 20 + 2 * solutions < 425


# --- the sheets ---------------------------------------------------------------------------------------

def test_a_sheet_shows_steps_only_for_the_problems_not_fully_right(cycle):
    wrong = defaultdict(set)
    for r in cycle.graded:
        if float(r["score"]) < float(r["max_score"]):
            wrong[r["student"]].add(r["problem"])
    for s in cycle.exam.students:
        sheet = _page(cycle.sheets / f"{s.id}.html")
        steps = [sec for sec in sheet.iter("section") if "Các bước của lời giải" in (sec.findtext("h3") or "")]
        assert len(steps) == len(wrong[s.id]), s.id
    assert not wrong["SV01"] and wrong["SV03"]               # student 0 is right everywhere, student 2 is not


@pytest.mark.skipif(not TEX, reason="lualatex or poppler is not installed")
def test_every_pdf_sheet_is_at_most_four_pages(cycle):
    pages = {p.stem: _pdf_pages(p) for p in sorted(cycle.sheets.glob("*.pdf"))}
    print("pages per sheet:", sorted(Counter(pages.values()).items()))
    assert len(pages) == 40 and max(pages.values()) <= SHEET_PAGES, pages


# --- the report -------------------------------------------------------------------------------------

def _table_after(page, heading: str, head: str) -> list[list[str]]:
    p = next(p for p in page.iter("p") if p.text_content() == heading)
    node = p.getnext()
    while node is not None and node.tag == "table":
        if head in node.find("thead").text_content():
            return [[td.text_content() for td in tr.findall("td")] for tr in node.find("tbody")]
        node = node.getnext()
    raise AssertionError(f"no table {head!r} after {heading!r}")


def test_the_report_says_what_a_teacher_can_act_on(cycle):
    page = _page(cycle.report)
    text = page.text_content()
    totals = list(_totals(cycle.graded).values())
    for value in (statistics.fmean(totals), statistics.median(totals)):       # scores to 2 decimals
        assert f"{value:.2f}".replace(".", ",") in text
    flagged = next(s for s in page.iter("section") if s.findtext("h2") == "Các câu cần xem lại")
    rows = flagged.find(".//table").find("tbody").findall("tr")
    assert 1 <= len(rows) <= 10
    assert all(" < " in tr.findall("td")[2].text_content() for tr in rows)      # each with its reason
    legend = next(t for t in page.iter("table") if "Tệp đề (mã)" in t.find("thead").text_content())
    labels = [[td.text_content() for td in tr.findall("td")] for tr in legend.find("tbody")]
    assert [row[0] for row in labels] == [f"Bài{NBSP}{k}" for k in range(1, 5)]      # never broken in two
    assert all(row[2].endswith("số liệu riêng)") and "…" not in row[2] for row in labels)   # titles whole
    # the mistakes of each student's own variant, grouped: 8 students turned every sign of V and of N
    # of face AED (students 2, 6, … 38 but 18 and 38, who left problem 2 blank)
    v = _table_after(page, f"Bài{NBSP}2 — V của mặt AED", "Lỗi")
    assert v[0][:2] == ["mọi thành phần đều sai dấu", "8"]
    n = _table_after(page, f"Bài{NBSP}2 — N của mặt AED", "Lỗi")
    assert n[0][:2] == ["véc tơ pháp tuyến hướng ngược lại", "8"]


@pytest.mark.skipif(not TEX, reason="lualatex or poppler is not installed")
def test_the_reports_pdf_opens_on_the_overview(cycle):
    first = subprocess.run(["pdftotext", "-f", "1", "-l", "1", str(cycle.report.with_suffix(".pdf")), "-"],
                           capture_output=True, text=True, check=True).stdout
    assert "Tổng quan" in first and "Mục lục" not in first and "Trung bình" in first


# --- nothing off the page ------------------------------------------------------------------------

_OVERFULL = re.compile(r"^Overfull \\[hv]box \((\d+(?:\.\d+)?)pt too (?:wide|high)\)(.*)$", re.M)


@pytest.mark.skipif(not TEX, reason="lualatex or poppler is not installed")
def test_no_tex_run_has_an_overfull_box_over_1pt(cycle):
    logs = sorted(cycle.logs.glob("*.log"))
    assert len(logs) >= 4                   # papers, the key, the sheets and the report
    over = [(log.name, float(m[1]), m[2].strip()) for log in logs
            for m in _OVERFULL.finditer(log.read_text(encoding="utf-8", errors="replace")) if float(m[1]) > 1.0]
    assert over == []


def smallest_text(pdf: Path, pages: int | None = None) -> tuple[float, int, str]:
    """(size in pt, page, text) of the smallest text of ``pdf`` as printed (the text matrix and the
    page's transformation applied), math's sub- and superscripts aside."""
    from pypdf import PdfReader
    found = [(1000.0, 0, "")]
    for number, page in enumerate(PdfReader(pdf).pages[:pages], 1):
        def visit(text, cm, tm, font, size, number=number):
            if not text.strip() or font is None or "Math" in str(font.get("/BaseFont")):
                return
            a, b = tm[0] * cm[0] + tm[1] * cm[2], tm[0] * cm[1] + tm[1] * cm[3]
            c, d = tm[2] * cm[0] + tm[3] * cm[2], tm[2] * cm[1] + tm[3] * cm[3]
            found.append((abs(a * d - b * c) ** 0.5 * size, number, text.strip()[:30]))
        page.extract_text(visitor_text=visit)
    return min(found)


@pytest.mark.skipif(not TEX, reason="lualatex or poppler is not installed")
def test_no_text_is_set_below_8pt(cycle):
    longest = max(cycle.sheets.glob("*.pdf"), key=_pdf_pages)
    for pdf, pages in ((cycle.tmp / "exam" / "key.pdf", 24), (cycle.report.with_suffix(".pdf"), None),
                       (longest, None), (cycle.tmp / "exam" / "papers" / "SV01.pdf", None)):
        size, page, text = smallest_text(pdf, pages)
        assert size >= 8.0 - 1e-6, (pdf.name, page, text, size)
        subprocess.run(["pdftoppm", "-r", "80", "-png", "-f", "1", "-l", "1", str(pdf),
                        str(cycle.shots / f"pdf-{pdf.parent.name}-{pdf.stem}")], check=True)


CLIPPED = """(width) => Array.from(document.querySelectorAll('body *')).filter(e => {
    const r = e.getBoundingClientRect();
    return r.width > 0 && (r.right > width + 1 || r.left < -1); }).map(e => e.tagName + ' ' + e.className
    + ' ' + Math.round(e.getBoundingClientRect().right)).slice(0, 8)"""


def _open_printed(browser, path: Path):  # noqa: F811 - the fixture
    """The page at A4's width with every request but the file itself aborted (as test_report_html's
    _open); the key is large (a hundred worked solutions with their figures): loading may take long."""
    page = browser.new_page(viewport={"width": A4_CONTENT_PX, "height": 1100})
    page.set_default_timeout(180_000)
    seen = {"requests": [], "errors": []}
    url = path.resolve().as_uri()

    def route(r):
        if r.request.url == url:
            r.continue_()
        else:
            seen["requests"].append(r.request.url)
            r.abort()
    page.route("**/*", route)
    page.on("pageerror", lambda e: seen["errors"].append(str(e)))
    page.goto(url, wait_until="load")
    return page, seen


def test_printed_on_a4_nothing_is_clipped(browser, cycle):  # noqa: F811 - the fixture
    pages = {"paper": cycle.tmp / "exam" / "papers" / "SV03.html", "key": cycle.key,
             "report": cycle.report, "sheet": cycle.sheets / "SV03.html"}
    for name, path in pages.items():
        page, seen = _open_printed(browser, path)
        assert seen == {"requests": [], "errors": []}
        page.emulate_media(media="print")
        clipped = page.evaluate(CLIPPED, A4_CONTENT_PX)
        page.screenshot(path=str(cycle.shots / f"chromium-{name}.png"), full_page=name != "key",
                        clip=None if name != "key" else {"x": 0, "y": 0, "width": A4_CONTENT_PX, "height": 2400})
        page.close()
        assert clipped == [], (name, clipped)


@pytest.mark.skipif(not TEX, reason="lualatex or poppler is not installed")
def test_a_paper_all_wrong_or_all_blank_still_gets_a_sheet_of_at_most_four_pages(cycle, tmp_path):
    """Every box of SV01's paper unreadable, of SV02's left blank, of SV03's 0: the whole worked
    solution of four problems is 8 pages; the sheet keeps, problem by problem (the most steps
    first), only the steps of its first wrong part, then none, saying where the rest is."""
    rows = [r for r in _rows(cycle.tmp / "filled.csv") if r["student"] in ("SV01", "SV02", "SV03")]
    wrong = {"SV01": "(1; 2", "SV02": "", "SV03": "0"}
    src = tmp_path / "all-wrong.csv"
    with src.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "name", "problem", "part", "answer"])
        w.writerows([r["student"], r["name"], r["problem"], r["part"], wrong[r["student"]]] for r in rows)
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["grade", str(src), "--problems", str(cycle.tmp / "exam" / "problems"), "-o",
                     str(tmp_path / "g.csv"), "--report", str(tmp_path / "r"), "--report-format", "pdf"]) == 0
    for student in wrong:
        assert _pdf_pages(tmp_path / "r" / "students" / f"{student}.pdf") <= SHEET_PAGES, student
        text = _page(tmp_path / "r" / "students" / f"{student}.html").text_content()
        assert "sách lời giải" in text                   # where the steps left out are
