"""The book in the lecture's order (issue 18): the slides' own worked examples first, in the order
the lecture gives them, then the exercises by topic, then the special and edge cases in a part of
their own; the degenerate-face problem teaches its lesson; an angle prints its degree sign."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.errors import ProblemError
from solver.grading.grade import Grader
from solver.problem import parse_problem
from solver.report.build import GROUP_TITLES, build, build_book, outline
from solver.report.render_html import render_html
from solver.report.render_latex import compile_book, render_latex
from solver.report.text import render_text

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = sorted((ROOT / "problems").glob("*.toml"))

# The slides' "Ví dụ" slides, in the lecture's order (slides.md: back-face "Tìm các mặt phẳng nhìn
# thấy được từ điểm P(5, 5, 5)", Lambert "Cho ba điểm A(0,0,1), B(1,0,0) và C(0,1,0)", Gouraud
# "Mặt phẳng chữ nhật tạo bởi A(0,0), B(1,0), C(1,1) và D(0,1)", Phong "điểm M trong tứ giác ABCD").
LECTURE = ["backface-pyramid-p555", "lambert-abc", "gouraud-rectangle", "phong-quad"]
# NOTES.md "Edge cases a solver must handle explicitly": each of these is one of them
EDGE = {"backface-degenerate-face", "backface-pyramid-edge-on", "backface-pyramid-wrong-order",
        "backface-cube-eye-inside", "backface-pyramid-huge-coordinates", "backface-pyramid-tiny-coordinates",
        "vectors-zero-vector", "zbuffer-edge-on", "zbuffer-tie-le", "zbuffer-shared-edge", "depthsort-cycle",
        "depthsort-piercing", "lambert-collinear-face", "lambert-grazing-light", "lambert-behind-unclamped",
        "gouraud-triangle-scanline-vertex", "phong-zero-normal"}


@pytest.fixture(scope="module")
def solutions():
    return [solve(load_problem(p)) for p in PROBLEMS]


@pytest.fixture(scope="module")
def book_vi(solutions):
    return build_book(solutions, "vi", figures=False)


def test_the_book_opens_with_the_lectures_examples_in_the_lectures_order(book_vi):
    ids = [d.id for d in book_vi.documents]
    assert ids[:4] == LECTURE
    parts = outline(book_vi)
    assert [p for p, _ in parts] == ["Ví dụ trong bài giảng", "Bài tập", "Trường hợp đặc biệt và trường hợp biên"]
    assert [d.id for _, topics in parts[:1] for _, docs in topics for d in docs] == LECTURE


def test_the_edge_and_stress_cases_are_a_part_of_their_own(book_vi):
    ids = [d.id for d in book_vi.documents]
    edge = [d.id for _, topics in outline(book_vi)[-1:] for _, docs in topics for d in docs]
    assert set(edge) == EDGE
    assert ids[-len(EDGE):] == edge                 # after every exercise
    # within the part, the lecture's topics in their order (back-face before Lambert before Phong)
    assert edge.index("backface-degenerate-face") < edge.index("lambert-collinear-face") < edge.index("phong-zero-normal")
    # the exercises keep the slides' own first: the slides' depth formulas before a 16 × 16 raster
    assert ids.index("zbuffer-slides-increments") < ids.index("zbuffer-three-triangles-16")


def _problem(extra: str, pid: str = "t") -> str:
    return (f'id = "{pid}"\ntopic = "lambert"\n{extra}\ntitle = {{ vi = "Bài {pid}", en = "Problem {pid}" }}\n'
            '[given]\npoints = { A = [0, 0, 1], B = [1, 0, 0], C = [0, 1, 0] }\nface = "ABC"\nkd = 0.25\n'
            'lights = [ { intensity = 9, direction = [1, 1, 1] } ]\n')


def test_the_order_is_the_problem_files_own_not_a_list_in_the_book():
    # two made-up files: the one that says it is the lecture's example opens the book, the edge
    # case closes it, whatever order they are given in; "order" ranks inside a part and topic
    files = [_problem('group = "edge"', "z-edge"), _problem("", "y-plain"), _problem('order = 1', "x-first"),
             _problem('group = "lecture"', "w-lecture")]
    sols = [solve(parse_problem(t)) for t in files]
    book = build_book(sols, "en", figures=False)
    assert [d.id for d in book.documents] == ["w-lecture", "x-first", "y-plain", "z-edge"]
    assert [p for p, _ in outline(book)] == [GROUP_TITLES[g]["en"] for g in ("lecture", "exercise", "edge")]
    # one part only: no part heading over everything
    assert [p for p, _ in outline(build_book(sols[1:3], "en", figures=False))] == [None]


@pytest.mark.parametrize("extra, field", [('group = "stress"', "group"), ("order = 0", "order"),
                                          ('order = "1"', "order"), ("order = 1.5", "order")])
def test_a_bad_group_or_order_is_refused_by_name(extra, field):
    with pytest.raises(ProblemError) as err:
        parse_problem(_problem(extra))
    assert err.value.field == field


def test_html_and_latex_lay_the_parts_out_in_that_order(book_vi):
    html = render_html(book_vi)
    articles = re.findall(r'<article id="([^"]+)"', html)
    assert articles == [d.id for d in book_vi.documents]
    heads = re.findall(r'<h1 class="part">([^<]+)</h1>', html)
    assert heads == ["Ví dụ trong bài giảng", "Bài tập", "Trường hợp đặc biệt và trường hợp biên"]
    nav = html.split("<nav>")[1].split("</nav>")[0]
    assert nav.index("Các mặt nhìn thấy từ P(5; 5; 5)") < nav.index("Véc tơ") < nav.index("Trường hợp đặc biệt")
    tex, _ = render_latex(book_vi)
    body = tex.split("\\begin{document}")[1]
    assert body.index("\\part{Ví dụ trong bài giảng}") < body.index("\\subsection{Các mặt nhìn thấy từ P(5; 5; 5)}") \
        < body.index("\\part{Bài tập}") < body.index("\\part{Trường hợp đặc biệt và trường hợp biên}")


def test_titles_print_the_power_as_a_superscript(book_vi):
    doc = next(d for d in book_vi.documents if d.id == "backface-pyramid-huge-coordinates")
    assert "2⁶⁰" in doc.title
    html = render_html(book_vi)
    assert "2⁶⁰" in html and "2^60" not in html and "2ˆ60" not in html
    tex, _ = render_latex(book_vi)
    assert "2^60" not in tex.replace("2^{60}", "") and "ˆ" not in tex


# --- the degenerate face ---------------------------------------------------------------------

def _texts(doc) -> str:
    from pages import texts
    return "\n".join(t for _, t, _ in texts(doc))


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_the_degenerate_face_problem_teaches_the_degenerate_verdict(lang):
    s = solve(load_problem(ROOT / "problems" / "backface-degenerate-face.toml"))
    # by hand: AMC has A, M, C on the x-axis: no normal, its own verdict; the base triangle CMAD is
    # listed outward (N = CM × CD = (0; −1; 0)), so it is hidden from P(5; 5; 5) above it, as a base is
    assert s.value("degenerate") == ["AMC"] and s.value("hidden") == ["CMAD"]
    assert s.value("visible") == ["AED", "CDE"] and not s.warnings
    doc = build(s, lang)
    text = _texts(doc)
    statement = "\n".join(t for _, t, _ in __import__("pages").texts(doc.statement))
    assert ("thẳng hàng" in statement and "pháp tuyến" in statement) if lang == "vi" else \
        ("collinear" in statement and "normal" in statement)
    # the face AMC is worked in full, its verdict said as a decision, and nothing says a face is
    # visible because it is listed inward
    titles = [sec.title for sec in doc.sections]
    assert any("AMC" in t for t in titles) and any("CMAD" in t for t in titles)
    assert ("không có N ⇒ mặt AMC suy biến" if lang == "vi" else "no N ⇒ face AMC is degenerate") in text
    assert not re.search("inward|into the solid|hướng vào trong|chiều kim đồng hồ nhìn từ ngoài \\(", text)


# --- the angle's unit ------------------------------------------------------------------------

@pytest.fixture(scope="module")
def angles():
    # vectors-irrational-2d: cos θ = (1·(−√3) + 0·1)/(1·2) = −√3/2, θ = 150° exactly;
    # vectors-slides-operations: cos θ = (2 − 2 + 4)/(3·3) = 4/9, θ = arccos(4/9) ≈ 63,61°
    return [solve(load_problem(ROOT / "problems" / f"{n}.toml")) for n in ("vectors-irrational-2d", "vectors-slides-operations")]


@pytest.mark.parametrize("lang, whole, other", [("vi", "θ = 150°", "θ = arccos(4/9) ≈ 63,61°"),
                                                ("en", "θ = 150°", "θ = arccos(4/9) ≈ 63.61°")])
def test_an_angle_prints_its_degree_sign_in_text_html_and_latex(angles, lang, whole, other):
    book = build_book(angles, lang, figures=False)
    text = "".join(render_text(s, lang) for s in angles)
    assert text.count(whole) == 2 and text.count(other) == 2          # the step's result and the answer
    html = render_html(book)
    assert html.count("<mi>θ</mi><mo>=</mo><mn>150</mn><mo>°</mo>") == 2
    tex, _ = render_latex(book)
    assert tex.count("θ = 150 \\text{°}") == 2


@pytest.mark.parametrize("lang, expected", [("vi", "150°"), ("en", "150°")])
def test_the_grader_states_the_expected_angle_with_its_unit(angles, lang, expected):
    g = Grader(lang=lang)
    p = angles[0].problem
    r = g.grade(p, {"angle_deg": "140"})["angle_deg"]
    assert r.expected == expected and expected in r.feedback
    r = g.grade(angles[1].problem, {"angle_deg": "60"})["angle_deg"]
    assert r.expected == ("arccos(4/9) ≈ 63,61°" if lang == "vi" else "arccos(4/9) ≈ 63.61°")


@pytest.mark.skipif(shutil.which("lualatex") is None or shutil.which("pdftotext") is None,
                    reason="needs lualatex and pdftotext")
@pytest.mark.parametrize("lang", ["vi", "en"])
def test_the_pdf_prints_the_degree_sign_and_the_superscript_power(angles, lang, tmp_path):
    huge = solve(load_problem(ROOT / "problems" / "backface-pyramid-huge-coordinates.toml"))
    pdf = tmp_path / "b.pdf"
    pdf.write_bytes(compile_book(build_book([angles[0], huge], lang, figures=False), "figures"))
    text = subprocess.run(["pdftotext", "-enc", "UTF-8", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    assert text.count("𝜃 = 150°") == 2, [line for line in text.splitlines() if "150" in line]
    assert "2⁶⁰" in text and "2ˆ60" not in text and "2^60" not in text
