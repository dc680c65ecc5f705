"""The LaTeX solution book compiled by a real lualatex, read back with pdftotext and pdftoppm."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from solver import load_problem, solve
from solver.problem import parse_problem
from solver.report.publish import write_latex, write_pdf

ROOT = Path(__file__).resolve().parents[1]
HOSTILE = r"<script>alert(1)</script> & \input{../../secret} \write18{touch x} $ % # _ { } ~ ^ \ "
SEEDS = ["backface-pyramid-p555", "lambert-abc", "gouraud-rectangle", "zbuffer-two-planes-pixel",
         "depthsort-cycle", "phong-quad", "vectors-slides-operations"]


def _need(tool):
    if shutil.which(tool) is None:
        if os.environ.get("CI"):
            pytest.fail(f"CI needs {tool} for the LaTeX tests")
        pytest.skip(f"{tool} is not installed")


@pytest.fixture(scope="module")
def seed_pdf(tmp_path_factory):
    for tool in ("lualatex", "pdftotext", "pdftoppm"):
        _need(tool)
    folder = tmp_path_factory.mktemp("pdf")
    solutions = [solve(load_problem(ROOT / "problems" / f"{n}.toml")) for n in SEEDS]
    out = {}
    for lang in ("vi", "en"):
        out[lang] = write_pdf(solutions, lang, folder / f"seeds-{lang}.pdf")
    return out


def pdf_text(path: Path) -> str:
    return subprocess.run(["pdftotext", "-enc", "UTF-8", str(path), "-"], capture_output=True, text=True,
                          check=True).stdout


def test_vietnamese_is_searchable_in_the_pdf(seed_pdf):
    text = pdf_text(seed_pdf["vi"])
    for words in ("Đáp số", "nhìn thấy", "Đề bài", "Các mặt nhìn thấy: AED, CDE, ABE", "Lời giải"):
        assert words in text, words
    assert "2,10355" in text                    # I = (7 + √2)/4 ≈ 2,10355 (NOTES.md seed 2)
    assert "5,75" in text                       # I = 23/4 (seed 3)
    assert "Answers" in pdf_text(seed_pdf["en"]) and "2.10355" in pdf_text(seed_pdf["en"])


def test_first_page_is_not_blank(seed_pdf, tmp_path):
    subprocess.run(["pdftoppm", "-png", "-r", "40", "-f", "1", "-l", "1", str(seed_pdf["vi"]), str(tmp_path / "p")],
                   check=True)
    page = np.asarray(Image.open(next(tmp_path.glob("p*.png"))).convert("L"))
    dark = int((page < 128).sum())
    assert dark > 200                            # the title and the contents are printed


def test_figures_are_in_the_pdf(seed_pdf, tmp_path):
    listing = subprocess.run(["pdfimages", "-list", str(seed_pdf["vi"])], capture_output=True, text=True)
    if listing.returncode != 0:
        pytest.skip("pdfimages is not available")
    assert len(listing.stdout.splitlines()) - 2 >= 6     # one raster per figure (vectors has none)


def test_text_from_a_problem_file_prints_literally_and_nothing_runs(tmp_path):
    for tool in ("lualatex", "pdftotext"):
        _need(tool)
    text = (ROOT / "problems" / "lambert-abc.toml").read_text()
    title = HOSTILE.replace("\\", "\\\\").replace('"', '\\"')
    text = text.replace('title = { vi = "Tô bóng Lambert cho tam giác ABC", en = "Lambert shading of triangle ABC" }',
                        f'title = {{ vi = "{title}", en = "{title}" }}')
    sol = solve(parse_problem(text))
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        pdf = write_pdf([sol], "vi", tmp_path / "hostile.pdf")
    finally:
        os.chdir(cwd)
    got = " ".join(pdf_text(pdf).split())
    # the heading (the only place of the title in a one-problem book, which has no contents page) is
    # bold at a large size, where pdftotext does not see the narrow spaces between "{ } ~ ^"
    assert "\\input{../../secret}\\write18{touchx}$%#_{}~^\\" in "".join(got.split())
    assert "<script>alert(1)</script> &" in got
    assert not (tmp_path / "x").exists() and not Path("x").exists()


def test_latex_source_and_its_figures_are_written_beside_it(tmp_path):
    sols = [solve(load_problem(ROOT / "problems" / f"{n}.toml")) for n in ("lambert-abc", "gouraud-rectangle")]
    tex = write_latex(sols, "vi", tmp_path / "book.tex")
    source = tex.read_text()
    assert r"\usepackage[vietnamese]{babel}" in source and "shell" not in source.lower()
    figures = sorted((tmp_path / "book-figures").glob("*.png"))
    assert len(figures) >= 2 and all(f"book-figures/{f.name}" in source for f in figures)


def test_without_tex_the_pdf_format_says_what_to_install(tmp_path):
    env = {**os.environ, "PATH": str(Path(sys.executable).parent)}
    proc = subprocess.run([sys.executable, "-m", "solver", "solve", str(ROOT / "problems" / "lambert-abc.toml"),
                           "--format", "pdf", "-o", str(tmp_path / "b.pdf")], capture_output=True, text=True, env=env)
    assert proc.returncode == 2
    assert "texlive-luatex" in proc.stderr and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "b.pdf").exists()
