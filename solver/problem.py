"""Problem files: TOML in, a validated, exact, frozen :class:`Problem` out.

Every malformed file gives one :class:`~solver.errors.ProblemError` naming the
file, the field and the reason. Numbers are exact: TOML integers become sympy
Integers, TOML floats are read from their decimal text (0.25 is 1/4), and strings
go through the safe parser (:mod:`solver.expr`).
"""

from __future__ import annotations

import fnmatch
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import sympy as sp

from . import conventions as conv
from .errors import ExpressionError, ProblemError
from .expr import MAX_BITS, parse

TOPICS = ("vectors", "backface", "zbuffer", "depthsort", "lambert", "gouraud", "phong")


@dataclass(frozen=True)
class Problem:
    id: str
    topic: str
    title: Mapping[str, str]
    given: Mapping[str, Any]
    conventions: Mapping[str, Any]
    source: str = ""
    ask: tuple[str, ...] = ()
    path: str = "<string>"
    raw: Mapping[str, Any] = field(default_factory=dict, repr=False, compare=False)
    statement: Mapping[str, str] | None = None   # the file's own wording of the question
    group: str = "exercise"     # where the book puts it: the lecture's examples, exercises, edge cases
    order: int | None = None    # its place in its group and topic (those without one follow, in file order)

    def parts(self) -> list[str]:
        """Every answer part of this problem, in the order a solution gives them."""
        from .topics import topic_module
        return topic_module(self.topic).parts(self)

    def wanted_parts(self) -> list[str]:
        """The parts ``ask`` selects (all of them when ``ask`` is empty)."""
        return select_parts(self.parts(), self.ask)


def select_parts(parts: list[str], ask) -> list[str]:
    """Parts matching ``ask``: an exact name, a prefix (``faces.AED``) or a glob (``faces.*.N``)."""
    if not ask:
        return list(parts)
    return [p for p in parts if any(_matches(p, a) for a in ask)]


def _matches(part: str, pattern: str) -> bool:
    return part == pattern or part.startswith(pattern + ".") or fnmatch.fnmatchcase(part, pattern)


MAX_ID_LENGTH = 120
# An id names output files (variants write OUT/<id>@<seed>.toml, figures DIR/<id>.png):
# a plain file-name-safe token, never a path; "ID@SEED" is a variant's id.
_SAFE_ID = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9_.-]*(@[0-9]+)?")


def is_safe_id(pid: str) -> bool:
    """A problem id usable as a file name anywhere: no separator, no '..', no leading dot.

    >>> is_safe_id("lambert-abc"), is_safe_id("lambert-abc@17"), is_safe_id("../../x"), is_safe_id("/etc/x")
    (True, True, False, False)
    """
    return len(pid) <= MAX_ID_LENGTH and _SAFE_ID.fullmatch(pid) is not None


def child_path(folder: str | Path, name: str) -> Path:
    """``folder/name``, refusing any name that would leave ``folder`` (a second guard after the id check)."""
    base = Path(folder)
    path = base / name
    if Path(name).name != name or name in ("", ".", "..") or not path.resolve().is_relative_to(base.resolve()):
        raise ProblemError(str(folder), "id", f"{name!r} would be written outside the folder")
    return path


def _exact_float(text: str) -> sp.Rational:
    """TOML float → exact rational from its decimal text (inf and nan refused)."""
    clean = text.replace("_", "")
    if clean.lstrip("+-") in ("inf", "nan"):
        raise ValueError(f"{text} is not a finite number")
    mant, _, exp = clean.lower().partition("e")
    if abs(int(exp or 0)) > 1000 or len(mant) > 300:
        raise ValueError(f"{text[:40]} is too large or too precise (at most 300 digits, exponents up to ±1000)")
    return sp.Rational(clean)


