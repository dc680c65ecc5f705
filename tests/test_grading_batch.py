"""Grading a class from a CSV (tracker issue 4): solver.grading.batch.grade_file and
``python -m solver grade in.csv --problems DIR -o out.csv``.

Contract (shared/DESIGN.md): input ``student,problem,part,answer`` (other columns kept);
output adds ``score,max_score,verdict,feedback,expected`` to every input row, in order,
one row out for every row in, whatever the row holds. The output file is written
atomically. The summary on stdout has a line per student and a line per part.
"""

from __future__ import annotations

import csv
import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from solver import ProblemError, load_problem
from solver.grading import Grader, VERDICTS
from solver.grading import batch

ROOT = Path(__file__).resolve().parents[1]
ADDED = ["score", "max_score", "verdict", "feedback", "expected", "review"]   # review: issue 17
BUNDLED = ["lambert-abc", "backface-pyramid-p555", "gouraud-rectangle"]


@pytest.fixture
def problems(tmp_path) -> Path:
    """A private copy of the few problems used (the shared folder changes under other work)."""
    d = tmp_path / "problems"
    d.mkdir()
    for name in BUNDLED:
        shutil.copy(ROOT / "problems" / f"{name}.toml", d)
    return d


def write_csv(path: Path, rows: list[list[str]], *, bom=False, crlf=False, raw: bytes | None = None) -> Path:
    if raw is None:
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\r\n" if crlf else "\n").writerows(rows)
        raw = buf.getvalue().encode("utf-8")
    path.write_bytes((b"\xef\xbb\xbf" if bom else b"") + raw)
    return path


def read_csv(path: Path) -> tuple[list[str], list[dict]]:
    data = path.read_bytes()
    assert data.startswith(b"\xef\xbb\xbf") and not data[3:].startswith(b"\xef\xbb\xbf"), \
        "one UTF-8 BOM by default (issue 10: Excel then shows Vietnamese correctly)"
    text = data[3:].decode("utf-8")
    reader = csv.DictReader(io.StringIO(text, newline=""))
    return list(reader.fieldnames or []), list(reader)


def run_cli(*args, cwd=ROOT, env=None):
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=cwd, env=e,
                          capture_output=True, text=True, timeout=120)


# One CSV with every kind of row; ANNA answers the Lambert example and the pyramid.
HEADER = ["student", "problem", "part", "answer", "section"]
ROWS = [
    ["Nguyễn Thị Ánh", "lambert-abc", "I", "2,1036", "L01"],                   # correct (decimal comma)
    ["Nguyễn Thị Ánh", "lambert-abc", "N", "(1, 1, 1)", "L01"],                # quoted: commas inside
    ["Nguyễn Thị Ánh", "backface-pyramid-p555", "visible", "ABE, AED", "L01"],  # partial 2/3, CDE missing
    ["Trần Văn Bình", "lambert-abc", "I", "2.1", "L02"],                       # partial 0.75 (one step too coarse)
    ["Trần Văn Bình", "no-such-problem", "I", "1", "L02"],                     # invalid row
    ["Trần Văn Bình", "lambert-abc", "Q", "1", "L02"],                         # unknown part: invalid
    ["Trần Văn Bình", "gouraud-rectangle", "I", "", "L02"],                    # missing
    ["Trần Văn Bình", "gouraud-rectangle", "I", "23/4", "L02"],                # duplicate row, kept: correct
    ["Lê C", "lambert-abc", "N", "(0,58,1,0,58)", "L03"],                      # invalid: ambiguous commas
    ["Lê C", "backface-pyramid-p555", "hidden", "BCE, ADCB", "L03"],           # correct
]
EXPECTED = [  # verdict, score, max_score
    ("correct", "1", "1"), ("correct", "1", "1"), ("partial", "0.666667", "1"),
    ("partial", "0.75", "1"), ("invalid", "0", "1"), ("invalid", "0", "1"), ("missing", "0", "1"),
    ("correct", "1", "1"), ("invalid", "0", "1"), ("correct", "1", "1"),
]


