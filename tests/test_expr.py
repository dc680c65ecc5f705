"""The safe expression parser (solver/expr.py).

Expected values are worked out by hand (comment on each row) and built directly as
sympy objects; nothing here evaluates text either.
"""

from __future__ import annotations

import builtins
import io
import re
import time
import tokenize
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver import ExpressionError, parse

ROOT = Path(__file__).resolve().parents[1]
R = sp.Rational
pi = sp.pi


def same(got, expected) -> bool:
    """Exact equality of two sympy numbers (structural first, then a symbolic difference)."""
    if got == expected:
        return True
    return sp.simplify(got - expected) == 0


@pytest.fixture(scope="module", autouse=True)
def warm_up():
    # the first sympy calls fill caches and import modules: keep that out of the timings
    parse("sin(pi/6)+sqrt(2)^3+acosd(1/2)+2,5")


# --------------------------------------------------------------------------- accepted
ACCEPTED = [
    ("2.1036", R(21036, 10000)),              # 21036/10^4, read from the decimal text
    ("2,1036", R(21036, 10000)),              # decimal comma: same number
    ("(7+sqrt(2))/4", R(7, 4) + sp.sqrt(2) / 4),   # the Lambert seed answer
    ("7/4+√2/4", R(7, 4) + sp.sqrt(2) / 4),   # √ binds to the 2 only: 7/4 + √2/4
    ("2^0.5", sp.sqrt(2)),                    # 0.5 = 1/2 exactly, 2^(1/2) = √2
    ("2sqrt(3)", 2 * sp.sqrt(3)),             # implicit ×
    ("2√3", 2 * sp.sqrt(3)),                  # implicit × before √
    ("√2/4", sp.sqrt(2) / 4),                 # (√2)/4, not √(2/4)
    ("3²", sp.Integer(9)),                    # 3^2
    ("−1", sp.Integer(-1)),                   # U+2212 minus sign
    ("1e-10", R(1, 10**10)),                  # exactly 10^-10, not the binary float
    (".5", R(1, 2)),                          # leading dot
    ("sind(30)", R(1, 2)),                    # sin 30° = 1/2
    ("sin(pi/6)", R(1, 2)),                   # sin(π/6) = 1/2
    ("cos(60°)", R(1, 2)),                    # 60° = π/3, cos = 1/2
    ("acosd(1/2)", sp.Integer(60)),           # arccos(1/2) = 60°
    ("2pi", 2 * pi),                          # implicit × before a constant
    ("(1+2)(3+4)", sp.Integer(21)),           # 3 · 7
    ("-2^2", sp.Integer(-4)),                 # unary minus binds looser than ^: -(2^2)
    ("2^-1", R(1, 2)),                        # 2^(-1)
    ("30%", R(3, 10)),                        # 30/100
    ("cbrt(-8)", sp.Integer(-2)),             # real cube root: (-2)^3 = -8
    ("2×3", sp.Integer(6)),                   # U+00D7 times
    ("2·3", sp.Integer(6)),                   # U+00B7 middle dot
    ("6÷4", R(3, 2)),                         # U+00F7 division: 6/4 = 3/2
    ("π", pi),                                # U+03C0
    ("2π", 2 * pi),                           # implicit × before π
    ("π/2", pi / 2),
    # more rows from the documented syntax
    ("3(1+2)", sp.Integer(9)),                # 3 · 3
    ("2,5", R(5, 2)),
    ("1.5e3", sp.Integer(1500)),              # 1.5 · 1000
    ("2³", sp.Integer(8)),
    ("∛27", sp.Integer(3)),                   # 3^3 = 27
    ("√(2)", sp.sqrt(2)),
    ("√(8)", 2 * sp.sqrt(2)),                 # √8 = √(4·2) = 2√2
    ("e", sp.E),
    ("atan(1)", pi / 4),                      # tan(π/4) = 1
    ("arctan(1)", pi / 4),
    ("atand(1)", sp.Integer(45)),
    ("tand(45)", sp.Integer(1)),
    ("asind(1/2)", sp.Integer(30)),           # sin 30° = 1/2
    ("abs(-3)", sp.Integer(3)),
    ("4^(1/2)", sp.Integer(2)),
    ("2**3", sp.Integer(8)),
    ("  7 ", sp.Integer(7)),                  # surrounding blanks
    ("1–2", sp.Integer(-1)),                  # U+2013 en dash as minus
    ("2^3^2", sp.Integer(512)),               # right associative: 2^(3^2) = 2^9
    ("-3^2+10", sp.Integer(1)),               # -(9) + 10
    ("1/2/2", R(1, 4)),                       # left associative: (1/2)/2
    ("10-2-3", sp.Integer(5)),                # left associative: (10-2)-3
    ("cos(pi)", sp.Integer(-1)),
    ("sqrt(3)/3", sp.sqrt(3) / 3),
    ("0.25", R(1, 4)),
    ("0.1", R(1, 10)),                        # not 0.1000000000000000055…
    ("12.50%", R(1, 8)),                      # 12.5/100 = 1/8
    ("sqrt(2,3)", sp.sqrt(R(23, 10))),        # decimal comma: √2.3 = √(23/10), not two arguments
    ("2e", 2 * sp.E),                         # "e" without digits is the constant: 2·e
]


