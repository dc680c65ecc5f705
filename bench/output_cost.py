"""Benchmark: the cost of big outputs, solving and writing JSON, time and peak memory.

    python bench/output_cost.py [backface|gouraud|all]

Cases (each measured in a fresh process, so its peak resident memory is its own):
  backface  a height-field mesh of 16,384 triangles (129 × 65 integer points, heights
            (i·j) mod 7) seen from the eye (64, 32, 100): load, exact solve, JSON
            (written as `cgsolve solve --format json` writes it, to a stream that counts it);
  gouraud   the seed rectangle's intensities at 100,000 points to shade (a 400 × 250 grid
            inside the unit square): load, exact solve, JSON.
Both are larger than a problem file may be (300,000 characters, 128 faces, 64 points to
shade: README "Limits"): the bench lifts those limits in its own process. Prints per stage the CPU seconds of the process (time.process_time: on a shared machine the
code's own cost; wall time is longer under load), the JSON size and the peak resident set
size (ru_maxrss) of the process.
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def backface_text(nx: int = 128, ny: int = 64) -> str:
    pts = {f"P{i}_{j}": (i, j, (i * j) % 7) for i in range(nx + 1) for j in range(ny + 1)}
    faces = []
    for i in range(nx):
        for j in range(ny):
            a, b, c, d = f"P{i}_{j}", f"P{i + 1}_{j}", f"P{i + 1}_{j + 1}", f"P{i}_{j + 1}"
            faces += [[a, b, c], [a, c, d]]
    points = ", ".join(f"{n} = [{x}, {y}, {z}]" for n, (x, y, z) in pts.items())
    face_list = ", ".join("[" + ", ".join(f'"{n}"' for n in f) + "]" for f in faces)
    return ('id = "bench-backface"\ntopic = "backface"\ntitle = { vi = "b", en = "b" }\n[given]\n'
            f"points = {{ {points} }}\nfaces = [{face_list}]\neye = [64, 32, 100]\n")


def gouraud_text(nx: int = 400, ny: int = 250) -> str:
    pts = ", ".join(f'P{i}_{j} = ["{2 * i + 1}/{2 * nx}", "{2 * j + 1}/{2 * ny}"]'
                    for i in range(nx) for j in range(ny))
    return ('id = "bench-gouraud"\ntopic = "gouraud"\ntitle = { vi = "b", en = "b" }\n[given]\n'
            'polygon = { A = [0, 0], B = [1, 0], C = [1, 1], D = [0, 1] }\n'
            'intensities = { A = 8, B = 9, C = 2, D = 4 }\n'
            f"points = {{ {pts} }}\n")


def run_case(name: str) -> None:
    """In this process: time each stage, then print one JSON line."""
    from solver import parse_problem, solve
    from solver.report import jsonout
    import solver.problem
    # Problem files are limited in size and entry counts at load (README, Limits); these cases
    # are bigger on purpose (what a mesh built in Python costs): lift the limits in this process.
    solver.problem.MAX_FILE_CHARS = max(getattr(solver.problem, "MAX_FILE_CHARS", 0), 10 ** 8)
    for limits in getattr(solver.problem, "SIZE_LIMITS", {}).values():    # entry counts too
        limits.clear()
    text = {"backface": backface_text, "gouraud": gouraud_text}[name]()
    times = {}
    t0 = time.process_time()
    problem = parse_problem(text)
    times["load"] = time.process_time() - t0
    t0 = time.process_time()
    solution = solve(problem)
    times["solve"] = time.process_time() - t0
    sink = _Counter()
    t0 = time.process_time()
    write = getattr(jsonout, "write_json", None)
    if write is not None:                          # what `cgsolve solve --format json` does
        write(jsonout.to_json(solution, for_writing=True), sink)
    else:                                          # before write_json existed (the baseline)
        json.dump(jsonout.to_json(solution), sink, ensure_ascii=False, indent=2)
    times["json"] = time.process_time() - t0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps({"case": name, **{k: round(v, 3) for k, v in times.items()},
                      "json_mb": round(sink.chars / 2**20, 1), "peak_rss_mb": round(rss)}))


class _Counter:
    """A text stream that only counts what is written (like stdout sent to a file)."""

    def __init__(self):
        self.chars = 0

    def write(self, text: str) -> None:
        self.chars += len(text)


def main(which: str = "all") -> None:
    cases = ["backface", "gouraud"] if which == "all" else [which]
    print(f"{'case':10} {'load cpu s':>11} {'solve cpu s':>12} {'json cpu s':>11} {'json MB':>8} {'peak RSS MB':>12}")
    for name in cases:
        line = subprocess.run([sys.executable, __file__, "--case", name], check=True,
                              capture_output=True, text=True).stdout.strip().splitlines()[-1]
        r = json.loads(line)
        print(f"{name:10} {r['load']:11.2f} {r['solve']:12.2f} {r['json']:11.2f} {r['json_mb']:8.1f} {r['peak_rss_mb']:12d}")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--case":
        run_case(sys.argv[2])
    else:
        main(*sys.argv[1:])
