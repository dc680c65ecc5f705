"""The class report end to end: a small class written by hand, ``cgsolve grade … --report DIR``,
and the numbers in stats.csv, gradebook.csv and index.html checked against values worked out
by hand (the arithmetic is in the comments)."""

import csv
import math
from pathlib import Path

import pytest
from lxml import html as lxml_html

from solver.classroom.files import sheet_name
from solver.classroom.report import NOT_COUNTED, REASONS, STATS_COLUMNS, WORDS
from solver.cli import main
from solver.grading.words import VERDICT_WORDS

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = str(ROOT / "problems")

# lambert-abc (the slides' example): cos θ = (7 + √2)/9 ≈ 0,934913, the diffuse term and I are
# (7 + √2)/4 ≈ 2,10355 (no ambient light, a far light). Every part is worth 1 point.
#   S1   right everywhere; then a second cos.1 row (a duplicate: not counted) and a row of an
#        unknown problem (not counted); an unreadable answer to its vectors variant @1 (invalid, 0)
#   S2   cos θ = 0,8 (wrong: 0), then 9 · 0,25 · 0,8 = 1,8 twice: error carried forward, 0,8 each;
#        an empty answer to the vectors variant @2 (missing, 0)
#   ../../x    only I = 3,6435 = 9 · 0,25 · (7 + √2)/(3√3): the normal left unnormalized (|N| = √3)
#   <script>   cos right, diffuse "abc" (invalid), I = 2,5 (wrong)
#   \write18   cos right, diffuse right ("2,1036"), I = 2,5 (wrong)
HOSTILE_SCRIPT, HOSTILE_TEX, HOSTILE_PATH = "<script>alert(1)</script>", r"\write18{touch x}", "../../x"
CLASS = [
    ("S1", "lambert-abc", "cos.1", "0.9349"), ("S1", "lambert-abc", "diffuse.1", "2.1036"),
    ("S1", "lambert-abc", "I", "2.1036"), ("S1", "lambert-abc", "cos.1", "0.1"), ("S1", "nope", "I", "2"),
    ("S1", "vectors-slides-operations@1", "len_a", "abc"),
    ("S2", "lambert-abc", "cos.1", "0.8"), ("S2", "lambert-abc", "diffuse.1", "1.8"), ("S2", "lambert-abc", "I", "1.8"),
    ("S2", "vectors-slides-operations@2", "len_a", ""),
    (HOSTILE_PATH, "lambert-abc", "I", "3.6435"),
    (HOSTILE_SCRIPT, "lambert-abc", "cos.1", "0.9349"), (HOSTILE_SCRIPT, "lambert-abc", "diffuse.1", "abc"),
    (HOSTILE_SCRIPT, "lambert-abc", "I", "2.5"),
    (HOSTILE_TEX, "lambert-abc", "cos.1", "0.9349"), (HOSTILE_TEX, "lambert-abc", "diffuse.1", "2,1036"),
    (HOSTILE_TEX, "lambert-abc", "I", "2.5"),
]
STUDENTS = ["S1", "S2", HOSTILE_PATH, HOSTILE_SCRIPT, HOSTILE_TEX]
#            cos   diffuse   I     len_a   total
#   S1       1     1         1     0       3
#   S2       0     0,8       0,8   0       1,6
#   ../../x  0*    0*        0     0*      0        (* no row: 0, counted as missing)
#   script   1     0         0     0*      1
#   write18  1     1         0     0*      2
TOTALS = [3, 1.6, 0, 1, 2]


def write_class(path: Path, rows=CLASS) -> Path:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        w.writerows(rows)
    return path


def read_csv(path: Path) -> list[list[str]]:
    raw = path.read_bytes()
    assert raw.startswith(b"\xef\xbb\xbf")                     # UTF-8 with a BOM, like graded.csv
    return list(csv.reader(raw.decode("utf-8-sig").splitlines()))


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class")
    src = write_class(tmp / "answers.csv")
    for lang in ("en", "vi"):
        status = main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp / f"graded-{lang}.csv"),
                       "--lang", lang, "--report", str(tmp / f"report-{lang}")])
        assert status == 0
    return tmp


