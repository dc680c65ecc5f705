"""Issue 17, "show that it generalises": a phrase grammar (Hypothesis). For every bundled problem
and graded part, the key's answer and a named wrong answer, wrapped in random compositions of
a leading name, a working chain whose intermediate is right, a unit, a justification holding
a right claim, a remark in brackets with prose and a sentence frame (``Vậy …``, ``Đáp số: …``,
``Ta có …``), grade exactly as the bare answer. With a wrong claim in the justification, a right
answer drops to the configured reason credit and the claim is named.

The key's value comes from the solver: the test compares two readings of one answer, not the
answer with a value. Name kinds (a set of faces, an order, a pixel's owner) take a leading name
of their own (``Các mặt nhìn thấy: …``, ``Thứ tự vẽ: …`` with any separator, ``Điểm ảnh này
thuộc mặt …``); tables, read by rows rather than by the clause reader, take a leading name line,
row labels (``y = 0:``), any row separator and a remark in brackets.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings, strategies as st

from solver import load_problem, solve
from solver.derivation import Undefined
from solver.grading import Grader
from solver.grading.kinds import kind_of
from solver.parts import Kind

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = sorted((ROOT / "problems").glob("*.toml"))
GRADER = Grader("vi")
SKIP = {Kind.RECORD}
VERDICT_WORD = {"visible": "nhìn thấy", "hidden": "khuất", "edge_on": "song song với tia nhìn", "degenerate": "suy biến"}
PROSE = ["em làm theo công thức trong bài giảng", "tính bằng máy tính cầm tay", "làm tròn ở bước cuối"]
FRAMES = ["{}", "Vậy {}", "Đáp số: {}", "Ta có {}", "Vậy {}."]
# a leading name for a set of faces, by the verdict the part lists (Part.about)
SET_LEADS = {"visible": ["Các mặt nhìn thấy: {}", "Mặt nhìn thấy được là {}", "Những mặt thấy được gồm {}"],
             "hidden": ["Các mặt bị khuất: {}", "Những mặt bị khuất là {}", "Mặt khuất gồm {}"],
             "edge_on": ["Các mặt song song với tia nhìn: {}"], "degenerate": ["Các mặt suy biến: {}"]}
ORDER_LEADS = ["Thứ tự vẽ: {}", "Thứ tự: {}", "Vẽ theo thứ tự {}", "Thứ tự vẽ là {}"]
ORDER_SEPS = [", ", " → ", " rồi ", "; ", " -> "]
LABEL_LEADS = ["Điểm ảnh này thuộc mặt {}", "Mặt nhìn thấy: {}", "Tại điểm ảnh này thấy {}", "Pixel hiện {}"]
TABLE_LEADS = ["Bộ đệm độ sâu:\n{}", "Kết quả:\n{}", "Đáp số: {}", "Bảng theo hàng y:\n{}"]
TABLE_ROWS = ["\n", " | ", "; ", " / "]


def number_text(v: float, digits: int = 6) -> str:
    """A float as a student writes it in Vietnamese: decimal comma, − for minus, a power of ten
    when it is very small or large."""
    if v == 0:
        return "0"
    sign = "−" if v < 0 else ""
    a = abs(v)
    if 1e-3 <= a < 1e6:
        places = max(0, digits - 1 - math.floor(math.log10(a)))
        text = f"{a:.{places}f}".rstrip("0").rstrip(".") if places else f"{a:.0f}"
        return sign + text.replace(".", ",")
    mant, exp = f"{a:.{digits - 1}e}".split("e")
    return f"{sign}{mant.replace('.', ',')}·10^{int(exp)}"


def vector_text(v, digits: int = 6) -> str:
    return "(" + "; ".join(number_text(float(c), digits) for c in v) + ")"


@lru_cache(maxsize=None)
def problem(path: Path):
    p = load_problem(path)
    return p, solve(p)


def parts(path: Path):
    p, sol = problem(path)
    return [q for q in sol.answers if kind_of(p, q)[0].kind not in SKIP]


def bare(p, sol, part: str, wrong: bool) -> str | None:
    """The key's answer (``wrong``: a named wrong answer) as a bare text."""
    kind, _ = kind_of(p, part)
    value = sol.answers[part]
    k = kind.kind
    if isinstance(value, Undefined):
        return "3" if wrong and k in (Kind.NUMBER, Kind.ANGLE) else (None if wrong else "không xác định")
    if k in (Kind.NUMBER, Kind.ANGLE):
        f = float(value)
        return number_text(f * 1.5 + 1 if wrong else f)
    if k in (Kind.VECTOR, Kind.NORMAL, Kind.PLANE):
        f = [float(c) for c in value]
        if wrong:
            f[0] = f[0] * 1.5 + 1
        return vector_text(f)
    if k == Kind.FACES:
        faces = list(p.given.get("faces") or ())
        items = list(value)
        if wrong:
            items = [f for f in items if f != faces[0]] if faces[0] in items else items + [faces[0]]
        return ", ".join(items) or "không có"
    if k == Kind.ORDER:
        items = list(value)
        if wrong:
            if len(items) < 2 or items == items[::-1]:
                return None
            items = items[::-1]
        return ", ".join(items)
    if k == Kind.TABLE:
        rows = [[table_cell(c) for c in r] for r in value]
        if wrong:
            first = value[0][0]
            rows[0][0] = number_text(float(first) + 1) if isinstance(first, (int, float)) and not isinstance(first, bool) \
                else next((table_cell(c) for r in value for c in r if table_cell(c) != rows[0][0]), None)
            if rows[0][0] is None:
                return None
        return "\n".join(" ".join(r) for r in rows)
    if k == Kind.STATUS:
        if wrong:
            return "khuất" if value in ("visible", "edge_on") else "nhìn thấy"
        return VERDICT_WORD[value]
    if k == Kind.LABEL:
        names = sorted((p.given.get("surfaces") or {}).keys())
        if wrong:
            others = [n for n in names if n != value]
            return others[0] if others else None
        return "nền" if value == "background" else value
    return None


