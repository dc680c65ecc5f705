"""Numbers a student can read, for any data (issue 18): an exact form only when a student could
write it, the decimal first otherwise (the exact form folded away); powers as superscripts and
powers of ten as 1·10⁻²⁰; given decimals kept; "−", ";" and the decimal comma in Vietnamese; one
number of decimals per list. Checked by hand-worked values, then on every page of the bundled
problems and of 20 seeded variants of each."""

import re

import pytest
import sympy as sp

from pages import bundled_and_variants, pages, solved, texts
from solver import solve
from solver import parse_problem
from solver.derivation import Table as RasterTable, Undefined
from solver.report import format as fmt
from solver.report.build import build
from support import make_problem

R = sp.Rational


# --- the rules, on values worked out by hand ----------------------------------------------

def test_powers_of_ten_are_written_as_such():
    assert fmt.exact(R(1, 10**20), "vi") == "1·10⁻²⁰"
    assert fmt.exact(-R(1, 10**20), "en") == "−1·10⁻²⁰"
    assert fmt.exact(R(7, 5 * 10**59), "vi") == "1,4·10⁻⁵⁹"          # 7/(5·10⁵⁹) = 1,4·10⁻⁵⁹ exactly
    assert fmt.exact(R(1, 20000000000000000000), "vi") == "5·10⁻²⁰"
    assert fmt.exact(sp.Integer(3 * 10**12), "en") == "3·10¹²"
    assert fmt.exact(R(3, 4), "vi") == "3/4"                           # short fractions stay fractions
    assert fmt.exact(sp.Integer(1152921504606846976), "en") == "1152921504606846976"   # 2⁶⁰: as it is
    # a decimal too small for six places: 10⁻²⁰·√2 ≈ 1,41421·10⁻²⁰
    assert fmt.approx(sp.sqrt(2) / 10**20, "vi") == "1,41421·10⁻²⁰"


def test_a_power_is_a_superscript_never_a_caret():
    # cos θ_B of a variant of gouraud-mesh-two-faces: (101 + 8√101)/√(3737 + (101 + 8√101)²);
    # 101 + 8√101 = 181,3990, squared 32905,6, + 3737 = 36642,6, √ = 191,4225: 0,947636
    x = (101 + 8 * sp.sqrt(101)) / sp.sqrt(3737 + (101 + 8 * sp.sqrt(101)) ** 2)
    text = fmt.exact_form(x, "en")
    assert "^" not in text and "(101 + 8√101)²" in text
    assert fmt.result(x, "vi") == ("≈", "0,947636", "(101 + 8√101)/√(3737 + (101 + 8√101)²)")


def test_exact_forms_past_reading_show_their_decimal():
    # √(2 + √3) = (√6 + √2)/2 = (2,449490 + 1,414214)/2 = 1,931852: a radical inside a radical
    nested = sp.sqrt(2 + sp.sqrt(3))
    assert not fmt.readable(nested)
    assert fmt.exact(nested, "vi") == "1,93185"
    assert fmt.result(nested, "vi") == ("≈", "1,93185", "√(2 + √3)")
    # a fraction with a 7-digit number: 1234567/1000003 = 1,234563…
    big = R(1234567, 1000003)
    assert not fmt.readable(big) and fmt.exact(big, "vi") == "1,23456"
    # short exact forms stay exact, with their decimal after them
    assert fmt.readable((7 + sp.sqrt(2)) / 9)
    assert fmt.result((7 + sp.sqrt(2)) / 4, "vi") == ("=", "(7 + √2)/4 ≈ 2,10355", None)
    # past 40 characters: 1/√5866 + 1/√5867 + … + 1/√5871 (each ≈ 0,013056…)
    long = sum(1 / sp.sqrt(k) for k in range(5866, 5872))
    assert len(fmt.exact_form(long, "en")) > 40 and not fmt.readable(long)
    assert fmt.result(long, "en")[0] == "≈"


