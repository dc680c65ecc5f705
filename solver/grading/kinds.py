"""One small class per answer kind (solver.parts.Kind): how an answer is read (``parse``),
compared with the solver's value (``compare``) and explained (``feedback``).

A topic declares the kind of each of its parts (``ANSWER_PARTS`` in its module); the grader
looks the kind up here and never names a topic's part. What a kind needs from a topic beyond
the value (the faces' names, which orders paint the picture right) comes from the topic's
own functions, asked by name through :class:`Context`.
"""

from __future__ import annotations

import itertools
import math
import re
from abc import ABC, abstractmethod
from dataclasses import dataclass, replace
from functools import lru_cache

from ..derivation import Undefined
from ..errors import AnswerParseError
from ..parts import Kind, find_part
from ..problem import split_names
from ..topics import topic_module
from ..report import format as fmt
from . import answers as A
from . import compare as C
from . import reader as R
from .words import feedback as _words


@dataclass(frozen=True)
class Context:
    """What a comparison may use besides the two values: the problem, the solution the value
    comes from, the part, the grading settings and the grader's caches."""
    problem: object
    sol: object
    part: str
    cfg: object
    grader: object
    declared: object = None          # the topic's Part declaration

    def floats(self, value):
        return self.grader._float(self.sol, self.part, value)


class AnswerKind(ABC):
    kind: Kind
    chain = False                    # its answers may come as working: "I = 9·0,25·0,93 = 2,1"
    shares = False                   # partly right earns a share (sets, tables), even by a wrong rule
    rule_decides = False             # a named wrong rule's credit replaces any other (an order by a wrong rule)
    names_kind = False               # its answer is names: "→", "rồi", "," separate them, a key in brackets is a remark
    verdicts = False                 # it reads the topic's verdict words (a slip in one is guessed at, for review)
    expects = "expected a number"    # said when the text holds no candidate of this kind

    @abstractmethod
    def parse(self, text: str, value, problem):
        """A bare candidate read as this kind (AnswerParseError: invalid)."""

    def take(self, text: str, value, problem, declared=None):
        """(the answer, what the reader took) from a student's whole text, as the reader
        splits it (see reader.py); AnswerParseError when it holds no candidate of this kind
        (the reason says what the part expects) or two that disagree."""
        if R.too_deep(text):       # brackets nested past any answer: the parser refuses it, quickly
            return self.parse(text, value, problem), R.Taken(text, 0)
        lex = R.lexicon(problem)
        reading = R.read(text, lex, self.names_kind, "verdicts" if self.verdicts else "")
        try:
            return _compared(reading, self._take(reading, value, problem, declared))
        except R.NoCandidate as err:
            if any(t.kind == R.BLANK_K for c in reading.clauses for t in c.toks):
                raise R.Blank() from None       # "không biết làm câu này" and nothing else: no answer
            loose = R.read(text, lex, self.names_kind, "loose") if self.verdicts else reading
            if loose.guessed != reading.guessed:     # nothing read: a verdict word with a slip (khuaat)?
                try:
                    return _compared(loose, self._take(loose, value, problem, declared))
                except R.NoCandidate:
                    pass
            raise AnswerParseError(text, err.offset, err.reason or self.expects) from None

    def _take(self, reading, value, problem, declared):
        taken = R.take_value(reading, declared)
        return self._parse_taken(reading.text, taken, value, problem), taken

    def _parse_taken(self, text, taken, value, problem):
        """The candidate parsed, its errors placed in the whole text; another candidate of the
        same clause that reads differently makes the answer ambiguous."""
        if taken.answer == "không xác định" and not taken.members:
            return A.UndefinedAnswer(taken.answer)
        ans = _at(text, taken.offset, lambda: self.parse(taken.answer, value, problem))
        for other, at in taken.others:
            try:
                alt = self.parse(other, value, problem)
            except AnswerParseError:
                continue
            if not _same_reading(alt, ans):
                raise AnswerParseError(text, at + len(other), f"two different answers: {other} and {taken.answer}")
        return ans

    @abstractmethod
    def compare(self, ans, value, ctx: Context) -> tuple[float, str, dict]:
        """(score, code, params) of an answer against the expected value."""

    def feedback(self, code: str, lang: str, params: dict) -> str:
        return _words(code, lang, **params)

    def expected(self, value, lang: str, problem) -> str:
        """The right answer as the feedback shows it."""
        return fmt.exact(value, lang)

    def substitutable(self, ans):
        """The student's value for a re-run of later steps (ECF), or None."""
        return None

    def comparable(self, ans):
        """The answer as its value is compared (an angle written arccos(…) in degrees)."""
        return ans

    def undefined(self, ans, value):
        """Both sides of "this quantity does not exist", or None when neither says so."""
        if isinstance(value, Undefined):
            return (1.0, "correct", {}) if C.undefined(ans) else (0.0, "undefined_expected", {})
        if C.undefined(ans):
            return 0.0, "undefined_given", {}
        return None


