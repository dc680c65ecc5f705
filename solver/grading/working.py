"""Reading an answer as a teacher does: past the working, to the value the student concluded.

Students write ``I = 9·0,25·0,9349 = 2,1036``, ``cos θ < 0 nên I = Ia·ka = 0,2``,
``|N| = √3 ⇒ n = (0,577; 0,577; 0,577)``, ``khuất (V·N = −6 < 0)``. The answer is the final
member of the last chain (after ``=``, ``≈`` or ``⇒``); a leading name (``N =``) and the
connecting words (vì, nên, do, suy ra, lấy, so, hence) are not the answer; a short
justification after it (in parentheses, or after "vì" / "because") is not either. The
other members of the last chain are kept, so that those that can be evaluated are checked
against the answer. Nothing here evaluates text: this only cuts it (offsets kept).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache


@dataclass(frozen=True)
class Working:
    answer: str                       # the part to grade, as written
    offset: int                       # where ``answer`` starts in the text as typed
    members: tuple[tuple[str, int], ...] = ()   # the other members of the last chain, with offsets
    names: tuple[str, ...] = ()       # the leading names written (``cos θ`` in ``cos θ = 0,93``)


# Words that lead to the conclusion: the answer comes after the last of them.
_THEN = r"⇒|=>|⟹|\bnên\b|\bsuy ra\b|\bdo đó\b|\bvì vậy\b|\bvậy\b|\bhence\b|\bthus\b|\btherefore\b|\bso\b"
# Words that give a reason: the answer comes before the first of them.
_BECAUSE = r"\bvì\b|\bbởi vì\b|\bdo\b|\bbecause\b|\bsince\b|\bas\b"
# Words before the answer that are not it.
_LEAD = re.compile(r"^\s*(?:(?:lấy|ta có|ta được|kết quả|đáp số|đáp án|answer|take|we get|result|là|is)\b\s*:?\s*)+",
                   re.IGNORECASE)
_THEN_RE = re.compile(_THEN, re.IGNORECASE)
_BECAUSE_RE = re.compile(_BECAUSE, re.IGNORECASE)
_CHAIN_SEP = re.compile(r"(?<![<>!≤≥=])(?:=|≈|≅|≃)(?!=)")
_COMPARISON = re.compile(r"[<>≤≥]|(?<![<>!=])=(?!=)")


def _outside_brackets(text: str, start: int, end: int) -> bool:
    depth = 0
    for ch in text[:start]:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
    return depth == 0


def _cut_after_last(text: str, base: int, pattern: re.Pattern) -> tuple[str, int]:
    found = [m for m in pattern.finditer(text) if _outside_brackets(text, m.start(), m.end())]
    if not found:
        return text, base
    m = found[-1]
    return text[m.end():], base + m.end()


def _cut_before_first(text: str, pattern: re.Pattern) -> str:
    for m in pattern.finditer(text):
        if m.start() > 0 and text[:m.start()].strip() and _outside_brackets(text, m.start(), m.end()):
            return text[:m.start()]
    return text


def _strip_justification(text: str) -> str:
    """``khuất (V·N = −6 < 0)``, ``Q, P (z tb 4 > 3,5)``: a trailing group holding a comparison."""
    t = text.rstrip()
    if not t.endswith(")"):
        return text
    depth = 0
    for i in range(len(t) - 1, -1, -1):
        depth += {")": 1, "(": -1}.get(t[i], 0)
        if depth == 0:
            inner, before = t[i + 1:-1], t[:i]
            if before.strip() and (re.search(r"[<>≤≥]", inner) or _BECAUSE_RE.search(inner)):
                return before
            return text
    return text


def _lead(text: str, base: int) -> tuple[str, int]:
    m = _LEAD.match(text)
    return (text[m.end():], base + m.end()) if m else (text, base)


def _trimmed(text: str, base: int) -> tuple[str, int]:
    lead = len(text) - len(text.lstrip())
    return text.strip(), base + lead


@lru_cache(maxsize=65536)
def read(text: str, chain: bool = True) -> Working:
    """The answer in ``text``; ``chain``: a value part, whose working is an ``=`` chain
    (names, orders and verdicts only lose their justification and connecting words)."""
    t, base = text, 0
    t, base = _cut_after_last(t, base, _THEN_RE)
    t = _cut_before_first(t, _BECAUSE_RE)
    t = _strip_justification(t)
    t, base = _lead(t, base)
    if not chain:
        if _COMPARISON.search(t) and not t.strip().startswith(("(", "[", "{")):
            # "-6 < 0 khuất" is rare; "V·N = −6 < 0" alone has no verdict: keep it, it will be refused
            pass
        t, base = _trimmed(t, base)
        return Working(t, base)
    cuts = [m for m in _CHAIN_SEP.finditer(t) if _outside_brackets(t, m.start(), m.end())]
    if not cuts:
        t, base = _trimmed(t, base)
        return Working(t, base)
    pieces, start = [], 0
    for m in cuts:
        pieces.append((t[start:m.start()], base + start))
        start = m.end()
    pieces.append((t[start:], base + start))
    answer, at = _trimmed(*pieces[-1])
    members = tuple(_trimmed(p, o) for p, o in pieces[:-1] if p.strip())
    names = tuple(p for p, _ in members if _looks_like_name(p))
    return Working(answer, at, tuple(m for m in members if not _looks_like_name(m[0])), names)


_NAME = re.compile(r"^[|]?[A-Za-zΑ-ωθ][\w'·. ]{0,12}[|]?(?:\.\d+)?$")


def _looks_like_name(text: str) -> bool:
    """``I``, ``cos θ``, ``N_M``, ``|N|``, ``V·N``, ``I4``: a symbol, not a value (no digit first,
    no operator other than · between letters)."""
    t = text.strip()
    return bool(_NAME.match(t)) and not re.search(r"\d\s*[·*/+\-−]|[+\-−*/]", t)
