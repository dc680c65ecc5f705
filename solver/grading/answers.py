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
    unit: str = ""          # a unit written after it: "deg" (độ, °), "rad" (rad, or π in an angle), "unit"


@dataclass(frozen=True)
class Vector:
    text: str
    components: tuple[Number, ...]
    commas: str = ""                   # how its commas were read, when a teacher should check it: (1,5; 2; 3)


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


_VULGAR = {"½": "1/2", "⅓": "1/3", "⅔": "2/3", "¼": "1/4", "¾": "3/4", "⅕": "1/5", "⅖": "2/5", "⅗": "3/5",
           "⅘": "4/5", "⅙": "1/6", "⅚": "5/6", "⅐": "1/7", "⅛": "1/8", "⅜": "3/8", "⅝": "5/8", "⅞": "7/8",
           "⅑": "1/9", "⅒": "1/10"}
_VULGAR_RE = re.compile(r"(\d*)([" + "".join(_VULGAR) + "])")


def _unicode_fractions(t: str) -> str:
    """``−½`` is −(1/2) and ``1½`` is (1 + 1/2), as a reader takes them; ``⁄`` is a fraction bar."""
    t = t.replace("⁄", "/")
    if not any(ch in _VULGAR for ch in t):
        return t
    return _VULGAR_RE.sub(lambda m: f"({m[1]} + {_VULGAR[m[2]]})" if m[1] else f"({_VULGAR[m[2]]})", t)


@lru_cache(maxsize=65536)
def number(text: str, angle: bool = False) -> Number | UndefinedAnswer:
    """A scalar answer; ``angle`` lets a trailing ° mean degrees as written (60° is 60)."""
    t = clean(text)
    if is_undefined_word(t):
        return UndefinedAnswer(t)
    if angle and t.endswith("°"):
        t = t[:-1].rstrip()
    ev = _evaluate(text, _unicode_fractions(t))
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
    with an explanation rather than guessed. Error offsets count in the answer as typed.
    """
    t = clean(text)
    if is_undefined_word(t):
        return UndefinedAnswer(t)
    base = len(text) - len(text.lstrip())          # where t starts in the text as typed
    if not any(c in _BRACKETS for c in t):          # 6i + 2j − 5k, or 1, 1, 1 when the count tells
        return _unbracketed(text, t, base, dims)
    start, end = _bracket_span(text, t, base)
    inner = t[start + 1:end]
    split, commas = _split_components(text, inner, dims, base + start + 1)
    comps = [_number_at(text, piece, base + start + 1 + at) for piece, at in split]
    scale = _scale(text, t, start, end, base)
    if scale is not None:
        comps = [Number(c.text, c.value * scale.value, c.exact_form and scale.exact_form, None) for c in comps]
    return Vector(t, tuple(comps), commas)


_IJK_TERM = re.compile(r"\s*([+\-−]?)\s*([^ijk+\-−]*?)\s*([ijk])\b")


def _unbracketed(original: str, t: str, base: int, dims: int) -> Vector:
    """A vector without brackets: ``6i + 2j − 5k`` (3D), or its components alone when their
    count is the part's (``1, 1, 1``; ``0,5; 0,5; 0``)."""
    if dims == 3 and re.fullmatch(r"[\d\s.,/√()+\-−*·ijk]+", t) and re.search(r"[ijk]", t):
        comps = {"i": None, "j": None, "k": None}
        pos = 0
        for m in _IJK_TERM.finditer(t):
            if m.start() != pos or comps[m[3]] is not None:
                break
            coef = m[2].strip().rstrip("*·").strip() or "1"
            n = _number_at(original, coef, base + m.start(2))
            comps[m[3]] = Number(m[0].strip(), -n.value if m[1] in "-−" and m[1] else n.value, n.exact_form, n.half_ulp)
            pos = m.end()
        if pos == len(t) and any(c is not None for c in comps.values()):
            zero = Number("0", 0.0, True, None)
            return Vector(t, tuple(comps[a] or zero for a in "ijk"))
        _fail(original, base + pos, "cannot read the vector: write it as (x; y; z) or xi + yj + zk")
    parts = _split_at(t, ";", top_level=False) if ";" in t else _split_at(t, ",", top_level=True)
    commas = ""
    if ";" not in t and re.search(r"\d,\d", t):       # 0,577, 0,577, 0,577: decimal commas too?
        parts, commas = _comma_reading(parts, dims) or ([], "")
    if len(parts) == dims and all(p.strip() for p, _ in parts):
        return Vector(t, tuple(_number_at(original, p, base + at) for p, at in parts), commas)
    return _fail(original, base, "a vector is written in brackets, e.g. (1; 2; 3)")


