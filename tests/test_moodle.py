"""Moodle XML export of seeded variants (tracker issue 13): ``cgsolve moodle``.

The bank is read back with lxml and with a port of Moodle's own Cloze parser
(tests/moodle_cloze.py); each numeric field is graded as Moodle grades it and compared with
what cgsolve's grader gives the same answer. Reference values are worked by hand from the
problem files (course/NOTES.md for lambert-abc); wrong-rule values come from the grader's
misconception machinery.
"""

from __future__ import annotations

import dataclasses
import html
import math
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal
from pathlib import Path

import pytest
import sympy as sp

lxml_etree = pytest.importorskip("lxml.etree")
lxml_html = pytest.importorskip("lxml.html")

from moodle_cloze import numerical_grade, parse_cloze  # noqa: E402
from solver import load_problem, parse_problem, solve  # noqa: E402
from solver.cli import main  # noqa: E402
from solver.export.moodle import bank, cloze_escape, export_fields, question, to_xml  # noqa: E402
from solver.grading import Grader  # noqa: E402
from solver.grading.grade import GradingConfig  # noqa: E402
from solver.grading.misconceptions import mistakes_for  # noqa: E402
from solver.grading.variants import make_variant  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
# Moodle's grade list, as the issue gives it (question/format.php refuses other fractions)
GRADES = {0, 100, -100, 90, 83.33333, 80, 75, 70, 66.66667, 60, 50, 40, 33.33333, 30, 25, 20,
          16.66667, 14.28571, 12.5, 11.11111, 10, 5}
VARIANT_PROBLEMS = ["lambert-abc", "backface-pyramid-p555", "vectors-slides-operations", "phong-quad"]


def _load(name: str):
    return load_problem(ROOT / "problems" / f"{name}.toml")


def _tree(quiz):
    return lxml_etree.fromstring(to_xml(quiz))


@pytest.fixture(scope="module")
def variant_bank():
    quiz = bank([_load(n) for n in VARIANT_PROBLEMS], count=2, seed=7, lang="vi", warn=lambda m: None)
    return _tree(quiz)


def _questions(tree, qtype=None):
    return [q for q in tree.iter("question") if q.get("type") != "category" and (qtype is None or q.get("type") == qtype)]


def _questiontext(q) -> str:
    return q.find("questiontext/text").text


def shown(markup: str) -> str:
    """What a browser shows of a choice (Moodle stores a choice as HTML)."""
    return lxml_html.fragment_fromstring(markup, create_parent="div").text_content() if markup else ""


def _on_list(percent: float) -> bool:
    return any(abs(abs(percent) - g) < 1e-6 for g in GRADES)


# --- structure ---------------------------------------------------------------------------

def test_one_category_per_exercise_one_question_per_variant(variant_bank):
    nodes = list(variant_bank)
    cats = [q for q in nodes if q.get("type") == "category"]
    assert [c.find("category/text").text for c in cats] == [f"$course$/top/cgsolve/{n}" for n in VARIANT_PROBLEMS]
    for cat in cats:   # each category is followed by its variants, seeds 7 and 8
        k = nodes.index(cat)
        pid = cat.find("idnumber").text
        assert [q.find("idnumber").text for q in nodes[k + 1:k + 3]] == [f"{pid}@7", f"{pid}@8"]
        assert all(f"{pid}@" in q.find("name/text").text for q in nodes[k + 1:k + 3])


@pytest.mark.parametrize("element", ["name/text", "questiontext/text", "generalfeedback/text", "defaultgrade",
                                     "penalty", "hidden", "idnumber"])
def test_every_question_has_the_required_elements(variant_bank, element):
    for q in _questions(variant_bank):
        assert q.find(element) is not None and (q.find(element).text or "").strip(), (q.get("type"), element)
        assert q.find("questiontext").get("format") == "html"


def test_defaultgrade_is_the_problems_points(variant_bank):
    # one point per part by default: the pyramid has 5 faces × (N, V, V·N, verdict) + 4 face sets
    q = next(q for q in _questions(variant_bank) if q.find("idnumber").text == "backface-pyramid-p555@7")
    assert float(q.find("defaultgrade").text) == 24