@pytest.mark.parametrize("text, expected", ACCEPTED, ids=[t for t, _ in ACCEPTED])
def test_accepted(text, expected):
    got = parse(text)
    assert isinstance(got, sp.Expr)
    assert not got.has(sp.Float), f"{text!r} gave an inexact number {got}"
    assert same(got, expected), f"{text!r}: expected {expected}, got {got}"


# --------------------------------------------------------------------------- refused
_DEEP = "(" * 10000 + "1" + ")" * 10000
_MEGA = "1+" * 500_000 + "1"               # about 1 MB

# (text, acceptable offsets: the offending character(s), words expected in the reason)
REFUSED = [
    ("__import__('os').system('x')", {0, 10, 11}, ""),      # unknown name, or the quote
    ("().__class__", {0, 1, 2}, ""),                         # empty parens or the dot
    ("a.b", {0, 1}, ""),                                     # unknown name a, or the dot
    ("lambda: 1", {0, 6}, ""),                               # unknown name, or the colon
    ("x", {0}, "x"),                                         # unknown name
    ("factorial(10^10)", {0}, "factorial"),                  # unknown function
    ("9^9^9^9", {0, 1, 2, 3}, "large"),                      # 9^(9^(9^9)): 9^387420489
    ("((9^9)^9999)^9999", {0, 1, 2, 5, 6}, "large"),         # (387420489)^9999 ≈ 10^85870
    (_DEEP, {0, 40}, ""),                                    # too long, or too deep
    (_MEGA, {0, 1000}, "long"),                              # 1 MB
    ("1+\x002", {2}, "NUL"),                                 # NUL byte at index 2
    ("1+\u202e2", {2}, "U+202E"),                            # right-to-left override
    ("1\u200b+2", {1}, "U+200B"),                            # zero-width space
    ("1/0", {1, 2}, "zero"),                                 # the divisor (or the /)
    ("sqrt(-1)", {0, 4, 5}, "negative"),                     # the argument
    ("2 3", {2}, ""),                                        # the second number
    ("", {0}, "empty"),
    ("   ", {0}, "empty"),
    ("sqrt 2", {0, 5}, "sqrt"),                              # function without parentheses
    ("sin(10^300)", {0, 3, 4}, "large"),                     # angle 10^300
    # more refusals
    (")(", {0, 1}, ""),
    ("1e400", {0}, ""),                                      # 10^400 beyond the bound
    ("10^301", {0, 2}, "large"),                             # 10^301 > 10^300
    ("sqrt(2;3)", {6}, ""),                                  # one argument only
    ("abs", {0}, ""),
    ("1..2", {1, 2}, ""),
    ("0^-1", {0, 1}, ""),                                    # 1/0
    ("0^0", {0, 1}, ""),
    ("tan(90°)", {0, 3, 4}, ""),                             # tan(π/2) is undefined
    ("acos(2)", {0, 4, 5}, ""),                              # |2| > 1
    ("asind(-1.5)", {0, 5, 6}, ""),
    ("√", {0}, ""),
    ("√x", {0, 1}, ""),
    ("_n0", {0}, ""),                                        # the parser's own placeholders
    ("_pct", {0}, ""),
    ("_deg", {0}, ""),
    ("__builtins__", {0}, ""),
    ("sqrt.__globals__", {0, 4}, ""),
    ("[1]", {0}, ""),
    ("1 if 1 else 2", {0, 2}, ""),
    ("1<2", {1}, ""),
    ("2@3", {1}, ""),
    ("'1'", {0}, ""),
    ("1;2", {1}, ""),
    ("1\n2", {2}, ""),                                       # two numbers in a row
    ("e^1000", {0, 1}, "large"),                             # e^1000 ≈ 10^434
]


@pytest.mark.parametrize("text, offsets, words", REFUSED,
                         ids=[repr(t[:30]) for t, _, _ in REFUSED])
