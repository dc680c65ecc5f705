"""The one safe expression parser: text in, an exact sympy number out.

Used for the numbers in problem files and for students' answers. Nothing here
evaluates the text as Python: it is tokenized, rewritten into a small Python
expression whose only names are our own placeholders, parsed with :mod:`ast`,
checked against a whitelist, and walked to build sympy objects directly. Every
refusal is an :class:`~solver.errors.ExpressionError` whose offset points at the
offending character of the original text.

Accepted syntax
    numbers        ``2``, ``2.1036``, ``2,1036`` (decimal comma), ``.5``, ``1e-10``, and powers
                   of ten as printed: ``3,1·10⁻⁸``, ``4,5·10^-4`` (a superscript run is one exponent)
                   (read exactly from their decimal text: 0.25 is 1/4)
    operators      ``+ - * / ** ^``, unary minus, parentheses, ``×`` ``·`` ``÷`` ``−``,
                   ``²`` ``³``, postfix ``%`` (÷100) and ``°`` (degrees → radians)
    implicit ×     ``2sqrt(3)``, ``2pi``, ``3(1+2)``, ``(1+2)(3+4)``, ``2√3``
    functions      ``sqrt`` ``√`` ``cbrt`` ``∛`` ``abs``; ``sin cos tan`` take radians,
                   ``sind cosd tand`` take degrees; ``asin acos atan`` (also ``arcsin`` …)
                   return radians, ``asind acosd atand`` return degrees
    constants      ``pi`` ``π`` ``e``

Bounds (each refusal says which): text length, token count, parenthesis depth,
syntax-tree size, exponent size, and the digits of any exact intermediate.

>>> parse("(7+sqrt(2))/4")
sqrt(2)/4 + 7/4
>>> parse("2,5")
5/2
>>> parse("2sqrt(3)")
2*sqrt(3)
>>> parse("sind(30)")
1/2
"""

from __future__ import annotations

import ast
import math
import re
from dataclasses import dataclass

import sympy as sp

from .errors import ExpressionError, ImpreciseValue
from .numeric import is_zero_exact, to_float

MAX_LENGTH = 1000
MAX_TOKENS = 400
MAX_PAREN_DEPTH = 40
MAX_NODES = 400
MAX_BITS = 4000          # about 1200 decimal digits in a numerator or denominator
MAX_LOG10 = 300          # refuse a power whose magnitude passes 10^300
MAX_MAGNITUDE = 1e305       # any value: past it, floats overflow within a few operations
_MAX_MAGNITUDE_EXACT = sp.Integer(10) ** 305
MAX_TRIG_ARG = 1e6       # refuse sin(10^300): no meaning, and costly to reduce

_DEG = sp.pi / 180

_CONSTANTS = {"pi": sp.pi, "e": sp.E}


def _cbrt(x):
    return sp.sign(x) * sp.cbrt(sp.Abs(x))


_FUNCTIONS = {
    "sqrt": sp.sqrt,
    "cbrt": _cbrt,
    "abs": sp.Abs,
    "sin": sp.sin, "cos": sp.cos, "tan": sp.tan,
    "sind": lambda x: sp.sin(x * _DEG), "cosd": lambda x: sp.cos(x * _DEG),
    "tand": lambda x: sp.tan(x * _DEG),
    "asin": sp.asin, "acos": sp.acos, "atan": sp.atan,
    "arcsin": sp.asin, "arccos": sp.acos, "arctan": sp.atan,
    "asind": lambda x: sp.asin(x) / _DEG, "acosd": lambda x: sp.acos(x) / _DEG,
    "atand": lambda x: sp.atan(x) / _DEG,
}
_TRIG = {"sin", "cos", "tan", "sind", "cosd", "tand"}

# Characters rewritten before tokenizing: (replacement, is-a-prefix-function)
_UNICODE = {
    "×": "*", "·": "*", "⋅": "*", "∙": "*", "÷": "/", "−": "-", "–": "-", "—": "-",
    "π": "pi", "²": "^2", "³": "^3", "％": "%",
}

