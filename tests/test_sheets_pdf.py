"""A feedback sheet compiled by a real lualatex and read back by pdftotext: Vietnamese text and a
hostile answer come back literally, and TeX writes no file of its own."""

import os
import re
import shutil
from pathlib import Path

import pytest

from solver.classroom.model import GradedRow
from solver.classroom.sheets import write_sheets

from sheets_class import HOSTILE, VECTORS, graded
from test_report_latex import pdf_text


def test_a_sheet_as_pdf_reads_back_as_written(tmp_path):
    for tool in ("lualatex", "pdftotext"):
        if shutil.which(tool) is None:
            if os.environ.get("CI"):
                pytest.fail(f"CI needs {tool} for the PDF tests")
            pytest.skip(f"{tool} is not installed")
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
    for words in ("Phiếu nhận xét bài làm", "Mã sinh viên: SV01", "Tổng điểm: 3/9", "Bài làm: (-6; -2; 5)",
                  "Đáp án: (6; 2; −5)", "chưa trả lời", "Các bước của lời giải", "Tích có hướng", "3,1831"):
        assert words in text, words
    assert not re.search(r"\d\.\d", text.replace("3,1831", ""))       # decimal commas in the steps too
    hostile = " ".join(pdf_text(paths[HOSTILE].with_suffix(".pdf")).split())
    assert hostile.count(" ".join(HOSTILE.split())) >= 2                # the id and the answer
    assert not (tmp_path / "x").exists() and not Path("x").exists()
    files = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
    assert files == sorted([Path("report"), Path("report/students"),
                            *(p.relative_to(tmp_path) for p in paths.values()),
                            *(p.with_suffix(".pdf").relative_to(tmp_path) for p in paths.values())])
