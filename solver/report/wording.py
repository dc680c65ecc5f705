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
import re

LANGS = ("vi", "en")
_TOPIC_WORDS = ("common", "vectors", "backface", "lambert", "gouraud", "phong", "zbuffer", "depthsort")

RULES: dict[str, dict[str, str]] = {}
NOTES: dict[str, dict[str, str]] = {}
REASONS: dict[str, dict[str, str]] = {}
WARNINGS: dict[str, dict[str, str]] = {}
CONVENTION: dict[tuple[str, object], dict[str, str]] = {}
STATUS: dict[str, dict[str, str]] = {}
VERBAL: set[str] = set()        # statuses that answer a step's question (yes, no …): said as a sentence

RECORDS: list[tuple[str, dict[str, str]]] = []

for _name in _TOPIC_WORDS:
    try:
        _mod = importlib.import_module(f"{__package__}.words.{_name}")
    except ModuleNotFoundError as _err:
        if _err.name != f"{__package__}.words.{_name}":
            raise
        continue
    for _table in ("RULES", "NOTES", "REASONS", "WARNINGS", "CONVENTION", "STATUS"):
        globals()[_table].update(getattr(_mod, _table, {}))
    RECORDS.extend(getattr(_mod, "RECORDS", []))
    VERBAL.update(getattr(_mod, "VERBAL", ()))
_RECORD_PATTERNS = [(re.compile(pattern), words) for pattern, words in RECORDS]


_AT = {"vertex": {"vi": " tại đỉnh {at}", "en": " at vertex {at}"},
       "point": {"vi": " tại {at}", "en": " at {at}"}}


def _located_rules() -> dict[str, dict[str, str]]:
    """rule@vertex and rule@point: a repeated block titled with the point it is computed at
    ("Cường độ sáng tại đỉnh B"), and the point as the subscript of I and cos θ (I_B = …)."""
    out = {}
    for rule, entry in RULES.items():
        for kind, suffix in _AT.items():
            located = {**entry, "vi": _insert(entry["vi"], suffix["vi"]), "en": _insert(entry["en"], suffix["en"])}
            for key in [k for k in entry if k.startswith("formula")]:
                formula = re.sub(r"(cos θ|n̂)(?![_{])", r"\1_{at}", entry[key])
                located[key] = "I_{at}" + formula[1:] if formula.startswith("I = ") else formula
            out[f"{rule}@{kind}"] = located
        # one of several shaded points (Gouraud's P, Q …): named after the title
        out[f"{rule}@for"] = {**entry, "vi": entry["vi"] + " — điểm {at}", "en": entry["en"] + " — point {at}"}
    return out


def _insert(title: str, where: str) -> str:
    """The place after the title's subject, before any aside: "Thành phần khuếch tán của nguồn
    sáng 1 tại đỉnh A, suy giảm theo 1/d²"."""
    cut = min((i for i in (title.find(", "), title.find(" (")) if i >= 0), default=len(title))
    return title[:cut] + where + title[cut:]


RULES.update(_located_rules())


class _Keep(dict):
    """Leaves an unknown {placeholder} as it is rather than failing."""

    def __missing__(self, key):
        return "{" + key + "}"


def param_text(value, lang: str = "en") -> str:
    """A parameter as printed: numbers as the problem gives them (0,5 in Vietnamese, "−"), the rest as is."""
    from .format import given_number, localize     # format imports this module: imported when needed
    if isinstance(value, float) or getattr(value, "is_number", False) and not isinstance(value, (bool, int)):
        return given_number(value, lang)
    return localize(str(value), lang)       # numbers a topic wrote into its text: "(0, -9, 9)" → "(0; −9; 9)"


_ITEM = r"(?:[A-Za-z][₀-₉]?|\{\w+\})"
_LETTER_TUPLE = re.compile(r"(?<![\w)])([(\[])(%s(?:, %s)+)([)\]])" % (_ITEM, _ITEM))


def vi_tuples(text: str, lang: str) -> str:
    """In Vietnamese the components of a tuple or an interval of symbols are separated by ";":
    (A; B; C; D), [{lo}; {hi}] (a function's arguments, z(x, y), are not a tuple)."""
    if lang != "vi":
        return text
    return _LETTER_TUPLE.sub(lambda m: m.group(1) + m.group(2).replace(", ", "; ") + m.group(3), text)


def _fill(template: str, params, lang: str = "en") -> str:
    template = vi_tuples(template, lang)
    keys = params.items() if isinstance(params, dict) else enumerate(params)
    for k, v in keys:
        if _shown_rounded(v, lang):        # a value shown by its decimal: "|S|/2 ≈ 0,92388", not "="
            template = template.replace(f"= {{{k}}}", f"≈ {{{k}}}")
    if isinstance(params, dict):
        return template.format_map(_Keep({k: param_text(v, lang) for k, v in params.items()}))
    return template.format(*[param_text(p, lang) for p in params])


def _shown_rounded(value, lang: str) -> bool:
    from .format import readable
    return getattr(value, "is_number", False) and not getattr(value, "is_Rational", True) and not readable(value, lang)


def rule_text(rule: str, lang: str, params) -> str:
    return _fill(RULES[rule][lang], params, lang)


def formula_text(rule: str, params, lang: str = "en") -> str:
    entry = RULES[rule]
    return _fill(entry.get(f"formula_{lang}", entry["formula"]), params, lang)


def note_text(note: str, lang: str, params) -> str:
    return _fill(NOTES[note][lang], params, lang)


def reason_text(undefined, lang: str = "en") -> str:
    params = list(undefined.params)
    if undefined.code == "depends_on_undefined":
        name, inner = params
        params = [name, reason_text(inner, lang) if hasattr(inner, "code") else inner]
    return _fill(REASONS[undefined.code][lang], params, lang)


def warning_text(code: str, lang: str, params) -> str:
    return _fill(WARNINGS[code][lang], params, lang)


def convention_text(name: str, value, lang: str) -> str:
    return vi_tuples(CONVENTION[(name, value)][lang], lang)


def record_text(record: str, lang: str) -> str:
    """A worded-code record ("P,Q: x-extents disjoint") in the reader's language; coordinates
    inside it with "−" and, in Vietnamese, ";" between components and a decimal comma."""
    for pattern, words in _RECORD_PATTERNS:
        match = pattern.fullmatch(record)
        if match:
            record = words[lang].format(**match.groupdict())
            break
    record = re.sub(r"-(?=\d)", "−", record)
    if lang == "vi":
        record = re.sub(r"\(([^()]*)\)", lambda m: "(" + m.group(1).replace(", ", "; ").replace(".", ",") + ")", record)
    return record


SIDES = {"left": {"en": "left", "vi": "trái"}, "right": {"en": "right", "vi": "phải"}}


def status_text(status: str, lang: str) -> str:
    return STATUS.get(status, {}).get(lang, status)
