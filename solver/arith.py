"""The two kinds of numbers a topic computes with: exact (sympy) and error-bounded floats.

A topic's code is written once. Run exactly, its numbers are sympy objects. Run in
floats, they are :class:`BoundedFloat`: a float with a rigorous bound on its distance
from the exact value (running error analysis, u = 2^-53 per operation, input
rounding included, so coordinates beyond 2^53 are covered). A comparison that the
bound cannot settle raises :class:`Uncertain`; the derivation then takes that step
from an exact run of the same problem (a filtered predicate, as in Shewchuk's robust
predicates). So every decision of the float path equals the exact decision.

>>> a = BoundedFloat.of(sp.Integer(2) ** 60 + 1)
>>> b = BoundedFloat.of(sp.Integer(2) ** 60)
>>> (a - b) > 0
Traceback (most recent call last):
...
solver.arith.Uncertain: float error bound too wide to decide
"""

from __future__ import annotations

import math
from functools import lru_cache

import sympy as sp

U = 2.0 ** -53                 # unit roundoff of binary64
_TINY = 2.0 ** -1073            # covers the underflow of one product (half a subnormal step is 2^-1075)
_EXACT_INT = 2.0 ** 53
_NORMAL = 2.0 ** -1021          # below it a float's rounding error is not within |v|·u


class Uncertain(Exception):
    """A float comparison too close to call: decide it with exact arithmetic."""


def _lift(x) -> "BoundedFloat":
    if isinstance(x, BoundedFloat):
        return x
    if isinstance(x, int):
        return BoundedFloat(float(x), 0.0 if abs(x) < _EXACT_INT else abs(float(x)) * U)
    if isinstance(x, float):
        return BoundedFloat(x, 0.0)
    return BoundedFloat.of(x)


