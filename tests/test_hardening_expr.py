"""Issue 10, bounded cost of exact numbers: every hostile number is refused or evaluated
quickly, and a decimal shown next to an exact value is right to its digits."""

import math

import pytest
import sympy as sp

from solver.errors import ExpressionError
from solver.expr import evaluate, parse
from solver.numeric import is_zero_exact, to_float

from hostile import cold_seconds

POWER_BOMBS = [
    "((1+10^-300)^4)^10000*10^13",          # the audit's: near 1, so the log bound let it through
    "(1+10^-300)^10000",
    "((1+2*10^-300)^4)^10000",
    "(1.0001)^10000",                        # 10001^10000 / 10000^10000: 133,000 bits
    "((1+10^-300)^4)^(10000/3)",
    "((1+10^-300)*sqrt(2))^5000",
]


@pytest.mark.parametrize("text", POWER_BOMBS)
@pytest.mark.parametrize("reader", [parse, evaluate])
def test_power_near_one_is_refused_quickly(text, reader):
    def run():
        with pytest.raises(ExpressionError, match="too large|too many digits"):
            reader(text)
    assert cold_seconds(run) < 0.2          # was 16.7 s per answer


CANCELLING = "1/(sqrt(2)+sqrt(3)-sqrt(5+2*sqrt(6))+10^-300)"   # √2 + √3 = √(5 + 2√6): the divisor is 10^-300


def test_cancelling_radicals_are_fast_and_their_decimal_is_right():
    assert cold_seconds(lambda: parse(CANCELLING)) < 0.3     # was 1.7–2.7 s
    assert cold_seconds(lambda: evaluate(CANCELLING)) < 0.3
    assert evaluate(CANCELLING).value == pytest.approx(1e300, rel=1e-15)   # was -2.27e133
    assert to_float(parse(CANCELLING)) == pytest.approx(1e300, rel=1e-15)


def test_the_divisor_alone_is_ten_to_minus_300_not_noise():
    x = sp.sqrt(2) + sp.sqrt(3) - sp.sqrt(5 + 2 * sp.sqrt(6))
    assert is_zero_exact(x)
    assert to_float(x) == 0.0
    assert to_float(x + sp.Rational(1, 10**300)) == 1e-300


def test_the_worked_solution_prints_the_right_decimal():
    from support import make_problem
    from solver import solve
    from solver.report.text import render_text
    p = make_problem({"normal": [0, 0, 1], "kd": 2, "lights": [{"intensity": CANCELLING, "direction": [0, 0, 1]}]})
    text = render_text(solve(p), "en")
    assert "2·10³⁰⁰" in text and "8.41" not in text     # I = kd · I_L = 2·10^300, as the page prints powers


@pytest.mark.parametrize("text", [
    "1/(cos(pi/2)*10^20)",       # cos(π/2) is 6e-17 in floats: the exact reading divides by zero
    "1/((sqrt(2)*sqrt(2)-2)*10^20)",
    "1/(sin(pi)*10^30)",
    "1/((0.3-0.1-0.2)*10^20)",
])
def test_float_reading_agrees_with_the_exact_one_on_a_zero_divisor(text):
    with pytest.raises(ExpressionError, match="division by zero"):
        parse(text)
    with pytest.raises(ExpressionError, match="division by zero"):
        evaluate(text)


@pytest.mark.parametrize("text, value", [
    ("(7+sqrt(2))/4", (7 + math.sqrt(2)) / 4),
    ("sqrt(10^300+1)-10^150", 5e-151),       # cancels in floats to 0; exactly 1/(2·10^150) to 1e-300 relative
    ("0.3-0.1-0.2", 0.0),
    ("cos(pi/3)", 0.5),
    ("2^900/2^899", 2.0),
    ("(1+10^-300)^3", 1.0),
])
def test_float_reading_is_the_exact_value(text, value):
    assert evaluate(text).value == pytest.approx(value, rel=1e-12, abs=0)