_TOKEN = re.compile(r"""
    (?P<num>(?:\d+(?:[.,]\d*)?|[.]\d+)(?:[eE][+-]?\d+)?)
  | (?P<name>[A-Za-z_][A-Za-z_0-9]*)
  | (?P<op>\*\*|[-+*/^()%°√∛])
  | (?P<space>[ \t\r\n]+)
""", re.VERBOSE)


@dataclass(frozen=True)
class _Tok:
    kind: str      # num | name | op
    text: str
    pos: int       # offset in the original text


_SUPERSCRIPTS = {"⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8",
                 "⁹": "9", "⁻": "-", "⁺": "+"}


def _superscript(text: str, i: int, toks: list) -> int:
    """A power as printed, ``10⁻⁸`` or ``x²``: the run of superscripts is one exponent."""
    j = i
    while j < len(text) and text[j] in _SUPERSCRIPTS:
        j += 1
    exponent = "".join(_SUPERSCRIPTS[c] for c in text[i:j])
    toks += [_Tok("op", "^", i), _Tok("op", "(", i)]
    for sub in _TOKEN.finditer(exponent):
        if sub.lastgroup != "space":
            toks.append(_Tok(sub.lastgroup, sub.group(), i + sub.start()))
    toks.append(_Tok("op", ")", j - 1))
    return j


def _tokenize(text: str) -> list[_Tok]:
    toks: list[_Tok] = []
    i = 0
    while i < len(text):
        ch = text[i]
        if ch in _SUPERSCRIPTS and ch not in "²³" or (ch in "²³" and text[i + 1:i + 2] in _SUPERSCRIPTS):
            i = _superscript(text, i, toks)
            continue
        if ch in _UNICODE:
            rep = _UNICODE[ch]
            for sub in _TOKEN.finditer(rep):
                kind = sub.lastgroup
                toks.append(_Tok(kind, sub.group(), i))
            i += 1
            continue
        m = _TOKEN.match(text, i)
        if not m:
            raise ExpressionError(text, i, _describe_bad_char(ch))
        if m.lastgroup != "space":
            toks.append(_Tok(m.lastgroup, m.group(), i))
        i = m.end()
        if len(toks) > MAX_TOKENS:
            raise ExpressionError(text, i, f"too long: more than {MAX_TOKENS} symbols")
    return toks


def _describe_bad_char(ch: str) -> str:
    if ch == "\x00":
        return "NUL character is not allowed"
    if not ch.isprintable() or ch in "\u200b\u200c\u200d\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069\ufeff":
        return f"invisible or control character U+{ord(ch):04X} is not allowed"
    return f"unexpected character {ch!r}"


def _is_value_end(t: _Tok) -> bool:
    return t.kind == "num" or (t.kind == "name" and t.text not in _FUNCTIONS) or t.text in (")", "%", "°")


def _is_value_start(t: _Tok) -> bool:
    return t.kind in ("num", "name") or t.text == "("


