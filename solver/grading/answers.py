"""Students' answers, parsed by the kind of the part they answer. Untrusted text throughout.

Every number goes through :mod:`solver.expr` (never eval, sympify or parse_expr). A parse
failure raises :class:`~solver.errors.AnswerParseError` with the offset of the offending
character in the answer as typed; the grader turns it into an *invalid* verdict.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from functools import lru_cache

from ..errors import AnswerParseError, ExpressionError
from ..expr import Evaluated, evaluate

MAX_ANSWER = 2000

_UNDEFINED_WORDS = {"undefined", "không xác định", "khong xac dinh", "none", "nan", "không tồn tại", "kxđ"}


@dataclass(frozen=True)
class Number:
    text: str
    value: float
    exact_form: bool
    half_ulp: float | None


@dataclass(frozen=True)
class Vector:
    text: str
    components: tuple[Number, ...]


@dataclass(frozen=True)
class Names:
    """A set or an order of names (faces, surfaces); ``items`` keep the order written."""
    text: str
    items: tuple[str, ...]


@dataclass(frozen=True)
class Table:
    text: str
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class UndefinedAnswer:
    """The student says the quantity does not exist."""
    text: str


def _fail(text: str, offset: int, reason: str):
    raise AnswerParseError(text, offset, reason)


def clean(text: str) -> str:
    """Normalize the text (NFC) and refuse what has no place in an answer."""
    if not isinstance(text, str):
        _fail(str(text), 0, "not text")
    if len(text) > MAX_ANSWER:
        _fail(text[:200], 0, f"answer too long: {len(text)} characters (limit {MAX_ANSWER})")
    for i, ch in enumerate(text):
        cat = unicodedata.category(ch)
        if ch == "\x00" or (cat in ("Cc", "Cf", "Cs", "Co", "Cn") and ch not in "\t\r\n"):
            _fail(text, i, f"invisible or control character U+{ord(ch):04X} is not allowed")
    return unicodedata.normalize("NFC", text).strip()


def is_undefined_word(text: str) -> bool:
    return text.strip().lower().rstrip(".") in _UNDEFINED_WORDS


@lru_cache(maxsize=65536)
def number(text: str, angle: bool = False) -> Number | UndefinedAnswer:
    """A scalar answer; ``angle`` lets a trailing ° mean degrees as written (60° is 60)."""
    t = clean(text)
    if is_undefined_word(t):
        return UndefinedAnswer(t)
    if angle and t.endswith("°"):
        t = t[:-1].rstrip()
    ev = _evaluate(text, t)
    return Number(t, ev.value, ev.exact_form, ev.half_ulp)


def _evaluate(original: str, t: str) -> Evaluated:
    try:
        return evaluate(t)
    except AnswerParseError:
        raise
    except ExpressionError as err:
        shift = original.find(t) if t and original.find(t) >= 0 else 0
        raise AnswerParseError(original, err.offset + shift, err.reason) from None


_BRACKETS = {"(": ")", "[": "]", "{": "}", "<": ">"}


@lru_cache(maxsize=65536)
def vector(text: str, dims: int) -> Vector | UndefinedAnswer:
    """``(1, 1, 1)``, ``[1;1;1]``, ``(0,58; 0,58; 0,58)``, ``(1,1,1)/sqrt(3)``, ``2(1, 0, 0)``.

    Components are separated by ``;`` when the answer has one (then a comma is a decimal
    comma), otherwise by commas; an answer whose commas could be read both ways is refused
    with an explanation rather than guessed.
    """
    t = clean(text)
    if is_undefined_word(t):
        return UndefinedAnswer(t)
    start, end = _bracket_span(text, t)
    inner = t[start + 1:end]
    prefix, suffix = t[:start].strip(), t[end + 1:].strip()
    parts = _split_components(text, inner, dims, start + 1)
    comps = [number(p) for p in parts]
    if any(isinstance(c, UndefinedAnswer) for c in comps):
        _fail(text, start, "a component cannot be 'undefined'")
    scale = _scale(text, prefix, suffix)
    if scale is not None:
        comps = [Number(c.text, c.value * scale.value, c.exact_form and scale.exact_form, None) for c in comps]
    return Vector(t, tuple(comps))


def _bracket_span(original: str, t: str) -> tuple[int, int]:
    start = next((i for i, c in enumerate(t) if c in _BRACKETS), None)
    if start is None:
        _fail(original, 0, "a vector is written in brackets, e.g. (1; 2; 3)")
    close = _BRACKETS[t[start]]
    depth = 0
    for i in range(start, len(t)):
        if t[i] == t[start]:
            depth += 1
        elif t[i] == close:
            depth -= 1
            if depth == 0:
                return start, i
    return _fail(original, start, "unclosed bracket")


def _split_components(original: str, inner: str, dims: int, offset: int) -> list[str]:
    if ";" in inner:
        parts = inner.split(";")
    else:
        parts = _split_top_level(inner, ",")
        if len(parts) != dims:
            decimal_commas = re.findall(r"\d,\d", inner)
            if decimal_commas:
                _fail(original, offset, f"ambiguous commas: cannot tell decimal commas from separators; "
                      f"separate the {dims} components with ';', e.g. (0,58; 0,58; 0,58)")
            if len(parts) == 1 and len(inner.split()) == dims:
                parts = inner.split()
    parts = [p.strip() for p in parts]
    if len(parts) != dims:
        _fail(original, offset, f"expected {dims} components, found {len(parts)}")
    if any(not p for p in parts):
        _fail(original, offset, "empty component")
    return parts


def _split_top_level(s: str, sep: str) -> list[str]:
    out, depth, cur = [], 0, []
    for ch in s:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == sep and depth == 0:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    out.append("".join(cur))
    return out


def _scale(original: str, prefix: str, suffix: str) -> Number | None:
    """The scalar around a bracketed vector: ``k(…)``, ``k*(…)``, ``(…)/k``, ``(…)*k``."""
    if not prefix and not suffix:
        return None
    value, exact = 1.0, True
    if prefix:
        p = prefix[:-1].strip() if prefix.endswith(("*", "·", "×")) else prefix
        n = number(p)
        if isinstance(n, UndefinedAnswer):
            _fail(original, 0, "unexpected word before the vector")
        value, exact = n.value, n.exact_form
    if suffix:
        op, rest = suffix[0], suffix[1:].strip()
        if op not in "/*·×" or not rest:
            _fail(original, original.rfind(suffix), "after a vector only /k or *k may follow")
        n = number(rest)
        if isinstance(n, UndefinedAnswer) or n.value == 0:
            _fail(original, original.rfind(suffix), "invalid scale after the vector")
        value = value / n.value if op == "/" else value * n.value
        exact = exact and n.exact_form
    return Number(prefix + suffix, value, exact, None)


_NAME_SEP = re.compile(r"[\s,;/|>→←<&+]+|\bvà\b|\band\b|->|=>", re.IGNORECASE)


@lru_cache(maxsize=65536)
def names(text: str) -> Names:
    """Face or surface names in any separator: ``ABE, AED``, ``S2 > S1``, ``S1 → S2``."""
    t = clean(text)
    if t.lower() in ("", "∅", "{}", "none", "không có", "khong co", "empty", "rỗng"):
        return Names(t, ())
    t2 = t.strip("{}[]()")
    items = tuple(x for x in _NAME_SEP.split(t2) if x)
    for x in items:
        bad = next((i for i, c in enumerate(x) if not (c.isalnum() or c in "_.=-'")), None)
        if bad is not None:
            _fail(text, text.find(x) + bad, f"unexpected character {x[bad]!r} in a name")
    return Names(t, items)


@lru_cache(maxsize=4096)
def table(text: str) -> Table:
    """Rows by y, separated by newlines, ``/``, ``|`` or ``;``; cells by spaces (then a comma
    is a decimal comma) or, in a row without spaces, by commas."""
    t = clean(text)
    rows = [r.strip() for r in re.split(r"[\n/|;]+", t) if r.strip()]
    if not rows:
        _fail(text, 0, "empty table")
    out = []
    for r in rows:
        cells = r.split() if re.search(r"\s", r) else r.split(",")
        out.append(tuple(c.strip(",") for c in cells if c.strip(",")))
    return Table(t, tuple(out))


def word(text: str) -> str:
    """A one-word answer (a status such as visible / hidden, an owner surface name)."""
    t = clean(text)
    if not t:
        _fail(text, 0, "empty answer")
    return " ".join(t.lower().split())
