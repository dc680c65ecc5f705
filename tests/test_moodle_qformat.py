"""The Moodle bank as Moodle 4.5 imports it (tracker issue 21, and issue 19's Moodle bullets).

Every question type the exporter writes — numerical, multichoice, ordering, Cloze — is built
for every topic (single-part problems made with ``ask``, as /work/shared/moodle/py/make_single.py
makes them) and checked against what Moodle 4.5.6's ``qformat_xml`` and question types read
(tests/moodle_qformat.py); Cloze blanks are read back with a port of Moodle's own parser
(tests/moodle_cloze.py). Values are worked by hand from the problem files.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

lxml_etree = pytest.importorskip("lxml.etree")
lxml_html = pytest.importorskip("lxml.html")

from hypothesis import example, given, settings, strategies as st  # noqa: E402
from moodle_cloze import numerical_grade, parse_cloze  # noqa: E402
from moodle_qformat import check_question, cloze_marks  # noqa: E402
from solver import load_problem, parse_problem  # noqa: E402
from solver.cli import main  # noqa: E402
from solver.export.moodle import (  # noqa: E402
    MAX_BANK_QUESTIONS, Alt, bank, cloze_escape, first_match_order, question, to_xml)
from solver.grading import Grader  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

# (problem, the part asked alone, the Moodle type it becomes): one of each kind per topic
SINGLE = [
    ("lambert-abc", "I", "numerical"), ("phong-specular", "I", "numerical"),
    ("gouraud-rectangle", "I", "numerical"), ("vectors-slides-operations", "angle_deg", "numerical"),
    ("zbuffer-slides-increments", "dzdx.S", "numerical"), ("depthsort-slides-scene", "key.T", "numerical"),
    ("backface-pyramid-p555", "faces.AED.VdotN", "numerical"),
    ("backface-pyramid-p555", "hidden", "multichoice"), ("backface-pyramid-edge-on", "visible", "multichoice"),
    ("backface-degenerate-face", "degenerate", "multichoice"),
    ("depthsort-slides-scene", "draw_order", "ordering"), ("depthsort-cycle", "draw_order", "ordering"),
    ("depthsort-piercing", "draw_order", "ordering"),
]


def _asking(name: str, part: str):
    """The problem file with ``ask = [part]``, as a teacher writes it (variants keep it)."""
    text = (ROOT / "problems" / f"{name}.toml").read_text(encoding="utf-8")
    return parse_problem(re.sub(r'^(id = "[^"]*")', rf'\1\nask = ["{part}"]', text, count=1, flags=re.M))


def _one(q):
    raw = to_xml(q)
    return lxml_etree.fromstring(raw), raw


def _text(q, path):
    return q.find(path).text or ""


def shown(markup: str) -> str:
    """What a browser shows of an HTML fragment."""
    return lxml_html.fragment_fromstring(markup, create_parent="div").text_content() if markup else ""


# --- every type, every topic, as qformat_xml reads it ---------------------------------------

@pytest.mark.parametrize("name,part,qtype", SINGLE)
def test_a_single_part_problem_is_a_question_moodle_reads_as_written(name, part, qtype):
    q, raw = _one(question(Grader("en"), _asking(name, part), "en"))
    assert q.get("type") == qtype
    assert check_question(q, raw) == []


def test_single_part_variants_of_each_kind_make_one_bank_moodle_reads():
    """The bank that stopped Moodle's import at its first ordering question (no shownumcorrect)
    and `cgsolve moodle` itself (KeyError for ask = ["dzdx.S"])."""
    problems = [_asking(n, p) for n, p, _ in SINGLE]
    raw = to_xml(bank(problems, count=1, seed=3, lang="vi", warn=lambda m: None))
    questions = [q for q in lxml_etree.fromstring(raw) if q.get("type") != "category"]
    assert sorted({q.get("type") for q in questions}) == ["multichoice", "numerical", "ordering"]
    assert len(questions) == len(SINGLE)
    for q in questions:
        assert check_question(q, raw) == [], q.find("idnumber").text


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_every_bundled_problem_is_a_cloze_question_moodle_reads_as_written(lang):
    grader = Grader(lang)
    for path in sorted((ROOT / "problems").glob("*.toml")):
        q, raw = _one(question(grader, load_problem(path), lang))
        assert check_question(q, raw) == [], path.name


# --- marks: Moodle counts a Cloze question's blank weights ------------------------------------

_LAMBERT = (ROOT / "problems/lambert-abc.toml").read_text(encoding="utf-8")


def _lambert(grading: str, ask: str):
    return parse_problem(_LAMBERT.replace('[given]', f'ask = {ask}\n[given]', 1) + "\n[grading]\n" + grading)


def test_whole_points_that_the_blanks_share_evenly_are_the_marks():
    """N (3 components) worth 3 points and I worth 2: weights 1, 1, 1 and 2, Moodle's 5 marks."""
    q, _ = _one(question(Grader("en"), _lambert("points = { N = 3, I = 2 }", '["N", "I"]'), "en"))
    assert [b.weight for b in parse_cloze(_text(q, "questiontext/text"))] == [1, 1, 1, 2]
    assert cloze_marks(q) == 5 == float(_text(q, "defaultgrade"))
    assert "marks here" not in _text(q, "generalfeedback/text")