def _stats(graded) -> dict:
    rows = read_csv(graded / "report-en" / "stats.csv")
    assert tuple(rows[0]) == STATS_COLUMNS
    return {(r[0], r[1]): dict(zip(STATS_COLUMNS, r)) for r in rows[1:]}


def test_stats_csv_equals_the_hand_values(graded):
    s = _stats(graded)
    assert list(s) == [("lambert-abc", "cos.1"), ("lambert-abc", "diffuse.1"), ("lambert-abc", "I"),
                       ("vectors-slides-operations", "len_a")]   # both variants: one exercise
    cos, diffuse, i, len_a = (s[k] for k in s)
    # cos: 1, 0, 0, 1, 1: mean 0,6; deviations 0,4 ×3, −0,6 ×2: (0,48 + 0,72)/4 = 0,3
    # rest = diffuse + I + len_a = 2, 1,6, 0, 0, 1: mean 0,92, deviations 1,08, 0,68, −0,92, −0,92, 0,08,
    # squares 3,328; products with cos's deviations 0,432 − 0,408 + 0,552 − 0,368 + 0,032 = 0,24
    assert float(cos["mean"]) == pytest.approx(0.6, abs=1e-9) and float(cos["facility"]) == pytest.approx(0.6, abs=1e-9)
    assert float(cos["sd"]) == pytest.approx(math.sqrt(0.3), abs=1e-9)
    assert float(cos["discrimination"]) == pytest.approx(0.24 / math.sqrt(1.2 * 3.328), abs=1e-9)
    # diffuse: 1, 0,8, 0, 0, 1: mean 0,56; deviations 0,44, 0,24, −0,56, −0,56, 0,44: squares 1,072 (/4 = 0,268)
    # rest = cos + I = 2, 0,8, 0, 1, 1: mean 0,96, squares of deviations 2,032; Σ products 0,952
    assert float(diffuse["mean"]) == pytest.approx(0.56, abs=1e-9)
    assert float(diffuse["sd"]) == pytest.approx(math.sqrt(0.268), abs=1e-9)
    assert float(diffuse["discrimination"]) == pytest.approx(0.952 / math.sqrt(1.072 * 2.032), abs=1e-9)
    # I: 1, 0,8, 0, 0, 0: mean 0,36; squares of deviations 0,4096 + 0,1936 + 3 · 0,1296 = 0,992 (/4 = 0,248)
    # rest = cos + diffuse = 2, 0,8, 0, 1, 2: mean 1,16, squares 2,912; Σ products 0,552
    assert float(i["facility"]) == pytest.approx(0.36, abs=1e-9)
    assert float(i["sd"]) == pytest.approx(math.sqrt(0.248), abs=1e-9)
    assert float(i["discrimination"]) == pytest.approx(0.552 / math.sqrt(0.992 * 2.912), abs=1e-9)
    # len_a: 0 for everyone: SD 0, discrimination undefined (an empty cell)
    assert (len_a["mean"], len_a["facility"], len_a["sd"], len_a["discrimination"]) == ("0", "0", "0", "")
    assert all(r["n"] == "5" and r["max_score"] == "1" for r in s.values())


def test_stats_csv_counts_every_verdict(graded):
    s = _stats(graded)
    counts = {k: tuple(int(r[v]) for v in ("correct", "partial", "incorrect", "invalid", "missing", "error"))
              for k, r in s.items()}
    assert counts[("lambert-abc", "cos.1")] == (3, 0, 1, 0, 1, 0)        # S1's second row is not counted
    assert counts[("lambert-abc", "diffuse.1")] == (2, 1, 0, 1, 1, 0)
    assert counts[("lambert-abc", "I")] == (1, 1, 3, 0, 0, 0)
    assert counts[("vectors-slides-operations", "len_a")] == (0, 0, 0, 1, 4, 0)   # 1 empty + 3 without a row


def test_gradebook_has_the_totals(graded):
    rows = read_csv(graded / "report-en" / "gradebook.csv")
    assert rows[0] == ["student", "lambert-abc", "vectors-slides-operations", "total"]
    assert [r[0] for r in rows[1:]] == STUDENTS
    assert [float(r[-1]) for r in rows[1:]] == pytest.approx(TOTALS, abs=1e-9)
    assert [float(r[1]) for r in rows[1:]] == pytest.approx(TOTALS, abs=1e-9)
    assert all(r[2] == "0" for r in rows[1:])


