"""The spine of every solution: a derivation of named steps.

Each quantity a student could be asked for (N, V·N, cos θ, I4, N_M, I …) is a
:class:`Step` with a rule, its inputs, and its value. Steps are computed lazily and
memoized by name, so a topic asks for the parts it must answer and only their
dependencies are computed. The same structure gives the worked solution (render
the steps in order), the answers (a part is a step), error-carried-forward grading
(``substitute`` replaces a named step's value) and misconception checks (the same
topic run with a wrong-rule convention).

A degenerate quantity is an :class:`Undefined` value with a reason; a step whose
input is undefined is itself undefined, with a reason that says which input.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import sympy as sp

from .arith import BoundedFloat, Uncertain, loose, to_plain
from .errors import DegenerateGeometry
from .geometry import is_zero


@dataclass(frozen=True)
class Undefined:
    """A quantity with no value; ``code`` keys the vi/en wording, ``params`` fill it."""

    code: str
    params: tuple = ()

    @property
    def reason(self) -> str:
        from .report.wording import reason_text
        return reason_text(self, "en")


class Table(tuple):
    """A raster table (depth or frame buffer): rows by y, row 0 at y = y0, column 0 at x = x0.

    Cells are numbers or names ("max", a surface). Printed as a grid, not as a vector.
    """

    def __new__(cls, rows, x0: int = 0, y0: int = 0):
        table = super().__new__(cls, tuple(tuple(r) for r in rows))
        table.x0, table.y0 = x0, y0
        return table


@dataclass(frozen=True)
class Noted:
    """A value returned by a step's compute together with a remark about it."""

    value: Any
    note: str
    params: tuple = ()


@dataclass(frozen=True, slots=True)
class Step:
    name: str
    rule: str
    inputs: Mapping[str, Any]
    value: Any
    params: Mapping[str, Any] = field(default_factory=dict)
    note: str | None = None
    note_params: tuple = ()
    substituted: bool = False
    internal: bool = False      # a decision the solution does not print (which vertices, which edges)


def _tidy(x):
    """An exact value that is zero in disguise (radicals that cancel) becomes 0.

    Only values numerically near 0 pay for the exact zero test."""
    if isinstance(x, Table):
        return x
    if isinstance(x, tuple):
        return tuple(_tidy(c) for c in x)
    if isinstance(x, sp.Basic) and x.is_number and not x.is_Rational:
        try:
            near = abs(complex(x.evalf(20))) < 1e-12
        except (TypeError, ValueError):
            return x
        if near and is_zero(x):
            return sp.Integer(0)
    return x


def is_undefined(x) -> bool:
    return isinstance(x, Undefined)


def _to_float_kind(x):
    """An exact twin's value, carried into the float path."""
    if isinstance(x, Table):
        return Table((tuple(_to_float_kind(c) for c in row) for row in x), x.x0, x.y0)
    if isinstance(x, tuple):
        return tuple(_to_float_kind(c) for c in x)
    if hasattr(x, "is_number") and getattr(x, "is_number", False):
        return BoundedFloat.of(x)
    return x


@dataclass(frozen=True)
class _FromExact:
    """A step's value decided by the exact derivation ``step`` (its recording follows)."""

    value: Any
    step: "Derivation"


def _copy(value):
    """A new object equal to ``value`` (a tuple, a Table or a BoundedFloat)."""
    if isinstance(value, BoundedFloat):
        return value._clone()
    if isinstance(value, Table):
        return Table(value, value.x0, value.y0)
    return tuple(list(value))


def _float_step(step: Step, trace: bool) -> Step:
    """An exact run's step as the float path records it (plain floats)."""
    inputs = {k: to_plain(_to_float_kind(v)) for k, v in step.inputs.items()} if trace else {}
    return dataclasses.replace(step, inputs=inputs, value=to_plain(_to_float_kind(step.value)))


