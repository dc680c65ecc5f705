"""Benchmark: the grader against a naive parse_expr + simplify baseline, on the same rows.

    python bench/grade_speed.py [--rows 100000] [--sample 2000] [--json FILE]

Three class files over the bundled problems' numeric parts (about half right, a third wrong,
the rest invalid):

same rows, answers as a class repeats them
    ``--sample`` rows, each row its own student (so no error carried forward: both graders
    do the same job), right and wrong answers drawn from a few texts per part, as a class
    writes them. Ours (``grade_file``: read CSV, grade, write CSV) and the baseline grade
    exactly these rows.
same rows, every answer distinct
    the same size, every answer text different (right answers with varied digits, wrong
    ones distinct numbers, invalid ones distinct texts): the grader's memo of repeated
    answers cannot help, so this is its speed on new work. Ours and the baseline again.
a whole class, twice (ours only)
    ``--rows`` rows, students answering every part (error carried forward on), end to end:
    the throughput a teacher sees; once with answers repeated as a class writes them, once
    with every answer distinct. The baseline is not run on them (at its speed it would take
    minutes); its rate comes from the same-row runs above.

Every timing of ours includes solving each problem exactly once (the grader's reference).
The memo's effect is ours on the distinct whole class against ours on the repeated one.
Caches (ours, and sympy's) are cleared before every timed run; each run is repeated
``--repeat`` times and the fastest kept (the machine may be shared), for both graders.

The baseline parses with ``sympy.parse_expr``, calls ``simplify(a − e) == 0``, and otherwise
accepts an answer within the same tolerance as ours (|a − e| ≤ max(rtol·|e|, atol), the
problem's own rtol and atol), so its verdicts are honest; a text that does not parse or is not
a number is invalid. The agreement of the two graders' verdicts is reported per file.
It exists only here, on generated text, to measure against: the project's own code never
parses text with parse_expr or sympify.
"""

from __future__ import annotations

import argparse
import csv
import json
import random
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sympy as sp  # noqa: E402
from sympy.core.cache import clear_cache  # noqa: E402

from solver import load_problem, solve  # noqa: E402
from solver.grading.batch import grade_file  # noqa: E402
from solver.grading.grade import GradingConfig, part_kind  # noqa: E402

INVALID = ["2..1", "abc", "(1+2", "sqrt(", "1/0", "√", "2 3", "x^2", "=1"]
INVALID_DISTINCT = ["{v}..{i}", "abc{i}", "(1+{i}", "sqrt({i}", "{i}/0", "√{i}", "{i} {j}", "x^{i}", "={i}"]


def numeric_parts(folder: Path):
    """(problem id, part, exact value, float value, tolerance) of every numeric part."""
    out = []
    for f in sorted(folder.glob("*.toml")):
        p = load_problem(f)
        try:
            sol = solve(p)
        except Exception:   # noqa: BLE001 - the benchmark skips problems it cannot use
            continue
        tol = GradingConfig.of(p).tolerance
        for part, v in sol.answers.items():
            if part_kind(part, v) == "number" and getattr(v, "is_number", False):
                out.append((p.id, part, v, float(v), (tol.rtol, tol.atol)))
    return out


def answer_text(rng, i: int, n_parts: int, value: float, exact, distinct: bool, wrong_texts: dict, key) -> str:
    r = rng.random()
    if r < 0.5:
        if not distinct:
            return f"{value:.6g}" if rng.random() < 0.7 else sp.sstr(exact)
        # a right answer with its own number of decimals (a part's k-th row gets 6 + k)
        return f"{value:.{6 + i // n_parts}f}"
    if r < 0.83:
        if distinct:
            return f"{value * rng.uniform(1.1, 3) + 1 + i * 1e-6:.12g}"
        return wrong_texts.setdefault(key + (rng.randint(0, 20),), f"{value * rng.uniform(1.1, 3) + 1:.4g}")
    if distinct:
        return rng.choice(INVALID_DISTINCT).format(i=i, j=i + 1, v=f"{value:.4g}")
    return rng.choice(INVALID)