class NumberKind(AnswerKind):
    kind, chain = Kind.NUMBER, True
    angle = False

    def parse(self, text, value, problem):
        return A.number(text, angle=self.angle)

    def _take(self, reading, value, problem, declared):
        if len(reading.text) <= 6 and reading.text.strip(" .!").lower() in _ZERO_WORDS:
            # "không" alone: the number word zero, or "there is none": read as zero, both shown
            zero = A.Number("0", 0.0, True, None)
            return zero, R.Taken("0", 0, alternatives=(("0", A.UndefinedAnswer(reading.text), "không xác định"),))
        taken = R.take_value(reading, declared)
        ans = self._parse_taken(reading.text, taken, value, problem)
        unit = taken.unit or ("deg" if self.angle and taken.answer.rstrip().endswith("°") else "")
        if self.angle and not unit and ("π" in taken.answer or "pi" in taken.answer):
            unit = "rad"                  # π/6 for an angle in degrees: a radian value, as written
        if unit and isinstance(ans, A.Number):
            ans = A.Number(ans.text, ans.value, ans.exact_form, ans.half_ulp, unit)
        return ans, taken

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        if found:
            return found
        f = ctx.floats(value)
        if not math.isfinite(f):
            return 0.0, "wrong", {}
        if self.angle and isinstance(ans, A.Number):
            return C.angle(ans, f, ctx.cfg.tolerance, ctx.part in ctx.cfg.exact_parts)
        return C.number(ans, f, ctx.cfg.tolerance, ctx.part in ctx.cfg.exact_parts)

    def substitutable(self, ans):
        return ("number", ans.text) if isinstance(ans, A.Number) else None


_ZERO_WORDS = {"không", "khong", "zero"}


class AngleKind(NumberKind):
    kind, angle = Kind.ANGLE, True

    def parse(self, text, value, problem):
        # arccos(4/9) written for an angle in degrees is that angle: read it in degrees
        return A.number(_ARC.sub(lambda m: f"a{m.group(1)}d(", text), angle=True)

    def comparable(self, ans):
        return C.in_degrees(ans) if isinstance(ans, A.Number) else ans

    def expected(self, value, lang, problem):
        """The angle with its degree sign: 150°, arccos(4/9) ≈ 63,61°."""
        if isinstance(value, Undefined):
            return super().expected(value, lang, problem)
        return fmt.angle_result(value, lang)[1]


_ARC = re.compile(r"\ba(?:rc)?(cos|sin|tan)\s*\(")

# Undefined codes of a normal that does not exist because its cross product is the zero vector
ZERO_CROSS_PRODUCT = {"collinear_face"}


