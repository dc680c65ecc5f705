"""Comparing a parsed answer with the solver's value: numbers, vectors, sets, orders, tables.

Each function returns (score in [0, 1], feedback code, feedback params). The values
compared are the solver's own (exact values turned into floats once); nothing here
computes a course formula.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .answers import Names, Number, Table, UndefinedAnswer, Vector


@dataclass(frozen=True)
class Tolerance:
    rtol: float = 1e-3          # relative tolerance
    atol: float = 1e-6          # absolute floor, for answers near zero
    partial: float = 0.5        # credit for a right value in the wrong form (an exact form asked)
    decimals: int = 2           # exam rounding: 2 decimals …
    sig_figs: int = 3           # … or 3 significant figures is a right answer
    coarse: float = 0.75        # one rounding step too coarse (2 s.f., 1 decimal, whole degrees)
    slip: float = 0.5           # enough digits, the last one off by one (0,45 for 0,444…)
    radians: float = 0.75       # a right angle in radians (marked rad or with π) for a part in degrees


def close(a: float, e: float, tol: Tolerance, scale: float | None = None) -> bool:
    if scale is None and e != 0 and (a == 0 or (a < 0) != (e < 0)):
        return False    # 0 or the other sign for a nonzero value: the sign, what V·N ≥ 0 decides on, is lost
    ref = abs(e) if scale is None else scale
    if scale is None and 0 < abs(e) < tol.atol:
        return abs(a - e) <= tol.rtol * ref     # a value below atol (6·10⁻⁶⁰): its magnitude is the answer
    return abs(a - e) <= max(tol.rtol * ref, tol.atol)


def as_written(ans: Number) -> Number:
    """A whole number as written carries its precision too: 64 for 63,61 is rounded to units
    (half a unit either way), as a teacher reads it; a decimal keeps its own."""
    if ans.half_ulp is None and ans.exact_form and ans.value and float(ans.value).is_integer() \
            and abs(ans.value) < 1e15:
        return Number(ans.text, ans.value, True, 0.5)
    return ans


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


def _precision(ans: Number, expected: float, tol: Tolerance, component: bool = False) -> str | None:
    """For a lone decimal (or whole number) outside the tolerance: "enough" when it is the exam
    rounding (or truncation) of the value to 2 decimals or 3 significant figures, "coarse" one
    digit short of that, None otherwise (a wrong value, or not a lone decimal). A vector's
    ``component`` is right at 2 decimals whatever its size: (0,25; 0,08; 0,67) for
    (1/4; 1/12; 2/3), the digits a teacher asks of each component."""
    ans = as_written(ans)
    if ans.half_ulp is None or not _rounding(ans, expected):
        return None
    d, sf = _digits(ans)
    if sf >= tol.sig_figs or (d >= tol.decimals and (component or sf >= tol.sig_figs - 1)):
        return "enough"
    if sf >= tol.sig_figs - 1 or d >= tol.decimals - 1:
        return "coarse"
    return None


def _judge_number(ans: Number, expected: float, tol: Tolerance, exact_ok: bool,
                  scale: float | None = None) -> tuple[float, str, dict]:
    """Within the tolerance, or the exam rounding of the value: right (an answer within the
    tolerance is never worth less than a coarser one); one digit short: the ``coarse``
    credit, with the reason; else wrong."""
    component = scale is not None
    precision = _precision(ans, expected, tol, component) if abs(expected) >= tol.atol else None
    if close(ans.value, expected, tol, scale) or precision == "enough":
        return (1.0, "correct", {}) if exact_ok else (tol.partial, "exact_required", {})
    if precision == "coarse":
        return tol.coarse, "too_few_digits", {"decimals": tol.decimals, "sig_figs": tol.sig_figs}
    if not component and abs(expected) >= tol.atol and _last_digit_off(ans, expected, tol):
        return tol.slip, "last_digit_wrong", {}
    return 0.0, "wrong_value", {}


def _last_digit_off(ans: Number, expected: float, tol: Tolerance) -> bool:
    """A lone decimal with the digits the exam asks whose last digit is one off the value's
    rounding to those places (0,45 or 0,43 for 0,444…; 3,75 for 3,7417)."""
    ans = as_written(ans)
    if ans.half_ulp is None:
        return False
    d, sf = _digits(ans)
    if not (sf >= tol.sig_figs or (d >= tol.decimals and sf >= tol.sig_figs - 1)):
        return False
    ulp = 2 * ans.half_ulp
    nearest = round(expected / ulp) * ulp
    if abs(expected - nearest) <= 1e-9 * max(1.0, abs(expected)):
        return False    # nothing to round (5,75 for 23/4): another last digit is just wrong
    return abs(abs(ans.value - nearest) - ulp) <= 1e-6 * ulp


def number(ans: Number, expected: float, tol: Tolerance, exact_required: bool = False) -> tuple[float, str, dict]:
    return _judge_number(ans, expected, tol, ans.exact_form or not exact_required)


def angle(ans: Number, expected_deg: float, tol: Tolerance, exact_required: bool = False) -> tuple[float, str, dict]:
    """An angle asked in degrees. A right angle in radians, marked so (``rad``, or written with
    π), is the ``radians`` credit: the student knows the angle and did not convert it; an
    unmarked radian value is the named wrong rule's (misconceptions.py)."""
    judged = number(in_degrees(ans), expected_deg, tol, exact_required)
    if judged[0] >= 1.0 or not marked_radians(ans):
        return judged
    score = number(_pi_coefficient(ans) or ans, math.radians(expected_deg) / (math.pi if _pi_coefficient(ans) else 1),
                   tol)[0]
    if score >= tol.coarse and score * tol.radians > judged[0]:     # right in radians, or one step coarse
        return score * tol.radians, "radians_for_degrees", {"degrees": round(expected_deg, 2)}
    return judged


