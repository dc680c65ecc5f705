"""Numbers, vectors and verdicts as text, LaTeX and JSON leaves (printing apart from the math)."""

from __future__ import annotations

import math
import re

import sympy as sp

from ..derivation import Table, Undefined
from ..numeric import MAX_PRECISION_BITS, to_float
from .wording import reason_text, status_text

_SQRT = re.compile(r"sqrt\((\d+)\)")


def _exact_str(x) -> str:
    if isinstance(x, float):
        return _float_str(x)
    if isinstance(x, (int, sp.Integer, sp.Rational)):
        return str(x)
    s = sp.sstr(sp.together(x), order="rev-lex")
    s = _SQRT.sub(r"√\1", s).replace("sqrt(", "√(").replace("**", "^").replace("*", "·")
    return s.replace("pi", "π").replace("acos", "arccos")


def _float_str(v: float, digits: int = 6) -> str:
    if v == 0:
        return "0"
    return f"{v:.{digits}g}"


def is_number(x) -> bool:
    return isinstance(x, (int, float)) or (isinstance(x, sp.Basic) and x.is_number)


def decimal(x, lang: str = "en", digits: int = 6) -> str:
    try:
        s = _float_str(to_float(x), digits)   # strict: right to every digit shown
    except OverflowError:                      # beyond floats: sympy's own digits
        s = str(sp.Float(x.evalf(digits, strict=True, maxn=MAX_PRECISION_BITS), digits))
    return s.replace(".", ",") if lang == "vi" else s


GRID_LIMIT = 16   # tables up to 16 x 16 are printed in full


def grid(t: Table, lang: str = "en", indent: str = "") -> str:
    """A table as aligned rows, labelled by y and x; larger than 16 x 16: a one-line summary."""
    rows = [[exact(c, lang) if not isinstance(c, str) else c for c in r] for r in t]
    width = len(rows[0]) if rows else 0
    if len(rows) > GRID_LIMIT or width > GRID_LIMIT:
        what = "bảng" if lang == "vi" else "table"
        rest = "xem JSON" if lang == "vi" else "see the JSON output"
        return f"{what} {width} × {len(rows)} ({rest})"
    head = ["y \\ x"] + [str(t.x0 + i) for i in range(width)]
    body = [[str(t.y0 + j)] + r for j, r in enumerate(rows)]
    w = [max(len(r[i]) for r in [head] + body) for i in range(width + 1)]
    return "\n".join(indent + "  ".join(c.rjust(w[i]) for i, c in enumerate(r)) for r in [head] + body)


def exact(x, lang: str = "en") -> str:
    """Exact text of a value: 7/4 + √2/4 as (7 + √2)/4, vectors as (1, 1, 1)."""
    if isinstance(x, Undefined):
        return reason_text(x, lang)
    if isinstance(x, Table):
        return grid(x, lang)
    if isinstance(x, tuple):
        sep = "; " if lang == "vi" else ", "
        return "(" + sep.join(exact(c, lang) for c in x) + ")"
    if isinstance(x, list):
        return ", ".join(str(c) for c in x) if x else "∅"
    if isinstance(x, str):
        return status_text(x, lang)
    s = _exact_str(x)
    return s.replace(".", ",") if lang == "vi" and isinstance(x, float) else s


def needs_decimal(x) -> bool:
    """True when a decimal adds something to the exact form (not for integers or tables)."""
    if isinstance(x, Table):
        return False
    if isinstance(x, tuple):
        return any(needs_decimal(c) for c in x)
    if isinstance(x, float) or not is_number(x):
        return False
    return not isinstance(x, (int, sp.Integer))


def approx(x, lang: str = "en") -> str:
    """Decimal text of a number or vector."""
    if isinstance(x, tuple):
        sep = "; " if lang == "vi" else ", "
        return "(" + sep.join(approx(c, lang) for c in x) + ")"
    if isinstance(x, str):
        return status_text(x, lang)
    return decimal(x, lang)


def latex(x) -> str:
    if isinstance(x, Undefined):
        return r"\text{undefined}"
    if isinstance(x, Table):
        rows = [" & ".join(latex(c) for c in r) for r in x]
        return r"\begin{array}{" + "c" * (len(x[0]) if x else 1) + "}" + r" \\ ".join(rows) + r"\end{array}"
    if isinstance(x, tuple):
        return r"\left(" + ", ".join(latex(c) for c in x) + r"\right)"
    if isinstance(x, list):
        return r"\{" + ", ".join(r"\text{%s}" % c for c in x) + r"\}"
    if isinstance(x, str):
        return r"\text{%s}" % x.replace("_", r"\_")
    if isinstance(x, float):
        return _float_str(x, 17)
    return sp.latex(sp.together(x), order="rev-lex")


def json_value(x):
    if isinstance(x, Table):
        return [[c if isinstance(c, str) else json_value(c) for c in r] for r in x]
    if isinstance(x, tuple):
        return [json_value(c) for c in x]
    if isinstance(x, (list, str)) or x is None:
        return x
    v = to_float(x)
    if not math.isfinite(v):
        raise ValueError("non-finite value in a solution")
    return v


def json_leaf(x) -> dict:
    """The output contract's leaf: {value, exact, latex}, or {value: null, status, reason}."""
    if isinstance(x, Undefined):
        return {"value": None, "status": "undefined", "reason": reason_text(x, "en")}
    if isinstance(x, float):
        return {"value": x, "exact": repr(x), "latex": latex(x)}
    if isinstance(x, Table):
        exact_rows = "; ".join(" ".join(c if isinstance(c, str) else _plain(c) for c in r) for r in x)
        return {"value": json_value(x), "exact": exact_rows, "latex": latex(x), "x0": x.x0, "y0": x.y0}
    if isinstance(x, tuple):
        return {"value": json_value(x), "exact": "(" + ", ".join(_plain(c) for c in x) + ")", "latex": latex(x)}
    if isinstance(x, (list, str)):
        return {"value": x, "exact": str(x) if isinstance(x, str) else ", ".join(x), "latex": latex(x)}
    return {"value": json_value(x), "exact": _plain(x), "latex": latex(x)}


def _plain(x) -> str:
    return repr(x) if isinstance(x, float) else sp.sstr(x)