def _number_at(original: str, piece: str, offset: int) -> Number:
    """A component or scale parsed on its own, its errors placed in the whole answer."""
    lead = len(piece) - len(piece.lstrip())
    try:
        n = number(piece.strip())
    except AnswerParseError as err:
        raise AnswerParseError(original, offset + lead + err.offset, err.reason) from None
    if isinstance(n, UndefinedAnswer):
        _fail(original, offset + lead, "a component cannot be 'undefined'")
    return n


def _bracket_span(original: str, t: str, base: int) -> tuple[int, int]:
    start = next((i for i, c in enumerate(t) if c in _BRACKETS), None)
    if start is None:
        _fail(original, base, "a vector is written in brackets, e.g. (1; 2; 3)")
    first = _group_end(t, start)
    if first is not None and not re.search(r"[;,]", t[start:first]) and first + 1 < len(t):
        later = next((i for i in range(first + 1, len(t)) if t[i] in _BRACKETS), None)
        if later is not None:       # (1/√3)(1; 1; 1): the first bracket is a scale
            end = _group_end(t, later)
            if end is not None and re.search(r"[;,]", t[later:end]):
                return later, end
    close = _BRACKETS[t[start]]
    depth = 0
    for i in range(start, len(t)):
        if t[i] == t[start]:
            depth += 1
        elif t[i] == close:
            depth -= 1
            if depth == 0:
                return start, i
    return _fail(original, base + start, "unclosed bracket")


def _group_end(t: str, start: int) -> int | None:
    close, depth = _BRACKETS[t[start]], 0
    for i in range(start, len(t)):
        if t[i] == t[start]:
            depth += 1
        elif t[i] == close:
            depth -= 1
            if depth == 0:
                return i
    return None


def _split_components(original: str, inner: str, dims: int, offset: int) -> tuple[list, tuple]:
    """The components with their offsets in ``inner``, and how its commas were read when a
    teacher should check it (see :func:`_comma_reading`)."""
    commas = ""
    if ";" in inner:
        parts = _split_at(inner, ";", top_level=False)
    else:
        parts = _split_at(inner, ",", top_level=True)
        if len(parts) != dims:
            if re.search(r"\d,\d", inner):
                parts, commas = _comma_reading(parts, dims) or _fail(
                    original, offset, f"ambiguous commas: cannot tell decimal commas from separators; "
                    f"separate the {dims} components with ';', e.g. (0,58; 0,58; 0,58)")
            if len(parts) == 1 and len(inner.split()) == dims:
                parts = [(m.group(), m.start()) for m in re.finditer(r"\S+", inner)]
    if len(parts) != dims:
        _fail(original, offset, f"expected {dims} components, found {len(parts)}")
    for piece, at in parts:
        if not piece.strip():
            _fail(original, offset + at, "empty component")
    return parts, commas


_INTEGER_PART, _DECIMALS = re.compile(r"\s*[+\-−]?\d+"), re.compile(r"\d+")


