"""Students' answers as text: numbers, angles, vectors, face sets, orders, tables (tracker issue 4).

Two levels: the parsers of :mod:`solver.grading.answers` (what a text *means*), and the
Grader (what verdict the text earns). Every expected value is worked out by hand in the
comment of its row and written as a Python float or tuple; nothing here evaluates text.
Every parse failure must be an *invalid* verdict whose feedback gives the 1-based
position of the offending character ("at character N" / "tại ký tự N").
"""

from __future__ import annotations

import math
import re
import unicodedata
from pathlib import Path

import pytest

from solver import AnswerParseError, load_problem, parse_problem
from solver.grading import Grader, VERDICTS
from solver.grading import answers as A

ROOT = Path(__file__).resolve().parents[1]
S2, S3 = math.sqrt(2), math.sqrt(3)
LAMBERT_I = (7 + S2) / 4          # 2.1035533905932737, the slides' Lambert example


def bundled(name: str):
    return load_problem(ROOT / "problems" / f"{name}.toml")


def inline(text: str):
    return parse_problem(text, "<test>")


TITLE = 'title = { vi = "bài tập", en = "exercise" }\n'

# a = (1, 0, 0), b = (1, √3, 0): |a| = 1, |b| = 2, a·b = 1, cos = 1/2, angle 60°.
VECTORS_60 = inline('id = "v60"\ntopic = "vectors"\n' + TITLE + '[given]\na = [1, 0, 0]\nb = [1, "sqrt(3)", 0]\n')

# The back-face pyramid of course/NOTES.md seen from P(5, 5, 5): visible AED, CDE, ABE.
PYRAMID = bundled("backface-pyramid-p555")
LAMBERT = bundled("lambert-abc")
VECTORS = bundled("vectors-slides-operations")   # a = (1, 2, 2), b = (2, −1, 2)

# Depth sorting: P rises from z = 1 to z = 6 (average z 7/2), Q is flat at z = 4 (average 4).
# Sorted by average z, far to near (decreasing z): Q, P. The overlap tests put P first: P, Q.
DEPTHSORT = inline('id = "ds"\ntopic = "depthsort"\n' + TITLE + '[given]\n'
                   'polygons = { P = [[0, 0, 1], [10, 0, 6], [10, 2, 6], [0, 2, 1]], '
                   'Q = [[8, 0, 4], [10, 0, 4], [10, 2, 4], [8, 2, 4]] }\n')

# A 4 x 4 depth buffer: square P at z = 5 over x, y in [0, 2]; the tilted square Q with
# corners (1,1,2), (3,1,4), (3,3,6), (1,3,4): its plane is z = x + y (A = -4, B = -4, C = 4, D = 0).
# Rows by y (y = 0 first), cells by x; smaller z is nearer; 'max' where nothing is drawn:
#   y = 0:  5   5   5   max        (Q starts at y = 1; P covers x ≤ 2)
#   y = 1:  5   2   3   4          (Q: z = x + 1; at x = 0 only P)
#   y = 2:  5   3   4   5          (Q: z = x + 2 < 5 for x = 1, 2; at x = 3 Q gives 5)
#   y = 3:  max 4   5   6          (only Q: z = x + 3 for x ≥ 1)
ZBUFFER = inline('id = "zb"\ntopic = "zbuffer"\n' + TITLE + '[given]\n'
                 'points = { A = [0, 0, 5], B = [2, 0, 5], C = [2, 2, 5], D = [0, 2, 5] }\n'
                 'surfaces = { P = "ABCD", Q = [[1, 1, 2], [3, 1, 4], [3, 3, 6], [1, 3, 4]] }\n'
                 'pixels = [[1, 1]]\nraster = { x = [0, 3], y = [0, 3] }\n')

_POS = re.compile(r"(?:at character|tại ký tự) (\d+)")