class VectorKind(AnswerKind):
    kind, chain = Kind.VECTOR, True
    direction: bool | str = False     # True: any positive multiple; "any_multiple": any nonzero one
    default_dims = 3
    expects = "expected a vector, e.g. (a; b; c)"

    def parse(self, text, value, problem):
        return A.vector(text, len(value) if isinstance(value, tuple) else self.default_dims)

    def _take(self, reading, value, problem, declared):
        dims = len(value) if isinstance(value, tuple) else self.default_dims
        if any(t.kind == R.ZERO_K for c in reading.clauses if c.role == "main" for t in c.toks):
            zero = A.Number("0", 0.0, True, None)          # "véc tơ không", "the zero vector"
            return A.Vector(reading.text, (zero,) * dims), R.Taken("0", 0, review=R._prose_review(reading))
        taken = R.take_value(reading, declared, seps=True)
        if taken.answer.strip() == "0":
            zero = A.Number("0", 0.0, True, None)
            return A.Vector(reading.text, (zero,) * dims), taken
        try:
            ans = self._parse_taken(reading.text, taken, value, problem)
            if isinstance(ans, A.Vector) and ans.commas:     # read by its commas: the teacher checks it
                taken = replace(taken, review=taken.review + (("commas", ans.commas),))
            return ans, taken
        except AnswerParseError as err:
            # a plane vector written with its z = 0: (1 − √3; 1; 0)
            if err.reason != f"expected {dims} components, found {dims + 1}":
                raise
            longer = A.vector(taken.answer, dims + 1)
            if longer.components[-1].value != 0:
                raise
            return A.Vector(longer.text, longer.components[:-1]), taken

    def compare(self, ans, value, ctx):
        if isinstance(value, Undefined) and value.code in ZERO_CROSS_PRODUCT and isinstance(ans, A.Vector) \
                and all(c.value == 0 for c in ans.components):
            return 1.0, "correct_zero_normal", {}    # N = AB × AC = (0; 0; 0): right, the face has no normal
        found = self.undefined(ans, value)
        if found:
            return found
        return C.vector(ans, ctx.floats(value), ctx.cfg.tolerance, self.direction, ctx.part in ctx.cfg.exact_parts)

    def substitutable(self, ans):
        return ("vector", tuple(c.value for c in ans.components)) if isinstance(ans, A.Vector) else None


class NormalKind(VectorKind):
    kind, direction = Kind.NORMAL, True


class PlaneKind(VectorKind):
    """Ax + By + Cz + D = 0 is the same plane for any nonzero multiple of (A, B, C, D); a wrong
    plane carries forward (−A/C, −B/C and z at a pixel are the same for every multiple)."""
    kind, direction, default_dims, chain = Kind.PLANE, "any_multiple", 4, False
    expects = "expected a plane: Ax + By + Cz + D = 0 or (A; B; C; D)"

    def _take(self, reading, value, problem, declared):
        """The lecture's equation (any clause with x, y or z and one "=") or its coefficients
        (``(A; B; C; D)``, or ``A = 2, B = 1, C = 3, D = −12``)."""
        named = dict((m.group(1), m) for m in _COEFFICIENT.finditer(reading.text))
        if set(named) == set("ABCD"):
            comps = tuple(_at(reading.text, named[k].start(2), lambda k=k: A.number(named[k].group(2).strip()))
                          for k in "ABCD")
            return A.Vector(reading.text, comps), R.Taken(reading.text, 0, review=R._prose_review(reading))
        for clause in reversed(reading.clauses):
            if clause.role == "remark" or not any(R.as_variable(t).kind == R.VAR and t.text in ("x", "y", "z") for t in clause.toks):
                continue
            members = R.chain(tuple(R.as_variable(t) for t in clause.toks))
            if len(members) < 2:
                # the left side alone, "= 0" left out: 2x + y + 3z − 12 (a sum of terms in x, y, z)
                runs = R.math_runs(members[0])
                if len(runs) == 1 and _LINEAR_TERMS.search(R.span(reading.text, runs[0])[0]):
                    left = R.span(reading.text, runs[0])
                    ans = A.plane_equation(reading.text, left, ("0", left[1]))
                    return ans, R.Taken(ans.text, left[1], review=R._prose_review(reading))
                continue
            left, right = (R.math_runs(m) for m in members[-2:])
            if len(left) == 1 and len(right) == 1:
                ans = A.plane_equation(reading.text, R.span(reading.text, left[0]),
                                       R.span(reading.text, right[0]))
                return ans, R.Taken(ans.text, left[0][0].start, review=R._prose_review(reading))
        return super()._take(reading, value, problem, declared)