def test_every_exact_intermediate_is_bounded_not_only_the_result():
    # 4000-bit rationals multiplied: each factor within the bound, the product not
    with pytest.raises(ExpressionError, match="too many digits"):
        parse("(1+10^-300)^4*(1+10^-300)^4*sqrt(2)")


def test_power_bomb_through_error_carried_forward_is_bounded():
    from pathlib import Path
    from solver import load_problem
    from solver.grading import Grader
    problem = load_problem(Path(__file__).parent.parent / "problems" / "lambert-abc.toml")
    answers = {"cos.1": "((1+3*10^-300)^4)^10000", "I": "2,1036"}
    result = {}
    assert cold_seconds(lambda: result.update(Grader("en").grade(problem, answers))) < 2.0   # was ~16 s per row
    assert result["cos.1"].verdict == "invalid"
    assert result["I"].verdict == "correct"


def test_power_bomb_in_a_problem_file_is_refused_at_load_quickly():
    from solver.errors import ProblemError
    from support import make_problem

    def load():
        with pytest.raises(ProblemError, match=r"kd.*too many digits"):
            make_problem({"normal": [0, 0, 1], "kd": "((1+10^-300)^4)^10000*10^13",
                          "lights": [{"intensity": 1, "direction": [0, 0, 1]}]})
    assert cold_seconds(load) < 0.3          # was 17 s, paid by grade on every run


def test_a_long_face_name_answer_costs_linear_time():
    from pathlib import Path
    from solver import load_problem
    from solver.grading import Grader
    problem = load_problem(Path(__file__).parent.parent / "problems" / "backface-pyramid-p555.toml")
    grader = Grader("en")
    grader.grade(problem, {"visible": "AED"})           # the solution itself is not what is timed

    def grade(n):
        return lambda: grader.grade(problem, {"visible": "ABCDE" * (n // 5)})
    # one 2,000-letter name: 110 ms with the quadratic rotation check
    assert cold_seconds(grade(2000)) < 0.03
    # a name the problem has no face of is a wrong member of the set (issue 17), not unreadable
    assert grader.grade(problem, {"visible": "ABCDE" * 400})["visible"].verdict == "incorrect"
    # a rotation or reversal of a real face still names it: AED = EDA = DEA
    assert grader.grade(problem, {"visible": "EDA, CDE, ABE"})["visible"].verdict == "correct"


# --- the float reading and the exact reading agree on what an answer is ------------------------

from hypothesis import example, given, settings, strategies as st  # noqa: E402

ATOMS = st.sampled_from(["0", "1", "2", "3", "0.1", "0,5", "2.1036", "1e-10", "10^-300", "10^300", "sqrt(2)",
                         "sqrt(3)", "sqrt(6)", "pi", "e", "cos(pi/2)", "sin(pi)", "tan(pi/4)", "sind(30)", "1/3"])


def _combine(parts):
    a, op, b = parts
    return f"({a}){op}({b})"


EXPRESSIONS = st.recursive(ATOMS, lambda inner: st.tuples(inner, st.sampled_from(["+", "-", "*", "/", "^"]), inner)
                           .map(_combine), max_leaves=6)


@settings(max_examples=300, deadline=None)
@given(EXPRESSIONS)
@example("(1)^((10^-300)-(1))")     # a tiny term absorbed by a subtraction: found by hypothesis
@example("((0)-(1))^(tan(pi/4))")   # −1 exactly; tan(π/4) is 0.999… in floats: found by hypothesis (issue 19)
def test_float_and_exact_readings_agree(text):
    try:
        exact = parse(text)
    except ExpressionError:
        exact = None
    try:
        quick = evaluate(text).value
    except ExpressionError:
        quick = None
    assert (exact is None) == (quick is None), (text, exact, quick)
    if exact is not None:
        assert quick == pytest.approx(to_float(exact), rel=1e-9, abs=1e-300), text