def _comma_reading(pieces: list, dims: int) -> tuple[list, str] | None:
    """Commas that are both decimal commas and separators (``0,577, 0,577, 0,577``): the pieces
    between commas grouped into ``dims`` components, a decimal comma joining an integer part to
    the digits written right after it. Read so when exactly one grouping gives every component
    the same number of decimals; when one grouping only is possible but its decimals differ
    (``1,5, 2, 3``), read so too, the reading said for the teacher to check; else None."""
    if len(pieces) > 2 * dims:
        return None
    groupings = list(_groupings(pieces, dims))
    uniform = [g for g in groupings if len({_decimals(p) for p, _ in g}) == 1]
    if len(uniform) == 1:
        return uniform[0], ""
    if len(groupings) == 1:
        return groupings[0], "(" + "; ".join(p.strip() for p, _ in groupings[0]) + ")"
    return None


def _groupings(pieces: list, dims: int, k: int = 0):
    """Every way to read ``pieces[k:]`` as ``dims`` components of one or two pieces each."""
    left = len(pieces) - k
    if dims == 0:
        if left == 0:
            yield []
        return
    if left < dims or left > 2 * dims:
        return
    for rest in _groupings(pieces, dims - 1, k + 1):
        yield [pieces[k]] + rest
    if k + 1 < len(pieces) and _INTEGER_PART.fullmatch(pieces[k][0]) and _DECIMALS.fullmatch(pieces[k + 1][0]):
        joined = (pieces[k][0] + "," + pieces[k + 1][0], pieces[k][1])
        for rest in _groupings(pieces, dims - 1, k + 2):
            yield [joined] + rest


def _decimals(piece: str) -> int:
    m = re.search(r"[.,](\d+)\s*$", piece)
    return len(m.group(1)) if m else 0


def _split_at(s: str, sep: str, top_level: bool) -> list[tuple[str, int]]:
    out, depth, start = [], 0, 0
    for i, ch in enumerate(s):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == sep and (depth == 0 or not top_level):
            out.append((s[start:i], start))
            start = i + 1
    out.append((s[start:], start))
    return out


def _scale(original: str, t: str, start: int, end: int, base: int) -> Number | None:
    """The scalar around a bracketed vector: ``k(…)``, ``k*(…)``, ``(…)/k``, ``(…)*k``."""
    prefix, suffix = t[:start], t[end + 1:]
    if not prefix.strip() and not suffix.strip():
        return None
    value, exact = 1.0, True
    if prefix.strip():
        p = prefix.rstrip()
        p = p[:-1] if p.endswith(("*", "·", "×")) else p
        if p.strip() in ("-", "−", "+"):        # −(0; −3; −4)/5
            value = -1.0 if p.strip() != "+" else 1.0
        else:
            n = _number_at(original, p, base)
            value, exact = n.value, n.exact_form
    if suffix.strip():
        lead = len(suffix) - len(suffix.lstrip())
        s = suffix.strip()
        at = base + end + 1 + lead
        if s[0] not in "/*·×" or not s[1:].strip():
            _fail(original, at, "after a vector only /k or *k may follow")
        n = _number_at(original, s[1:], at + 1)
        if n.value == 0:
            _fail(original, at + 1, "division of a vector by zero" if s[0] == "/" else "a zero scale")
        value = value / n.value if s[0] == "/" else value * n.value
        exact = exact and n.exact_form
    return Number(prefix + suffix, value, exact, None)


_NAME_SEP = re.compile(r"[\s,;:/|>→←<&+]+|\bvà\b|\band\b|->|=>", re.IGNORECASE)


# Words students put around names: "mặt AED, CDE", "face P2", "các mặt …", "polygons S, T"
_NAME_FILLERS = {"mặt", "các", "những", "là", "gồm", "face", "faces", "polygon", "polygons", "đa", "giác",
                 "surface", "surfaces", "the", "are", "is", "thứ", "tự", "vẽ", "order", "plane", "phẳng", "planes"}