# two terms or more, one of them in x, y or z: an equation's left side (a lone "z" is no plane)
_LINEAR_TERMS = re.compile(r"(?<![A-Za-z])[xyz](?![A-Za-z]).*[+\-−]|[+\-−].*(?<![A-Za-z])[xyz](?![A-Za-z])")
_COEFFICIENT = re.compile(r"(?<![A-Za-z])([ABCD])\s*=\s*([^,;=]+?)(?=\s*(?:[,;]|$|\s[ABCD]\s*=))")


class FacesKind(AnswerKind):
    kind = Kind.FACES
    shares = names_kind = verdicts = True
    expects = "expected face names, e.g. ABE, AED"

    def parse(self, text, value, problem):
        ans = A.names(text)
        canon, faces = face_canon(problem), set(problem.given.get("faces") or ())
        known(text, ans.items, lambda x: canon(x) in faces, "unknown face")
        return ans

    def _take(self, reading, value, problem, declared):
        """The faces said to have the part's verdict (``Part.about``), "the rest" the others,
        a word for "none" the empty set."""
        module = topic_module(problem.topic)
        faces = tuple(problem.given.get("faces") or ())
        toks, _ = R.take_set(reading, getattr(declared, "about", ""), getattr(module, "ALSO_MEANS", {}), faces)
        canon = face_canon(problem)
        strangers = [t.text for t in toks if canon(t.meaning or t.text) not in set(faces)]
        items = tuple(dict.fromkeys(t.meaning or t.text for t in toks))
        # a name the problem has no face of is a wrong member of the set, not an unreadable answer
        review = R._prose_review(reading) + ((("unknown_names", ", ".join(strangers)),) if strangers else ())
        return A.Names(reading.text, items), R.Taken(", ".join(items), 0, claims=reading.claims, review=review,
                                                     members_of=items)

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        return found or C.face_set(ans, list(value), face_canon(ctx.problem), ctx.problem.given.get("faces"))


# "any order will do", without accents (the text is compared in that form)
_ANY_ORDER = re.compile(r"thu tu nao cung (?:duoc|dung)|bat ky thu tu nao|theo thu tu nao cung|(?<!\w)tuy y(?!\w)"
                        r"|any order|either order|order does not matter|order doesn't matter")


@dataclass(frozen=True)
class AnyOrder:
    """An order answered as "any order is right"."""
    text: str


class OrderKind(AnswerKind):
    kind = Kind.ORDER
    names_kind = verdicts = True
    rule_decides = True              # sorted the wrong way or by the wrong key: the rule's credit (0), named
    expects = "expected an order of names, e.g. S1, S2, S3"

    def parse(self, text, value, problem):
        ans = A.names(text)
        names = {name_key(n): n for n in labels(problem, value if isinstance(value, list) else ())}
        known(text, ans.items, lambda x: name_key(x) in names, "unknown name in the order")
        return A.Names(ans.text, tuple(names[name_key(x)] for x in ans.items))

    def _take(self, reading, value, problem, declared):
        """The names in the order written ("B → A → C", "nền trước, sau đó S1 rồi S2"); the
        background is left out when the order does not hold it (it is drawn first anyway)."""
        expected = value if isinstance(value, list) else ()
        if _ANY_ORDER.search(R._accentless(reading.text.lower())) and not any(
                t.kind == R.NAME for c in reading.clauses if c.role in ("main", "working") for t in c.toks):
            # "thứ tự nào cũng được": every order, right when the problem accepts every one
            return AnyOrder(reading.text), R.Taken(reading.text, 0, claims=reading.claims,
                                                   review=R._prose_review(reading))
        names = {name_key(n): n for n in labels(problem, expected)}
        has_background = any(name_key(str(e)) == name_key(str(problem.given.get("background", "background")))
                             for e in expected)
        items = []
        for t in R.take_sequence(reading):
            if t.kind == R.VERDICT:           # the background, by a word
                if has_background:
                    items.append(str(problem.given.get("background", "background")))
                continue
            key = name_key(t.meaning or t.text)
            if key not in names:
                raise AnswerParseError(reading.text, t.start, f"unknown name in the order {t.text[:40]!r}")
            if names[key] == str(problem.given.get("background", "background")) and not has_background:
                continue
            items.append(names[key])
        if not items:
            raise AnswerParseError(reading.text, 0, self.expects)
        return A.Names(reading.text, tuple(items)), R.Taken(", ".join(items), 0, claims=reading.claims,
                                                            review=R._prose_review(reading))

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        if found:
            return found
        acceptable, must_precede = ctx.grader._order_rules(ctx)
        if isinstance(ans, AnyOrder):
            every = len(value) <= 6 and not must_precede and acceptable is not None and all(
                acceptable(list(p)) for p in itertools.permutations(value))
            return (1.0, "order_any", {}) if every or len(value) <= 1 else \
                (0.0, "order_items", {"expected": ", ".join(map(str, value))})
        return C.order(ans, list(value), acceptable, must_precede, ctx.cfg.order_credit, ctx.cfg.order_missing_credit)


