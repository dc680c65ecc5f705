"""Issue 10, class files as spreadsheets write them. Each file is written here byte for byte
as Excel emits it (BOM, CRLF, ';' in a Vietnamese locale, cp1258, UTF-16 "Unicode Text"),
not through Python's csv module; the output must keep every input cell exactly."""

from __future__ import annotations

import codecs
import os
import shutil
import signal
import subprocess
import sys
import time
import unicodedata
from pathlib import Path

import pytest

from solver.cli import main
from solver.errors import ProblemError
from solver.grading import batch
from solver.grading.classfile import neutralise, recover

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = ["lambert-abc", "backface-pyramid-p555"]
ANH = "Nguyễn Thị Ánh"
BINH = "Trần Văn Bình"


@pytest.fixture
def problems(tmp_path) -> Path:
    d = tmp_path / "problems"
    d.mkdir()
    for name in BUNDLED:
        shutil.copy(ROOT / "problems" / f"{name}.toml", d)
    return d


def excel_lines(rows: list[list[str]], sep: str) -> str:
    """Rows as Excel writes them: CRLF after every row, a cell quoted only when it holds
    the separator, a quote or a line break (quotes doubled)."""
    def cell(c):
        return '"' + c.replace('"', '""') + '"' if any(x in c for x in (sep, '"', "\r", "\n")) else c
    return "".join(sep.join(cell(c) for c in row) + "\r\n" for row in rows)


def cp1258_bytes(text: str) -> bytes:
    """What Excel's "CSV (Comma delimited)" writes in a Vietnamese locale: cp1258, where a
    letter with a tone mark is written as its base letter plus a combining tone (ễ = ê + ◌̃)."""
    out = []
    for ch in text:
        try:
            out.append(ch.encode("cp1258"))
        except UnicodeEncodeError:
            d = unicodedata.normalize("NFD", ch)
            out.append((unicodedata.normalize("NFC", d[:-1]) + d[-1]).encode("cp1258"))
    return b"".join(out)


HEADER = ["student", "problem", "part", "answer", "lớp"]
ROWS = [
    [ANH, "lambert-abc", "I", "2,1036", "L01"],               # (7 + √2)/4 = 2.10355…: correct, decimal comma
    [ANH, "backface-pyramid-p555", "visible", "AED; CDE; ABE", "L01"],   # correct (slides' seed: V·N = 14, 4, 4)
    [BINH, "lambert-abc", "I", "2.1", "L02"],                 # too few digits: partial
    [BINH, "lambert-abc", "N", "(1; 1; 1)", "L02"],           # (A → E) × (A → D) = (1, 1, 1): correct
]
VERDICTS = ["correct", "correct", "partial", "correct"]


def output_rows(path: Path, sep: str) -> list[list[str]]:
    import csv
    import io
    data = path.read_bytes()
    assert data.startswith(codecs.BOM_UTF8), "a UTF-8 BOM by default"
    return list(csv.reader(io.StringIO(data[3:].decode("utf-8"), newline=""), delimiter=sep))


def grade(src: Path, problems: Path, out: Path, *extra: str) -> int:
    return main(["grade", str(src), "--problems", str(problems), "-o", str(out), "--lang", "en", *extra])


EXCEL_FORMS = {
    "csv-utf8-semicolon": lambda rows: codecs.BOM_UTF8 + excel_lines(rows, ";").encode("utf-8"),
    "csv-cp1258-semicolon": lambda rows: cp1258_bytes(excel_lines(rows, ";")),
    "unicode-text-utf16": lambda rows: codecs.BOM_UTF16_LE + excel_lines(rows, "\t").encode("utf-16-le"),
    "csv-utf8-comma-no-bom": lambda rows: excel_lines(rows, ",").encode("utf-8"),
    "utf16-be-tab": lambda rows: codecs.BOM_UTF16_BE + excel_lines(rows, "\t").encode("utf-16-be"),
    "utf16-le-tab-no-bom": lambda rows: excel_lines(rows, "\t").encode("utf-16-le"),
}
SEPARATOR = {"csv-utf8-semicolon": ";", "csv-cp1258-semicolon": ";", "unicode-text-utf16": "\t",
             "csv-utf8-comma-no-bom": ",", "utf16-be-tab": "\t", "utf16-le-tab-no-bom": "\t"}


