"""Benchmark: solving the bundled problems, exact vs float, in-process and cold.

    python bench/solve_speed.py [problems/]

Prints, per problem and overall: the median in-process time to solve exactly and render
the worked solution (text), the median float-path solve time, the float path's speed-up
(a ratio measured in the same run), and the cold `cgsolve solve` time of one problem.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sympy.core.cache import clear_cache  # noqa: E402

from solver import load_problem, solve  # noqa: E402
from solver.report.text import render_text  # noqa: E402


def median_time(fn, repeat: int = 15) -> float:
    """Median wall time of fn; sympy's result cache is cleared before each run, so a
    repeated problem is solved as if new (its cache would otherwise flatter exact runs)."""
    fn()  # warm imports and templates
    times = []
    for _ in range(repeat):
        clear_cache()
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(folder: str = "problems") -> None:
    files = sorted(Path(folder).glob("*.toml"))
    worked, exact_only, floats = [], [], []
    print(f"{'problem':36} {'worked ms':>10} {'exact ms':>9} {'float ms':>9} {'speed-up':>9}")
    for f in files:
        p = load_problem(f)
        w = median_time(lambda: render_text(solve(p), "vi"))
        e = median_time(lambda: solve(p))
        fl = median_time(lambda: solve(p, exact=False))
        worked.append(w)
        exact_only.append(e)
        floats.append(fl)
        print(f"{p.id:36} {w * 1e3:10.2f} {e * 1e3:9.2f} {fl * 1e3:9.3f} {e / fl:9.1f}")
    print(f"\nmedian over {len(files)} problems: worked solution {statistics.median(worked) * 1e3:.2f} ms, "
          f"exact solve {statistics.median(exact_only) * 1e3:.2f} ms, float solve {statistics.median(floats) * 1e3:.3f} ms, "
          f"float speed-up (median of ratios) {statistics.median(e / fl for e, fl in zip(exact_only, floats)):.1f}x")
    one = str(files[0])
    cold = []
    for _ in range(5):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "solver", "solve", one], check=True, capture_output=True)
        cold.append(time.perf_counter() - t0)
    print(f"cold `python -m solver solve {one}`: median {statistics.median(cold):.3f} s over 5 runs")


if __name__ == "__main__":
    main(*sys.argv[1:])
