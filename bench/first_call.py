"""The first call: a cold `cgsolve render` of a bundled problem against a cold `cgsolve solve`.

    python bench/first_call.py [--runs R] [--readonly]

Each run is a new process with an empty compile cache (NUMBA_CACHE_DIR set to a new empty
folder, which numba prefers to every other place), run alternately with `cgsolve solve` of the
same problem so that both meet the same machine load; the table gives the best and the median
wall time and CPU time of each and the ratios of the medians (the target: render within 3x of
solve). Then a frame that is large enough to compile its kernels (a sphere of 65,024
triangles at 512 x 512), with an empty cache and again with the cache it left.

``--readonly``: the package installed without -e (pip install --target, a wheel's files) into
a folder mounted read-only (a private mount namespace: unshare -m, mount --bind -o ro), so
numba cannot write next to the kernels' source; HOME and XDG_CACHE_HOME point to a new folder.
The large frame runs twice: the second must find the machine code the first left in the
user's cache directory, and nothing may be written into the package. Needs root (or user
namespaces) for the mount; the exit status is 1 when the check fails.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = ["backface-pyramid-p555.toml", "zbuffer-three-triangles-16.toml"]
LARGE = ["render", "sphere:256x128", "--size", "512", "512"]


def timed(cmd: list[str], env: dict) -> tuple[float, float]:
    """(wall time, CPU time of the child: user + system) in seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def cold_env(tmp: Path, **extra) -> dict:
    cache = Path(tempfile.mkdtemp(dir=tmp, prefix="numba-cache-"))
    return dict(os.environ, NUMBA_CACHE_DIR=str(cache), **extra)


def first_calls(runs: int, tmp: Path) -> None:
    cli = [sys.executable, "-m", "solver"]
    print("seconds, best / median of the runs; wall time, then CPU time (user + system: what other")
    print("processes on a shared machine do not change); ratio: render / solve of the medians")
    print(f"{'problem':<34} {'solve wall':>12} {'render wall':>12} {'ratio':>6} {'solve CPU':>12} "
          f"{'render CPU':>12} {'ratio':>6}")
    for name in PROBLEMS:
        problem = str(ROOT / "problems" / name)
        solve, render = [], []
        for k in range(runs):
            solve.append(timed(cli + ["solve", problem], cold_env(tmp)))
            render.append(timed(cli + ["render", problem, "-o", str(tmp / f"{k}.png")], cold_env(tmp)))
        cells = []
        for i in (0, 1):
            s, r = [t[i] for t in solve], [t[i] for t in render]
            ms, mr = statistics.median(s), statistics.median(r)
            cells.append(f"{min(s):>5.2f} / {ms:<4.2f} {min(r):>5.2f} / {mr:<4.2f} {mr / ms:>6.2f}")
        print(f"{name:<34} {'  '.join(cells)}")
    env = cold_env(tmp)
    cold = timed(cli + LARGE + ["-o", str(tmp / "large.png")], env)
    warm = timed(cli + LARGE + ["-o", str(tmp / "large.png")], env)
    print(f"{' '.join(LARGE[1:])}: empty cache {cold[0]:.2f} s wall, {cold[1]:.2f} s CPU (compiles its kernels); "
          f"with the cache it left {warm[0]:.2f} s wall, {warm[1]:.2f} s CPU")


def readonly_install(tmp: Path) -> int:
    site, src = tmp / "site", tmp / "src"
    # built from a copy: the build leaves its build/ folder next to the sources, not in the tree
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(".venv", ".git", "build", "*.egg-info",
                                                             "__pycache__", ".hypothesis", "reports"))
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(site), str(src)],
                   check=True)
    if (site / "solver" / "raster" / "kernels.py").is_symlink() or not (site / "solver").is_dir():
        print("not a copy of the package: the test needs a non-editable install")
        return 1
    home = tmp / "home"
    home.mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(HOME=str(home), XDG_CACHE_HOME=str(home / ".cache"), PYTHONPATH=str(site),
               PYTHONDONTWRITEBYTECODE="1")
    run = (f"mount --bind -o ro {site} {site} && cd {tmp} && "
           f"{sys.executable} -c 'import solver, sys; print(solver.__file__, file=sys.stderr)' && "
           + " && ".join(f"/usr/bin/time -f 'time %e %U %S' {sys.executable} -m solver {' '.join(LARGE)} -o {tmp}/ro{k}.png"
                         for k in (1, 2)))
    out = subprocess.run(["unshare", "-m", "sh", "-c", run], env=env, capture_output=True, text=True)
    if out.returncode != 0:
        print(f"read-only run failed: {out.stderr.strip()[-500:]}")
        return 1
    lines = out.stderr.strip().splitlines()
    times = [[float(v) for v in x.split()[1:]] for x in lines if x.startswith("time ")]
    wall, cpu = [t[0] for t in times], [t[1] + t[2] for t in times]
    cached = sorted(str(p.relative_to(home)) for p in home.rglob("*.nbi"))
    written = [p for p in site.rglob("*") if p.suffix in (".nbi", ".nbc")]
    print(f"read-only install ({lines[0]}): {' '.join(LARGE[1:])} first {wall[0]:.2f} s wall, {cpu[0]:.2f} s CPU; "
          f"second {wall[1]:.2f} s wall, {cpu[1]:.2f} s CPU; {len(cached)} kernel index files in the user's cache "
          f"({Path(cached[0]).parent if cached else '-'}), {len(written)} files written into the package")
    return 0 if cached and not written and cpu[1] < cpu[0] else 1


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--readonly", action="store_true", help="also: a non-editable install on a read-only mount")
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="cgsolve-first-call-"))
    try:
        first_calls(args.runs, tmp)
        return readonly_install(tmp) if args.readonly else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