def test_every_fraction_is_on_moodles_grade_list(variant_bank):
    seen = 0
    for q in _questions(variant_bank):
        for a in q.iter("answer"):
            assert _on_list(float(a.get("fraction"))), a.get("fraction")
            seen += 1
        if q.get("type") == "cloze":
            for blank in parse_cloze(_questiontext(q)):
                for alt in blank.alts:
                    assert _on_list(alt.fraction * 100), (blank.qtype, alt)
                    seen += 1
    assert seen > 100


def test_formulas_are_mathjax_latex_not_mathml(variant_bank):
    for q in _questions(variant_bank):
        for part in ("questiontext/text", "generalfeedback/text"):
            text = q.find(part).text
            assert "<math" not in text
        assert r"\(" in q.find("generalfeedback/text").text


def test_vietnamese_bank_uses_vietnamese_words_and_decimal_commas(variant_bank):
    q = next(q for q in _questions(variant_bank) if q.find("idnumber").text == "lambert-abc@7")
    feedback = q.find("generalfeedback/text").text
    assert "Moodle chấm câu hỏi này khác cgsolve" in feedback and "Each blank" not in feedback
    assert "Quy ước sử dụng" in feedback


# --- the pyramid from P(5, 5, 5), by hand -----------------------------------------------

def test_backface_cloze_reads_back_the_hand_values():
    """N = v₁v₂ × v₁v₃ per face, V = P − v₁, V·N: AED (1,1,1), (4,5,5), 14; CDE (−1,1,1), (6,5,5), 4;
    ABE (1,1,−1), (4,5,5), 4; BCE (−1,1,−1), (5,5,6), −6; ADCB (0,−2,0), (4,5,5), −10."""
    q = question(Grader("en"), _load("backface-pyramid-p555"), "en")
    blanks = parse_cloze(q.find("questiontext/text").text)
    hand = {"AED": ((1, 1, 1), (4, 5, 5), 14, "visible"), "CDE": ((-1, 1, 1), (6, 5, 5), 4, "visible"),
            "ABE": ((1, 1, -1), (4, 5, 5), 4, "visible"), "BCE": ((-1, 1, -1), (5, 5, 6), -6, "hidden"),
            "ADCB": ((0, -2, 0), (4, 5, 5), -10, "hidden")}
    expected = []
    for n, v, vn, status in hand.values():
        expected += [*n, *v, vn, status]
    right = [next(a.answer for a in b.alts if a.fraction == 1.0) for b in blanks[:len(expected)]]
    got = [float(x) if b.qtype == "NUMERICAL" else x for x, b in zip(right, blanks)]
    assert got == expected
    sets = blanks[len(expected):]
    assert [b.qtype for b in sets] == ["MULTIRESPONSE"] * 4
    chosen = [{a.answer for a in b.alts if a.fraction > 0} for b in sets]
    assert chosen == [{"AED", "CDE", "ABE"}, {"BCE", "ADCB"}, {"none"}, {"none"}]
    visible = {a.answer: a.fraction for a in sets[0].alts}
    # multiple-response scoring: +1/n per right face (n = 3), −1/m per wrong one (m = 2: BCE, ADCB)
    assert visible["AED"] == pytest.approx(1 / 3, abs=1e-6) and visible["BCE"] == -0.5
    assert visible["none"] == -0.5
    # all three right and one wrong face: 1 − 1/2 = 1/2
    assert sum(visible[f] for f in ("AED", "CDE", "ABE", "BCE")) == pytest.approx(0.5, abs=1e-6)


# --- lambert-abc: I = (7 + √2)/4 ≈ 2.10355 (course/NOTES.md) ---------------------------------

def _lambert_I():
    p = _load("lambert-abc")
    return dataclasses.replace(p, ask=("I",))


def test_one_number_is_a_numerical_question_with_the_tools_tolerance():
    q = question(Grader("en"), _lambert_I(), "en")
    assert q.get("type") == "numerical"
    assert q.find("showunits").text == "3"           # no units
    first = q.find("answer")
    assert first.get("fraction") == "100"
    exact = (7 + math.sqrt(2)) / 4
    assert float(first.find("text").text) == pytest.approx(exact, abs=1e-12)
    assert float(first.find("tolerance").text) == pytest.approx(1e-3 * exact, rel=1e-9)   # rtol 1e-3
    assert "," not in first.find("text").text