def test_refused(text, offsets, words):
    elapsed = []
    for _ in range(3):          # the best of three: the parser's cost, not a scheduling hiccup
        t0 = time.perf_counter()
        with pytest.raises(ExpressionError) as info:
            parse(text)
        elapsed.append(time.perf_counter() - t0)
    elapsed = min(elapsed)
    err = info.value
    assert elapsed < 0.05, f"took {elapsed * 1000:.1f} ms"
    assert 0 <= err.offset <= len(text)
    assert err.offset in offsets, f"offset {err.offset} ({err.reason}); expected one of {sorted(offsets)}"
    assert err.reason and isinstance(err.reason, str)
    assert words.lower() in err.reason.lower(), err.reason
    # the message and the caret pointer never fail and show no control characters
    line, caret = err.pointer().split("\n")
    assert all(c.isprintable() for c in line)
    assert caret.endswith("^")


@pytest.mark.parametrize("text", ["2^", "1+", "2*", "3-", "10/"])
def test_trailing_operator_offset(text):
    # "2^": the operand is missing at the end: the offset should be the operator (len-1)
    # or the end of the text (len), not the first character
    with pytest.raises(ExpressionError) as info:
        parse(text)
    assert info.value.offset in {len(text) - 1, len(text)}, info.value.offset


def test_non_text_refused():
    for bad in (None, 3, 2.5, b"1+1", ["1"]):
        with pytest.raises(ExpressionError):
            parse(bad)


@pytest.mark.parametrize("text", ["(-8)^(1/3)", "(-1)^(1/3)", "(-2)^(2/3)"])
def test_fractional_power_of_negative_is_real_or_refused(text):
    # principal value of (-8)^(1/3) is 1 + i√3: not real. Accept only a real answer or a refusal.
    try:
        v = parse(text)
    except ExpressionError:
        return
    assert v.is_extended_real is True, f"{text!r} gave the non-real {v}"


# --------------------------------------------------------------------------- never evaluates
FORBIDDEN_CALLS = ("sympify", "parse_expr", "eval", "exec")


def _solver_sources():
    files = sorted((ROOT / "solver").rglob("*.py"))
    assert files
    return files


def _strip_comments(src: str) -> str:
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type == tokenize.COMMENT:
            continue
        out.append(tok)
    return tokenize.untokenize(out)


def test_no_eval_sympify_parse_expr_in_solver():
    """grep solver/**/*.py for sympify( parse_expr( eval( exec( outside comments."""
    pattern = re.compile(r"\b(" + "|".join(FORBIDDEN_CALLS) + r")\s*\(")
    hits = []
    for f in _solver_sources():
        code = _strip_comments(f.read_text(encoding="utf-8"))
        for m in pattern.finditer(code):
            hits.append(f"{f.relative_to(ROOT)}: {m.group(0)}")
    assert not hits, hits


def test_no_dangerous_names_in_solver_code():
    """The same at the token level (strings and comments dropped): not even a reference."""
    names = {"sympify", "parse_expr", "parse_latex", "eval", "exec", "__import__"}
    hits = []
    for f in _solver_sources():
        toks = list(tokenize.generate_tokens(io.StringIO(f.read_text(encoding="utf-8")).readline))
        for k, tok in enumerate(toks):
            if tok.type != tokenize.NAME:
                continue
            nxt = toks[k + 1].string if k + 1 < len(toks) else ""
            prev = toks[k - 1].string if k else ""
            if tok.string in names:
                hits.append(f"{f.relative_to(ROOT)}:{tok.start[0]}: {tok.string}")
            elif tok.string == "S" and nxt == "(":            # sp.S(...) is sympify
                hits.append(f"{f.relative_to(ROOT)}:{tok.start[0]}: S(")
            elif tok.string == "compile" and nxt == "(" and prev != ".":   # builtin compile
                hits.append(f"{f.relative_to(ROOT)}:{tok.start[0]}: compile(")
    assert not hits, hits


def test_parse_runs_without_eval(monkeypatch):
    """At run time too: eval, exec and sympy's string parser are never reached."""
    def boom(*a, **k):
        raise AssertionError("evaluated text")
    import sympy.parsing.sympy_parser as sympy_parser
    monkeypatch.setattr(builtins, "eval", boom)
    monkeypatch.setattr(builtins, "exec", boom)
    monkeypatch.setattr(sympy_parser, "parse_expr", boom)
    for text, expected in ACCEPTED:
        assert same(parse(text), expected)
    for text, _, _ in REFUSED:
        with pytest.raises(ExpressionError):
            parse(text)