_PI_TIMES = re.compile(r"\s*([+\-−]?\d+(?:[.,]\d+)?)\s*(?:·|\*)?\s*(?:π|pi)\s*(?:rad)?\s*", re.IGNORECASE)


def _pi_coefficient(ans: Number) -> Number | None:
    """``0,353π``: the decimal written before π, with its digits (the rounding is of it)."""
    m = _PI_TIMES.fullmatch(ans.text)
    if not m:
        return None
    from .answers import number as read_number
    try:
        n = read_number(m[1].replace("−", "-"))
    except Exception:   # noqa: BLE001 - not a lone decimal: judged as the whole value
        return None
    return n if isinstance(n, Number) and abs(n.value * math.pi - ans.value) <= 1e-9 * max(1.0, abs(ans.value)) else None


_INVERSE_TRIG = re.compile(r"\b(?:arc(?:cos|sin|tan)|a(?:cos|sin|tan))\b|(?:cos|sin|tan)\s*(?:⁻¹|\^\s*\(?\s*-\s*1)",
                           re.IGNORECASE)


def in_degrees(ans: Number) -> Number:
    """An angle written as an inverse trigonometric function (arccos(4/9), acos 0,58) is that
    angle: for a part in degrees it is read in degrees (the reader's calculator gives radians)."""
    if _INVERSE_TRIG.search(ans.text) and "°" not in ans.text and not marked_radians(ans):
        return Number(ans.text, math.degrees(ans.value), ans.exact_form, None)
    return ans


def marked_radians(ans: Number) -> bool:
    """An angle the student marked as radians: a unit the reader kept (``rad``), or π in it."""
    unit = getattr(ans, "unit", None)
    text = ans.text.lower()
    return unit == "rad" or "rad" in text or "π" in text or "pi" in text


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
            if _every_sign_wrong(a, expected, tol, scale):
                return 0.0, "signs_wrong", {}
            if _direction(a, expected, tol)[1] == "correct_multiple":   # (1; 1; 1) for (1; 1; 1)/√3
                return 0.0, "length_wrong", {}
            return 0.0, "component_wrong", {"i": i}
        if score < worst[0]:
            worst = (score, code, params)
    if worst[0] == 1.0 and exact_required and not all(c.exact_form for c in ans.components):
        return tol.partial, "exact_required", {}
    return worst


def _every_sign_wrong(a: list[float], expected: tuple, tol: Tolerance, scale: float) -> bool:
    """Whether the answer is the expected vector with every sign turned (−N for N, b − a for
    a − b): one slip a student makes once, not "component 1 is wrong". At least two components
    must be nonzero, else it is one wrong component."""
    if sum(1 for e in expected if abs(e) > tol.atol) < 2:
        return False
    return all(close(-x, e, tol, scale) for x, e in zip(a, expected))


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


def face_set(ans: Names, expected: list[str], canon, candidates=None) -> tuple[float, str, dict]:
    """A set of faces, scored as Moodle's multiple-response question: +1/n for each right member
    (n right candidates), −1/m for each wrong one (m wrong candidates: the problem's other
    faces), floored at 0. Listing every candidate earns nothing; one slip about half. Without
    the candidates, each wrong member costs as much as a right one earns."""
    got = {canon(x) for x in ans.items}
    want = set(expected)
    hits, extra = got & want, got - want
    missing = [f for f in expected if f not in got]
    if not missing and not extra:
        return 1.0, "correct", {}
    n = len(want)
    m = len(set(candidates) - want) if candidates is not None else n
    score = (len(hits) / n if n else 0.0) - (len(extra) / m if m else (1.0 if extra else 0.0))
    return max(0.0, score), "set_partial", {"missing": ", ".join(missing) or "—",
                                            "extra": ", ".join(sorted(extra)) or "—"}