def generate(path: Path, rows: int, parts, seed: int = 1, distinct: bool = False, own_students: bool = False) -> int:
    """Write a class file; return how many distinct (problem, part, answer) keys it holds."""
    rng = random.Random(seed)
    wrong_texts: dict = {}
    keys = set()
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        for i in range(rows):
            pid, part, exact, value, _ = parts[i % len(parts)]
            student = f"SV{i:06d}" if own_students else f"SV{i // len(parts):05d}"
            answer = answer_text(rng, i, len(parts), value, exact, distinct, wrong_texts, (pid, part))
            keys.add((pid, part, answer))
            w.writerow([student, pid, part, answer])
    return len(keys)


def clear_caches() -> None:
    """sympy's cache and every functools cache of the solver (a timed run starts cold)."""
    clear_cache()
    for name, module in list(sys.modules.items()):
        if name == "solver" or name.startswith("solver."):
            for obj in list(vars(module).values()):
                if callable(getattr(obj, "cache_clear", None)):
                    obj.cache_clear()


def ours(src: Path, problems: str) -> tuple[float, list[str]]:
    clear_caches()
    out = src.with_suffix(".graded.csv")
    t0 = time.perf_counter()
    grade_file(str(src), problems, str(out), "vi", show_progress=False)
    seconds = time.perf_counter() - t0
    with out.open(encoding="utf-8") as fh:
        verdicts = [row["verdict"] for row in csv.DictReader(fh)]
    return seconds, verdicts


