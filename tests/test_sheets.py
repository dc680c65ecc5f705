"""Feedback sheets of a hand-graded class (tests/sheets_class.py): what each sheet shows, which
steps of the worked solution it explains, its language, and where its files go."""

import os
import re
from pathlib import Path

import lxml.html
import pytest
from hypothesis import given, settings, strategies as st

from solver.classroom.files import sheet_name
from solver.classroom.model import GradedRow
from solver.classroom.sheets import sheet, write_sheets
from solver.grading.grade import GradeResult
from solver.report.document import Document, PartResults, Section, WorkedSteps

from sheets_class import HOSTILE, LAMBERT, LAMBERT_GIVEN, VECTORS, graded, problems

_PROBLEMS = problems()


@pytest.fixture(scope="module")
def vi_class():
    return graded("vi")


@pytest.fixture(scope="module")
def vi_sheets(vi_class, tmp_path_factory):
    rows, ps, grader = vi_class
    folder = tmp_path_factory.mktemp("report")
    paths = write_sheets(rows, ps, "vi", folder, names={"SV01": "Nguyễn Văn An"}, grader=grader)
    return folder, paths


def _page(path: Path):
    return lxml.html.fromstring(path.read_text(encoding="utf-8"))


def _sections(page) -> dict:
    """Problem heading → {'rows': [(quantity, answer, verdict, score, expected, feedback)], 'steps': [titles]}."""
    out = {}
    for sec in page.xpath("//article/section"):
        rows = []
        for tr in sec.xpath("./table[@class='parts']/tbody/tr"):
            texts = [td.text_content() for td in tr.xpath("./td")]
            if "feedback" in tr.get("class"):        # the row above's feedback, when it says more than the verdict
                rows[-1] = (*rows[-1][:5], texts[0])
            else:
                rows.append((*texts, ""))
        steps = [p.text_content() for p in sec.xpath("./section//p[@class='step-title']")]
        out[sec.xpath("./h3")[0].text_content()] = {"rows": rows, "steps": steps}
    return out


def _problem(sections: dict, start: str) -> dict:
    return next(v for k, v in sections.items() if k.startswith(start))


def test_the_lambert_variant_is_the_one_worked_by_hand(vi_class):
    _, ps, _ = vi_class
    given = ps.get(LAMBERT).given
    raw = ps.get(LAMBERT).raw["given"]
    assert {k: raw[k] for k in LAMBERT_GIVEN} == LAMBERT_GIVEN, "the variant changed: work it again by hand"
    assert float(given["kd"]) == 0.24 and float(raw["lights"][0]["intensity"]) == 8


def test_each_answer_verdict_and_hand_worked_expected_answer_is_on_the_sheet(vi_sheets):
    folder, paths = vi_sheets
    page = _page(paths["SV01"])
    assert "Nguyễn Văn An" in page.text_content() and "SV01" in page.text_content()
    sections = _sections(page)
    vectors = _problem(sections, "Các phép toán véc tơ")
    rows = {r[0]: r for r in vectors["rows"]}
    assert rows["|a|"][1:5] == ("3", "đúng", "1/1", "3")
    assert rows["|b|"][1:5] == ("9", "sai", "0/1", "3")
    assert rows["a + b"][1:5] == ("(3; 1; 4)", "đúng", "1/1", "(3; 1; 4)")
    assert rows["a × b"][1:5] == ("(-6; -2; 5)", "sai", "0/1", "(6; 2; −5)")
    assert "b × a" in rows["a × b"][5]                             # the named rule, in Vietnamese
    assert rows["a · b"] == ("a · b", "(để trống)", "chưa trả lời", "0/1", "4", "")     # no "chưa trả lời" twice
    assert rows["|a|"][5] == ""                                                          # nor "đúng"
    lambert = _problem(sections, "Tô bóng Lambert cho tam giác ABC")
    rows = {r[0]: r for r in lambert["rows"]}
    assert rows["N"][1:5] == ("(1; 1; 1)", "đúng", "1/1", "(1; 1; 1)")
    assert rows["L của nguồn sáng 1"][1:4] == ("(1; 2", "không đọc được", "0/1")
    assert "thiếu dấu đóng ngoặc" in rows["L của nguồn sáng 1"][5]
    assert rows["I"][1:5] == ("3,1831", "sai", "0/1", "8√15·(6 + √2)/125")     # = 24(6 + √2)/(25√15)
    assert "chưa chuẩn hoá" in rows["I"][5]
    assert rows["phần khuếch tán của nguồn sáng 1"][2] == "chưa trả lời"
    heads = list(sections)
    assert heads[0].endswith("— 2/5") and heads[1].endswith("— 1/4")
    assert "Tổng điểm: 3/9" in page.xpath("//div[@class='total']")[0].text_content()


