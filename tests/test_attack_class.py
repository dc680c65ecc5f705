"""The class cycle attacked as a hostile student or a broken spreadsheet would (issue 11 review):
each test is a way in that once worked, and the behaviour the project promises instead — a
verdict or one clear message, one bad row never stopping the class, nothing written outside
the folder asked for, every sheet its own file."""

import csv
import shutil
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from solver.classroom.files import sheet_name
from solver.cli import main
from solver.grading.variants import split_variant_id

from sheets_class import VECTORS, graded

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ROOT / "problems"


def _class_file(path: Path, rows) -> Path:
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["student", "problem", "part", "answer"])
        w.writerows(rows)
    return path


def _graded_rows(path: Path) -> list[dict]:
    return list(csv.DictReader(path.read_text(encoding="utf-8-sig").splitlines()))


# --- a seed too long to be a number ------------------------------------------------------------

def test_a_seed_of_thousands_of_digits_is_an_unknown_problem_not_the_end_of_the_class(tmp_path):
    """Python refuses int() of more than 4300 digits: such a problem cell once raised out of the
    grader and stopped the whole class with "internal error"."""
    huge = "lambert-abc@" + "9" * 5000
    answers = _class_file(tmp_path / "a.csv", [("s1", huge, "I", "1"), ("s2", "lambert-abc", "I", "(7+sqrt(2))/4")])
    code = main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "rep")])
    assert code == 0
    rows = _graded_rows(tmp_path / "g.csv")
    assert [r["verdict"] for r in rows] == ["invalid", "correct"]   # lambert-abc: I = 9 · 0,25 · (7 + √2)/9
    assert (tmp_path / "rep" / "index.html").is_file()


def test_a_variant_seed_is_a_number_of_at_most_18_digits():
    assert split_variant_id("lambert-abc@" + "1" * 18) == ("lambert-abc", int("1" * 18))
    assert split_variant_id("lambert-abc@" + "1" * 19) is None
    assert split_variant_id("lambert-abc@" + "9" * 5000) is None


# --- a control character (or U+FFFD) in an id or an answer, and TeX ----------------------------

def _need_tex():
    if shutil.which("lualatex") is None or shutil.which("pdftotext") is None:
        pytest.skip("lualatex and pdftotext are needed")


def test_control_characters_in_a_student_id_and_answer_still_give_every_pdf(tmp_path):
    """escape_tex shows a control character as U+FFFD, and lualatex stops on a U+FFFD in its input
    ("String contains an invalid utf-8 sequence"): one such id or answer once cost the class
    report's index.pdf and that student's sheet."""
    from test_report_latex import pdf_text
    _need_tex()
    answers = _class_file(tmp_path / "a.csv", [("a\x00b", VECTORS, "len_a", "3\x1b[2J"),
                                               ("c\ufffdd", VECTORS, "len_a", "\ufffd"),
                                               ("SV02", VECTORS, "len_a", "3")])
    rep = tmp_path / "rep"
    code = main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / "g.csv"),
                 "--report", str(rep), "--report-format", "pdf"])
    assert code == 0
    assert "SV02" in pdf_text(rep / "index.pdf")
    for student in ("a\x00b", "c\ufffdd"):
        assert "\ufffd" in pdf_text(rep / "students" / f"{sheet_name(student)}.pdf")   # shown, not dropped


def test_escape_tex_never_writes_a_replacement_character_tex_cannot_read():
    from solver.report.mathtext import escape_tex
    for text in ("a\x00b", "a\ufffdb", "\x7f", "\ud800"):
        assert "\ufffd" not in escape_tex(text)


# --- ids whose file names coincide -----------------------------------------------------------

def _stems(paths) -> list[str]:
    return [Path(p).stem for p in paths]


def test_ids_differing_only_in_case_get_sheets_a_case_insensitive_disk_keeps_apart(tmp_path):
    """SV01 and sv01 are two students; on Windows, macOS or a USB stick (FAT) SV01.html and
    sv01.html are one file, and one student would read the other's sheet."""
    from solver.classroom.sheets import write_sheets
    digest_twin = sheet_name("a/b")                           # an id written as another's file name
    rows, ps, grader = graded("vi", [(s, VECTORS, "len_a", "3") for s in
                                     ("SV01", "sv01", "a/b", digest_twin, digest_twin.upper())])
    paths = write_sheets(rows, ps, "vi", tmp_path, grader=grader)
    stems = [s.casefold() for s in _stems(paths.values())]
    assert len(set(stems)) == 5
    assert len(list((tmp_path / "students").iterdir())) == 5