def _numerical_alts(q):
    from moodle_cloze import ClozeAlt
    return [ClozeAlt(float(a.get("fraction")) / 100, a.find("text").text, a.find("feedback/text").text or "",
                     float(a.find("tolerance").text)) for a in q.findall("answer")]


def test_lambert_answers_are_graded_as_the_grader_grades_them():
    q = question(Grader("en"), _lambert_I(), "en")
    alts = _numerical_alts(q)
    grade = lambda x: numerical_grade(alts, x)[0]   # noqa: E731
    assert grade(2.103553) == 1.0                    # inside rtol
    assert grade(2.10) == 1.0                        # the exam rounding to 2 decimals
    assert grade(2.104) == 1.0 and grade(2.1036) == 1.0
    assert grade(2.1) == 1.0                         # 2.10 typed as 2.1: Moodle cannot tell (noted)
    assert grade(2.0) == 0.0 and grade(2.2) == 0.0 and grade(2.11) == 0.0
    # the unnormalized normal: cos θ = (7 + √2)/(3√3), I = 9 · 0.25 · that = (7 + √2)√3/4 ≈ 3.6435
    fraction, feedback = numerical_grade(alts, (7 + math.sqrt(2)) * math.sqrt(3) / 4)
    assert fraction == 0.0 and "Unnormalized normal" in feedback


def test_a_coarse_rounding_earns_the_graders_partial_credit():
    """cos θ = (7 + √2)/9 ≈ 0.93491: 0.93 is the exam rounding, 0.9 one digit short (0.75 of
    the credit), 0.94 a wrong rounding."""
    problem = dataclasses.replace(_load("lambert-abc"), ask=("cos",))
    q = question(Grader("en"), problem, "en")
    alts = _numerical_alts(q)
    assert float(alts[0].answer) == pytest.approx((7 + math.sqrt(2)) / 9, abs=1e-12)
    assert numerical_grade(alts, 0.93)[0] == 1.0
    fraction, feedback = numerical_grade(alts, 0.9)
    assert fraction == 0.75 and "too coarsely" in feedback      # issue 17: one step too coarse is 0.75
    assert numerical_grade(alts, 0.94)[0] == 0.0


# --- the round trip over variants ----------------------------------------------------------

def _roundings(value: sp.Expr) -> list[str]:
    exact = Decimal(str(sp.N(value, 30)))
    out = []
    for d in range(0, 7):
        for mode in (ROUND_HALF_UP, ROUND_DOWN):
            out.append(format(exact.quantize(Decimal(1).scaleb(-d), rounding=mode), "f"))
    return out


def _numeric_fields(problem, grader):
    """(part, component index or None, parsed blank) for every numeric blank of the question."""
    q = question(grader, problem, "en")
    blanks = iter(parse_cloze(q.find("questiontext/text").text))
    for part, kind, fields in export_fields(grader, problem, "en").fields:
        for i, _ in enumerate(fields):
            blank = next(blanks)
            if blank.qtype == "NUMERICAL":
                yield part, kind, (i if len(fields) > 1 or kind in ("vector", "normal", "plane") else None), blank


def _typed(value, index, text):
    if index is None:
        return text
    comps = [format(Decimal(str(sp.N(c, 30))), "f") for c in value]
    comps[index] = text
    return "(" + "; ".join(comps) + ")"