def test_a_part_with_more_blanks_than_points_scales_the_marks_and_says_so():
    """N worth 1 point over 3 blanks and I worth 2: the smallest whole weights in those shares are
    1, 1, 1 and 6 — 9 marks for 3 points, which the question says."""
    q, _ = _one(question(Grader("en"), _lambert("points = { N = 1, I = 2 }", '["N", "I"]'), "en"))
    assert [b.weight for b in parse_cloze(_text(q, "questiontext/text"))] == [1, 1, 1, 6]
    assert float(_text(q, "defaultgrade")) == 3
    assert "its 3 points are 9 marks here" in _text(q, "generalfeedback/text")


def test_points_that_are_not_whole_are_scaled_to_whole_weights():
    """N worth 1.5 (0.5 a component) and I worth 0.5: weights 1, 1, 1 and 1 (× 2), stated."""
    q, _ = _one(question(Grader("vi"), _lambert("points = { N = 1.5, I = 0.5 }", '["N", "I"]'), "vi"))
    assert [b.weight for b in parse_cloze(_text(q, "questiontext/text"))] == [1, 1, 1, 1]
    assert "2 điểm của bài là 4 điểm ở đây" in _text(q, "generalfeedback/text")


# --- numbers: the first answer that matches wins ------------------------------------------------

def test_an_answer_that_can_never_match_is_left_out_and_the_notes_say_why():
    """I = (7 + √2)/4 ≈ 2.103553: "2.10" is the accepted rounding (full credit, tolerance 0) and
    takes every response "2.1" would; the one-digit-short "2.1" is not written, the notes say
    that 2.1 counts as 2.10."""
    q, _ = _one(question(Grader("en"), _lambert("", '["I"]'), "en"))
    values = [(float(_text(a, "text")), float(a.get("fraction"))) for a in q.findall("answer")]
    assert (2.1, 100.0) in values
    assert not [v for v in values if v[0] == 2.1 and v[1] < 100]
    assert "(2.1 for 2.1036)" in _text(q, "generalfeedback/text") and "(2.10)" in _text(q, "generalfeedback/text")


def test_a_named_mistake_never_comes_before_an_accepted_rounding():
    """Made by hand: the exact 0.1694 ± 0.0002, a rounding 0.17 at 75 %, and a named rule's value
    0.1702 ± 0.0003 at 100 % (more credit than the rounding): 0.17 lies in the rule's interval
    [0.1699, 0.1705] and is the rounding's; a second rule at 0.17 exactly can never match and is
    left out."""
    exact, rounding = Alt("0.1694", 100.0, "", "0.0002"), Alt("0.17", 75.0, "coarse", "0")
    rule, same = Alt("0.1702", 100.0, "typo", "0.0003"), Alt("0.17", 50.0, "other", "0")
    kept, shadowed = first_match_order([rounding, exact], [same, rule])
    assert kept == [exact, rounding, rule]
    assert shadowed == [(same, rounding)]
    from moodle_cloze import ClozeAlt
    alts = [ClozeAlt(a.fraction / 100, a.text, a.feedback, float(a.tolerance)) for a in kept]
    assert numerical_grade(alts, 0.17) == (0.75, "coarse")
    assert numerical_grade(alts, 0.1704) == (1.0, "typo")      # outside the exact value's interval


# --- text as Moodle shows it --------------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from([*"ab}#~\\/\"'&<>{:;=%*\n ]đ", "&amp;", "&#35;", "\\}", "\\#", "&lt;"]),
                min_size=1, max_size=12).map("".join))
@example("a\\}b")
@example("\\#")
@example("x&amp;")
@example("&#35;")
def test_every_escaped_character_reads_back_as_written(text):
    """Moodle's Cloze parser undoes entities, then \\} and \\# only: what cloze_escape writes is read
    back as the text given, inside an answer and inside a feedback, and the blank stays whole."""
    text = text.replace("\n", " ")
    blank = "{1:SHORTANSWER:=" + cloze_escape(text) + "#" + cloze_escape(text) + "~%0%x}"
    parsed = parse_cloze(blank)
    assert len(parsed) == 1 and len(parsed[0].alts) == 2
    assert parsed[0].alts[0].answer == text and parsed[0].alts[0].feedback == text
    assert "\\" not in cloze_escape(text)          # no escape at all that Moodle would have to undo


