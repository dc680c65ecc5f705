"""Seeded exam variants: the same problem with perturbed numbers, deterministic per seed.

Variant ``ID@S`` is built from ``random.Random("ID@S")``: integers move by up to ±2 and
decimals by up to ±2 units in their last written place; number strings (``"sqrt(2)"``)
and names are kept. What moves depends on the topic: the keys of ``PERTURBED``, or for the
depth buffer and depth sort a mover of :mod:`solver.grading.variant_topics` (plane
coefficients, pixels, depths moved so that every polygon stays planar); a normal given as a
unit vector is kept (its steps stay short). A candidate is kept
only if its exact solution has no undefined answer, no degenerate or edge-on face, no zero
answer and no warning the original did not have, and the topic's check of the same structure
passes (back faces: as many visible; depth buffer: the same coverage of each probed pixel, the
same ties; depth sort: the same tests deciding each pair); otherwise the next candidate of the
same generator is tried (so the result depends only on ID and S). The title quotes the
variant's own numbers (:mod:`solver.grading.variant_titles`) and the file is compact TOML
(:mod:`solver.grading.variant_toml`). A grading CSV may name ``ID@S`` as its problem: it is
rebuilt from here.
"""

from __future__ import annotations

import hashlib
import random
import re
from fractions import Fraction

import sympy as sp

from ..derivation import Undefined
from ..errors import SolverError
from ..problem import Problem, parse_problem, read_toml
from ..solve import solve
from . import variant_toml
from .variant_titles import generated_title, variant_title
from .variant_topics import CHECKS, MOVERS, PART_NAMES, last_place, tries as tries_for

MAX_TRIES = 60


class NoVariants(SolverError):
    """The problem has no variant for any seed (its topic makes none, or none of its numbers can
    move): a consumer (the Moodle bank, an exam) says so once and does not try other seeds."""


# The [given] keys perturbed per topic: numbers whose change keeps the figure valid
# (a pyramid's vertices moved one by one would no longer have planar faces).
PERTURBED = {
    "vectors": ("a", "b"),
    "backface": ("eye", "view_direction"),
    "lambert": ("points", "kd", "lights", "ambient", "at", "normal"),
    "gouraud": ("intensities", "point", "points", "kd", "lights", "ambient", "normals"),
    "phong": ("normals", "kd", "lights", "ambient", "point", "ratios", "specular"),
}
# The depth buffer and depth sort: a moved vertex could break a polygon's planarity and a moved
# pixel leave the raster, so their movers (variant_topics.MOVERS) say what moves and how.
# A seed is at most 18 digits: a name with a longer one is no variant (an unknown problem), never a
# number Python refuses to read (int() of over 4300 digits raises) or a search no exam made.
MAX_SEED_DIGITS = 18
MAX_SEED = 10**MAX_SEED_DIGITS - 1
_VARIANT = re.compile(r"^(?P<id>.+)@(?P<seed>\d{1,%d})$" % MAX_SEED_DIGITS)


def split_variant_id(name: str) -> tuple[str, int] | None:
    m = _VARIANT.match(name)
    return (m["id"], int(m["seed"])) if m else None


def _keeps_kind(old, new) -> bool:
    """A coefficient stays in [0, 1] and an intensity stays positive: same sign, same range."""
    if (old > 0) != (new > 0) or (old < 0) != (new < 0):
        return False
    return not (0 <= old <= 1) or 0 <= new <= 1


def _perturb(value, rng: random.Random):
    if isinstance(value, bool):
        return value
    if isinstance(value, int):
        new = value + rng.randint(-2, 2)
        return new if _keeps_kind(value, new) else value
    if isinstance(value, sp.Rational):
        new = value + last_place(value) * rng.randint(-2, 2)
        return new if _keeps_kind(value, new) else value
    if isinstance(value, list):
        return [_perturb(v, rng) for v in value]
    if isinstance(value, dict):
        return {k: _perturb(v, rng) for k, v in value.items()}
    return value


