"""A feedback sheet in a real browser (Debian's Chromium driven by Playwright), offline, as the
solution book is tested (tests/test_report_html.py): no console error, no request, every
<math> rendered, and a hostile id and answer shown literally with no dialog."""

from pathlib import Path

import pytest

from solver.classroom.model import GradedRow
from solver.classroom.sheets import write_sheets

from sheets_class import HOSTILE, VECTORS, graded
from test_report_html import MATH_BOXES, _open, browser  # noqa: F401 - the shared browser fixture

ATTACKS = ("<script>alert(1)</script>", "<img src=x onerror=alert(1)>", r"\input{/etc/passwd}", r"\write18{touch x}")


@pytest.fixture(scope="module")
def sheets(tmp_path_factory):
    rows, ps, grader = graded("vi")
    # the hostile student also gets a wrong answer, so that their sheet holds worked steps (MathML)
    wrong = next(r for r in rows if r.student == "SV01" and r.part == "cross")
    rows.append(GradedRow(HOSTILE, VECTORS, "cross", HOSTILE + " (1; 2; 3)", wrong.result))
    folder = tmp_path_factory.mktemp("report")
    return folder, write_sheets(rows, ps, "vi", folder, names={HOSTILE: HOSTILE}, grader=grader)


def test_a_sheet_loads_offline_with_every_formula_rendered(browser, sheets):  # noqa: F811
    _, paths = sheets
    page, seen = _open(browser, paths["SV01"])
    assert page.evaluate("document.documentElement.lang") == "vi"
    assert seen["errors"] == [] and seen["requests"] == [] and seen["dialogs"] == []
    assert page.evaluate("document.querySelectorAll('math').length") > 30
    assert page.evaluate(MATH_BOXES) == 0, "a <math> element has no rendered box"
    assert page.evaluate("document.querySelectorAll('table.parts tbody tr:not(.feedback)').length") == 9
    assert page.evaluate("document.title") == "Phiếu nhận xét bài làm — SV01"
    page.close()


def test_a_hostile_id_and_answer_show_literally_and_nothing_runs(browser, sheets, tmp_path):  # noqa: F811
    _, paths = sheets
    page, seen = _open(browser, paths[HOSTILE])
    assert seen["dialogs"] == [] and seen["errors"] == [] and seen["requests"] == []
    assert page.evaluate("document.querySelectorAll('script, img, iframe, object').length") == 0
    written = page.evaluate("Array.from(document.querySelectorAll('.written')).map(e => e.textContent)")
    assert written.count(HOSTILE) >= 3                      # the id, the name and the answer, as typed
    assert HOSTILE + " (1; 2; 3)" in written
    assert page.evaluate("document.title") == "Phiếu nhận xét bài làm — " + " ".join(HOSTILE.split())
    body = page.evaluate("document.body.innerText")
    assert all(a in body for a in ATTACKS)
    assert page.evaluate(MATH_BOXES) == 0
    assert not Path("x").exists() and not (tmp_path / "x").exists()
    page.close()