class Derivation:
    """Named, memoized steps, computed in one arithmetic (exact or bounded float)."""

    def __init__(self, arith, substitute: Mapping[str, Any] | None = None,
                 exact_twin: Callable[[], "Derivation"] | None = None, trace: bool = True):
        self.arith = arith
        self.trace = trace          # record each step's inputs (the worked solution needs them)
        self.substitute = dict(substitute or {})
        self._exact_twin_factory = exact_twin
        self._twin: Derivation | None = None
        self.steps: dict[str, Step] = {}      # as recorded: plain floats in the float path
        self._live: dict[str, Any] = {}       # as computed: BoundedFloats keep their error bounds
        self.warnings: list[tuple[str, tuple]] = []
        self._warned: set = set()             # the same warnings, for a membership test in O(1)
        # A topic may decide one step exactly without re-running the whole problem: given a
        # step name, ``exact_source`` computes it in an exact derivation and returns that
        # derivation (None: not offered for this step, the whole exact run decides it).
        self.exact_source: Callable[[str], "Derivation | None"] | None = None
        # Float path only: which step computed a value (by identity), and which steps each
        # step's inputs came from, so a step taken from the exact run brings the numbers it
        # was computed from along (a verdict never sits beside float numbers that contradict it).
        self._owner: dict[int, str] = {}
        self._deps: dict[str, tuple[str, ...]] = {}

    def seed(self, base: "Derivation", names) -> None:
        """Take these steps, as computed, from another float run of the same problem."""
        for name in names:
            if name in base._live and name not in self.substitute:
                self._live[name] = base._live[name]
                self.steps[name] = base.steps[name]

    # values -------------------------------------------------------------------
    def known(self, name: str) -> tuple[bool, Any]:
        """(True, value) for a step that needs no work: computed already, or substituted
        (then recorded as such); composite steps check this before computing their inputs."""
        if name in self._live:
            return True, self._live[name]
        if name in self.substitute:
            return True, self.step(name, "substituted", lambda: None, params={"name": name})
        return False, None

    @property
    def used_exact_run(self) -> bool:
        """Whether this float run took some step or warning from an exact run (a fallback)."""
        return self._twin is not None

    def has(self, name: str) -> bool:
        return name in self._live

    def value(self, name: str):
        return self._live[name]

    def step(self, name: str, rule: str, compute: Callable[[], Any], *,
             inputs: Mapping[str, Any] | None = None, params: Mapping[str, Any] | None = None,
             allow_undefined: bool = False):
        """Compute (once) and record the step ``name``; return its value.

        An undefined input makes the step undefined without calling ``compute``,
        unless ``allow_undefined`` (a verdict such as "degenerate" is still a value).
        """
        if name in self._live:
            return self._live[name]
        inputs = dict(inputs or {})
        note, note_params, substituted = None, (), False
        if name in self.substitute:
            value, substituted = self._given(self.substitute[name]), True
        else:
            bad = None if allow_undefined else next(
                (k for k, v in inputs.items() if isinstance(v, Undefined)), None)
            if bad is not None:
                value = Undefined("depends_on_undefined", (bad, inputs[bad]))
            else:
                value = self._compute(name, compute, inputs)
        exact_step = None
        if isinstance(value, _FromExact):
            value, exact_step = value.value, value.step
        if isinstance(value, Noted):
            value, note, note_params = value.value, value.note, value.params
        if not self.arith.exact:
            value = self._track(name, value, inputs)
        self._live[name] = value
        if not self.trace:
            inputs = {}
        elif not self.arith.exact:
            inputs = {k: to_plain(v) for k, v in inputs.items()}
        self.steps[name] = Step(name, rule, inputs, to_plain(value), dict(params or {}), note, note_params, substituted)
        if exact_step is not None:
            self._adopt(name, exact_step)
        return value

    # float path: where a value came from ---------------------------------------------------
    def _track(self, name: str, value, inputs: Mapping[str, Any]):
        """Record which steps ``name`` was computed from, and own its value (a value already
        owned by another step, passed through unchanged, is copied so it has one owner)."""
        owner = self._owner
        deps = []
        for v in inputs.values():
            o = owner.get(id(v))
            if o is not None and o not in deps:
                deps.append(o)
        if deps:
            self._deps[name] = tuple(deps)
        if isinstance(value, (tuple, BoundedFloat)):
            if id(value) in owner:
                value = _copy(value)
            owner[id(value)] = name
        return value

    def _adopt(self, name: str, source: "Derivation") -> None:
        """``name`` was decided by the exact derivation ``source``: record it, and every step
        it was computed from, with the exact run's inputs and values (as floats)."""
        todo, seen = [name], set()
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            twin = source.steps.get(n)
            if twin is not None and n not in self.substitute:
                self.steps[n] = _float_step(twin, self.trace)
            todo.extend(self._deps.get(n, ()))

    def decide(self, name: str, compute: Callable[[], Any]):
        """A decision made with comparisons (so exact in both paths), not printed as a step."""
        if name in self._live:
            return self._live[name]
        value = self._compute(name, compute)
        if isinstance(value, _FromExact):
            value = value.value
        self._live[name] = value
        self.steps[name] = Step(name, "decision", {}, value, internal=True)
        return value

    def _given(self, v):
        if isinstance(v, tuple):
            return tuple(self._given(c) for c in v)
        if hasattr(v, "is_number") and v.is_number:
            return self.arith.num(v)
        return v

    def _compute(self, name: str, compute: Callable[[], Any], inputs: Mapping[str, Any] | None = None):
        try:
            value = compute()
            if self.arith.exact:
                value = Noted(_tidy(value.value), value.note, value.params) if isinstance(value, Noted) else _tidy(value)
            elif loose(value.value if isinstance(value, Noted) else value) and (
                    self._exact_twin_factory or self.exact_source):
                return self._from_exact_twin(name)
            return value
        except DegenerateGeometry as err:
            return Undefined(err.code, err.params)
        except Uncertain:
            return self._from_exact_twin(name)

    def _exact_run_for(self, name: str) -> "Derivation":
        """The exact derivation that decides ``name``: the topic's own for this one step when
        it offers one, else an exact run of the whole problem (made once)."""
        if self.exact_source is not None:
            source = self.exact_source(name)
            if source is not None:
                return source
        if self._exact_twin_factory is None:
            raise RuntimeError(f"step {name}: exact arithmetic cannot be uncertain")
        if self._twin is None:
            self._twin = self._exact_twin_factory()
        return self._twin

    def _from_exact_twin(self, name: str):
        """A float decision too close to call (or a float value too loose): take this step
        from an exact run, with the numbers it was computed from (see :meth:`_adopt`)."""
        source = self._exact_run_for(name)
        twin_step = source.steps.get(name)
        if twin_step is None:
            raise RuntimeError(f"step {name} is missing from the exact run")
        value = _to_float_kind(twin_step.value)
        if twin_step.note:
            value = Noted(value, twin_step.note, twin_step.note_params)
        return _FromExact(value, source)

    def warnings_from_exact(self, *codes: str) -> None:
        """A warning check too close to call in floats: copy the exact run's verdict."""
        if self.arith.exact or self._exact_twin_factory is None:
            return
        if self._twin is None:
            self._twin = self._exact_twin_factory()
        for code, params in self._twin.warnings:
            if code in codes:
                self.warn(code, *params)

    def warn(self, code: str, *params) -> None:
        key = (code, params)
        try:
            if key in self._warned:
                return
            self._warned.add(key)
        except TypeError:                     # unhashable parameters: the list decides
            if key in self.warnings:
                return
        self.warnings.append(key)
