"""What a topic declares about its answer parts, for every consumer (grader, reports).

Neutral ground between ``solver/topics`` and ``solver/grading``: a topic says which kind of
answer each of its parts takes and which other readings of the lecture a grader accepts;
the grader reads these declarations and never names a topic's part itself.
"""

from __future__ import annotations

import re

from dataclasses import dataclass, field
from enum import Enum
from fnmatch import fnmatchcase


@dataclass(frozen=True)
class Reading:
    """Another reading of the lecture, equally right unless the problem fixes the convention.

    ``conventions`` are the overrides that give it (a re-run of the solver computes what it
    accepts); ``vi`` / ``en`` say what it means, for the feedback of an answer it explains."""
    conventions: dict = field(default_factory=dict)
    vi: str = ""
    en: str = ""
    parts: tuple = ("*",)          # the parts it concerns (shell patterns: "faces.*.status")

    def concerns(self, part: str) -> bool:
        return any(fnmatchcase(part, p) for p in self.parts)

    def applies_to(self, problem) -> bool:
        """Not when the problem file sets any of these conventions itself."""
        fixed = problem.raw.get("conventions", {}) if isinstance(problem.raw, dict) else {}
        fixed = fixed if isinstance(fixed, dict) else {}
        return not any(k in fixed for k in self.conventions) and \
            any(problem.conventions.get(k) != v for k, v in self.conventions.items())


class Kind(Enum):
    """How an answer to a part is read and compared (one grading class per kind)."""
    NUMBER = "number"
    ANGLE = "angle"            # a number in degrees; a trailing ° is read as written
    VECTOR = "vector"
    NORMAL = "normal"          # a vector up to a positive multiple
    PLANE = "plane"            # (A, B, C, D) up to a nonzero multiple
    FACES = "faces"            # a set of face names
    ORDER = "order"            # a sequence of names
    TABLE = "table"            # rows by y of numbers or names
    STATUS = "status"          # a verdict word: visible, hidden, edge-on, degenerate
    LABEL = "label"            # one name (the surface seen at a pixel)
    RECORD = "record"          # shown in the worked solution, not graded


@dataclass(frozen=True)
class Part:
    """One answer part of a topic: ``pattern`` matches the part's path (``*`` one segment),
    ``vi`` / ``en`` name it with the lecture's symbols (``{0}`` the first ``*`` …)."""
    pattern: str
    kind: Kind
    vi: str
    en: str
    range: tuple | None = None       # (low, high) outside which a value is impossible (None: open end)
    painting: bool = False           # an order that paints a picture: a wrong one draws it wrong
    symbols: tuple = ()              # what students write before "=" for it (N, cos θ, I₄ …)
    about: str = ""                  # a set of faces: the verdict it lists (a meaning of the topic's WORDS)

    def written_as(self, name: str) -> bool:
        return symbol_key(name) in {symbol_key(s) for s in self.symbols}

    def match(self, part: str) -> tuple[str, ...] | None:
        """The names the ``*`` stand for, or None. A name may hold dots (a face "x=1.5", a
        pixel "0.25,3"): the fixed words before and after the stars are matched first, and the
        last star takes what remains between them."""
        want, got = self.pattern.split("."), part.split(".")
        stars = [i for i, w in enumerate(want) if w == "*"]
        if not stars:
            return () if want == got else None
        lead, tail = want[:stars[0]], want[stars[-1] + 1:]
        if len(got) < len(want) or got[:len(lead)] != lead or (tail and got[-len(tail):] != tail):
            return None
        middle = got[len(lead):len(got) - len(tail)]
        inner = want[stars[0]:stars[-1] + 1]
        fields, k = [], 0
        for i, w in enumerate(inner):
            if i == len(inner) - 1:
                fields.append(".".join(middle[k:]))
            elif w == "*":
                fields.append(middle[k])
                k += 1
            elif middle[k] != w:
                return None
            else:
                k += 1
        return tuple(fields)

    def name(self, part: str, lang: str) -> str:
        fields = (_pair_shown(f, lang) for f in self.match(part) or ())
        return (self.vi if lang == "vi" else self.en).format(*fields)


_PAIR = re.compile(r"^(-?\d+(?:\.\d+)?),(-?\d+(?:\.\d+)?)$")


def _pair_shown(field: str, lang: str) -> str:
    """A pixel key ``1,3`` written as the language writes a pair: "1; 3" in Vietnamese (whose
    comma is the decimal separator: "(1,3)" reads as 1.3, and 0.25 is "0,25"), "1, 3" in English."""
    m = _PAIR.match(field)
    if not m:
        return field
    parts = [c.replace("-", "−") for c in m.groups()]
    if lang == "vi":
        return "; ".join(c.replace(".", ",") for c in parts)
    return ", ".join(parts)


# A topic may also declare ``WORDS``: {meaning: phrases}, the words (vi and en) that say a
# verdict ("visible": "nhìn thấy", "thấy được" …), that a quantity does not exist
# ("undefined": "không phủ tới" …) or name the background; the grader's reader reads them
# as tokens of that meaning. A new topic adds words there, never code in the reader.


def symbol_key(name: str) -> str:
    """I₄ and I4, cos θ and cosθ, a·b and a.b are one symbol (N and n are not)."""
    t = name.translate(str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789"))
    return "".join(t.replace("*", "·").replace(".", "·").split()).replace("_", "")


def find_part(table, part: str) -> Part | None:
    """The first declaration in a topic's table that matches ``part``."""
    for p in table:
        if p.match(part) is not None:
            return p
    return None