def check_output(out: Path, header=HEADER, rows=ROWS, expected=EXPECTED):
    got_header, got = read_csv(out)
    assert got_header == header + ADDED
    assert len(got) == len(rows), "one row out for every row in"
    for row_in, row_out, (verdict, score, max_score) in zip(rows, got, expected):
        assert [row_out[c] for c in header] == row_in, "input columns kept as they were, in order"
        assert (row_out["verdict"], row_out["score"], row_out["max_score"]) == (verdict, score, max_score), row_out
        assert row_out["verdict"] in VERDICTS
        assert row_out["feedback"]
    return got


@pytest.mark.parametrize("bom,crlf", [(False, False), (True, False), (False, True), (True, True)])
def test_grade_file_contract(tmp_path, problems, bom, crlf):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS, bom=bom, crlf=crlf)
    out = tmp_path / "out.csv"
    summary = batch.grade_file(str(src), str(problems), str(out), lang="vi", show_progress=False)
    got = check_output(out)
    # the input's BOM does not stick to the first column's name (read_csv removes the output's one)
    assert read_csv(out)[0][0] == "student"
    # expected answers are the solver's, in the grader's language
    vi = Grader("vi")
    lam = load_problem(problems / "lambert-abc.toml")
    assert got[0]["expected"] == vi.grade_part(lam, "I", "1").expected
    assert "√2" in got[0]["expected"]
    assert got[4]["expected"] == "" and "no-such-problem" in got[4]["feedback"]
    assert "Q" in got[5]["feedback"]
    assert "CDE" in got[2]["feedback"]
    assert ";" in got[8]["feedback"]
    text = summary.text()
    assert "Nguyễn Thị Ánh" in text and "Trần Văn Bình" in text


def test_quoted_commas_survive(tmp_path, problems):
    raw = ('student,problem,part,answer\n'
           '"Phạm, D",lambert-abc,N,"(1, 1, 1)"\n'
           '"Phạm, D",backface-pyramid-p555,visible,"AED, CDE, ABE"\n').encode("utf-8")
    src = write_csv(tmp_path / "in.csv", [], raw=raw)
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    _, got = read_csv(out)
    assert [r["student"] for r in got] == ["Phạm, D", "Phạm, D"]
    assert [r["answer"] for r in got] == ["(1, 1, 1)", "AED, CDE, ABE"]
    assert [r["verdict"] for r in got] == ["correct", "correct"]


def test_extra_columns_anywhere_are_kept(tmp_path, problems):
    header = ["email", "student", "problem", "part", "answer", "note"]
    rows = [["a@x.vn", "A", "lambert-abc", "I", "(7+sqrt(2))/4", "đúng?"],
            ["b@x.vn", "B", "lambert-abc", "I", "3", ""]]
    src = write_csv(tmp_path / "in.csv", [header] + rows)
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    check_output(out, header, rows, [("correct", "1", "1"), ("incorrect", "0", "1")])


def test_short_and_long_rows(tmp_path, problems):
    # a row with too few fields has no answer (missing); one with too many keeps its known columns
    raw = ("student,problem,part,answer\n"
           "A,lambert-abc,I\n"
           "B,lambert-abc,I,2.1036,surplus\n").encode("utf-8")
    src = write_csv(tmp_path / "in.csv", [], raw=raw)
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    _, got = read_csv(out)
    assert [r["verdict"] for r in got] == ["missing", "correct"]


