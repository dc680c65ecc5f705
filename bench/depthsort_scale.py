"""Benchmark: depth sorting random scenes of tilted triangles, float path and exact path.

    python bench/depthsort_scale.py [N ...]        (default: 50 100 200)

Each scene: N triangles with integer vertices, centres uniform in [0, 100]², sides up to
about 16, each vertex at its own depth (so every triangle is tilted), depths in [0, 100]
(seeded, the same scene every run). Prints per N the float-path and exact solve times of
all parts (best of 3 runs, sympy's cache cleared before each; CPU seconds, the code's own
cost on a shared machine, and wall seconds), the number of steps and splits, and whether
the two paths gave the same draw order and constraints. The issue's target: 200 triangles in under 1 s on the
float path.
"""

from __future__ import annotations

import random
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
    """(best CPU seconds, best wall seconds) of ``fn`` over ``repeat`` runs, and its result.
    CPU time (time.process_time) is the code's own cost on a shared machine; wall time
    grows with the machine's load."""
    cpu, wall = [], []
    for _ in range(repeat):
        clear_cache()
        c0, w0 = time.process_time(), time.perf_counter()
        out = fn()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return min(cpu), min(wall), out


def main(sizes) -> None:
    print(f"{'N':>5} {'float cpu s':>12} {'float wall s':>13} {'exact cpu s':>12} {'exact wall s':>13} "
          f"{'steps':>7} {'splits':>7} {'same order':>11}")
    for n in sizes:
        problem = scene_problem(tilted_triangles(n))
        fc, fw, fl = timed(lambda: solve(problem, exact=False))
        ec, ew, ex = timed(lambda: solve(problem))
        splits = fl.value("splits")
        same = fl.value("draw_order") == ex.value("draw_order") and fl.value("acceptable") == ex.value("acceptable")
        print(f"{n:5d} {fc:12.3f} {fw:13.3f} {ec:12.3f} {ew:13.3f} {len(fl.steps):7d} "
              f"{len(splits) if isinstance(splits, list) else '-':>7} {str(same):>11}")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [50, 100, 200])
