"""The JSON output contract of DESIGN.md: {id, topic, conventions, answers, steps, warnings}."""

from __future__ import annotations

import json

from ..solve import Solution
from ..topics import part_path
from ..derivation import Table
from .format import json_leaf
from .wording import warning_text


def nest(answers: dict, path=lambda part: tuple(part.split("."))) -> dict:
    """One level per level of a part's name: {"faces.AED.VdotN": leaf} →
    {"faces": {"AED": {"VdotN": leaf}}}, {"z.S.0.25,3": leaf} → {"z": {"S": {"0.25,3": leaf}}}.

    ``path`` gives a part's levels (the topic's, which keeps names holding a dot whole)."""
    out: dict = {}
    for part, leaf in answers.items():
        keys = path(part)
        node = out
        for k in keys[:-1]:
            node = node.setdefault(k, {})
        node[keys[-1]] = leaf
    return out


def _leaves():
    """``json_leaf`` remembered by value for one document, and its encoded text: a big
    solution repeats the same points, normals and numbers in many steps, and each leaf's
    LaTeX costs a printer run. Keys carry the types (1, 1.0 and sympy's 1 are different
    leaves); tables and lists, unhashable or rare, are not remembered."""
    memo: dict = {}

    def remembered(x):
        if isinstance(x, (list, Table)):
            leaf = json_leaf(x)
            return leaf, _COMPACT(leaf)
        try:
            key = _typed(x)
            found = memo.get(key)
        except TypeError:                  # an unhashable value
            leaf = json_leaf(x)
            return leaf, _COMPACT(leaf)
        if found is None:
            if len(memo) >= _MEMO_SIZE:    # bounded: repeats are mostly near each other
                memo.clear()
            leaf = json_leaf(x)
            found = memo[key] = (leaf, _COMPACT(leaf))
        return found
    return remembered


_MEMO_SIZE = 4096


def _typed(x):
    """A memo key that tells 1, 1.0, −0.0 and sympy's 1 apart, inside vectors too."""
    if isinstance(x, tuple):
        return (tuple, tuple(_typed(c) for c in x))
    if type(x) is float:
        return (float, x.hex())
    return (type(x), x)


def to_json(solution: Solution, lang: str = "en", *, for_writing: bool = False) -> dict:
    """The JSON document of a solution.

    ``for_writing``: the document as :func:`write_json` takes it, lean for a big solution:
    "steps" an iterator encoding each step as it is written, and each answer leaf held as
    its encoded text (the same JSON once written; never all the steps' objects at once)."""
    p = solution.problem
    leaves = _leaves()

    def json_leaf(x):
        return leaves(x)[0]
    shown = [s for s in solution.steps if not s.internal]
    if for_writing:
        steps = (_encoded_step(s, leaves) for s in shown)
    else:
        steps = [{"name": s.name, "rule": s.rule,
                  "inputs": {k: json_leaf(v) for k, v in s.inputs.items()},
                  **json_leaf(s.value),
                  **({"note": s.note} if s.note else {}),
                  **({"substituted": True} if s.substituted else {})} for s in shown]
    return {
        "id": p.id,
        "topic": p.topic,
        "exact": solution.exact,
        "conventions": dict(p.conventions),
        "answers": nest({k: (_Encoded(leaves(v)[1]) if for_writing else json_leaf(v))
                         for k, v in solution.answers.items()}, lambda part: part_path(p, part)),
        "steps": steps,
        "warnings": [{"code": code, "message": warning_text(code, lang, params)}
                     for code, params in solution.warnings],
    }


class _Encoded(str):
    """A step already encoded as JSON text (written as it is)."""


def _encoded_step(s, leaves) -> _Encoded:
    """The same object as the step's dict in :func:`to_json`, assembled from the remembered
    leaves' encoded text (so a leaf met in many steps is encoded once)."""
    inputs = ", ".join(f"{_COMPACT(k)}: {leaves(v)[1]}" for k, v in s.inputs.items())
    extra = (f', "note": {_COMPACT(s.note)}' if s.note else "") + (', "substituted": true' if s.substituted else "")
    return _Encoded(f'{{"name": {_COMPACT(s.name)}, "rule": {_COMPACT(s.rule)}, "inputs": {{{inputs}}}, '
                    f"{leaves(s.value)[1][1:-1]}{extra}}}")


def write_json(doc, out) -> None:
    """Write ``doc`` (a document, or a list of documents) to the text stream ``out``.

    One key of a document per line; the entries of "answers", "steps" and "warnings" one per
    line too, each compact on its line. Readable, and linear in time and memory: each line
    is encoded by the C encoder (``indent`` runs the pure-Python one, about 3x slower) and
    written as it is made, so lazy steps are never all held."""
    if isinstance(doc, list):
        _entries(doc, out, "", lambda d, ind: _document(d, out, ind), "[]")
    else:
        _document(doc, out, "")
    out.write("\n")


_COMPACT = json.JSONEncoder(ensure_ascii=False, separators=(", ", ": ")).encode
_OPENED = ("answers", "steps", "warnings")


def _document(doc: dict, out, indent: str) -> None:
    def value(item, ind):
        key, v = item
        out.write(_COMPACT(key) + ": ")
        if key == "answers":
            _answers(v, out, ind)
        elif key in _OPENED:
            _entries(v, out, ind, lambda e, i: out.write(e if isinstance(e, _Encoded) else _COMPACT(e)), "[]")
        else:
            out.write(_COMPACT(v))
    _entries(doc.items(), out, indent, value, "{}")


def _answers(node, out, indent: str) -> None:
    """The answers' levels one per line, each leaf compact on its line."""
    if isinstance(node, _Encoded):
        out.write(node)
        return
    if not isinstance(node, dict) or "value" in node:
        out.write(_COMPACT(node))
        return

    def entry(item, ind):
        out.write(_COMPACT(item[0]) + ": ")
        _answers(item[1], out, ind)
    _entries(node.items(), out, indent, entry, "{}")


def _entries(items, out, indent: str, write, brackets: str) -> None:
    """``brackets`` around ``items``, one per line, each written by ``write(item, indent)``."""
    inner = indent + "  "
    first = True
    for item in items:
        out.write((brackets[0] if first else ",") + "\n" + inner)
        first = False
        write(item, inner)
    out.write(brackets if first else "\n" + indent + brackets[1])
