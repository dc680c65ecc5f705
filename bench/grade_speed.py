"""Benchmark: the grader's fast path against its full path, on the same rows, verdicts equal.

    python bench/grade_speed.py [--sample 2000] [--students 40] [--repeat 1] [--json FILE]

Three class files, each graded end to end as ``cgsolve grade`` does (read the CSV, grade,
write graded.csv; with ``--report``-style runs also the class report and every sheet):

repeated answers
    ``--sample`` rows over the bundled problems' numeric parts, each row its own student,
    right and wrong answers drawn from a few texts per part, as a class writes them;
every answer distinct
    the same size, every answer text different (the grader's memo of repeated answers
    cannot help: its speed on new work);
a variant exam
    ``--students`` students, six problems, each student's own numbers: ``cgsolve exam
    --no-pdf`` then answers.csv filled from each student's key, a quarter of the boxes wrong
    (``bench/exam_class.py``).

Ours runs with ``--jobs 1`` and ``--jobs 2``, with and without the report. The baseline is
the grader's full path (``grade_file(full=True)``): every variant searched again from its seed
(its file unread), every named mistake a whole re-run, one process; it grades the same rows,
and its graded.csv (and report) must be the same bytes as ours, or the benchmark stops. Caches
(ours, and sympy's) are cleared before every timed run; each run is repeated ``--repeat``
times and the fastest kept. Times are wall seconds and CPU seconds (this process's and its
worker processes'; the machine may be shared: the load average is printed with them, and
the CPU columns are the ones to compare); cells are answer rows. The table is Markdown.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import random
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import sympy as sp  # noqa: E402
from sympy.core.cache import clear_cache  # noqa: E402

from solver import load_problem, solve  # noqa: E402
from solver.grading.batch import grade_file  # noqa: E402
from solver.grading.grade import GradingConfig, part_kind  # noqa: E402

INVALID = ["2..1", "abc", "(1+2", "sqrt(", "1/0", "√", "2 3", "x^2", "=1"]
INVALID_DISTINCT = ["{v}..{i}", "abc{i}", "(1+{i}", "sqrt({i}", "{i}/0", "√{i}", "{i} {j}", "x^{i}", "={i}"]


def numeric_parts(folder: Path):
    """(problem id, part, exact value, float value, tolerance) of every numeric part."""
    out = []
    for f in sorted(folder.glob("*.toml")):
        p = load_problem(f)
        try:
            sol = solve(p)
        except Exception:   # noqa: BLE001 - the benchmark skips problems it cannot use
            continue
        tol = GradingConfig.of(p).tolerance
        for part, v in sol.answers.items():
            if part_kind(part, v, p) == "number" and getattr(v, "is_number", False):
                out.append((p.id, part, v, float(v), (tol.rtol, tol.atol)))
    return out


def answer_text(rng, i: int, n_parts: int, value: float, exact, distinct: bool, wrong_texts: dict, key) -> str:
    r = rng.random()
    if r < 0.5:
        if not distinct:
            return f"{value:.6g}" if rng.random() < 0.7 else sp.sstr(exact)
        # a right answer with its own number of decimals (a part's k-th row gets 6 + k)
        return f"{value:.{6 + i // n_parts}f}"
    if r < 0.83:
        if distinct:
            return f"{value * rng.uniform(1.1, 3) + 1 + i * 1e-6:.12g}"
        return wrong_texts.setdefault(key + (rng.randint(0, 20),), f"{value * rng.uniform(1.1, 3) + 1:.4g}")
    if distinct:
        return rng.choice(INVALID_DISTINCT).format(i=i, j=i + 1, v=f"{value:.4g}")
    return rng.choice(INVALID)


def generate(path: Path, rows: int, parts, seed: int = 1, distinct: bool = False, own_students: bool = False) -> int:
    """Write a class file; return how many distinct (problem, part, answer) keys it holds."""
    rng = random.Random(seed)
    wrong_texts: dict = {}
    keys = set()
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        for i in range(rows):
            pid, part, exact, value, _ = parts[i % len(parts)]
            student = f"SV{i:06d}" if own_students else f"SV{i // len(parts):05d}"
            answer = answer_text(rng, i, len(parts), value, exact, distinct, wrong_texts, (pid, part))
            keys.add((pid, part, answer))
            w.writerow([student, pid, part, answer])
    return len(keys)


def clear_caches() -> None:
    """sympy's cache and every functools cache of the solver (a timed run starts cold)."""
    clear_cache()
    for name, module in list(sys.modules.items()):
        if name == "solver" or name.startswith("solver."):
            for obj in list(vars(module).values()):
                if callable(getattr(obj, "cache_clear", None)):
                    obj.cache_clear()


def _cpu() -> float:
    """CPU seconds of this process and of its finished children (the --jobs workers)."""
    import resource
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def grade_once(src: Path, problems: str, out: Path, *, jobs: int = 1, full: bool = False,
               report: Path | None = None) -> tuple[float, float]:
    """(wall, CPU) seconds of one ``cgsolve grade`` run (with the report when ``report``), caches
    cold; the CPU time counts the worker processes (a pool's are finished when it returns)."""
    from solver.classroom.report import write_report
    clear_caches()
    rows = [] if report is not None else None
    t0, c0 = time.perf_counter(), _cpu()
    summary = grade_file(str(src), problems, str(out), "vi", show_progress=False, jobs=jobs, full=full,
                         on_row=rows.append if rows is not None else None)
    if report is not None:
        write_report(rows, summary.problems, "vi", report, grader=summary.grader, names=summary.names)
    return time.perf_counter() - t0, _cpu() - c0


