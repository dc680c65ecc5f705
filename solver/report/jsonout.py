"""The JSON output contract of DESIGN.md: {id, topic, conventions, answers, steps, warnings}."""

from __future__ import annotations

from ..solve import Solution
from ..topics import part_path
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


def to_json(solution: Solution, lang: str = "en") -> dict:
    p = solution.problem
    return {
        "id": p.id,
        "topic": p.topic,
        "exact": solution.exact,
        "conventions": dict(p.conventions),
        "answers": nest({k: json_leaf(v) for k, v in solution.answers.items()},
                        lambda part: part_path(p, part)),
        "steps": [{"name": s.name, "rule": s.rule,
                   "inputs": {k: json_leaf(v) for k, v in s.inputs.items()},
                   **json_leaf(s.value),
                   **({"note": s.note} if s.note else {}),
                   **({"substituted": True} if s.substituted else {})} for s in solution.steps
                  if not s.internal],
        "warnings": [{"code": code, "message": warning_text(code, lang, params)}
                     for code, params in solution.warnings],
    }