class Fields:
    """Typed access to one table of a problem file; each failure names file and field."""

    def __init__(self, file: str, prefix: str, table: Mapping[str, Any]):
        self.file, self.prefix, self.table = file, prefix, table

    def where(self, key: str) -> str:
        return f"{self.prefix}.{key}" if self.prefix else key

    def fail(self, key: str, reason: str):
        raise ProblemError(self.file, self.where(key), reason)

    def has(self, key: str) -> bool:
        return key in self.table

    def raw(self, key: str, default=...):
        if key not in self.table:
            if default is ...:
                self.fail(key, "missing")
            return default
        return self.table[key]

    def sub(self, key: str) -> "Fields":
        value = self.raw(key)
        if not isinstance(value, dict):
            self.fail(key, f"expected a table, got {_kind(value)}")
        return Fields(self.file, self.where(key), value)

    def number(self, key: str, default=...):
        value = self.raw(key, default)
        if value is default and default is not ...:
            return default
        return number(value, self.file, self.where(key))

    def vector(self, key: str, dims=(3,)):
        return vector(self.raw(key), self.file, self.where(key), dims)

    def string(self, key: str, default=...):
        value = self.raw(key, default)
        if value is default and default is not ...:
            return default
        if not isinstance(value, str):
            self.fail(key, f"expected text, got {_kind(value)}")
        return value

    def points(self, key: str, dims=(3,)) -> dict[str, tuple]:
        table = self.raw(key)
        if not isinstance(table, dict) or not table:
            self.fail(key, "expected a table of named points, e.g. { A = [0, 0, 1] }")
        return {str(name): vector(v, self.file, f"{self.where(key)}.{name}", dims) for name, v in table.items()}


def _kind(value) -> str:
    return {bool: "a boolean", int: "an integer", str: "text", list: "a list", dict: "a table"}.get(
        type(value), type(value).__name__)


def number(value, file: str, where: str) -> sp.Expr:
    """One exact number from an int, an exact TOML float, or a safe-syntax string."""
    if isinstance(value, bool):
        raise ProblemError(file, where, "expected a number, got a boolean")
    if isinstance(value, int):
        if abs(value).bit_length() > MAX_BITS:
            raise ProblemError(file, where, f"number too large (more than {MAX_BITS} bits)")
        return _within_limits(sp.Integer(value), file, where)
    if isinstance(value, sp.Rational):
        return _within_limits(value, file, where)
    if isinstance(value, str):
        try:
            return parse(value)
        except ExpressionError as err:
            raise ProblemError(file, where, f"cannot read {value!r} as a number: {err}") from None
    raise ProblemError(file, where, f"expected a number, got {_kind(value)}")


_LARGEST, _SMALLEST = sp.Integer(10) ** 305, sp.Rational(1, 10 ** 305)


def _within_limits(x: sp.Rational, file: str, where: str) -> sp.Rational:
    """A TOML number obeys the limit a number written as text does (expr: no value beyond
    10^305): `kd = 1e400` is refused here, not met as an overflow in the float path."""
    if x != 0 and not _SMALLEST <= abs(x) <= _LARGEST:
        raise ProblemError(file, where, "number out of range (its size must be between 10^-305 and 10^305)")
    return x


def vector(value, file: str, where: str, dims=(3,)) -> tuple:
    if not isinstance(value, list):
        raise ProblemError(file, where, f"expected a list of {'/'.join(map(str, dims))} numbers, got {_kind(value)}")
    if len(value) not in dims:
        raise ProblemError(file, where, f"expected {' or '.join(map(str, dims))} numbers, got {len(value)}")
    return tuple(number(c, file, f"{where}[{i}]") for i, c in enumerate(value))


def split_names(spec, names: Mapping[str, Any], file: str, where: str) -> list[str]:
    """Point names of a face: ``"AED"`` (longest known names first), or a list of names."""
    if isinstance(spec, list):
        out = [str(n) for n in spec]
    elif isinstance(spec, str):
        out = _split_string(spec, names, file, where)
    else:
        raise ProblemError(file, where, f"expected point names like \"ABC\" or [\"A\", \"B\", \"C\"], got {_kind(spec)}")
    for n in out:
        if n not in names:
            raise ProblemError(file, where, f"unknown point name {n!r}")
    return out


def _split_string(spec: str, names: Mapping[str, Any], file: str, where: str) -> list[str]:
    text = "".join(c for c in spec if c not in " ,-")
    by_length = sorted(names, key=len, reverse=True)
    out, i = [], 0
    while i < len(text):
        hit = next((n for n in by_length if text.startswith(n, i)), None)
        if hit is None:
            raise ProblemError(file, where, f"unknown point name at {text[i:]!r} in {spec!r}")
        out.append(hit)
        i += len(hit)
    return out