def position(feedback: str) -> int:
    """The 1-based character position an *invalid* feedback reports."""
    m = _POS.search(feedback)
    assert m, f"no position in feedback: {feedback!r}"
    return int(m.group(1))


@pytest.fixture(scope="module")
def en():
    return Grader("en")


@pytest.fixture(scope="module")
def vi():
    return Grader("vi")


# --- numbers ---------------------------------------------------------------------------------

NUMBERS = [
    # text, value, exact_form, half_ulp (half a unit in the last written place of a lone decimal)
    ("2.1036", 2.1036, False, 5e-5),
    ("2,1036", 2.1036, False, 5e-5),                 # decimal comma
    ("(7+sqrt(2))/4", LAMBERT_I, True, None),         # exact form: no decimal literal
    ("7/4+√2/4", LAMBERT_I, True, None),              # √ binds to the number after it: √2/4 = sqrt(2)/4
    ("1.75 + 0.354", 2.104, False, None),             # an expression: no single last place
    ("2^0.5", S2, False, None),                       # 0.5 is a decimal literal
    ("2sqrt(3)", 2 * S3, True, None),                 # implicit product
    ("2√3", 2 * S3, True, None),
    ("−2", -2.0, True, None),                         # U+2212 minus sign
    ("2×3", 6.0, True, None),
    (".5", 0.5, False, 0.05),
    ("1e-3", 0.001, False, 0.0005),
    ("44.44%", 0.4444, False, None),                  # percent: /100
    ("50%", 0.5, True, None),
    ("  2.5  ", 2.5, False, 0.05),                    # surrounding blanks are not part of the answer
]


@pytest.mark.parametrize("text,value,exact_form,half_ulp", NUMBERS, ids=[r[0] for r in NUMBERS])
def test_number_parsing(text, value, exact_form, half_ulp):
    n = A.number(text)
    assert isinstance(n, A.Number)
    assert math.isclose(n.value, value, rel_tol=1e-12, abs_tol=1e-15)
    assert n.exact_form is exact_form
    if half_ulp is None:
        assert n.half_ulp is None
    else:
        assert math.isclose(n.half_ulp, half_ulp, rel_tol=1e-9)


@pytest.mark.parametrize("text", ["2.1036", "2,1036", "(7+sqrt(2))/4", "7/4+√2/4", "1.75 + 0.354",
                                  "2.10355", "sqrt(2)/4 + 7/4", "(7 + 2^0.5)/4"])