@pytest.mark.parametrize("form", list(EXCEL_FORMS))
def test_excel_exports_are_graded_and_keep_every_cell(tmp_path, problems, form, capsys):
    raw = EXCEL_FORMS[form]([HEADER] + ROWS)
    src = tmp_path / "lop.csv"
    src.write_bytes(raw)
    out = tmp_path / "graded.csv"
    assert grade(src, problems, out) == 0
    got = output_rows(out, SEPARATOR[form])        # the input's separator is kept
    # the input's own text, exactly (cp1258: decomposed tones as Excel wrote them)
    as_sent = (lambda c: cp1258_bytes(c).decode("cp1258")) if form == "csv-cp1258-semicolon" else (lambda c: c)
    assert got[0] == [as_sent(c) for c in HEADER] + ["score", "max_score", "verdict", "feedback", "expected", "review"]
    assert [row[:5] for row in got] == [[as_sent(c) for c in row] for row in [HEADER] + ROWS]
    assert [row[7] for row in got[1:]] == VERDICTS
    assert unicodedata.normalize("NFC", got[1][0]) == ANH            # not Nguy??n
    err = capsys.readouterr().err
    assert ("cp1258" in err) == (form == "csv-cp1258-semicolon")     # a warning when guessed


def test_delimiter_and_bom_of_the_output_can_be_chosen(tmp_path, problems):
    src = tmp_path / "in.csv"
    src.write_bytes(EXCEL_FORMS["csv-utf8-semicolon"]([HEADER] + ROWS))
    out = tmp_path / "o.csv"
    assert grade(src, problems, out, "--no-bom", "--delimiter", "comma") == 0
    data = out.read_bytes()
    assert not data.startswith(codecs.BOM_UTF8)
    assert data.decode("utf-8").startswith("student,problem,part,answer,lớp,score")


def test_excel_sep_line_is_obeyed(tmp_path, problems):
    src = tmp_path / "in.csv"
    src.write_bytes(b"sep=;\r\n" + excel_lines([HEADER] + ROWS, ";").encode("utf-8"))
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 0
    assert [r[7] for r in output_rows(out, ";")[1:]] == VERDICTS


def test_forced_encoding_latin1(tmp_path, problems):
    rows = [["José Müller", "lambert-abc", "I", "2,1036", "x"]]
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([HEADER[:4] + ["classe"]] + rows, ";").encode("latin-1"))
    out = tmp_path / "o.csv"
    assert grade(src, problems, out, "--encoding", "latin-1") == 0
    assert output_rows(out, ";")[1][0] == "José Müller"


def test_a_file_that_is_neither_utf8_nor_cp1258_is_refused_not_changed(tmp_path, problems, capsys):
    src = tmp_path / "in.csv"
    # 0x81 is undefined in cp1258, and not UTF-8
    src.write_bytes(b"student,problem,part,answer\r\nA\x81,lambert-abc,I,1\r\n")
    out = tmp_path / "o.csv"
    out.write_text("old\n")
    assert grade(src, problems, out) == 2
    assert "line 2" in capsys.readouterr().err and out.read_text() == "old\n"


def test_an_answer_cell_of_any_size_is_read_and_graded_invalid(tmp_path, problems):
    huge = "1+" * 100_000 + "1"                     # 200,001 characters: over csv's 131,072 limit
    rows = [["A", "lambert-abc", "I", huge, ""], ["B", "lambert-abc", "I", "2,1036", ""]]
    src = tmp_path / "in.csv"
    src.write_bytes(codecs.BOM_UTF8 + excel_lines([HEADER] + rows, ";").encode("utf-8"))
    out = tmp_path / "o.csv"
    t0 = time.perf_counter()
    assert grade(src, problems, out) == 0
    assert time.perf_counter() - t0 < 10
    got = output_rows(out, ";")
    assert got[1][3] == huge                         # kept exactly
    assert [r[7] for r in got[1:]] == ["invalid", "correct"]


def test_duplicate_column_names_are_refused(tmp_path, problems, capsys):
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([["student", "problem", "part", "answer", "note", "note"],
                                 ["A", "lambert-abc", "I", "1", "x", "y"]], ",").encode())
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 2
    assert "'note' appears twice" in capsys.readouterr().err and not out.exists()


def test_cells_beyond_the_header_are_kept_in_extra_columns(tmp_path, problems):
    src = tmp_path / "in.csv"
    src.write_bytes(b"student,problem,part,answer\r\nA,lambert-abc,I,\"2,1036\",surplus,more\r\nB,lambert-abc,I,3\r\n")
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 0
    got = output_rows(out, ",")
    assert got[0][:6] == ["student", "problem", "part", "answer", "extra1", "extra2"]
    assert got[1][:6] == ["A", "lambert-abc", "I", "2,1036", "surplus", "more"]
    assert got[2][:6] == ["B", "lambert-abc", "I", "3", "", ""]


