"""Numbers, vectors and verdicts as text, LaTeX and JSON leaves (printing apart from the math).

Human text follows the lecture's typography: √ for square roots, "·" for products, the
minus sign "−" (U+2212), a decimal comma and ";" between vector components in Vietnamese.
An exact number is printed in the shortest of a few equivalent forms (one fraction, or a
rational part plus radical terms such as 608/√5866), a vector with its common factor taken
out ((9; 3; 76)/√5866), an angle in degrees by its arccos. JSON's ``exact`` stays sympy's
own string (a machine reads it).

An exact form is shown only when a student could write it (:func:`readable`: at most 40
characters, no radical inside a radical, no fraction with more than 6 digits): otherwise the page
shows the decimal, and the exact form goes to a folded detail (:func:`exact_form`). Powers
are superscripts ((3 + √2)², never ``^2``), and a number of few digits times a power of ten is
written so (1·10⁻²⁰, 1,4·10⁻⁵⁹), never as a 20-digit fraction. Numbers the problem gives as
decimals (k_d = 0,25) stay decimals wherever they stand (:func:`given_decimals`).
"""

from __future__ import annotations

import math
import re
from contextlib import contextmanager
from contextvars import ContextVar
from functools import lru_cache, reduce

import sympy as sp
from sympy.printing.str import StrPrinter

from ..derivation import Table, Undefined
from ..numeric import MAX_PRECISION_BITS, is_zero_exact, to_float
from .wording import reason_text, record_text, status_text