def load_problem(path: str | Path) -> Problem:
    """Read and validate one problem file."""
    return parse_problem(problem_text(path), str(path))


def problem_text(path: str | Path) -> str:
    """A problem file's text (UTF-8, a BOM dropped), bounded in size; ProblemError naming it."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as err:
        raise ProblemError(str(path), "", f"cannot read: {err.strerror}") from None
    if len(data) > MAX_FILE_CHARS * 4:
        raise ProblemError(str(path), "", f"file too large: {len(data):,} bytes")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise ProblemError(str(path), "", f"not UTF-8 text (byte {err.start})") from None
    return text


def read_toml(text: str, file: str = "<string>") -> dict:
    """Problem-file text as data, floats exact from their decimal text; ProblemError if it is
    too large or no TOML."""
    if len(text) > MAX_FILE_CHARS:
        raise ProblemError(file, "", f"file too large: {len(text):,} characters (limit {MAX_FILE_CHARS:,})")
    try:
        return tomllib.loads(text, parse_float=_exact_float)
    except (tomllib.TOMLDecodeError, ValueError) as err:
        raise ProblemError(file, "", f"bad TOML: {err}") from None
    except (RecursionError, MemoryError):
        raise ProblemError(file, "", "bad TOML: tables or lists nested too deeply") from None


def parse_problem(text: str, file: str = "<string>") -> Problem:
    """Validate problem-file text (TOML); ``file`` names it in errors."""
    raw = read_toml(text, file)
    depth = _nesting(raw)
    if depth > MAX_NESTING:
        raise ProblemError(file, "", f"tables or lists nested {depth} deep (limit {MAX_NESTING})")
    top = Fields(file, "", raw)
    pid = top.string("id")
    if not is_safe_id(pid):
        top.fail("id", f"{pid[:80]!r}: must be letters, digits, '-', '_' or '.' (not starting with '.'), "
                       f"at most {MAX_ID_LENGTH} characters; a variant adds @SEED")
    topic = top.string("topic")
    if topic not in TOPICS:
        top.fail("topic", f"unknown topic {topic!r}; expected one of {', '.join(TOPICS)}")
    title = _title(top)
    ask = top.raw("ask", [])
    if not isinstance(ask, list) or not all(isinstance(a, str) for a in ask):
        top.fail("ask", "expected a list of part names")
    from .topics import topic_module
    module = topic_module(topic)
    given_fields = top.sub("given")
    _check_sizes(given_fields, topic)
    given = module.read_given(given_fields)
    conventions = _conventions(top, topic)
    source = top.string("source", "")
    if len(source) > MAX_TITLE_LENGTH:
        top.fail("source", f"{len(source):,} characters: at most {MAX_TITLE_LENGTH} are allowed (README, Limits)")
    group, order = _book_place(top)
    problem = Problem(pid, topic, title, given, conventions, source, tuple(ask), file, raw,
                      _statement(top), group, order)
    parts = module.parts(problem)
    if hasattr(module, "require"):          # inputs needed only by some parts: by the asked ones
        module.require(problem, select_parts(parts, ask) if ask else parts, top.sub("given").fail)
    for a in ask:
        if not select_parts(parts, [a]):
            top.fail("ask", f"unknown part {a!r}; this problem has: {', '.join(parts)}")
    _check_grading(top, parts)
    return problem


# Sizes a problem may have (README "Limits"): a course exercise is a handful of faces and
# pixels; beyond these the exact solution would take minutes and the worked solution pages.
# topic -> field of [given] -> (most entries, most vertices in one entry or None)
SIZE_LIMITS = {
    "vectors": {},
    "backface": {"points": (256, None), "faces": (128, 64)},
    "zbuffer": {"points": (256, None), "surfaces": (32, 64), "planes": (32, None), "pixels": (4096, None)},
    # 300 polygons solve in about 2 s (1000 took 146 s and 1.4 GB: every pair's depth test is a step): bench/depthsort_scale.py
    "depthsort": {"points": (256, None), "polygons": (300, 64)},
    "lambert": {"points": (64, None), "lights": (16, None)},
    "gouraud": {"points": (256, None), "faces": (128, 64), "polygon": (64, None), "normals": (256, None),
                "shade_points": (64, None), "intensities": (64, None), "lights": (16, None)},
    "phong": {"polygon": (64, None), "normals": (64, None), "lights": (16, None)},
}
MAX_RASTER_CELLS = 4096          # zbuffer raster = { x = [x0, x1], y = [y0, y1] }


def _check_sizes(f: Fields, topic: str) -> None:
    """Entry counts of [given]'s lists and tables, before anything is computed from them."""
    for key, (most, most_vertices) in SIZE_LIMITS[topic].items():
        value = f.table.get(key)
        if not isinstance(value, (list, dict)):
            continue
        if len(value) > most:
            f.fail(key, f"{len(value):,} entries: at most {most} are allowed (README, Limits)")
        entries = value.items() if isinstance(value, dict) else enumerate(value)
        for name, entry in entries if most_vertices else ():
            if isinstance(entry, (list, str)) and len(entry) > most_vertices:
                where = f"{key}.{name}" if isinstance(value, dict) else f"{key}[{name}]"
                f.fail(where, f"{len(entry):,} vertices: at most {most_vertices} are allowed (README, Limits)")
    _check_names(f, f.table, "")
    raster = f.table.get("raster") if topic == "zbuffer" else None
    if isinstance(raster, dict):
        spans = [raster.get(a) for a in ("x", "y")]
        if all(isinstance(s, list) and len(s) == 2 and all(type(c) is int for c in s) for s in spans):
            cells = (abs(spans[0][1] - spans[0][0]) + 1) * (abs(spans[1][1] - spans[1][0]) + 1)
            if cells > MAX_RASTER_CELLS:
                f.fail("raster", f"{cells:,} pixels: at most {MAX_RASTER_CELLS} are allowed (README, Limits)")