def _page(graded, lang: str):
    return lxml_html.fromstring((graded / f"report-{lang}" / "index.html").read_text(encoding="utf-8"))


def _tables_after(page, heading: str) -> list:
    """The tables that follow the paragraph ``heading`` in "What went wrong", up to the next one."""
    p = next(p for p in page.iter("p") if p.text_content() == heading)
    out, node = [], p.getnext()
    while node is not None and node.tag == "table":
        out.append([[c.text_content() for c in tr.iter("td")] for tr in node.iter("tr") if tr.find("td") is not None])
        node = node.getnext()
    return out


def test_the_index_counts_the_wrong_rule_and_the_common_wrong_answers(graded):
    page = _page(graded, "en")
    rules, wrong = _tables_after(page, "Problem\u00a01 — I")
    # ../../x's 3,6435 is the unnormalized normal's I (the sentence of misconceptions.py)
    assert rules == [["Unnormalized normal: cos θ = N·L / (|N| |L|).", "1"]]
    # I's wrong answers (incorrect, partial or unreadable): 2.5 twice, then 1.8 and 3.6435 once (ties by text)
    assert wrong == [["2.5", "2"], ["1.8", "1"], ["3.6435", "1"]]
    [cos_wrong] = _tables_after(page, "Problem\u00a01 — cos θ of light 1")
    assert cos_wrong == [["0.8", "1"]]
    [diffuse_wrong] = _tables_after(page, "Problem\u00a01 — the diffuse term of light 1")
    assert diffuse_wrong == [["1.8", "1"], ["abc", "1"]]          # ECF's 1,8 (partial) and an unreadable answer


def test_the_index_overview_and_flags(graded):
    page = _page(graded, "en")
    text = page.text_content()
    # totals 3, 1,6, 0, 1, 2: mean 7,6/5 = 1,52, median 1,6; deviations 1,48, 0,08, −1,52, −0,52, 0,48,
    # squares 5,008, /4 = 1,252, SD = 1,1189
    for shown in ("1.52", "1.60", "1.12"):           # scores to 2 decimals
        assert shown in text
    # α = 4/3 · (1 − (0,3 + 0,268 + 0,248 + 0)/1,252) = 4/3 · 0,436/1,252 = 0,4643
    assert [m.text_content() for m in page.iter("{*}math", "math")] == ["α=0.464"]     # a formula, typeset
    # cos θ: discrimination 0,24/√(1,2 · 3,328) = 0,120 < 0,2; len_a: facility 0 < 0,3; I: facility 0,36
    assert "discrimination 0.120 < 0.2" in text and "facility 0.000 < 0.3" in text
    # len_a's discrimination: "undefined¹", and the reason once under the table
    assert "undefined¹" in text and "¹ undefined: every student has the same score on this part" in text
    assert NOT_COUNTED["duplicate"]["en"] in text and NOT_COUNTED["unknown_problem"]["en"] in text


def test_students_link_to_their_sheets_inside_the_folder(graded):
    links = {a.text_content(): a.get("href") for a in _page(graded, "en").iter("a") if not a.get("href").startswith("#")}
    assert set(links) == set(STUDENTS)
    for student, href in links.items():
        assert href == f"students/{sheet_name(student)}.html"
        assert ".." not in href and "/" not in href[len("students/"):]
        sheet = lxml_html.fromstring((graded / "report-en" / href).read_text(encoding="utf-8"))
        assert student in sheet.text_content()          # the link leads to that student's own sheet
    written = sorted(p.name for p in (graded / "report-en" / "students").iterdir())
    assert written == sorted(f"{sheet_name(s)}.html" for s in STUDENTS)