def test_a_vector_has_one_number_of_decimals():
    # n̂_M = (9; 3; 76)/√5866, √5866 = 76,589816: 9/76,589816 = 0,117509; 3/… = 0,039170; 76/… = 0,992299
    n = tuple(c / sp.sqrt(5866) for c in (9, 3, 76))
    assert fmt.approx(n, "vi") == "(0,117509; 0,039170; 0,992299)"
    # exact decimals are not padded (nothing is rounded): (0,45; 0,15; 0,8); whole numbers stay whole
    assert fmt.approx((R(9, 20), R(3, 20), R(4, 5)), "vi") == "(0,45; 0,15; 0,8)"
    assert fmt.approx((1 / sp.sqrt(2), 1, 0), "vi") == "(0,707107; 1; 0)"
    assert fmt.approx((R(3, 5), 0, R(4, 5)), "en") == "(0.6, 0, 0.8)"


def test_given_decimals_stay_decimals():
    p = make_problem({"points": {"A": [0, 0, 1], "B": [1, 0, 0], "C": [0, 1, 0]}, "face": "ABC", "kd": 0.25,
                      "lights": [{"intensity": 9, "direction": [0, 0, 1]}]})
    with fmt.given_decimals(p):     # a problem in decimals of 2 places: fractions ending within 2 places too
        assert fmt.exact(R(1, 4), "vi") == "0,25"
        assert fmt.exact(R(-7, 4), "vi") == "−1,75"
        assert fmt.exact(R(1, 3), "vi") == "1/3" and fmt.exact(R(1, 8), "vi") == "1/8"
    assert fmt.exact(R(1, 4), "vi") == "1/4"          # outside the page: the exact fraction
    # k_d = 0,25 in the substitution of the diffuse term: I k_d max(0, cos θ) = 9 · 0,25 · max(0, …)
    doc = build(solve(p), "vi")
    lines = [t for _, t, where in texts(doc) if where == "line"]
    assert any("9 · 0,25 · max(0, " in t for t in lines), lines
    assert not any("1/4" in t for t in lines)


def test_statement_and_steps_keep_a_given_coordinate_decimal():
    # a vertex at x = 10,5 is A(10,5; 0; 0), never (21/2; …), in the statement and the steps
    p = make_problem({"points": {"A": [10.5, 0, 0], "B": [0, 1, 0], "C": [0, 0, 1]}, "faces": ["ABC"],
                      "eye": [5, 5, 5]}, topic="backface")
    doc = build(solve(p), "vi")
    all_text = " ".join(t for _, t, _ in texts(doc))
    assert "A(10,5; 0; 0)" in all_text and "21/2" not in all_text


def test_vietnamese_numbers_written_by_a_topic_are_localized():
    assert fmt.localize("(0, -9, 9), Δz/Δx = -1/2", "vi") == "(0; −9; 9), Δz/Δx = −1/2"
    assert fmt.localize("[0.5, 4]", "vi") == "[0,5; 4]"
    assert fmt.localize("x-extent (0, -1.5)", "en") == "x-extent (0, −1.5)"


def test_statement_equalities_are_not_run_together_with_decimal_commas():
    p = parse_problem('id = "t"\ntopic = "gouraud"\ntitle = { vi = "t", en = "t" }\n[given]\n'
                      'polygon = { A = [0, 0], B = [4, 0], C = [0, 4] }\n'
                      'intensities = { A = 0.35, B = 0.9, C = 0.5 }\npoint = [1, 1]\n')
    statement = "".join(t for _, t, _ in texts(build(solve(p), "vi").statement))
    assert "I_A = 0,35; I_B = 0,9; I_C = 0,5" in statement


# --- every page of the bundled problems and of 20 variants of each ---------------------------

_LONG_DIGITS = re.compile(r"\d{7,}")
_POWER_OF_TEN = re.compile(r"·10[⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+")
_NESTED_ROOT = re.compile(r"√\([^()]*(?:\([^()]*\)[^()]*)*√")


def _segments(text: str):
    """The pieces of a line between relations: one expression each."""
    return re.split(r" [=≈<>≤≥⇒≠] |: ", text)