def test_feedback_shows_the_graders_words_with_no_backslash():
    """ℓ/|ℓ| was shown as ℓ\\/|ℓ| (307 feedbacks): '/' needs no escape in Cloze."""
    q, _ = _one(question(Grader("en"), load_problem(ROOT / "problems/phong-specular.toml"), "en"))
    text = _text(q, "questiontext/text")
    feedbacks = [a.feedback for b in parse_cloze(text) for a in b.alts if a.feedback]
    assert feedbacks and not [f for f in feedbacks if "\\/" in f or "\\~" in f or '\\"' in f]
    assert any("/" in shown(f) for f in feedbacks)


def test_formulas_use_only_what_mathjax_typesets():
    """(R·V)^s was printed as R·V)\\textasciicircum s by MathJax; the table's "y \\ x" as \\textbackslash;
    the mean depth z̄ as a z and a macron beside it."""
    grader = Grader("en")
    for name in ("phong-specular", "zbuffer-two-rectangles", "depthsort-slides-scene"):
        q, raw = _one(question(grader, load_problem(ROOT / f"problems/{name}.toml"), "en"))
        for field in (b"textasciicircum", b"textbackslash", b"textquotedbl", b"textasciitilde",
                      "\u0304".encode()):        # z̄'s combining macron: MathJax sets it beside the z
            assert field not in raw, (name, field)
    q, _ = _one(question(grader, load_problem(ROOT / "problems/depthsort-slides-scene.toml"), "en"))
    assert r"\bar{z}" in _text(q, "generalfeedback/text")
    q, _ = _one(question(grader, load_problem(ROOT / "problems/phong-specular.toml"), "en"))
    assert "}^{s}" in _text(q, "generalfeedback/text")        # {(0, R·V)}^{s}: a real superscript


_HOSTILE = '''id = "hostile-tex"
topic = "backface"
title = { vi = "Đề {#1} \\\\(x\\\\) $$y$$", en = "Title {#1} \\\\(x\\\\) $$y$$" }
[given]
points = { A = [1, 0, 0], B = [0, 0, -1], C = [-1, 0, 0], D = [0, 0, 1], E = [0, 1, 0] }
eye = [5, 5, 5]
[given.faces]
"{#2}" = ["A", "E", "D"]
"\\\\(F\\\\)" = ["C", "D", "E"]
"$$G$$" = ["A", "B", "E"]
"BCE" = ["B", "C", "E"]
"ADCB" = ["A", "D", "C", "B"]
'''


def test_placeholders_and_mathjax_delimiters_in_names_show_as_written():
    """A name "{#2}" is not the place of blank 2; "\\(F\\)" and "$$G$$" are not formulas: Moodle's
    filter finds no delimiter in the HTML (numeric entities) and MathJax skips them
    (tex2jax_ignore)."""
    problem = parse_problem(_HOSTILE)
    q, raw = _one(question(Grader("en"), problem, "en"))
    assert check_question(q, raw) == []
    text = _text(q, "questiontext/text")
    outside = re.sub(r"\\\(.*?\\\)", "", text)          # our own formulas taken away
    assert "{#" not in text and "\\(" not in outside and "$$" not in text
    statement = text.split("<p>", 2)[1]
    assert statement.startswith('<span class="tex2jax_ignore">') and "&#92;(F&#92;)" in statement
    sets = [b for b in parse_cloze(text) if b.qtype == "MULTIRESPONSE"]
    assert {"{#2}", "\\(F\\)", "$$G$$"} <= {shown(a.answer) for a in sets[0].alts}
    # the blanks are the pyramid's: 5 faces × (3 + 3 + 1 + 1) and 4 sets
    assert len(parse_cloze(text)) == 44


def test_every_text_field_is_cdata_and_keeps_its_spaces():
    """"N_A đã" arrived as "N_Ađã" when the feedback was escaped text."""
    q, raw = _one(question(Grader("vi"), load_problem(ROOT / "problems/lambert-abc.toml"), "vi"))
    assert raw.count(b"<text><![CDATA[") == len(q.findall(".//text")) - len(
        [t for t in q.iter("text") if not t.text])
    assert b"\n" not in re.sub(rb">\s*\n\s*<", b"><", raw.split(b"?>", 1)[1]).strip()   # no line break inside a text


# --- planes, decimals ---------------------------------------------------------------------------