def test_numbers_graded_correct_on_the_lambert_example(en, text):
    # I = (7 + √2)/4 ≈ 2.103553; 1.75 + 0.354 = 2.104 is within 0.1 % (an expression has no
    # "digits written" to check); 2.10355 is right to its last place.
    r = en.grade_part(LAMBERT, "I", text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


@pytest.mark.parametrize("text", ["undefined", "không xác định", "Undefined.", "KXĐ"])
def test_undefined_words(text):
    assert isinstance(A.number(text), A.UndefinedAnswer)


def test_degree_sign_on_an_angle_part_means_degrees_as_written():
    assert A.number("60°", angle=True).value == 60.0
    assert A.number("60 °", angle=True).value == 60.0
    # elsewhere ° converts to radians: 60° = π/3
    assert math.isclose(A.number("60°").value, math.pi / 3, rel_tol=1e-12)


@pytest.mark.parametrize("part,text", [
    ("angle_deg", "60°"), ("angle_deg", "60"), ("angle_deg", "60.0°"), ("angle_deg", "60 °"),
    ("cos", "50%"), ("cos", "0.5"), ("cos", "1/2"), ("cos", "0,5"),
])
def test_percent_and_degree_signs(en, part, text):
    # a = (1, 0, 0), b = (1, √3, 0): cos = 1/2, angle 60°
    r = en.grade_part(VECTORS_60, part, text)
    assert r.verdict == "correct", r


def test_degree_sign_on_the_slides_vectors():
    # cos θ = 4/9, θ = acos(4/9) = 63.6122°: 63.61° is right to its last place
    assert Grader("en").grade_part(VECTORS, "angle_deg", "63.61°").verdict == "correct"


# --- vectors ---------------------------------------------------------------------------------

VECTORS_OK = [
    ("(1, 1, 1)", (1, 1, 1)),
    ("[1;1;1]", (1, 1, 1)),
    ("(0,58; 0,58; 0,58)", (0.58, 0.58, 0.58)),       # ';' separates, so ',' is a decimal comma
    ("(1,1,1)/sqrt(3)", (1 / S3,) * 3),
    ("2(1, 0, 0)", (2, 0, 0)),
    ("2*(1, 2, 3)", (2, 4, 6)),
    ("(1, 2, 3)*2", (2, 4, 6)),
    ("(1 2 3)", (1, 2, 3)),
    ("<1, 2, 3>", (1, 2, 3)),
    ("(sqrt(2); -1/2; 3)", (S2, -0.5, 3)),
    ("(0.5, (1+2), 3)", (0.5, 3, 3)),                 # commas inside parentheses do not split
]


@pytest.mark.parametrize("text,value", VECTORS_OK, ids=[r[0] for r in VECTORS_OK])
def test_vector_parsing(text, value):
    v = A.vector(text, 3)
    assert isinstance(v, A.Vector)
    assert len(v.components) == 3
    for c, e in zip(v.components, value):
        assert math.isclose(c.value, e, rel_tol=1e-12, abs_tol=1e-15)


@pytest.mark.parametrize("text", ["(1, 1, 1)", "[1;1;1]", "(0,58; 0,58; 0,58)", "(1,1,1)/sqrt(3)", "(2; 2; 2)"])
def test_vectors_graded_correct_as_the_lambert_normal(en, text):
    # N = AB × AC = (1, 1, 1); a normal: any positive multiple is right (0.58·(1,1,1) too)
    r = en.grade_part(LAMBERT, "N", text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


@pytest.mark.parametrize("g", ["en", "vi"])
def test_ambiguous_commas_are_invalid_and_explain_the_semicolon(g):
    text = "(0,58,1,0,58)"          # (0,58; 1; 0,58), (0; 58,1; 0,58), (0,58; 1,0; 58) …?
    with pytest.raises(AnswerParseError) as err:
        A.vector(text, 3)
    assert "';'" in err.value.reason and "(0,58; 0,58; 0,58)" in err.value.reason
    r = Grader(g).grade_part(LAMBERT, "N", text)
    assert (r.verdict, r.score) == ("invalid", 0.0)
    assert ";" in r.feedback
    assert 1 <= position(r.feedback) <= len(text)
    # it points inside the brackets (the components), not at something outside them
    assert position(r.feedback) == 2


def test_ambiguous_commas_explained_in_vietnamese():
    r = Grader("vi").grade_part(LAMBERT, "N", "(0,58,1,0,58)")
    assert "ambiguous" not in r.feedback and "separate" not in r.feedback


@pytest.mark.parametrize("text, comps", [
    ("(0,577, 0,577, 0,577)", (0.577, 0.577, 0.577)),     # six pieces, three components: pairs only
    ("(0,577,0,577,0,577)", (0.577, 0.577, 0.577)),
    ("0,58, 0,58, 0,58", (0.58, 0.58, 0.58)),             # without brackets too
    ("(3,0, 1,0, 4,0)", (3.0, 1.0, 4.0)),
    ("(−0,6, 0,8, 0,0)", (-0.6, 0.8, 0.0)),
])
def test_decimal_commas_and_comma_separators_read_when_one_split_fits(text, comps):
    v = A.vector(text, 3)
    assert tuple(c.value for c in v.components) == comps and v.commas == ""


def test_a_comma_split_with_unequal_decimals_is_read_when_it_is_the_only_one_and_said():
    # "0,58, 1, 0,58": the digits right after a comma are its decimals; " 1" (after a space) is
    # not, so one grouping only exists: (0,58; 1; 0,58); its decimals differ, so the teacher sees it
    v = A.vector("(0,58, 1, 0,58)", 3)
    assert [c.value for c in v.components] == [0.58, 1.0, 0.58] and v.commas == "(0,58; 1; 0,58)"
    r = Grader("vi").grade_part(LAMBERT, "N", "(0,58, 1, 0,58)")
    assert r.verdict == "incorrect" and "(0,58; 1; 0,58)" in r.review, r
    # (1,25,3) has three pieces for three components: read as written, no decimal comma
    assert [c.value for c in A.vector("(1,25,3)", 3).components] == [1.0, 25.0, 3.0]
    # two groupings of unequal decimals: (1,25; 3) or (1; 25,3): refused
    with pytest.raises(AnswerParseError):
        A.vector("(1,25,3)", 2)


def test_vector_of_the_wrong_length_is_invalid(en):
    r = en.grade_part(LAMBERT, "N", "(1, 1)")
    assert r.verdict == "invalid" and "3" in r.feedback


# --- face sets -------------------------------------------------------------------------------

VISIBLE_FORMS = ["AED, CDE, ABE", "ABE, AED, CDE", "CDE;ABE;AED", "abe aed cde", "{ABE, CDE, AED}",
                 "[AED; CDE; ABE]", "ABE và CDE và AED", "ABE and CDE and AED", "ABE/CDE/AED",
                 "ABE | CDE | AED", "EAD, CDE, ABE", "ead, dec, bea", "ADE, CDE, ABE"]


@pytest.mark.parametrize("text", VISIBLE_FORMS)
def test_face_sets_in_any_order_separator_and_case(en, text):
    # visible: AED, CDE, ABE; a face may be named by any rotation (EAD) or reversal (ADE) of its vertices
    r = en.grade_part(PYRAMID, "visible", text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


@pytest.mark.parametrize("text", ["BCE, ADCB", "ADCB BCE", "bce; adcb", "ECB, DCBA", "BCE, ABCD", "CEB; BADC"])
def test_hidden_faces_in_any_form(en, text):
    r = en.grade_part(PYRAMID, "hidden", text)
    assert r.verdict == "correct", r


def test_names_keep_the_order_written():
    assert A.names("ABE, AED").items == ("ABE", "AED")
    assert A.names("ABE và AED").items == ("ABE", "AED")
    assert A.names(" [ABE; AED] ").items == ("ABE", "AED")


@pytest.mark.parametrize("text", ["", "∅", "{}", "none", "không có", "rỗng"])
def test_empty_set(text, en):
    assert A.names(text).items == ()
    if text:   # an empty answer is *missing*, not an empty set
        assert en.grade_part(PYRAMID, "edge_on", text).verdict == "correct"


# --- orders ----------------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["S2, S1", "S2 > S1", "S2 → S1", "S2 -> S1", "S2; S1", "S2 S1", "S2>S1"])
def test_orders_parse_in_the_order_written(text):
    assert A.names(text).items == ("S2", "S1")


@pytest.mark.parametrize("part,text", [
    ("sorted", "Q, P"), ("sorted", "Q > P"), ("sorted", "Q → P"),
    ("draw_order", "P, Q"), ("draw_order", "P > Q"), ("draw_order", "P → Q"),
])
def test_orders_graded(en, part, text):
    # sorted by average z, far to near: Q (4), P (7/2); drawn after the overlap tests: P then Q
    r = en.grade_part(DEPTHSORT, part, text)
    assert r.verdict == "correct", r


def test_orders_ignore_case_like_sets(en):
    assert en.grade_part(DEPTHSORT, "sorted", "q, p").verdict == "correct"


# --- tables ----------------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["1 2 3\n4 5 6", "1,2,3 / 4,5,6", "1 2 3 | 4 5 6", "1 2 3\r\n4 5 6\n",
                                  "1 2 3; 4 5 6", "1, 2, 3 / 4, 5, 6"])
def test_tables_rows_and_cells(text):
    assert A.table(text).rows == (("1", "2", "3"), ("4", "5", "6"))


def test_table_cells_with_decimal_commas():
    # cells separated by spaces: a comma inside a cell is a decimal comma
    assert A.table("0,5 1,5 / 2 3").rows == (("0,5", "1,5"), ("2", "3"))


DEPTH_FORMS = ["5 5 5 max / 5 2 3 4 / 5 3 4 5 / max 4 5 6",
               "5 5 5 max\n5 2 3 4\n5 3 4 5\nmax 4 5 6",
               "5, 5, 5, max | 5, 2, 3, 4 | 5, 3, 4, 5 | max, 4, 5, 6",
               "5 5 5 ∞ / 5 2 3 4 / 5 3 4 5 / inf 4 5 6",
               "5.0 5 5 max / 5 2 3 4 / 5 3 4 5 / max 4 5 6.0"]


@pytest.mark.parametrize("text", DEPTH_FORMS)
def test_depth_table_rows_by_y(en, text):
    r = en.grade_part(ZBUFFER, "depth", text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


def test_depth_table_one_wrong_cell(en):
    # x = 3, y = 3 should be 6: 15 of 16 cells right
    r = en.grade_part(ZBUFFER, "depth", "5 5 5 max / 5 2 3 4 / 5 3 4 5 / max 4 5 7")
    assert r.verdict == "partial" and r.score == pytest.approx(15 / 16)
    assert "x = 3, y = 3" in r.feedback and "6" in r.feedback


def test_depth_table_rows_top_down_is_read_from_the_top(en):
    # the same rows listed from y = 3 down to y = 0: read as rows by y only 4 of 16 cells agree,
    # read from the top row (issue 17: as the paper draws it) all do, and the feedback says so
    r = en.grade_part(ZBUFFER, "depth", "max 4 5 6 / 5 3 4 5 / 5 2 3 4 / 5 5 5 max")
    assert r.verdict == "correct" and "top row" in r.feedback


def test_depth_table_of_the_wrong_shape(en):
    r = en.grade_part(ZBUFFER, "depth", "5 5 5 / 5 2 3 4")
    assert (r.verdict, r.score) == ("incorrect", 0.0)
    assert "4" in r.feedback


def test_frame_table(en):
    r = en.grade_part(ZBUFFER, "frame", "P P P background / P Q Q Q / P Q Q Q / background Q Q Q")
    assert r.verdict == "correct", r


# --- parse failures: invalid, with the position of the offending character -------------------

# (problem, part, text, 1-based position of the offending character), by hand
FAILURES = [
    (LAMBERT, "I", "2.1$", 4),                 # '$'
    (LAMBERT, "I", "  2.1$", 6),               # blanks before count: '$' is the 6th character
    (LAMBERT, "I", "2.1 +* 3", 6),             # '*' after '+'
    (LAMBERT, "I", "2..1", 3),                 # the second '.' starts a second number
    (LAMBERT, "I", "1/0", 3),                  # the divisor
    (LAMBERT, "I", "sqrt(-2)", 6),             # the negative argument
    (LAMBERT, "I", "2 3", 3),                  # a second number with no operator
    (LAMBERT, "I", "2;1", 2),                  # ';' in a number
    (LAMBERT, "I", "x + 1", 1),                # unknown name
    (LAMBERT, "I", "lambda: 1$", 10),          # prose is read past (issue 17); the '$' is no number
    (LAMBERT, "I", "2\u200b.1", 2),            # zero-width space
    (LAMBERT, "I", "\u202e2.1", 1),            # right-to-left override
    (LAMBERT, "I", "1\x002", 2),               # NUL
    (LAMBERT, "I", "2.1)", 4),                 # unbalanced ')'
    (VECTORS, "angle_deg", "  6O°", 4),        # letter O for zero
    (LAMBERT, "N", "(1, 2)", 2),               # 2 components: points at the components
    (LAMBERT, "N", "(1, 2, 3", 1),             # unclosed bracket
    (LAMBERT, "N", "(1,2,3) + 1", 9),          # only /k or *k may follow a vector
    (LAMBERT, "N", "(1,1,1)/0", 9),            # a zero scale: the divisor 0, as in expr (1/0 points at 0)
    (LAMBERT, "N", "1 2 3", 1),                # no brackets, no separators (issue 9 reads "1, 2, 3")
    (PYRAMID, "visible", "ABE, A$D", 7),       # '$' in a face name
    (PYRAMID, "visible", "  ABE, A$D", 9),
    (PYRAMID, "visible", "ABE, AED, (CDE", 11),   # '(' inside the list
]


@pytest.mark.parametrize("problem,part,text,pos", FAILURES, ids=[f"{r[1]}:{r[2]!r}" for r in FAILURES])
def test_parse_failure_points_at_the_offending_character(en, vi, problem, part, text, pos):
    for g in (en, vi):
        r = g.grade_part(problem, part, text)
        assert (r.verdict, r.score) == ("invalid", 0.0), r
        assert position(r.feedback) == pos, r.feedback
        assert r.expected, "an invalid answer still shows the expected answer"


POSITION_BUGS = [
    # A component is parsed on its own, so the offset (and the «…» excerpt) are the
    # component's, not the answer's: '$' is the 9th character of the answer.
    (LAMBERT, "N", "(1; 2; 3$)", 9),
    # The scale after the vector likewise: the '-' under sqrt is the 14th character.
    (LAMBERT, "N", "(1,1,1)/sqrt(-3)", 14),
    # Leading blanks are stripped before the bracket is found: the components start at character 4.
    (LAMBERT, "N", "  (1, 2)", 4),
]


@pytest.mark.parametrize("problem,part,text,pos", POSITION_BUGS, ids=[r[2] for r in POSITION_BUGS])
def test_vector_component_error_position(en, problem, part, text, pos):
    r = en.grade_part(problem, part, text)
    assert r.verdict == "invalid"
    assert position(r.feedback) == pos, r.feedback


def test_parse_errors_carry_the_offset():
    with pytest.raises(AnswerParseError) as err:
        A.number("2.1 +* 3")
    assert err.value.offset == 5 and err.value.text == "2.1 +* 3"
    with pytest.raises(AnswerParseError) as err:
        A.names("ABE, A$D")
    assert err.value.offset == 6


def test_nfd_vietnamese_status_word(en):
    # "khuất" typed with combining marks (NFD, as macOS keyboards send it) is still "hidden"
    nfd = unicodedata.normalize("NFD", "khuất")
    assert nfd != "khuất"
    assert en.grade_part(PYRAMID, "faces.BCE.status", nfd).verdict == "correct"


@pytest.mark.parametrize("text", ["hidden", "Hidden", "khuất", "bị khuất", "  KHUẤT  ", "invisible"])
def test_status_words(en, text):
    assert en.grade_part(PYRAMID, "faces.BCE.status", text).verdict == "correct"


def test_verdicts_are_the_five_of_the_contract():
    assert tuple(VERDICTS) == ("correct", "partial", "incorrect", "invalid", "missing", "error")


@pytest.mark.parametrize("text", [None, "", "   ", "\t\n"])
def test_empty_answer_is_missing(en, text):
    r = en.grade_part(LAMBERT, "I", text)
    assert (r.verdict, r.score, r.max_score) == ("missing", 0.0, 1.0)


def test_unknown_part_is_invalid(en):
    r = en.grade_part(LAMBERT, "Q", "1")
    assert r.verdict == "invalid" and "Q" in r.feedback