def _problems(line: str) -> list[str]:
    found = []
    if "^" in line:
        found.append("a caret")
    for seg in _segments(line):
        plain = _POWER_OF_TEN.sub("", seg)
        if "/" in plain and _LONG_DIGITS.search(plain) and "√" in plain:
            found.append("a fraction of 7+ digits")
        if _NESTED_ROOT.search(seg):
            found.append("a radical inside a radical")
    return found


@pytest.fixture(scope="module")
def every_page():
    return {lang: list(pages(lang)) for lang in ("vi", "en")}


def test_there_are_variants_of_almost_every_problem():
    problems = bundled_and_variants()
    assert len(problems) > 40 * 15, len(problems)


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_no_page_shows_an_exact_form_past_reading(every_page, lang):
    bad = []
    for p, doc in every_page[lang]:
        for kind, text, where in texts(doc):
            if where == "detail" or kind != "Math" and where not in ("note",):
                continue
            bad += [f"{p.id}: {what}: {text[:160]}" for what in _problems(text)]
    assert not bad, f"{len(bad)} lines, e.g.\n" + "\n".join(bad[:15])


def test_every_unreadable_value_has_its_decimal_and_its_exact_form_folded(every_page):
    """Each value of a step that no student could write exactly is shown by its decimal, and its
    exact form is in the step's folded detail."""
    missing = []
    for p, doc in every_page["vi"]:
        blocks = [b for s in doc.sections for b in s.blocks if hasattr(b, "exact")]
        details = {x.text for b in blocks for x in b.exact}
        shown = " ".join(x.text for b in blocks for x in b.lines)
        for st in solved(p).steps:
            v = st.value
            if st.internal or isinstance(v, (Undefined, RasterTable, str, list)) or not fmt.is_number(v) and not isinstance(v, tuple):
                continue
            if isinstance(v, tuple) and not all(fmt.is_number(c) for c in v):
                continue
            if fmt.needs_decimal(v) and not fmt.readable(v, "vi"):
                exact = fmt.exact_form(v, "vi")
                if exact in shown:
                    missing.append(f"{p.id} {st.name}: the exact form is on the page: {exact[:80]}")
                if fmt.approx(v, "vi") not in shown and not any(exact in d for d in details):
                    missing.append(f"{p.id} {st.name}: neither its decimal nor its detail")
    assert not missing, f"{len(missing)}:\n" + "\n".join(missing[:15])


def test_no_ascii_minus_in_vietnamese_pages(every_page):
    bad = []
    for p, doc in every_page["vi"]:
        for kind, text, where in texts(doc):
            if kind == "Math" and re.search(r"(?<![\w])-(?=[\d(])|[\d)] - [\d(]", text):
                bad.append(f"{p.id} {where}: {text[:160]}")
            elif kind == "Text" and re.search(r"(?<![\w-])-\d", text):
                bad.append(f"{p.id} {where}: {text[:160]}")
    assert not bad, f"{len(bad)} lines, e.g.\n" + "\n".join(bad[:15])


def test_vietnamese_statements_do_not_run_decimals_together(every_page):
    # "I_A = 0,35, I_B = 0,9" reads as three numbers: the equalities are separated by ";"
    bad = [f"{p.id}: {text[:160]}" for p, doc in every_page["vi"] for kind, text, where in texts(doc)
           if re.search(r"\d,\d+, \w+ = ", text)]
    assert not bad, "\n".join(bad[:15])


def test_vietnamese_points_and_intervals_separate_components_with_semicolons(every_page):
    # (0; 0; 4), [10; 10], điểm (31/96; 7/8): never a comma between two numbers of one tuple
    bad = [f"{p.id} {where}: {text[:160]}" for p, doc in every_page["vi"] for kind, text, where in texts(doc)
           if re.search(r"(?<![\w}₀-₉])[(\[]−?[\d/]+, −?[\d/]+[;,)\]]", text)]     # z(1, 2) is a function's
    assert not bad, f"{len(bad)} lines, e.g.\n" + "\n".join(bad[:15])