class BoundedFloat:
    """A float ``v`` with ``|v - exact| <= e``."""

    __slots__ = ("v", "e")

    def __init__(self, v: float, e: float):
        self.v, self.e = v, e

    @classmethod
    def of(cls, x) -> "BoundedFloat":
        """The float nearest an exact sympy number, with its rounding bound."""
        if isinstance(x, (int, float)):
            return _lift(x)
        if isinstance(x, sp.Integer):
            return _lift(int(x))
        if isinstance(x, sp.Rational):
            p, q = int(x.p), int(x.q)
            v = p / q                 # correctly rounded
            if q & (q - 1) == 0 and abs(p) < _EXACT_INT and abs(v) >= _NORMAL:
                return cls(v, 0.0)    # dyadic with a short numerator: exact (0.25, 1.5)
            return cls(v, abs(v) * U + (_TINY if abs(v) < _NORMAL else 0.0))   # 14·10^-360 is 0.0 ± 2^-1073
        # an irrational given (√2, sin(π/7)): evaluated strictly (radicals that cancel to
        # 10^-300 too), a zero in disguise found exactly
        from .numeric import to_float
        v = to_float(x)
        if abs(v) < _NORMAL:
            from .numeric import is_zero_exact
            if v == 0.0 and is_zero_exact(x):
                return cls(0.0, 0.0)
            return cls(v, abs(v) * U * 2 + _TINY)    # underflowed: not an exact 0
        return cls(v, abs(v) * U * 2)

    def __repr__(self) -> str:
        return f"BoundedFloat({self.v!r}, ±{self.e:.3g})"

    def __float__(self) -> float:
        return self.v

    def _clone(self) -> "BoundedFloat":
        """An equal, distinct object (a traced float of solver.floatbatch keeps its tape)."""
        return BoundedFloat(self.v, self.e)

    # arithmetic ---------------------------------------------------------------
    def __add__(self, o):
        if o.__class__ is not BoundedFloat:
            o = _lift(o)
        a, b = self.v, o.v
        return _sum(a, b, a + b, self.e + o.e)

    __radd__ = __add__

    def __neg__(self):
        return BoundedFloat(-self.v, self.e)

    def __pos__(self):
        return self

    def __sub__(self, o):
        if o.__class__ is not BoundedFloat:
            o = _lift(o)
        a, b = self.v, -o.v
        return _sum(a, b, a + b, self.e + o.e)

    def __rsub__(self, o):
        return _lift(o) + (-self)

    def __mul__(self, o):
        if o.__class__ is not BoundedFloat:
            o = _lift(o)
        v = self.v * o.v
        if self.e == 0.0 and o.e == 0.0:
            if (self.v == 0.0 or o.v == 0.0) or (v.is_integer() and abs(v) < _EXACT_INT and self.v.is_integer() and o.v.is_integer()):
                return BoundedFloat(v, 0.0)
        e = abs(self.v) * o.e + abs(o.v) * self.e + self.e * o.e + abs(v) * U
        if self.v != 0.0 and o.v != 0.0 and abs(v) < 2.0 ** -1021:
            e += _TINY
        if e < 2.0 ** -1021 and ((self.v and o.e) or (o.v and self.e) or (self.e and o.e)):
            e += _TINY    # a nonzero error term underflowed (1e-300 · (0 ± 2^-1073)): a bound of 0 would claim an exact 0
        if abs(v) == math.inf or e == math.inf:
            raise Uncertain("float overflow")
        return BoundedFloat(v, e)

    __rmul__ = __mul__

    def __truediv__(self, o):
        o = _lift(o)
        if self.e == 0.0 and self.v == 0.0 and o.v != 0.0 and abs(o.v) > 2 * o.e:
            return BoundedFloat(self.v / o.v, 0.0)   # an exact 0 over a nonzero is 0: no underflow slack
        if abs(o.v) <= 2 * o.e or o.v == 0.0:
            raise Uncertain("divisor too close to zero")
        v = self.v / o.v
        if abs(v) == math.inf:
            raise Uncertain("float overflow")
        if o.e == 0.0 and self.e == 0.0 and abs(math.frexp(o.v)[0]) == 0.5 and (v == 0.0 or abs(v) > 2.0 ** -1000):
            return BoundedFloat(v, 0.0)   # division by a power of two is exact (no underflow here)
        below = abs(o.v) * (abs(o.v) - o.e)
        if below < 2.0 ** -1000:
            raise Uncertain("divisor too small for a float error bound")   # d² of a light at 1e-150: |b|² underflows
        e = (abs(self.v) * o.e + abs(o.v) * self.e) / below + abs(v) * U + _TINY
        if e == math.inf:
            raise Uncertain("float overflow")
        return BoundedFloat(v, e * (1 + 4 * U))

    def __rtruediv__(self, o):
        return _lift(o) / self

    def __pow__(self, n):
        if not isinstance(n, int) or n < 0:
            raise TypeError("BoundedFloat powers are whole numbers ≥ 0 (a shininess)")
        r = BoundedFloat(1.0, 0.0)
        for _ in range(n):
            r = r * self
        return r

    def sqrt(self) -> "BoundedFloat":
        if self.v == 0.0 and self.e == 0.0:
            return BoundedFloat(0.0, 0.0)
        if self.v <= 2 * self.e:
            raise Uncertain("square root of a value too close to zero")
        v = math.sqrt(self.v)
        if self.e == 0.0 and _exact_square(v, self.v):
            return BoundedFloat(v, 0.0)    # |(0, 0, 1)| = 1, |(1, 2, 2)| = 3: no bound, so "|N| = 1" is decided
        return BoundedFloat(v, self.e / v + abs(v) * U * 2)

    def __abs__(self):
        return BoundedFloat(abs(self.v), self.e)

    # comparisons: settled by the bound, or Uncertain --------------------------
    def sign_known(self) -> bool:
        """Whether the exact value's sign is the float's: an exact value (bound 0), or a bound
        clearly short of 0 (the margin every comparison uses)."""
        return self.e == 0.0 or abs(self.v) > 2 * self.e * (1 + 8 * U)

    def _sign_of_diff(self, o) -> int:
        d = self - o
        if not d.sign_known():
            raise Uncertain("float error bound too wide to decide")
        return 0 if d.v == 0.0 else (1 if d.v > 0 else -1)

    def __lt__(self, o):
        return self._sign_of_diff(o) < 0

    def __le__(self, o):
        return self._sign_of_diff(o) <= 0

    def __gt__(self, o):
        return self._sign_of_diff(o) > 0

    def __ge__(self, o):
        return self._sign_of_diff(o) >= 0

    def __eq__(self, o):
        return self._sign_of_diff(o) == 0

    def __ne__(self, o):
        return self._sign_of_diff(o) != 0

    __hash__ = None