_TABLE_REMARK = re.compile(r"\s*\((?=(?:[^()]|\([^()]*\))*?[^\W\d_]{2})(?:[^()]|\([^()]*\))*\)")
_ROW_LABEL = re.compile(r"[;\n]?\s*(?:dòng|hàng|row)?\s*y\s*=\s*-?\d+\s*:\s*", re.IGNORECASE)


class TableKind(AnswerKind):
    kind = Kind.TABLE
    shares = True

    def parse(self, text, value, problem):
        ans = A.table(text)
        names = {n.lower() for n in labels(problem, ())}
        for row in ans.rows:
            for cell in row:
                if cell.lower() not in names and cell.lower() not in INF_WORDS | _BACKGROUND_WORDS | EMPTY_CELLS:
                    if any(c.isalpha() and c not in "eπ" for c in cell):     # a word, not a number
                        raise AnswerParseError(text, max(0, text.find(cell)),
                                               "expected a table: rows of numbers or surface names")
                    try:
                        A.number(cell)
                    except AnswerParseError as err:
                        raise AnswerParseError(text, max(0, text.find(cell)) + err.offset, err.reason) from None
        return ans

    def take(self, text, value, problem, declared=None):
        """Rows as written, without their labels (``y=0:``) or a remark in brackets; a row of
        single digits run together (``1111``) read digit by digit; one row written as a list."""
        rows = [list(r) for r in value] if isinstance(value, (list, tuple)) else []
        cols = len(rows[0]) if rows and isinstance(rows[0], (list, tuple)) else 0
        t = _without_lead(_TABLE_REMARK.sub("", text), problem)
        t = _ROW_LABEL.sub(lambda m: "\n" if m.start() else "", t).strip()
        t = _empty_cells_marked(t, cols)
        ans = self.parse(t or text, value, problem)
        fixed = tuple(tuple(r[0]) if len(r) == 1 and r[0].isdigit() and len(r[0]) == cols > 1 else r for r in ans.rows)
        listed = [c.strip() for c in re.split(r"[;\n|]", t) if c.strip()]
        if len(rows) == 1 and len(fixed) != 1 and len(listed) == cols > 1:
            fixed = (tuple(listed),)          # one row written as a list: 5; 4,5; 4; 3,5
        said = [m.group().strip(" ()") for m in _TABLE_REMARK.finditer(text)]
        return A.Table(ans.text, fixed), (R.Taken(ans.text, 0, review=(("prose", " … ".join(said)[:80]),)) if said else None)

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        return found or C.table(ans, value, lambda a, e: cell_equal(a, e, ctx.cfg.tolerance))

    def expected(self, value, lang, problem):
        text = fmt.exact(value, lang)
        if lang == "vi" and problem.given.get("background", "background") == "background":
            text = re.sub(r"\bbackground\b", "nền", text)    # the default background's name, in Vietnamese
        return text


