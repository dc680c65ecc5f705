"""Mutation testing of the modules whose tests once accepted a crash (issue 19).

    python -m bench.mutation [--sample 60] [--seed 19] [--module topics/backface.py ...] [--timeout 300]

A small AST mutator of our own (mutmut 3 copies the whole tree and runs every mutant of a
module; here 60 are sampled per module, seeded, so a run is affordable on a shared machine):
each mutant changes one operator or constant — a comparison (< ↔ <=, == ↔ !=, in ↔ not in), an
arithmetic operator (+ ↔ −, * ↔ /), and ↔ or, a `not` dropped, True ↔ False, a number n → n + 1,
a returned value → None. The repository is copied once to a temporary folder; each mutant is
written there and the module's own test files run with ``-x`` (stop at the first failure) under
``CI`` (derandomized property tests). A mutant is *killed* when the tests fail (or time out), and
*survives* when they pass. Prints killed/survived per module, then each survivor (line, change)
for a reader to judge: a survivor that cannot change any result is *equivalent* (README lists
the ones found). It costs one pytest run per mutant: at most once or twice on a shared machine.
"""

from __future__ import annotations

import argparse
import ast
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# module (under solver/) → the test files that exercise it
MODULES = {
    "topics/backface.py": ["tests/test_backface.py", "tests/test_no_internal_error.py", "tests/test_untested_branches.py"],
    "topics/lambert.py": ["tests/test_lambert.py", "tests/test_untested_branches.py", "tests/test_no_internal_error.py"],
    "grading/kinds.py": ["tests/test_grading_kinds.py", "tests/test_grading_compare.py", "tests/test_grading_parse.py",
                         "tests/test_untested_branches.py"],
    "classroom/stats.py": ["tests/test_class_stats.py", "tests/test_untested_branches.py"],
    "grading/compare.py": ["tests/test_grading_compare.py", "tests/test_grading_credit.py",
                           "tests/test_untested_branches.py"],
    "grading/working.py": ["tests/test_grading_reading.py", "tests/test_grading_working_hostile.py",
                           "tests/test_untested_branches.py"],
}

_SWAP_CMP = {ast.Lt: ast.LtE, ast.LtE: ast.Lt, ast.Gt: ast.GtE, ast.GtE: ast.Gt, ast.Eq: ast.NotEq,
             ast.NotEq: ast.Eq, ast.In: ast.NotIn, ast.NotIn: ast.In, ast.Is: ast.IsNot, ast.IsNot: ast.Is}
_SWAP_BIN = {ast.Add: ast.Sub, ast.Sub: ast.Add, ast.Mult: ast.Div, ast.Div: ast.Mult, ast.FloorDiv: ast.Mult,
             ast.Mod: ast.FloorDiv, ast.Pow: ast.Mult}


@dataclass(frozen=True)
class Site:
    index: int          # the node's place in ast.walk order
    line: int
    what: str           # the change, as a reader reads it


def _is_docstring(node, parents) -> bool:
    parent = parents.get(node)
    return isinstance(parent, ast.Expr) and isinstance(node, ast.Constant) and isinstance(node.value, str)


def sites(tree: ast.AST) -> list[Site]:
    """Every place one mutation can be made."""
    parents = {child: node for node in ast.walk(tree) for child in ast.iter_child_nodes(node)}
    out = []
    for i, node in enumerate(ast.walk(tree)):
        line = getattr(node, "lineno", 0)
        if isinstance(node, ast.Compare) and type(node.ops[0]) in _SWAP_CMP:
            out.append(Site(i, line, f"{type(node.ops[0]).__name__} → {_SWAP_CMP[type(node.ops[0])].__name__}"))
        elif isinstance(node, ast.BinOp) and type(node.op) in _SWAP_BIN:
            out.append(Site(i, line, f"{type(node.op).__name__} → {_SWAP_BIN[type(node.op)].__name__}"))
        elif isinstance(node, ast.BoolOp):
            out.append(Site(i, line, "and ↔ or"))
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            out.append(Site(i, line, "not dropped"))
        elif isinstance(node, ast.Constant) and isinstance(node.value, bool):
            out.append(Site(i, line, f"{node.value} → {not node.value}"))
        elif isinstance(node, ast.Constant) and type(node.value) in (int, float) and not _is_docstring(node, parents):
            out.append(Site(i, line, f"{node.value!r} → {node.value + 1!r}"))
        elif isinstance(node, ast.Return) and node.value is not None:
            out.append(Site(i, line, "return value → None"))
    return out