MAX_NAME_LENGTH = 64      # a point, face, polygon or surface name: a label on a figure, a column of a table
MAX_TITLE_LENGTH = 500    # a title or source line, per language
MAX_STATEMENT_LENGTH = 20_000


def _check_names(f: Fields, table: Mapping, where: str) -> None:
    """Every name in [given] (a key of any of its tables: points, faces, polygons, surfaces,
    normals) is at most MAX_NAME_LENGTH characters: a 90,000-character name once cost 27 s and
    3 GB in one figure."""
    for key, value in table.items():
        path = f"{where}.{key}" if where else str(key)
        if len(str(key)) > MAX_NAME_LENGTH:
            f.fail(where or str(key)[:20] + "…", f"a name of {len(str(key)):,} characters: at most "
                   f"{MAX_NAME_LENGTH} are allowed (README, Limits)")
        if isinstance(value, dict):
            _check_names(f, value, path)
        elif isinstance(value, list):
            for item in value:
                if isinstance(item, dict):
                    _check_names(f, item, path)


MAX_FILE_CHARS = 300_000       # a problem file is a page of numbers, not a data set (200 polygons of 64 vertices fit)
MAX_NESTING = 12               # [given] tables of lists of points: 5 levels in the bundled files

# [grading] values: (lowest, highest) accepted; a tolerance of 1e400 would make every answer right
_GRADING_RANGES = {"rtol": (0, 0.5), "atol": (0, 1), "partial": (0, 1), "ecf_credit": (0, 1),
                   "coarse_credit": (0, 1), "radians_credit": (0, 1), "slides_credit": (0, 1),
                   "order_missing_credit": (0, 1), "early_rounding_credit": (0, 1),
                   "digit_slip_credit": (0, 1), "last_step_credit": (0, 1)}
_GRADING_WHOLE = {"decimals": (0, 15), "sig_figs": (1, 17)}
MAX_POINTS = 1000


def _nesting(value, depth: int = 0) -> int:
    """How deep tables and lists nest (iterative: a hostile file must not exhaust the stack)."""
    deepest, stack = depth, [(value, depth)]
    while stack:
        v, d = stack.pop()
        deepest = max(deepest, d)
        if deepest > MAX_NESTING:
            break
        children = v.values() if isinstance(v, dict) else v if isinstance(v, list) else ()
        stack.extend((c, d + 1) for c in children if isinstance(c, (dict, list)))
    return deepest


