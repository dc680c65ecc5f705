"""Exact numbers to decimals that are right to every digit shown, and zero tests that
never guess.

sympy's ``float(x)`` evaluates at a fixed working precision and silently returns noise
when terms cancel (√2 + √3 − √(5 + 2√6) + 10⁻³⁰⁰ comes out as 10⁻¹³³ or worse); its
``x.is_zero`` can spend seconds and still answer None. Here the evaluation is *strict*:
mpmath's adaptive precision is raised until the digits are certain, up to a bound that
covers every number the parser lets through (:data:`MAX_PRECISION_BITS`); a value that
cannot be told from zero within it is tested exactly, cheap checks first.

>>> import sympy as sp
>>> to_float(sp.sqrt(2) + sp.sqrt(3) - sp.sqrt(5 + 2 * sp.sqrt(6)) + sp.Rational(1, 10**300))
1e-300
>>> is_zero_exact(sp.sqrt(2) + sp.sqrt(3) - sp.sqrt(5 + 2 * sp.sqrt(6)))
True
"""

from __future__ import annotations

import math

import sympy as sp
from sympy.core.evalf import PrecisionExhausted

from .errors import ImpreciseValue

# The parser bounds every exact rational at 4000 bits (expr.MAX_BITS): a sum of such numbers
# that cancels to a nonzero value keeps it above about 2^-8000 of its terms.
MAX_PRECISION_BITS = 8_000
_DIGITS = 17          # enough for a float to round-trip


def _strict(x: sp.Expr, digits: int):
    """x to ``digits`` certain significant digits, or None when it cannot be told from 0."""
    try:
        return x.evalf(digits, strict=True, maxn=MAX_PRECISION_BITS)
    except PrecisionExhausted:
        return None


def _acos_by_asin(c):
    """acos c = 2·asin √((1 − c)/2), true on all of [−1, 1]. sympy's evalf of acos is not
    strict: an argument within 10⁻³⁰ of 1 is rounded to 1 first, and a positive angle comes
    out as exactly 0 (the angle between nearly parallel vectors). 1 − c is a sum that strict
    evaluation resolves, and asin of a small argument loses nothing."""
    return 2 * sp.asin(sp.sqrt((1 - c) / 2))


def to_float(x) -> float:
    """The float nearest the exact value of ``x`` (0.0 for a zero in disguise).

    Raises ImpreciseValue for an undecidable value, OverflowError for a value beyond floats.
    """
    if isinstance(x, sp.Basic) and x.has(sp.acos):
        x = x.replace(sp.acos, _acos_by_asin)
    if isinstance(x, (int, float)):
        return float(x)
    if isinstance(x, sp.Rational):
        return int(x.p) / int(x.q)          # correctly rounded, any size
    value = _strict(x, _DIGITS)
    if value is None and x.is_Add:
        value = _termwise(x.args)
    if value is None:
        if is_zero_exact(x):
            return 0.0
        raise ImpreciseValue(f"cannot evaluate {x} precisely")
    if not value.is_real:
        value = sp.re(value)
    f = float(value)
    if math.isinf(f):
        raise OverflowError("value beyond the float range")
    return f


def _termwise(terms, digits: int = 2 * _DIGITS):
    """A sum evaluated term by term, for what sympy's strict evalf of the whole gives up on:
    5 + cos(899999999π/1800000000) fails there (the small cosine gets no working precision of
    its own) though each term is easy. Each term is certain to ``digits`` significant digits,
    so the sum's error is at most Σ|tᵢ|·10^(1 − digits); the digits are raised until that is
    below 10⁻¹⁷ of the sum (the float is then right), or the precision bound is reached."""
    while digits * 3.33 <= MAX_PRECISION_BITS:
        parts = [_strict(t, digits) for t in terms]
        if any(p is None for p in parts):
            return None
        exact = [sp.Rational(p) for p in parts]         # a binary Float is a rational exactly
        total = sum(exact, sp.Integer(0))
        error = sum((abs(e) for e in exact), sp.Integer(0)) * sp.Rational(10) ** (1 - digits)
        if total != 0 and error < abs(total) * sp.Rational(1, 10**_DIGITS):
            return sp.Float(total, _DIGITS + 3)
        digits *= 2
    return None


def is_zero_exact(x) -> bool:
    """x == 0, decided exactly: a strict evaluation settles any clearly nonzero value
    quickly; only a value that looks like 0 at full precision pays for simplification."""
    if not isinstance(x, sp.Basic) or x.is_Rational:
        return x == 0
    if x.is_Number:
        return bool(x == 0)
    if _strict(x, 5) is not None:
        return False
    known = x.is_zero
    if known is not None:
        return known
    return sp.expand(x).is_zero is True or x.equals(0) is True
