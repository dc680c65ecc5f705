"""Every word the solver prints, in Vietnamese (the slides' terms) and English.

Each topic keeps its words in ``solver/report/words/<topic>.py`` with the same five
tables, merged here:

RULES       rule → {"vi", "en"} description (with {params}), "formula", optional "subst"
            (the formula with the step's inputs put in: {name} or {0}, {1} … by position)
NOTES       remarks attached to a step's value (clamped, flipped, edge-on …)
REASONS     why a quantity is undefined
WARNINGS    problem-level warnings
CONVENTION  (name, value) → the convention stated in words
"""

from __future__ import annotations

import importlib

LANGS = ("vi", "en")
_TOPIC_WORDS = ("common", "vectors", "backface", "lambert", "gouraud", "phong", "zbuffer", "depthsort")

RULES: dict[str, dict[str, str]] = {}
NOTES: dict[str, dict[str, str]] = {}
REASONS: dict[str, dict[str, str]] = {}
WARNINGS: dict[str, dict[str, str]] = {}
CONVENTION: dict[tuple[str, object], dict[str, str]] = {}
STATUS: dict[str, dict[str, str]] = {}

for _name in _TOPIC_WORDS:
    try:
        _mod = importlib.import_module(f"{__package__}.words.{_name}")
    except ModuleNotFoundError as _err:
        if _err.name != f"{__package__}.words.{_name}":
            raise
        continue
    for _table in ("RULES", "NOTES", "REASONS", "WARNINGS", "CONVENTION", "STATUS"):
        globals()[_table].update(getattr(_mod, _table, {}))


_AT = {"vertex": {"vi": " tại đỉnh {at}", "en": " at vertex {at}"},
       "point": {"vi": " tại {at}", "en": " at {at}"}}


def _located_rules() -> dict[str, dict[str, str]]:
    """rule@vertex and rule@point: a repeated block titled with the point it is computed at
    ("Cường độ sáng tại đỉnh B"), and the point as the subscript of I and cos θ (I_B = …)."""
    out = {}
    for rule, entry in RULES.items():
        for kind, suffix in _AT.items():
            located = {**entry, "vi": entry["vi"] + suffix["vi"], "en": entry["en"] + suffix["en"]}
            for key in [k for k in entry if k.startswith("formula")]:
                formula = entry[key]
                for symbol in ("I", "cos θ"):
                    if formula.startswith(symbol + " = "):
                        located[key] = symbol + "_{at}" + formula[len(symbol):]
            out[f"{rule}@{kind}"] = located
    return out


RULES.update(_located_rules())


class _Keep(dict):
    """Leaves an unknown {placeholder} as it is rather than failing."""

    def __missing__(self, key):
        return "{" + key + "}"


def _fill(template: str, params) -> str:
    if isinstance(params, dict):
        return template.format_map(_Keep({k: str(v) for k, v in params.items()}))
    return template.format(*[str(p) for p in params])


def rule_text(rule: str, lang: str, params) -> str:
    return _fill(RULES[rule][lang], params)


def formula_text(rule: str, params, lang: str = "en") -> str:
    entry = RULES[rule]
    return _fill(entry.get(f"formula_{lang}", entry["formula"]), params)


def note_text(note: str, lang: str, params) -> str:
    return _fill(NOTES[note][lang], params)


def reason_text(undefined, lang: str = "en") -> str:
    params = list(undefined.params)
    if undefined.code == "depends_on_undefined":
        name, inner = params
        params = [name, reason_text(inner, lang) if hasattr(inner, "code") else inner]
    return _fill(REASONS[undefined.code][lang], params)


def warning_text(code: str, lang: str, params) -> str:
    return _fill(WARNINGS[code][lang], params)


def convention_text(name: str, value, lang: str) -> str:
    return CONVENTION[(name, value)][lang]


SIDES = {"left": {"en": "left", "vi": "trái"}, "right": {"en": "right", "vi": "phải"}}


def status_text(status: str, lang: str) -> str:
    return STATUS.get(status, {}).get(lang, status)