def _roster(path: Path, ids) -> Path:
    path.write_text("student\n" + "".join(f"{i}\n" for i in ids), encoding="utf-8")
    return path


@pytest.mark.parametrize("ids", [("SV01", "sv01"), ("a/b", sheet_name("a/b")), ("a/b", sheet_name("a/b").upper())])
def test_an_exam_refuses_two_students_whose_papers_would_be_one_file(tmp_path, capsys, ids):
    """The exam's papers are named by sheet_name alone: two such ids once wrote one paper over
    the other (or would on a case-insensitive disk): a paper handed to nobody."""
    roster = _roster(tmp_path / "roster.csv", ids)
    out = tmp_path / "exam"
    code = main(["exam", str(PROBLEMS / "lambert-abc.toml"), "--roster", str(roster), "--seed", "1",
                 "-o", str(out), "--no-pdf"])
    err = capsys.readouterr().err
    assert code == 2 and not out.exists()
    assert "line 2" in err and "line 3" in err and err.count("\n") == 1


# --- the report written over the class's own files ----------------------------------------------

@pytest.mark.parametrize("input_name, output_name", [("stats.csv", "graded.csv"), ("answers.csv", "gradebook.csv"),
                                                     ("index.html", "graded.csv")])
def test_the_report_refuses_to_overwrite_the_class_file_or_the_graded_output(tmp_path, capsys, input_name, output_name):
    """--report DIR beside the class file: a class file named stats.csv (or -o gradebook.csv) was
    silently replaced by the report's own table, the teacher's typed answers lost."""
    answers = _class_file(tmp_path / input_name, [("s1", VECTORS, "len_a", "3")])
    before = answers.read_bytes()
    code = main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / output_name),
                 "--report", str(tmp_path)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--report" in err
    assert answers.read_bytes() == before
    assert not (tmp_path / output_name).exists() or output_name == input_name


# --- an exam folder whose problems/ is the problem folder itself ---------------------------------

def test_an_exam_refuses_to_copy_problems_into_the_folder_they_come_from(tmp_path, capsys):
    """`cgsolve exam src/problems/foo.toml -o src`: the copy src/problems/<id>.toml beside foo.toml
    (id ≠ file name) gave the problem folder two files of one id, and every row of it an error."""
    src = tmp_path / "src" / "problems"
    src.mkdir(parents=True)
    text = (PROBLEMS / "lambert-abc.toml").read_text(encoding="utf-8").replace('id = "lambert-abc"', 'id = "bar"')
    (src / "foo.toml").write_text(text, encoding="utf-8")
    roster = _roster(tmp_path / "roster.csv", ("SV01",))
    code = main(["exam", str(src / "foo.toml"), "--roster", str(roster), "--seed", "1", "-o", str(src.parent),
                 "--no-pdf"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "foo.toml" in err
    assert sorted(p.name for p in src.iterdir()) == ["foo.toml"]
    assert not (src.parent / "papers").exists()


# --- the summary on the teacher's terminal ---------------------------------------------------------

def test_the_summary_printed_to_a_terminal_runs_no_escape_sequence(tmp_path, capsys):
    """A student id "\\x1b]0;…\\x07" or "\\x1b[2J" printed as it is retitles or clears the teacher's
    terminal, and U+202E reverses what follows it; the summary shows such characters escaped."""
    ids = ("x\x1b[2J", "y\x1b]0;owned\x07", "z\u202eabc", "w\x9b31m")
    answers = _class_file(tmp_path / "a.csv", [(s, VECTORS, "len_a", "3") for s in ids])
    assert main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / "g.csv")]) == 0
    out = capsys.readouterr().out
    assert not any(c in out for c in "\x1b\x07\u202e\x9b")
    assert "x\\x1b[2J" in out and "\nzabc,1,1" in out                      # still told apart
    # a direction override is invisible: "z\u202eabc" is the student zabc (look-alike ids are one)
    assert [r["student"] for r in _graded_rows(tmp_path / "g.csv")] == list(ids)  # the CSV keeps every cell


# --- a class file naming thousands of variants ------------------------------------------------------