class _Rewriter:
    """Turns tokens into Python source with placeholder names, keeping a position map."""

    def __init__(self, text: str, toks: list[_Tok]):
        self.text, self.toks = text, toks
        self.out: list[str] = []
        self.posmap: list[int] = []          # source column -> original offset
        self.numbers: dict[str, tuple[str, int]] = {}
        self.is_decimal: dict[str, bool] = {}   # written with a decimal point or exponent
        self.literals: list[str] = []
        self.names_used = False               # pi, e, functions: not a lone decimal

    def emit(self, s: str, pos: int) -> None:
        self.out.append(s)
        self.posmap.extend([pos] * len(s))

    def run(self) -> str:
        toks, depth = self.toks, 0
        for k, t in enumerate(toks):
            prev = toks[k - 1] if k else None
            if prev is not None and _is_value_end(prev) and _is_value_start(t):
                if prev.kind == "num" and t.kind == "num":
                    raise ExpressionError(self.text, t.pos, "two numbers in a row: missing operator?")
                self.emit("*", t.pos)
            if t.text == "(":
                depth += 1
                if depth > MAX_PAREN_DEPTH:
                    raise ExpressionError(self.text, t.pos, f"parentheses nested deeper than {MAX_PAREN_DEPTH}")
            elif t.text == ")":
                depth -= 1
            self._emit_token(k, t)
        self.emit(" ", len(self.text))
        return "".join(self.out)

    def _emit_token(self, k: int, t: _Tok) -> None:
        if t.kind == "num":
            name = f"_n{len(self.numbers)}"
            self.numbers[name] = _decimal(self.text, t)
            self.is_decimal[name] = any(c in t.text for c in ".,eE")
            self.literals.append(t.text)
            self.emit(name, t.pos)
        elif t.kind == "name":
            if t.text not in _FUNCTIONS and t.text not in _CONSTANTS:
                raise ExpressionError(self.text, t.pos, f"unknown name {t.text!r}")
            nxt = self.toks[k + 1] if k + 1 < len(self.toks) else None
            if t.text in _FUNCTIONS and (nxt is None or nxt.text != "("):
                raise ExpressionError(self.text, t.pos, f"{t.text} needs parentheses: {t.text}(...)")
            self.names_used = True
            self.emit(t.text, t.pos)
        elif t.text == "^":
            self.emit("**", t.pos)
        elif t.text == "%":
            self.names_used = True
            self.emit("*_pct", t.pos)
        elif t.text == "°":
            self.names_used = True
            self.emit("*_deg", t.pos)
        else:
            self.emit(t.text, t.pos)


def _expand_radicals(text: str, toks: list[_Tok]) -> list[_Tok]:
    """√2 binds to the one number or constant after it (√2/4 is sqrt(2)/4); √(…) is a call."""
    out: list[_Tok] = []
    k = 0
    while k < len(toks):
        t = toks[k]
        if t.text not in ("√", "∛"):
            out.append(t)
            k += 1
            continue
        fn = _Tok("name", "sqrt" if t.text == "√" else "cbrt", t.pos)
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        if nxt is not None and nxt.text == "(":
            out.append(fn)
            k += 1
        elif nxt is not None and (nxt.kind == "num" or nxt.text in _CONSTANTS):
            out += [fn, _Tok("op", "(", t.pos), nxt, _Tok("op", ")", nxt.pos)]
            k += 2
        else:
            raise ExpressionError(text, t.pos, f"{t.text} must be followed by a number or (…)")
    return out


def _decimal(text: str, t: _Tok) -> tuple[str, int]:
    """A checked numeric literal as (mantissa with a decimal point, power of ten)."""
    s = t.text.replace(",", ".")
    mant, _, exp = s.lower().partition("e")
    if exp and abs(int(exp)) > MAX_LOG10:
        raise ExpressionError(text, t.pos, f"exponent {exp} is too large")
    if len(mant) > 300:
        raise ExpressionError(text, t.pos, "number has too many digits")
    if mant.endswith("."):
        mant += "0"
    if mant.startswith("."):
        mant = "0" + mant
    return mant, int(exp or 0)


def _exact_literal(lit: tuple[str, int]) -> sp.Rational:
    mant, exp = lit
    return sp.Rational(mant) * sp.Integer(10) ** exp