@pytest.mark.parametrize("name", ["lambert-abc", "vectors-slides-operations", "phong-quad"])
def test_numeric_blanks_accept_what_the_grader_accepts(name):
    grader = Grader("en")
    problem = make_variant(_load(name), 3)
    exact = solve(problem).answers
    cfg = GradingConfig.of(problem)
    checked = 0
    for part, kind, index, blank in _numeric_fields(problem, grader):
        value = exact[part]
        e = float(value[index] if index is not None else value)
        assert numerical_grade(blank.alts, e)[0] == 1.0, part
        # every rounding the grader marks right gets full credit in Moodle
        for text in _roundings(value[index] if index is not None else value):
            r = grader.grade_part(problem, part, _typed(value, index, text), cfg=cfg)
            if r.score >= r.max_score:
                assert numerical_grade(blank.alts, float(text))[0] == 1.0, (part, text)
                checked += 1
        # a value typed in full: right for Moodle exactly when right for the grader
        for k in (-40, -25, -12, -8, -3, 3, 8, 12, 25, 40):
            x = e * (1 + k * 1e-4) if e else k * 1e-7
            r = grader.grade_part(problem, part, _typed(value, index, repr(x)), cfg=cfg)
            moodle = numerical_grade(blank.alts, x)[0]
            if kind in ("normal", "plane"):   # any multiple is right for the grader (noted): Moodle no more lenient
                assert moodle < 1.0 or r.score >= r.max_score, (part, x, moodle, r.verdict)
            else:
                assert (moodle == 1.0) == (r.score >= r.max_score), (part, x, moodle, r.verdict)
            checked += 1
    assert checked > 20


@pytest.mark.parametrize("name", ["lambert-abc", "phong-quad", "vectors-slides-operations"])
def test_wrong_rules_stay_outside_the_accepted_answers(name):
    grader = Grader("en")
    problem = make_variant(_load(name), 3)
    wrong_seen = 0
    for part, _, index, blank in _numeric_fields(problem, grader):
        for m in mistakes_for(problem):
            value = grader.solution(problem, mistake=m.conventions).answers.get(part)
            if value is None:
                continue
            whole = tuple(repr(float(c)) for c in value) if index is not None else repr(float(value))
            typed = "(" + "; ".join(whole) + ")" if index is not None else whole
            r = grader.grade_part(problem, part, typed)
            if r.score >= r.max_score:
                continue        # this rule changes nothing the grader can see here
            w = float(value[index] if index is not None else value)
            right = solve(problem).answers[part]
            exact = float(right[index] if index is not None else right)
            # a component is judged against the vector's length (rtol 1e-3 of |v|)
            scale = math.sqrt(sum(float(c) ** 2 for c in right)) if index is not None else abs(exact)
            if abs(w - exact) <= max(1e-3 * scale, 1e-6):
                continue        # this component is right (another one differs)
            fraction, feedback = numerical_grade(blank.alts, w)
            # a wrong rule earns what the grader gives it: 0, or the slides' credit for the
            # slides' own formulas (issue 17: 0.5, the ratio AP/PD read as a weight)
            assert fraction == GradingConfig.of(problem).credit_of(m), (part, m.name, w)
            wrong_seen += 1
    assert wrong_seen > 0


# --- orders, tables ---------------------------------------------------------------------------

def test_a_painting_order_alone_is_an_ordering_question_all_or_nothing():
    problem = dataclasses.replace(_load("depthsort-slides-scene"), ask=("draw_order",))
    q = question(Grader("en"), problem, "en")
    assert q.get("type") == "ordering"
    # the constants Moodle 4.5's qtype_ordering reads (ALLORNOTHING is read as "relative to the next item")
    assert q.find("selecttype").text == "ALL" and q.find("gradingtype").text == "ALL_OR_NOTHING"
    assert q.find("shownumcorrect").text == "1"       # without it the import stops (hints with no format)
    items = [html.unescape(a.find("text").text) for a in q.findall("answer")]
    assert items == list(solve(problem).answers["draw_order"])


def test_a_depth_table_is_a_cloze_table_of_blanks():
    problem = dataclasses.replace(_load("zbuffer-slides-increments"), ask=("depth",))
    q = question(Grader("en"), problem, "en")
    text = q.find("questiontext/text").text
    depth = solve(problem).answers["depth"]
    blanks = parse_cloze(text)
    assert len(blanks) == sum(len(r) for r in depth)
    assert "<table" in text
    root = lxml_html.fromstring(text)
    assert len(root.findall(".//td")) == len(blanks)


# --- hostile text ---------------------------------------------------------------------------