_TABLE_LEAD = re.compile(r"\s*([^\n:]*):[ \t]*")


def _without_lead(text: str, problem) -> str:
    """A table without its leading name (``Bộ đệm độ sâu:``, ``Đáp số:``): what comes before the
    first line's colon when it holds a word that is no cell (a surface, the background, max)."""
    m = _TABLE_LEAD.match(text)
    if not m:
        return text
    cells = {n.lower() for n in labels(problem, ())} | INF_WORDS | _BACKGROUND_WORDS | EMPTY_CELLS
    if any(w.lower() not in cells for w in re.findall(r"[^\W\d_]{2,}", m.group(1))):
        return text[m.end():]
    return text


def _empty_cells_marked(text: str, cols: int) -> str:
    """A cell left empty between separators (a spreadsheet's tabs ``5\t\tmax``, commas ``P,,Q``)
    written as "-", so that it keeps its place: a teacher reads it as a pixel nothing covers."""
    if not cols or not re.search(r"\t|,,|^,|,$", text, re.MULTILINE):
        return text
    rows = []
    for row in text.split("\n"):
        sep = "\t" if "\t" in row else ("," if "," in row and not re.search(r"\s", row.strip()) else None)
        cells = row.strip(" ").split(sep) if sep else None
        if cells is not None and len(cells) == cols and any(not c.strip() for c in cells):
            row = " ".join(c.strip() or "-" for c in cells)
        rows.append(row)
    return "\n".join(rows)


class StatusKind(AnswerKind):
    """A verdict: the meaning of the verdict words the topic declares (``WORDS``)."""
    kind = Kind.STATUS
    verdicts = True
    expects = "not a verdict: expected visible, hidden, edge-on or degenerate"

    def parse(self, text, value, problem):
        if R.too_deep(text):        # take() would hand it back to parse(): refuse it here
            raise AnswerParseError(text, 0, self.expects)
        return self.take(text, value, problem)[0]

    def _take(self, reading, value, problem, declared):
        module = topic_module(problem.topic) if problem is not None else None
        also = getattr(module, "ALSO_MEANS", {})
        try:
            meaning, tok, review = R.take_verdict(reading, also)
        except R.NoCandidate:
            # "có", "no", "✗" as the whole answer: the yes or no the topic declares (ANSWER_ALONE)
            said = A.word(reading.text).strip(" .!")
            meaning = next((m for m, words in getattr(module, "ANSWER_ALONE", {}).items() if said in words), None)
            if meaning is None:
                raise
            return meaning, R.Taken(reading.text, 0, review=(("yes_no", f"{said} → {meaning_word(module, meaning)}"),))
        return meaning, R.Taken(tok.text, tok.start, claims=reading.claims, review=review)

    def compare(self, ans, value, ctx):
        also = getattr(topic_module(ctx.problem.topic), "ALSO_MEANS", {}) if ctx.problem is not None else {}
        ok = ans == value or ans in also.get(value, ())
        return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})


_ORDINALS = {"nhất": 1, "nhat": 1, "một": 1, "hai": 2, "ba": 3, "tư": 4, "bốn": 4, "năm": 5, "first": 1, "second": 2,
             "third": 3, "fourth": 4, "fifth": 5}
_ORDINAL = re.compile(r"(?:thứ|thu)\s+(\w+)|(?<!\w)(first|second|third|fourth|fifth)(?!\w)", re.IGNORECASE)


def _ordinal(text: str, problem) -> str | None:
    """The surface an ordinal names (``mặt phẳng thứ hai``, ``the second plane``, ``mặt thứ 2``):
    the problem's surfaces in the order it gives them; None when no single ordinal is written."""
    found = _ORDINAL.findall(text)
    if len(found) != 1:
        return None
    word = (found[0][0] or found[0][1]).lower()
    k = int(word) if word.isdigit() else _ORDINALS.get(word)
    gv = problem.given if problem is not None else {}
    listed = next((list(gv[key]) for key in ("surfaces", "planes", "polygons") if isinstance(gv.get(key), dict)), [])
    return listed[k - 1] if k and 0 < k <= len(listed) else None


