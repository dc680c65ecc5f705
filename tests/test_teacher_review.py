"""What a teacher running the class cycle reads: the names of the boxes, titles of variants.

Values by hand: the pixel (1, 3) is written "(1; 3)" in Vietnamese (";" between components, a
comma is the decimal separator: "(1,3)" would read as the number 1.3) and "(1, 3)" in English;
a pixel (0.25, 3) is "(0,25; 3)" in Vietnamese."""

import pytest

from solver.grading.grade import Grader
from solver.problem import load_problem
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def two_planes():
    return load_problem(ROOT / "problems" / "zbuffer-two-planes-pixel.toml")


@pytest.mark.parametrize("lang, part, name", [
    ("vi", "z.P1.1,3", "z của P1 tại (1; 3)"),
    ("vi", "visible.4,4", "mặt nhìn thấy tại (4; 4)"),
    ("vi", "z.P2.0.25,3", "z của P2 tại (0,25; 3)"),
    ("en", "z.P1.1,3", "z of P1 at (1, 3)"),
    ("en", "visible.4,4", "the surface seen at (4, 4)"),
    ("en", "z.P2.0.25,3", "z of P2 at (0.25, 3)"),
    ("vi", "visible.-1,2", "mặt nhìn thấy tại (−1; 2)"),
])
def test_a_pixel_in_a_box_name_is_written_as_the_language_writes_a_pair(two_planes, lang, part, name):
    assert Grader(lang).part_name(two_planes, part) == name


# --- a variant's title is true for the variant ------------------------------------------------

from fractions import Fraction

from solver.grading.variants import make_variant

SEEDS = range(1, 7)


def test_the_cube_eye_inside_variants_are_not_titled_at_the_centre():
    """Every variant moves the eye off the centre (1/2, 1/2, 1/2) of the unit cube, keeping it
    strictly inside (0 < x, y, z < 1): the title says "inside", never "at the centre"."""
    original = load_problem(ROOT / "problems" / "backface-cube-eye-inside.toml")
    for seed in SEEDS:
        v = make_variant(original, seed)
        eye = [Fraction(str(c)) for c in v.raw["given"]["eye"]]
        assert eye != [Fraction(1, 2)] * 3 and all(0 < c < 1 for c in eye)
        assert v.title == {"vi": "Điểm nhìn ở bên trong hình lập phương", "en": "The eye inside the cube"}
        assert "tâm" not in v.title["vi"] and "centre" not in v.title["en"]


def test_the_scan_line_through_a_vertex_stays_through_a_vertex():
    """gouraud-triangle-scanline-vertex: A(0, 0), B(4, 2), C(0, 4) stay; the point P moves, and its
    scan line must still pass through B: y_P = 2 in every variant (seed 803957 of the exam in the
    README's cycle moved P to (1, 3), a scan line through no vertex, under the title "a scan line
    through a vertex")."""
    original = load_problem(ROOT / "problems" / "gouraud-triangle-scanline-vertex.toml")
    for seed in (*SEEDS, 803957):
        v = make_variant(original, seed)
        polygon, point = v.raw["given"]["polygon"], v.raw["given"]["point"]
        assert polygon == {"A": [0, 0], "B": [4, 2], "C": [0, 4]} and point[1] == 2


def test_a_variant_that_loses_the_vertex_point_is_not_titled_on_a_vertex():
    """gouraud-quad-several-points: A(0, 0), B(6, 0), C(4, 4), D(1, 4); the original asks S(4, 4),
    the vertex C, and its title says so. A variant whose points are none of the four vertices
    has a title that does not say "on a vertex" (seed 1 moves S to (3, 3), in the original seed
    sequence), and one that keeps a point on a vertex (seed 2: S stays at C) keeps the title."""
    original = load_problem(ROOT / "problems" / "gouraud-quad-several-points.toml")
    vertices = [[0, 0], [6, 0], [4, 4], [1, 4]]
    kept = 0
    for seed in SEEDS:
        v = make_variant(original, seed)
        on_vertex = any(p in vertices for p in v.raw["given"]["points"].values())
        assert ("on a vertex" in v.title["en"]) == on_vertex and ("tại đỉnh" in v.title["vi"]) == on_vertex
        kept += on_vertex
    assert 0 < kept < len(SEEDS)          # both cases seen


def test_vietnamese_titles_separate_the_components_of_a_point_with_semicolons():
    """"P(5, 5, 5)" in a Vietnamese title: ";" between components (a comma is the decimal
    separator), as the statements and every variant's title write it: "P(5; 5; 5)"."""
    import re
    tuple_with_comma = re.compile(r"\([^()]*[\d√], [−\d][^()]*\)")
    for path in sorted((ROOT / "problems").glob("*.toml")):
        title = load_problem(path).title["vi"]
        assert not tuple_with_comma.search(title), f"{path.name}: {title}"