MINUS = "−"
READABLE_CHARS = 40      # past this an exact form is no longer one a student could write
FRACTION_DIGITS = 6      # nor a fraction with more digits than this in a number
_SUPERSCRIPT = str.maketrans("0123456789-−", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁻")

# How many decimal places the problem's own decimals have, while its page is built (build.build
# sets it): a problem stated in decimals is worked in them. With k_d = 0,25 given, 1/4 is 0,25 in
# every line, and so is any fraction that ends within as many places (0 − 10,5 = −10,5, not −21/2).
_GIVEN_DECIMALS: ContextVar[int] = ContextVar("given_decimals", default=0)


@contextmanager
def given_decimals(problem):
    """Print the fractions that end within the places of ``problem``'s decimals as decimals."""
    places = max((_places(r) for r in _decimals_in(getattr(problem, "raw", {}).get("given", {}))), default=0)
    token = _GIVEN_DECIMALS.set(min(places, 4))
    try:
        yield
    finally:
        _GIVEN_DECIMALS.reset(token)


def _places(r) -> int:
    """The decimal places of a terminating fraction (1/4: 2)."""
    n = 0
    while not (r * 10 ** n).is_Integer:
        n += 1
    return n


def _as_given_decimal(r) -> bool:
    """A fraction a problem in decimals writes as a decimal (within its places)."""
    places = _GIVEN_DECIMALS.get()
    return bool(places) and not r.is_Integer and _terminates(r) and _places(r) <= places


def _decimals_in(value):
    """The non-integer rationals of a problem's raw data: TOML floats, read from their decimal text."""
    if isinstance(value, dict):
        for v in value.values():
            yield from _decimals_in(v)
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from _decimals_in(v)
    elif isinstance(value, sp.Rational) and not value.is_Integer and _terminates(value):
        yield value


def _terminates(r) -> bool:
    q = int(r.q)
    for p in (2, 5):
        while q % p == 0:
            q //= p
    return q == 1


def superscript(n: int) -> str:
    """An exponent as the lecture prints it: ², ⁻²⁰."""
    return str(n).translate(_SUPERSCRIPT)


def _power_of_ten(r, lang: str) -> str | None:
    """A rational of few significant digits but many zeros as m·10ᵏ (1·10⁻²⁰, 1,4·10⁻⁵⁹), exactly;
    None when its plain form is short or it is no such number."""
    if r == 0 or not _terminates(r) or max(len(str(abs(int(r.p)))), len(str(int(r.q)))) <= FRACTION_DIGITS:
        return None
    mag = abs(r)
    k = math.floor(math.log10(mag.p) - math.log10(mag.q))
    while mag / sp.Integer(10) ** k >= 10:
        k += 1
    while mag / sp.Integer(10) ** k < 1:
        k -= 1
    mant = mag / sp.Integer(10) ** k
    for places in range(FRACTION_DIGITS):
        if (mant * 10 ** places).is_Integer:
            break
    else:
        return None
    text = f"{float(mant):.{places}f}"
    if sp.Rational(text) != mant:
        return None
    text = text.replace(".", ",") if lang == "vi" else text
    return (MINUS if r < 0 else "") + f"{text}·10{superscript(k)}"


class _TextPrinter(StrPrinter):
    """sympy's printer with the lecture's symbols: √k, a·b, −, π, arccos; constants lead a sum."""

    def __init__(self, lang: str = "en"):
        super().__init__()
        self.lang = lang

    def _print_Integer(self, expr):
        ten = _power_of_ten(expr, self.lang)
        if ten:
            return ten
        return MINUS + str(-expr.p) if expr.p < 0 else str(expr.p)

    def _print_Rational(self, expr):
        ten = _power_of_ten(expr, self.lang)
        if ten or _as_given_decimal(expr):
            return ten or given_number(expr, self.lang)
        sign = MINUS if expr.p < 0 else ""
        return f"{sign}{abs(expr.p)}/{expr.q}"

    def _print_Float(self, expr):
        return _float_str(float(expr), lang=self.lang)

    def _print_Pi(self, expr):
        return "π"

    def _print_acos(self, expr):
        return f"arccos({self._print(expr.args[0])})"

    def _print_Pow(self, expr):
        base, e = expr.args
        if e == sp.Rational(1, 2):
            return "√" + self._radicand(base)
        if e == sp.Rational(-1, 2):
            return "1/√" + self._radicand(base)
        if e == -1:
            return "1/" + self._factor(base)
        if e.is_Integer:
            return self._factor(base) + superscript(int(e))     # (3 + √2)², never ^2
        return f"{self._factor(base)}^{self._factor(e)}"

    def _radicand(self, base):
        s = self._print(base)
        return s if base.is_Integer and base >= 0 or base.is_Symbol else f"({s})"

    def _factor(self, expr):
        """``expr`` as one factor of a product: sums, negatives and quotients in parentheses."""
        s = self._print(expr)
        plain = expr.is_Atom and not (expr.is_Rational and not expr.is_Integer) and not s.startswith(MINUS)
        return s if plain or expr.is_Pow and expr.exp == sp.Rational(1, 2) else f"({s})"

    def _print_Mul(self, expr):
        if _negative(expr):
            inner = -expr
            s = self._print(inner)
            return MINUS + (f"({s})" if inner.is_Add else s)
        num, den = sp.fraction(expr)
        factors = sp.Mul.make_args(num)
        texts = [self._factor(f) if len(factors) > 1 or f.is_Add and den != 1 else self._print(f)
                 for f in factors]
        num_s = texts[0]
        for f, text in zip(factors[1:], texts[1:]):
            # 3√3 as the lecture writes it; other products with a centred dot
            num_s += text if factors[0].is_Integer and text.startswith("√") and f is factors[1] else "·" + text
        if den == 1:
            return num_s
        den_s = self._print(den)
        if den.is_Mul or den.is_Add or den.is_Pow and den.exp != sp.Rational(1, 2):
            den_s = f"({den_s})"
        return f"{num_s}/{den_s}"

    def _print_Add(self, expr):
        terms = _ordered_terms(expr)
        if all(_negative(t) for t in terms):
            return MINUS + "(" + self._print_Add(-expr) + ")"
        return _join_terms([self._print(t) if not _negative(t) else self._print(-t) for t in terms],
                           [_negative(t) for t in terms])


def _negative(x) -> bool:
    """A term printed with a leading minus: a negative coefficient."""
    if x.is_number and x.is_Rational:
        return x < 0
    coeff, _ = x.as_coeff_Mul()
    return coeff < 0


def _ordered_terms(expr) -> list:
    """The rational constant first (7 + √2), then sympy's order; a positive term leads."""
    terms = list(sp.Add.make_args(expr))
    terms.sort(key=lambda t: (not t.is_Rational, sp.default_sort_key(t)))
    lead = next((i for i, t in enumerate(terms) if not _negative(t)), 0)
    return [terms[lead]] + terms[:lead] + terms[lead + 1:]


def _join_terms(texts: list[str], negative: list[bool]) -> str:
    out = (MINUS if negative[0] else "") + texts[0]
    for text, neg in zip(texts[1:], negative[1:]):
        out += (f" {MINUS} " if neg else " + ") + text
    return out


_PRINTERS = {lang: _TextPrinter(lang) for lang in ("en", "vi")}


def _print(x, lang: str) -> str:
    return _PRINTERS.get(lang, _PRINTERS["en"]).doprint(x)


def _exact_str(x, lang: str = "en") -> str:
    """The shortest clear exact form of a number (ties keep the single fraction)."""
    if isinstance(x, sp.Basic) and not x.is_Rational:
        return _cached_exact_str(x, lang, _GIVEN_DECIMALS.get())   # the same radicals come back in many steps
    return _exact_str_uncached(x, lang)


@lru_cache(maxsize=4096)
def _cached_exact_str(x, lang: str, decimals: int) -> str:
    return _exact_str_uncached(x, lang)


def _exact_str_uncached(x, lang: str = "en") -> str:
    if isinstance(x, float):
        return _float_str(x, lang=lang)
    if isinstance(x, int):
        x = sp.Integer(x)
    if not isinstance(x, sp.Basic):
        return str(x)
    if x.is_Rational or not x.is_number:
        return _print(x, lang)
    if _is_degrees(x):
        return _print(x * sp.pi / 180, lang)
    forms = [_quotient_form(x, lang), _split_form(x, lang)]
    return min((f for f in forms if f), key=len)


def _quotient_form(x, lang: str) -> str:
    """One fraction: (7 + √2)/9, −(7 + √2)/9."""
    num, den = sp.fraction(sp.together(x))
    neg = all(_negative(t) for t in sp.Add.make_args(num))
    if neg:
        num = -num
    text = _print(num, lang)
    if den != 1:
        if num.is_Add:
            text = f"({text})"
        den_text = _print(den, lang)
        text += "/" + (f"({den_text})" if den.is_Mul or den.is_Add else den_text)
    elif neg and num.is_Add:
        text = f"({text})"
    return (MINUS if neg else "") + text


def _split_form(x, lang: str) -> str | None:
    """A rational part and radical terms, each as short as it goes: 0,2 + 608/√5866."""
    terms = list(sp.Add.make_args(sp.expand(x)))
    if len(terms) > 6:
        return None
    rational = [t for t in terms if t.is_Rational]
    others = [t for t in terms if not t.is_Rational]
    texts, negs = [], []
    for r in rational:
        texts.append(_terminating_decimal(abs(r), lang) if others else _print(abs(r), lang))
        negs.append(r < 0)
    for t in others:
        texts.append(_radical_term(-t if _negative(t) else t, lang))
        negs.append(_negative(t))
    if not texts:
        return None
    lead = next((i for i, n in enumerate(negs) if not n), 0)
    order = [lead] + [i for i in range(len(texts)) if i != lead]
    return _join_terms([texts[i] for i in order], [negs[i] for i in order])


def _radical_term(t, lang: str) -> str:
    """c·√k as printed, or as (c·k)/√k when that is a whole number over the root and shorter."""
    plain = _print(t, lang)
    coeff, rest = t.as_coeff_Mul()
    if rest.is_Pow and rest.exp == sp.Rational(1, 2) and rest.base.is_Integer:
        over = coeff * rest.base
        if over.is_Integer:
            alt = f"{_print(over, lang)}/√{rest.base}"
            if len(alt) < len(plain):
                return alt
    return plain


def _terminating_decimal(r, lang: str) -> str:
    """A fraction whose decimal stops within 4 places, as that decimal (1/5 → 0,2)."""
    q = r.q
    for p in (2, 5):
        while q % p == 0:
            q //= p
    if q != 1:
        return _print(r, lang)
    text = f"{float(r):.4f}".rstrip("0").rstrip(".")
    if sp.Rational(text) != r:
        return _print(r, lang)
    return text.replace(".", ",") if lang == "vi" else text


def _is_degrees(x) -> bool:
    """An angle in degrees, 180·arccos(…)/π: printed by its arccos and ≈ …°."""
    return isinstance(x, sp.Basic) and x.has(sp.acos) and x.has(sp.pi)


def _vector_str(v: tuple, lang: str) -> str:
    """(a; b; c), or with a common radical factor taken out when that is shorter: (9; 3; 76)/√5866."""
    if all(isinstance(c, sp.Basic) for c in v) and not all(c.is_Rational for c in v):
        return _cached_vector_str(v, lang, _GIVEN_DECIMALS.get())
    return _vector_str_uncached(v, lang)


@lru_cache(maxsize=2048)
def _cached_vector_str(v: tuple, lang: str, decimals: int) -> str:
    return _vector_str_uncached(v, lang)


def _vector_str_uncached(v: tuple, lang: str) -> str:
    sep = "; " if lang == "vi" else ", "
    if _GIVEN_DECIMALS.get() and all(isinstance(c, (int, sp.Rational)) and _terminates(sp.Rational(c))
                                     and _places(sp.Rational(c)) <= 4 for c in v):
        # a problem in decimals: a vector of terminating fractions in decimals alike, (0,45; 0,15; 0,8)
        return "(" + sep.join(given_number(sp.Rational(c), lang) for c in v) + ")"
    plain = "(" + sep.join(exact_form(c, lang) for c in v) + ")"
    factored = _factored_vector(v, lang, sep)
    return factored if factored and len(factored) < len(plain) else plain


def _factored_vector(v: tuple, lang: str, sep: str) -> str | None:
    factored = _vector_factor(v, lang, sep)
    return factored[0] if factored else None


def _vector_factor(v: tuple, lang: str, sep: str):
    """(text, inner components, g, root) of the shortest v = g/root · inner, or None."""
    comps = [sp.Integer(c) if isinstance(c, int) else c for c in v]
    if any(not (isinstance(c, sp.Basic) and c.is_number) for c in comps):
        return None
    nonzero = [c for c in comps if c != 0]
    if len(nonzero) < 2 or len(comps) > 3:
        return None           # a plane's (A, B, C, D) or a row of depths is not a direction
    best = None
    for root in _common_roots(nonzero):     # a radical factor only: (1/2; 0; 0) stays as it is
        scaled = [sp.expand(c * root) for c in comps]
        coeffs = [c.as_coeff_Mul()[0] for c in scaled if c != 0]
        if not all(c.is_Rational for c in coeffs):
            continue
        g = _rational_gcd(coeffs)
        inner = [sp.expand(c / g) for c in scaled]
        text = "(" + sep.join(_exact_str(c, lang) for c in inner) + ")" + _factor_suffix(g, root, lang)
        if g.p != 1:
            text = _print(sp.Integer(g.p), lang) + "·" + text
        if best is None or _plainness(text) < _plainness(best[0]):
            best = (text, inner, g, root)
    return best


def _plainness(text: str) -> tuple:
    """Shorter first; at equal length, fewer radicals inside the parentheses."""
    return len(text), text.count("√")


def _common_roots(values) -> list:
    """Every √k in the values: the candidate radicals of a common factor 1/√k."""
    roots = {p for c in values for p in c.atoms(sp.Pow) if p.exp == sp.Rational(1, 2) and p.base.is_Integer}
    return sorted(roots, key=sp.default_sort_key)


def _rational_gcd(values) -> sp.Rational:
    num = reduce(math.gcd, (abs(int(c.p)) for c in values))
    den = reduce(lambda a, b: a * b // math.gcd(a, b), (int(c.q) for c in values))
    return sp.Rational(num, den)


def _factor_suffix(g, root, lang: str) -> str:
    """The divisor of a factored vector: /√k or /(q√k)."""
    radical = _print(root, lang)
    return f"/{radical}" if g.q == 1 else f"/({g.q}{radical})"


def _float_str(v: float, digits: int = 6, lang: str = "en") -> str:
    if v == 0:
        return "0"
    s = f"{v:.{digits}g}"
    if "e" in s:                                  # 1e-20 as the lecture writes it: 1·10⁻²⁰
        mant, exp = s.split("e")
        s = f"{mant}·10{superscript(int(exp))}"
    s = s.replace("-", MINUS)
    return s.replace(".", ",") if lang == "vi" else s


def _is_whole(v) -> bool:
    return isinstance(v, (int, sp.Integer))


def _fixed_str(v: float, places: int, lang: str) -> str:
    """``v`` with exactly ``places`` decimals (one number of decimals for a whole list)."""
    if v == 0:
        return "0"
    s = f"{v:.{places}f}"
    if float(s) == 0:
        s = s.lstrip("-")
    s = s.replace("-", MINUS)
    return s.replace(".", ",") if lang == "vi" else s


def _list_places(values: list[float], digits: int = 6) -> int | None:
    """The decimals a list is printed with: enough for ``digits`` significant digits of its
    largest entry, fewer when every entry ends sooner; None when the list needs powers of ten."""
    rounded = [abs(v) for v in values if v != int(v)] or [abs(v) for v in values]
    big = max(rounded, default=0.0)          # whole entries (1 in (0,707107; 1; 0)) are printed whole
    if big == 0:
        return 0
    if big >= 10 ** digits or big < 1e-4:
        return None
    places = max(0, digits - 1 - math.floor(math.log10(big)))
    needed = 0
    for v in values:
        text = f"{v:.{places}f}".rstrip("0")
        needed = max(needed, len(text.partition(".")[2]))
    return needed


_NEUTRAL_MINUS = re.compile(r"(?<![\w.])-(?=[\d(])")
_DECIMAL_POINT = re.compile(r"(?<=\d)\.(?=\d)")
_INNER_BRACKETS = re.compile(r"[(\[][^()\[\]]*[)\]]")


def localize(text: str, lang: str = "en") -> str:
    """Text a topic wrote without a language ("(0, -9, 9)", "-1/2", "[0.5, 4]") in the reader's
    typography: "−" for minus, and in Vietnamese a decimal comma and ";" between the components
    of a point or an interval ("(0; −9; 9)", "[0,5; 4]")."""
    text = _NEUTRAL_MINUS.sub(MINUS, text)
    if lang != "vi":
        return text
    text = _DECIMAL_POINT.sub(",", text)
    return _INNER_BRACKETS.sub(lambda m: m.group().replace(", ", "; "), text)


def given_number(x, lang: str = "en") -> str:
    """A number as a problem states it: a short terminating decimal as that decimal (0,5),
    anything else in its exact form (1/3, √2)."""
    if isinstance(x, float):
        return _float_str(x, lang=lang)
    x = sp.nsimplify(x) if not isinstance(x, sp.Basic) else x
    if x.is_Rational and not x.is_Integer:
        text = _power_of_ten(x, lang) or _terminating_decimal(abs(x), lang)
        return text if text.startswith(MINUS) else (MINUS if x < 0 else "") + text
    return _exact_str(x, lang) if readable(x, lang) else decimal(x, lang)


def is_number(x) -> bool:
    return isinstance(x, (int, float)) or (isinstance(x, sp.Basic) and x.is_number)


def decimal(x, lang: str = "en", digits: int = 6) -> str:
    """A number's decimal: 6 significant digits, "−", a decimal comma in Vietnamese; evaluated
    strictly, so that every digit shown is right (radicals that nearly cancel included)."""
    try:
        v = to_float(x)
        if v != 0 or x == 0 or is_zero_exact(x):
            return _float_str(v, digits, lang)
    except OverflowError:
        pass
    # beyond floats, 10^400 or a nonzero 10^-900 (not "0"): sympy's own digits, written as
    # the floats' are (1·10⁻⁹⁰⁰)
    s = _sci(sp.Float(x.evalf(digits, strict=True, maxn=MAX_PRECISION_BITS), digits)).replace("-", MINUS)
    return s.replace(".", ",") if lang == "vi" else s


def _sci(f: sp.Float) -> str:
    """1.00000e-900 as 1·10⁻⁹⁰⁰, like a float's shortest form."""
    mant, _, exp = str(f).partition("e")
    mant = mant.rstrip("0").rstrip(".") if "." in mant else mant
    return f"{mant}·10{superscript(int(exp))}" if exp else mant


GRID_LIMIT = 16   # tables up to 16 x 16 are printed in full


def grid(t: Table, lang: str = "en", indent: str = "") -> str:
    """A table as aligned rows, labelled by y and x; larger than 16 x 16: a one-line summary."""
    rows = [[exact(c, lang) if not isinstance(c, str) else c for c in r] for r in t]
    width = len(rows[0]) if rows else 0
    if len(rows) > GRID_LIMIT or width > GRID_LIMIT:
        what = "bảng" if lang == "vi" else "table"
        rest = "xem JSON" if lang == "vi" else "see the JSON output"
        return f"{what} {width} × {len(rows)} ({rest})"
    head = ["y \\ x"] + [str(t.x0 + i) for i in range(width)]
    body = [[str(t.y0 + j)] + r for j, r in enumerate(rows)]
    w = [max(len(r[i]) for r in [head] + body) for i in range(width + 1)]
    return "\n".join(indent + "  ".join(c.rjust(w[i]) for i, c in enumerate(r)) for r in [head] + body)


def exact(x, lang: str = "en") -> str:
    """The text a page shows for a value: its exact form when a student could write it
    (:func:`readable`: 7/4 + √2/4 as (7 + √2)/4, vectors as (1, 1, 1) or (1, 1, 1)/√3), its
    decimal otherwise (the exact form is then :func:`exact_form`, for a folded detail)."""
    if not readable(x, lang):
        return approx(x, lang)
    return exact_form(x, lang)


def readable(x, lang: str = "en") -> bool:
    """True when the exact form of ``x`` is one a student could write: at most 40 characters
    (48 for a vector), no radical inside a radical, no power but a square, no fraction with a
    number of more than 6 digits. Integers, decimals given by the problem and words always are."""
    if isinstance(x, tuple):      # a vector or a plane as a whole; a row of depths entry by entry
        return all(readable(c, lang) for c in x) and (len(x) > 4 or len(exact_form(x, lang)) <= READABLE_CHARS + 8)
    if not isinstance(x, sp.Basic) or not x.is_number or x.is_Integer and len(str(x)) <= READABLE_CHARS:
        return True
    if x.is_Rational:          # the common case, decided without printing: 7/4, 1·10⁻²⁰, a given 0,25
        small = max(len(str(abs(int(x.p)))), len(str(int(x.q)))) <= FRACTION_DIGITS
        return small or _as_given_decimal(x) or _power_of_ten(x, lang) is not None
    if _is_degrees(x):          # arccos(c)·180/π reads as c does; anything else (2θ + 1) is past reading
        c = sp.cos(x * sp.pi / 180)
        return not _is_degrees(c) and readable(c, lang)
    if not x.is_Rational and any(abs(p.exp) != sp.Rational(1, 2) and not (p.exp.is_Integer and abs(p.exp) <= 2)
                                 or p.base.has(sp.Pow) for p in x.atoms(sp.Pow) if p.exp != -1):
        return False          # a root of a sum of roots, a power beyond the square
    text = exact_form(x, lang)
    return len(text) <= READABLE_CHARS and not _LONG_NUMBER.search(_POWERS_OF_TEN.sub("", text))


_LONG_NUMBER = re.compile(r"\d{%d,}" % (FRACTION_DIGITS + 1))
_POWERS_OF_TEN = re.compile(r"·10[⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+")


def exact_form(x, lang: str = "en") -> str:
    """The exact text of a value, however long (the folded detail of an unreadable one)."""
    if isinstance(x, Undefined):
        return reason_text(x, lang)
    if isinstance(x, Table):
        return grid(x, lang)
    if isinstance(x, tuple):
        return _vector_str(x, lang)
    if isinstance(x, list):
        items = [record_text(str(c), lang) for c in x]
        return ("; " if any(": " in c for c in items) else ", ").join(items) if items else "∅"
    if isinstance(x, str):
        return status_text(x, lang)
    return _exact_str(x, lang)


def needs_decimal(x) -> bool:
    """True when a decimal adds something to the exact form (not for integers or tables)."""
    if isinstance(x, Table):
        return False
    if isinstance(x, tuple):
        return any(needs_decimal(c) for c in x)
    if isinstance(x, float) or not is_number(x):
        return False
    return not isinstance(x, (int, sp.Integer))


def with_decimal(x, lang: str = "en") -> str:
    """The exact text followed by its decimal: "= 0,5" when the decimal is the value itself
    (1/2 = 0,5), "≈ 0,333333" when it is rounded; the decimal alone when the exact text is it
    (a given 0,25) or when no student could write the exact form (see :func:`result`)."""
    dec = approx(x, lang)
    text = exact(x, lang)
    if text == dec:
        return text
    return f"{text} {'=' if decimal_is_exact(x) else '≈'} {dec}"


def result(x, lang: str = "en") -> tuple[str, str, str | None]:
    """(relation, text, exact form or None) of a value on a result line: ("=", "3/4 = 0,75", None),
    or ("≈", "0,683958", "0,14 − 1651√159530/328176 + …") when the exact form is past reading."""
    if needs_decimal(x) and not readable(x, lang):
        return ("=" if decimal_is_exact(x) else "≈"), approx(x, lang), exact_form(x, lang)
    return "=", (with_decimal(x, lang) if needs_decimal(x) else exact(x, lang)), None


def angle_result(x, lang: str = "en") -> tuple[str, str, str | None]:
    """:func:`result` of an angle in degrees, always with its sign: θ = 150°, as for
    θ = arccos(4/9) ≈ 63,61° (an angle sympy works out exactly is a plain number by then)."""
    relation, text, exact_text = result(x, lang)
    return relation, (text if text.endswith("°") else text + "°"), exact_text


def decimal_is_exact(x) -> bool:
    """True when the decimal printed for ``x`` is its value (1/2 = 0,5; not 1/3 ≈ 0,333333)."""
    if isinstance(x, tuple):
        return all(decimal_is_exact(c) for c in x)
    if not isinstance(x, sp.Rational) or _is_degrees(x):
        return False
    try:
        return sp.Rational(f"{to_float(x):.6g}") == x
    except (TypeError, ValueError, OverflowError):
        return False


def approx(x, lang: str = "en") -> str:
    """Decimal text of a number or vector; an angle in degrees to two places (63,61°)."""
    if isinstance(x, tuple):
        sep = "; " if lang == "vi" else ", "
        return "(" + sep.join(decimal_list(x, lang)) + ")"
    if isinstance(x, str):
        return status_text(x, lang)
    if _is_degrees(x):
        text = f"{float(x):.2f}".replace("-", MINUS)
        return (text.replace(".", ",") if lang == "vi" else text) + "°"
    return decimal(x, lang)


def decimal_list(values, lang: str = "en") -> list[str]:
    """The decimals of a list (a vector, a table's column) with one number of decimals:
    (0,117509; 0,039170; 0,992299), not (0,117509; 0,0391697; 0,992299)."""
    if not all(is_number(v) and not _is_degrees(v) for v in values):
        return [approx(v, lang) if is_number(v) else exact(v, lang) for v in values]
    try:
        floats = [to_float(v) for v in values]
    except OverflowError:
        return [decimal(v, lang) for v in values]
    if all(decimal_is_exact(v) for v in values):      # (0,45; 0,15; 0,8): nothing rounded, nothing padded
        return [decimal(v, lang) for v in values]
    places = _list_places(floats)
    if places is None:
        return [decimal(v, lang) for v in values]
    return [decimal(x, lang) if _is_whole(x) else _fixed_str(f, places, lang) for x, f in zip(values, floats)]


def latex(x) -> str:
    if isinstance(x, Undefined):
        return r"\text{undefined}"
    if isinstance(x, Table):
        rows = [" & ".join(latex(c) for c in r) for r in x]
        return r"\begin{array}{" + "c" * (len(x[0]) if x else 1) + "}" + r" \\ ".join(rows) + r"\end{array}"
    if isinstance(x, tuple):
        return _latex_vector(x)
    if isinstance(x, list):
        return r"\{" + ", ".join(r"\text{%s}" % c for c in x) + r"\}"
    if isinstance(x, str):
        return r"\text{%s}" % x.replace("_", r"\_")
    if isinstance(x, float):
        return f"{x:.17g}"
    if isinstance(x, sp.Basic) and x.is_number and not x.is_Rational and not _is_degrees(x):
        return _latex_number(x)
    return sp.latex(sp.together(x), order="rev-lex")


def _latex_vector(v: tuple) -> str:
    """The vector as the text prints it: \\frac{1}{\\sqrt{5866}}\\left(9, 3, 76\\right) when a factor comes out."""
    plain = r"\left(" + ", ".join(latex(c) for c in v) + r"\right)"
    factored = _vector_factor(v, "en", ", ")
    if not factored or _vector_str_uncached(v, "en") != factored[0]:     # as the text chose
        return plain
    _, inner, g, root = factored
    factor = r"\frac{%d}{%s\sqrt{%s}}" % (g.p, "" if g.q == 1 else g.q, root.base)
    return factor + r"\left(" + ", ".join(latex(c) for c in inner) + r"\right)"


def _latex_number(x) -> str:
    """The form the text chose, in LaTeX: -\\frac{7 + \\sqrt{2}}{9}, 0.2 + \\frac{608}{\\sqrt{5866}}."""
    split = _split_form(x, "en")
    if split is not None and len(split) < len(_quotient_form(x, "en")):
        terms = list(sp.Add.make_args(sp.expand(x)))
        texts = [_latex_term(t) for t in terms if t.is_Rational] + [_latex_term(t) for t in terms if not t.is_Rational]
        negs = [t < 0 if t.is_Rational else _negative(t) for t in terms if t.is_Rational] + \
               [_negative(t) for t in terms if not t.is_Rational]
        lead = next((i for i, n in enumerate(negs) if not n), 0)
        order = [lead] + [i for i in range(len(texts)) if i != lead]
        out = ("-" if negs[lead] else "") + texts[lead]
        for i in order[1:]:
            out += (" - " if negs[i] else " + ") + texts[i]
        return out
    num, den = sp.fraction(sp.together(x))
    neg = all(_negative(t) for t in sp.Add.make_args(num))
    body = sp.latex(-num if neg else num, order="rev-lex")
    if den != 1:
        return ("-" if neg else "") + r"\frac{" + body + "}{" + sp.latex(den) + "}"
    return ("-" if neg else "") + (r"\left(" + body + r"\right)" if neg and num.is_Add else body)


def _latex_term(t) -> str:
    """|t| as the text writes it: a terminating decimal, a fraction, c√k or (c·k)/√k."""
    t = abs(t) if t.is_Rational else (-t if _negative(t) else t)
    if t.is_Rational:
        text = _terminating_decimal(t, "en")
        return text if "/" not in text else sp.latex(t)
    coeff, rest = t.as_coeff_Mul()
    if rest.is_Pow and rest.exp == sp.Rational(1, 2) and rest.base.is_Integer:
        over = coeff * rest.base
        if over.is_Integer and _radical_term(t, "en").endswith(f"/√{rest.base}"):
            return r"\frac{" + sp.latex(over) + r"}{\sqrt{" + str(rest.base) + "}}"
    return sp.latex(t)


def json_value(x):
    if isinstance(x, Table):
        return [[c if isinstance(c, str) else json_value(c) for c in r] for r in x]
    if isinstance(x, tuple):
        return [json_value(c) for c in x]
    if isinstance(x, (list, str)) or x is None:
        return x
    v = to_float(x)
    if not math.isfinite(v):
        raise ValueError("non-finite value in a solution")
    return v


def json_leaf(x) -> dict:
    """The output contract's leaf: {value, exact, latex}, or {value: null, status, reason}."""
    if isinstance(x, Undefined):
        return {"value": None, "status": "undefined", "reason": reason_text(x, "en")}
    if isinstance(x, float):
        return {"value": x, "exact": repr(x), "latex": latex(x)}
    if isinstance(x, Table):
        exact_rows = "; ".join(" ".join(c if isinstance(c, str) else _plain(c) for c in r) for r in x)
        return {"value": json_value(x), "exact": exact_rows, "latex": latex(x), "x0": x.x0, "y0": x.y0}
    if isinstance(x, tuple):
        return {"value": json_value(x), "exact": "(" + ", ".join(_plain(c) for c in x) + ")", "latex": latex(x)}
    if isinstance(x, (list, str)):
        return {"value": x, "exact": str(x) if isinstance(x, str) else ", ".join(x), "latex": latex(x)}
    return {"value": json_value(x), "exact": _plain(x), "latex": latex(x)}


def _plain(x) -> str:
    return repr(x) if isinstance(x, float) else sp.sstr(x)