def order(ans: Names, expected: list[str], acceptable, must_precede=None,
          credit: str = "picture", missing_credit: float = 0.5) -> tuple[float, str, dict]:
    """An order: right if acceptable. An order by key read backwards (sorted the wrong way
    round) scores 0 and says so. A painting order (``must_precede``: the pairs (a, b), a drawn
    before b) that is not acceptable draws a wrong picture: 0, naming the first pair drawn the
    wrong way round, unless ``credit`` is "subsequence"; other orders get credit by the longest
    correctly ordered subsequence. An otherwise right order with names left out earns
    ``missing_credit`` for one missing, less for more."""
    by_lower = {e.lower(): e for e in expected}
    got = [by_lower.get(x.lower(), x) for x in ans.items]
    if got == list(expected):
        return 1.0, "correct", {}
    same_names = sorted(got) == sorted(expected)
    if same_names and acceptable is not None and acceptable(got):
        return 1.0, "order_acceptable", {}
    if same_names and len(got) > 1 and credit != "subsequence" and must_precede is None and \
            (got[::-1] == list(expected) or (acceptable is not None and acceptable(got[::-1]))):
        return 0.0, "order_reversed", {"expected": ", ".join(expected)}
    left_out = _left_out(got, expected, acceptable, must_precede)
    if left_out and credit != "subsequence":
        n, k = len(expected), len(left_out)
        return missing_credit * (n - k) / (n - 1), "order_missing", {"missing": ", ".join(left_out)}
    if must_precede is not None and credit != "subsequence":
        if not same_names:
            return 0.0, "order_items", {"expected": ", ".join(expected)}
        pos = {n: i for i, n in enumerate(got)}
        wrong = [(pos[b], pos[a], a, b) for a, b in must_precede if a in pos and b in pos and pos[b] < pos[a]]
        if wrong:
            _, _, behind, front = min(wrong)
            return 0.0, "order_wrong_pair", {"behind": behind, "front": front}
    if not same_names:
        lcs = _lcs(got, expected)
        return lcs / max(len(expected), len(got)) * 0.5, "order_items", {"expected": ", ".join(expected)}
    pos = next(i for i, (x, y) in enumerate(zip(got, expected), start=1) if x != y)
    if must_precede is None and credit != "subsequence":    # an order by key: right up to its first mistake
        return (pos - 1) / len(expected), "order_partial", {"pos": pos, "expected": expected[pos - 1]}
    return _lcs(got, expected) / len(expected), "order_partial", {"pos": pos, "expected": expected[pos - 1]}


def _left_out(got: list, expected: list, acceptable, must_precede) -> list:
    """The names an order leaves out when what it lists is in a right order (no name twice,
    none unknown, at least two listed), else []."""
    if len(got) < 2 or len(set(got)) != len(got) or not set(got) < set(expected):
        return []
    if must_precede is not None:
        pos = {n: i for i, n in enumerate(got)}
        if any(a in pos and b in pos and pos[b] < pos[a] for a, b in must_precede):
            return []
    elif acceptable is not None:
        try:
            if not acceptable(got):
                return []
        except (KeyError, ValueError, TypeError):
            return []
    elif got != [e for e in expected if e in set(got)]:
        return []
    return [e for e in expected if e not in set(got)]


def _lcs(a: list, b: list) -> int:
    prev = [0] * (len(b) + 1)
    for x in a:
        cur = [0]
        for j, y in enumerate(b):
            cur.append(prev[j] + 1 if x == y else max(prev[j + 1], cur[j]))
        prev = cur
    return prev[-1]


def table(ans: Table, expected, cell_equal) -> tuple[float, str, dict]:
    """Tables by rows (y), cell by cell; ``expected`` is a sequence of rows from the lowest y.
    A table written from the top row (the largest y first, as a screen or the paper draws it)
    is read in that order when it matches better so, and the feedback says so."""
    rows = [list(r) for r in expected]
    if len(ans.rows) != len(rows):
        return 0.0, "table_shape", {"rows": len(rows), "cols": len(rows[0]) if rows else 0}
    # a row short of cells (or with extra ones) is compared cell by cell from its start: a
    # missing or extra cell counts as a wrong one
    total = sum(max(len(a), len(r)) for a, r in zip(ans.rows, rows))
    upward = _wrong_cells(ans.rows, rows, cell_equal)
    downward = _wrong_cells(ans.rows[::-1], rows, cell_equal) if len(rows) > 1 and upward else upward
    top_first = len(downward) < len(upward)
    wrong = downward if top_first else upward
    if not wrong:
        return (1.0, "correct_top_first", {}) if top_first else (1.0, "correct", {})
    j, i = wrong[0]
    x0, y0 = getattr(expected, "x0", 0), getattr(expected, "y0", 0)
    cell = rows[j][i] if i < len(rows[j]) else "—"
    return 1 - len(wrong) / total, "table_partial_top_first" if top_first else "table_partial", {
        "wrong": len(wrong), "total": total, "x": x0 + i, "y": y0 + j, "expected": cell}


def _wrong_cells(got, rows, cell_equal) -> list[tuple[int, int]]:
    """(row, column) of every cell of ``got`` that differs from ``rows``, row by row (a cell
    missing from a row, or beyond its end, is wrong)."""
    return [(j, i) for j, (a, r) in enumerate(zip(got, rows)) for i in range(max(len(a), len(r)))
            if i >= len(a) or i >= len(r) or not cell_equal(a[i], r[i])]


def undefined(ans) -> bool:
    return isinstance(ans, UndefinedAnswer)
