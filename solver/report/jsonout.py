"""The JSON output contract of DESIGN.md: {id, topic, conventions, answers, steps, warnings}."""

from __future__ import annotations

from ..solve import Solution
from .format import json_leaf
from .wording import warning_text


def nest(answers: dict) -> dict:
    """{"faces.AED.VdotN": leaf} → {"faces": {"AED": {"VdotN": leaf}}}."""
    out: dict = {}
    for part, leaf in answers.items():
        keys = part.split(".")
        if part.startswith(("faces.", "z.", "visible.", "key.")) and len(keys) > 2:
            # face and pixel names may contain dots ("x=1.5", "z.S1.0,1"): keep the middle whole
            keys = [keys[0], ".".join(keys[1:-1]), keys[-1]] if part.startswith("faces.") else [keys[0], ".".join(keys[1:])]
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
        "answers": nest({k: json_leaf(v) for k, v in solution.answers.items()}),
        "steps": [{"name": s.name, "rule": s.rule,
                   "inputs": {k: json_leaf(v) for k, v in s.inputs.items()},
                   **json_leaf(s.value),
                   **({"note": s.note} if s.note else {}),
                   **({"substituted": True} if s.substituted else {})} for s in solution.steps
                  if not s.internal],
        "warnings": [{"code": code, "message": warning_text(code, lang, params)}
                     for code, params in solution.warnings],
    }
