"""Reading an answer as a teacher does: past the working, to the value the student concluded.

This was a list of cuts (after the last ⇒, before the first "vì", a trailing bracket holding a
comparison); it is now a view of :mod:`solver.grading.reader`, which tokenises the answer,
splits it into clauses with roles and lets each answer kind take its candidate. ``read``
stays for tools that want the value of a chain without a problem (no names, no symbols).
"""

from __future__ import annotations

from dataclasses import dataclass

from . import reader as R


@dataclass(frozen=True)
class Working:
    answer: str                       # the part to grade, as written
    offset: int                       # where ``answer`` starts in the text as typed
    members: tuple[tuple[str, int], ...] = ()   # the other members of its chain, with offsets
    names: tuple[str, ...] = ()       # the leading symbols written


def read(text: str, chain: bool = True) -> Working:
    """The candidate value in ``text`` (``chain``: a value part; otherwise the text with its
    remarks and connecting words left out is the answer)."""
    reading = R.read(text, None, names_kind=not chain)
    try:
        taken = R.take_value(reading, None, seps=True)
    except R.NoCandidate:
        lead = len(text) - len(text.lstrip())
        return Working(text.strip(), lead)
    # offsets count in the text as the reader normalised it ("k nên" is "không nên"): kept inside the text typed
    return Working(taken.answer, min(taken.offset, len(text)), taken.members, taken.names)