HOSTILE = '''id = "hostile"
topic = "backface"
title = { vi = "Đề ]]> <script>alert(1)</script> {1:NUMERICAL:=9}", en = "Title ]]> <script>alert(1)</script> {1:NUMERICAL:=9}" }
[given]
points = { A = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0], D = [0, 0, 1], E = [0, 1, 0] }
eye = [5, 5, 5]
[given.faces]
"a}#~b" = ["A", "E", "D"]
"<script>" = ["C", "D", "E"]
"x]]>y" = ["A", "B", "E"]
"BCE" = ["B", "C", "E"]
"AD/CB" = ["A", "D", "C", "B"]
'''


def test_reserved_characters_are_text_not_markup():
    problem = parse_problem(HOSTILE)
    q = question(Grader("en"), problem, "en")
    raw = to_xml(q)
    tree = lxml_etree.fromstring(raw)              # well-formed despite "]]>" in names and title
    assert not tree.findall(".//script")           # text (CDATA), not markup
    assert "]]>" in tree.find("name/text").text    # the title kept as text
    text = tree.find("questiontext/text").text
    assert not lxml_html.fromstring(text).findall(".//script")
    feedback = tree.find("generalfeedback/text").text
    assert not lxml_html.fromstring(feedback).findall(".//script")
    blanks = parse_cloze(text)
    assert len(blanks) == 5 * 8 + 4                # the title's "{1:NUMERICAL:=9}" is no blank
    visible = {shown(a.answer) for a in blanks[-4].alts}
    assert {"a}#~b", "<script>", "x]]>y", "AD/CB"} <= visible


def test_cloze_escape_reads_back_through_moodles_parser():
    for word in ["a}b", "#1", "x~y", "p/q", 'say "hi"', "back\\slash", "<b>&", "{1:NM:=2}"]:
        blank = "{1:SHORTANSWER:=" + cloze_escape(word) + "#" + cloze_escape(word) + "}"
        parsed = parse_cloze(blank)
        assert len(parsed) == 1 and parsed[0].alts[0].answer == word and parsed[0].alts[0].feedback == word


# --- the command ------------------------------------------------------------------------------

def test_cli_writes_the_bank_and_skips_problems_without_variants(tmp_path, capsys):
    """The depth sort has variants now (issue 11); a problem none of whose numbers can move
    (a = (1, 0), b = (−√3, 1): 1 and 0 stay, √3 is a number string) is skipped with one message."""
    out = tmp_path / "bank.xml"
    rc = main(["moodle", str(ROOT / "problems/lambert-abc.toml"), str(ROOT / "problems/depthsort-cycle.toml"),
               str(ROOT / "problems/vectors-irrational-2d.toml"),
               "--count", "2", "--seed", "5", "-o", str(out), "--lang", "en"])
    err = capsys.readouterr().err
    assert rc == 0
    assert "vectors-irrational-2d" in err and "skipped" in err and err.count("skipped") == 1
    assert "depthsort-cycle" not in err
    tree = lxml_etree.parse(str(out)).getroot()
    assert tree.tag == "quiz"
    assert [q.find("idnumber").text for q in tree] == ["lambert-abc", "lambert-abc@5", "lambert-abc@6",
                                                       "depthsort-cycle", "depthsort-cycle@5", "depthsort-cycle@6"]
    assert list(tmp_path.iterdir()) == [out]       # nothing else written


def test_cli_refuses_a_bad_count(tmp_path, capsys):
    rc = main(["moodle", str(ROOT / "problems/lambert-abc.toml"), "--count", "0", "--seed", "1",
               "-o", str(tmp_path / "b.xml")])
    assert rc == 2 and "--count" in capsys.readouterr().err
    assert not (tmp_path / "b.xml").exists()


# --- verdicts, sets alone, undefined answers --------------------------------------------------

def test_an_edge_on_face_accepts_every_verdict_the_grader_accepts():
    """From P(5, 5, −9): V·N of AED = (4, 5, −9)·(1, 1, 1) = 0, edge-on: visible by the slides'
    V·N ≥ 0, hidden by the strict reading, "edge-on" as such; BCE (V·N = 8) only visible."""
    q = question(Grader("en"), _load("backface-pyramid-edge-on"), "en")
    text = q.find("questiontext/text").text
    verdicts = [b for b in parse_cloze(text) if b.qtype == "MULTICHOICE"]
    right = [{a.answer for a in b.alts if a.fraction == 1.0} for b in verdicts]
    assert right[0] == {"visible", "hidden", "edge-on"}
    assert right[3] == {"visible"}
    assert "both readings" in q.find("generalfeedback/text").text or "two readings" in q.find("generalfeedback/text").text