@pytest.mark.allow_error
def test_a_class_file_cannot_make_the_grader_build_variants_without_end(tmp_path, monkeypatch):
    """Every distinct ID@SEED is a variant search (up to 200 exact solves) kept in memory: 1000
    seeds of depthsort-cycle took 67 s and 300 MB, so a 100,000-row file naming a new seed per row
    would take hours and tens of GB. An exam gives each student one variant of a problem and has
    at most 1000 students: past that many variants of one problem, rows are an error that says so."""
    from solver.grading import batch
    monkeypatch.setattr(batch, "MAX_VARIANTS_PER_PROBLEM", 3)
    built = []
    real = batch.make_variant
    monkeypatch.setattr(batch, "make_variant", lambda p, seed, *solved: built.append(seed) or real(p, seed, *solved))
    rows = [("s0", "lambert-abc@0", "N", "(1; 1; 1)")] + [(f"s{i}", f"lambert-abc@{i}", "I", "1") for i in range(6)]
    answers = _class_file(tmp_path / "a.csv", rows)
    code = main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / "g.csv"), "--lang", "en"])
    graded_rows = _graded_rows(tmp_path / "g.csv")
    assert code == 1 and built == [0, 1, 2]
    assert graded_rows[0]["verdict"] == "correct"          # A, B, C do not move (coordinates in [0, 1] stay): N = AB × AC = (1, 1, 1)
    assert [r["verdict"] for r in graded_rows[4:]] == ["error"] * 3
    assert "more than 3 variants of lambert-abc" in graded_rows[4]["feedback"]
    assert len(graded_rows) == 7


# --- a student's sheet and the gradebook agree ------------------------------------------------------

def test_a_repeated_row_counts_once_on_the_sheet_as_in_the_gradebook(tmp_path):
    """The statistics and the gradebook count a student's first row of a part (report.py); the
    sheet summed every row, so ten thousand rows of one part read 0/10000, and a right answer
    written twice 2/2 where the gradebook says 1. |a| = |(1, 2, 2)| = 3."""
    from solver.classroom.sheets import write_sheets
    rows, ps, grader = graded("vi", [("SV01", VECTORS, "len_a", "3"), ("SV01", VECTORS, "len_a", "3"),
                                     ("SV01", VECTORS, "len_a", "5")])
    page = write_sheets(rows, ps, "vi", tmp_path, grader=grader)["SV01"].read_text(encoding="utf-8")
    assert "Tổng điểm: 1/1" in page and "— 1/1" in page
    assert page.count("lặp lại") == 2             # the second and third rows say they are not counted


def test_a_student_id_of_300000_characters_still_gets_its_pdf_sheet(tmp_path):
    """A cell may be of any size; the sheet showed the whole id, which TeX cannot typeset (a
    300,000-letter word): that student's PDF was lost. The sheet shows it cut, as the report does."""
    from test_report_latex import pdf_text
    from solver.classroom.sheets import write_sheets
    _need_tex()
    student = "L" * 300_000
    rows, ps, grader = graded("vi", [(student, VECTORS, "len_a", "3")])
    html = write_sheets(rows, ps, "vi", tmp_path, pdf=True, grader=grader)[student]
    assert len(html.read_text(encoding="utf-8")) < 100_000
    assert "L" * 100 in pdf_text(html.with_suffix(".pdf"))


# --- a problem file crafted to make the variant search slow -----------------------------------------

def _depth_sort(n: int):
    from solver.problem import parse_problem
    tris = ", ".join(f"T{i} = [[{3 * i}, 0, {i % 7}], [{3 * i + 2}, 0, {i % 5}], [{3 * i}, 2, {i % 3}]]" for i in range(n))
    return parse_problem(f'id = "ds{n}"\ntopic = "depthsort"\ntitle = {{ vi = "b", en = "b" }}\n'
                         f"[given]\npolygons = {{ {tris} }}\n")


def test_a_large_depth_sort_is_searched_for_variants_in_a_few_solves_not_thirty():
    """Each try solves the whole scene exactly, and that grows faster than the square of the
    polygons (measured: 200 polygons 0.4 s, 1000 polygons 21 s): with at least 30 tries one seed
    of a 1000-polygon scene took over ten minutes. The tries now fall with the square of the
    polygons; scenes of up to 100 polygons (every bundled one) keep theirs."""
    from solver.grading.variant_topics import tries
    assert [tries(_depth_sort(n), 60) for n in (3, 8, 100)] == [200, 100, 30]
    assert tries(_depth_sort(200), 60) == 7          # 300,000 / 200²
    assert tries(_depth_sort(300), 60) == 3          # 300,000 / 300², the most polygons a file may hold


