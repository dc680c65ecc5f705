"""Issue 17, "the teacher has the last word": ``grade --overrides FILE`` and the ``review``
column of graded.csv, with the class report listing those rows first.

Hand values (lambert-abc, NOTES.md): I = (7 + √2)/4 = 2.10355, so "2,1036" is right (1 of 1),
"2,2" wrong (0), "2,1" one step too coarse (0.75); N = (1; 1; 1) is right.
"""

from __future__ import annotations

import csv
import html as html_text
import io
import shutil
from pathlib import Path

import pytest

from solver.cli import main
from solver.grading import batch
from solver.grading.grade import Grader

ROOT = Path(__file__).resolve().parents[1]
CLASS = [["student", "problem", "part", "answer"],
         ["sv01", "lambert-abc", "I", "2,2"],
         ["sv01", "lambert-abc", "N", "(1; 1; 1)"],
         ["sv02", "lambert-abc", "I", "2,1"],
         ["sv03", "lambert-abc", "I", "2,1036"]]


def _csv(path: Path, rows, sep=",") -> Path:
    buf = io.StringIO()
    csv.writer(buf, delimiter=sep, lineterminator="\n").writerows(rows)
    path.write_text(buf.getvalue(), encoding="utf-8")
    return path


def _read(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_bytes().decode("utf-8-sig"), newline="")))


@pytest.fixture
def folder(tmp_path) -> Path:
    d = tmp_path / "problems"
    d.mkdir()
    shutil.copy(ROOT / "problems" / "lambert-abc.toml", d)
    _csv(tmp_path / "class.csv", CLASS)
    return tmp_path


@pytest.mark.parametrize("lang, says", [("vi", "giáo viên chấm: 0,5/1 — đúng hướng"),
                                        ("en", "teacher's decision: 0.5 of 1 — đúng hướng")])
def test_overrides_apply_and_say_so(folder, lang, says, capsys):
    # the teacher gives sv01's I (the grader: 0) 0,5 and sv02's I (the grader: 0.75) 1, in a
    # ;-separated file as Excel writes it in a Vietnamese locale
    _csv(folder / "teacher.csv", [["student", "problem", "part", "score", "comment"],
                                  ["sv01", "lambert-abc", "I", "0,5", "đúng hướng"],
                                  ["sv02", "lambert-abc", "I", "1", ""]], sep=";")
    out = folder / "graded.csv"
    code = main(["grade", str(folder / "class.csv"), "--problems", str(folder / "problems"), "-o", str(out),
                 "--lang", lang, "--overrides", str(folder / "teacher.csv"), "--report", str(folder / "report")])
    assert code == 0, capsys.readouterr().err
    rows = _read(out)
    assert [(r["score"], r["verdict"]) for r in rows] == [("0.5", "partial"), ("1", "correct"),
                                                          ("1", "correct"), ("1", "correct")]
    assert rows[0]["feedback"].startswith(says)
    assert ("0,75" if lang == "vi" else "0.75") in rows[2]["feedback"]     # what the grader had given
    assert all(r["review"] == "" for r in rows)
    html = (folder / "report" / "index.html").read_text(encoding="utf-8")
    teacher = {"vi": "giáo viên", "en": "teacher"}[lang]
    assert teacher in html and html.index(teacher) < html.index({"vi": "Tổng quan", "en": "Overview"}[lang])
    sheet = html_text.unescape((folder / "report" / "students" / "sv01.html").read_text(encoding="utf-8"))
    assert says.split(":")[0] in sheet
    # the totals are the teacher's: sv01 0,5 + 1, sv02 1
    assert "sv01,1.5,2" in capsys.readouterr().out


@pytest.mark.parametrize("row, why", [
    (["sv09", "lambert-abc", "I", "1", ""], "no graded cell"),          # no such student
    (["sv01", "lambert-abc", "cos.1", "1", ""], "no graded cell"),      # a part sv01 did not answer
    (["sv01", "lambert-abc", "I", "half", ""], "not a number"),
    (["sv01", "lambert-abc", "I", "-1", ""], "not a number"),
])
def test_a_row_naming_no_graded_cell_is_refused_before_grading(folder, row, why, capsys):
    _csv(folder / "teacher.csv", [["student", "problem", "part", "score", "comment"], row])
    out = folder / "graded.csv"
    code = main(["grade", str(folder / "class.csv"), "--problems", str(folder / "problems"), "-o", str(out),
                 "--overrides", str(folder / "teacher.csv")])
    err = capsys.readouterr().err
    assert code == 2 and not out.exists()
    assert len(err.strip().splitlines()) == 1 and why in err and "teacher.csv" in err and "row 1" in err


def test_a_cell_decided_twice_is_refused(folder, capsys):
    _csv(folder / "teacher.csv", [["student", "problem", "part", "score"],
                                  ["sv01", "lambert-abc", "I", "1"], ["sv01", "lambert-abc", "I", "0"]])
    code = main(["grade", str(folder / "class.csv"), "--problems", str(folder / "problems"), "-o",
                 str(folder / "graded.csv"), "--overrides", str(folder / "teacher.csv")])
    assert code == 2 and "row 2" in capsys.readouterr().err


def test_a_score_above_the_points_is_the_points(folder):
    _csv(folder / "teacher.csv", [["student", "problem", "part", "score"], ["sv01", "lambert-abc", "I", "3"]])
    from solver.grading.overrides import read_overrides
    batch.grade_file(str(folder / "class.csv"), str(folder / "problems"), str(folder / "graded.csv"), "en",
                     show_progress=False, overrides=read_overrides(folder / "teacher.csv"))
    assert _read(folder / "graded.csv")[0]["score"] == "1"


def test_review_column_and_report_list_unsure_readings_first(folder, monkeypatch):
    # the reader marks a reading it is unsure of with a ``review`` attribute of the result (its
    # words say what was read); the score is kept, graded.csv says so, the report lists it first
    real = Grader.grade

    def unsure(self, problem, answers, **kw):
        out = real(self, problem, answers, **kw)
        if answers.get("I") == "2,1":
            r = out["I"]
            object.__setattr__(r, "review", "read 2,1 (prose read past)")
        return out
    monkeypatch.setattr(Grader, "grade", unsure)
    from solver.classroom.report import write_report
    rows = []
    batch.grade_file(str(folder / "class.csv"), str(folder / "problems"), str(folder / "graded.csv"), "en",
                     show_progress=False, on_row=rows.append)
    got = _read(folder / "graded.csv")
    assert [r["review"] for r in got] == ["", "", "read 2,1 (prose read past)", ""]
    assert got[2]["score"] == "0.75"          # the score is kept
    write_report(rows, batch.ProblemSet(folder / "problems"), "en", folder / "report")
    html = (folder / "report" / "index.html").read_text(encoding="utf-8")
    assert "read 2,1 (prose read past)" in html
    assert html.index("Answers for the teacher") < html.index("Overview")


def test_no_review_no_teacher_no_section(folder):
    rows = []
    batch.grade_file(str(folder / "class.csv"), str(folder / "problems"), str(folder / "graded.csv"), "en",
                     show_progress=False, on_row=rows.append)
    from solver.classroom.report import write_report
    write_report(rows, batch.ProblemSet(folder / "problems"), "en", folder / "report")
    assert "Answers for the teacher" not in (folder / "report" / "index.html").read_text(encoding="utf-8")