def test_a_plane_blank_is_normalised_by_its_d():
    """P1: 2x + y + 3z − 12 = 0 as given: its blanks take (2; 1; 3; −12) and the question says
    D = −12, the one multiple of the plane with that D."""
    q, _ = _one(question(Grader("en"), load_problem(ROOT / "problems/zbuffer-two-planes-pixel.toml"), "en"))
    text = _text(q, "questiontext/text")
    assert re.search(r"with \\\(D = - ?12\\\)", text)
    right = [float(next(a.answer for a in b.alts if a.fraction == 1)) for b in parse_cloze(text)[:4]]
    assert right == [2, 1, 3, -12]
    # the multiple a student may still write, which cgsolve accepts, is a difference the notes state
    assert "here only the plane with the coefficient the question gives" in _text(q, "generalfeedback/text")


def test_a_plane_through_the_origin_is_normalised_by_its_first_coefficient():
    """P: 2y + z = 0 (D = 0): the question gives B = 2 instead."""
    text = (ROOT / "problems/zbuffer-two-planes-pixel.toml").read_text(encoding="utf-8").replace(
        "P1 = { A = 2, B = 1, C = 3, D = -12 }", "P1 = { A = 0, B = 2, C = 1, D = 0 }")
    q, _ = _one(question(Grader("en"), parse_problem(text), "en"))
    assert re.search(r"with \\\(B = 2\\\)", _text(q, "questiontext/text"))


@pytest.mark.parametrize("lang,decimal,said", [
    ("vi", None, "dấu phẩy thập phân (2,5)"), ("vi", "point", "dấu chấm thập phân (2.5)"),
    ("en", None, "decimal point (2.5)"), ("en", "comma", "decimal comma (2,5)")])
def test_the_question_says_the_separator_the_site_reads(lang, decimal, said):
    q, _ = _one(question(Grader(lang), _lambert("", '["I"]'), lang, decimal))
    assert said in _text(q, "questiontext/text")
    if lang == "vi" and decimal is None:     # the notes' numbers too
        assert "(2,1 thay cho 2,1036)" in _text(q, "generalfeedback/text")


def test_cli_decimal_option_and_the_size_said_before_writing(tmp_path, capsys):
    out = tmp_path / "b.xml"
    rc = main(["moodle", str(ROOT / "problems/lambert-abc.toml"), "--count", "1", "--seed", "1",
               "-o", str(out), "--lang", "en", "--decimal", "comma"])
    err = capsys.readouterr().err
    assert rc == 0 and "decimal comma (2,5)" in out.read_text(encoding="utf-8")
    assert re.search(r"writing 1 questions, [0-9.]+ MB", err)


def test_a_bank_over_the_limit_is_refused_before_any_work(tmp_path, capsys):
    out = tmp_path / "b.xml"
    paths = [str(ROOT / "problems/lambert-abc.toml"), str(ROOT / "problems/phong-quad.toml"),
             str(ROOT / "problems/gouraud-rectangle.toml")]
    count = MAX_BANK_QUESTIONS // 3 + 1
    rc = main(["moodle", *paths, "--count", str(count), "--seed", "1", "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 2 and f"at most {MAX_BANK_QUESTIONS}" in err and err.count("\n") == 1
    assert not out.exists()


# --- faces: Moodle's multiple-response scoring ---------------------------------------------------

def test_a_face_set_takes_one_mth_per_wrong_face():
    """Visible from P(5, 5, 5): AED, CDE, ABE (n = 3); BCE and ADCB wrong (m = 2). In the Cloze
    set: +1/3 each right face, −1/2 each wrong one (and "none"); all three and BCE: 1/2."""
    q, _ = _one(question(Grader("en"), load_problem(ROOT / "problems/backface-pyramid-p555.toml"), "en"))
    visible = next(b for b in parse_cloze(_text(q, "questiontext/text")) if b.qtype == "MULTIRESPONSE")
    credit = {shown(a.answer): a.fraction for a in visible.alts}
    assert credit == pytest.approx({"AED": 1 / 3, "CDE": 1 / 3, "ABE": 1 / 3, "BCE": -0.5, "ADCB": -0.5,
                                    "none": -0.5}, abs=1e-6)
    assert math.isclose(max(0, sum(credit[f] for f in ("AED", "CDE", "ABE", "BCE"))), 0.5, abs_tol=1e-6)


def test_a_missing_output_folder_is_one_line_before_any_work(tmp_path, capsys):
    out = tmp_path / "no such folder" / "b.xml"
    rc = main(["moodle", str(ROOT / "problems/lambert-abc.toml"), "--count", "1", "--seed", "1", "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "no such folder" in err and ".tmp" not in err
    assert list(tmp_path.iterdir()) == []
