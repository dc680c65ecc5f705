"""Benchmark: the bounded float path on an exam's variants, one at a time and as one batch.

    python bench/float_batch.py [--variants 200] [--exact-sample 20] [PROBLEM_ID ...]

For each bundled problem named (default: one or two per topic), its variants ``ID@1 … ID@N``
(as ``exam`` makes them: solver.grading.variants, the same decisions as the original) are
solved three ways, CPU time of this process (the machine is shared): exactly (``solve``, on
the first ``--exact-sample`` variants, per variant), by the float path one variant at a time
(``derive``), and by the batched float path (``derive_many``: one traced run per structure,
its tape over numpy arrays). The two float results are asserted equal step for step. Prints
µs per variant and the ratios, measured in the same run (tape: the share of variants filled
from a tape); making the variants is not timed.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sympy.core.cache import clear_cache  # noqa: E402

from solver import floatbatch, load_problem, solve  # noqa: E402
from solver.grading.variants import make_variant  # noqa: E402
from solver.solve import derive, derive_many  # noqa: E402

DEFAULT = ("vectors-slides-operations", "backface-pyramid-p555", "backface-cube-face-table",
           "zbuffer-shared-edge", "depthsort-slides-scene", "lambert-abc", "lambert-point-light-ambient",
           "gouraud-rectangle", "gouraud-mesh-two-faces", "phong-quad")


def cpu(fn):
    clear_cache()
    t0 = time.process_time()
    out = fn()
    return out, time.process_time() - t0


def same(a, b) -> bool:
    key = lambda d: [(n, s.rule, repr(s.value), s.note) for n, s in d.steps.items()]  # noqa: E731
    return key(a) == key(b)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("ids", nargs="*", default=list(DEFAULT))
    ap.add_argument("--variants", type=int, default=200)
    ap.add_argument("--exact-sample", type=int, default=20)
    args = ap.parse_args()
    print(f"{'problem':34s} {'variants':>8s} {'exact µs':>10s} {'derive µs':>10s} {'batch µs':>10s}"
          f" {'batch/exact':>11s} {'batch/derive':>12s} {'tape':>5s}")  # tape: share filled from a tape
    for pid in args.ids:
        problem = load_problem(ROOT / "problems" / f"{pid}.toml")
        original = solve(problem)
        variants = [make_variant(problem, seed, original) for seed in range(1, args.variants + 1)]
        derive_many(variants[:8])            # imports and numpy's first calls, not timed
        k = min(args.exact_sample, len(variants))
        _, t_exact = cpu(lambda: [solve(v) for v in variants[:k]])
        one, t_one = cpu(lambda: [derive(v) for v in variants])
        floatbatch.forget()                  # cold: nothing learnt about this exercise yet
        many, t_many = cpu(lambda: derive_many(variants))
        assert all(same(a, b) for a, b in zip(one, many)), pid
        n = len(variants)
        e, o, m = t_exact / k * 1e6, t_one / n * 1e6, t_many / n * 1e6
        tape = floatbatch.STATS["from_tape"] / n
        print(f"{pid:34s} {n:8d} {e:10.0f} {o:10.1f} {m:10.1f} {e / m:10.1f}× {o / m:11.1f}× {tape:5.0%}")


if __name__ == "__main__":
    main()