def test_ecf_across_rows_of_one_student(tmp_path, problems):
    # The V·N row comes first in the file; graded together with the (wrong) normal
    # N = (1, 2, 3): V·N = (4, 5, 5)·(1, 2, 3) = 29 follows from it (0.8). Another student's
    # 29 without a normal follows from nothing.
    rows = [["A", "backface-pyramid-p555", "faces.AED.VdotN", "29"],
            ["B", "backface-pyramid-p555", "faces.AED.VdotN", "29"],
            ["A", "backface-pyramid-p555", "faces.AED.N", "(1, 2, 3)"]]
    src = write_csv(tmp_path / "in.csv", [["student", "problem", "part", "answer"]] + rows)
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    _, got = read_csv(out)
    assert [(r["student"], r["verdict"], r["score"]) for r in got] == [
        ("A", "partial", "0.8"), ("B", "incorrect", "0"), ("A", "incorrect", "0")]
    assert "error carried forward" in got[0]["feedback"]


def test_duplicate_rows_are_kept_and_each_graded(tmp_path, problems):
    rows = [["A", "lambert-abc", "I", "2.1036"], ["A", "lambert-abc", "I", "2.1036"],
            ["A", "lambert-abc", "I", "9"]]
    src = write_csv(tmp_path / "in.csv", [["student", "problem", "part", "answer"]] + rows)
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    _, got = read_csv(out)
    assert [r["verdict"] for r in got] == ["correct", "correct", "incorrect"]


def test_invalid_utf8_in_an_answer_is_one_invalid_row(tmp_path, problems):
    raw = ("student,problem,part,answer\n".encode() + b"A,lambert-abc,I,2.1\xff\n"
           + "B,lambert-abc,I,2.1036\n".encode())
    src = write_csv(tmp_path / "in.csv", [], raw=raw)
    out = tmp_path / "out.csv"
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    _, got = read_csv(out)
    assert [r["verdict"] for r in got] == ["invalid", "correct"]
    assert "at character 4" in got[0]["feedback"]


def test_missing_column_is_one_clear_error(tmp_path, problems):
    src = write_csv(tmp_path / "in.csv", [["student", "problem", "answer"], ["A", "lambert-abc", "1"]])
    out = tmp_path / "out.csv"
    with pytest.raises(ProblemError) as err:
        batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    assert "part" in str(err.value)
    assert not out.exists()


def test_missing_column_cli_exit_2(tmp_path, problems):
    src = write_csv(tmp_path / "in.csv", [["student", "problem", "part"], ["A", "lambert-abc", "I"]])
    out = tmp_path / "out.csv"
    r = run_cli("grade", str(src), "--problems", str(problems), "-o", str(out))
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert "answer" in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not out.exists()


def test_cli_grade_with_the_bundled_problems(tmp_path):
    # as documented: `python -m solver grade in.csv --problems problems -o out.csv`, from the project
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS, bom=True, crlf=True)
    out = tmp_path / "out.csv"
    r = run_cli("grade", str(src), "--problems", "problems", "-o", str(out))
    assert r.returncode == 0, r.stderr
    check_output(out)
    lines = r.stdout.splitlines()
    # per student: name, score, max
    assert "Nguyễn Thị Ánh,2.66667,3" in lines
    assert "Trần Văn Bình,1.75,5" in lines
    assert "Lê C,1,2" in lines
    # per exercise: answers, points, then correct, partial, incorrect, invalid, missing, error
    # (lambert-abc: I right, N right, I = 2.1 three quarters, Q unknown, N with ambiguous commas)
    assert "lambert-abc,5,2.75,5,2,1,0,2,0,0" in lines
    assert "gouraud-rectangle,2,1,2,1,0,0,0,1,0" in lines
    assert "backface-pyramid-p555,2,1.66667,2,1,1,0,0,0,0" in lines
    assert "no-such-problem,1,0,1,0,0,0,1,0,0" in lines
    assert len(lines) == 1 + 3 + 1 + 1 + 4          # a line per student and per exercise, not per part


