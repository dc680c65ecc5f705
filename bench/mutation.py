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
import json
import os
import random
import re
import resource
import signal
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from bench.mutation_plugin import CONTEXT_ENV, SELECT_ENV, TIMES_ENV

ROOT = Path(__file__).resolve().parents[1]

# module (under solver/) → the test files that exercise it
MODULES = {
    "topics/backface.py": ["tests/test_backface.py", "tests/test_no_internal_error.py", "tests/test_untested_branches.py",
                           "tests/test_mutation_survivors.py"],
    "topics/lambert.py": ["tests/test_lambert.py", "tests/test_untested_branches.py", "tests/test_no_internal_error.py",
                          "tests/test_mutation_survivors.py"],
    # kinds: every grading test file that grades a kind (with the coverage map a file costs only the one run)
    "grading/kinds.py": ["tests/test_grading_kinds.py", "tests/test_grading_compare.py", "tests/test_grading_parse.py",
                         "tests/test_untested_branches.py", "tests/test_mutation_survivors.py",
                         "tests/test_grading_credit_i17.py", "tests/test_grading_edge_on.py", "tests/test_grading_hostile.py",
                         "tests/test_grading_paper.py", "tests/test_grading_teacher.py"],
    "classroom/stats.py": ["tests/test_class_stats.py", "tests/test_untested_branches.py", "tests/test_mutation_survivors.py"],
    "grading/compare.py": ["tests/test_grading_compare.py", "tests/test_grading_credit.py",
                           "tests/test_untested_branches.py", "tests/test_mutation_survivors.py"],
    "grading/working.py": ["tests/test_grading_reading.py", "tests/test_grading_working_hostile.py",
                           "tests/test_untested_branches.py", "tests/test_mutation_survivors.py"],
    # the reader that working.py is now a view of
    "grading/reader.py": ["tests/test_grading_reader.py", "tests/test_grading_reading.py",
                          "tests/test_grading_working_hostile.py", "tests/test_untested_branches.py",
                          "tests/test_mutation_survivors.py"],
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
    lines: tuple[int, int] = (0, 0)   # the lines of the statement (or compound header) that runs the node
    at_import: bool = True            # outside any function body: evaluated when the module is imported


def _is_docstring(node, parents) -> bool:
    parent = parents.get(node)
    return isinstance(parent, ast.Expr) and isinstance(node, ast.Constant) and isinstance(node.value, str)


def _where(tree: ast.AST) -> dict[ast.AST, tuple[tuple[int, int], bool]]:
    """For every node: the lines whose execution runs it, and whether it runs at import.

    A node runs when its innermost statement runs: all of a simple statement, or a compound
    statement's header up to the node (an ``if``'s test, not its body). It runs at import unless
    it sits in a function's (or lambda's) body: a default value, a decorator or a module constant
    is evaluated once, at import, and then seen by every test, whichever lines they execute."""
    out: dict[ast.AST, tuple[tuple[int, int], bool]] = {}

    def visit(node, stmt, at_import):
        if isinstance(node, ast.stmt):
            stmt = node
        if stmt is not None:
            compound = any(isinstance(v, list) and v and isinstance(v[0], ast.stmt)
                           for v in (getattr(stmt, f, None) for f in stmt._fields))
            end = getattr(node, "end_lineno", None) if compound and node is not stmt else stmt.end_lineno
            out[node] = ((stmt.lineno, max(end or stmt.lineno, stmt.lineno)), at_import)
        for field, value in ast.iter_fields(node):
            body = field == "body" and isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            for child in value if isinstance(value, list) else [value]:
                if isinstance(child, ast.AST):
                    visit(child, stmt, at_import and not body)

    visit(tree, None, True)
    return out


def sites(tree: ast.AST) -> list[Site]:
    """Every place one mutation can be made."""
    parents = {child: node for node in ast.walk(tree) for child in ast.iter_child_nodes(node)}
    where = _where(tree)
    out = []
    for i, node in enumerate(ast.walk(tree)):
        line = getattr(node, "lineno", 0)
        lines, at_import = where.get(node, ((line, line), True))
        site = lambda what: Site(i, line, what, lines, at_import)  # noqa: E731
        if isinstance(node, ast.Compare) and type(node.ops[0]) in _SWAP_CMP:
            out.append(site(f"{type(node.ops[0]).__name__} → {_SWAP_CMP[type(node.ops[0])].__name__}"))
        elif isinstance(node, ast.BinOp) and type(node.op) in _SWAP_BIN:
            out.append(site(f"{type(node.op).__name__} → {_SWAP_BIN[type(node.op)].__name__}"))
        elif isinstance(node, ast.BoolOp):
            out.append(site("and ↔ or"))
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            out.append(site("not dropped"))
        elif isinstance(node, ast.Constant) and isinstance(node.value, bool):
            out.append(site(f"{node.value} → {not node.value}"))
        elif isinstance(node, ast.Constant) and type(node.value) in (int, float) and not _is_docstring(node, parents):
            out.append(site(f"{node.value!r} → {node.value + 1!r}"))
        elif isinstance(node, ast.Return) and node.value is not None:
            out.append(site("return value → None"))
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


def _pytest(tests: list[str], stop: bool = True) -> list[str]:
    """pytest on ``tests`` in the copy, under CI's derandomized profile; ``-x``: a mutant is killed
    at the first failure."""
    return [sys.executable, "-m", "pytest", *(["-x"] if stop else []), "-q", "-p", "no:cacheprovider",
            "-p", "bench.mutation_plugin", "-o", "addopts=--import-mode=importlib", *tests]


_SITECUSTOMIZE = f"""import os
# a command run by a test records its lines under that test (bench/mutation_plugin.py sets the name)
if os.environ.get("COVERAGE_PROCESS_START") and os.environ.get("{CONTEXT_ENV}"):
    try:
        import coverage
        cov = coverage.Coverage.current()
        if cov is not None:
            cov.switch_context(os.environ["{CONTEXT_ENV}"])
    except Exception:
        pass
"""


def coverage_map(work: Path, tests: list[str]) -> tuple[dict[str, dict[int, set[str]]], float]:
    """Run ``tests`` once under coverage, each test a context: for each file under solver/, the
    node ids of the tests that execute each line ("" for lines run outside any test: at import,
    at collection). Returns the map and the run's seconds."""
    site_dir = work / "_mutation_site"
    site_dir.mkdir(exist_ok=True)
    (site_dir / "sitecustomize.py").write_text(_SITECUSTOMIZE, encoding="utf-8")
    rc = work / ".coveragerc-mutation"
    rc.write_text(f"[run]\ndata_file = {work / '.coverage'}\nparallel = true\nsource = {work / 'solver'}\n",
                  encoding="utf-8")
    env = {**os.environ, "CI": "1", "PYTHONDONTWRITEBYTECODE": "1", "COVERAGE_PROCESS_START": str(rc),
           TIMES_ENV: str(work / ".mutation-times.json"),
           "PYTHONPATH": os.pathsep.join([str(site_dir), str(work), *filter(None, [os.environ.get("PYTHONPATH")])])}
    t0 = time.perf_counter()
    proc = subprocess.run(_pytest(tests, stop=False), cwd=work, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"the unmutated tests fail, nothing to measure:\n{proc.stdout[-3000:]}{proc.stderr[-2000:]}")
    import coverage
    cov = coverage.Coverage(config_file=str(rc))
    cov.combine(data_paths=[str(work)], keep=False)
    data = cov.get_data()
    root = str((work / "solver").resolve())
    out = {}
    for f in data.measured_files():
        if f.startswith(root):
            out[str(Path(f).resolve().relative_to(root))] = {n: set(c) for n, c in data.contexts_by_lineno(f).items()}
    return out, seconds


def covering_tests(site: Site, lines: dict[int, set[str]], files: list[str], every: set[str],
                   slow: set[str] = frozenset()) -> set[str]:
    """The node ids of ``files``' tests that execute the site; all of them (``every``: the node ids
    the coverage run ran) when the site is evaluated at import or a line of it ran outside a test
    (its effect reaches every test). ``slow``: tests left out (a kill only they make is not counted)."""
    ids = set().union(*(lines.get(n, set()) for n in range(site.lines[0], site.lines[1] + 1)))
    if site.at_import or "" in ids:
        ids = every
    return {t for t in ids if t.split("::", 1)[0] in files and t not in slow}


def preload() -> None:
    """Import what every test run imports, but none of solver/: each mutant's run is a fork of
    this process, so it pays for its own module and the tests, not for sympy, numpy and pytest."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    import hypothesis  # noqa: F401
    import numpy  # noqa: F401
    import pytest  # noqa: F401
    import sympy  # noqa: F401


def run_tests(work: Path, tests: list[str], timeout: float, only: set[str] | None = None) -> str:
    """killed, survived or timeout (counted as killed: a mutant that hangs is seen). ``only``: the
    node ids to run, of ``tests``' files (None: all of them). pytest runs in a fork of this process
    (see preload), in its own process group, so a timeout ends the commands the tests started."""
    listed = work / f".mutation-select-{os.getpid()}.txt"
    listed.write_text("\n".join(sorted(only or ())), encoding="utf-8")
    files = sorted({t.split("::", 1)[0] for t in only}) if only is not None else tests
    pid = os.fork()
    if pid == 0:                                        # the child: pytest on the mutant, then exit
        code = 3
        try:
            os.setpgid(0, 0)
            null = os.open(os.devnull, os.O_RDWR)
            for fd in (0, 1, 2):
                os.dup2(null, fd)
            os.chdir(work)
            os.environ.update({"CI": "1", "PYTHONDONTWRITEBYTECODE": "1"})
            os.environ.pop("COVERAGE_PROCESS_START", None)
            if only is not None:
                os.environ.update({SELECT_ENV: str(listed), TIMES_ENV: str(work / ".mutation-times.json")})
            sys.path.insert(0, str(work))
            sys.dont_write_bytecode = True
            import pytest
            code = int(pytest.main(_pytest(files)[3:]))
        finally:
            os._exit(code)
    deadline = time.monotonic() + timeout
    try:
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                return "survived" if os.waitstatus_to_exitcode(status) == 0 else "killed"
            if time.monotonic() > deadline:
                os.killpg(pid, 9)
                os.waitpid(pid, 0)
                return "timeout"
            time.sleep(0.05)
    finally:
        listed.unlink(missing_ok=True)


def run_module(work: Path, module: str, lines: dict[int, set[str]] | None, args) -> tuple[int, int, int]:
    """Mutate ``module`` ``args.sample`` times; print its counts and survivors. ``lines``: its
    coverage map (None: every mutant runs all its test files). Returns killed, sampled, not covered."""
    path = work / "solver" / module
    original = path.read_text(encoding="utf-8")
    tree = ast.parse(original)
    every = sites(tree)
    chosen = sorted(random.Random(f"{args.seed}:{module}").sample(every, min(args.sample, len(every))),
                    key=lambda s: s.index)
    killed, survivors, uncovered, runs, t0 = 0, [], [], 0, time.perf_counter()
    before = args.rerun.get(module)
    try:
        for site in chosen:
            if before is not None and (site.line, site.what) not in before:
                killed += 1                 # killed in the earlier run: tests only added since
                continue
            only = None if lines is None else covering_tests(site, lines, MODULES[module], args.every, args.slow_tests)
            if only is not None and not only:
                uncovered.append(site)      # no test executes it: it survives without a run
                continue
            path.write_text(mutate(tree, site), encoding="utf-8")
            t1 = time.perf_counter()
            verdict = run_tests(work, MODULES[module], args.timeout, only)
            runs += 1
            print(f"  [{runs + len(uncovered)}/{len(chosen)}] line {site.line}: {site.what}: {verdict}, "
                  f"{'all' if only is None else len(only)} tests, {time.perf_counter() - t1:.0f} s", file=sys.stderr, flush=True)
            killed += verdict != "survived"
            if verdict == "survived":
                survivors.append(site)
    finally:
        path.write_text(original, encoding="utf-8")
    n = len(chosen)
    print(f"solver/{module}: {killed}/{n} killed ({100 * killed / max(n, 1):.0f} %), {len(survivors)} survived, "
          f"{len(uncovered)} not covered; {len(every)} sites, {runs} test runs, {time.perf_counter() - t0:.0f} s",
          flush=True)
    source = original.splitlines()
    for s in sorted(survivors + uncovered, key=lambda s: (s.line, s.index)):
        text = source[s.line - 1].strip() if s.line else ""
        how = "not covered" if s in uncovered else "survived"
        print(f"    {how}: line {s.line}: {s.what}: {text[:100]}", flush=True)
    return killed, n, len(uncovered)


def survivors_of(report: str) -> dict[str, set[tuple[int, str]]]:
    """From an earlier run's printout: per module, the (line, change) of its survivors."""
    out: dict[str, set[tuple[int, str]]] = {}
    module = None
    for line in report.splitlines():
        if m := re.match(r"solver/(\S+): \d+/\d+ killed", line):
            module = m.group(1)
            out[module] = set()
        elif module and (m := re.match(r"\s+(?:survived|not covered): line (\d+): (.+?): ", line)):
            out[module].add((int(m.group(1)), m.group(2)))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sample", type=int, default=60, help="mutants per module (default 60)")
    ap.add_argument("--seed", type=int, default=19)
    ap.add_argument("--module", action="append", choices=sorted(MODULES), help="default: all of them")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per mutant's tests")
    ap.add_argument("--slow", type=float, default=None, metavar="S",
                    help="leave out of the mutants' runs the tests that took over S seconds in the coverage run "
                         "(a lower bound on the kills: lualatex tests cost a minute each)")
    ap.add_argument("--rerun", type=Path, metavar="REPORT",
                    help="an earlier run's printout (same seed and sample, same module sources): run only the "
                         "mutants it lists as survivors, count its kills as kills (valid when tests were only added)")
    ap.add_argument("--no-select", action="store_true",
                    help="run every test file of the module for each mutant (no coverage map; slow)")
    args = ap.parse_args(argv)
    args.slow_tests = set()
    args.rerun = survivors_of(args.rerun.read_text(encoding="utf-8")) if args.rerun else {}
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))     # stopped: the copy is still removed
    preload()
    t0, c0 = time.perf_counter(), _cpu()
    modules = args.module or list(MODULES)
    with tempfile.TemporaryDirectory(prefix="cgsolve-mutation-") as tmp:
        work = Path(tmp)
        for part in ("solver", "tests", "problems", "reports", "bench", "pyproject.toml"):
            src = ROOT / part
            (shutil.copytree if src.is_dir() else shutil.copy2)(src, work / part)
        maps: dict[str, dict[int, set[str]]] = {}
        if not args.no_select:
            files = sorted({t for m in modules for t in MODULES[m]})
            maps, seconds = coverage_map(work, files)
            print(f"coverage map: {len(files)} test files run once, {seconds:.0f} s", flush=True)
            times = json.loads((work / ".mutation-times.json").read_text(encoding="utf-8"))
            args.every = set(times)
            if args.slow is not None:
                args.slow_tests = {t for t, sec in times.items() if sec > args.slow}
                print(f"left out, over {args.slow:g} s: {', '.join(sorted(args.slow_tests)) or 'none'}", flush=True)
        totals = [run_module(work, m, None if args.no_select else maps.get(m, {}), args) for m in modules]
        k, n, u = (sum(t[i] for t in totals) for i in range(3))
        print(f"all: {k}/{n} killed ({100 * k / max(n, 1):.0f} %), {u} not covered; "
              f"{time.perf_counter() - t0:.0f} s wall, {_cpu() - c0:.0f} s CPU (this process and its children)")
    return 0


def _cpu() -> float:
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


if __name__ == "__main__":
    sys.exit(main())