def _syntax_tree(text: str, max_length: int) -> tuple[ast.expr, "_Rewriter"]:
    """Tokenize, rewrite and parse ``text``; nothing is evaluated yet."""
    if not isinstance(text, str):
        raise ExpressionError(str(text), 0, "not text")
    if len(text) > max_length:
        raise ExpressionError(text[:200], 0, f"too long: {len(text)} characters (limit {max_length})")
    if not text.strip():
        raise ExpressionError(text, 0, "empty expression")
    toks = _expand_radicals(text, _tokenize(text))
    rw = _Rewriter(text, toks)
    source = rw.run()
    try:
        tree = ast.parse(source, mode="eval")
    except SyntaxError as exc:
        col = (exc.offset or 0) - 1
        if col < 0 or col >= len(source.rstrip()):   # the error is at the end: point at the last symbol
            pos = len(text.rstrip()) - 1
        else:
            pos = rw.posmap[col]
        raise ExpressionError(text, max(0, min(pos, len(text) - 1)), "syntax error") from None
    except (RecursionError, MemoryError):
        raise ExpressionError(text, 0, "expression nested too deeply") from None
    return tree.body, rw


def parse(text: str, *, max_length: int = MAX_LENGTH) -> sp.Expr:
    """Parse ``text`` into an exact real sympy number, or raise ExpressionError."""
    tree, rw = _syntax_tree(text, max_length)
    return _Builder(text, rw).build(tree, 0)


@dataclass(frozen=True)
class Evaluated:
    """A float reading of an expression, for fast grading.

    ``exact_form``: written without decimal literals (fractions, radicals, π);
    ``half_ulp``: for a lone decimal literal, half a unit in its last written place.
    """

    value: float
    exact_form: bool
    half_ulp: float | None


def evaluate(text: str, *, max_length: int = MAX_LENGTH) -> Evaluated:
    """Parse ``text`` and evaluate it in floats (same syntax and bounds as :func:`parse`).

    >>> evaluate("2,1036").half_ulp
    5e-05
    >>> evaluate("(7+sqrt(2))/4").exact_form
    True
    """
    plain = _PLAIN_DECIMAL.match(text) if len(text) <= 64 else None
    if plain and abs(int(plain.group(2) or 0)) <= MAX_LOG10:
        # a lone decimal number, the commonest answer: no syntax tree needed
        lit = plain.group(1)
        value = float(lit.replace(",", "."))
        decimal = any(c in lit for c in ".,eE")
        return Evaluated(value, not decimal, _half_ulp(lit.lstrip("+-")) if decimal else None)
    sci = _SCIENTIFIC.match(text) if len(text) <= 64 else None
    if sci:
        # a number as printed, 3,1·10⁻⁸: read as the literal 3.1e-8 (correctly rounded), the
        # last place written known as in any decimal
        mant = sci.group(1).replace(",", ".").replace("−", "-")
        exp = int((sci.group(2) or sci.group(3).translate(_SUPER_DIGITS)).replace("−", "-"))
        if abs(exp) <= MAX_LOG10:
            decimal = "." in mant
            return Evaluated(float(f"{mant}e{exp}"), not decimal,
                             _half_ulp(f"{mant.lstrip('+-')}e{exp}") if decimal else None)
    tree, rw = _syntax_tree(text, max_length)
    fb = _FloatBuilder(text, rw)
    try:
        value = fb.build(tree, 0)
    except ExpressionError:
        if not fb.suspicious:
            raise
        value = math.inf     # refused in floats after a step floats cannot be trusted with: exact decides
    if fb.suspicious or abs(value) > 1e12:
        # a divisor within rounding of 0, a sum that cancels, a sine or cosine at a zero, tan
        # near a pole, a huge value: floats cannot tell an undefined expression from a large
        # one, so the exact walk decides (and refuses), and its value is evaluated strictly
        value = _precise_float(text, _Builder(text, rw).build(tree, 0))
    lone = len(rw.numbers) == 1 and isinstance(tree, (ast.Name, ast.UnaryOp)) and not rw.names_used
    return Evaluated(value, not fb.decimals, _half_ulp(rw.literals[0]) if lone and fb.decimals else None)


def _precise_float(text: str, exact: sp.Expr) -> float:
    try:
        return to_float(exact)
    except (ImpreciseValue, OverflowError):
        raise ExpressionError(text, 0, "value cannot be evaluated precisely") from None