def _check_grading(top: Fields, parts: list[str]) -> None:
    """Types and ranges of the optional [grading] table, at load (file, field, reason)."""
    if not top.has("grading"):
        return
    g = top.sub("grading")
    for key, (low, high) in _GRADING_RANGES.items():
        if g.has(key):
            _in_range(g, key, g.raw(key), low, high)
    for key, (low, high) in _GRADING_WHOLE.items():
        if g.has(key):
            _in_range(g, key, g.raw(key), low, high)
            if not isinstance(g.raw(key), int):
                g.fail(key, f"expected a whole number from {low} to {high}")
    if g.has("order_credit") and g.raw("order_credit") not in ("picture", "subsequence"):
        g.fail("order_credit", 'expected "picture" or "subsequence"')
    if g.has("rule_credit"):
        rules = g.sub("rule_credit")
        for rule, value in rules.table.items():
            _in_range(rules, rule, value, 0, 1)
    for key in ("points", "form"):
        if not g.has(key):
            continue
        table = g.sub(key)
        for part, value in table.table.items():
            if not select_parts(parts, [part]):
                table.fail(part, f"unknown part; this problem has: {', '.join(parts)}")
            if key == "points":
                _in_range(table, part, value, 0, MAX_POINTS)
            elif value not in ("exact", "any"):
                table.fail(part, "expected \"exact\" (an exact form is required) or \"any\"")


def _in_range(fields: Fields, key: str, value, low, high) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, sp.Rational)):
        fields.fail(key, f"expected a number from {low} to {high}, got {_kind(value)}")
    if not low <= value <= high:
        shown = sp.sstr(value) if len(sp.sstr(value)) <= 20 else f"{sp.Float(value, 3)}"
        fields.fail(key, f"{shown} is out of range: expected a number from {low} to {high}")


# The book's parts, in its order (solver.report.build): the slides' own worked examples ("Ví dụ"),
# the exercises, then the special and edge cases (degenerate data, ties, huge numbers).
GROUPS = ("lecture", "exercise", "edge")
MAX_ORDER = 1000


def _book_place(top: Fields) -> tuple[str, int | None]:
    """``group`` and ``order``: where the solution book puts the problem."""
    group = top.string("group", "exercise")
    if group not in GROUPS:
        top.fail("group", f"unknown group {group!r}; expected one of {', '.join(GROUPS)}")
    order = top.raw("order", None)
    if order is not None and (isinstance(order, bool) or not isinstance(order, int) or not 1 <= order <= MAX_ORDER):
        top.fail("order", f"expected a whole number from 1 to {MAX_ORDER}")
    return group, order


def _statement(top: Fields) -> dict[str, str] | None:
    """The optional ``statement = { vi = "…", en = "…" }`` that replaces the generated one."""
    if not top.has("statement"):
        return None
    t = top.sub("statement")
    return {lang: _bounded(t, lang, MAX_STATEMENT_LENGTH) for lang in ("vi", "en")}


def _title(top: Fields) -> dict[str, str]:
    t = top.sub("title")
    return {lang: _bounded(t, lang, MAX_TITLE_LENGTH) for lang in ("vi", "en")}


def _bounded(fields: Fields, key: str, most: int) -> str:
    """A text field of at most ``most`` characters (a 200,000-character title is one line
    longer than TeX can read)."""
    text = fields.string(key)
    if len(text) > most:
        fields.fail(key, f"{len(text):,} characters: at most {most:,} are allowed (README, Limits)")
    return text


def _conventions(top: Fields, topic: str) -> dict:
    overrides = top.raw("conventions", {})
    if not isinstance(overrides, dict):
        top.fail("conventions", "expected a table")
    try:
        return conv.resolve(topic, overrides)
    except KeyError as err:
        name = err.args[0]
        known = ", ".join(conv.TOPIC_CONVENTIONS[topic]) or "none"
        raise ProblemError(top.file, f"conventions.{name}", f"unknown convention for {topic} (known: {known})") from None
    except ValueError as err:
        name = err.args[0]
        choices = ", ".join(repr(c) for c in conv.CONVENTIONS[name].choices)
        raise ProblemError(top.file, f"conventions.{name}", f"expected one of {choices}") from None
