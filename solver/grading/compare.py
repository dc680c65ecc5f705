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
    decimals: int = 2           # exam rounding: 2 decimals …
    sig_figs: int = 3           # … or 3 significant figures is a right answer


def close(a: float, e: float, tol: Tolerance, scale: float | None = None) -> bool:
    ref = abs(e) if scale is None else scale
    return abs(a - e) <= max(tol.rtol * ref, tol.atol)


def _digits(ans: Number) -> tuple[int, int]:
    """(decimals, significant figures) of a lone decimal as written (0,012: 3 and 2; 1,2e2:
    0 and 2 — its last written place is the tens, not the units)."""
    places = round(-math.log10(2 * ans.half_ulp))
    d = max(0, places)
    lead = math.floor(math.log10(abs(ans.value))) + 1 if ans.value else 1 - d
    return d, places + lead


def _rounding(ans: Number, expected: float) -> bool:
    """The expected value rounded, or truncated, to the places the student wrote."""
    gap = abs(ans.value - expected)
    tiny = 1e-9 * ans.half_ulp + 4e-16 * abs(expected)
    truncated = abs(ans.value) <= abs(expected) + tiny and (ans.value >= 0) == (expected >= 0)
    # truncation: |answer| ≤ |value| < |answer| + one unit of the last place written, strictly
    # (3,76 is no truncation of 3,77: that is 3,77 itself)
    return gap <= ans.half_ulp + tiny or (truncated and gap < 2 * ans.half_ulp - tiny)


def _precision(ans: Number, expected: float, tol: Tolerance) -> str | None:
    """For a lone decimal outside the tolerance: "enough" when it is the exam rounding (or
    truncation) of the value to 2 decimals or 3 significant figures, "coarse" one digit
    short of that, None otherwise (a wrong value, or not a lone decimal)."""
    if ans.half_ulp is None or not _rounding(ans, expected):
        return None
    d, sf = _digits(ans)
    if sf >= tol.sig_figs or (d >= tol.decimals and sf >= tol.sig_figs - 1):
        return "enough"
    if sf >= tol.sig_figs - 1 or d >= tol.decimals - 1:
        return "coarse"
    return None


def _judge_number(ans: Number, expected: float, tol: Tolerance, exact_ok: bool,
                  scale: float | None = None) -> tuple[float, str, dict]:
    """Within the tolerance, or the exam rounding of the value: right (an answer within the
    tolerance is never worth less than a coarser one); one digit short: partial, with the
    reason; else wrong."""
    if close(ans.value, expected, tol, scale) or (abs(expected) >= tol.atol and _precision(ans, expected, tol) == "enough"):
        return (1.0, "correct", {}) if exact_ok else (tol.partial, "exact_required", {})
    if abs(expected) >= tol.atol and _precision(ans, expected, tol) == "coarse":
        return tol.partial, "too_few_digits", {"decimals": tol.decimals, "sig_figs": tol.sig_figs}
    return 0.0, "wrong_value", {}


def number(ans: Number, expected: float, tol: Tolerance, exact_required: bool = False) -> tuple[float, str, dict]:
    return _judge_number(ans, expected, tol, ans.exact_form or not exact_required)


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
        score, code, params = _judge_number(c, e, tol, True, scale)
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


def order(ans: Names, expected: list[str], acceptable, must_precede=None,
          credit: str = "picture") -> tuple[float, str, dict]:
    """An order: right if acceptable. A painting order (``must_precede``: the pairs (a, b), a
    drawn before b) that is not acceptable draws a wrong picture: 0, naming the first pair
    drawn the wrong way round, unless ``credit`` is "subsequence"; other orders get credit
    by the longest correctly ordered subsequence."""
    by_lower = {e.lower(): e for e in expected}
    got = [by_lower.get(x.lower(), x) for x in ans.items]
    if got == list(expected):
        return 1.0, "correct", {}
    if sorted(got) == sorted(expected) and acceptable is not None and acceptable(got):
        return 1.0, "order_acceptable", {}
    if must_precede is not None and credit != "subsequence":
        if sorted(got) != sorted(expected):
            return 0.0, "order_items", {"expected": ", ".join(expected)}
        pos = {n: i for i, n in enumerate(got)}
        wrong = [(pos[b], pos[a], a, b) for a, b in must_precede if a in pos and b in pos and pos[b] < pos[a]]
        if wrong:
            _, _, behind, front = min(wrong)
            return 0.0, "order_wrong_pair", {"behind": behind, "front": front}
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