def test_one_face_set_alone_is_a_multichoice_question_with_several_answers():
    problem = dataclasses.replace(_load("backface-pyramid-p555"), ask=("hidden",))
    q = question(Grader("vi"), problem, "vi")
    assert q.get("type") == "multichoice" and q.find("single").text == "false"
    fractions = {html.unescape(a.find("text").text): float(a.get("fraction")) for a in q.findall("answer")}
    # hidden from P(5, 5, 5): BCE (V·N = −6) and ADCB (−10), by hand
    assert fractions == {"AED": -33.33333, "CDE": -33.33333, "ABE": -33.33333, "BCE": 50.0, "ADCB": 50.0,
                         "không có": -33.33333}


def test_undefined_answers_are_not_asked_and_the_feedback_says_so():
    """a = 0: cos θ and θ undefined; |a| = 0, |b| = √14, a + b = (1, 2, 3), a·b = 0, a × b = 0."""
    q = question(Grader("en"), _load("vectors-zero-vector"), "en")
    blanks = parse_cloze(q.find("questiontext/text").text)
    right = [float(next(a.answer for a in b.alts if a.fraction == 1.0)) for b in blanks]
    assert right == pytest.approx([0, math.sqrt(14), 1, 2, 3, 0, 0, 0, 0], abs=1e-12)
    assert "undefined are not asked" in q.find("generalfeedback/text").text
    assert "without the ° sign" not in q.find("questiontext/text").text      # θ is not asked


def test_an_angle_is_asked_in_degrees_without_the_sign():
    q = question(Grader("vi"), _load("vectors-slides-operations"), "vi")
    text = q.find("questiontext/text").text
    assert "không kèm dấu °" in text and "dấu phẩy thập phân (2,5)" in text    # a Vietnamese site reads 2,5
    # a = (1, 2, 2), b = (2, −1, 2): a·b = 4, |a| = |b| = 3, cos θ = 4/9, θ = arccos(4/9) ≈ 63.6122°
    last = parse_cloze(text)[-1]
    assert float(last.alts[0].answer) == pytest.approx(math.degrees(math.acos(4 / 9)), abs=1e-9)


# --- hostile names, at random -----------------------------------------------------------------

from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

_NAME = st.text(alphabet=st.sampled_from(list("ab}#~]]>{<script>&/\"\\:=%1 ")), min_size=1, max_size=12) \
    .map(str.strip).filter(lambda s: s and '"' not in s and "\\" not in s)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(title=st.text(min_size=1, max_size=40).filter(lambda s: s.strip() and "\x00" not in s), face=_NAME)
def test_any_title_and_face_name_stay_text(title, face):
    import tomli_w
    if face in ("BCE", "ADCB"):
        return
    raw = {"id": "h", "topic": "backface", "title": {"vi": title, "en": title},
           "given": {"points": {"A": [1, 0, 0], "B": [0, 0, -1], "C": [-1, 0, 0], "D": [0, 0, 1], "E": [0, 1, 0]},
                     "eye": [5, 5, 5], "faces": {face: ["A", "E", "D"], "BCE": ["B", "C", "E"],
                                                 "ADCB": ["A", "D", "C", "B"]}}}
    try:
        problem = parse_problem(tomli_w.dumps(raw))
    except Exception:   # noqa: BLE001 - a name the loader refuses gets its own message elsewhere
        return
    q = question(Grader("en"), problem, "en")
    tree = lxml_etree.fromstring(to_xml(q))
    text = tree.find("questiontext/text").text
    assert not lxml_html.fromstring(text).findall(".//script")
    blanks = parse_cloze(text)
    assert len(blanks) == 3 * 8 + 4
    assert face.strip() in {shown(a.answer) for a in blanks[-4].alts}


# --- [grading] settings ----------------------------------------------------------------------

_LAMBERT = (ROOT / "problems/lambert-abc.toml").read_text(encoding="utf-8")


