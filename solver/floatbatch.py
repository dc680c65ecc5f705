"""The bounded float path for many variants of one exercise at once.

Variants of an exercise share one structure: the same steps, in the same order, decided the
same way; only the numbers differ. :func:`derive_many` runs the ordinary float derivation
(:func:`solver.solve.derive`) once, on one variant, with every given number replaced by a
token and every :class:`~solver.arith.BoundedFloat` by a :class:`_Traced` one that records
the operation it took part in (a tape). Every comparison, every "is this value loose" test
and every operation that could not bound its result is recorded with its outcome (a guard).
The tape is then run once over numpy arrays holding every variant's numbers, with the same
rounding and the same error bounds, element by element, as :mod:`solver.arith` (the same
IEEE operations in the same order). A variant for which any guard comes out differently
(another decision, a bound that contains 0, a value too loose) leaves the batch: it is
solved again in a batch of its own kind, or alone, so its decisions are the exact path's as
before. The result is what ``[derive(p) for p in problems]`` gives, step for step and bit for
bit (``tests/test_float_batch.py`` compares them).

What the tape cannot follow stops the trace, and the problems are solved one at a time:
a given number used other than as a number of the arithmetic (a pixel's coordinates in a
part's name: that number is then part of the structure, and variants are grouped by it), a
float read as text or as a plain float by a topic (``x.v``, ``float(x)``), a number in a
step's remark or a warning.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Iterable, Mapping

import numpy as np
import sympy as sp

from .arith import U, _TINY, BoundedFloat, Float, Uncertain, _exact_square, _lift
from .derivation import Derivation, Step, Table

# Below this many variants of one structure the fixed cost of a tape (one traced run and a
# few numpy calls per operation) is not paid back: they are derived one at a time.
MIN_BATCH = 8
_SIGN_MARGIN = 1 + 8 * U
_DIV_MARGIN = 1 + 4 * U
_MAX_KEYS = 4096
_MAX_IDLE = 1          # then the rest are derived one at a time (decisions vary too much)


class _Abort(BaseException):
    """The trace cannot follow this structure (BaseException: no topic's ``except`` catches it)."""


class _ProblemFailed(_Abort):
    """The traced problem raised an error of its own: derive() reports it."""


class _SlotUsed(_Abort):
    """Given number ``index`` was used other than through the arithmetic."""

    def __init__(self, index: int):
        super().__init__(index)
        self.index = index


class _Slot:
    """A given number during a trace: only ``arith.num`` may take it; any other use (a name,
    a comparison, sympy arithmetic, text) stops the trace and names the number."""

    __slots__ = ("index",)

    def __init__(self, index: int):
        object.__setattr__(self, "index", index)

    def _used(self, *_):
        raise _SlotUsed(object.__getattribute__(self, "index"))

    def __getattribute__(self, name):
        if name == "index":
            return object.__getattribute__(self, name)
        raise _SlotUsed(object.__getattribute__(self, "index"))

    __setattr__ = __eq__ = __ne__ = __lt__ = __le__ = __gt__ = __ge__ = __hash__ = _used
    __bool__ = __float__ = __int__ = __index__ = __str__ = __repr__ = __format__ = _used
    __add__ = __radd__ = __sub__ = __rsub__ = __mul__ = __rmul__ = __truediv__ = __rtruediv__ = _used
    __neg__ = __pos__ = __abs__ = __pow__ = __rpow__ = __len__ = __iter__ = __getitem__ = _used


# --- the tape -------------------------------------------------------------------------------

class _Tape:
    def __init__(self, rep_values):
        self.rep_values = rep_values     # slot index -> the traced variant's exact number
        self.inputs: dict[int, int] = {}  # node -> slot index
        self.consts: dict[int, BoundedFloat] = {}
        self.ops: list[tuple] = []       # (code, out, a, b): the arithmetic, in order
        self.guards: list[tuple] = []    # (position in ops, code, node, outcome)
        self.nodes = 0
        self.tainted = False             # the traced run took something from an exact run

    def node(self) -> int:
        self.nodes += 1
        return self.nodes - 1

    def const(self, b: BoundedFloat) -> int:
        n = self.node()
        self.consts[n] = b
        return n

    def guard(self, code: str, node: int, outcome) -> None:
        self.guards.append((len(self.ops), code, node, outcome))


_TAPE: _Tape | None = None


def _operand(o) -> tuple[BoundedFloat, int]:
    """(plain value, node) of an operand of a traced operation."""
    if isinstance(o, _Traced):
        return o._b, o._n
    b = o if isinstance(o, BoundedFloat) else _lift(o)
    return b, _TAPE.const(b)


def _leak(self, *_):
    raise _Abort("a traced float read as a plain number")


class _Traced(BoundedFloat):
    """A BoundedFloat of the traced variant that records each operation on the tape."""

    __slots__ = ("_b", "_n")
    v = property(_leak)
    e = property(_leak)
    __float__ = __repr__ = __str__ = __format__ = _leak

    def __init__(self, b: BoundedFloat, n: int):
        self._b, self._n = b, n

    def _op(self, code: str, o, swap: bool = False):
        ob, on = _operand(o)
        a, b, an, bn = (ob, self._b, on, self._n) if swap else (self._b, ob, self._n, on)
        try:
            r = _SCALAR[code](a, b)
        except Uncertain:
            _TAPE.tainted = True         # the traced run itself falls back: its tape is not used
            raise
        out = _TAPE.node()
        _TAPE.ops.append((code, out, an, bn))
        return _Traced(r, out)

    def __add__(self, o):
        return self._op("add", o)

    def __radd__(self, o):
        return self._op("add", o, swap=True)

    def __sub__(self, o):
        return self._op("sub", o)

    def __rsub__(self, o):
        return self._op("sub", o, swap=True)

    def __mul__(self, o):
        return self._op("mul", o)

    def __rmul__(self, o):
        return self._op("mul", o, swap=True)

    def __truediv__(self, o):
        return self._op("div", o)

    def __rtruediv__(self, o):
        return self._op("div", o, swap=True)

    def __neg__(self):
        return self._unary("neg", -self._b)

    def __abs__(self):
        return self._unary("abs", abs(self._b))

    def sqrt(self):
        try:
            r = self._b.sqrt()
        except Uncertain:
            _TAPE.tainted = True
            raise
        return self._unary("sqrt", r)

    def _unary(self, code: str, r: BoundedFloat):
        out = _TAPE.node()
        _TAPE.ops.append((code, out, self._n, None))
        return _Traced(r, out)

    def _clone(self):
        return _Traced(self._b, self._n)

    def _plain(self) -> float:
        return self._b.v

    def _loose(self) -> bool:
        from .arith import loose
        result = loose(self._b)
        _TAPE.guard("loose", self._n, result)
        return result

    def sign_known(self) -> bool:
        known = self._b.sign_known()
        _TAPE.guard("known", self._n, known)
        return known

    def _compare(self, o, test: str) -> bool:
        """self <test> o, decided by the bound as BoundedFloat does; the guard keeps the
        outcome (True/False, or None when too close to call), not the sign: variants whose
        V·N are 3 and 5 take the same branch of V·N > 0."""
        d = self - o
        if not d._b.sign_known():
            _TAPE.guard(test, d._n, None)
            raise Uncertain("float error bound too wide to decide")
        s = 0 if d._b.v == 0.0 else (1 if d._b.v > 0 else -1)
        result = _TESTS[test](s)
        _TAPE.guard(test, d._n, result)
        return result

    def _sign_of_diff(self, o):
        raise _Abort("a sign read without a comparison")

    # defined here, not only inherited: Python then tries them first for plain < traced
    def __lt__(self, o):
        return self._compare(o, "lt")

    def __le__(self, o):
        return self._compare(o, "le")

    def __gt__(self, o):
        return self._compare(o, "gt")

    def __ge__(self, o):
        return self._compare(o, "ge")

    def __eq__(self, o):
        return self._compare(o, "eq")

    def __ne__(self, o):
        return self._compare(o, "ne")

    __hash__ = None


_TESTS = {"lt": lambda s: s < 0, "le": lambda s: s <= 0, "gt": lambda s: s > 0,
          "ge": lambda s: s >= 0, "eq": lambda s: s == 0, "ne": lambda s: s != 0}
_V_TESTS = {"lt": np.less, "le": np.less_equal, "gt": np.greater, "ge": np.greater_equal,
            "eq": np.equal, "ne": np.not_equal}

_SCALAR = {
    "add": BoundedFloat.__add__, "sub": BoundedFloat.__sub__,
    "mul": BoundedFloat.__mul__, "div": BoundedFloat.__truediv__,
}


class _TracingFloat(Float):
    """Float arithmetic whose given numbers are the tape's inputs."""

    @staticmethod
    def num(x):
        if isinstance(x, _Slot):
            i = object.__getattribute__(x, "index")
            b = Float.num(_TAPE.rep_values[i])
            n = _TAPE.node()
            _TAPE.inputs[n] = i
            return _Traced(b, n)
        return Float.num(x)

    @staticmethod
    def acos(x):
        if not isinstance(x, _Traced):
            return Float.acos(x)
        return x._unary("acos", Float.acos(x._b))


class _TracingDerivation(Derivation):
    def _from_exact_twin(self, name):
        _TAPE.tainted = True
        return super()._from_exact_twin(name)

    def warnings_from_exact(self, *codes):
        _TAPE.tainted = True
        return super().warnings_from_exact(*codes)


# --- given numbers as slots -------------------------------------------------------------------

def _is_number(x) -> bool:
    return isinstance(x, sp.Basic) and x.is_number


def _numbers(x, out: list) -> None:
    """The given's numbers in a fixed order (dicts in their order, dataclass fields in theirs).
    Plain types are tested first: an ABC's isinstance costs a microsecond a call."""
    t = type(x)
    if t is dict:
        for v in x.values():
            _numbers(v, out)
    elif t is list or t is tuple:
        for v in x:
            _numbers(v, out)
    elif t is str or x is None:
        return
    elif isinstance(x, sp.Basic):
        if x.is_number:
            out.append(x)
    elif _record(x):
        for f in _fields(x):
            _numbers(getattr(x, f), out)
    elif isinstance(x, Mapping):
        for v in x.values():
            _numbers(v, out)


def _record(x) -> bool:
    return hasattr(type(x), "__dataclass_fields__") and not isinstance(x, type)


def _fields(x) -> tuple[str, ...]:
    names = _FIELDS.get(type(x))
    if names is None:
        names = _FIELDS[type(x)] = tuple(f.name for f in dataclasses.fields(x) if f.init)
    return names


_FIELDS: dict = {}


def _skeleton(x, out: list):
    """The given with its numbers left out (they are appended to ``out``, in :func:`_numbers`'
    order): variants with equal skeletons share a structure unless a number is used as
    structure (then it joins the key, see :func:`_solve_group`). Plain types first."""
    t = type(x)
    if t is dict:
        return ("{", tuple([(k, _skeleton(v, out)) for k, v in x.items()]))
    if t is list or t is tuple:
        return ("[" if t is list else "(", tuple([_skeleton(v, out) for v in x]))
    if t is str or x is None or t is bool or t is int:
        return x
    if isinstance(x, sp.Basic):
        if x.is_number:
            out.append(x)
            return "#"
        return x
    if _record(x):
        return (t.__qualname__, tuple([_skeleton(getattr(x, f), out) for f in _fields(x)]))
    if isinstance(x, Mapping):
        return ("{", tuple([(k, _skeleton(v, out)) for k, v in x.items()]))
    try:
        hash(x)
        return x
    except TypeError:
        return repr(x)


def _slotted(x, counter: list, structural: frozenset):
    """The given with each number a :class:`_Slot`, except those known to be structure."""
    if _is_number(x):
        counter[0] += 1
        return x if counter[0] - 1 in structural else _Slot(counter[0] - 1)
    if isinstance(x, Mapping):
        return {k: _slotted(v, counter, structural) for k, v in x.items()}
    if type(x) in (list, tuple):
        return type(x)(_slotted(v, counter, structural) for v in x)
    if _record(x):
        return dataclasses.replace(x, **{f: _slotted(getattr(x, f), counter, structural) for f in _fields(x)})
    return x


# The last call's counts (read by the benchmark): problems, filled from a tape, traced runs.
STATS = {"problems": 0, "from_tape": 0, "traces": 0}

# What was learnt about a skeleton, kept across calls (grading meets the same exercise again):
# which of its numbers are structure, and whether the trace cannot follow it at all.
_STRUCTURAL: dict[Any, frozenset] = {}
_UNTRACEABLE: set = set()


def _base_key(problem, ask, numbers: list):
    conv = tuple(problem.conventions.items())
    try:
        hash(conv)
    except TypeError:
        conv = tuple((k, repr(v)) for k, v in conv)
    asked = tuple(ask) if ask is not None else tuple(problem.ask)
    return (problem.topic, asked, conv, _skeleton(problem.given, numbers))


# --- running a tape over arrays -------------------------------------------------------------

def _isint(x):
    return np.isfinite(x) & (np.floor(x) == x)


def _v_add(a, ea, b, eb):
    """solver.arith._sum over arrays: (value, bound, failed)."""
    v = a + b
    e = ea + eb
    bb = v - a
    exact = (e == 0.0) & ((a - (v - bb)) + (b - bb) == 0.0)
    return v, np.where(exact, 0.0, e + np.abs(v) * U), ~exact & np.isinf(v)


def _v_mul(a, ea, b, eb):
    v = a * b
    exact = (ea == 0.0) & (eb == 0.0) & ((a == 0.0) | (b == 0.0) | (
        _isint(v) & (np.abs(v) < 2.0 ** 53) & _isint(a) & _isint(b)))
    e = np.abs(a) * eb + np.abs(b) * ea + ea * eb + np.abs(v) * U
    e = np.where((a != 0.0) & (b != 0.0) & (np.abs(v) < 2.0 ** -1021), e + _TINY, e)
    e = np.where((e < 2.0 ** -1021) & (((a != 0.0) & (eb != 0.0)) | ((b != 0.0) & (ea != 0.0))
                                       | ((ea != 0.0) & (eb != 0.0))), e + _TINY, e)
    failed = ~exact & (np.isinf(v) | np.isinf(e))
    return v, np.where(exact, 0.0, e), failed


def _v_div(a, ea, b, eb):
    v = a / b
    zero = (ea == 0.0) & (a == 0.0) & (b != 0.0) & (np.abs(b) > 2 * eb)
    pow2 = (eb == 0.0) & (ea == 0.0) & (np.abs(np.frexp(b)[0]) == 0.5) & ((v == 0.0) | (np.abs(v) > 2.0 ** -1000))
    below = np.abs(b) * (np.abs(b) - eb)
    e = (np.abs(a) * eb + np.abs(b) * ea) / below + np.abs(v) * U + _TINY
    failed = ~zero & ((np.abs(b) <= 2 * eb) | (b == 0.0) | np.isinf(v)
                      | (~pow2 & ((below < 2.0 ** -1000) | np.isinf(e))))
    return v, np.where(zero | pow2, 0.0, e * _DIV_MARGIN), failed


def _v_sqrt(a, ea):
    zero = (a == 0.0) & (ea == 0.0)
    failed = ~zero & (a <= 2 * ea)
    r = np.sqrt(np.where(failed | zero, 1.0, a))
    exact = zero | ((ea == 0.0) & _exact_square(r, a))
    return np.where(zero, 0.0, r), np.where(exact, 0.0, ea / r + np.abs(r) * U * 2), failed


def _v_acos(a, ea):
    """Float.acos element by element (math.acos, whose last bit numpy's arccos may not share)."""
    out = [Float.acos(BoundedFloat(x, y)) for x, y in zip(a.tolist(), np.broadcast_to(ea, a.shape).tolist())]
    return np.array([b.v for b in out]), np.array([b.e for b in out]), False


def _known(v, e):
    return (e == 0.0) | (np.abs(v) > 2 * e * _SIGN_MARGIN)


def _loose(v, e):
    return (e != 0.0) & ((e > 1e-9 * np.maximum(np.abs(v), 1.0)) | (np.abs(v) <= 2 * e * _SIGN_MARGIN))


def _exact_add(a, b):
    """a + b over arrays of exact operands when every sum is exact (TwoSum's error is 0): the
    common case of integer data, checked in two numpy calls instead of the general path's ten."""
    v = a + b
    bb = v - a
    return v if not ((a - (v - bb)) + (b - bb)).any() else None


def _exact_mul(a, b):
    """a · b when every operand and product is an integer below 2^53 (exact, as BoundedFloat
    finds one by one)."""
    v = a * b
    if (np.abs(v) < 2.0 ** 53).all() and (np.floor(a) == a).all() and (np.floor(b) == b).all() \
            and (np.floor(v) == v).all():
        return v
    return None


def _replay(tape: _Tape, inputs: np.ndarray, n: int):
    """Every node's values and bounds over the batch, and which variants left the tape.

    ``Z[k]``: node k's bounds are all 0 (exact values), known without looking at them."""
    V: list = [None] * tape.nodes
    E: list = [None] * tape.nodes
    Z: list = [False] * tape.nodes
    zero = np.zeros(n)
    for node, b in tape.consts.items():
        V[node], E[node], Z[node] = b.v, b.e, b.e == 0.0
    for node, slot in tape.inputs.items():
        V[node], E[node] = inputs[0, :, slot], inputs[1, :, slot]
        Z[node] = not E[node].any()
    off = np.zeros(n, dtype=bool)
    guards = tape.guards
    g, e = 0, None
    with np.errstate(all="ignore"):
        for i, (code, out, a, b) in enumerate(tape.ops):
            if g < len(guards) and guards[g][0] <= i:
                g = _check(guards, g, i, V, E, Z, off)
            v = None
            if code in ("add", "sub"):
                y = V[b] if code == "add" else -V[b]
                if Z[a] and Z[b]:
                    v = _exact_add(V[a], y)
                if v is None:
                    v, e, bad = _v_add(V[a], E[a], y, E[b])
            elif code == "mul":
                if Z[a] and Z[b]:
                    v = _exact_mul(V[a], V[b])
                if v is None:
                    v, e, bad = _v_mul(V[a], E[a], V[b], E[b])
            elif code == "div":
                v, e, bad = _v_div(V[a], E[a], V[b], E[b])
            elif code == "neg":
                v, e, bad, Z[out] = -V[a], E[a], False, Z[a]
            elif code == "abs":
                v, e, bad, Z[out] = np.abs(V[a]), E[a], False, Z[a]
            elif code == "sqrt":
                v, e, bad = _v_sqrt(V[a], E[a])
            else:
                v, e, bad = _v_acos(V[a], E[a])
            if e is None:
                e, bad, Z[out] = zero, False, True
            V[out], E[out] = v, e
            e = None
            if bad is not False:
                off |= bad
        _check(guards, g, len(tape.ops), V, E, Z, off)
    return V, E, off


def _check(guards, g: int, upto: int, V, E, Z, off) -> int:
    """Apply the guards recorded before operation ``upto``: a variant whose outcome differs
    from the traced one leaves the batch."""
    while g < len(guards) and guards[g][0] <= upto:
        _, code, node, outcome = guards[g]
        v, e = V[node], E[node]
        if code in _V_TESTS:
            if Z[node]:
                off |= _V_TESTS[code](v, 0.0) != outcome
            elif outcome is None:
                off |= _known(v, e)
            else:
                off |= ~_known(v, e) | (_V_TESTS[code](v, 0.0) != outcome)
        elif code == "known":
            off |= (True if Z[node] else _known(v, e)) != outcome
        elif not Z[node]:           # "loose": an exact value never is
            off |= _loose(v, e) != outcome
        g += 1
    return g


# --- filling one derivation per variant --------------------------------------------------------

_STEP_FIELDS = tuple(f.name for f in dataclasses.fields(Step))
assert _STEP_FIELDS == ("name", "rule", "inputs", "value", "params", "note", "note_params", "substituted", "internal")
(_S_NAME, _S_RULE, _S_INPUTS, _S_VALUE, _S_PARAMS, _S_NOTE, _S_NOTE_PARAMS, _S_SUBST,
 _S_INTERNAL) = (Step.__dict__[f].__set__ for f in _STEP_FIELDS)
_new = object.__new__


def _step_with(t: Step, value) -> Step:
    """Step ``t`` with another value, its slots set directly (a frozen dataclass's __init__
    costs twice as much, and a variant's derivation is mostly its steps)."""
    s = _new(Step)
    _S_NAME(s, t.name)
    _S_RULE(s, t.rule)
    _S_INPUTS(s, t.inputs)
    _S_VALUE(s, value)
    _S_PARAMS(s, t.params)
    _S_NOTE(s, t.note)
    _S_NOTE_PARAMS(s, t.note_params)
    _S_SUBST(s, t.substituted)
    _S_INTERNAL(s, t.internal)
    return s


def _template(x):
    """A live value with its traced numbers as ("node", k) (None: nothing traced in it)."""
    if isinstance(x, _Traced):
        return ("node", x._n)
    if isinstance(x, tuple) and not isinstance(x, BoundedFloat):
        parts = [_template(c) for c in x]
        if all(p is None for p in parts):
            return None
        return ("table" if isinstance(x, Table) else "tuple", tuple(
            p if p is not None else ("const", c) for p, c in zip(parts, x)), getattr(x, "x0", 0), getattr(x, "y0", 0))
    return None


def _has_traced(x, depth: int = 0) -> bool:
    """Whether a traced float hides in ``x`` (a remark's parameters, a lazily worded text and
    the closure it will call): such a value cannot be shared by the variants of a batch."""
    if isinstance(x, _Traced):
        return True
    if depth > 8 or x is None or isinstance(x, (str, int, float, sp.Basic, BoundedFloat, type)):
        return False
    if isinstance(x, Mapping):
        return any(_has_traced(v, depth + 1) for v in x.values())
    if isinstance(x, (list, tuple, set, frozenset)):
        return any(_has_traced(v, depth + 1) for v in x)
    cells = getattr(x, "__closure__", None) or ()
    if any(_has_traced(c.cell_contents, depth + 1) for c in cells if _filled(c)):
        return True
    for klass in type(x).__mro__:
        for name in getattr(klass, "__slots__", ()):
            if isinstance(name, str) and hasattr(x, name) and _has_traced(getattr(x, name), depth + 1):
                return True
    return any(_has_traced(v, depth + 1) for v in getattr(x, "__dict__", {}).values())


def _filled(cell) -> bool:
    try:
        cell.cell_contents
        return True
    except ValueError:
        return False


def _untraced(x):
    """A traced run's value as an ordinary one (its tape discarded)."""
    if isinstance(x, _Traced):
        return BoundedFloat(x._b.v, x._b.e)
    if isinstance(x, Table):
        return Table((tuple(_untraced(c) for c in row) for row in x), x.x0, x.y0)
    if isinstance(x, tuple) and not isinstance(x, BoundedFloat):
        return tuple(_untraced(c) for c in x)
    return x


class _Plan:
    """How to build each variant's derivation from the replayed arrays."""

    def __init__(self, d: Derivation):
        if d.warnings and _has_traced(d.warnings):
            raise _Abort("a number in a warning")
        self.warnings = list(d.warnings)
        self.deps = dict(d._deps)
        self.items = []           # (name, step template, live template or None, live constant, raw)
        self.nodes = set()
        self.item_nodes: list[set] = []   # the nodes each item's value is filled from
        for name, step in d.steps.items():
            if _has_traced(step.params) or _has_traced(step.note_params):
                raise _Abort("a number in a step's remark")
            live = d._live[name]
            t = _template(live)
            if t is None and _has_traced(live):
                raise _Abort("a number inside a value the tape cannot fill")
            raw = step.internal and step.rule == "decision"
            mine: set = set()
            _nodes_of(t, mine)
            self.nodes |= mine
            self.item_nodes.append(mine)
            self.items.append((name, step if t is not None else _step_with(step, _untraced(step.value)), t, _untraced(live), raw))


def _nodes_of(t, into: set) -> None:
    if t is None or t[0] == "const":
        return
    if t[0] == "node":
        into.add(t[1])
    else:
        for c in t[1]:
            _nodes_of(c, into)


def _fill(t, V, E, j):
    kind = t[0]
    if kind == "node":
        return BoundedFloat(V[t[1]][j], E[t[1]][j])
    if kind == "const":
        return t[1]
    vals = tuple(_fill(c, V, E, j) for c in t[1])
    return Table(vals, t[2], t[3]) if kind == "table" else vals


def _plain(x):
    if isinstance(x, BoundedFloat):
        return x.v
    if isinstance(x, Table):
        return Table((tuple(_plain(c) for c in row) for row in x), x.x0, x.y0)
    if isinstance(x, tuple):
        return tuple(_plain(c) for c in x)
    return x


def _build(items, plan: _Plan, V, E, j: int, exact_run) -> Derivation:
    d = Derivation(Float, None, exact_run, False)
    steps, live = d.steps, d._live
    for name, step, t, const, raw in items:
        if t is None:
            steps[name], live[name] = step, const
            continue
        kind = t[0]
        if kind == "node":                       # a number
            k = t[1]
            x = V[k][j]
            live[name] = BoundedFloat(x, E[k][j])
            steps[name] = _step_with(step, live[name] if raw else x)
        elif kind == "tuple" and all(c[0] == "node" for c in t[1]):   # a vector
            ks = [c[1] for c in t[1]]
            xs = tuple([V[k][j] for k in ks])
            value = live[name] = tuple([BoundedFloat(x, E[k][j]) for x, k in zip(xs, ks)])
            steps[name] = _step_with(step, value if raw else xs)
        else:
            value = live[name] = _fill(t, V, E, j)
            steps[name] = _step_with(step, value if raw else _plain(value))
    for code, params in plan.warnings:
        d.warn(code, *params)
    d._deps = dict(plan.deps)
    return d


# --- the batch --------------------------------------------------------------------------------

def derive_many(problems: Iterable, *, ask=None) -> list[Derivation]:
    """``[derive(p, ask=ask) for p in problems]``, the same derivations, computed by structure.

    Variants of one exercise (the same skeleton of given, conventions and ask) go through one
    traced run and one pass over numpy arrays; a variant whose decisions differ from the traced
    one's is taken out and solved with its own kind, or alone (:func:`solver.solve.derive`).
    """
    from .solve import derive
    problems = list(problems)
    out: list = [None] * len(problems)
    nums_of: list = []             # each problem's given numbers, in slot order
    STATS.update(problems=len(problems), from_tape=0, traces=0)
    groups: dict = {}
    for i, p in enumerate(problems):
        nums: list = []
        groups.setdefault(_base_key(p, ask, nums), []).append(i)
        nums_of.append(nums)
    for base, members in groups.items():
        _solve_group(problems, nums_of, members, base, ask, out, derive)
    return out


def _solve_group(problems, nums_of, todo, base, ask, out, derive) -> None:
    """Solve the variants ``todo`` of one skeleton: trace the first, run its tape over all,
    and go round again with those whose decisions differed."""
    idle = 0                      # rounds in a row that solved nothing but the traced variant
    while todo:
        if len(todo) < MIN_BATCH or base in _UNTRACEABLE or idle >= _MAX_IDLE:
            for i in todo:
                out[i] = derive(problems[i], ask=ask)
            return
        structural = _STRUCTURAL.get(base, frozenset())
        if structural:            # numbers used as structure: one batch per value of them
            by_value: dict = {}
            for i in todo:
                by_value.setdefault(tuple(nums_of[i][k] for k in sorted(structural)), []).append(i)
            if len(by_value) > 1:
                for sub in by_value.values():
                    _solve_group(problems, nums_of, sub, base, ask, out, derive)
                return
        rep = todo[0]
        try:
            tape, d = _trace(problems[rep], ask, structural)
            plan = None if tape.tainted else _Plan(d)
        except _SlotUsed as used:
            _remember(base, _same_field(problems[rep].given, used.index))
            continue
        except _ProblemFailed:
            out[rep], todo, idle = derive(problems[rep], ask=ask), todo[1:], idle + 1
            continue
        except _Abort:
            _UNTRACEABLE.add(base)
            continue
        if tape.tainted:          # the traced run itself took steps from exact: it is the answer
            out[rep], todo, idle = _untraced_derivation(d), todo[1:], idle + 1
            continue
        rest = _run_tape(problems, nums_of, todo, tape, plan, ask, out)
        idle = idle + 1 if len(todo) - len(rest) <= 1 else 0
        todo = rest


def forget() -> None:
    """Drop what was learnt about skeletons (a benchmark's cold start)."""
    _STRUCTURAL.clear()
    _UNTRACEABLE.clear()


def _same_field(given, index: int) -> set:
    """The numbers of the given field (top-level key) that holds number ``index``: a topic
    reads a field's numbers alike (all of a polygon's coordinates as exact fractions), so one
    stopped trace learns them all."""
    start = 0
    for value in given.values():
        nums: list = []
        _numbers(value, nums)
        if start <= index < start + len(nums):
            return set(range(start, start + len(nums)))
        start += len(nums)
    return {index}


def _remember(base, indices: set) -> None:
    if len(_STRUCTURAL) > _MAX_KEYS:
        _STRUCTURAL.clear()
    _STRUCTURAL[base] = _STRUCTURAL.get(base, frozenset()) | frozenset(indices)


def _exact_runner(problem, ask):
    from .solve import _derive
    return lambda: _derive(problem, True, ask, None, None, False, None)[2]


def _trace(problem, ask, structural: frozenset):
    """One float derivation of ``problem`` with its numbers as tape inputs."""
    global _TAPE
    from .problem import select_parts
    from .topics import topic_module
    module = topic_module(problem.topic)
    parts = select_parts(module.parts(problem), ask if ask is not None else problem.ask)
    rep_values: list = []
    _numbers(problem.given, rep_values)
    slotted = dataclasses.replace(problem, given=_slotted(problem.given, [0], structural))
    tape = _TAPE = _Tape(rep_values)
    STATS["traces"] += 1
    try:
        d = _TracingDerivation(_TracingFloat, None, _exact_runner(problem, ask), False)
        module.solve_parts(slotted, d, parts)
    except (_Abort, KeyboardInterrupt):
        raise
    except BaseException as err:       # an error of the problem itself: derive() reports it
        raise _ProblemFailed(str(err)) from err
    finally:
        _TAPE = None
    return tape, d


def _untraced_derivation(d: Derivation) -> Derivation:
    d.arith = Float
    d._live = {k: _untraced(v) for k, v in d._live.items()}
    d._owner = {}
    return d


def _same_bits(x, n: int) -> bool:
    """Every variant's float is the same, bit for bit (0.0 and −0.0 print differently)."""
    if np.ndim(x) == 0:
        return True
    bits = np.ascontiguousarray(x, dtype=np.float64).view(np.int64)
    return bool((bits == bits[0]).all())


def _shared_items(plan: _Plan, V, E, Vl, El, n: int) -> list:
    """The plan's items, with each step whose numbers are the same in every variant (the
    exam moved the eye, not the cube: every edge vector and normal) built once and shared:
    a Step is immutable, and building them is most of a variant's cost."""
    same = {k for k in plan.nodes if _same_bits(V[k], n) and _same_bits(E[k], n)}
    items = []
    for item, nodes in zip(plan.items, plan.item_nodes):
        name, step, t, _, raw = item
        if t is not None and nodes <= same:
            value = _fill(t, Vl, El, 0)
            item = (name, _step_with(step, value if raw else _plain(value)), None, value, raw)
        items.append(item)
    return items


def _run_tape(problems, nums_of, todo, tape, plan, ask, out) -> list:
    n = len(todo)
    slots = len(tape.rep_values)
    inputs = np.empty((2, n, slots))
    used = sorted(set(tape.inputs.values()))
    for j, i in enumerate(todo):
        nums = nums_of[i]
        for k in used:
            b = Float.num(nums[k])
            inputs[0, j, k], inputs[1, j, k] = b.v, b.e
    V, E, off = _replay(tape, inputs, n)
    Vl, El = [None] * len(V), [None] * len(E)
    for k in plan.nodes:                   # Python floats of the nodes a step shows
        Vl[k], El[k] = np.broadcast_to(V[k], (n,)).tolist(), np.broadcast_to(E[k], (n,)).tolist()
    offl = off.tolist()
    items = _shared_items(plan, V, E, Vl, El, n)
    rest = []
    for j, i in enumerate(todo):
        if offl[j]:
            rest.append(i)
        else:
            out[i] = _build(items, plan, Vl, El, j, _exact_runner(problems[i], ask))
            STATS["from_tape"] += 1
    if offl[0]:                        # the traced variant must follow its own tape
        raise AssertionError("a variant left the tape it was traced on")
    return rest
