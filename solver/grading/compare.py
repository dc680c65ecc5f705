"""Comparing a parsed answer with the solver's value: numbers, vectors, sets, orders, tables.

Each function returns (score in [0, 1], feedback code, feedback params). The values
compared are the solver's own (exact values turned into floats once); nothing here
computes a course formula.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .answers import Names, Number, Table, UndefinedAnswer, Vector


@dataclass(frozen=True)
class Tolerance:
    rtol: float = 1e-3          # relative tolerance
    atol: float = 1e-6          # absolute floor, for answers near zero
    partial: float = 0.5        # credit for a right value in the wrong form / too few digits


def close(a: float, e: float, tol: Tolerance, scale: float | None = None) -> bool:
    ref = abs(e) if scale is None else scale
    return abs(a - e) <= max(tol.rtol * ref, tol.atol)


def _judge(within: bool, precise: bool | None, exact_ok: bool, tol: Tolerance) -> tuple[float, str, dict]:
    """Within tolerance AND as precise as the digits written (``precise`` is None when the
    answer is no lone decimal); partial credit for the wrong form or too few digits."""
    if within and precise is not False:
        return (1.0, "correct", {}) if exact_ok else (tol.partial, "exact_required", {})
    if precise:
        return tol.partial, "too_few_digits", {"rtol": tol.rtol}
    if within:
        return 0.0, "digits_wrong", {}
    return 0.0, "wrong_value", {}


def _precise(ans: Number, expected: float, tol: Tolerance | None = None) -> bool | None:
    """Within half a unit in the last place the student wrote (None: not a lone decimal, or an
    expected value below the absolute floor, where only the floor counts)."""
    if ans.half_ulp is None or (tol is not None and abs(expected) < tol.atol):
        return None
    return abs(ans.value - expected) <= ans.half_ulp * (1 + 1e-9) + 4e-16 * abs(expected)


def number(ans: Number, expected: float, tol: Tolerance, exact_required: bool = False) -> tuple[float, str, dict]:
    return _judge(close(ans.value, expected, tol), _precise(ans, expected, tol),
                  ans.exact_form or not exact_required, tol)


def vector(ans: Vector, expected: tuple, tol: Tolerance, direction_only: bool = False,
           exact_required: bool = False) -> tuple[float, str, dict]:
    a = [c.value for c in ans.components]
    if len(a) != len(expected):
        return 0.0, "wrong_dims", {"n": len(expected)}
    if direction_only:
        result = _direction(a, expected, tol, allow_negative=direction_only == "any_multiple")
        if result[0] == 1.0 and exact_required and not all(c.exact_form for c in ans.components):
            return tol.partial, "exact_required", {}
        return result
    scale = math.sqrt(sum(x * x for x in expected)) or 1.0
    worst = (1.0, "correct", {})
    for i, (c, e) in enumerate(zip(ans.components, expected), start=1):
        within = close(c.value, e, tol, scale)
        score, code, params = _judge(within, _precise(c, e, tol), True, tol)
        if score == 0.0:                   # a wrong component decides, whatever the others
            return 0.0, "component_wrong", {"i": i}
        if score < worst[0]:
            worst = (score, code, params)
    if worst[0] == 1.0 and exact_required and not all(c.exact_form for c in ans.components):
        return tol.partial, "exact_required", {}
    return worst


def _direction(a: list[float], e: tuple, tol: Tolerance, allow_negative: bool = False) -> tuple[float, str, dict]:
    """A normal: any positive multiple is right, a negative one has the opposite orientation
    (``allow_negative``: a plane's coefficients, where any nonzero multiple is the same plane)."""
    ee = sum(x * x for x in e)
    k = sum(x * y for x, y in zip(a, e)) / ee if ee else 0.0
    na = math.sqrt(sum(x * x for x in a))
    if k == 0 or na == 0:
        return 0.0, "wrong_value", {}
    if all(abs(x - k * y) <= max(tol.rtol * na, tol.atol) for x, y in zip(a, e)):
        if k > 0 or allow_negative:
            if abs(k - 1) <= tol.rtol:
                return 1.0, "correct", {}
            return 1.0, "correct_plane_multiple" if allow_negative else "correct_multiple", {}
        return 0.0, "opposite_orientation", {}
    return 0.0, "wrong_value", {}


def face_set(ans: Names, expected: list[str], canon) -> tuple[float, str, dict]:
    """A set of faces: partial credit by overlap (hits / (expected + extras))."""
    got = {canon(x) for x in ans.items}
    want = set(expected)
    hits, extra = got & want, got - want
    missing = [f for f in expected if f not in got]
    if not missing and not extra:
        return 1.0, "correct", {}
    denom = len(want) + len(extra)
    score = len(hits) / denom if denom else 0.0
    return score, "set_partial", {"missing": ", ".join(missing) or "—", "extra": ", ".join(sorted(extra)) or "—"}


def order(ans: Names, expected: list[str], acceptable) -> tuple[float, str, dict]:
    """An order: right if acceptable; else credit by the longest correctly ordered subsequence."""
    by_lower = {e.lower(): e for e in expected}
    got = [by_lower.get(x.lower(), x) for x in ans.items]
    if got == list(expected):
        return 1.0, "correct", {}
    if sorted(got) == sorted(expected) and acceptable is not None and acceptable(got):
        return 1.0, "order_acceptable", {}
    if sorted(got) != sorted(expected):
        lcs = _lcs(got, expected)
        return lcs / max(len(expected), len(got)) * 0.5, "order_items", {"expected": ", ".join(expected)}
    pos = next(i for i, (x, y) in enumerate(zip(got, expected), start=1) if x != y)
    return _lcs(got, expected) / len(expected), "order_partial", {"pos": pos, "expected": expected[pos - 1]}


def _lcs(a: list, b: list) -> int:
    prev = [0] * (len(b) + 1)
    for x in a:
        cur = [0]
        for j, y in enumerate(b):
            cur.append(prev[j] + 1 if x == y else max(prev[j + 1], cur[j]))
        prev = cur
    return prev[-1]


def table(ans: Table, expected, cell_equal) -> tuple[float, str, dict]:
    """Tables by rows (y), cell by cell; ``expected`` is a sequence of rows."""
    rows = [list(r) for r in expected]
    if len(ans.rows) != len(rows) or any(len(a) != len(r) for a, r in zip(ans.rows, rows)):
        return 0.0, "table_shape", {"rows": len(rows), "cols": len(rows[0]) if rows else 0}
    wrong = [(j, i) for j, (a, r) in enumerate(zip(ans.rows, rows)) for i, (x, y) in enumerate(zip(a, r))
             if not cell_equal(x, y)]
    total = sum(len(r) for r in rows)
    if not wrong:
        return 1.0, "correct", {}
    j, i = wrong[0]
    x0, y0 = getattr(expected, "x0", 0), getattr(expected, "y0", 0)
    return 1 - len(wrong) / total, "table_partial", {"wrong": len(wrong), "total": total, "x": x0 + i,
                                                     "y": y0 + j, "expected": rows[j][i]}


def undefined(ans) -> bool:
    return isinstance(ans, UndefinedAnswer)