def baseline(src: Path, parts) -> tuple[float, list[str]]:
    """parse_expr, then simplify(a − e) == 0, else the same tolerance as ours."""
    from sympy.parsing.sympy_parser import implicit_multiplication_application, parse_expr, standard_transformations
    expected = {(pid, part): (exact, value, tol) for pid, part, exact, value, tol in parts}
    tr = standard_transformations + (implicit_multiplication_application,)
    verdicts = []
    clear_cache()
    t0 = time.perf_counter()
    with src.open(encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            exact, value, (rtol, atol) = expected[(row["problem"], row["part"])]
            try:
                a = parse_expr(row["answer"].replace("^", "**").replace(",", "."), transformations=tr)
                if not (isinstance(a, sp.Expr) and a.is_number and a.is_finite):
                    verdicts.append("invalid")
                    continue
                if sp.simplify(a - exact) == 0 or abs(float(a) - value) <= max(rtol * abs(value), atol):
                    verdicts.append("correct")
                else:
                    verdicts.append("incorrect")
            except Exception:   # noqa: BLE001 - a text the baseline cannot read is invalid
                verdicts.append("invalid")
    return time.perf_counter() - t0, verdicts


def best_of(repeat: int, fn):
    """The fastest of ``repeat`` runs (the machine is shared: the best is the code's cost) and
    the verdicts of the last (identical every time)."""
    runs = [fn() for _ in range(repeat)]
    return min(t for t, _ in runs), runs[-1][1]


def compare_on(src: Path, rows: int, keys: int, parts, problems: str, repeat: int) -> dict:
    t_ours, v_ours = best_of(repeat, lambda: ours(src, problems))
    t_base, v_base = best_of(repeat, lambda: baseline(src, parts))
    pairs = Counter(zip(v_ours, v_base))
    with src.open(encoding="utf-8") as fh:
        texts = [row["answer"] for row in csv.DictReader(fh)]
    examples: dict = {}
    for a, b, text in zip(v_ours, v_base, texts):
        if a != b and len(examples.setdefault(f"{a} / {b}", [])) < 4:
            examples[f"{a} / {b}"].append(text)
    agree = sum(n for (a, b), n in pairs.items() if a == b)
    return {"rows": rows, "distinct_answers": keys, "ours_s": t_ours, "baseline_s": t_base,
            "ours_rows_per_s": rows / t_ours, "baseline_rows_per_s": rows / t_base,
            "ratio": t_base / t_ours, "agreement": agree / rows,
            "verdicts_ours": dict(Counter(v_ours)), "verdicts_baseline": dict(Counter(v_base)),
            "disagreements": {f"{a} / {b}": n for (a, b), n in sorted(pairs.items()) if a != b},
            "examples": examples}


def run(rows: int = 100_000, sample: int = 2000, problems: str = "problems", repeat: int = 3) -> dict:
    parts = numeric_parts(Path(problems))
    result = {"parts": len(parts), "sample": sample, "rows": rows, "repeat": repeat}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        rep, dis, whole = tmp / "repeated.csv", tmp / "distinct.csv", tmp / "class.csv"
        warm = tmp / "warm.csv"                      # imports, templates, compiled code: paid once, not timed
        generate(warm, 50, parts, seed=2, own_students=True)
        ours(warm, problems)
        baseline(warm, parts)
        k_rep = generate(rep, sample, parts, own_students=True)
        k_dis = generate(dis, sample, parts, distinct=True, own_students=True)
        result["repeated"] = compare_on(rep, sample, k_rep, parts, problems, repeat)
        result["distinct"] = compare_on(dis, sample, k_dis, parts, problems, repeat)
        for name, distinct in (("class", False), ("class_distinct", True)):
            k_whole = generate(whole, rows, parts, distinct=distinct)
            t_whole, v_whole = best_of(repeat, lambda: ours(whole, problems))
            result[name] = {"rows": rows, "distinct_answers": k_whole, "ours_s": t_whole,
                            "ours_rows_per_s": rows / t_whole, "verdicts": dict(Counter(v_whole))}
        result["memo_effect"] = result["class_distinct"]["ours_s"] / result["class"]["ours_s"]
    return result


def report(r: dict) -> str:
    lines = [f"numeric parts: {r['parts']}; best of {r['repeat']} runs each"]
    for name, label in (("repeated", "same rows, answers repeated as a class writes them"),
                        ("distinct", "same rows, every answer distinct")):
        c = r[name]
        lines += [f"{label}: {c['rows']} rows, {c['distinct_answers']} distinct answers",
                  f"  ours     {c['ours_s']:.2f} s  {c['ours_rows_per_s']:,.0f} rows/s  verdicts {c['verdicts_ours']}",
                  f"  baseline {c['baseline_s']:.2f} s  {c['baseline_rows_per_s']:,.0f} rows/s  verdicts {c['verdicts_baseline']}",
                  f"  ours is {c['ratio']:.1f}x the baseline's speed; verdicts agree on {c['agreement']:.1%} of rows"
                  + (f"; ours / baseline where they differ: {c['disagreements']}, e.g. {c['examples']}"
                     if c["disagreements"] else "")]
    for name, label in (("class", "a whole class, answers repeated"), ("class_distinct", "a whole class, every answer distinct")):
        c = r[name]
        lines.append(f"{label} (ours only, error carried forward on): {c['rows']} rows, {c['distinct_answers']} "
                     f"distinct answers, {c['ours_s']:.2f} s, {c['ours_rows_per_s']:,.0f} rows/s")
    lines.append(f"memo's effect (ours on the whole class: distinct / repeated time): {r['memo_effect']:.1f}x")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rows", type=int, default=100_000, help="rows of the whole-class file (ours only)")
    ap.add_argument("--sample", type=int, default=2000, help="rows graded by both, per same-row file")
    ap.add_argument("--problems", default="problems")
    ap.add_argument("--repeat", type=int, default=3, help="timed runs of each (the best is kept)")
    ap.add_argument("--json", help="also write the numbers to this JSON file")
    args = ap.parse_args(argv)
    r = run(args.rows, args.sample, args.problems, args.repeat)
    print(report(r))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