def _plain(value):
    """TOML-writable data: exact rationals as decimals when they terminate, else "p/q"."""
    if isinstance(value, sp.Integer):
        return int(value)
    if isinstance(value, sp.Rational):
        f = Fraction(int(value.p), int(value.q))
        d = f.denominator
        while d % 2 == 0:
            d //= 2
        while d % 5 == 0:
            d //= 5
        return float(f) if d == 1 and abs(f.numerator) < 2 ** 53 else f"{f.numerator}/{f.denominator}"
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def _profile(sol) -> tuple[set, ...]:
    """What makes a solution special: its warnings, its steps' notes, its zero, undefined
    and degenerate or edge-on answers (parts named as the topic compares them: a depth-buffer
    pixel by its place in the list, since a variant probes other pixels)."""
    name = PART_NAMES.get(sol.problem.topic, lambda s: (lambda part: part))(sol)
    zeros = {name(p) for p, v in sol.answers.items() if hasattr(v, "is_zero") and v.is_zero}
    odd = {name(p) for p, v in sol.answers.items()
           if isinstance(v, Undefined) or v in ("degenerate", "edge_on")}
    return ({c for c, _ in sol.warnings}, {s.note for s in sol.steps if s.note}, zeros, odd)


def _acceptable(problem: Problem, original) -> bool:
    """Nothing special (an undefined answer, a degenerate or edge-on face, a clamped light,
    a warning, a zero answer) that the original problem does not have too: a problem built
    around a point outside its polygon keeps that point outside, and no other. Then the
    topic's own check: the same structure as the original's solution."""
    try:
        sol = solve(problem)
    except SolverError:
        return False
    if not all(new <= old for new, old in zip(_profile(sol), _profile(original))):
        return False
    same = CHECKS.get(problem.topic)
    return same is None or same(original, sol)


def _moved_given(problem: Problem, rng: random.Random) -> dict:
    given = problem.raw["given"]
    if problem.topic in MOVERS:
        return MOVERS[problem.topic](problem, given, rng)
    keys = PERTURBED.get(problem.topic, ())
    return {k: ((_perturb_normals if k in _NORMALS else _perturb)(v, rng) if k in keys else v)
            for k, v in given.items()}


# Normals a problem gives as unit vectors stay as they are (moved, (0,6; 0; 0,8) would become a
# vector of length ≠ 1, and every later step a long radical: the exercise no longer the same);
# any other normal moves like every other number.
_NORMALS = ("normals", "normal")


def _is_unit(v) -> bool:
    """A vector of exact numbers (ints, rationals as the file is read) of length 1."""
    if not (isinstance(v, list) and 2 <= len(v) <= 3):
        return False
    if not all(isinstance(c, (int, sp.Rational)) and not isinstance(c, bool) for c in v):
        return False
    return sum(sp.Rational(c) ** 2 for c in v) == 1


def _perturb_normals(value, rng: random.Random):
    if _is_unit(value):
        return value
    if isinstance(value, dict):
        return {k: _perturb_normals(v, rng) for k, v in value.items()}
    return _perturb(value, rng)


def _can_vary(problem: Problem) -> None:
    if not PERTURBED.get(problem.topic) and problem.topic not in MOVERS:
        raise NoVariants(f"{problem.id}: variants are not made for topic {problem.topic}")


def _tries(problem: Problem, seed: int):
    """The generator of variant ``ID@seed``: each try's moved [given], in order, or None where
    nothing moved. The search and the check of a variant file (:func:`is_variant_text`) walk
    the same tries: one random sequence per ID and seed."""
    rng = random.Random(f"{problem.id}@{seed}")
    unmoved = _plain(problem.raw["given"])
    for _ in range(tries_for(problem, MAX_TRIES)):
        given = _moved_given(problem, rng)
        yield None if _plain(given) == unmoved else given      # nothing moved: not a variant


def _candidate(problem: Problem, seed: int, given: dict) -> tuple[dict, str]:
    """A try's raw data and TOML text."""
    raw = dict(problem.raw)
    raw["given"] = given
    raw["id"] = f"{problem.id}@{seed}"
    raw["title"] = variant_title(problem, given)
    raw["source"] = f"variant {seed} of {problem.id}"
    raw.pop("statement", None)      # its numbers are the original's: the variant's is generated
    return raw, variant_toml.dumps(_plain(raw))


