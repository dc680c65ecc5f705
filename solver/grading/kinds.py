"""One small class per answer kind (solver.parts.Kind): how an answer is read (``parse``),
compared with the solver's value (``compare``) and explained (``feedback``).

A topic declares the kind of each of its parts (``ANSWER_PARTS`` in its module); the grader
looks the kind up here and never names a topic's part. What a kind needs from a topic beyond
the value (the faces' names, which orders paint the picture right) comes from the topic's
own functions, asked by name through :class:`Context`.
"""

from __future__ import annotations

import math
import re
from abc import ABC, abstractmethod
from dataclasses import dataclass
from functools import lru_cache

from ..derivation import Undefined
from ..errors import AnswerParseError
from ..parts import Kind, find_part
from ..problem import split_names
from ..topics import topic_module
from ..report import format as fmt
from . import answers as A
from . import compare as C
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

    @abstractmethod
    def parse(self, text: str, value, problem):
        """The answer read from the student's text (AnswerParseError: invalid)."""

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


class AngleKind(NumberKind):
    kind, angle = Kind.ANGLE, True

    def comparable(self, ans):
        return C.in_degrees(ans) if isinstance(ans, A.Number) else ans


# Undefined codes of a normal that does not exist because its cross product is the zero vector
ZERO_CROSS_PRODUCT = {"collinear_face"}


class VectorKind(AnswerKind):
    kind, chain = Kind.VECTOR, True
    direction: bool | str = False     # True: any positive multiple; "any_multiple": any nonzero one
    default_dims = 3

    def parse(self, text, value, problem):
        return A.vector(text, len(value) if isinstance(value, tuple) else self.default_dims)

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


class FacesKind(AnswerKind):
    kind = Kind.FACES
    shares = True

    def parse(self, text, value, problem):
        ans = A.names(text)
        canon, faces = face_canon(problem), set(problem.given.get("faces") or ())
        known(text, ans.items, lambda x: canon(x) in faces, "unknown face")
        return ans

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        return found or C.face_set(ans, list(value), face_canon(ctx.problem), ctx.problem.given.get("faces"))


class OrderKind(AnswerKind):
    kind = Kind.ORDER
    rule_decides = True              # sorted the wrong way or by the wrong key: the rule's credit (0), named

    def parse(self, text, value, problem):
        ans = A.names(text)
        names = {name_key(n): n for n in labels(problem, value if isinstance(value, list) else ())}
        known(text, ans.items, lambda x: name_key(x) in names, "unknown name in the order")
        return A.Names(ans.text, tuple(names[name_key(x)] for x in ans.items))

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        if found:
            return found
        acceptable, must_precede = ctx.grader._order_rules(ctx)
        return C.order(ans, list(value), acceptable, must_precede, ctx.cfg.order_credit, ctx.cfg.order_missing_credit)


class TableKind(AnswerKind):
    kind = Kind.TABLE
    shares = True

    def parse(self, text, value, problem):
        ans = A.table(text)
        names = {n.lower() for n in labels(problem, ())}
        for row in ans.rows:
            for cell in row:
                if cell.lower() not in names and cell.lower() not in INF_WORDS and cell.lower() not in _BACKGROUND_WORDS:
                    try:
                        A.number(cell)
                    except AnswerParseError as err:
                        raise AnswerParseError(text, max(0, text.find(cell)) + err.offset, err.reason) from None
        return ans

    def compare(self, ans, value, ctx):
        found = self.undefined(ans, value)
        return found or C.table(ans, value, lambda a, e: cell_equal(a, e, ctx.cfg.tolerance))

    def expected(self, value, lang, problem):
        text = fmt.exact(value, lang)
        if lang == "vi" and problem.given.get("background", "background") == "background":
            text = re.sub(r"\bbackground\b", "nền", text)    # the default background's name, in Vietnamese
        return text


_VISIBLE_WORDS = {"visible", "nhìn thấy", "thấy", "nhin thay", "thay", "seen", "front", "thấy được", "nhìn thấy được",
                  "mặt trước", "front face", "is visible", "được nhìn thấy", "hiện", "hiển thị"}
STATUS_WORDS = {
    "visible": _VISIBLE_WORDS,
    "hidden": {"hidden", "khuất", "bị khuất", "khuat", "bi khuat", "invisible", "không thấy", "back", "bị che",
               "bị che khuất", "che khuất", "không nhìn thấy", "không thấy được", "mặt sau", "back face", "back-face",
               "is hidden", "culled", "bị loại", "ẩn", "bị ẩn"},
    # by the slides' V·N ≥ 0 a face seen edge-on is visible: "visible" is right for it
    "edge_on": {"edge_on", "edge-on", "edge on", "theo cạnh", "nhìn theo cạnh", "nhìn thấy theo cạnh",
                "song song với hướng nhìn", "song song hướng nhìn", "song song với tia nhìn", "song song tia nhìn", "nhìn đúng theo cạnh", "parallel to the view",
                "seen edge-on", "v·n = 0", "v.n = 0"} | _VISIBLE_WORDS,
    "degenerate": {"degenerate", "suy biến", "suy bien"},
}


class StatusKind(AnswerKind):
    kind = Kind.STATUS

    def parse(self, text, value, problem):
        word = A.word(text).rstrip(".!")
        if not any(word in words for words in STATUS_WORDS.values()):
            raise AnswerParseError(text, 0, "not a verdict: expected visible, hidden, edge-on or degenerate")
        return word

    def compare(self, ans, value, ctx):
        ok = ans in STATUS_WORDS.get(value, {value})
        return (1.0, "correct", {}) if ok else (0.0, "label_wrong", {})


_BACKGROUND_WORDS = {"background", "nền", "phông nền", "màu nền", "nền ảnh"}


class LabelKind(AnswerKind):
    kind = Kind.LABEL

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


def cell_equal(a: str, e, tol: C.Tolerance) -> bool:
    a_l = a.lower()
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