def table_cell(c) -> str:
    if isinstance(c, str):
        return "nền" if c == "background" else str(c)
    return number_text(float(c))


def claim_for(p, sol, part: str, wrong: bool) -> str | None:
    """A claim of the working for ``part``: a step it is computed from, with a symbol whose name the reader can tell
    (the same face or surface as the part, one light by its index, or a step without stars),
    with its right value (``wrong``: a wrong one)."""
    _, asked = kind_of(p, part)
    fields = asked.match(part) if asked else ()
    steps = GRADER.depends_on(p, part)          # a reason is a step the answer is computed from
    for other, value in sol.answers.items():
        kind, decl = kind_of(p, other)
        if other == part or other not in steps or decl is None or not decl.symbols or kind.kind not in (Kind.NUMBER, Kind.VECTOR):
            continue
        if isinstance(value, Undefined) or decl is asked or set(decl.symbols) & set(getattr(asked, "symbols", ())):
            continue          # a symbol the asked part is written with too names the answer, not a step
        own = decl.match(other) or ()
        symbol = decl.symbols[0]
        if not own:
            name = symbol
        elif len(own) == 1 and own[0] in fields and own[0].isalnum() and not own[0].isdigit():
            name = f"{symbol} của {own[0]}"
        elif len(own) == 1 and own[0].isdigit() and len(own[0]) == 1:
            name = symbol + "₀₁₂₃₄₅₆₇₈₉"[int(own[0])]
        else:
            continue
        if kind.kind is Kind.NUMBER:
            f = float(value)
            return f"{name} = {number_text(f + 1.0 + abs(f) if wrong else f)}"
        f = [float(c) for c in value]
        if wrong:
            f[0] += 1.0 + abs(f[0])
        return f"{name} = {vector_text(f)}"
    return None


