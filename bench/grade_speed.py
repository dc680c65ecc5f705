"""Benchmark: grading a generated class file, against a sympy baseline in the same run.

    python bench/grade_speed.py [--rows 100000] [--baseline-rows 2000]

Generates a long CSV (student,problem,part,answer) over the bundled problems' numeric
parts: about half right, a third wrong, the rest invalid; grades it end to end (read CSV,
grade, write CSV) with ``solver.grading.batch.grade_file`` on one core, then grades a
sample of the same rows with a baseline that parses with ``sympy.parse_expr`` and compares
with ``simplify(a - b) == 0``, and prints both rates and their ratio.

The baseline exists only here, on generated text, to measure against: the project's own
code never parses text with parse_expr or sympify.
"""

from __future__ import annotations

import argparse
import csv
import random
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sympy as sp  # noqa: E402

from solver import load_problem, solve  # noqa: E402
from solver.grading.batch import grade_file  # noqa: E402
from solver.grading.grade import part_kind  # noqa: E402

INVALID = ["2..1", "abc", "(1+2", "sqrt(", "1/0", "__import__('os')", "√", "2 3", "x^2", "=1"]


def numeric_parts(folder: Path):
    out = []
    for f in sorted(folder.glob("*.toml")):
        p = load_problem(f)
        try:
            sol = solve(p)
        except Exception:   # noqa: BLE001 - the benchmark skips problems it cannot use
            continue
        for part, v in sol.answers.items():
            if part_kind(part, v, p) == "number" and getattr(v, "is_number", False):
                out.append((p.id, part, v, float(v)))
    return out


def generate(path: Path, rows: int, parts, seed: int = 1, distinct: bool = False) -> None:
    """``distinct``: every wrong answer is a new number (no two rows alike), the worst case
    for the grader's memo of repeated answers."""
    rng = random.Random(seed)
    wrong_texts = {}
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        for i in range(rows):
            pid, part, exact, value = parts[i % len(parts)]
            student = f"SV{i // len(parts):05d}"
            r = rng.random()
            if r < 0.5:
                answer = f"{value:.6g}" if rng.random() < 0.7 else sp.sstr(exact)
            elif r < 0.83:
                key = (pid, part, i if distinct else rng.randint(0, 20))
                answer = wrong_texts.setdefault(key, f"{value * rng.uniform(1.1, 3) + 1:.{8 if distinct else 4}g}")
            else:
                answer = rng.choice(INVALID)
            w.writerow([student, pid, part, answer])


def baseline(path: Path, parts, limit: int) -> tuple[int, float]:
    """parse_expr + simplify(a - b) == 0 for each row (the naive grader)."""
    from sympy.parsing.sympy_parser import parse_expr, standard_transformations, implicit_multiplication_application
    expected = {(pid, part): exact for pid, part, exact, _ in parts}
    tr = standard_transformations + (implicit_multiplication_application,)
    n = 0
    t0 = time.perf_counter()
    with path.open(encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            if n >= limit:
                break
            n += 1
            try:
                a = parse_expr(row["answer"].replace("^", "**").replace(",", "."), transformations=tr)
                _ = sp.simplify(a - expected[(row["problem"], row["part"])]) == 0
            except Exception:   # noqa: BLE001 - invalid rows count as graded
                pass
    return n, time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=100_000)
    ap.add_argument("--baseline-rows", type=int, default=2000)
    ap.add_argument("--problems", default="problems")
    ap.add_argument("--distinct", action="store_true", help="every wrong answer different")
    args = ap.parse_args()
    parts = numeric_parts(Path(args.problems))
    with tempfile.TemporaryDirectory() as tmp:
        src, out = Path(tmp) / "class.csv", Path(tmp) / "graded.csv"
        generate(src, args.rows, parts, distinct=args.distinct)
        t0 = time.perf_counter()
        summary = grade_file(str(src), args.problems, str(out), "vi", show_progress=False)
        ours = time.perf_counter() - t0
        verdicts = {}
        for counter in summary.parts.values():
            for k, v in counter.items():
                verdicts[k] = verdicts.get(k, 0) + v
        n_base, t_base = baseline(src, parts, args.baseline_rows)
    ours_rate, base_rate = args.rows / ours, n_base / t_base
    print(f"rows: {args.rows} over {len(parts)} numeric parts; verdicts: {verdicts}")
    print(f"cgsolve grade (end to end): {ours:.2f} s, {ours_rate:,.0f} rows/s")
    print(f"baseline parse_expr + simplify: {n_base} rows in {t_base:.2f} s, {base_rate:,.0f} rows/s")
    print(f"ratio: {ours_rate / base_rate:.1f}x")


if __name__ == "__main__":
    main()