def test_the_depth_test_in_a_wrong_rule_is_written_as_the_slides_write_it():
    """The slides: "If (Z < Depth(x,y))". The wrong rule's sentence said "z < depth", an English
    word in the Vietnamese text; it names the buffer as the slides do, in both languages."""
    from solver.grading.misconceptions import MISTAKES
    rule = next(m for m in MISTAKES["zbuffer"] if m.name == "larger_z_nearer")
    for text in (rule.vi, rule.en):
        assert "z < Depth(x, y)" in text and "< depth" not in text


def test_a_step_at_a_pixel_writes_the_pixel_with_a_semicolon_in_vietnamese():
    """zbuffer-two-planes-pixel probes (1, 1) and (4, 2): the worked solution's steps are titled
    "… tại điểm ảnh (1; 1)" in Vietnamese (as its title and statement write the pixel), "… at
    pixel (1, 1)" in English."""
    from solver.report.build import build_book
    from solver.report.render_html import render_html
    from solver.solve import solve
    sol = solve(load_problem(ROOT / "problems" / "zbuffer-two-planes-pixel.toml"))
    vi, en = render_html(build_book([sol], "vi")), render_html(build_book([sol], "en"))
    for pixel in ("1; 1", "4; 2"):
        assert f"Độ sâu của mặt P1 tại điểm ảnh ({pixel})" in vi
        assert f"Mặt nhìn thấy tại điểm ảnh ({pixel})" in vi
    assert "tại điểm ảnh (1, 1)" not in vi and "tại điểm ảnh (4, 2)" not in vi
    assert "Depth of surface P1 at pixel (1, 1)" in en


# --- the key: which variant is whose ---------------------------------------------------------

def test_the_key_says_whose_each_variant_is_and_its_roster_fits_a_page(tmp_path):
    """Six variants of the cube share one title ("the eye inside the cube"): each worked solution
    in the key is preceded by a line naming the variant (its seed, its id as answers.csv writes
    it) and the students who have it; the tables of boxes give each student's variant by its seed
    (a long id per row would make them unreadably narrow)."""
    from lxml import html
    from solver.classroom import exam as E
    from solver.classroom.paper import render_key
    roster = tmp_path / "roster.csv"
    roster.write_text("student,name\nSV01,Nguyễn Văn An\nSV02,Trần Thị Bình\n", encoding="utf-8")
    students, _ = E.read_roster(roster)
    originals, _ = E.load_originals([ROOT / "problems" / "backface-cube-eye-inside.toml",
                                     ROOT / "problems" / "lambert-abc.toml"])
    ex = E.plan_exam(originals, students, 2026, "vi")
    page, tex, _ = render_key(ex, figures=False)
    tree = html.fromstring(page)
    first = {}                                       # each problem's first table of boxes ("Bài 2, ô 2.1–2.4")
    for t in tree.find_class("boxes"):
        first.setdefault(int(t.find("caption").text_content().split()[1].rstrip(",")), t)
    assert list(first) == [1, 2]
    for k, table in enumerate(first.values()):
        cells = [[td.text_content() for td in tr.findall("td")][:3] for tr in table.find("tbody")]
        for s, row in zip(students, cells):         # each student's variant of problem k + 1, by its seed
            assert row == [s.id, s.name, ex.assigned[s.id][k].split("@")[1]]
    for article in tree.iter("article"):
        vid = article.get("id")
        (who,) = [s for s in students if vid in ex.assigned[s.id]]
        label = article.getprevious().text_content()
        assert f"Đề số {vid.split('@')[1]}" in label and vid in label and f"{who.id} {who.name}" in label
        assert f"{who.id} {who.name}" in tex


def test_the_asked_points_of_a_variant_stay_distinct():
    """gouraud-quad-several-points asks I at P(3, 1), Q(2, 2), R(3, 0), S(4, 4), T(6, 4): five
    different points. Seed 521734 (SV01's in the README's cycle, exam seed 2026) moved Q and S
    both to (3, 2): the same question twice. Every variant keeps five different points."""
    original = load_problem(ROOT / "problems" / "gouraud-quad-several-points.toml")
    for seed in (*SEEDS, 521734):
        points = [tuple(p) for p in make_variant(original, seed).raw["given"]["points"].values()]
        assert len(set(points)) == len(points) == 5, (seed, points)