def _sum(a: float, b: float, v: float, e: float) -> BoundedFloat:
    """a + b rounded to v, the operands' bounds adding to e. Between exact operands the sum's
    own rounding error is found exactly (Knuth's TwoSum: a + b = v + r with r a float), so an
    exact sum (integers, 0.25 + 0.5) keeps the bound 0 with no test of integrality."""
    if e == 0.0:
        bb = v - a
        if (a - (v - bb)) + (b - bb) == 0.0:      # NaN (an overflow to inf) is not 0
            return BoundedFloat(v, 0.0)
    if v == math.inf or v == -math.inf:
        raise Uncertain("float overflow")
    return BoundedFloat(v, e + abs(v) * U)


_SPLIT = 134217729.0            # 2^27 + 1: Veltkamp's split of a double into two halves


def _exact_square(r, x):
    """Whether r·r = x exactly (r = √x rounded): Dekker's product r·r = p + err, both floats,
    err found exactly; within 2^±500 nothing over- or underflows. Written for floats and for
    numpy arrays alike (solver.floatbatch runs the same test over a batch)."""
    c = _SPLIT * r
    hi = c - (c - r)
    lo = r - hi
    p = r * r
    err = ((hi * hi - p) + 2 * hi * lo) + lo * lo
    return (x > 2.0 ** -500) & (x < 2.0 ** 500) & (p == x) & (err == 0.0)


_DEG_PER_RAD = BoundedFloat(180 / math.pi, 180 / math.pi * U)   # the constant's own rounding


def loose(x) -> bool:
    """A float value whose error bound is not small next to it (cancellation, huge inputs),
    or whose bound contains 0 (its sign unknown: V·N = −1e-17 ± 1e-15): the derivation then
    takes that step from the exact run, as it does a decision too close to call. So float
    values stay within about 1e-9 relative (absolute below 1) of the exact ones, and none is
    shown with a sign that contradicts the exact value (and the verdict beside it)."""
    if isinstance(x, BoundedFloat):
        if x.__class__ is not BoundedFloat:
            return x._loose()            # a traced float (solver.floatbatch) records the test
        e = x.e
        return e != 0.0 and (e > 1e-9 * max(abs(x.v), 1.0) or abs(x.v) <= 2 * e * (1 + 8 * U))
    if isinstance(x, tuple):
        return any(loose(c) for c in x)
    return False


class Exact:
    """Exact arithmetic: numbers stay sympy objects."""

    exact = True

    @staticmethod
    def num(x):
        return x

    @staticmethod
    def acos(x):
        return sp.acos(x)

    @staticmethod
    def degrees(rad):
        return rad * 180 / sp.pi

    @staticmethod
    def rational(p: int, q: int = 1):
        return sp.Rational(p, q)


@lru_cache(maxsize=8192)
def _bounded(x) -> BoundedFloat:
    return BoundedFloat.of(x)


class Float:
    """Float arithmetic with error bounds; comparisons too close to call raise Uncertain."""

    exact = False

    @staticmethod
    def num(x):
        """An exact given number as a BoundedFloat (cached: BoundedFloats are never mutated)."""
        return _bounded(x)

    @staticmethod
    def acos(x):
        """arccos with a rigorous bound: |acos a − acos b| ≤ (π/√2)·√|a − b| everywhere,
        and the slope bound where it is finite (tighter away from ±1)."""
        v = min(1.0, max(-1.0, float(x)))
        r = math.acos(v)
        bound = min(math.pi, math.pi / math.sqrt(2) * math.sqrt(x.e))
        edge = abs(v) + x.e
        if edge < 1:
            bound = min(bound, x.e / math.sqrt(1 - edge * edge))
        return BoundedFloat(r, bound + r * U * 2)

    @staticmethod
    def degrees(rad):
        return rad * _DEG_PER_RAD

    @staticmethod
    def rational(p: int, q: int = 1):
        return BoundedFloat.of(sp.Rational(p, q))


def to_plain(x):
    """A step value with BoundedFloats replaced by plain floats (for output)."""
    if isinstance(x, BoundedFloat):
        return x.v if x.__class__ is BoundedFloat else x._plain()
    if isinstance(x, tuple):
        plain = tuple(to_plain(c) for c in x)
        if hasattr(x, "x0"):          # a Table keeps its origin
            return type(x)(plain, x.x0, x.y0)
        return plain
    return x
