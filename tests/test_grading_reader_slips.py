"""Issue 17, the reader's general mechanisms for writing the first corpus's holdout showed
missed: a verdict word with a slip, a sign said in words, a plane without "= 0", an empty cell
of a table, a working chain's last value as the conclusion. Examples of my own; the values by
hand (course/NOTES.md and the problem files):

backface-pyramid-p555, eye P(5, 5, 5): AED N = (1, 1, 1), V = P − A = (4, 5, 5), V·N = 14:
  visible; BCE N = (−1, 1, −1), V = P − B = (5, 5, 6), V·N = −5 + 5 − 6 = −6: hidden; visible
  AED, CDE, ABE; hidden BCE, ADCB.
zbuffer-two-planes-pixel: P1 is 2x + y + 3z − 12 = 0, i.e. (2; 1; 3; −12) up to a multiple.
zbuffer-two-rectangles: P (z = 5) covers x, y ≤ 2, Q (z = x + y) covers x, y in [1, 3]; at pixel
  (3, 0) neither: the background. The depth buffer by rows (y = 0 first), smaller z nearer, max
  where nothing is drawn: 5 5 5 max / 5 2 3 4 / 5 3 4 5 / max 4 5 6; the frame:
  P P P nền / P Q Q Q / P Q Q Q / nền Q Q Q.
gouraud-rectangle: I₄ = (8 + 4)/2 = 6, I₅ = (9 + 2)/2 = 5,5, I = (6 + 5,5)/2 = 5,75.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from solver import load_problem
from solver.grading import Grader

ROOT = Path(__file__).resolve().parents[1]


def P(name):
    return load_problem(ROOT / "problems" / f"{name}.toml")


PYRAMID, PLANES, RECTS, GOURAUD = (P("backface-pyramid-p555"), P("zbuffer-two-planes-pixel"),
                                   P("zbuffer-two-rectangles"), P("gouraud-rectangle"))


def grade(problem, part, text, lang="vi"):
    return Grader(lang).grade_part(problem, part, text)


# --- a verdict word with a slip ----------------------------------------------------------

@pytest.mark.parametrize("part, text, read_as", [
    ("faces.BCE.status", "khuât", "khuất"),            # a mark slipped: the letters are khuất's
    ("faces.AED.status", "thây", "thấy"),
    ("faces.AED.status", "nhìn thây", "thấy"),
    ("faces.BCE.status", "bị khuât vì V·N = −6 < 0", "khuất"),
    ("faces.BCE.status", "khuaat", "khuất"),           # one letter too many
    ("faces.BCE.status", "khuta", "khuất"),            # two letters swapped
])
def test_a_verdict_word_with_one_slip_is_read_and_marked_for_review(part, text, read_as):
    for lang in ("vi", "en"):
        r = grade(PYRAMID, part, text, lang)
        assert (r.verdict, r.score) == ("correct", 1.0), (lang, r)
        assert r.review and f"→ {read_as}" in r.review, (lang, r)
    assert "từ gần nhất" in grade(PYRAMID, part, text, "vi").review


def test_a_verdict_word_in_telex_or_with_its_tone_misplaced_is_read_and_shown():
    for part, text, shown in (("faces.BCE.status", "khuaats", "khuaats → khuất"),
                              ("faces.BCE.status", "bij khuaats", "khuaats → khuất"),
                              ("faces.AED.status", "thâý", "thâý →")):
        r = grade(PYRAMID, part, text)
        assert r.verdict == "correct" and shown in r.review, r
    # typed without its accents, as listed by the topic: read without a doubt, nothing to review
    for part, text in (("faces.BCE.status", "bi khuat"), ("faces.AED.status", "nhin thay")):
        r = grade(PYRAMID, part, text)
        assert r.verdict == "correct" and r.review is None, r


def test_an_english_verdict_word_with_a_slip():
    r = grade(PYRAMID, "faces.AED.status", "visble", "en")
    assert r.verdict == "correct" and "visble → visible" in r.review, r


def test_slips_in_a_set_of_faces():
    # visible AED, CDE, ABE: "thây" and "khuât" read, each set to its own verdict
    for part, text in (("visible", "AED, CDE, ABE thây; BCE, ADCB khuât"),
                       ("hidden", "thây AED, CDE, ABE; khuât BCE, ADCB")):
        r = grade(PYRAMID, part, text)
        assert (r.verdict, r.score) == ("correct", 1.0), r
        assert "thây → thấy" in r.review and "khuât → khuất" in r.review, r


def test_only_the_topics_verdict_words_are_guessed_at():
    # "than" is one letter from "thay", but an English word of 4 letters is never guessed at
    assert grade(PYRAMID, "faces.BCE.status", "smaller than zero", "en").verdict == "invalid"
    # "hiden" is one slip from "hidden" and from "hiện" (shown): two meanings, no guess
    assert grade(PYRAMID, "faces.BCE.status", "hiden", "en").verdict == "invalid"
    # a right verdict word is read as it is, with nothing to review
    r = grade(PYRAMID, "faces.BCE.status", "khuất")
    assert r.verdict == "correct" and r.review is None, r


def test_a_word_that_is_two_words_without_its_marks_is_guessed_only_when_nothing_else_reads():
    # "nen" is nên (so) or nền (the background): alone, for a pixel's owner, it is nền
    r = grade(RECTS, "visible.3,0", "nen")
    assert r.verdict == "correct" and "nen → nền" in r.review, r
    # beside a name, the name is the answer and "nen" is read past
    assert grade(RECTS, "visible.0,0", "P nen").verdict == "correct"


# --- a sign said in words ----------------------------------------------------------------

@pytest.mark.parametrize("text, lang", [("âm 6", "vi"), ("âm sáu", "vi"), ("V·N = âm 6 < 0", "vi"),
                                        ("minus 6", "en"), ("negative 6", "en")])
def test_a_sign_said_in_words(text, lang):
    r = grade(PYRAMID, "faces.BCE.VdotN", text, lang)      # V·N of BCE is −6
    assert (r.verdict, r.score) == ("correct", 1.0), r


def test_a_sign_word_without_a_number_is_still_the_relation():
    assert grade(PYRAMID, "faces.BCE.status", "khuất vì V·N âm, bằng −6").verdict == "correct"
    r = grade(PYRAMID, "faces.AED.status", "thấy vì V·N âm")       # AED: V·N = 14, not negative
    assert (r.verdict, r.score) == ("partial", 0.5), r


# --- a plane without "= 0" -----------------------------------------------------------------

@pytest.mark.parametrize("text, verdict", [
    ("2x + y + 3z − 12", "correct"),
    ("3z + y + 2x − 12", "correct"),            # terms in any order
    ("−4x − 2y − 6z + 24", "correct"),          # a multiple (−2)
    ("P1: 2x + y + 3z − 12", "correct"),
    ("2x + y + 3z − 10", "incorrect"),
    ("2x + y + 3z", "incorrect"),               # D = 0 ≠ −12
    ("x^2 + y − 12", "invalid"),                # not linear
])
def test_a_plane_written_without_equals_zero(text, verdict):
    assert grade(PLANES, "plane.P1", text).verdict == verdict


# --- an empty cell of a table ----------------------------------------------------------------

@pytest.mark.parametrize("part, text", [
    ("depth", "5 5 5 -\n5 2 3 4\n5 3 4 5\n- 4 5 6"),
    ("depth", "5 5 5 x | 5 2 3 4 | 5 3 4 5 | x 4 5 6"),
    ("depth", "5 5 5 —\n5 2 3 4\n5 3 4 5\n— 4 5 6"),
    ("depth", "5\t5\t5\t\n5\t2\t3\t4\n5\t3\t4\t5\n\t4\t5\t6"),       # a spreadsheet's empty cells
    ("depth", "5,5,5,\n5,2,3,4\n5,3,4,5\n,4,5,6"),
    ("frame", "P P P -\nP Q Q Q\nP Q Q Q\n- Q Q Q"),
    ("frame", "P,P,P,\nP,Q,Q,Q\nP,Q,Q,Q\n,Q,Q,Q"),
])
def test_an_empty_cell_is_a_pixel_nothing_covers(part, text):
    r = grade(RECTS, part, text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


def test_an_empty_cell_where_a_surface_is_drawn_is_a_wrong_cell():
    r = grade(RECTS, "depth", "5 5 5 -\n5 - 3 4\n5 3 4 5\n- 4 5 6")      # (1, 1) holds z = 2
    assert r.verdict == "partial" and r.score == pytest.approx(15 / 16), r


# --- a working chain: its last value is the conclusion --------------------------------------

def test_the_last_value_of_a_chain_is_the_conclusion_and_the_others_are_working():
    # (6 + 5,5)/2 is 5,75: the working is right, the 5,57 concluded from it is not
    r = grade(GOURAUD, "I", "I = (6 + 5,5)/2 = 5,57")
    assert r.verdict == "incorrect" and "5,57" in r.feedback and "(6 + 5,5)/2" in r.feedback, r
    # a slip in the working before the right value: the value is graded, the slip named
    r = grade(GOURAUD, "I", "I = (6 + 5)/2 = 5,75")
    assert (r.verdict, r.score) == ("partial", 0.5) and "(6 + 5)/2" in r.feedback, r


# --- two readings of one answer: the policy's score, both readings for the teacher ------------

VECTORS, LAMBERT = P("vectors-slides-operations"), P("lambert-abc")
# vectors-slides-operations: cos θ = a·b/(|a||b|) = 4/9 ≈ 0,444, θ = acos(4/9) ≈ 63,61° ≈ 1,1102 rad.
# lambert-abc: cos θ = (7 + √2)/9 ≈ 0,9349, I = (7 + √2)/4 ≈ 2,1036.


def test_an_unmarked_radian_value_keeps_its_score_and_shows_both_readings():
    for lang, zero, rad in (("vi", "(0)", "(0,75)"), ("en", "(0)", "(0.75)")):
        r = grade(VECTORS, "angle_deg", "1,11", lang)
        assert r.score == 0.0, r                                  # unmarked: the policy reads degrees
        assert f"1,11° {zero}" in r.review and f"1,11 rad {rad}" in r.review, r
    assert "hai cách đọc" in grade(VECTORS, "angle_deg", "1,11").review
    assert "two readings" in grade(VECTORS, "angle_deg", "1,11", "en").review
    # right in degrees: nothing to choose (in radians 63,61 earns nothing)
    assert grade(VECTORS, "angle_deg", "63,61").review is None
    # marked rad: one reading only, the radians credit
    r = grade(VECTORS, "angle_deg", "1,11 rad")
    assert r.score == 0.75 and r.review is None, r


def test_a_bare_number_that_is_another_asked_quantity_is_shown_for_review():
    r = grade(VECTORS, "angle_deg", "0,444")                       # cos θ written where θ is asked
    assert r.score == 0.0 and "0,444" in r.review and "cos θ (1)" in r.review, r
    r = grade(LAMBERT, "I", "0,935", "en")                          # cos θ, not I
    assert r.score == 0.0 and "cos θ" in r.review and "two readings" in r.review, r
    # named by the student as the asked quantity: one reading, nothing to review
    assert grade(LAMBERT, "I", "I = 0,935").review is None
    # the same quantity of another face is no second reading (V·N of CDE and ABE are 4, BCE's −6)
    assert grade(PYRAMID, "faces.BCE.VdotN", "4").review is None


# --- "." as the product dot (Vietnamese writes a.b for a·b) ----------------------------------
# vectors-slides-operations: a·b = 1·2 + 2·(−1) + 2·2 = 4, |a| = √(1·1 + 2·2 + 2·2) = 3;
# lambert-abc: I = 9 · 0,25 · cos θ ≈ 9 · 0,25 · 0,9349 ≈ 2,104; n = N/|N| = (1; 1; 1)/√3.

@pytest.mark.parametrize("problem, part, text", [
    (VECTORS, "dot", "a.b = 1.2 + 2.(−1) + 2.2 = 4"),        # 1.2 as a decimal gives 1,4, not 4
    (VECTORS, "len_a", "|a| = √(1.1 + 2.2 + 2.2) = 3"),
    (LAMBERT, "I", "I = 9 . 0,25 . 0,9349 ≈ 2,10"),            # spaced: never a decimal point
    (LAMBERT, "n", "1/√3.(1; 1; 1)"),                          # before a bracket: never one either
    (GOURAUD, "I", "I = (6 + 5.5)/2 = 5.75"),                  # a decimal point that agrees stays one
])
def test_a_dot_between_numbers_read_as_the_product_where_the_working_says_so(problem, part, text):
    r = grade(problem, part, text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


def test_a_product_dot_does_not_hide_a_slip():
    # (6 + 5,5)/2 is 5,75 read either way ((6 + 5·5)/2 = 15,5): 5,57 stays wrong
    assert grade(GOURAUD, "I", "I = (6 + 5.5)/2 = 5.57").verdict == "incorrect"


# --- numbers in words with a decimal comma ---------------------------------------------------

@pytest.mark.parametrize("problem, part, text, verdict", [
    (GOURAUD, "I", "năm phẩy bảy lăm", "correct"),               # 5,75, digit by digit
    (GOURAUD, "I", "năm phẩy bảy mươi lăm", "correct"),          # 5,75, the decimals as a number
    (LAMBERT, "I", "hai phẩy một không", "correct"),              # 2,10
    (LAMBERT, "I", "two point one zero", "correct"),
    (GOURAUD, "I", "năm phẩy bảy", "partial"),                   # 5,7: one decimal, wrong in its last
])
def test_a_decimal_number_in_words(problem, part, text, verdict):
    for lang in ("vi", "en"):
        assert grade(problem, part, text, lang).verdict == verdict, (lang, text)


# --- phrases typed without accents, Telex with its tone key anywhere, yes and no --------------

@pytest.mark.parametrize("part, text", [
    ("faces.BCE.status", "ko thay"),             # read "không thay": the phrase is không thấy
    ("faces.BCE.status", "khong nhin thay"),
    ("faces.AED.status", "khong bi khuat"),
    ("faces.AED.status", "thaasy"),              # Telex, the tone key typed before the last vowel
    ("faces.BCE.status", "khuat vi V.N = -6 < 0"),
])
def test_phrases_without_accents_and_telex(part, text):
    r = grade(PYRAMID, part, text)
    assert (r.verdict, r.score) == ("correct", 1.0), r


@pytest.mark.parametrize("part, text, verdict", [
    ("faces.AED.status", "có", "correct"), ("faces.AED.status", "yes", "correct"),
    ("faces.BCE.status", "✗", "correct"), ("faces.BCE.status", "no", "correct"),
    ("faces.BCE.status", "có", "incorrect"),
])
def test_a_yes_or_no_alone_answers_is_it_visible_and_is_shown(part, text, verdict):
    r = grade(PYRAMID, part, text)
    assert r.verdict == verdict and r.review and "có/không" in r.review, r


def test_a_yes_inside_a_sentence_is_no_verdict():
    # "có" (has) in a sentence says nothing: the verdict is the sentence's own
    assert grade(PYRAMID, "faces.BCE.status", "mặt này có V·N < 0 nên khuất").verdict == "correct"


def test_the_background_without_accents_in_a_frame_table():
    assert grade(RECTS, "frame", "P P P nen\nP Q Q Q\nP Q Q Q\nnen Q Q Q").verdict == "correct"


# --- sets, orders and chains said another way ------------------------------------------------

def test_a_set_said_as_all_but_some():
    # visible = every face but the hidden BCE and ADCB
    for text in ("trừ BCE và ADCB", "tất cả trừ BCE và ADCB", "all except BCE, ADCB"):
        assert grade(PYRAMID, "visible", text).verdict == "correct", text


def test_an_order_said_again_in_full_at_the_end():
    # depthsort-piercing: P pierces Q (z = 2) along y = 3/2; P split: P.1 (z < 2) far, P.2 near:
    # drawn P.1, Q, P.2; the lead-in names P and its pieces, the last part the order
    piercing = P("depthsort-piercing")
    assert grade(piercing, "draw_order", "tách P thành P.1 và P.2; vẽ P.1, Q, P.2").verdict == "correct"
    assert grade(piercing, "draw_order", "tách P thành P.1 và P.2; vẽ P.2, Q, P.1").verdict != "correct"


def test_a_bare_value_concluded_after_the_named_working_is_the_answer():
    # lambert-abc: N = AB × AC = (1; 1; 1); AC × AB = (−1; −1; −1) turned round is the answer
    r = grade(LAMBERT, "N", "N = AC × AB = (−1; −1; −1), đổi hướng ⇒ (1; 1; 1)")
    assert r.verdict == "correct", r
    # a later clause naming another quantity does not take the answer's place
    assert grade(LAMBERT, "N", "N = (1; 1; 1) ⇒ I = 2,10").verdict == "correct"


def test_a_claim_after_a_separator_with_a_name_the_topic_does_not_declare():
    # I₄ = 6, I₅ = 5,5, then "Ip =" (not a declared symbol): three clauses, the last the answer
    r = grade(GOURAUD, "I", "I4 = 6; I5 = 5,5; Ip = 5,75")
    assert (r.verdict, r.score) == ("correct", 1.0), r


def test_an_ellipsis_in_a_formula_of_names():
    r = grade(LAMBERT, "I", "I = Id.kd + ... = 2,1036")
    assert r.verdict == "correct", r


def test_zero_in_words_for_a_number_shows_the_other_reading():
    # vectors-zero-vector: a = (0; 0; 0): |a| = 0, the angle with b does not exist
    zero = P("vectors-zero-vector")
    r = grade(zero, "len_a", "không")
    assert r.verdict == "correct" and "0 (1) / không xác định (0)" in r.review, r
    r = grade(zero, "angle_deg", "không", "en")
    assert r.verdict == "incorrect" and "0 (0) / undefined (1)" in r.review, r


def test_a_right_verdict_by_another_reading_beside_a_wrong_claim_is_the_reason_credit():
    # backface-pyramid-parallel-view: V = (0; 0; 1), ADCB lies in y = 0, N = (0; −2; 0), V·N = 0:
    # edge-on, visible by the slides, hidden by the strict test (both accepted); V·N = −2 is false
    parallel = P("backface-pyramid-parallel-view")
    r = grade(parallel, "faces.ADCB.status", "khuất vì V·N = −2")
    assert (r.verdict, r.score) == ("partial", 0.5) and "V·N = −2" in r.feedback, r
    assert grade(parallel, "faces.ADCB.status", "khuất vì V·N = 0").verdict == "correct"


@pytest.mark.parametrize("problem, part, text, score", [
    (PYRAMID, "faces.BCE.status", "khuất vì 6 < 0", 0.5),        # false by eye
    (PYRAMID, "faces.BCE.status", "khuất vì −6 < 0", 1.0),
    (RECTS, "visible.1,1", "Q vì 2 < 5", 1.0),                    # z(Q) = 1 + 1 = 2 < z(P) = 5
    (RECTS, "visible.1,1", "Q vì 5 < 2", 0.5),
    (LAMBERT, "I", "2,1036 (vì 0,93 > 1)", 0.5),
])
def test_a_comparison_of_two_numbers_in_the_reason_is_checked(problem, part, text, score):
    r = grade(problem, part, text)
    assert r.score == score, r
    if score < 1:
        assert "là sai" in r.feedback and r.review is None, r


# --- a value below the absolute tolerance ------------------------------------------------------
# backface-pyramid-tiny-coordinates: the seed pyramid scaled by 10⁻²⁰: N by 10⁻⁴⁰, V by 10⁻²⁰, so
# V·N = 14·10⁻⁶⁰ for AED and −6·10⁻⁶⁰ for BCE (p555's 14 and −6).

@pytest.mark.parametrize("part, text, verdict", [
    ("faces.BCE.VdotN", "−6·10⁻⁶⁰", "correct"),
    ("faces.BCE.VdotN", "6·10⁻⁶⁰", "incorrect"),          # the sign is what V·N ≥ 0 decides on
    ("faces.AED.VdotN", "1,4·10⁻⁵⁹", "correct"),
    ("faces.AED.VdotN", "1,4·10⁻²⁰", "incorrect"),        # within 10⁻⁶ of it, but not its magnitude
])
def test_a_value_below_the_absolute_tolerance_is_compared_by_its_magnitude(part, text, verdict):
    assert grade(P("backface-pyramid-tiny-coordinates"), part, text).verdict == verdict


def test_a_value_compared_with_the_answer_is_no_candidate():
    # phong-quad, M(1, 1) in the square [0, 4]², Ia·ka = 0,2, Il·kd = 8: N_P = (0; 0; 1),
    # N_Q = (0,45; 0,15; 0,8), N_M = (0,1125; 0,0375; 0,95), |N_M| ≈ 0,95737, cos θ ≈ 0,99230,
    # I ≈ 0,2 + 8·0,99230 ≈ 8,14; Gouraud: I_A = I_D = 8,2, I_B = I_C = 6,6, I_P = 8,2, I_Q = 6,6,
    # I = 8,2 − 1,6/4 = 7,8. A value after "than", "hơn", "so với" is the one compared with
    quad = P("phong-quad")
    for text, lang in (("about 8.14, higher than Gouraud's 7.8", "en"), ("8,14, lớn hơn 7,8 của Gouraud", "vi"),
                       ("8,14 so với 7,8", "vi")):
        r = grade(quad, "I", text, lang)
        assert r.verdict == "correct", (text, r)
    assert grade(quad, "I", "8,14 hoặc 7,8").verdict == "invalid"     # two candidates still disagree


def test_any_order_is_right_only_where_every_order_paints_the_same_picture():
    # depthsort-nonconvex-notch: T sits in the notch of the L, their projections share no
    # interior point (test 5 of the slides): either order paints the same picture
    notch = P("depthsort-nonconvex-notch")
    for text, lang in (("thứ tự nào cũng được vì hai hình chiếu rời nhau", "vi"), ("any order", "en")):
        r = grade(notch, "draw_order", text, lang)
        assert r.verdict == "correct", r
    # depthsort-slides-scene: the background G is drawn first: not any order
    scene = P("depthsort-slides-scene")
    assert grade(scene, "draw_order", "thứ tự nào cũng được").verdict == "incorrect"


def test_a_surface_named_by_its_place_in_the_problem():
    # zbuffer-two-planes-pixel lists P1 then P2; at (1, 1) z(P1) = 9/3 = 3, z(P2) = 4/2 = 2: P2
    for text, lang in (("mặt phẳng thứ hai", "vi"), ("the second plane", "en"), ("mặt thứ 2", "vi")):
        r = grade(PLANES, "visible.1,1", text, lang)
        assert r.verdict == "correct" and "P2" in r.review, (text, r)
    assert grade(PLANES, "visible.1,1", "mặt phẳng thứ nhất").verdict == "incorrect"
    assert grade(PLANES, "visible.1,1", "mặt thứ 7").verdict == "invalid"       # no seventh surface


# vectors-slides-operations: a = (1; 2; 2), b = (2; −1; 2): a·b = 2 − 2 + 4 = 4, |a| = |b| = 3,
# cos θ = 4/9. A value offered with "undefined" as its alternative is two answers; the same words
# in a remark about another case are not.
@pytest.mark.parametrize("text", ["4/9 hoặc không xác định", "không xác định hoặc 4/9",
                                  "cos θ = 4/9, hay không xác định"])
def test_a_value_hedged_with_undefined_is_two_answers(text):
    r = grade(P("vectors-slides-operations"), "cos", text)
    assert r.verdict == "invalid" and r.score == 0 and "hai đáp số khác nhau" in r.feedback


def test_undefined_in_a_remark_about_another_case_is_read_past():
    r = grade(P("vectors-slides-operations"), "cos", "4/9 (không xác định nếu a = 0)")
    assert r.verdict == "correct" and r.score == 1