def test_vietnamese_report_has_decimal_commas_and_no_english(graded):
    page = _page(graded, "vi")
    text = page.text_content()
    assert "1,52" in text and "1,520" not in text and "độ phân biệt 0,120 < 0,2" in text
    assert [m.text_content() for m in page.iter("{*}math", "math")] == ["α=0,464"]
    english = [w["en"] for table in (WORDS, REASONS, NOT_COUNTED, VERDICT_WORDS) for w in table.values()
               if w["en"] != w["vi"] and len(w["en"]) > 3]
    assert [w for w in english if w in text] == []
    # the chart is embedded, carries no date and runs nothing
    src = next(img.get("src") for img in page.iter("img"))
    import base64
    svg = base64.b64decode(src.split(",", 1)[1]).decode()
    assert "Date" not in svg and "<script" not in svg


def test_the_report_is_the_same_bytes_twice_and_writes_only_where_asked(tmp_path):
    src = write_class(tmp_path / "answers.csv")
    for k in (1, 2):
        assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / f"g{k}.csv"),
                     "--report", str(tmp_path / f"r{k}")]) == 0
    for name in ("index.html", "stats.csv", "gradebook.csv", f"students/{sheet_name('S1')}.html"):
        assert (tmp_path / "r1" / name).read_bytes() == (tmp_path / "r2" / name).read_bytes()
    assert sorted(p.name for p in (tmp_path / "r1").iterdir()) == [".cgsolve-report", "gradebook.csv", "index.html",
                                                                  "stats.csv", "students"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["answers.csv", "g1.csv", "g2.csv", "r1", "r2"]


def test_without_report_nothing_changes(tmp_path, capsys):
    src = write_class(tmp_path / "answers.csv")
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "plain.csv")]) == 0
    plain = capsys.readouterr().out
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "with.csv"),
                 "--report", str(tmp_path / "rep")]) == 0
    assert capsys.readouterr().out == plain                         # the summary on stdout is the same
    assert (tmp_path / "plain.csv").read_bytes() == (tmp_path / "with.csv").read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["answers.csv", "plain.csv", "rep", "with.csv"]


def test_pdf_without_tex_says_so_before_grading(tmp_path, capsys, monkeypatch):
    import solver.report.render_latex as rl
    monkeypatch.setattr(rl.shutil, "which", lambda name: None)
    src = write_class(tmp_path / "answers.csv")
    status = main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"),
                   "--report", str(tmp_path / "rep"), "--report-format", "pdf"])
    err = capsys.readouterr().err
    assert status == 2 and len(err.strip().splitlines()) == 1 and "lualatex" in err
    assert not (tmp_path / "g.csv").exists() and not (tmp_path / "rep").exists()


def test_a_report_folder_that_is_a_file_is_refused_before_grading(tmp_path, capsys):
    src = write_class(tmp_path / "answers.csv")
    (tmp_path / "rep").write_text("a file")
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "rep")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "not a folder" in err and not (tmp_path / "g.csv").exists()


def test_report_format_without_report_is_refused(tmp_path, capsys):
    src = write_class(tmp_path / "answers.csv")
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"),
                 "--report-format", "pdf"]) == 2
    assert "--report" in capsys.readouterr().err and not (tmp_path / "g.csv").exists()


def test_formula_cells_are_neutralised_in_both_csv(tmp_path):
    src = write_class(tmp_path / "answers.csv", [("=cmd|' /C calc'!A0", "lambert-abc", "I", "2.1036"),
                                                  ("B", "lambert-abc", "I", "1")])
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "rep")]) == 0
    book = read_csv(tmp_path / "rep" / "gradebook.csv")
    assert book[1][0] == "'=cmd|' /C calc'!A0" and book[1][-1] == "1" and book[2][-1] == "0"
    stats = read_csv(tmp_path / "rep" / "stats.csv")
    # one item, k = 1: α undefined; 1 and 0: facility 0,5, discrimination undefined (the rest is 0 for both)
    assert stats[1][:8] == ["lambert-abc", "I", "2", "0.5", "1", "0.5", "0.707106781187", ""]