@lru_cache(maxsize=65536)
def names(text: str) -> Names:
    """Face or surface names in any separator: ``ABE, AED``, ``S2 > S1``, ``S1 → S2``."""
    t = clean(text)
    if t.lower() in ("", "∅", "{}", "none", "không có", "khong co", "empty", "rỗng"):
        return Names(t, ())
    t2 = t.strip("{}[]()").rstrip(".")
    items = tuple(y for y in (x.rstrip(".") for x in _NAME_SEP.split(t2)) if y and y.lower() not in _NAME_FILLERS)
    for x in items:
        bad = next((i for i, c in enumerate(x) if not (c.isalnum() or c in "_.=-'")), None)
        if bad is not None:
            _fail(text, text.find(x) + bad, f"unexpected character {x[bad]!r} in a name")
    return Names(t, items)


def named_vector(text: str, points: dict) -> Vector:
    """``P − B``, ``(A + C)/2``: a vector written with the problem's points, read component by
    component (each point replaced by its coordinate, the rest by :mod:`solver.expr`)."""
    names = sorted(points, key=len, reverse=True)
    if not names or not re.search("|".join(rf"(?<!\w){re.escape(n)}(?!\w)" for n in names), text):
        _fail(text, 0, "a vector is written in brackets, e.g. (1; 2; 3)")
    pattern = re.compile("|".join(rf"(?<!\w){re.escape(n)}(?!\w)" for n in names))
    dims = {len(v) for v in points.values()}
    if len(dims) != 1:
        _fail(text, 0, "a vector is written in brackets, e.g. (1; 2; 3)")
    comps = []
    for k in range(dims.pop()):
        filled = pattern.sub(lambda m: f"({float(points[m.group()][k])!r})", text)
        comps.append(_number_at(text, filled, 0))
    return Vector(text, tuple(comps))


_XYZ = re.compile(r"(?<![A-Za-z])[xyz](?![A-Za-z])")
_PROBES = ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (2, 3, 5))


def plane_equation(text: str, left: tuple[str, int], right: tuple[str, int]) -> Vector:
    """``2x + y − z + 3 = 0``, ``z = (12 − 2x − y)/3``: the coefficients (A; B; C; D) of
    Ax + By + Cz + D = 0. Each side is read by :mod:`solver.expr` with x, y, z set to a few
    points (never evaluated as a formula of names): the value at the origin is D, the steps
    along the axes are A, B, C, and two more points check that the equation is linear."""
    values = []
    for point in _PROBES:
        total = 0.0
        for (side, at), sign in ((left, 1.0), (right, -1.0)):
            if not side.strip():
                _fail(text, at, "empty side of the equation")
            filled = _XYZ.sub(lambda m: f"({point['xyz'.index(m.group())]})", side)
            try:
                total += sign * evaluate(filled).value
            except ExpressionError as err:
                raise AnswerParseError(text, at + min(err.offset, len(side) - 1), err.reason) from None
        values.append(total)
    d = values[0]
    a, b, c = (values[k] - d for k in (1, 2, 3))
    for (x, y, z), v in zip(_PROBES[4:], values[4:]):
        if abs(a * x + b * y + c * z + d - v) > 1e-9 * max(1.0, abs(v)):
            _fail(text, left[1], "not the equation of a plane: Ax + By + Cz + D = 0")
    exact = not re.search(r"\d[.,]\d", left[0] + right[0])
    return Vector(text, tuple(Number(k, v, exact, None) for k, v in zip("ABCD", (a, b, c, d))))


@lru_cache(maxsize=4096)
def table(text: str) -> Table:
    """Rows by y, separated by newlines, ``;``, ``|`` or a `` / `` with spaces around it (a bare
    ``/`` is a fraction: ``9/2``); cells by spaces (then a comma is a decimal comma) or, in a
    row without spaces, by commas."""
    t = clean(text)
    rows = [r.strip() for r in re.split(r"[\n|;]+|\s+/\s+", t) if r.strip()]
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