_PLAIN_DECIMAL = re.compile(r"\s*([+-]?(?:\d{1,30}(?:[.,]\d{1,30})?|[.,]\d{1,30})(?:[eE]([+-]?\d{1,3}))?)\s*\Z")


_SCIENTIFIC = re.compile(r"\s*([+\-−]?\d{1,30}(?:[.,]\d{1,30})?)\s*[·*×⋅]\s*10\s*(?:\^\s*\(?\s*([+\-−]?\d{1,3})\s*\)?"
                         r"|([⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]{1,3}))\s*\Z")
_SUPER_DIGITS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")


def _half_ulp(literal: str) -> float:
    mant, _, exp = literal.replace(",", ".").lower().partition("e")
    frac = mant.partition(".")[2]
    return 0.5 * 10.0 ** (int(exp or 0) - len(frac))


_MATH = {
    "sqrt": math.sqrt, "cbrt": lambda x: math.copysign(abs(x) ** (1 / 3), x), "abs": abs,
    "sin": math.sin, "cos": math.cos, "tan": math.tan,
    "sind": lambda x: math.sin(math.radians(x)), "cosd": lambda x: math.cos(math.radians(x)),
    "tand": lambda x: math.tan(math.radians(x)),
    "asin": math.asin, "acos": math.acos, "atan": math.atan,
    "arcsin": math.asin, "arccos": math.acos, "arctan": math.atan,
    "asind": lambda x: math.degrees(math.asin(x)), "acosd": lambda x: math.degrees(math.acos(x)),
    "atand": lambda x: math.degrees(math.atan(x)),
}


class _Walk:
    """What both walks share: the text, the position map, and the size and depth bounds."""

    def __init__(self, text: str, rw: "_Rewriter"):
        self.text, self.rw, self.nodes = text, rw, 0

    def pos(self, node: ast.AST) -> int:
        col = getattr(node, "col_offset", 0)
        return self.rw.posmap[col] if col < len(self.rw.posmap) else 0

    def fail(self, node: ast.AST, reason: str):
        raise ExpressionError(self.text, self.pos(node), reason)

    def guard(self, node: ast.AST, depth: int) -> None:
        self.nodes += 1
        if self.nodes > MAX_NODES:
            self.fail(node, f"expression too large (more than {MAX_NODES} parts)")
        if depth > MAX_PAREN_DEPTH * 2:
            self.fail(node, "expression nested too deeply")