def test_the_tally_builds_the_same_matrix_as_stats():
    """ClassTally fills its matrix with numpy; stats.score_matrix is the reference (first row
    counts, no row scores 0)."""
    import random

    from solver.classroom.model import GradedRow
    from solver.classroom.report import tally
    from solver.classroom.stats import score_matrix
    from solver.grading.batch import ProblemSet
    from solver.grading.grade import GradeResult

    rng = random.Random(3)
    parts = ["N", "n", "L.1", "cos.1", "diffuse.1", "I"]
    rows = [GradedRow(f"S{rng.randrange(12)}", "lambert-abc", p, "", GradeResult(p, rng.choice([0, 0.5, 0.8, 1]),
                                                                                     1.0, "partial", "", ""))
            for p in (rng.choice(parts) for _ in range(60))]
    m = tally(rows, ProblemSet(PROBLEMS), "en").matrix()
    ref = score_matrix([(r.student, ("lambert-abc", r.part), r.result.score, 1.0) for r in rows], m.items)
    assert m.students == ref.students and m.items == ref.items and m.max_scores == ref.max_scores
    assert m.scores.tolist() == ref.scores.tolist()
    assert [k[1] for k in m.items] == [p for p in parts if p in {r.part for r in rows}]   # the solution's order


_VERDICT_SCORES = {"correct": 1.0, "partial": 0.8, "incorrect": 0.0, "invalid": 0.0, "missing": 0.0, "error": 0.0}


@pytest.fixture(scope="module")
def problem_set():
    from solver.grading.batch import ProblemSet
    return ProblemSet(PROBLEMS)


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_HOSTILE_TEXT = st.one_of(st.sampled_from([HOSTILE_SCRIPT, HOSTILE_TEX, HOSTILE_PATH, "CON", "=1+1", "", " ",
                                           "x" * 5000, "\u202e\u0000\ud800"]),
                         st.text(max_size=40).filter(lambda x: "nan" not in x.lower()))   # the page is searched for NaN


@pytest.mark.allow_error          # its rows are made with every verdict, `error` among them
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(_HOSTILE_TEXT, st.sampled_from(["lambert-abc", "lambert-abc@3", "nope", "../x"]),
                          st.sampled_from(["I", "cos.1", "zzz"]), _HOSTILE_TEXT, st.sampled_from(list(_VERDICT_SCORES)),
                          st.booleans(), st.sampled_from(["", "unnormalized_normal", "no_such_rule"])), max_size=25),
       st.sampled_from(["vi", "en"]))
def test_any_class_gives_a_report_with_its_text_escaped(problem_set, rows, lang):
    from solver.classroom.model import GradedRow
    from solver.classroom.report import build, figures, gradebook_csv, stats_csv, tally
    from solver.grading.grade import GradeResult
    from solver.report.render_html import HtmlRenderer
    from solver.report.render_latex import LatexRenderer

    graded = [GradedRow(student, problem, part, answer,
                        GradeResult(part, _VERDICT_SCORES[verdict], 1.0, verdict, "", "", rule, ecf))
              for student, problem, part, answer, verdict, ecf, rule in rows]
    t = tally(graded, problem_set, lang)
    f = figures(t)
    doc = build(t, f, lang, pdf=False)
    page = HtmlRenderer().render(doc)
    assert "<script>" not in page.split("</head>", 1)[1] and "nan" not in page.lower().replace("nang", "")
    LatexRenderer().render(doc)
    import io
    book = list(csv.reader(io.StringIO(gradebook_csv(f).decode("utf-8-sig"), newline="")))
    assert len(book) == 1 + len({s for s, *_ in rows})                 # every student, once
    assert len(list(csv.reader(io.StringIO(stats_csv(f).decode("utf-8-sig"), newline="")))) == 1 + len(f.items)
    assert all(len(cell) <= 120 for item, _ in f.items for cell in item.wrong)


def test_a_name_column_puts_the_names_on_the_sheets(tmp_path):
    src = tmp_path / "answers.csv"
    src.write_text("student,name,problem,part,answer\nSV1,Nguyễn Văn Đức,lambert-abc,I,2.1036\n"
                   "SV1,,lambert-abc,cos.1,0.9\n", encoding="utf-8")
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "r")]) == 0
    sheet = (tmp_path / "r" / "students" / "SV1.html").read_text(encoding="utf-8")
    assert "Nguyễn Văn Đức" in sheet
    page = lxml_html.fromstring((tmp_path / "r" / "index.html").read_bytes())
    students = next(t for t in page.iter("table") if "Họ và tên" in t.find("thead").text_content())
    assert [td.text_content() for td in students.find("tbody").find("tr").findall("td")[:2]] == ["SV1", "Nguyễn Văn Đức"]