def test_points_become_the_default_grade_and_the_blank_weights():
    problem = parse_problem(_LAMBERT + '\n[grading]\npoints = { N = 3, I = 2 }\n')
    problem = dataclasses.replace(problem, ask=("N", "I"))
    q = question(Grader("en"), problem, "en")
    assert float(q.find("defaultgrade").text) == 5
    blanks = parse_cloze(q.find("questiontext/text").text)
    assert [b.weight for b in blanks] == [1, 1, 1, 2]     # N's 3 points over its 3 components


def test_a_part_asked_in_exact_form_takes_its_decimal_in_full():
    problem = parse_problem(_LAMBERT + '\n[grading]\nform = { I = "exact" }\n')
    q = question(Grader("en"), dataclasses.replace(problem, ask=("I",)), "en")
    alts = _numerical_alts(q)
    assert numerical_grade(alts, 2.10355)[0] == 1.0 and numerical_grade(alts, 2.10)[0] == 1.0
    assert "exact form" in q.find("generalfeedback/text").text


def test_vietnamese_questions_name_every_part_in_vietnamese():
    q = question(Grader("vi"), _load("backface-pyramid-p555"), "vi")
    text = q.find("questiontext/text").text
    labels = [p.split(" = ")[0] for p in lxml_html.fromstring(f"<div>{text}</div>").xpath("//p/text()") if " = " in p]
    assert "Các mặt suy biến" in text
    for english in ("degenerate", "faces", "verdict", "visible", "hidden", "VdotN", "status"):
        assert english not in text, english
    assert labels


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_every_bundled_problem_exports_a_valid_question(lang):
    """Originals of every topic (variants of the depth buffer and depth sort come with another
    issue): well-formed, one blank per field, every choice list with a full-credit answer and
    the positive credits of a set adding up to 100 %."""
    grader = Grader(lang)
    for path in sorted((ROOT / "problems").glob("*.toml")):
        problem = load_problem(path)
        q = lxml_etree.fromstring(to_xml(question(grader, problem, lang)))
        fields = export_fields(grader, problem, lang).fields
        assert q.get("type") == "cloze", path.name
        blanks = parse_cloze(q.find("questiontext/text").text)
        assert len(blanks) == sum(len(f[2]) for f in fields), path.name
        for b in blanks:
            assert all(_on_list(a.fraction * 100) for a in b.alts), (path.name, b)
            if b.qtype == "MULTIRESPONSE":
                assert sum(a.fraction for a in b.alts if a.fraction > 0) == pytest.approx(1, abs=1e-4)
            else:
                assert any(a.fraction == 1.0 for a in b.alts), (path.name, b)


def test_buffer_cells_take_every_word_the_grader_takes():
    """Squares P = [0, 2]² and Q = [1, 3]²: pixels (3, 0) and (0, 3) are covered by neither, so
    their depth stays max (∞) and their frame shows the background."""
    problem = dataclasses.replace(_load("zbuffer-two-rectangles"), ask=("depth", "frame"))
    blanks = parse_cloze(question(Grader("en"), problem, "en").find("questiontext/text").text)
    names = [{a.answer for a in b.alts} for b in blanks if b.qtype == "SHORTANSWER"]
    assert sum({"max", "∞", "inf"} <= n for n in names) == 2
    assert sum("background" in n for n in names) == 2          # and any other word the grader takes for it
    assert len(blanks) == 2 * 16


# --- depth buffer and depth sort variants (issue 11) -----------------------------------------

def _blank_values(q):
    """The correct answer of every blank, in order (a number as float, a choice as text)."""
    out = []
    for blank in parse_cloze(_questiontext(q)):
        right = next(a for a in blank.alts if a.fraction == 1.0)
        out.append(float(right.answer) if blank.qtype == "NUMERICAL" else right.answer)
    return out