INJECTIONS = ['=HYPERLINK("http://evil.example/?"&A1,"click")', "+1+cmd|' /C calc'!A0", "@SUM(1+1)*cmd|' /C calc'!A0",
              "-0,5", "'=1", "\t=1"]


def test_formula_injection_is_neutralised_and_recoverable(tmp_path, problems):
    rows = [[f"=cmd{i}", "lambert-abc", "I", a, "@x"] for i, a in enumerate(INJECTIONS)]
    src = tmp_path / "in.csv"
    src.write_bytes(codecs.BOM_UTF8 + excel_lines([HEADER] + rows, ";").encode("utf-8"))
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 0
    got = output_rows(out, ";")[1:]
    for row_in, row_out in zip(rows, got):
        assert all(not c.startswith(("=", "+", "-", "@", "\t", "\r")) for c in row_out)
        assert [recover(c) for c in row_out[:5]] == row_in
    # graded on what the student wrote: -0,5 is a wrong answer, not a parse failure
    assert got[3][7] == "incorrect"


def test_neutralise_is_the_owasp_rule():
    assert neutralise("=1+1") == "'=1+1" and neutralise("-2") == "'-2" and neutralise("@A") == "'@A"
    assert neutralise("2,1036") == "2,1036" and neutralise("") == ""
    for text in ["=1", "'=1", "''", "plain", "-", "'"]:
        assert recover(neutralise(text)) == text


@pytest.mark.parametrize("make", ["missing", "empty"])
def test_a_missing_or_empty_problems_folder_is_an_error_and_the_output_is_untouched(tmp_path, make, capsys):
    folder = tmp_path / "nope"
    if make == "empty":
        folder.mkdir()
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([HEADER] + ROWS, ";").encode())
    out = tmp_path / "o.csv"
    out.write_text("previous grades\n")
    assert grade(src, folder, out) == 2
    assert out.read_text() == "previous grades\n"
    err = capsys.readouterr().err
    assert str(folder) in err and ("no such folder" in err or "no problem files" in err)


@pytest.mark.allow_error
def test_one_malformed_problem_file_does_not_block_the_class(tmp_path, problems, capsys):
    (problems / "broken.toml").write_text('id = "broken"\ntopic = "lambert"\ntitle = { vi = "x", en = "x" }\n'
                                          '[given]\nnormal = [0, 0, 1]\nkd = "abc"\nlights = []\n', encoding="utf-8")
    (problems / "not-toml.toml").write_text("id = [[[\n", encoding="utf-8")
    rows = [["A", "broken", "I", "1", ""], ["A", "lambert-abc", "I", "2,1036", ""], ["B", "not-toml", "I", "1", ""],
            ["C", "broken@3", "I", "1", ""]]
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([HEADER] + rows, ",").encode())
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 1             # some rows could not be graded
    got = output_rows(out, ",")[1:]
    assert [r[7] for r in got] == ["error", "correct", "error", "error"]
    assert "broken.toml" in got[0][8] and "given.kd" in got[0][8] and "abc" in got[0][8]
    assert "not-toml.toml" in got[2][8] and "bad TOML" in got[2][8]
    assert "could not be graded" in capsys.readouterr().err


@pytest.mark.allow_error
def test_two_files_with_the_same_id_are_an_error_naming_both(tmp_path, problems):
    shutil.copy(problems / "lambert-abc.toml", problems / "copy-of-lambert.toml")
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([HEADER, ["A", "lambert-abc", "I", "2,1036", ""],
                                 ["A", "backface-pyramid-p555", "visible", "AED; CDE; ABE", ""]], ",").encode())
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 1
    got = output_rows(out, ",")[1:]
    assert got[0][7] == "error" and "lambert-abc.toml" in got[0][8] and "copy-of-lambert.toml" in got[0][8]
    assert got[1][7] == "correct"


def test_errors_name_the_output_not_the_temporary_file(tmp_path, problems, capsys):
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([HEADER] + ROWS, ",").encode())
    out = tmp_path / "no" / "such" / "o.csv"
    assert grade(src, problems, out) == 2
    err = capsys.readouterr().err
    assert str(out) in err and ".tmp" not in err


def big_class(path: Path, n: int) -> Path:
    answers = ["2,1036", "2.1", "(7+sqrt(2))/4", "3", "", "2,104"]
    rows = [[f"SV{i:06d}", "lambert-abc", "I", answers[i % len(answers)], ""] for i in range(n)]
    path.write_bytes(codecs.BOM_UTF8 + excel_lines([HEADER] + rows, ";").encode())
    return path


