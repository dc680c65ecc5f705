"""A variant's title quotes the variant's own numbers.

The original title is rewritten where every number in it can be traced to the data: a tuple
``P(5, 5, 5)`` / ``P(0,5; 0,5)`` that equals one given vector (or several that all move alike)
becomes the variant's vector; a single number equal to given numbers that all move alike
becomes the new number (``z = 5`` for a square all at z = 5). Numbers are written as the problem
states them (``format.given_number``: "0,6" with a decimal comma in Vietnamese) and tuples with
the language's separator ("; " in Vietnamese, ", " in English).

When a number cannot be traced safely (it is not a given number — ``16 × 16``, ``cos θ = 0`` —
or it sits in a formula — ``2y``, ``2^60``, ``1/d²``, ``√3`` — or the given numbers equal to it move
differently), the title is generated from the topic and the variant's data instead
(``generated_title``), so no title ever states a number the variant does not have.
"""

from __future__ import annotations

import re

import sympy as sp

from ..report.format import given_number

MINUS = "−"
_SIGN = r"[−-]"
_NUM = {"en": r"\d+(?:\.\d+)?", "vi": r"\d+(?:,\d+)?"}
_TUPLE_SEP = {"en": ", ", "vi": "; "}
_DIGITS = re.compile(r"\d+")


def _number_re(lang: str) -> str:
    return rf"{_SIGN}?{_NUM[lang]}"


def _tuple_re(lang: str) -> re.Pattern:
    n = _number_re(lang)
    return re.compile(rf"\(\s*({n}(?:\s*[,;]\s*{n})+)\s*\)")


def _value(text: str) -> sp.Rational:
    try:
        return sp.Rational(text.replace(MINUS, "-").replace(",", "."))
    except (TypeError, ValueError) as err:
        raise _Untraceable(text) from err


def _vectors(old, new):
    """(old, new) for every list of numbers of the given data."""
    if isinstance(old, dict) and isinstance(new, dict):
        for k in old:
            if k in new:
                yield from _vectors(old[k], new[k])
    elif isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        if old and all(_is_number(a) for a in old) and all(_is_number(b) for b in new):
            yield [sp.Rational(a) for a in old], [sp.Rational(b) for b in new]
        else:
            for a, b in zip(old, new):
                yield from _vectors(a, b)


def _is_number(x) -> bool:
    return (isinstance(x, int) and not isinstance(x, bool)) or isinstance(x, sp.Rational)


def _write(x: sp.Rational, lang: str) -> str:
    return given_number(x, lang)


class _Untraceable(Exception):
    """A number of the title that cannot be rewritten safely."""


def rewrite_title(title: str, lang: str, old_given: dict, new_given: dict) -> str | None:
    """The title with the variant's numbers, or None when one of its numbers cannot be traced.

    Only whole tuples are traced (a point, a direction, a pixel): a lone number is too often
    equal to an unrelated given number by chance (``x = 2`` is −D/A, not the pixel x = 2)."""
    try:
        result = _tuple_re(lang).sub(lambda m: _new_tuple(m, lang, old_given, new_given), title)
    except _Untraceable:
        return None
    rest = _tuple_re(lang).sub("", result)
    if any(not _in_name(rest, d) for d in _DIGITS.finditer(rest)):
        return None              # a number outside a tuple (a size, a formula, a lone value)
    return result


def _in_name(text: str, digits: re.Match) -> bool:
    """Digits that end a name (v1, T1, P2): part of a label, not a number."""
    before = text[digits.start() - 1] if digits.start() else ""
    after = text[digits.end()] if digits.end() < len(text) else ""
    return before.isalpha() and not after.isalpha() and after not in "^/²³"


def _new_tuple(m: re.Match, lang: str, old_given, new_given) -> str:
    # Vietnamese components are split at "; " or ", " (a decimal comma has no space after it)
    parts = re.split(r";\s*|,\s+", m[1].strip()) if lang == "vi" else re.split(r"[,;]\s*", m[1].strip())
    wanted = [_value(p) for p in parts]
    moved = {tuple(new) for old, new in _vectors(old_given, new_given) if old == wanted}
    if len(moved) != 1:
        raise _Untraceable(m[0])
    return "(" + _TUPLE_SEP[lang].join(_write(x, lang) for x in moved.pop()) + ")"