# --------------------------------------------------------------------------- property tests
TIME_LIMIT = 0.5
_max_seen = {"text": 0.0, "tree": 0.0}


def _timed_parse(text: str, kind: str):
    t0 = time.perf_counter()
    try:
        result = parse(text)
    except ExpressionError as err:
        result = err
    elapsed = time.perf_counter() - t0
    _max_seen[kind] = max(_max_seen[kind], elapsed)
    assert elapsed < TIME_LIMIT, f"{text!r} took {elapsed:.3f} s"
    if isinstance(result, ExpressionError):
        assert 0 <= result.offset <= len(text)
        assert result.reason
        str(result)
        result.pointer()
    else:
        assert isinstance(result, sp.Expr) and result.is_number
        assert not result.has(sp.nan, sp.zoo, sp.oo, -sp.oo, sp.Float)
    return result


PARSER_ALPHABET = list("0123456789+-*/^()., %°√∛²³πe×·÷−") + ["sin", "cos", "sqrt", "pi", "acosd",
                                                               "cbrt", "abs", "tand", " "]


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(st.text(max_size=120),
                 st.lists(st.sampled_from(PARSER_ALPHABET), max_size=60).map("".join)))
def test_random_text_only_expression_error(text):
    _timed_parse(text, "text")


# a small grammar: each node is (text, thunk building the expected sympy value directly)
_FUNCS = {
    "sqrt": sp.sqrt, "cbrt": lambda x: sp.sign(x) * sp.cbrt(sp.Abs(x)), "abs": sp.Abs,
    "sin": sp.sin, "cos": sp.cos, "tan": sp.tan,
    "sind": lambda x: sp.sin(x * pi / 180), "cosd": lambda x: sp.cos(x * pi / 180),
    "atan": sp.atan, "asin": sp.asin, "acos": sp.acos, "acosd": lambda x: sp.acos(x) * 180 / pi,
}
_BINOPS = {
    "+": lambda a, b: a + b, "-": lambda a, b: a - b, "−": lambda a, b: a - b,
    "*": lambda a, b: a * b, "×": lambda a, b: a * b, "·": lambda a, b: a * b, "": lambda a, b: a * b,
    "/": lambda a, b: a / b, "÷": lambda a, b: a / b, "^": lambda a, b: a ** b,
}

_leaf = st.one_of(
    st.integers(0, 30).map(lambda n: (str(n), lambda n=n: sp.Integer(n))),
    st.tuples(st.integers(0, 99), st.integers(0, 99), st.sampled_from(".,")).map(
        lambda t: (f"{t[0]}{t[2]}{t[1]:02d}", lambda t=t: R(t[0] * 100 + t[1], 100))),
    st.sampled_from([("pi", lambda: pi), ("π", lambda: pi), ("e", lambda: sp.E),
                     ("1e-3", lambda: R(1, 1000)), (".5", lambda: R(1, 2))]),
)


def _extend(children):
    binop = st.tuples(children, st.sampled_from(sorted(_BINOPS)), children).map(
        lambda t: (f"({t[0][0]}){t[1]}({t[2][0]})",
                   lambda t=t: _BINOPS[t[1]](t[0][1](), t[2][1]())))
    func = st.tuples(st.sampled_from(sorted(_FUNCS)), children).map(
        lambda t: (f"{t[0]}({t[1][0]})", lambda t=t: _FUNCS[t[0]](t[1][1]())))
    unary = children.map(lambda c: (f"-({c[0]})", lambda c=c: -c[1]()))
    postfix = st.tuples(children, st.sampled_from(["%", "²", "°"])).map(
        lambda t: (f"({t[0][0]}){t[1]}",
                   lambda t=t: {"%": lambda v: v / 100, "²": lambda v: v ** 2,
                                "°": lambda v: v * pi / 180}[t[1]](t[0][1]())))
    return st.one_of(binop, func, unary, postfix)


_trees = st.recursive(_leaf, _extend, max_leaves=12)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_trees)
def test_random_expression_trees(tree):
    text, expected = tree
    got = _timed_parse(text, "tree")
    if isinstance(got, ExpressionError):
        return
    # accepted: the value is the one the tree describes (checked numerically, 30 digits)
    want = expected()
    if got == want:
        return
    g, w = complex(sp.N(got, 30)), complex(sp.N(want, 30))
    assert abs(g - w) <= 1e-12 * max(1.0, abs(w)), f"{text!r}: got {got}, expected {want}"


def test_timing_summary():
    # loose: the per-input bound is asserted inside the property tests
    assert all(t < TIME_LIMIT for t in _max_seen.values()), _max_seen