def test_summary_lines(tmp_path, problems):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS)
    summary = batch.grade_file(str(src), str(problems), str(tmp_path / "out.csv"), lang="en",
                               show_progress=False)
    lines = summary.text().splitlines()
    assert lines[0] == "student,score,max_score"
    assert "problem,answers,score,max_score,correct,partial,incorrect,invalid,missing,error" in lines
    students = lines[1:lines.index("")]
    assert [line.split(",")[0] for line in students] == ["Nguyễn Thị Ánh", "Trần Văn Bình", "Lê C"]


# --- atomic output ---------------------------------------------------------------------------

def _leftovers(folder: Path, keep: set[str]) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name not in keep)


def test_replace_failure_leaves_the_old_output_and_no_temp_file(tmp_path, problems, monkeypatch):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS)
    outdir = tmp_path / "graded"
    outdir.mkdir()
    out = outdir / "out.csv"
    out.write_text("old grades\n", encoding="utf-8")

    def broken_replace(a, b):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError):
        batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    assert out.read_text(encoding="utf-8") == "old grades\n"
    assert _leftovers(outdir, {"out.csv"}) == []


def test_failure_while_writing_leaves_no_partial_file(tmp_path, problems, monkeypatch):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS)
    outdir = tmp_path / "graded"
    outdir.mkdir()
    out = outdir / "out.csv"
    calls = {"n": 0}
    real_writer = csv.writer

    class Flaky:
        """A CSV writer that breaks after three rows, whatever writer the batch uses."""

        def __init__(self, fh, *args, **kwargs):
            self.w = real_writer(fh, *args, **kwargs)

        def writerow(self, row):
            calls["n"] += 1
            if calls["n"] > 3:
                raise RuntimeError("interrupted")
            return self.w.writerow(row)

    monkeypatch.setattr(batch.csv, "writer", Flaky)
    with pytest.raises(RuntimeError):
        batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    assert not out.exists()
    assert _leftovers(outdir, set()) == []


def test_unwritable_output_leaves_nothing(tmp_path, problems):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS)
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("x")
    before = sorted(p.name for p in tmp_path.iterdir())
    with pytest.raises(OSError):
        batch.grade_file(str(src), str(problems), str(blocker / "out.csv"), lang="en", show_progress=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert blocker.read_text() == "x"


def test_cli_unwritable_output_is_a_clear_error(tmp_path, problems):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS)
    r = run_cli("grade", str(src), "--problems", str(problems), "-o", str(tmp_path / "no" / "such" / "out.csv"))
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and "error" in r.stderr


def test_cli_missing_answers_file_is_a_clear_error(tmp_path, problems):
    r = run_cli("grade", str(tmp_path / "nope.csv"), "--problems", str(problems), "-o", str(tmp_path / "o.csv"))
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and "nope.csv" in r.stderr


def test_output_overwrites_a_previous_run(tmp_path, problems):
    src = write_csv(tmp_path / "in.csv", [HEADER] + ROWS)
    out = tmp_path / "out.csv"
    out.write_text("stale\n")
    batch.grade_file(str(src), str(problems), str(out), lang="en", show_progress=False)
    check_output(out)
    assert _leftovers(tmp_path, {"in.csv", "out.csv", "problems"}) == []


def test_large_class_is_fast(tmp_path, problems):
    # 3000 rows, many repeated answers: seconds at most
    import time
    answers = ["2.1036", "2.1", "(7+sqrt(2))/4", "3", "", "2,104"]
    rows = [[f"SV{i:04d}", "lambert-abc", "I", answers[i % len(answers)]] for i in range(3000)]
    src = write_csv(tmp_path / "in.csv", [["student", "problem", "part", "answer"]] + rows)
    out = tmp_path / "out.csv"
    start = time.perf_counter()
    batch.grade_file(str(src), str(problems), str(out), lang="vi", show_progress=False)
    assert time.perf_counter() - start < 10
    _, got = read_csv(out)
    assert len(got) == 3000
    assert [r["verdict"] for r in got[:6]] == ["correct", "partial", "correct", "incorrect", "missing", "correct"]
