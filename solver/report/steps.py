"""A step as the lines of a model answer: what is computed, the formula, the numbers, the result."""

from __future__ import annotations

import re

from ..derivation import Step, Table, Undefined
from . import format as fmt
from .wording import RULES, SIDES, formula_text, note_text, param_text, rule_text, status_text, vi_tuples


def _p(x, lang) -> str:
    """A component as a factor: negatives, sums, fractions and products in parentheses."""
    s = fmt.exact(x, lang)
    return f"({s})" if s.startswith(("-", "−")) or any(c in s for c in " ·/") and not s.startswith("(") else s


def _operand(x, lang) -> str:
    """A value as an operand of · or / in a formula ({p0} in a template): −3/5, sums and
    quotients with a root in parentheses; a plain fraction (1/4) and vectors as they are."""
    s = fmt.exact(x, lang)
    if isinstance(x, tuple) or s.startswith("("):
        return s
    compound = (s.startswith(("-", "−")) or " " in s or "·" in s or "√" in s[1:]
                or "/" in s and not re.fullmatch(r"\d+/\d+", s))
    return f"({s})" if compound else s


def _dot_expansion(a, b, lang) -> str:
    return " + ".join(f"{_p(x, lang)}·{_p(y, lang)}" for x, y in zip(a, b))


def _cross_expansion(a, b, lang) -> str:
    (a1, a2, a3), (b1, b2, b3) = a, b
    q = lambda x: _p(x, lang)  # noqa: E731
    sep = "; " if lang == "vi" else ", "
    return (f"({q(a2)}·{q(b3)} − {q(a3)}·{q(b2)}{sep}−({q(a1)}·{q(b3)} − {q(a3)}·{q(b1)}){sep}"
            f"{q(a1)}·{q(b2)} − {q(a2)}·{q(b1)})")


def substitution(step: Step, lang: str) -> str | None:
    """The formula with the step's numbers put in, or None when nothing is worth showing."""
    ins = list(step.inputs.values())
    rule = step.rule.split("@")[0]        # rule@vertex: the same formula, titled with its point
    if rule.startswith("backface_test") and step.value == "degenerate":
        # no V · N to compare: the verdict is said as the decision, "không có N ⇒ mặt AMC suy biến"
        return rule_text("backface_decision", lang, {"vn": _NO_NORMAL[lang], "face": step.params.get("face", ""),
                                                      "status": status_text(step.value, lang)})
    if any(isinstance(v, Undefined) for v in ins):
        return None   # nothing to put in: the result line says why the step is undefined
    if rule in ("dot", "view_dot_normal", "cos_incidence", "normal_dot_light", "normal_dot_light_along_rays",
                "normal_dot_point_light", "reflect_dot_viewer") and len(ins) == 2:
        return _dot_expansion(ins[0], ins[1], lang)
    if rule in ("cross", "face_normal_cross") and len(ins) == 2:
        return _cross_expansion(ins[0], ins[1], lang)
    if rule in ("intensity_sum", "vertex_normal_sum_vector"):
        return " + ".join(fmt.exact(v, lang) for v in ins) if len(ins) > 1 else None
    if rule in ("length", "normal_length", "light_distance", "light_direction_length", "vertex_sum_length"):
        return "√(" + " + ".join(fmt.exact(c * c, lang) for c in ins[0]) + ")"   # √(2 + 9 + 16)
    if rule.startswith("backface_test") and fmt.is_number(ins[0]):
        # the decision in one line: (V · N =) 14 > 0 ⇒ mặt AED nhìn thấy
        vn = ins[0]
        comparison = fmt.exact(vn, lang) + ("" if vn == 0 else f" {_sign_symbol(vn)} 0")
        return rule_text("backface_decision", lang, {"vn": comparison, "face": step.params.get("face", ""),
                                                      "status": status_text(step.value, lang)})
    template = RULES.get(rule, {}).get("subst")
    if template:
        template = vi_tuples(template, lang)
        values = {k: fmt.exact(v, lang) for k, v in step.inputs.items()}
        values.update({f"_{i}": fmt.exact(v, lang) for i, v in enumerate(ins)})
        values.update({f"_p{i}": _operand(v, lang) for i, v in enumerate(ins)})
        values.update({k: param_text(v, lang) for k, v in step.params.items() if k not in values})
        text = re.sub(r"\{(p?\d+)\}", r"{_\1}", template).format_map(_Missing(values))
        return re.sub(r"\^(\d+)", lambda m: fmt.superscript(int(m.group(1))), text)    # (√2/2)², never ^2
    return None


_NO_NORMAL = {"vi": "không có N", "en": "no N"}


def _sign_symbol(x) -> str:
    return ">" if x > 0 else ("<" if x < 0 else "=")


class _Missing(dict):
    def __missing__(self, key):
        return "{" + key + "}"


def result(step: Step, lang: str) -> tuple[str, str, str | None]:
    """(relation, text, exact form) of the step's value: ("=", "3/4 = 0,75", None), or ("≈",
    "0,683958", the exact form) when no student could write the exact form."""
    v = step.value
    if isinstance(v, Undefined):
        return "=", ("không xác định: " if lang == "vi" else "undefined: ") + fmt.exact(v, lang), None
    if isinstance(v, str):
        return "=", status_text(v, lang), None
    if isinstance(v, list):
        return "=", fmt.exact(v, lang), None
    if isinstance(v, Table):
        return "=", "\n" + fmt.grid(v, lang, indent=" " * 7), None
    if RULES.get(step.rule.split("@")[0], {}).get("unit") == "°":
        return fmt.angle_result(v, lang)
    return fmt.result(v, lang)


def step_view(step: Step, lang: str) -> dict:
    """What a template needs to print one step."""
    params = dict(step.params)
    if "which" in params:
        params["which"] = status_text(params["which"], lang)
    if "side" in params:
        params["side"] = SIDES[params["side"]][lang]
    formula = formula_text(step.rule, params, lang)
    relation, shown, exact_form = result(step, lang)
    return {
        "name": step.name,
        "title": rule_text(step.rule, lang, params),
        "formula": formula,
        "substitution": None if step.substituted else substitution(step, lang),
        "result": shown,
        "relation": relation,       # "=", or "≈" before a decimal shown for an unreadable exact form
        "exact": exact_form,
        "note": note_text(step.note, lang, step.note_params) if step.note else None,
        "substituted": step.substituted,
        "symbol": _symbol(formula),
    }


def _symbol(formula: str) -> str:
    """The quantity a formula defines ("N" in "N = AE × AD"), if it defines one."""
    head, eq, _ = formula.partition(" = ")
    return head if eq and len(head) <= 8 else ""