_BACKGROUND_WORDS = {"background", "nền", "phông nền", "màu nền", "nền ảnh", "nen", "phong nen", "mau nen", "nen anh"}


def meaning_word(module, meaning: str) -> str:
    """The first word the topic declares for a verdict (nhìn thấy, khuất), as the review shows it."""
    words = getattr(module, "WORDS", {}).get(meaning, ())
    return next((w for w in words if not w.isascii()), meaning)


class LabelKind(AnswerKind):
    kind = Kind.LABEL
    names_kind = verdicts = True
    expects = "expected a surface name"

    def _take(self, reading, value, problem, declared):
        """One surface; a word for the background, "none" or "not covered" is the background."""
        names = {name_key(n): n.lower() for n in labels(problem, (value,) if isinstance(value, str) else ())}
        try:
            tok, review = R.take_one_name(reading)
        except R.NoCandidate:
            nth = _ordinal(reading.text, problem)        # "mặt phẳng thứ hai": the problem's second surface
            if nth is None:
                raise
            return nth.lower(), R.Taken(reading.text, 0, review=(("ordinal", f"{reading.text.strip()} → {nth}"),))
        if tok.kind == R.VERDICT:
            if "background" not in names and name_key(str(problem.given.get("background", ""))) not in names:
                raise AnswerParseError(reading.text, tok.start, self.expects)
            return "background", R.Taken(tok.text, tok.start, claims=reading.claims, review=review)
        key = name_key(tok.meaning or tok.text)
        if key not in names:
            raise AnswerParseError(reading.text, tok.start, f"unknown surface {tok.text[:40]!r}")
        return names[key], R.Taken(tok.text, tok.start, claims=reading.claims, review=review)

    def parse(self, text, value, problem):
        names = {name_key(n): n.lower() for n in labels(problem, (value,) if isinstance(value, str) else ())}
        if A.word(text).rstrip(".") in _BACKGROUND_WORDS and "background" in names:
            return "background"         # the default background, in either language
        named = A.names(text).items     # "mặt P2", "face P_2", "P2."
        if len(named) != 1 or name_key(named[0]) not in names:
            raise AnswerParseError(text, 0, f"unknown surface {text.strip()[:40]!r}")
        return names[name_key(named[0])]

    def expected(self, value, lang, problem):
        if value == "background" and lang == "vi":
            return "nền"
        return super().expected(value, lang, problem)

    def compare(self, ans, value, ctx):
        if isinstance(value, Undefined):
            return 0.0, "undefined_expected", {}
        ok = ans == str(value).lower()
        return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})


class RecordKind(AnswerKind):
    """Shown in the worked solution (tests, splits), not graded and not counted."""
    kind = Kind.RECORD

    def expected(self, value, lang, problem):
        return ""   # the worked solution shows the record, in the reader's language

    def parse(self, text, value, problem):
        return None

    def take(self, text, value, problem, declared=None):
        return None, None

    def compare(self, ans, value, ctx):
        return 0.0, "not_graded", {}


KINDS: dict[Kind, AnswerKind] = {k.kind: k for k in (
    NumberKind(), AngleKind(), VectorKind(), NormalKind(), PlaneKind(), FacesKind(), OrderKind(),
    TableKind(), StatusKind(), LabelKind(), RecordKind())}


@lru_cache(maxsize=65536)
def _declared(topic: str, part: str):
    return find_part(getattr(topic_module(topic), "ANSWER_PARTS", ()), part)


def kind_of(problem, part: str) -> tuple[AnswerKind, object]:
    """The answer kind the problem's topic declares for ``part`` (and the declaration)."""
    declared = _declared(problem.topic, part)
    return (KINDS[declared.kind] if declared else KINDS[Kind.NUMBER]), declared


# --- names of the problem ------------------------------------------------------------------

def name_key(name: str) -> str:
    """P2, p2 and P_2 are one name (and P.1, P_1 one piece)."""
    return name.lower().replace("_", "").replace(".", "")