def test_a_wrong_part_brings_the_steps_that_compute_it_and_only_those(vi_sheets):
    _, paths = vi_sheets
    sections = _sections(_page(paths["SV01"]))
    steps = _problem(sections, "Các phép toán véc tơ")["steps"]
    # |b|, a × b and a · b are not right; |a| and a + b are, and none of the three uses them
    assert steps == ["Độ dài véc tơ b", "Tích vô hướng", "Tích có hướng (hệ toạ độ bàn tay phải)"]
    lambert = _problem(sections, "Tô bóng Lambert")["steps"]
    # I needs every step, but N is right: N and the edges AB, AC it is made of are not where the
    # mistake is (the table shows N's value), so the steps start at |N|; each step once
    assert lambert[0] == "Độ dài véc tơ pháp tuyến" and lambert[-1] == "Cường độ sáng" and len(lambert) == len(set(lambert))
    assert not {"Véc tơ cạnh AB", "Véc tơ cạnh AC", "Véc tơ pháp tuyến của mặt ABC (tích có hướng AB × AC)"} & set(lambert)
    page = _page(paths["SV01"])
    assert [ol.get("start") for ol in page.xpath("//article/section/section/ol")] == ["1", "1"]   # per problem


def test_error_carried_forward_and_the_decimal_comma(vi_sheets):
    _, paths = vi_sheets
    page = _page(paths["SV02"])
    vectors = _problem(_sections(page), "Các phép toán véc tơ")
    rows = {r[0]: r for r in vectors["rows"]}
    assert rows["cos θ"][1:5] == ("4/27", "đúng một phần", "0,8/1", "4/9")
    assert "|b|" in rows["cos θ"][5]
    assert "Quên lấy căn bậc hai" in rows["|b|"][5]
    assert "Tổng điểm: 0,8/2" in page.text_content()
    # cos θ is computed from a · b, |a| and |b|: all three are explained, a + b and a × b are not
    assert vectors["steps"] == ["Độ dài véc tơ a", "Độ dài véc tơ b", "Tích vô hướng", "Cosin góc giữa a và b"]


def test_a_row_of_an_unknown_problem_still_appears(vi_sheets):
    _, paths = vi_sheets
    sections = _sections(_page(paths["SV03"]))
    (head, body), = sections.items()
    assert head.startswith("no-such-problem") and head.endswith("— 0/1")
    assert body["rows"][0][1:3] == ("2", "không đọc được")
    assert "không có bài toán no-such-problem" in body["rows"][0][5] and body["steps"] == []


_ENGLISH = re.compile(r"\b(the|is|are|of|and|with|from|not|expected|correct|incorrect|partial|missing|invalid|"
                      r"error|answer|score|student|total|feedback|verdict|blank|steps?|variant|sheet|possibly|"
                      r"name|quantity|unknown)\b", re.IGNORECASE)


def test_vietnamese_sheets_hold_no_english_and_use_the_decimal_comma(vi_sheets):
    _, paths = vi_sheets
    for student, path in paths.items():
        page = _page(path)
        for written in page.xpath("//span[@class='written']"):      # what students wrote is theirs
            written.drop_tree()
        text = page.xpath("//body")[0].text_content()                 # the words a reader sees, not the style
        text = text.replace("no-such-problem", "")                   # a problem id as the class file wrote it
        assert not _ENGLISH.search(text), (student, _ENGLISH.search(text))
        assert not re.search(r"\d\.\d", text), (student, re.search(r".{20}\d\.\d.{20}", text))


def test_english_sheets_say_it_in_english(vi_class, tmp_path):
    rows, ps, _ = graded("en")
    paths = write_sheets(rows, ps, "en", tmp_path)
    text = _page(paths["SV02"]).text_content()
    assert "Total: 0.8/2" in text and "Expected answer" in text and "partial" in text


def test_a_sheet_is_a_document_of_the_report_model(vi_class):
    rows, ps, grader = vi_class
    doc = sheet("SV01", [r for r in rows if r.student == "SV01"], ps, "vi", grader=grader)
    assert isinstance(doc, Document) and doc.lang == "vi"
    assert [type(b) for b in doc.sections[0].blocks] == [PartResults, WorkedSteps]
    assert isinstance(doc.sections[0], Section) and isinstance(doc.sections[0].blocks[1], Section)
    lambert = doc.sections[1].blocks[0].rows
    assert [r.quantity.text for r in lambert] == ["N", "L của nguồn sáng 1", "phần khuếch tán của nguồn sáng 1", "I"]