def _files(folder: Path) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def measure(name: str, src: Path, problems: str, tmp: Path, repeat: int) -> dict:
    """Ours (jobs 1 and 2, with and without the report) and the baseline on one class file."""
    with src.open(encoding="utf-8-sig") as fh:
        cells = sum(1 for _ in csv.DictReader(fh))
    runs, outputs = {}, {}
    for label, kwargs in (("baseline", {"full": True}), ("jobs1", {"jobs": 1}), ("jobs2", {"jobs": 2})):
        for with_report in (False, True):
            key = f"{label}{'_report' if with_report else ''}"
            out, rep = tmp / f"{name}.{key}.csv", (tmp / f"{name}.{key}.report" if with_report else None)
            seconds, cpu = min(grade_once(src, problems, out, report=rep, **kwargs) for _ in range(repeat))
            outputs[key] = (out.read_bytes(), _files(rep) if rep else None)
            runs[key] = {"seconds": seconds, "cells_per_s": cells / seconds, "ms_per_cell": 1000 * seconds / cells,
                         "cpu_seconds": cpu, "cpu_ms_per_cell": 1000 * cpu / cells}
    for key, (graded, report) in outputs.items():       # the same bytes, or the numbers mean nothing
        base = outputs["baseline_report" if report is not None else "baseline"]
        assert graded == base[0], f"{name}: {key}'s graded.csv differs from the baseline's"
        assert report == base[1], f"{name}: {key}'s report differs from the baseline's"
    with (tmp / f"{name}.jobs1.csv").open(encoding="utf-8-sig") as fh:
        verdicts = Counter(row["verdict"] for row in csv.DictReader(fh))
    speedup = {f"{k}{s}": runs[f"baseline{s}"]["seconds"] / runs[f"{k}{s}"]["seconds"]
               for s in ("", "_report") for k in ("jobs1", "jobs2")}
    cpu_speedup = {f"{k}{s}": runs[f"baseline{s}"]["cpu_seconds"] / runs[f"{k}{s}"]["cpu_seconds"]
                   for s in ("", "_report") for k in ("jobs1", "jobs2")}
    return {"cells": cells, "verdicts": dict(verdicts), "runs": runs, "speedup": speedup, "cpu_speedup": cpu_speedup}


def run(sample: int = 2000, students: int = 40, problems: str = "problems", repeat: int = 1) -> dict:
    import exam_class
    parts = numeric_parts(Path(problems))
    result = {"parts": len(parts), "sample": sample, "students": students, "repeat": repeat,
              "load_before": os.getloadavg()[0]}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        warm = tmp / "warm.csv"                      # imports, templates, compiled code: paid once, not timed
        generate(warm, 50, parts, seed=2, own_students=True)
        grade_once(warm, problems, tmp / "warm.out.csv", report=tmp / "warm.report")
        rep, dis = tmp / "repeated.csv", tmp / "distinct.csv"
        generate(rep, sample, parts, own_students=True)
        generate(dis, sample, parts, distinct=True, own_students=True)
        folder, filled = exam_class.build(tmp / "variant-exam", students)
        result["repeated"] = measure("repeated", rep, problems, tmp, repeat)
        result["distinct"] = measure("distinct", dis, problems, tmp, repeat)
        result["variant_exam"] = measure("variant_exam", filled, str(folder / "problems"), tmp, repeat)
    result["load_after"] = os.getloadavg()[0]
    return result


LABELS = {"repeated": "repeated answers", "distinct": "every answer distinct", "variant_exam": "a variant exam"}
RUNS = (("baseline", "baseline (full path, 1 process)"), ("jobs1", "ours --jobs 1"), ("jobs2", "ours --jobs 2"))


def report(r: dict) -> str:
    """A Markdown table per class file: wall and CPU (the workers' included) side by side."""
    lines = [f"load average {r['load_before']:.1f} before, {r['load_after']:.1f} after (2 cores: above 2, "
             f"wall times are shared, read the CPU columns); best of {r['repeat']} (by wall); graded.csv and "
             "the report equal to the baseline's"]
    for name, label in LABELS.items():
        c = r[name]
        lines += ["", f"{label}: {c['cells']} cells, verdicts {c['verdicts']}", "",
                  "| run | output | wall s | cells/s | ms/cell | CPU s | CPU ms/cell | × baseline (CPU) |",
                  "|---|---|---:|---:|---:|---:|---:|---:|"]
        for key, what in RUNS:
            for s, rep in (("", "grade"), ("_report", "grade + report")):
                run_ = c["runs"][key + s]
                ratio = f"{c['cpu_speedup'][key + s]:.1f}×" if key != "baseline" else ""
                lines.append(f"| {what} | {rep} | {run_['seconds']:.2f} | {run_['cells_per_s']:,.0f} | "
                             f"{run_['ms_per_cell']:.2f} | {run_['cpu_seconds']:.2f} | {run_['cpu_ms_per_cell']:.2f} | {ratio} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sample", type=int, default=2000, help="rows of the repeated and distinct class files")
    ap.add_argument("--students", type=int, default=40, help="students of the variant exam (six problems)")
    ap.add_argument("--rows", type=int, help=argparse.SUPPRESS)       # the study's old option: ignored
    ap.add_argument("--problems", default="problems")
    ap.add_argument("--repeat", type=int, default=1, help="timed runs of each (the best is kept)")
    ap.add_argument("--json", help="also write the numbers to this JSON file")
    args = ap.parse_args(argv)
    r = run(args.sample, args.students, args.problems, args.repeat)
    print(report(r))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