def variant_text(problem: Problem, seed: int, original=None, judged: dict | None = None) -> str:
    """The TOML text of variant ``problem.id@seed`` (deterministic). ``original``: the problem's
    exact solution when the caller has it (an exam searches many seeds of one problem).
    ``judged``: the caller's record of the tries of this problem already judged (one dict per
    problem): seeds of a problem with few variants move its numbers alike, and what a try's
    numbers give does not depend on its seed, so a try met again is not solved again."""
    _can_vary(problem)
    original = original if original is not None else solve(problem)
    moved = False
    for given in _tries(problem, seed):
        if given is None:
            continue
        moved = True
        key = repr(_plain(given)) if judged is not None else None
        verdict = judged.get(key) if judged is not None else None
        if verdict is None:
            verdict, text = _judge(problem, seed, given, original)
            if judged is not None:
                judged[key] = verdict
        elif verdict != "no":
            text = _text_for(problem, seed, given, verdict)
        if verdict != "no":
            return _signed(problem, seed, text)
    if not moved:
        raise NoVariants(f"{problem.id}: no number of it can move (number strings such as sqrt(2) or 1e-20 "
                          f"are kept, and values in [0, 1] stay there): it has no variants")
    raise SolverError(f"{problem.id}: no variant of the same kind found for seed {seed} in "
                      f"{tries_for(problem, MAX_TRIES)} tries")


def _judge(problem: Problem, seed: int, given: dict, original) -> tuple[str, str]:
    """What a try gives: "no" (it does not parse, or is not of the original's kind), "kept" (its
    text with the title quoting its numbers) or "generated" (a title generated from its data:
    it lost a special case of the original); and that text."""
    raw, text = _candidate(problem, seed, given)
    try:
        candidate = parse_problem(text, f"{problem.id}@{seed}")
    except SolverError:
        return "no", ""
    if not _acceptable(candidate, original):
        return "no", ""
    titled = _titled_for_what_it_keeps(text, raw, candidate, original)
    return ("kept" if titled == text else "generated"), titled


def _text_for(problem: Problem, seed: int, given: dict, verdict: str) -> str:
    """The text :func:`_judge` gives a try of ``verdict`` (for another seed with its numbers)."""
    raw, text = _candidate(problem, seed, given)
    return text if verdict == "kept" else variant_toml.dumps(_plain({**raw, "title": generated_titles(problem, raw)}))


def is_variant_text(problem: Problem, seed: int, text: str, original=None, parsed: Problem | None = None) -> bool:
    """Whether ``text`` is, byte for byte, what the generator of ``problem.id@seed`` writes for
    one of its tries: a variant file an exam (or ``cgsolve variants``) wrote, not one edited by
    hand. A text whose last line is the digest of the rest (:func:`_signed`) is; any other is
    checked without that line (a file written before it). The tries' random numbers are replayed until one gives the file's [given]; that try's
    text must then be the file's, title and all (a changed number, name, title or comment is
    refused). No try is solved exactly (the search's cost is its exact solves); which try the
    search accepted is not re-checked (that would be the search again): a try's numbers are the
    generator's own either way. ``original``: the problem's exact solution, or a function that
    gives it (it is needed only when the original has a special case a variant may lose, and
    then the search's title needs a float solve too). ``parsed``: ``text`` read as a problem
    already (its data is not read again)."""
    if not PERTURBED.get(problem.topic) and problem.topic not in MOVERS:
        return False
    text, signed = _unsigned(problem, seed, text)
    if signed:
        return True
    try:
        wanted = _plain((parsed.raw if parsed is not None else read_toml(text)).get("given"))
    except SolverError:
        return False
    for given in _tries(problem, seed):
        if given is None or _plain(given) != wanted:
            continue
        raw, candidate = _candidate(problem, seed, given)
        if text != candidate:
            generated = generated_titles(problem, raw)
            if raw["title"] == generated or text != variant_toml.dumps(_plain({**raw, "title": generated})):
                return False
        return _title_as_searched(problem, seed, text, raw, candidate, original, parsed if text == candidate else None)
    return False


