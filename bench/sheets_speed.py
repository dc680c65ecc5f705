"""Benchmark: feedback sheets for a large class, in sheets per second.

    python bench/sheets_speed.py [--students 5000] [--variants 40] [--lang vi] [--pdf 3]

The class: every student answers 20 parts of four bundled problems (vectors 7, Lambert 6,
Gouraud 4, Phong 3), most students on their own seeded variant ``ID@S`` (S drawn from
``--variants`` seeds per problem; one student in ten on the original), answers about 60 %
right (the expected answer as the grader writes it), 20 % wrong, 10 % missing and 10 %
unreadable. The class is graded first (its time is printed, not part of the sheets'), then:

warm
    ``write_sheets`` with the grader that graded the class, as ``cgsolve grade --report``
    runs it: the solutions are the grader's, the sheets add the step blocks and the pages.
cold
    ``write_sheets`` with a fresh grader: every variant solved again for its sheets.

Each sheet is one HTML file written atomically into a temporary folder (removed at the end).
``--pdf N`` also times N sheets as PDF: seconds per sheet (lualatex typesets 25 sheets a run,
the PDF is then cut per student).
"""

from __future__ import annotations

import argparse
import random
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from solver.classroom.model import GradedRow  # noqa: E402
from solver.classroom.sheets import write_sheets  # noqa: E402
from solver.grading.batch import ProblemSet, grade_rows  # noqa: E402
from solver.grading.grade import Grader  # noqa: E402

PAPER = (("vectors-slides-operations", 7), ("lambert-abc", 6), ("gouraud-rectangle", 4), ("phong-quad", 3))


def make_class(problems: ProblemSet, students: int, variants: int, seed: int = 1) -> list[dict]:
    rng = random.Random(seed)
    key = Grader("en")
    rows = []
    for i in range(students):
        student = f"SV{i:05d}"
        for pid, n_parts in PAPER:
            name = pid if rng.random() < 0.1 else f"{pid}@{rng.randint(1, variants)}"
            problem = problems.get(name)
            sol = key.solution(problem)
            for part in sol.parts[:n_parts]:
                draw = rng.random()
                if draw < 0.6:
                    answer = key.expected_text(problem, part, sol.answers[part])
                elif draw < 0.8:
                    answer = str(rng.randint(-9, 9))
                elif draw < 0.9:
                    answer = ""
                else:
                    answer = "(1; 2"
                rows.append({"student": student, "problem": name, "part": part, "answer": answer})
    return rows


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--students", type=int, default=5000)
    ap.add_argument("--variants", type=int, default=40)
    ap.add_argument("--lang", choices=("vi", "en"), default="vi")
    ap.add_argument("--pdf", type=int, default=0, help="also compile this many sheets as PDF")
    args = ap.parse_args(argv)

    problems = ProblemSet(ROOT / "problems")
    rows, t_make = timed(lambda: make_class(problems, args.students, args.variants))
    grader = Grader(args.lang)
    results, t_grade = timed(lambda: grade_rows(rows, problems, grader))
    graded = [GradedRow(r["student"], r["problem"], r["part"], r["answer"], res) for r, res in zip(rows, results)]
    n_variants = len({r["problem"] for r in rows})
    print(f"class: {args.students} students, {len(rows)} rows, {n_variants} problems and variants "
          f"(made in {t_make:.1f} s); graded in {t_grade:.1f} s ({len(rows) / t_grade:,.0f} rows/s)")

    tmp = Path(tempfile.mkdtemp(prefix="cgsolve-sheets-bench-"))
    try:
        paths, t_warm = timed(lambda: write_sheets(graded, problems, args.lang, tmp / "warm", grader=grader))
        print(f"warm (the class's grader): {len(paths)} sheets in {t_warm:.1f} s = {len(paths) / t_warm:,.0f} sheets/s"
              f" ({t_warm / t_grade:.0%} of the grading time)")
        paths, t_cold = timed(lambda: write_sheets(graded, problems, args.lang, tmp / "cold"))
        print(f"cold (a fresh grader):     {len(paths)} sheets in {t_cold:.1f} s = {len(paths) / t_cold:,.0f} sheets/s")
        size = sum(p.stat().st_size for p in paths.values()) / len(paths)
        print(f"mean sheet size: {size / 1024:.0f} KiB")
        if args.pdf:
            first = sorted({r.student for r in graded})[:args.pdf]
            subset = [r for r in graded if r.student in first]
            _, t_pdf = timed(lambda: write_sheets(subset, problems, args.lang, tmp / "pdf", pdf=True, grader=grader))
            print(f"PDF: {len(first)} sheets in {t_pdf:.1f} s = {t_pdf / len(first):.2f} s per sheet (HTML included)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
