"""Benchmark: the solution book's figures (solver/report/figures.py) for every bundled problem.

Compared in the same run, on the same problems, with the baseline of drawing the problem's
picture as ``cgsolve solve --figures`` does (scene, render at the scene's own size, PNG);
solutions are solved once beforehand (the book has them), numba and sympy caches warm.

    python bench/figure_speed.py [--repeat 5] [--cpu]

Prints, per topic, the best-of-N time per figure (one language), the baseline's, and the
totals: one language, and both languages sharing one render cache (as the book does).
"""

from __future__ import annotations

import argparse
import io
import sys
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from solver import load_problem, solve  # noqa: E402
from solver.raster import RenderError, render  # noqa: E402
from solver.raster.image import to_rgb  # noqa: E402
from solver.raster.problems import scene_from_problem  # noqa: E402
from solver.report.figures import figures, to_svg  # noqa: E402


def baseline(problem) -> None:
    from PIL import Image
    try:
        scene = scene_from_problem(problem)
    except RenderError:
        return
    frame = render(scene)
    Image.fromarray(to_rgb(frame, scene.mesh.colors)).save(io.BytesIO(), format="PNG")


def book_figures(solution, lang, cache=None) -> int:
    figs = figures(solution, lang, cache)
    for f in figs:
        to_svg(f)
    return len(figs)


def both_languages(solutions) -> None:
    cache: dict = {}
    for s in solutions:
        for lang in ("vi", "en"):
            book_figures(s, lang, cache)


CLOCK = time.perf_counter


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = CLOCK()
        fn()
        times.append(CLOCK() - t)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--cpu", action="store_true",
                    help="CPU time of this process instead of wall time (a machine shared with other jobs)")
    args = ap.parse_args()
    global CLOCK
    CLOCK = time.process_time if args.cpu else time.perf_counter
    solutions = [solve(load_problem(f)) for f in sorted((ROOT / "problems").glob("*.toml"))]
    for s in solutions:                        # warm: numba kernels, sympy caches
        book_figures(s, "vi")
        baseline(s.problem)
    ours, base, count = defaultdict(float), defaultdict(float), defaultdict(int)
    for s in solutions:
        topic = s.problem.topic
        count[topic] += book_figures(s, "vi")
        ours[topic] += best(lambda: book_figures(s, "vi"), args.repeat)
        base[topic] += best(lambda: baseline(s.problem), args.repeat)
    print(f"{'topic':10s} {'figures':>7s} {'ms/figure':>10s} {'baseline ms/problem':>20s}")
    for topic in sorted(ours):
        n = count[topic]
        problems = sum(1 for s in solutions if s.problem.topic == topic)
        if n:
            print(f"{topic:10s} {n:7d} {1e3 * ours[topic] / n:10.1f} {1e3 * base[topic] / problems:20.1f}")
    total, total_base = sum(ours.values()), sum(base.values())
    print(f"all figures (SVG included), one language: {total:.3f} s for {sum(count.values())} figures; "
          f"baseline (--figures pictures): {total_base:.3f} s; ratio {total / total_base:.2f}")
    both = best(lambda: both_languages(solutions), args.repeat)
    print(f"the book's figures in vi and en (one render cache): {both:.3f} s")


if __name__ == "__main__":
    main()
