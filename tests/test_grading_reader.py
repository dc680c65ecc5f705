"""Issue 17: one reader for every answer kind. Phrasings of my own, per answer kind, with the
verdict worked out by hand (values below, from the problem files and the slides' rules).

lambert-abc: A(0,0,1) B(1,0,0) C(0,1,0): N = AB × AC = (1, 1, 1); one light of intensity 9
  along (√2, 3, 4) (|L| = √27 = 3√3), kd = 1/4: cos θ = (√2 + 7)/(√3·3√3) = (7 + √2)/9 ≈ 0,9349,
  I = 9 · 1/4 · cos θ = (7 + √2)/4 ≈ 2,1036.
backface-pyramid-p555, eye P(5, 5, 5): AED N = (1, 1, 1), V = P − A = (4, 5, 5), V·N = 14:
  visible; BCE N = (−1, 1, −1), V = P − B = (5, 5, 6), V·N = −6: hidden; visible AED, CDE, ABE,
  hidden BCE, ADCB, none edge-on (course/NOTES.md).
gouraud-rectangle: unit square A(0,0) 8, B(1,0) 9, C(1,1) 2, D(0,1) 4, point (1/2, 1/2): on AD
  I₄ = (8 + 4)/2 = 6 at x₄ = 0, on BC I₅ = (9 + 2)/2 = 5,5 at x₅ = 1, I = (6 + 5,5)/2 = 5,75.
vectors-slides-operations: a = (1, 2, 2), b = (2, −1, 2): |a| = 3, a + b = (3, 1, 4), a·b = 4,
  a × b = (2·2 − 2·(−1), 2·2 − 1·2, 1·(−1) − 2·2) = (6, 2, −5), cos θ = 4/9, θ = acos(4/9) ≈ 63,61°.
zbuffer-two-planes-pixel: P1: 2x + y + 3z − 12 = 0, P2: −x + y + 2z − 4 = 0; at (1, 1) z(P1) = 9/3
  = 3, z(P2) = 4/2 = 2: P2 is nearer (smaller z); at (4, 2) z(P1) = 2/3, z(P2) = 6/2 = 3: P1.
zbuffer-two-rectangles: P (z = 5) covers x, y ≤ 2, Q (plane z = x + y) covers x, y in [1, 3]: pixel
  (3, 0) is covered by neither, so z of P there does not exist and the pixel shows the background;
  the depth buffer by rows (y = 0 first), smaller z nearer, max where nothing is drawn:
  5 5 5 max / 5 2 3 4 / 5 3 4 5 / max 4 5 6.
depthsort-slides-scene: average z of G = 10, T = (5 + 7 + 6)/3 = 6, S = (6 + 6 + 4 + 4)/4 = 5;
  far to near (decreasing z): G, T, S, drawn in that order (T and S do not overlap in x).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from solver import load_problem, parse_problem
from solver.expr import evaluate
from solver.grading import Grader
from solver.grading import answers as A

ROOT = Path(__file__).resolve().parents[1]


def P(name):
    return load_problem(ROOT / "problems" / f"{name}.toml")


LAMBERT, PYRAMID, GOURAUD = P("lambert-abc"), P("backface-pyramid-p555"), P("gouraud-rectangle")
VECTORS, PLANES, RECTS, SCENE = (P("vectors-slides-operations"), P("zbuffer-two-planes-pixel"),
                                 P("zbuffer-two-rectangles"), P("depthsort-slides-scene"))

# (problem, part, answer as a student writes it, verdict by hand)
PHRASINGS = [
    # numbers: a name, a chain, a unit, a remark, a sentence around them
    (LAMBERT, "I", "Cường độ sáng I xấp xỉ 2,104 (làm tròn 3 chữ số)", "correct"),
    (LAMBERT, "I", "Kết quả cuối cùng: I ≈ 2,1036 đơn vị", "correct"),
    (LAMBERT, "I", "khoảng hai phẩy một", "partial"),                  # 2,1 in words: one decimal, one step coarse
    (LAMBERT, "I", "2,10 hoặc 2,50", "invalid"),                       # two candidates that disagree
    (LAMBERT, "cos.1", "cos θ = (7 + √2)/9", "correct"),
    (VECTORS, "len_a", "|a| = √9 = 3", "correct"),
    (VECTORS, "cos", "cos θ = 4/9 ≈ 0,444", "correct"),
    (VECTORS, "angle_deg", "θ ≈ 63,61 độ", "correct"),
    (GOURAUD, "I", "Kết quả: I = 5,75.", "correct"),
    (GOURAUD, "left.I", "I₄ = 6 (trung bình của 8 và 4)", "correct"),
    (GOURAUD, "I", "I₄ = 6; I₅ = 5,5 ⇒ I = 5,75", "correct"),
    (GOURAUD, "right.I", "I₄ = 6; I₅ = 5,5 ⇒ I = 5,75", "correct"),   # the clause that names I₅
    (PYRAMID, "faces.BCE.VdotN", "V·N = −6 < 0 nên mặt BCE khuất", "correct"),
    (PLANES, "z.P1.1,1", "z = (12 − 2 − 1)/3 = 3", "correct"),
    (RECTS, "z.P.3,0", "P không phủ tới điểm ảnh này", "correct"),     # z does not exist there
    # vectors
    (LAMBERT, "N", "Pháp tuyến N = AB × AC = (1; 1; 1)", "correct"),
    (PYRAMID, "faces.BCE.V", "V = P − B = (5; 5; 6)", "correct"),
    (VECTORS, "cross", "a × b = 6i + 2j − 5k", "correct"),
    (VECTORS, "sum", "a + b = (3; 1; 4) (cộng từng thành phần)", "correct"),
    (LAMBERT, "N", "(1; 1)", "invalid"),
    # sets of faces
    (PYRAMID, "visible", "Các mặt nhìn thấy được: AED, CDE, ABE", "correct"),
    (PYRAMID, "visible", "AED, CDE, ABE thấy; BCE, ADCB khuất", "correct"),
    (PYRAMID, "hidden", "AED, CDE, ABE thấy; BCE, ADCB khuất", "correct"),
    (PYRAMID, "hidden", "chỉ BCE và ADCB bị loại", "correct"),
    (PYRAMID, "hidden", "nhìn thấy ABE, AED, CDE; các mặt còn lại bị khuất", "correct"),
    (PYRAMID, "edge_on", "không có mặt nào song song tia nhìn", "correct"),
    (PYRAMID, "visible", "khuất: BCE, ADCB", "invalid"),               # says which are hidden, not visible
    # verdicts
    (PYRAMID, "faces.AED.status", "AED nhìn thấy (V·N = 14 > 0)", "correct"),
    (PYRAMID, "faces.BCE.status", "Vì V·N < 0 nên BCE không được vẽ", "correct"),
    (PYRAMID, "faces.BCE.status", "nhìn thấy, vì V·N = −6", "incorrect"),
    (PYRAMID, "faces.BCE.status", "chắc là vậy", "invalid"),
    # orders
    (SCENE, "draw_order", "Vẽ lần lượt G, rồi T, cuối cùng S", "correct"),
    (SCENE, "sorted", "G (z̄ = 10) → T (z̄ = 6) → S (z̄ = 5)", "correct"),
    (SCENE, "draw_order", "S rồi T rồi G", "incorrect"),
    # the surface seen at a pixel
    (PLANES, "visible.1,1", "Điểm ảnh (1; 1) thấy P2 vì z nhỏ hơn", "correct"),
    (PLANES, "visible.4,2", "là P1.", "correct"),
    (PLANES, "visible.1,1", "P1 hoặc P2", "invalid"),
    (RECTS, "visible.3,0", "không mặt nào phủ, nên là màu nền", "correct"),
    # planes, as the lecture writes them and as any multiple
    (PLANES, "plane.P2", "−x + y + 2z − 4 = 0", "correct"),
    (PLANES, "plane.P2", "P2: x − y − 2z + 4 = 0", "correct"),
    (PLANES, "plane.P1", "(2; 1; 3; −12)", "correct"),
    (PLANES, "plane.P1", "0x + 2y + 3z − 12 = 0", "incorrect"),
    (PLANES, "plane.P1", "3z = 12 − 2x − y", "correct"),
    (PLANES, "plane.P2", "A = −1; B = 1; C = 2; D = −4", "correct"),
    # printed forms a teacher reads without effort
    (VECTORS, "dot", "bằng bốn", "correct"),
    (VECTORS, "len_a", "căn(1 + 4 + 4) = 3", "correct"),
    (LAMBERT, "cos.1", "cos θ = căn 2/9 + 7/9", "correct"),
    (GOURAUD, "I", "5 3/4", "correct"),
    (VECTORS, "cos", "4:9", "correct"),
    (VECTORS, "angle_deg", "63°37′", "correct"),                       # 63 + 37/60 = 63,617 ≈ 63,612
    (LAMBERT, "I", "'2,1036", "correct"),                               # a spreadsheet's text mark
    (PYRAMID, "faces.BCE.status", "bij khuaats", "correct"),           # Telex with the input method off
    (PYRAMID, "faces.AED.status", "nhin thay duoc", "correct"),        # no accents
    (PYRAMID, "faces.BCE.status", "ko thấy", "correct"),
    (PYRAMID, "hidden", "tất cả trừ AED, CDE, ABE", "correct"),
    (PYRAMID, "visible", "nhìn thấy: AED, CDE, ABE; khuất: BCE, ADCB", "correct"),
    (PYRAMID, "hidden", "nhìn thấy: AED, CDE, ABE; khuất: BCE, ADCB", "correct"),
    (SCENE, "sorted", "z(S) < z(T) < z(G)", "correct"),               # keys increasing: far to near is G, T, S
    (SCENE, "draw_order", "G-T-S", "correct"),
    (VECTORS, "cross", "−(b × a) = (6; 2; −5)", "correct"),
    (LAMBERT, "n", "(√3/3)(1; 1; 1)", "correct"),
    (RECTS, "visible.3,0", "nằm ngoài cả P lẫn Q", "correct"),
    (RECTS, "depth", "hàng y = 0: 5 5 5 max; hàng y = 1: 5 2 3 4; hàng y = 2: 5 3 4 5; hàng y = 3: max 4 5 6",
     "correct"),
]


@pytest.mark.parametrize("problem, part, answer, verdict", PHRASINGS,
                         ids=[f"{p.id}:{part}:{a}" for p, part, a, _ in PHRASINGS])
def test_phrasings_read_as_a_teacher_reads_them(problem, part, answer, verdict):
    for lang in ("vi", "en"):
        r = Grader(lang).grade_part(problem, part, answer)
        assert r.verdict == verdict, (lang, r)


@pytest.mark.parametrize("blank", ["-", "—", "?", "??", "...", "bỏ trống", "Không biết", "không làm", "em không biết làm"])
@pytest.mark.parametrize("problem, part", [(PYRAMID, "visible"), (PYRAMID, "faces.BCE.status"), (LAMBERT, "I"),
                                           (LAMBERT, "N"), (SCENE, "draw_order"), (PLANES, "visible.1,1")])
def test_a_blank_written_as_a_mark_or_in_words_is_missing(problem, part, blank):
    r = Grader("vi").grade_part(problem, part, blank)
    assert r.verdict == "missing", r


def test_powers_of_ten_as_printed():
    assert evaluate("3,1·10⁻⁸").value == 3.1e-8
    assert evaluate("6·10⁻²").value == 0.06
    assert evaluate("4,5·10^-4").value == 4.5e-4
    assert evaluate("4,5·10^-4").half_ulp == pytest.approx(5e-6)       # the last place written: 10^-5
    v = A.vector("(2,5·10⁻³; 0; 1)", 3)
    assert [c.value for c in v.components] == [0.0025, 0.0, 1.0]


def test_a_wrong_claim_beside_a_right_conclusion_is_the_reason_credit_and_named():
    # BCE is hidden (V·N = −6): the verdict is right, the claim V·N = −9 is not
    r = Grader("vi").grade_part(PYRAMID, "faces.BCE.status", "BCE bị khuất do V·N = −9 < 0")
    assert (r.verdict, r.score) == ("partial", 0.5), r
    assert "V·N = −9" in r.feedback and "−6" in r.feedback and "V·N của mặt BCE" in r.feedback
    # cos θ is (7 + √2)/9 ≈ 0,93, not 0,81: I = 2,1036 is right, its justification is not
    r = Grader("en").grade_part(LAMBERT, "I", "I = 2,1036 (since cos θ₁ = 0,81)")
    assert (r.verdict, r.score) == ("partial", 0.5) and "cos θ₁ = 0,81" in r.feedback, r


def test_a_right_claim_is_silent():
    r = Grader("vi").grade_part(PYRAMID, "faces.BCE.status", "khuất vì V·N = −6 < 0")
    assert (r.verdict, r.feedback) == ("correct", "đúng"), r
    r = Grader("vi").grade_part(PYRAMID, "faces.AED.status", "thấy vì V·N = 14 ≥ 0")
    assert (r.verdict, r.feedback) == ("correct", "đúng"), r


def test_a_wrong_sign_claimed_is_a_wrong_reason():
    # AED: V·N = 14, so "V·N < 0" is false although "thấy" is right
    r = Grader("vi").grade_part(PYRAMID, "faces.AED.status", "thấy được vì V·N < 0")
    assert (r.verdict, r.score) == ("partial", 0.5), r


def test_a_claim_written_with_the_problems_points():
    # V of BCE is P − B = (5, 5, 6) (B the face's first vertex), not P = (5, 5, 5) itself
    r = Grader("vi").grade_part(PYRAMID, "faces.BCE.VdotN", "V·N = −6 vì V = P")
    assert (r.verdict, r.score) == ("partial", 0.5) and "V = P" in r.feedback and "(5; 5; 6)" in r.feedback, r
    assert Grader("vi").grade_part(PYRAMID, "faces.BCE.VdotN", "V·N = −6 vì V = P − B").verdict == "correct"


def test_a_claim_said_of_every_face_of_a_set_is_checked_for_each():
    # visible AED (V·N = 14), CDE (4), ABE (4): "V·N > 0" holds for each, "V·N < 0" for none
    assert Grader("vi").grade_part(PYRAMID, "visible", "AED, CDE, ABE vì V·N > 0").verdict == "correct"
    r = Grader("vi").grade_part(PYRAMID, "visible", "AED, CDE, ABE do V·N là số âm")
    assert (r.verdict, r.score) == ("partial", 0.5) and "V·N" in r.feedback, r


def test_the_reason_credit_is_configurable():
    text = (ROOT / "problems" / "backface-pyramid-p555.toml").read_text(encoding="utf-8")
    text = text.replace("[given]", "[grading]\nreason_credit = 0.25\n\n[given]", 1)
    problem = parse_problem(text, "<p555>")
    r = Grader("en").grade_part(problem, "faces.BCE.status", "hidden because V·N = 6 > 0")
    assert r.score == 0.25, r


def test_a_claimed_intermediate_is_carried_forward():
    # the student's cos θ = 0,8 gives I = 9 · 0,25 · 0,8 = 1,8: wrong, but it follows from their cos θ
    r = Grader("en").grade_part(LAMBERT, "I", "cos θ = 0,8 ⇒ I = 9·0,25·0,8 = 1,8")
    assert r.ecf and r.verdict == "partial", r
    r = Grader("en").grade_part(LAMBERT, "I", "cos θ = 0,8 ⇒ I = 2,5")      # follows from nothing
    assert not r.ecf and r.verdict == "incorrect", r


def test_review_says_what_was_read_past_and_what_could_not_be_mapped():
    r = Grader("vi").grade_part(LAMBERT, "I", "2,1036 (em tính bằng máy)")
    assert r.verdict == "correct" and r.review and "em tính bằng máy" in r.review, r
    assert Grader("vi").grade_part(LAMBERT, "I", "Vậy I = 2,1036").review is None
    r = Grader("en").grade_part(SCENE, "sorted", "G, T, S (z̄ = 8)")       # no polygon has the key 8
    assert r.review and "z̄ = 8" in r.review, r


def test_invalid_says_what_the_part_expects_in_the_rows_language():
    expects = [(LAMBERT, "I", "cần một số", "expected a number"),
               (LAMBERT, "N", "véc tơ", "vector"),
               (PYRAMID, "visible", "tên các mặt", "face names"),
               (PYRAMID, "faces.BCE.status", "nhìn thấy", "visible"),
               (SCENE, "draw_order", "thứ tự", "order"),
               (PLANES, "visible.1,1", "tên một mặt", "surface name"),
               (PLANES, "plane.P1", "mặt phẳng", "plane")]
    for problem, part, vi, en in expects:
        rv = Grader("vi").grade_part(problem, part, "em nghĩ là như vậy")
        re_ = Grader("en").grade_part(problem, part, "em nghĩ là như vậy")
        assert rv.verdict == "invalid" and vi in rv.feedback, rv
        assert re_.verdict == "invalid" and en in re_.feedback, re_


def _graded_parts(problem):
    from solver import solve
    from solver.grading.kinds import kind_of
    from solver.parts import Kind
    return [p for p in solve(problem).answers if kind_of(problem, p)[0].kind is not Kind.RECORD]


BUNDLED = sorted((ROOT / "problems").glob("*.toml"))
_LETTER = re.compile(r"(?:ký tự không hợp lệ|unexpected character) '([^']*)'")


@pytest.mark.parametrize("path", BUNDLED, ids=[p.stem for p in BUNDLED])
def test_no_feedback_calls_a_vietnamese_letter_an_invalid_character(path):
    problem = load_problem(path)
    answers = ["không biết làm sao", "đây là mặt phẳng ở phía trước", "ừ thì ô đó", "Mặt ấy được tô màu đỏ"]
    for lang in ("vi", "en"):
        g = Grader(lang)
        for part in _graded_parts(problem):
            for text in answers:
                r = g.grade_part(problem, part, text)
                assert r.verdict in ("invalid", "missing", "incorrect", "correct", "partial"), r
                found = _LETTER.search(r.feedback)
                assert not (found and found.group(1).isalpha()), (part, text, r.feedback)