class _FloatBuilder(_Walk):
    """The same whitelisted walk as _Builder, in floats (no sympy objects: fast)."""

    def __init__(self, text: str, rw: "_Rewriter"):
        super().__init__(text, rw)
        self.decimals = False
        self.suspicious = False   # a step floats cannot be trusted with

    def build(self, node, depth: int) -> float:
        self.guard(node, depth)
        try:
            v = self._node(node, depth)
        except (OverflowError, ZeroDivisionError, ValueError) as err:
            return self.fail(node, _float_reason(err))
        if not math.isfinite(v) or abs(v) > MAX_MAGNITUDE:
            self.fail(node, "number too large")
        return v

    def _node(self, node, depth: int) -> float:
        if isinstance(node, ast.Name):
            return self.name(node)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = self.build(node.operand, depth + 1)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp):
            a, b = self.build(node.left, depth + 1), self.build(node.right, depth + 1)
            op = node.op
            if isinstance(op, (ast.Add, ast.Sub)):
                r = a + b if isinstance(op, ast.Add) else a - b
                if abs(r) <= 1e-9 * max(abs(a), abs(b)) and (a or b):
                    self.suspicious = True   # cancellation: the exact value may be 0, or far from r
                term = b if isinstance(op, ast.Add) else -b
                if (a and r == term) or (b and r == a):
                    self.suspicious = True   # 1 + 10^-300 is 1 in floats, not exactly (10^-300 − 1 too): its size matters
                return r
            if isinstance(op, ast.Mult):
                r = a * b
                if a and b and abs(r) < 1e-290:
                    self.suspicious = True   # underflow: 0 or a subnormal in floats, exact is not
                return r
            if isinstance(op, ast.Div):
                if b == 0:
                    self.fail(node.right, "division by zero")
                if abs(b) < 1e-9 * max(1.0, abs(a)):
                    self.suspicious = True
                return a / b
            if isinstance(op, ast.Pow):
                if abs(b) > 10_000 or (a != 0 and abs(b * math.log10(abs(a))) > MAX_LOG10):
                    self.fail(node, "power too large")
                if a == 0 and b <= 0:
                    self.fail(node, "0 to a power that is not positive")
                if a < 0 and not float(b).is_integer():
                    # tan(pi/4) is 0.999… in floats and 1 exactly: only exact knows whether the
                    # exponent of a negative base is an integer, so exact decides (or refuses)
                    self.suspicious = True
                    self.fail(node, "not a real number")
                if abs(b) > 64 and not float(a).is_integer():
                    self.suspicious = True   # the exact value's size grows with the exponent: bounded there
                if not float(b).is_integer():
                    self.suspicious = True   # a fractional exponent: its exact denominator decides (≤ 12)
                return a ** b
            return self.fail(node, "operator not allowed")
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in _MATH or node.keywords or len(node.args) != 1:
                self.fail(node, "call not allowed")
            x = self.build(node.args[0], depth + 1)
            name = node.func.id
            if name in _TRIG and abs(x) > MAX_TRIG_ARG:
                self.fail(node.args[0], "angle too large")
            if name == "sqrt" and x < 0:
                self.fail(node.args[0], "square root of a negative number")
            if name in ("tan", "tand"):
                c = math.cos(math.radians(x) if name == "tand" else x)
                if abs(c) < 1e-9:
                    self.suspicious = True
            r = _MATH[name](x)
            if name in _TRIG and x != 0 and abs(r) < 1e-9:
                self.suspicious = True       # cos(pi/2) is 6e-17 in floats, 0 exactly
            return r
        return self.fail(node, "not allowed here")

    def name(self, node) -> float:
        if node.id in self.rw.numbers:
            mant, exp = self.rw.numbers[node.id]
            if self.rw.is_decimal[node.id]:
                self.decimals = True
            return float(f"{mant}e{exp}")   # correctly rounded, like the exact value's float
        return {"pi": math.pi, "e": math.e, "_pct": 0.01, "_deg": math.pi / 180}.get(node.id) or self.fail(
            node, f"{node.id} is a function, not a number")


def _float_reason(err: Exception) -> str:
    if isinstance(err, ZeroDivisionError):
        return "division by zero"
    if isinstance(err, OverflowError):
        return "number too large"
    return "outside the function's domain"