def generated_titles(problem: Problem, raw: dict) -> dict:
    return {lang: generated_title(problem.topic, raw["given"], lang) for lang in ("vi", "en")}


def _title_as_searched(problem: Problem, seed: int, text: str, raw: dict, candidate: str, original,
                       parsed: Problem | None = None) -> bool:
    """A text found among the tries carries the title the search would give it: the quoted one
    unless the variant lost a special case of the original (only then is a solve needed)."""
    original = solve(problem) if original is None else original() if callable(original) else original
    warnings, notes, _, odd = _profile(original)
    if not (warnings or notes or odd):       # nothing to lose: the search keeps the quoted title
        return text == candidate
    try:
        parsed = parsed if parsed is not None else parse_problem(candidate, f"{problem.id}@{seed}")
        return text == _titled_for_what_it_keeps(candidate, raw, parsed, original)
    except SolverError:
        return False


def _titled_for_what_it_keeps(text: str, raw: dict, candidate: Problem, original) -> str:
    """The variant's text, its title generated from its data when it lost a special case of the
    original (a point on a vertex, an undefined answer, a warning): a title kept word for word
    may name that case ("… at several points (inside, on an edge, on a vertex, outside)")."""
    kept, before = _profile(solve(candidate, exact=False, trace=False)), _profile(original)
    warnings, notes, _, odd = (b - k for k, b in zip(kept, before))   # a zero lost names no case
    if not (warnings or notes or odd):
        return text
    generated = generated_titles(candidate, raw)
    return text if raw["title"] == generated else variant_toml.dumps(_plain({**raw, "title": generated}))


def make_variant(problem: Problem, seed: int, original=None, judged: dict | None = None) -> Problem:
    return parse_problem(variant_text(problem, seed, original, judged), f"{problem.id}@{seed}")


def file_text(variant: Problem, original: Problem) -> str:
    """The TOML text of a variant of ``original`` made by :func:`make_variant`, as
    :func:`variant_text` wrote it (its data read back and written again the same way, its digest
    line after it), for an exam's ``problems/ID@S.toml``."""
    return _signed(original, split_variant_id(variant.id)[1], variant_toml.dumps(_plain(dict(variant.raw))))


# A variant's text ends with a digest of its original's data, its seed and its own text, so that
# the grader knows a file the generator wrote without replaying the seed's tries (about 2 ms a
# file, 6000 files for a 1000-student exam). It is no signature: the threat is a hand edit, which
# leaves the digest wrong; a file whose digest does not match is replayed (is_variant_text), and
# the replay refuses an edited number, name or title.
_DIGEST_LINE = re.compile(r"# sha256: ([0-9a-f]{64})\n\Z")
_originals_digest: dict = {}      # id(original problem) -> (the problem, the digest of its data)


def _digest(original: Problem, seed: int, body: str) -> str:
    kept = _originals_digest.get(id(original))
    if kept is None or kept[0] is not original:
        if len(_originals_digest) > 1000:
            _originals_digest.clear()
        data = hashlib.sha256(repr(_plain(original.raw)).encode("utf-8")).digest()
        kept = _originals_digest[id(original)] = (original, data)
    h = hashlib.sha256(kept[1])
    h.update(f"\0{original.id}@{seed}\0".encode("utf-8"))
    h.update(body.encode("utf-8"))
    return h.hexdigest()


def _signed(original: Problem, seed: int, body: str) -> str:
    """A variant's text as written: its TOML, then the digest line."""
    return f"{body}# sha256: {_digest(original, seed, body)}\n"


def _unsigned(original: Problem, seed: int, text: str) -> tuple[str, bool]:
    """(the text without its digest line, whether that line is the digest of the rest)."""
    start = text.rfind("\n", 0, len(text) - 1) + 1
    m = _DIGEST_LINE.match(text, start)
    if m is None:
        return text, False
    body = text[:start]
    return body, m[1] == _digest(original, seed, body)