def mutate(tree: ast.AST, site: Site) -> str:
    """The module's source with the one change of ``site``."""
    node = next(n for i, n in enumerate(ast.walk(tree)) if i == site.index)
    saved = {k: getattr(node, k) for k in node._fields}
    if isinstance(node, ast.Compare):
        node.ops = [_SWAP_CMP[type(node.ops[0])]()] + node.ops[1:]
    elif isinstance(node, ast.BinOp):
        node.op = _SWAP_BIN[type(node.op)]()
    elif isinstance(node, ast.BoolOp):
        node.op = ast.Or() if isinstance(node.op, ast.And) else ast.And()
    elif isinstance(node, ast.UnaryOp):
        node.op = ast.UAdd()     # +x of a bool is its int: truthiness kept, the negation gone
    elif isinstance(node, ast.Constant):
        node.value = (not node.value) if isinstance(node.value, bool) else node.value + 1
    elif isinstance(node, ast.Return):
        node.value = ast.Constant(None)
    try:
        return ast.unparse(tree)
    finally:
        for k, v in saved.items():
            setattr(node, k, v)


def run_tests(work: Path, tests: list[str], timeout: float) -> str:
    """killed, survived or timeout (counted as killed: a mutant that hangs is seen)."""
    env = {**os.environ, "CI": "1", "PYTHONDONTWRITEBYTECODE": "1"}
    cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-o", "addopts=--import-mode=importlib",
           *tests]
    try:
        proc = subprocess.run(cmd, cwd=work, env=env, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout"
    return "survived" if proc.returncode == 0 else "killed"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sample", type=int, default=60, help="mutants per module (default 60)")
    ap.add_argument("--seed", type=int, default=19)
    ap.add_argument("--module", action="append", choices=sorted(MODULES), help="default: all six")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per mutant's tests")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="cgsolve-mutation-") as tmp:
        work = Path(tmp)
        for part in ("solver", "tests", "problems", "reports", "bench", "pyproject.toml"):
            src = ROOT / part
            (shutil.copytree if src.is_dir() else shutil.copy2)(src, work / part)
        totals = []
        for module in args.module or list(MODULES):
            path = work / "solver" / module
            original = path.read_text(encoding="utf-8")
            tree = ast.parse(original)
            every = sites(tree)
            chosen = sorted(random.Random(f"{args.seed}:{module}").sample(every, min(args.sample, len(every))),
                            key=lambda s: s.index)
            killed, survivors, t0 = 0, [], time.perf_counter()
            try:
                for site in chosen:
                    path.write_text(mutate(tree, site), encoding="utf-8")
                    verdict = run_tests(work, MODULES[module], args.timeout)
                    killed += verdict != "survived"
                    if verdict == "survived":
                        survivors.append(site)
            finally:
                path.write_text(original, encoding="utf-8")
            n = len(chosen)
            totals.append((module, killed, n))
            print(f"solver/{module}: {killed}/{n} killed ({100 * killed / max(n, 1):.0f} %), "
                  f"{n - killed} survived, {len(every)} sites, {time.perf_counter() - t0:.0f} s", flush=True)
            for s in survivors:
                line = original.splitlines()[s.line - 1].strip() if s.line else ""
                print(f"    survived: line {s.line}: {s.what}: {line[:100]}", flush=True)
        k, n = sum(t[1] for t in totals), sum(t[2] for t in totals)
        print(f"all: {k}/{n} killed ({100 * k / max(n, 1):.0f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