@pytest.mark.parametrize("roster_name", ["answers.csv", "key.html"])
def test_an_exam_refuses_to_write_its_files_over_the_roster(tmp_path, capsys, roster_name):
    """`--roster exam/answers.csv -o exam/`: the template replaced the roster it was made from."""
    out = tmp_path / "exam"
    out.mkdir()
    roster = _roster(out / roster_name, ("SV01",))
    before = roster.read_bytes()
    code = main(["exam", str(PROBLEMS / "lambert-abc.toml"), "--roster", str(roster), "--seed", "1",
                 "-o", str(out), "--no-pdf"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--roster" in err
    assert roster.read_bytes() == before and sorted(p.name for p in out.iterdir()) == [roster_name]


def test_a_linked_students_folder_is_refused_before_any_grading(tmp_path, capsys):
    """DIR/students a link elsewhere was refused only once the whole class had been graded (and
    graded.csv written): one line before the work, as for a --report that is a file."""
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / "rep").mkdir()
    (tmp_path / "rep" / "students").symlink_to(elsewhere)
    answers = _class_file(tmp_path / "a.csv", [("s1", VECTORS, "len_a", "3")])
    code = main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "rep")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "link" in err
    assert not (tmp_path / "g.csv").exists() and list(elsewhere.iterdir()) == []


def test_a_sheet_pdf_shows_dashes_and_quotes_as_written_not_as_tex_ligatures(tmp_path):
    """TeX's ligatures print -- as –, ``x'' as “x”, A' as A’ and !` as ¡: an answer "--5" read
    "–5" on the student's PDF sheet. Written as characters, they come back as typed."""
    from test_report_latex import pdf_text
    from solver.classroom.sheets import write_sheets
    _need_tex()
    answer = "--5 ``x'' A' !` ?` a---b"
    rows, ps, grader = graded("vi", [("O'Neil--x", VECTORS, "len_a", answer)])
    pdf = write_sheets(rows, ps, "vi", tmp_path, pdf=True, grader=grader)["O'Neil--x"].with_suffix(".pdf")
    text = pdf_text(pdf)
    assert answer in text and "O'Neil--x" in text
    assert "–5" not in text and "“x”" not in text and "O’Neil" not in text


def test_a_figure_label_never_holds_a_replacement_character_tex_cannot_read():
    """The TikZ labels' escaping drops control characters but kept U+FFFD, on which lualatex stops."""
    from solver.report.figures import tex_escape
    assert "\ufffd" not in tex_escape("A\ufffdB")


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(st.text(max_size=40), st.sampled_from(["SV01", "sv01", "Sv01", "a/b", "A/B", "a_b",
                                                                  sheet_name("a/b"), sheet_name("a/b").upper()])),
                unique=True, max_size=30))
def test_any_class_gets_one_sheet_file_per_student_on_any_disk(students):
    from solver.classroom.sheets import _unique_stem
    taken: dict = {}
    stems = [_unique_stem(s, taken) for s in students]
    assert len({s.casefold() for s in stems}) == len(students)
    assert stems == [_unique_stem(s, taken) for s in students]       # the same id, the same file


def test_when_the_index_pdf_fails_too_the_sheets_that_failed_are_still_named(tmp_path, monkeypatch, capsys):
    """A failed index.pdf raised over the sheets' own failure, which was then never said."""
    from solver.classroom import pdfs
    from solver.report import render_latex
    _need_tex()
    monkeypatch.setattr(pdfs, "typeset_each", lambda pages, batch, name: [name(doc) for _, doc in batch])

    def no_pdf(tex, files, runs=3):
        raise render_latex.TexFailed("lualatex failed: index")
    monkeypatch.setattr(render_latex, "compile_pdf", no_pdf)
    answers = _class_file(tmp_path / "a.csv", [("SV01", VECTORS, "len_a", "3")])
    code = main(["grade", str(answers), "--problems", str(PROBLEMS), "-o", str(tmp_path / "g.csv"),
                 "--report", str(tmp_path / "rep"), "--report-format", "pdf"])
    err = capsys.readouterr().err
    assert code == 1 and "index" in err and "'SV01'" in err
    assert (tmp_path / "rep" / "students" / "SV01.html").is_file() and (tmp_path / "rep" / "index.html").is_file()


def test_a_sheet_counts_a_part_never_answered_as_the_report_does(tmp_path):
    """The report's students table scores a student with no row for a part 0 out of its points;
    the sheet summed only the rows present, so a student who left a part out read 1/1 on the
    sheet and 1/2 in the report. |a| = |(1, 2, 2)| = 3, |b| = |(2, −1, 2)| = 3."""
    from solver.classroom.report import write_report
    rows, ps, grader = graded("vi", [("SV01", VECTORS, "len_a", "3"), ("SV01", VECTORS, "len_b", "3"),
                                     ("SV02", VECTORS, "len_a", "3")])
    write_report(rows, ps, "vi", tmp_path, grader=grader)
    page = (tmp_path / "students" / "SV02.html").read_text(encoding="utf-8")
    assert "Tổng điểm: 1/2" in page and "— 1/2" in page
    assert "Tổng điểm: 2/2" in (tmp_path / "students" / "SV01.html").read_text(encoding="utf-8")