def cli(*args, **kw):
    env = dict(os.environ, PYTHONPATH=str(ROOT), **kw.pop("env", {}))
    return subprocess.Popen([sys.executable, "-m", "solver", *map(str, args)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_while_grading_cleans_up_and_exits_130(tmp_path, problems, sig):
    src = big_class(tmp_path / "in.csv", 200_000)
    out = tmp_path / "o.csv"
    out.write_text("previous grades\n")
    proc = cli("grade", src, "--problems", problems, "-o", out)
    deadline = time.time() + 60
    while not list(tmp_path.glob("o.csv.*.tmp")) and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    assert list(tmp_path.glob("o.csv.*.tmp")), "the run writes a temporary file while it grades"
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert err.strip() == "interrupted"
    assert out.read_text() == "previous grades\n"
    assert not list(tmp_path.glob("*.tmp"))


def test_a_killed_run_s_temporary_file_is_removed_by_the_next_run(tmp_path, problems):
    src = big_class(tmp_path / "in.csv", 200_000)
    out = tmp_path / "o.csv"
    proc = cli("grade", src, "--problems", problems, "-o", out)
    deadline = time.time() + 60
    while not list(tmp_path.glob("o.csv.*.tmp")) and time.time() < deadline:
        time.sleep(0.05)
    proc.kill()                                     # SIGKILL: nothing can be cleaned up now
    proc.communicate(timeout=30)
    assert list(tmp_path.glob("o.csv.*.tmp"))
    small = big_class(tmp_path / "small.csv", 3)
    assert grade(small, problems, out) == 0
    assert not list(tmp_path.glob("*.tmp"))


def test_a_strict_terminal_never_crashes_on_text(tmp_path, problems):
    src = tmp_path / "in.csv"
    src.write_bytes(cp1258_bytes(excel_lines([HEADER] + ROWS, ";")) + b"X\xff\x9f,lambert-abc,I,1\r\n")
    proc = cli("grade", src, "--problems", problems, "-o", tmp_path / "o.csv",
               env={"PYTHONIOENCODING": "ascii:strict", "LC_ALL": "C"})
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "student,score,max_score" in out


def test_memory_does_not_grow_with_the_class(tmp_path, problems):
    import tracemalloc
    note = "ghi chú " * 60            # a long cell, as an exported sheet has: rows must not stay in memory

    def peak(n):
        rows = [[f"SV{i // 4:05d}", "lambert-abc", ("I", "N", "cos.1", "L.1")[i % 4], "2,1036", note] for i in range(n)]
        src = tmp_path / f"in{n}.csv"
        src.write_bytes(codecs.BOM_UTF8 + excel_lines([HEADER] + rows, ";").encode())
        batch.grade_file(str(src), str(problems), str(tmp_path / "o.csv"), "en", show_progress=False)  # warm caches
        tracemalloc.start()
        batch.grade_file(str(src), str(problems), str(tmp_path / "o.csv"), "en", show_progress=False)
        _, top = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        return top, src.stat().st_size
    (small, small_size), (large, large_size) = peak(1_000), peak(8_000)
    # only the per-student summary grows (one line a student): far below the file's growth
    # (reading the class into memory cost about 9x the file size)
    assert large - small < 0.1 * (large_size - small_size)


def test_scattered_rows_of_a_student_are_still_graded_together(tmp_path, problems):
    # A's normal comes last, after B's rows: the V·N row is still graded with error carried forward
    rows = [["A", "backface-pyramid-p555", "faces.AED.VdotN", "29", ""], ["B", "lambert-abc", "I", "2,1036", ""],
            ["B", "lambert-abc", "N", "(1; 1; 1)", ""], ["A", "backface-pyramid-p555", "faces.AED.N", "(1; 2; 3)", ""]]
    src = tmp_path / "in.csv"
    src.write_bytes(excel_lines([HEADER] + rows, ",").encode())
    out = tmp_path / "o.csv"
    assert grade(src, problems, out) == 0
    got = output_rows(out, ",")[1:]
    # N = (1, 2, 3) is wrong (AE × AD = (1, 1, 1)); V·N = (4, 5, 5)·(1, 2, 3) = 29 follows from it
    assert [(r[0], r[7], r[5]) for r in got] == [("A", "partial", "0.8"), ("B", "correct", "1"),
                                                 ("B", "correct", "1"), ("A", "incorrect", "0")]