def test_problems_are_numbered_in_the_document_with_a_legend_and_kept_as_ids_in_the_csv(graded):
    """The report names each exercise "Bài k" (a problem id is a file name, not Vietnamese), in the
    order the class file first names it, with a legend of ids and titles; the CSVs keep the ids."""
    page = _page(graded, "vi")
    legend = next(t for t in page.iter("table") if "Tệp đề (mã)" in t.text_content())
    rows = [[td.text_content() for td in tr.findall("td")] for tr in legend.find("tbody")]
    assert rows == [["Bài\u00a01", "lambert-abc", "Tô bóng Lambert cho tam giác ABC"],
                    ["Bài\u00a02", "vectors-slides-operations", "Các phép toán véc tơ: a = (1; 2; 2), b = (2; −1; 2) "
                     "(đề gốc; mỗi sinh viên làm một biến thể với số liệu riêng)"]]   # answered as @1 and @2
    heads = [th.text_content() for th in next(t for t in page.iter("table") if "Tổng" in t.find("thead").text_content()
                                                and "Sinh viên" in t.find("thead").text_content()).find("thead").iter("th")]
    assert heads[1:3] == ["Bài\u00a01 (3)", "Bài\u00a02 (1)"]     # "Bài 1" never broken over two lines
    assert read_csv(graded / "report-vi" / "gradebook.csv")[0] == ["student", "lambert-abc", "vectors-slides-operations", "total"]


def test_wrong_answers_are_printed_as_written_without_tex_ligatures(tmp_path):
    """A wrong answer --5 or O'Neil is what the student wrote: TeX would print –5 and O’Neil."""
    from solver.classroom.report import build, figures, tally
    from solver.grading.batch import ProblemSet, grade_file
    from solver.report.render_html import HtmlRenderer
    from solver.report.render_latex import LatexRenderer

    src = write_class(tmp_path / "a.csv", [("S1", "lambert-abc", "I", "--5"), ("S2", "lambert-abc", "I", "O'Neil")])
    rows = []
    grade_file(str(src), PROBLEMS, str(tmp_path / "g.csv"), "en", show_progress=False, on_row=rows.append)
    t = tally(rows, ProblemSet(PROBLEMS), "en")
    doc = build(t, figures(t), "en", pdf=False)
    tex = LatexRenderer("figures").render(doc)
    assert r"-\kern0pt{}-5" in tex and r"O\textquotesingle{}Neil" in tex
    page = HtmlRenderer().render(doc)
    assert '<span class="written">--5</span>' in page and "O&#x27;Neil" in page


def test_wrong_answers_are_grouped_by_their_value_not_their_spelling(tmp_path):
    """lambert-abc's I is (7 + √2)/4 ≈ 2,10355: 0 written four ways (a chain of working whose last
    member is 0 among them) is one wrong answer of 4, the spelling most written first; 2,5 is another."""
    rows = [("S1", "lambert-abc", "I", "0"), ("S2", "lambert-abc", "I", "0,00"), ("S3", "lambert-abc", "I", "0.0"),
            ("S4", "lambert-abc", "I", "I = 9·0,25·0 = 0"), ("S5", "lambert-abc", "I", "0"),
            ("S6", "lambert-abc", "I", "2.5"), ("S7", "lambert-abc", "I", "(7+sqrt(2))/4")]
    src = write_class(tmp_path / "a.csv", rows)
    assert main(["grade", str(src), "--problems", PROBLEMS, "-o", str(tmp_path / "g.csv"), "--lang", "en",
                 "--report", str(tmp_path / "r")]) == 0
    page = lxml_html.fromstring((tmp_path / "r" / "index.html").read_bytes())
    *_, wrong = _tables_after(page, "Problem\u00a01 — I")          # after the named wrong rules, if any
    assert wrong == [["0 (also written 0,00, 0.0, I = 9·0,25·0 = 0)", "5"], ["2.5", "1"]]
