"""The time-versus-error study: ``python -m bench`` writes reports/benchmark.html and .md
(English) and reports/benchmark.vi.html and .vi.md (Vietnamese), with the numbers in
reports/benchmark.json; every number in them comes from this run.

    python -m bench [--quick] [--out reports] [--problems-per-batch 100]

Findings: 1 four ways to compute, per topic, on typical and adversarial batches; 2 incremental
depth along scan lines; 3 shading quality against cost on a sphere; 4 skipping what is not
needed; 5 the renderer against llvmpipe (bench/render_speed.py) and the grader against its own
full path (bench/grade_speed.py), both run as they are, in a subprocess.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def machine() -> dict:
    info = {"platform": platform.platform(), "python": platform.python_version(), "cores": os.cpu_count()}
    try:
        cpu = Path("/proc/cpuinfo").read_text()
        info["cpu"] = next(line.split(":", 1)[1].strip() for line in cpu.splitlines() if line.startswith("model name"))
    except (OSError, StopIteration):
        info["cpu"] = platform.processor() or "?"
    try:
        mem = Path("/proc/meminfo").read_text().split("\n")[0].split()[1]
        info["memory_gb"] = int(mem) / 2 ** 20
    except (OSError, IndexError, ValueError):
        info["memory_gb"] = None
    if hasattr(os, "sched_getaffinity"):
        info["usable_cores"] = len(os.sched_getaffinity(0))
    import matplotlib
    import numba
    import numpy
    import sympy
    info["libraries"] = {"numpy": numpy.__version__, "sympy": sympy.__version__, "numba": numba.__version__,
                         "matplotlib": matplotlib.__version__}
    try:
        info["commit"] = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                        capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        info["commit"] = "?"
    return info


def load() -> list:
    return [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else []


def run_script(args: list, timeout: float) -> dict:
    t0 = time.perf_counter()
    try:
        p = subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=timeout, cwd=ROOT)
        return {"command": "python " + " ".join(args), "ok": p.returncode == 0, "stdout": p.stdout,
                "stderr": p.stderr[-2000:], "seconds": time.perf_counter() - t0}
    except subprocess.TimeoutExpired as err:
        return {"command": "python " + " ".join(args), "ok": False, "stdout": (err.stdout or b"").decode() if isinstance(err.stdout, bytes) else (err.stdout or ""),
                "stderr": f"timed out after {timeout:.0f} s", "seconds": time.perf_counter() - t0}


def run_all(args) -> dict:
    from bench.study import incremental, shading, skipping, topics

    def log(msg):
        print(msg, flush=True)

    results = {"started": datetime.now(timezone.utc).isoformat(timespec="seconds"), "machine": machine(),
               "load_start": load(), "quick": args.quick, "timings": {}}
    steps = [("f1", lambda: topics.run(args.problems_per_batch, log=log)),
             ("f2", lambda: incremental.run(log=log)),
             ("f3", lambda: shading.run(log=log)),
             ("f4", lambda: skipping.run(log=log))]
    for name, fn in steps:
        t0 = time.perf_counter()
        results[name] = fn()
        results["timings"][name] = time.perf_counter() - t0
        log(f"{name}: {results['timings'][name]:.1f} s")
    render_args = ["bench/render_speed.py", "--repeat", "3"] + (["--quick"] if args.quick else [])
    results["render"] = run_script(render_args, timeout=300)
    if not results["render"]["ok"] and not args.quick:
        results["render"] = run_script(["bench/render_speed.py", "--repeat", "3", "--quick"], timeout=200)
    log(f"render_speed: {results['render']['seconds']:.1f} s, ok={results['render']['ok']}")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "grade.json"
        sample, students = (300, 8) if args.quick else (2000, 40)
        g = run_script(["bench/grade_speed.py", "--sample", str(sample), "--students", str(students), "--json", str(out)],
                       timeout=900)
        g["numbers"] = json.loads(out.read_text()) if out.exists() else None
        results["grade"] = g
    log(f"grade_speed: {results['grade']['seconds']:.1f} s, ok={results['grade']['ok']}")
    results["load_end"] = load()
    results["finished"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
    return results


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small batches (a smoke run, a few minutes less)")
    ap.add_argument("--out", default=str(ROOT / "reports"), help="folder for the report (default reports/)")
    ap.add_argument("--problems-per-batch", type=int, default=None, help="finding 1's batch size (default 100)")
    ap.add_argument("--from-json", help="write the report from the numbers of an earlier run instead of running")
    args = ap.parse_args(argv)
    if args.problems_per_batch is None:
        args.problems_per_batch = 24 if args.quick else 100
    t0 = time.perf_counter()
    if args.from_json:
        results = json.loads(Path(args.from_json).read_text(encoding="utf-8"))
    else:
        results = run_all(args)
        results["total_seconds"] = time.perf_counter() - t0
    from bench import write
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "benchmark.json").write_text(json.dumps(results, indent=1, default=float), encoding="utf-8")
    for lang, suffix in (("en", ""), ("vi", ".vi")):
        doc = write.document(results, lang)
        (out / f"benchmark{suffix}.html").write_text(write.report.to_html(doc), encoding="utf-8")
        (out / f"benchmark{suffix}.md").write_text(write.report.to_markdown(doc, write.t("fig_in_html", lang)),
                                                   encoding="utf-8")
    print(f"wrote {out}/benchmark.html, .md, .vi.html, .vi.md and .json in {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