def test_files_are_named_safely_and_stay_in_the_students_folder(vi_class, tmp_path):
    _, ps, _ = vi_class
    ids = ["../../x", "CON", "/etc/passwd", "", "a/b", "a\\b", HOSTILE, "Nguyễn Văn Đức"]
    result = GradeResult("len_a", 1.0, 1.0, "correct", "đúng", "3")
    rows = [GradedRow(s, VECTORS, "len_a", "3", result) for s in ids]
    folder = tmp_path / "report"
    before = set(tmp_path.rglob("*"))
    paths = write_sheets(rows, ps, "vi", folder)
    students = (folder / "students").resolve()
    assert set(paths) == set(ids) and len(set(paths.values())) == len(ids)
    for student, path in paths.items():
        assert path.resolve().parent == students and path.name == f"{sheet_name(student)}.html"
        assert path.stem.split("-")[0].upper() != "CON"
    created = set(tmp_path.rglob("*")) - before
    assert created == {folder, folder / "students", *paths.values()}
    assert not (tmp_path.parent / "x").exists() and not Path("x.html").exists()
    assert os.listdir(folder) == ["students"]


def test_a_link_in_place_of_the_students_folder_is_refused(vi_class, tmp_path):
    rows, ps, _ = vi_class
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "report").mkdir()
    (tmp_path / "report" / "students").symlink_to(elsewhere)
    with pytest.raises(OSError):
        write_sheets(rows[:1], ps, "vi", tmp_path / "report")
    assert list(elsewhere.iterdir()) == []


def test_shared_steps_are_built_once_for_many_students(vi_class, tmp_path):
    """Students with the same variant and the same wrong part share one block of steps."""
    from solver.classroom.sheets import SheetMaker
    rows, ps, grader = vi_class
    maker = SheetMaker(ps, "vi", grader)
    wrong = next(r for r in rows if r.student == "SV01" and r.part == "cross")
    a = maker.sheet("A", [wrong])
    b = maker.sheet("B", [GradedRow("B", wrong.problem, wrong.part, "(0; 0; 0)", wrong.result)])
    assert a.sections[0].blocks[1] is b.sections[0].blocks[1]


def test_every_bundled_problem_answered_wrong_gives_a_vietnamese_sheet(tmp_path):
    """Every topic's layout on a sheet (the depth buffer's and depth sort's condensed ones too):
    no English, decimal commas, and only steps of the problem's own solution."""
    ps = problems()
    rows = [(pid, pid, part, "0") for pid, p in sorted(ps.by_id.items()) for part in p.parts()]
    graded_rows, ps, grader = graded("vi", rows, ps)
    paths = write_sheets(graded_rows, ps, "vi", tmp_path, grader=grader)
    assert len(paths) == len(ps.by_id) >= 40
    for student, path in paths.items():
        page = _page(path)
        for written in page.xpath("//span[@class='written']"):
            written.drop_tree()
        text = page.xpath("//body")[0].text_content()
        assert not _ENGLISH.search(text), (student, _ENGLISH.search(text))
        assert not re.search(r"\d\.\d", text), (student, re.search(r".{20}\d\.\d.{20}", text))
        assert page.xpath("//section/section//p[@class='step-title']"), student   # "0" is wrong somewhere


@settings(max_examples=40, deadline=None)
@given(student=st.text(max_size=80), answer=st.text(max_size=300), part=st.text(max_size=30))
def test_any_id_answer_and_part_is_shown_as_written_inside_the_folder(student, answer, part):
    import tempfile
    from solver.report.mathtext import clean
    result = GradeResult(part, 0.0, 1.0, "invalid", "x", "")
    with tempfile.TemporaryDirectory() as tmp:
        paths = write_sheets([GradedRow(student, VECTORS, part, answer, result)], _PROBLEMS, "vi", Path(tmp))
        path = paths[student]
        assert path.parent == Path(tmp) / "students" and os.listdir(tmp) == ["students"]
        page = _page(path)
        written = [w.text_content() for w in page.xpath("//span[@class='written']")]
        if student:
            assert written[0] == clean(student).replace("\r\n", "\n").replace("\r", "\n")
        if answer.strip():
            assert clean(answer).replace("\r\n", "\n").replace("\r", "\n") in written


