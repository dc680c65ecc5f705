"""An exam paper and its answer key: one TeX run against the book's three, in the same run.

    python bench/exam_tex_runs.py [--students N] [--repeat R]

The book compiles three times because its contents move every page; a paper and the key have
no contents and no cross-reference, so ``cgsolve exam`` compiles once. This prints, for one
paper and for the key of N students (three bundled problems, figures in the key), the best wall
time of R compilations with one run and with three, alternated so that both meet the same
machine load, and whether the PDFs are the same bytes (they must be: else one run is not enough).

``--batch N`` then times N papers typeset one TeX run each against PDF_BATCH to a run and cut
per student (:mod:`solver.classroom.pdfs`), on the same papers in the same run.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from solver.classroom import exam, paper  # noqa: E402
from solver.report.render_latex import compile_pdf  # noqa: E402

PROBLEMS = ("vectors-slides-operations", "lambert-abc", "backface-pyramid-p555")


def _sources(students: int) -> dict[str, tuple[str, dict]]:
    originals, _ = exam.load_originals([ROOT / "problems" / f"{n}.toml" for n in PROBLEMS])
    roster = [exam.Student(f"SV{k:03d}", f"Nguyễn Văn {k}", k + 1) for k in range(students)]
    plan = exam.plan_exam(originals, roster, 2026, "vi")
    _, key, files = paper.render_key(plan)
    return {"paper": (paper.paper_latex(paper.paper_document(plan, roster[0])), {}), "key": (key, files)}


def _papers(students: int) -> list:
    originals, _ = exam.load_originals([ROOT / "problems" / f"{n}.toml" for n in PROBLEMS])
    roster = [exam.Student(f"SV{k:03d}", f"Nguyễn Văn {k}", k + 1) for k in range(students)]
    plan = exam.plan_exam(originals, roster, 2026, "vi")
    return [paper.paper_document(plan, s) for s in roster]


def batched_papers(students: int, folder: Path) -> tuple[float, float]:
    """Seconds for ``students`` papers: one TeX run each, then PDF_BATCH to a run."""
    docs = _papers(students)
    t = time.perf_counter()
    for d in docs:
        compile_pdf(paper.paper_latex(d), {}, runs=1)
    alone = time.perf_counter() - t
    t = time.perf_counter()
    failed = paper.write_paper_pdfs([(folder / f"{d.student}.pdf", d) for d in docs])
    assert not failed
    return alone, time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--students", type=int, default=3)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--batch", type=int, default=0, metavar="N", help="also time N papers, alone and batched")
    args = ap.parse_args()
    print(f"{'document':8} {'1 run (s)':>10} {'3 runs (s)':>11} {'ratio':>6}  same bytes")
    for name, (tex, files) in _sources(args.students).items():
        best, pdfs = {1: float("inf"), 3: float("inf")}, {}
        for _ in range(args.repeat):
            for runs in (1, 3):
                t = time.perf_counter()
                pdfs[runs] = compile_pdf(tex, files, runs=runs)
                best[runs] = min(best[runs], time.perf_counter() - t)
        print(f"{name:8} {best[1]:10.2f} {best[3]:11.2f} {best[3] / best[1]:6.2f}  {pdfs[1] == pdfs[3]}")
    if args.batch:
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            alone, batched = batched_papers(args.batch, Path(tmp))
        print(f"{args.batch} papers: {alone:.2f} s one run each, {batched:.2f} s batched "
              f"({alone / args.batch:.2f} s and {batched / args.batch:.2f} s a paper)")


if __name__ == "__main__":
    main()
