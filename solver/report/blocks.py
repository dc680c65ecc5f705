"""The blocks every topic's page is made of: a step, a buffer table, an answer line, and the
section words of each language. Shared by :mod:`build` and :mod:`layout`."""

from __future__ import annotations

import re

from ..derivation import Table as RasterTable, Undefined
from . import format as fmt
from .document import ExactForm, Math, Para, StepBlock, Table, Text
from .steps import step_view
from .wording import VERBAL, reason_text

LABELS = {
    "en": {"problem": "Problem", "statement": "Statement", "source": "Source",
           "conventions": "Conventions used", "solution": "Worked solution", "warnings": "Warnings",
           "answers": "Answers", "substituted": "value given, not computed", "figure": "Figure",
           "contents": "Contents", "book": "Worked solutions", "undefined": "undefined",
           "exact": "Exact form"},
    "vi": {"problem": "Bài toán", "statement": "Đề bài", "source": "Nguồn",
           "conventions": "Quy ước sử dụng", "solution": "Lời giải", "warnings": "Cảnh báo",
           "answers": "Đáp số", "substituted": "giá trị cho trước, không tính", "figure": "Hình vẽ",
           "contents": "Mục lục", "book": "Lời giải các bài tập", "undefined": "không xác định",
           "exact": "Dạng chính xác"},
}


def step_block(step, lang: str) -> list:
    """A step as its block (title, formula, numbers put in, result), and its table if the
    value is a raster table."""
    view = step_view(step, lang)
    value = step.value
    lines = []
    if view["formula"]:
        lines.append(Math(view["formula"]))
    if view["substitution"] and not isinstance(value, Undefined):     # no "−1/0" before "không xác định"
        sub = view["substitution"]
        # the numbers put in, after "=" when they are a value of the quantity; the data a test
        # reads ("v₁ = (7; 0; 17), …", "z(A) ∈ [12; 12]", "14 > 0 ⇒ …") as a line of its own
        lines.append(Math(sub if _RELATION.search(sub) else "= " + sub))
    symbol = f"{view['symbol']} " if view["symbol"] else ""
    if isinstance(value, RasterTable):
        return [StepBlock(view["title"], tuple(lines), view["note"], view["substituted"]),
                *raster_tables(value, lang)]
    title = view["title"]
    if isinstance(value, Undefined):
        lines.append(Math(f"{symbol}{LABELS[lang]['undefined']}: " + root_reason(value, lang)))
    elif isinstance(value, str) and value in VERBAL:
        lines.append(Text(_sentence(view["result"])))      # the answer to the step's question: "Không."
    elif not lines and isinstance(value, (list, str)):
        title = f"{title}: {view['result']}"          # "Các đa giác đã vẽ: G, T": one line says it
    elif not (lines and view["substitution"] and _states(view["substitution"], view["result"])):
        lines.append(Math(f"{symbol}{view['relation']} {view['result']}"))   # unless the last line already ends with it
    exact = (Math(f"{symbol}= {view['exact']}"),) if view["exact"] else ()
    return [StepBlock(title, tuple(lines), view["note"], view["substituted"], exact)]


_OPERATORS = ("·", "×", "+", "−", "-", "*", "/", "(", "√", "^")
_RELATION = re.compile(r" (=|∈|<|>|≤|≥|⇒|≠) ")


def _sentence(words: str) -> str:
    return words[:1].upper() + words[1:] + ("" if words.endswith(".") else ".")


def _states(substitution: str, result: str) -> bool:
    """The numbers put in already end with the result ("… = 1/2", "… ⇒ mặt AED nhìn thấy"), not
    with a last term that happens to read like it ("… + (1 − 3/4)·(0; 0; 1)" for N_P = (0; 0; 1),
    "0·0 + 0·0 + 1·1" for cos θ = 1)."""
    if not substitution.endswith(result):
        return False
    before = substitution[:-len(result)].rstrip()
    return not before.endswith(_OPERATORS)


def root_reason(value: Undefined, lang: str) -> str:
    """The root cause of an undefined value, said once (not 'x undefined: y undefined: …')."""
    while value.code == "depends_on_undefined" and isinstance(value.params[1], Undefined):
        value = value.params[1]
    return reason_text(value, lang)


TABLE_CHARS = 80      # a buffer row wider than this (cells and rules, in characters) is cut into column blocks


def raster_tables(t: RasterTable, lang: str, caption: str | None = None) -> list[Table]:
    """A depth or frame buffer as a table: rows by y, columns by x, as the lecture draws it; one
    too wide for an A4 page at a readable size (a 16 × 16 buffer) as blocks of columns, each with
    its rows' y and captioned with its x range."""
    width = len(t[0]) if len(t) else 0
    cells = [[_cell(c, lang) for c in row] for row in t]
    sizes = [max([len(str(t.x0 + i))] + [len(_cell_text(r[i])) for r in cells]) + 2 for i in range(width)]
    pieces = -(-(6 + sum(sizes)) // TABLE_CHARS)          # as few blocks as fit, of equal numbers of columns
    step = -(-width // pieces) if width else 1
    blocks = [(a, min(a + step, width)) for a in range(0, width, step)] or [(0, 0)]
    out = []
    for a, b in blocks:
        header = ((Math("y \\ x"),),) + tuple((Math(str(t.x0 + i)),) for i in range(a, b))
        rows = tuple(((Math(str(t.y0 + j)),),) + tuple((c,) for c in row[a:b]) for j, row in enumerate(cells))
        part = caption
        if len(blocks) > 1:
            span = f"x = {t.x0 + a}…{t.x0 + b - 1}"
            part = f"{caption}, {span}" if caption else span
        out.append(Table(header, rows, part))
    return out


def _cell_text(c) -> str:
    return c.text


BACKGROUND = {"vi": "nền", "en": "background"}


def _cell(c, lang: str):
    """A buffer cell: a depth, +∞ for the slides' "max" (nothing drawn yet), a surface's name,
    or the background."""
    if c == "max":
        return Math("+∞")
    if c == "background":
        return Text(BACKGROUND[lang])
    if isinstance(c, str):
        return Text(c)
    return Math(fmt.exact(c, lang))


def value_text(value, lang: str) -> str:
    """A value as the answer line shows it: exact, then its decimal when that adds something."""
    if isinstance(value, Undefined):
        return f"{LABELS[lang]['undefined']} ({root_reason(value, lang)})"
    relation, shown, exact = fmt.result(value, lang)
    return shown if relation == "=" else f"≈ {shown}"


def answer_line(label: str, value, lang: str, angle: bool = False) -> Para:
    """``label = value``; an ``angle`` in degrees carries its sign (θ = 150°)."""
    if isinstance(value, (list, str)) and not isinstance(value, RasterTable):
        return Para((Math(label), Text(": " + fmt.exact(value, lang))))
    if isinstance(value, Undefined):
        return Para((Math(f"{label} = {value_text(value, lang)}"),))
    relation, shown, exact = (fmt.angle_result if angle else fmt.result)(value, lang)
    return Para((Math(f"{label} {relation} {shown}"),))


def exact_forms(items, lang: str) -> list:
    """The folded detail under a table or a list of answers: the exact form of each value shown
    as a decimal, ``items`` being (label, value) pairs; nothing when every exact form is shown."""
    lines = [Math(f"{label} = {fmt.exact_form(v, lang)}") for label, v in items
             if not isinstance(v, (Undefined, str, list)) and fmt.needs_decimal(v) and not fmt.readable(v, lang)]
    return [ExactForm(tuple(lines), LABELS[lang]["exact"])] if lines else []