# --- titles made from the data -----------------------------------------------------------------

def _vector_text(v, lang: str) -> str | None:
    if not isinstance(v, list) or not v or not all(_is_number(c) for c in v):
        return None
    return "(" + _TUPLE_SEP[lang].join(_write(sp.Rational(c), lang) for c in v) + ")"


def _names(names, lang: str) -> str:
    names = [str(n) for n in names]
    word = " và " if lang == "vi" else " and "
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + word + names[-1]


def generated_title(topic: str, given: dict, lang: str) -> str:
    """A title from the topic's name and the variant's own data (only given numbers in it)."""
    from ..report.build import TOPIC_TITLES    # the book's builder: imported by the searches, not by grade
    head = TOPIC_TITLES.get(topic, {}).get(lang, topic)
    detail = _DETAILS.get(topic, lambda g, lang: None)(given, lang)
    return f"{head}: {detail}" if detail else head


def _detail_backface(g, lang):
    if _vector_text(g.get("eye"), lang):
        return ("các mặt nhìn thấy từ P" if lang == "vi" else "faces visible from P") + _vector_text(g["eye"], lang)
    if _vector_text(g.get("view_direction"), lang):
        return (("các mặt nhìn thấy theo hướng nhìn " if lang == "vi" else "faces visible along the view direction ")
                + _vector_text(g["view_direction"], lang))
    return None


def _detail_vectors(g, lang):
    shown = [f"{k} = {_vector_text(g[k], lang)}" for k in ("a", "b") if _vector_text(g.get(k), lang)]
    return _names(shown, lang) if shown else None


def _detail_point(g, lang):
    p = _vector_text(g.get("point"), lang)
    return (("tại điểm P" if lang == "vi" else "at the point P") + p) if p else None


def _plane_text(name, plane, lang):
    """``S: x + 3y + 2z − 11 = 0`` (the topic's own way of writing a plane), or the name alone."""
    from ..topics.zbuffer import _equation
    coeffs = [plane.get(k) for k in "ABCD"] if isinstance(plane, dict) else []
    if len(coeffs) == 4 and all(_is_number(c) for c in coeffs):
        return f"{name}: {_equation([sp.Rational(c) for c in coeffs])}"
    return str(name)


def _detail_zbuffer(g, lang):
    planes = [_plane_text(S, P, lang) for S, P in g.get("planes", {}).items()]
    surfaces = list(g.get("surfaces", {}))
    pixels = [t for t in (_vector_text(p, lang) for p in g.get("pixels", [])) if t]
    shown = []
    if planes:
        shown.append(("mặt phẳng " if lang == "vi" else "planes " if len(planes) > 1 else "the plane ")
                     + _names(planes, lang))
    if surfaces:
        shown.append(("các mặt " if lang == "vi" else "surfaces ") + _names(surfaces, lang))
    text = _names(shown, lang) if shown else ""
    if pixels:
        many = len(pixels) > 1
        text += ({True: " tại các điểm ảnh ", False: " tại điểm ảnh "}[many] if lang == "vi"
                 else {True: " at the pixels ", False: " at the pixel "}[many]) + _names(pixels, lang)
    return text or None


def _detail_depthsort(g, lang):
    polygons = list(g.get("polygons", {}))
    return (("các đa giác " if lang == "vi" else "polygons ") + _names(polygons, lang)) if polygons else None


_DETAILS = {"backface": _detail_backface, "vectors": _detail_vectors, "gouraud": _detail_point,
            "phong": _detail_point, "zbuffer": _detail_zbuffer, "depthsort": _detail_depthsort}


def variant_title(problem, new_given: dict) -> dict:
    """{"vi": …, "en": …}: each original title rewritten with the variant's numbers, or generated."""
    rewritten = {lang: rewrite_title(problem.title.get(lang, ""), lang, problem.raw["given"], new_given)
                 for lang in ("vi", "en")}
    if None in rewritten.values():       # both generated: the two languages say the same thing
        return {lang: generated_title(problem.topic, new_given, lang) for lang in ("vi", "en")}
    return rewritten
