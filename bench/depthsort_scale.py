"""Benchmark: depth sorting random scenes of tilted triangles, float path and exact path.

    python bench/depthsort_scale.py [N ...]        (default: 50 100 200)

Each scene: N triangles with integer vertices, centres uniform in [0, 100]², sides up to
about 16, each vertex at its own depth (so every triangle is tilted), depths in [0, 100]
(seeded, the same scene every run). Prints per N the float-path and exact solve times of
all parts (best and median of 3 runs, sympy's cache cleared before each: the machine is
shared, the best run is the code's cost), the number of steps and splits, and whether the
two paths gave the same draw order. The issue's target: 200 triangles in under 1 s on the
float path.
"""

from __future__ import annotations

import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sympy.core.cache import clear_cache  # noqa: E402

from solver import parse_problem, solve  # noqa: E402


def _area2(t) -> int:
    (ax, ay, _), (bx, by, _), (cx, cy, _) = t
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def tilted_triangles(n: int, seed: int = 2026) -> dict:
    rng = random.Random(seed)
    tris = {}
    while len(tris) < n:
        cx, cy, cz = rng.randint(0, 100), rng.randint(0, 100), rng.randint(5, 95)
        t = tuple((cx + rng.randint(-8, 8), cy + rng.randint(-8, 8), cz + rng.randint(-5, 5)) for _ in range(3))
        if _area2(t) != 0:
            tris[f"T{len(tris)}"] = t
    return tris


def scene_problem(tris: dict):
    body = ", ".join(f"{name} = [" + ", ".join(f"[{x}, {y}, {z}]" for x, y, z in t) + "]"
                     for name, t in tris.items())
    text = ('id = "bench"\ntopic = "depthsort"\ntitle = { vi = "b", en = "b" }\n'
            f"[given]\npolygons = {{ {body} }}\n")
    return parse_problem(text)


def timed(fn, repeat: int = 3):
    """(best, median) wall time of ``fn`` and its last result."""
    times = []
    for _ in range(repeat):
        clear_cache()
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times), out


def main(sizes) -> None:
    print(f"{'N':>5} {'float best s':>13} {'float med s':>12} {'exact best s':>13} {'exact med s':>12} "
          f"{'steps':>7} {'splits':>7} {'same order':>11}")
    for n in sizes:
        problem = scene_problem(tilted_triangles(n))
        fb, fm, fl = timed(lambda: solve(problem, exact=False))
        eb, em, ex = timed(lambda: solve(problem))
        splits = fl.value("splits")
        same = fl.value("draw_order") == ex.value("draw_order") and fl.value("acceptable") == ex.value("acceptable")
        print(f"{n:5d} {fb:13.3f} {fm:12.3f} {eb:13.3f} {em:12.3f} {len(fl.steps):7d} "
              f"{len(splits) if isinstance(splits, list) else '-':>7} {str(same):>11}")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [50, 100, 200])
