"""Benchmark: what the class report adds to grading a class (issue 11's target: at most +25 %).

    python bench/report_overhead.py [--rows 100000] [--repeat 2] [--distinct] [--json FILE]

One generated class file, graded twice in the same run on the same rows:

without the report
    ``grade_file`` (read the CSV, grade, write graded.csv), as ``cgsolve grade`` without ``--report``;
with the report
    the same, collecting every graded row (``on_row``), then ``write_report`` (HTML): the
    statistics, the histogram (matplotlib), index.html, stats.csv, gradebook.csv and every
    student's feedback sheet (students/*.html); as ``cgsolve grade … --report DIR``.

The class: an exam of six problems from six topics (lambert-abc, backface-pyramid-p555,
gouraud-rectangle, phong-quad, vectors-slides-operations, zbuffer-two-planes-pixel), every
student answering each of their 31 numeric parts (so about 3,200 students for 100,000 rows),
about half right, a third wrong, the rest unreadable; answers repeated as a class writes them
(``--distinct``: every answer text different), from ``bench/grade_speed.py``'s generator.
Caches (ours and sympy's) are cleared before each timed run; the two runs alternate
``--repeat`` times and the fastest of each is kept (the machine may be shared). Wall-clock and
CPU time are both printed; on a shared machine the CPU time is the steadier of the two (another
session's load stretches one run's wall clock and not the other's), and the time of
``write_report`` alone shows the report's own cost apart from grading's noise. The memory the
report keeps is measured on the last run: the list of graded rows (what ``cgsolve grade
--report`` holds until the report is written) and the report's tally of it.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import grade_speed  # noqa: E402

from solver.classroom.report import tally, write_report  # noqa: E402
from solver.grading.batch import grade_file  # noqa: E402

EXAM = ("lambert-abc", "backface-pyramid-p555", "gouraud-rectangle", "phong-quad", "vectors-slides-operations",
        "zbuffer-two-planes-pixel")


def exam_parts(problems: str) -> list:
    return [p for p in grade_speed.numeric_parts(Path(problems)) if p[0] in EXAM]


def _clocks() -> tuple[float, float]:
    """Wall-clock and this process's CPU time: on a shared machine the CPU time is the steadier
    measure (other sessions' load stretches the wall clock of one run and not the other)."""
    return time.perf_counter(), time.process_time()


def _since(start: tuple[float, float]) -> tuple[float, float]:
    now = _clocks()
    return now[0] - start[0], now[1] - start[1]


def without_report(src: Path, problems: str, out: Path) -> tuple[float, float]:
    grade_speed.clear_caches()
    t0 = _clocks()
    grade_file(str(src), problems, str(out), "vi", show_progress=False)
    return _since(t0)


def with_report(src: Path, problems: str, out: Path, folder: Path) -> tuple[tuple, tuple, list, object]:
    """((wall, CPU) of the whole, (wall, CPU) of the report's own part, the graded rows, the problems)."""
    grade_speed.clear_caches()
    t0 = _clocks()
    rows: list = []
    summary = grade_file(str(src), problems, str(out), "vi", show_progress=False, on_row=rows.append)
    t1 = _clocks()
    write_report(rows, summary.problems, "vi", folder, grader=summary.grader)
    return _since(t0), _since(t1), rows, summary.problems


def deep_size(objects) -> int:
    """Bytes held by ``objects`` and what they reach (strings, tuples, dataclasses, dicts,
    Counters, numpy arrays), each object once."""
    import numpy as np
    seen, total, stack = set(), 0, list(objects)
    while stack:
        obj = stack.pop()
        if id(obj) in seen or obj is None or isinstance(obj, (bool, int, float, type)):
            continue
        seen.add(id(obj))
        total += sys.getsizeof(obj)
        if isinstance(obj, np.ndarray):
            total += obj.nbytes
        elif isinstance(obj, dict):
            stack.extend(obj.keys())
            stack.extend(obj.values())
        elif isinstance(obj, (list, tuple, set, frozenset)):
            stack.extend(obj)
        elif hasattr(obj, "__dataclass_fields__"):
            stack.extend(getattr(obj, name) for name in obj.__dataclass_fields__)
    return total


def tally_size(t) -> int:
    return deep_size([t.students, t.exercises, t.items, t.first, t.not_counted])


def run(rows: int = 100_000, repeat: int = 2, distinct: bool = False, problems: str = "problems") -> dict:
    parts = exam_parts(problems)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        src, warm = tmp / "class.csv", tmp / "warm.csv"
        grade_speed.generate(warm, 200, parts, seed=2)        # imports, templates, matplotlib: paid once
        with_report(warm, problems, tmp / "warm.graded.csv", tmp / "warm-report")
        grade_speed.generate(src, rows, parts, distinct=distinct)
        plain, report, own = [], [], []
        for _ in range(repeat):
            plain.append(without_report(src, problems, tmp / "plain.csv"))
            seconds, writing, graded, problem_set = with_report(src, problems, tmp / "with.csv", tmp / "report")
            report.append(seconds)
            own.append(writing)
        same = (tmp / "plain.csv").read_bytes() == (tmp / "with.csv").read_bytes()
        rows_bytes = deep_size(graded)
        tally_bytes = tally_size(tally(graded, problem_set, "vi"))
        students = len({r.student for r in graded})
        index_bytes = (tmp / "report" / "index.html").stat().st_size
    wall = [min(t[0] for t in runs) for runs in (plain, report, own)]
    cpu = [min(t[1] for t in runs) for runs in (plain, report, own)]
    return {"rows": rows, "students": students, "parts_per_student": len(parts), "distinct": distinct,
            "repeat": repeat, "without_report_s": wall[0], "with_report_s": wall[1],
            "ratio": wall[1] / wall[0], "target_ratio": 1.25, "write_report_s": wall[2],
            "report_share": wall[2] / wall[0],
            "cpu": {"without_report_s": cpu[0], "with_report_s": cpu[1], "ratio": cpu[1] / cpu[0],
                    "write_report_s": cpu[2]}, "graded_csv_identical": same,
            "rows_list_mb": rows_bytes / 2 ** 20, "bytes_per_row": rows_bytes / rows,
            "tally_mb": tally_bytes / 2 ** 20, "index_html_kb": index_bytes / 1024,
            "all_runs": {"without": plain, "with": report, "write_report": own}}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rows", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--distinct", action="store_true", help="every answer text different")
    ap.add_argument("--problems", default=str(Path(__file__).resolve().parents[1] / "problems"))
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    r = run(args.rows, args.repeat, args.distinct, args.problems)
    print(f"{r['rows']} rows, {r['students']} students × {r['parts_per_student']} parts"
          f"{' (every answer distinct)' if r['distinct'] else ''}, best of {r['repeat']}")
    cpu = r["cpu"]
    print(f"grading without the report: {r['without_report_s']:.2f} s wall, {cpu['without_report_s']:.2f} s CPU")
    print(f"grading with the report:    {r['with_report_s']:.2f} s wall, {cpu['with_report_s']:.2f} s CPU")
    print(f"ratio: {r['ratio']:.3f} wall, {cpu['ratio']:.3f} CPU (target ≤ {r['target_ratio']}); "
          f"graded.csv identical: {r['graded_csv_identical']}")
    print(f"of which write_report (statistics, histogram, index.html, the CSVs, the sheets): {r['write_report_s']:.2f} s wall, "
          f"{cpu['write_report_s']:.2f} s CPU ({100 * r['report_share']:.1f} % of grading without it)")
    print(f"kept for the report: the graded rows {r['rows_list_mb']:.1f} MB ({r['bytes_per_row']:.0f} B a row), "
          f"their tally {r['tally_mb']:.1f} MB; index.html {r['index_html_kb']:.0f} KB")
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