def test_a_huge_answer_is_shown_cut_short_with_its_length(tmp_path):
    from solver.classroom.sheets import MAX_SHOWN
    answer = "1234567890" * 100_000                        # a megabyte in one cell
    result = GradeResult("len_a", 0.0, 1.0, "invalid", "x", "3")
    paths = write_sheets([GradedRow("SV", VECTORS, "len_a", answer, result)], _PROBLEMS, "vi", tmp_path)
    page = _page(paths["SV"])
    written = page.xpath("//table[@class='parts']//span[@class='written']")[0].text_content()
    assert written == answer[:MAX_SHOWN]
    assert "bài làm dài 1000000 ký tự" in page.text_content()
    assert paths["SV"].stat().st_size < 40_000


@pytest.mark.allow_error
def test_a_row_of_a_broken_problem_file_says_so(tmp_path):
    import shutil
    from solver.grading.batch import ProblemSet
    folder = tmp_path / "problems"
    folder.mkdir()
    shutil.copy(Path(__file__).resolve().parents[1] / "problems" / f"{VECTORS}.toml", folder)
    (folder / "broken.toml").write_text('id = "broken"\ntopic = "lambert"\n[given\n', encoding="utf-8")
    rows, ps, grader = graded("vi", [("SV", "broken", "I", "2"), ("SV", VECTORS, "len_a", "3")], ProblemSet(folder))
    paths = write_sheets(rows, ps, "vi", tmp_path / "report", grader=grader)
    sections = _sections(_page(paths["SV"]))
    (head, body), (head2, _) = sections.items()
    assert head == "broken (tệp bài toán bị lỗi) — 0/1" and body["rows"][0][2] == "lỗi"
    assert "bị lỗi" in body["rows"][0][5] and head2.endswith("— 1/1")


def test_an_expected_table_keeps_its_lines_and_columns():
    """A depth buffer written as rows (as the grader writes it) keeps its leading spaces: in HTML
    as preformatted text, in LaTeX each row a box of fixed-width spaces (TeX drops glue after a
    line break)."""
    from solver.classroom.sheet_render import _expected_html, _expected_tex
    grid = "y \\ x  0  1\n    0  5  max\n    1  2  nền"
    assert _expected_html(grid) == '<span class="grid">y \\ x  0  1\n    0  5  max\n    1  2  nền</span>'
    tex = _expected_tex(grid)
    assert "\\mbox{~~~~0~~5~~max}" in tex and "\\mbox{~~~~1~~2~~nền}" in tex
    assert _expected_tex("(6; 2; −5)") == "(6; 2; −5)" and _expected_html("") == "—"


def test_the_layout_memo_stays_bounded_and_right(vi_class):
    """A class of distinct answers: the memo is emptied when full, and a sheet laid out after
    that is the same page."""
    from solver.classroom.sheet_render import SheetHtml
    from solver.classroom.sheets import SheetMaker
    rows, ps, grader = vi_class
    maker, html = SheetMaker(ps, "vi", grader), SheetHtml()
    html.MEMO_CHARS = 5_000
    own = [r for r in rows if r.student == "SV01"]
    first = html.page(maker.sheet("SV01", own))
    for k in range(30):
        html.page(maker.sheet(f"X{k}", [GradedRow(f"X{k}", VECTORS, "len_a", str(k), own[0].result)]))
        assert html._memo_chars <= 5_000 + 4_000
    assert html.page(maker.sheet("SV01", own)) == first


def test_a_right_part_made_of_a_wrong_one_does_not_hide_its_steps():
    """lambert-abc@3: N wrong (−(1; 1; 1)) but n right: n is made of N, so n being right says
    nothing for AB and AC, and the steps of N start at the edge AB; I right and cos θ, both
    made of N too, hide nothing either."""
    from solver.classroom.sheets import SheetMaker
    rows, ps, grader = graded("vi", [("S", LAMBERT, "N", "(-1; -1; -1)"), ("S", LAMBERT, "n", "(1; 1; 1)/sqrt(3)")])
    doc = SheetMaker(ps, "vi", grader).sheet("S", rows)
    [steps] = [b for b in doc.sections[0].blocks if type(b).__name__ == "WorkedSteps"]
    titles = [b.title for b in steps.blocks]
    assert titles == ["Véc tơ cạnh AB", "Véc tơ cạnh AC", "Véc tơ pháp tuyến của mặt ABC (tích có hướng AB × AC)"]