def test_a_zbuffer_question_asks_about_its_own_variant():
    """zbuffer-two-planes-pixel@7: its title, statement and blanks quote the variant's planes and
    pixels; each depth blank is z = −(Ax + By + D)/C worked out here from the variant's numbers."""
    import tomllib
    from fractions import Fraction
    from solver.grading.variants import variant_text
    data = tomllib.loads(variant_text(_load("zbuffer-two-planes-pixel"), 7), parse_float=Fraction)
    planes, pixels = data["given"]["planes"], data["given"]["pixels"]
    quiz = _tree(bank([_load("zbuffer-two-planes-pixel")], count=1, seed=7, lang="en", warn=lambda m: None))
    q = _questions(quiz)[0]
    assert q.find("idnumber").text == "zbuffer-two-planes-pixel@7"
    pix = " and ".join(f"({x}, {y})" for x, y in pixels)
    assert q.find("name/text").text == f"zbuffer-two-planes-pixel@7 — Which plane is seen at pixels {pix}?"
    values = _blank_values(q)
    want = []
    for S, P in planes.items():
        A, B, C, D = (Fraction(P[k]) for k in "ABCD")
        want += [float(A), float(B), float(C), float(D), float(-A / C), float(-B / C)]
    for x, y in pixels:
        zs = {S: -(P["A"] * x + P["B"] * y + P["D"]) / Fraction(P["C"]) for S, P in planes.items()}
        want += [float(zs[S]) for S in planes] + [min(zs, key=zs.get)]
    assert values == [pytest.approx(w) if isinstance(w, float) else w for w in want]


def test_a_depthsort_question_asks_about_its_own_variant():
    """depthsort-slides-scene@7: the statement lists the variant's vertices and the key blanks are
    the average z of each polygon's own vertices."""
    import tomllib
    from fractions import Fraction
    from solver.grading.variants import variant_text
    data = tomllib.loads(variant_text(_load("depthsort-slides-scene"), 7), parse_float=Fraction)
    polys = data["given"]["polygons"]
    quiz = _tree(bank([_load("depthsort-slides-scene")], count=1, seed=7, lang="en", warn=lambda m: None))
    q = _questions(quiz)[0]
    assert q.find("idnumber").text == "depthsort-slides-scene@7"
    text = _questiontext(q)
    for S, poly in polys.items():
        assert all(str(v[2]) in text for v in poly)
    keys = [float(sum(Fraction(v[2]) for v in poly) / len(poly)) for poly in polys.values()]
    assert _blank_values(q)[:len(keys)] == pytest.approx(keys)
    original = {S: [v[2] for v in poly] for S, poly in tomllib.loads(
        (ROOT / "problems/depthsort-slides-scene.toml").read_text("utf-8"))["given"]["polygons"].items()}
    assert {S: [v[2] for v in poly] for S, poly in polys.items()} != original


def test_a_depth_buffer_problem_asking_one_slope_has_variants_of_the_same_kind():
    """ask = ["dzdx.P1"] (issue 21: `KeyError: 'visible.1,1'`): each variant is a numerical
    question whose answer is −A/C of its own P1, and it still shows a different plane at each of
    its two pixels, as the original does (at (1, 1) P2 with z = 2 < 3, at (4, 2) P1 with
    z = 2/3 < 3), though the pixels are not asked."""
    import tomllib
    from fractions import Fraction
    from solver.grading.variants import variant_text
    text = (ROOT / "problems/zbuffer-two-planes-pixel.toml").read_text(encoding="utf-8")
    original = parse_problem(text.replace("[given]", 'ask = ["dzdx.P1"]\n[given]', 1))
    quiz = _tree(bank([original], count=3, seed=1, lang="en", warn=lambda m: None))
    questions = _questions(quiz)
    assert [q.get("type") for q in questions] == ["numerical"] * 3
    for seed, q in enumerate(questions, start=1):
        data = tomllib.loads(variant_text(original, seed), parse_float=Fraction)
        planes = {S: {k: Fraction(v) for k, v in P.items()} for S, P in data["given"]["planes"].items()}
        assert float(q.find("answer/text").text) == pytest.approx(float(-planes["P1"]["A"] / planes["P1"]["C"]))
        seen = [min(planes, key=lambda S: -(planes[S]["A"] * x + planes[S]["B"] * y + planes[S]["D"]) / planes[S]["C"])
                for x, y in data["given"]["pixels"]]
        assert len(set(seen)) == 2, (seed, seen)