def labels(problem, extra) -> set[str]:
    """Every name an answer may use: faces, surfaces, polygons and pieces, the background."""
    gv = problem.given
    names = set(extra) | {str(gv.get("background", "background"))}
    for key in ("faces", "surfaces", "planes", "polygons"):
        if isinstance(gv.get(key), dict):
            names |= set(gv[key])
    return names


def _compared(reading, taken: tuple) -> tuple:
    """(answer, what was read) with the comparisons of bare numbers the text holds (``vì 2 > 3``)."""
    ans, work = taken
    found = tuple(R.comparisons(reading)) if any(t.kind == R.REL for c in reading.clauses for t in c.toks) else ()
    if found and work is not None:
        work = replace(work, comparisons=found)
    return ans, work


def _at(text: str, offset: int, parse):
    """``parse()``, its error placed at ``offset`` in the whole text."""
    try:
        return parse()
    except AnswerParseError as err:
        raise AnswerParseError(text, offset + err.offset, err.reason) from None


def _same_reading(a, b) -> bool:
    """Two candidates of one clause that say the same (2,1 and 2,10)."""
    if isinstance(a, A.Number) and isinstance(b, A.Number):
        return abs(a.value - b.value) <= 1e-9 * max(1.0, abs(b.value))
    if isinstance(a, A.Vector) and isinstance(b, A.Vector):
        return len(a.components) == len(b.components) and all(
            abs(x.value - y.value) <= 1e-9 * max(1.0, abs(y.value)) for x, y in zip(a.components, b.components))
    return a == b


def known(text: str, items, ok, reason_text: str) -> None:
    for x in items:
        if not ok(x):
            raise AnswerParseError(text, max(0, text.find(x)), f"{reason_text} {x[:40]!r}")


def face_canon(problem):
    """A face named by any rotation or reversal of its vertices is the same face."""
    faces = problem.given.get("faces") or {}
    points = problem.given.get("points") or {}
    by_key = {}
    for name, verts in faces.items():
        by_key[name.upper()] = name
        by_key[_cyclic_key([v.upper() for v in verts])] = name
    upper_points = {k.upper(): k for k in points}
    longest = max((sum(map(len, verts)) for verts in faces.values()), default=0)

    def canon(token: str) -> str:
        t = token.upper()
        if t in by_key:
            return by_key[t]
        if sum(c not in " ,-" for c in t) > longest:
            return token        # longer than every face: no rotation can match (and none is tried)
        try:
            verts = split_names(t, upper_points, "", "")
        except Exception:   # noqa: BLE001 - not a vertex list: the name as written
            return token
        return by_key.get(_cyclic_key(verts), token)
    return canon


def _cyclic_key(verts: list[str]) -> tuple:
    if not verts:
        return ()       # no vertex read ("-" between names): no face
    rots = [tuple(verts[i:] + verts[:i]) for i in range(len(verts))]
    rev = list(reversed(verts))
    rots += [tuple(rev[i:] + rev[:i]) for i in range(len(rev))]
    return min(rots)


INF_WORDS = {"max", "inf", "∞", "+inf", "+∞", "infinity", "vô cùng"}
# a cell of a depth or frame table marked empty: no surface covers the pixel (max, the background)
EMPTY_CELLS = {"-", "—", "–", "−", "x", "×", "_", "∅", "."}


def cell_equal(a: str, e, tol: C.Tolerance) -> bool:
    a_l = a.lower()
    if a_l in EMPTY_CELLS and not (isinstance(e, str) and a_l == e.lower()):
        return isinstance(e, str) and (e == "background" or e.lower() in INF_WORDS)
    if isinstance(e, str):
        if e == "background" and a_l in _BACKGROUND_WORDS:
            return True
        if e.lower() in INF_WORDS:
            return a_l in INF_WORDS
        return a_l == e.lower()
    try:
        n = A.number(a)
    except AnswerParseError:
        return False
    return isinstance(n, A.Number) and C.close(n.value, float(e), tol)
