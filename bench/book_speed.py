"""Benchmark: the solution book of the bundled problems, HTML with figures, and the PDF.

    python bench/book_speed.py [problems/]

Prints, for each language: the time to solve every problem exactly and write the HTML book
with its figures (target: under 3 s on this machine), split into solving, building the
document (figures included) and rendering; then the time to write the LaTeX and compile it
with lualatex (two runs, for the table of contents). A first pass warms imports and the
renderer's compiled kernels (their cache lives on disk), as a second `cgsolve` run would find
them; the sympy cache is cleared before each timed pass.
"""

from __future__ import annotations

import shutil
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sympy.core.cache import clear_cache  # noqa: E402

from solver import load_problem, solve  # noqa: E402
from solver.report.build import build_book  # noqa: E402
from solver.report.render_html import render_html  # noqa: E402
from solver.report.render_latex import compile_pdf, render_latex  # noqa: E402


def html_pass(files, lang):
    clear_cache()
    t0 = time.perf_counter()
    solutions = [solve(load_problem(f)) for f in files]
    t1 = time.perf_counter()
    book = build_book(solutions, lang)
    t2 = time.perf_counter()
    html = render_html(book)
    t3 = time.perf_counter()
    return (t1 - t0, t2 - t1, t3 - t2, t3 - t0), solutions, book, html


def main(folder: str = "problems") -> None:
    files = sorted(Path(folder).glob("*.toml"))
    html_pass(files, "vi")                                   # warm
    for lang in ("vi", "en"):
        runs = [html_pass(files, lang) for _ in range(5)]
        solve_s, build_s, render_s, total = (statistics.median(r[0][i] for r in runs) for i in range(4))
        _, _, book, html = runs[0]
        print(f"{lang}: HTML book of {len(files)} problems, {len(book.documents)} documents, "
              f"{sum(len(d.figures) for d in book.documents)} figures, {len(html) / 1e6:.2f} MB: "
              f"median {total:.2f} s (solve {solve_s:.2f}, document and figures {build_s:.2f}, HTML {render_s:.2f})"
              f" — target < 3 s")
        if shutil.which("lualatex"):
            t0 = time.perf_counter()
            tex, figures = render_latex(book)
            t1 = time.perf_counter()
            pdf = compile_pdf(tex, figures)
            t2 = time.perf_counter()
            print(f"{lang}: LaTeX {t1 - t0:.2f} s, lualatex (2 runs) {t2 - t1:.1f} s, PDF {len(pdf) / 1e6:.2f} MB")
        else:
            print(f"{lang}: no lualatex, PDF not timed")


if __name__ == "__main__":
    main(*sys.argv[1:])
