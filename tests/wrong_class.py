"""A class that gets every part of every bundled problem wrong, in every way the grader names:
shared by the tests that read what a person reads after grading (every feedback cell of
graded.csv, the sheets, the report). ``python tests/wrong_class.py OUT.csv`` writes it.

Students, each answering every part of every problem in ``problems/``:

* ``SV01``: the expected value doubled (a number), each sign turned (a vector), a list reversed or
  its first member dropped, the other verdict (a face);
* ``SV02``: 0 for a number, (0; 0; 0) for a vector, nothing for a list, "?" otherwise;
* ``SV03`` … ``SV06``: the answers of the topic's named wrong rules (misconceptions.py), the
  first to the fourth (a topic with fewer takes them again from the first), so that every rule's
  sentence is read;
* ``SV07``: the first part wrong (doubled) and every later part as the lecture's formulas give
  it from that wrong value (error carried forward).
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from solver import load_problem, solve  # noqa: E402
from solver.derivation import Table, Undefined  # noqa: E402
from solver.grading.kinds import kind_of  # noqa: E402
from solver.grading.misconceptions import mistakes_for  # noqa: E402
from solver.parts import Kind  # noqa: E402
from solver.report import format as fmt  # noqa: E402

PROBLEMS = sorted((ROOT / "problems").glob("*.toml"))
STUDENTS = ("SV01", "SV02", "SV03", "SV04", "SV05", "SV06", "SV07")
_STATUS_FLIP = {"visible": "khuất", "hidden": "nhìn thấy", "edge_on": "khuất", "degenerate": "nhìn thấy"}


def _text(problem, part, value, lang="vi") -> str:
    """A value written as a student writes it (the grader's own expected text)."""
    if isinstance(value, Undefined):
        return "không xác định"
    try:
        return kind_of(problem, part)[0].expected(value, lang, problem)
    except (TypeError, ValueError):      # a wrong rule's impossible value (arccos of 4/3): a complex number
        return "2"


def _wrong(problem, part, value, zero: bool) -> str:
    kind = kind_of(problem, part)[0].kind
    if isinstance(value, Undefined):
        return "0" if zero else "1"
    if kind in (Kind.NUMBER, Kind.ANGLE) and fmt.is_number(value):
        return "0" if zero else fmt.decimal(2 * value + 1, "vi")
    if isinstance(value, tuple) and all(fmt.is_number(c) for c in value):
        return "(0; 0; 0)" if zero else "(" + "; ".join(fmt.decimal(1 - c, "vi") for c in value) + ")"
    if isinstance(value, list):
        return "" if zero else ", ".join(reversed(value[1:] or ["X"]))
    if isinstance(value, str):
        return "?" if zero else _STATUS_FLIP.get(value, "nhìn thấy")
    if isinstance(value, Table):
        return "?" if zero else "1 2 / 3 4"
    return "?"


def _carried(problem, part, carried, solution) -> str:
    """The later part as it follows from the wrong first value, or the key's where it cannot."""
    value = carried.answers[part]
    if isinstance(value, Undefined) or getattr(value, "has", lambda *a: False)(__import__("sympy").nan):
        value = solution.answers[part]
    return _text(problem, part, value)


def rows() -> list[dict]:
    out = []
    for path in PROBLEMS:
        p = load_problem(path)
        s = solve(p)
        parts = [q for q in s.parts if q in s.answers]
        answers = {"SV01": {q: _wrong(p, q, s.answers[q], False) for q in parts},
                   "SV02": {q: _wrong(p, q, s.answers[q], True) for q in parts}}
        rules = mistakes_for(p)
        for k in range(4):
            student = f"SV0{3 + k}"
            if not rules:
                answers[student] = answers["SV01"]
                continue
            m = rules[k % len(rules)]
            wrong = solve(p, conventions=dict(m.conventions))
            answers[student] = {q: _text(p, q, wrong.answers[q]) for q in parts if q in wrong.answers}
        first = parts[0]
        try:
            given = 2 * s.answers[first] + 1 if kind_of(p, first)[0].kind is Kind.NUMBER else None
            carried = solve(p, substitute={first: given}) if given is not None else s
        except Exception:        # a value the formulas cannot carry (a table, a verdict): the key's
            carried = s
        answers["SV07"] = {q: (_wrong(p, q, s.answers[q], False) if q == first else _carried(p, q, carried, s))
                           for q in parts if q in carried.answers}
        for student, given in answers.items():
            out += [{"student": student, "name": f"Sinh viên {student[2:]}", "problem": p.id, "part": q, "answer": a}
                    for q, a in given.items()]
    return out


def write(path: Path) -> Path:
    with open(path, "w", encoding="utf-8", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["student", "name", "problem", "part", "answer"])
        w.writeheader()
        w.writerows(rows())
    return path


if __name__ == "__main__":
    print(write(Path(sys.argv[1])))
