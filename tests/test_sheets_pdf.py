"""Feedback sheets compiled by a real lualatex (several in one run, the PDF then cut per student)
and read back by pdftotext: Vietnamese text and a hostile answer come back literally, each
student's PDF holds only their sheet, and TeX writes no file of its own."""

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from solver.classroom.model import GradedRow
from solver.classroom.sheets import write_sheets

from sheets_class import HOSTILE, VECTORS, graded
from test_report_latex import pdf_text


def _need_tex():
    for tool in ("lualatex", "pdftotext"):
        if shutil.which(tool) is None:
            if os.environ.get("CI"):
                pytest.fail(f"CI needs {tool} for the PDF tests")
            pytest.skip(f"{tool} is not installed")


def test_a_sheet_as_pdf_reads_back_as_written(tmp_path):
    _need_tex()
    rows, ps, grader = graded("vi")
    wrong = next(r for r in rows if r.student == "SV01" and r.part == "cross")
    rows.append(GradedRow(HOSTILE, VECTORS, "cross", HOSTILE, wrong.result))
    rows = [r for r in rows if r.student in ("SV01", HOSTILE)]
    folder = tmp_path / "report"
    cwd = os.getcwd()
    os.chdir(tmp_path)                      # a \write18 or \openout would land here
    try:
        paths = write_sheets(rows, ps, "vi", folder, pdf=True, grader=grader)
    finally:
        os.chdir(cwd)
    pdf = paths["SV01"].with_suffix(".pdf")
    text = " ".join(pdf_text(pdf).split())
    # a row of the parts' table: quantity, answer as written, verdict, score, expected
    for words in ("Phiếu nhận xét bài làm", "Mã sinh viên: SV01", "Tổng điểm: 3/9", "Bài làm",
                  "(-6; -2; 5) sai 0/1 (6; 2; −5)", "chưa trả lời", "Các bước của lời giải", "Tích có hướng",
                  "3,1831"):
        assert words in text, words
    assert not re.search(r"\d\.\d", text.replace("3,1831", ""))       # decimal commas in the steps too
    hostile = " ".join(pdf_text(paths[HOSTILE].with_suffix(".pdf")).split())
    assert hostile.count(" ".join(HOSTILE.split())) >= 1                # the id, as written
    # the answer, as written, in its column of the parts' table (wrapped: compared without spaces)
    answers = "".join(_column(paths[HOSTILE].with_suffix(".pdf"), "Bài làm", "Kết quả").split())
    assert answers.count("".join(HOSTILE.split())) == 2                  # the rows |a| and a × b
    assert "SV01" not in hostile and "alert" not in text                # one student per file
    assert text.startswith("Phiếu nhận xét bài làm") and hostile.startswith("Phiếu nhận xét bài làm")
    assert not (tmp_path / "x").exists() and not Path("x").exists()
    files = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
    assert files == sorted([Path("report"), Path("report/students"),
                            *(p.relative_to(tmp_path) for p in paths.values()),
                            *(p.with_suffix(".pdf").relative_to(tmp_path) for p in paths.values())])


def _column(pdf: Path, head: str, next_head: str) -> str:
    """The text of one column of a table, read from the PDF's layout: the characters below the
    head ``head``, up to where ``next_head`` starts, on every line after the head's."""
    lines = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True,
                           check=True).stdout.splitlines()
    at = next(k for k, line in enumerate(lines) if head in line and next_head in line)
    start, end = lines[at].index(head), lines[at].index(next_head)
    return "\n".join(line[start:end] for line in lines[at + 1:])


def test_a_sheet_tex_cannot_typeset_costs_only_its_own_pdf(tmp_path, monkeypatch):
    """Should lualatex fail on one sheet of a batch, the others still get their PDF and the
    failure names the student (the failure is simulated: escaping leaves TeX nothing to fail on)."""
    from solver.report import render_latex
    _need_tex()
    rows, ps, grader = graded("vi", [("SV-ok", VECTORS, "len_a", "3"), ("SV-bad", VECTORS, "len_a", "4")])
    real = render_latex.compile_pdf

    def failing_on_bad(tex, files, runs=3):
        if "SV-bad" in tex:
            raise render_latex.TexFailed("lualatex failed:\n! simulated")
        return real(tex, files, runs)
    monkeypatch.setattr(render_latex, "compile_pdf", failing_on_bad)
    with pytest.raises(render_latex.TexFailed, match="SV-bad"):
        write_sheets(rows, ps, "vi", tmp_path, pdf=True, grader=grader)
    students = tmp_path / "students"
    assert sorted(p.name for p in students.iterdir()) == ["SV-bad.html", "SV-ok.html", "SV-ok.pdf"]
    assert "SV-ok" in pdf_text(students / "SV-ok.pdf")