def wrapped(p, sol, part: str, answer: str, pick, claim: str | None) -> str:
    kind, decl = kind_of(p, part)
    value = sol.answers[part]
    if kind.kind is Kind.TABLE:
        return wrapped_table(sol, part, answer, pick)
    if kind.kind is Kind.ORDER and pick.flag():  # any separator
        answer = pick.one(ORDER_SEPS).join(answer.split(", "))
    lead = {Kind.FACES: SET_LEADS.get(getattr(decl, "about", ""), ()), Kind.ORDER: ORDER_LEADS,
            Kind.LABEL: LABEL_LEADS}.get(kind.kind, ())
    if lead and pick.flag():  # a leading name
        answer = pick.one(lead).format(answer)
    numeric = kind.kind in (Kind.NUMBER, Kind.ANGLE, Kind.VECTOR, Kind.NORMAL, Kind.PLANE) and \
        not isinstance(value, Undefined)
    text = answer
    if numeric and pick.flag():  # a working chain with a right intermediate
        more = number_text(float(answer_value(answer)), 8) if kind.kind in (Kind.NUMBER, Kind.ANGLE) else None
        if more is not None:
            text = f"{more} = {text}"
    if numeric and decl is not None and decl.symbols and pick.flag():  # a leading name
        text = f"{decl.symbols[0]} = {text}"
    if kind.kind in (Kind.NUMBER,) and numeric and pick.flag():  # a unit
        text = f"{text} đơn vị"
    if pick.flag():  # a remark with prose
        text = f"{text} ({pick.one(PROSE)})"
    if claim is not None and pick.flag():  # a justification
        text = f"{text} vì {claim}"
    return pick.one(FRAMES).format(text)


def wrapped_table(sol, part: str, answer: str, pick) -> str:
    """A table's rows with labels (``y = 0:``), joined by any row separator, under a leading
    name line, with a remark in brackets."""
    rows = answer.split("\n")
    y0 = getattr(sol.answers[part], "y0", 0)
    if pick.flag():
        rows = [f"y = {y0 + j}: {r}" for j, r in enumerate(rows)]
    text = pick.one(TABLE_ROWS).join(rows)
    if pick.flag():
        text = pick.one(TABLE_LEADS).format(text)
    if pick.flag():
        text = f"{text} ({pick.one(PROSE)})"
    return text


class Picks:
    """The composition's choices, drawn by Hypothesis as a list of small integers (so that a
    composition it finds can be kept as an ``@example``); each part of a problem is wrapped by
    the same choices, read from the start; past the list's end every choice is the first."""

    def __init__(self, picks):
        self.picks, self.k = list(picks), 0

    def _next(self) -> int:
        self.k += 1
        return self.picks[self.k - 1] if self.k <= len(self.picks) else 0

    def flag(self) -> bool:
        return self._next() % 2 == 1

    def one(self, options):
        return options[self._next() % len(options)]


def answer_value(text: str) -> float:
    from solver.grading.answers import number
    return number(text).value


def same(a, b) -> bool:
    return (a.verdict, a.score) == (b.verdict, b.score)


@pytest.mark.parametrize("path", BUNDLED, ids=[p.stem for p in BUNDLED])
@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                  HealthCheck.too_slow])
@given(picks=st.lists(st.integers(0, 31), max_size=16))
# found by the search: a table under a leading name line (zbuffer-edge-on's depth and frame)
@example(picks=[0, 0, 1, 0])
def test_wrapped_answers_grade_as_the_bare_answer(path, picks):
    p, sol = problem(path)
    for part in parts(path):
        for wrong in (False, True):
            answer = bare(p, sol, part, wrong)
            if answer is None:
                continue
            plain = GRADER.grade_part(p, part, answer)
            claim = claim_for(p, sol, part, wrong=False)
            text = wrapped(p, sol, part, answer, Picks(picks), claim)
            r = GRADER.grade_part(p, part, text)
            assert same(r, plain), (part, answer, text, plain, r)


@pytest.mark.parametrize("path", BUNDLED, ids=[p.stem for p in BUNDLED])
def test_a_wrong_claim_beside_a_right_answer_is_the_reason_credit(path):
    p, sol = problem(path)
    for part in parts(path):
        answer, claim = bare(p, sol, part, False), claim_for(p, sol, part, wrong=True)
        if answer is None or claim is None:
            continue
        plain = GRADER.grade_part(p, part, answer)
        if plain.verdict != "correct":
            continue
        r = GRADER.grade_part(p, part, f"{answer} vì {claim}")
        assert r.score == pytest.approx(0.5 * r.max_score), (part, claim, r)
        assert claim.split(" = ")[0] in r.feedback, (part, claim, r.feedback)