class _Builder(_Walk):
    """Walks a whitelisted syntax tree and builds sympy numbers, bounding their cost."""

    def build(self, node: ast.AST, depth: int) -> sp.Expr:
        self.guard(node, depth)
        if isinstance(node, ast.Name):
            return self.name(node)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = self.build(node.operand, depth + 1)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp):
            return self.binop(node, depth)
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        return self.fail(node, "not allowed here")

    def name(self, node: ast.Name) -> sp.Expr:
        if node.id in self.rw.numbers:
            return _exact_literal(self.rw.numbers[node.id])
        if node.id in _CONSTANTS:
            return _CONSTANTS[node.id]
        if node.id == "_pct":
            return sp.Rational(1, 100)
        if node.id == "_deg":
            return _DEG
        return self.fail(node, f"{node.id} is a function, not a number")

    def binop(self, node: ast.BinOp, depth: int) -> sp.Expr:
        a = self.build(node.left, depth + 1)
        b = self.build(node.right, depth + 1)
        op = node.op
        if isinstance(op, ast.Add):
            r = a + b
        elif isinstance(op, ast.Sub):
            r = a - b
        elif isinstance(op, ast.Mult):
            r = a * b
        elif isinstance(op, ast.Div):
            if is_zero_exact(b):
                self.fail(node.right, "division by zero")
            r = a / b
        elif isinstance(op, ast.Pow):
            r = self.power(node, a, b)
        else:
            return self.fail(node, "operator not allowed")
        return self.checked(node, r)

    def power(self, node: ast.BinOp, a: sp.Expr, b: sp.Expr) -> sp.Expr:
        if not b.is_number or not a.is_number:
            self.fail(node, "power of a non-number")
        if a.is_zero and (b.is_negative or b.is_zero):
            self.fail(node, "0 to a power that is not positive")
        try:
            fb = float(b)
            fa = abs(float(a))
        except (TypeError, ValueError, OverflowError):
            return self.fail(node, "power too large")
        if abs(fb) > 10_000 or (fa > 0 and abs(fb * math.log10(fa)) > MAX_LOG10):
            self.fail(node, "power too large")
        if b.is_Rational and not b.is_Integer and b.q > 12:
            self.fail(node, "fractional exponent with a large denominator")
        if b.is_Rational and _rational_bits(a) * abs(int(b.p)) > MAX_BITS:
            # (1 + 10^-300)^10000 is close to 1, so the log bound passes it, but its exact
            # numerator has ten million bits: bound the size before building it
            self.fail(node, "number too large (too many digits)")
        if a.is_negative and not b.is_Integer:
            self.fail(node, "not a real number (a negative number to a fractional power)")
        return a ** b

    def call(self, node: ast.Call, depth: int) -> sp.Expr:
        if not isinstance(node.func, ast.Name) or node.func.id not in _FUNCTIONS:
            self.fail(node, "call not allowed")
        if node.keywords or len(node.args) != 1:
            self.fail(node, f"{node.func.id} takes exactly one argument")
        arg = self.build(node.args[0], depth + 1)
        name = node.func.id
        if name in _TRIG:
            try:
                big = abs(float(arg)) > MAX_TRIG_ARG
            except (TypeError, ValueError, OverflowError):
                big = True
            if big:
                self.fail(node.args[0], "angle too large")
        if name == "sqrt" and arg.is_negative:
            self.fail(node.args[0], "square root of a negative number")
        if name in ("asin", "acos", "arcsin", "arccos", "asind", "acosd") and abs(float(arg)) > 1:
            self.fail(node.args[0], f"{name} needs an argument between -1 and 1")
        return self.checked(node, _FUNCTIONS[name](arg))

    def checked(self, node: ast.AST, r: sp.Expr) -> sp.Expr:
        if r.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            self.fail(node, "undefined value (division by zero or infinity)")
        if r.has(sp.I):
            self.fail(node, "not a real number")
        if _rational_bits(r) > MAX_BITS:
            self.fail(node, "number too large (too many digits)")
        if _coefficient_too_large(r):
            self.fail(node, "number too large")    # as the float reading refuses it
        return r


def _coefficient_too_large(x: sp.Expr) -> bool:
    """|x|, or its rational coefficient or term (10^310·√2, 10^310 + √2), beyond MAX_MAGNITUDE."""
    c = x if x.is_Rational else x.as_coeff_Mul()[0] if x.is_Mul else x.as_coeff_Add()[0] if x.is_Add else None
    if c is not None and c.is_Rational and c != 0 and abs(c) > _MAX_MAGNITUDE_EXACT:
        return True
    if x.is_Pow or x.is_Mul:        # where magnitudes multiply: 3 digits tell (terms cancel only in sums)
        try:
            return abs(x.evalf(3)) > _MAX_MAGNITUDE_EXACT
        except (TypeError, ValueError):
            return False
    return False


def _rational_bits(x: sp.Expr) -> float:
    """The size of the largest exact rational inside ``x``: log2 of its numerator or denominator."""
    if x.is_Rational:
        return max(math.log2(abs(int(x.p)) or 1), math.log2(int(x.q)))
    return max((_rational_bits(r) for r in x.atoms(sp.Rational)), default=0.0)
