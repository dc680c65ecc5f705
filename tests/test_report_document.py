"""The worked solution as a document: statement, answers in the lecture's names, tables, root causes.

Expected values are the seed answers of course/NOTES.md, worked by hand there."""

import re
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.problem import parse_problem
from solver.report.build import build
from solver.report.document import Math, Para, Table, Text
from solver.report.render_text import TextRenderer
from solver.report.text import render_text

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = sorted((ROOT / "problems").glob("*.toml"))


def doc(name, lang="vi"):
    return build(solve(load_problem(ROOT / "problems" / f"{name}.toml")), lang)


def plain(parts) -> str:
    return "".join(p.text for p in parts)


def minus(s: str) -> str:
    return s.replace("−", "-")


def statement_text(d) -> str:
    return " ".join(plain(b.parts) for b in d.statement)


def test_lambert_statement_restates_the_data_in_both_languages():
    vi, en = statement_text(doc("lambert-abc", "vi")), statement_text(doc("lambert-abc", "en"))
    assert "A(0; 0; 1), B(1; 0; 0), C(0; 1; 0)" in vi and "A(0, 0, 1), B(1, 0, 0), C(0, 1, 0)" in en
    assert "k_d = 0,25" in vi and "k_d = 0.25" in en              # as the file gives it, not 1/4
    assert "(√2; 3; 4)" in vi and "9" in vi
    assert vi.startswith("Cho ") and "Tính" in vi and en.startswith("Given ")


def test_backface_answers_are_a_table_then_the_visible_faces():
    d = doc("backface-pyramid-p555", "vi")
    table = next(b for b in d.answers if isinstance(b, Table))
    assert [plain(c) for c in table.header] == ["Mặt", "N", "V = P − v₁", "V · N", "Kết luận"]
    rows = {plain(r[0]): [minus(plain(c)) for c in r[1:]] for r in table.rows}
    # NOTES.md seed 1: V·N = 14, 4, 4, −6, −10
    assert {f: r[2] for f, r in rows.items()} == {"AED": "14", "CDE": "4", "ABE": "4", "BCE": "-6", "ADCB": "-10"}
    assert rows["AED"][0].replace(" ", "") == "(1;1;1)" and rows["AED"][1].replace(" ", "") == "(4;5;5)"
    lines = [plain(b.parts) for b in d.answers if isinstance(b, Para)]
    assert "Các mặt nhìn thấy: AED, CDE, ABE." in lines
    assert "Các mặt bị khuất: BCE, ADCB." in lines


def test_backface_solution_works_one_face_in_full_not_every_face():
    text = render_text(solve(load_problem(ROOT / "problems" / "backface-pyramid-p555.toml")), "vi")
    steps = re.findall(r"^  \d+\. ", text, re.M)
    assert 4 <= len(steps) <= 10                       # one face's steps (was 34 for the five faces)
    assert "tính tương tự" in text


@pytest.mark.parametrize("name, expected", [
    # NOTES.md seed 3; the problem gives decimals of one place (0,5), so 11/2 is written 5,5
    ("gouraud-rectangle", {"I₄": "6", "I₅": "5,5", "I_P": "23/4"}),
    ("lambert-abc", {"I": "(7 + √2)/4", "N": "(1; 1; 1)"}),                # NOTES.md seed 2
])
def test_answers_use_the_lectures_symbols(name, expected):
    d = doc(name, "vi")
    lines = {}
    for b in d.answers:
        if isinstance(b, Para) and isinstance(b.parts[0], Math):
            label, _, value = b.parts[0].text.partition(" = ")
            lines[label] = value.split(" ≈ ")[0].split(" = ")[0]      # the exact form, before its decimal
    for label, value in expected.items():
        assert label in lines, f"{label} missing from {sorted(lines)}"
        assert lines[label].replace(" ", "") == value.replace(" ", "")


PART_PATH = re.compile(r"\b(faces\.\w+\.(N|V|VdotN|status)|dzdx\.|dzdy\.|z\.\w+\.\d+,\d+|[Ld]\.\d|cos\.\d|diffuse\.\d"
                       r"|key\.\w|left\.[xI]|right\.[xI]|vertex_I|vertex_normal|draw_order|n_M|I_gouraud)\b")


@pytest.mark.parametrize("path", PROBLEMS, ids=lambda p: p.stem)
def test_no_internal_part_path_reaches_the_answers(path):
    sol = solve(load_problem(path))
    for lang in ("vi", "en"):
        d = build(sol, lang)
        text = TextRenderer().render(d)
        answers = text.split("Đáp số:" if lang == "vi" else "Answers:")[-1]
        assert not PART_PATH.search(answers), PART_PATH.search(answers).group()
        assert d.statement, "every bundled problem gets a statement"


def test_statement_from_the_file_replaces_the_generated_one():
    text = (ROOT / "problems" / "lambert-abc.toml").read_text()
    text = text.replace('[given]', 'statement = { vi = "Đề tự viết", en = "Own words" }\n[given]')
    p = parse_problem(text)
    assert statement_text(build(solve(p), "vi")) == "Đề tự viết"
    assert statement_text(build(solve(p), "en")) == "Own words"


def test_a_bad_statement_is_refused_at_load():
    from solver.errors import ProblemError
    text = (ROOT / "problems" / "lambert-abc.toml").read_text().replace('[given]', 'statement = "x"\n[given]')
    with pytest.raises(ProblemError, match="statement"):
        parse_problem(text)


def test_an_undefined_answer_gives_its_root_cause_once():
    # A, B, C collinear: no normal, so n, cos θ, the diffuse term and I are undefined for one reason
    d = doc("lambert-collinear-face", "vi")
    text = TextRenderer().render(d)
    answers = text.split("Đáp số:")[-1]
    line = next(line for line in answers.splitlines() if "không xác định" in line)
    assert line.strip().startswith("N, n̂, cos θ") and ", I:" in line
    assert "thẳng hàng" in line and line.count("không xác định") == 1
    assert answers.count("thẳng hàng") == 1            # not once per undefined part
    solution = text.split("Lời giải:")[1].split("Đáp số:")[0]
    assert solution.count("thẳng hàng") == 1            # the steps that only inherit it are left out


def test_large_depth_buffer_shows_one_scan_line_in_full():
    text = render_text(solve(load_problem(ROOT / "problems" / "zbuffer-three-triangles-16.toml")), "vi")
    assert len(text.splitlines()) < 250                 # was 500 lines with a step per scan line
    assert "Depth(x, y)" in text and "Frame(x, y)" in text
    assert "tính tương tự" in text


def test_vietnamese_decimals_use_a_comma_in_the_statement():
    assert "P(0,5; 0,5)" in statement_text(doc("gouraud-rectangle", "vi"))
    assert "P(0.5, 0.5)" in statement_text(doc("gouraud-rectangle", "en"))


def test_plane_equations_read_as_the_lecture_writes_them():
    d = doc("zbuffer-slides-increments", "vi")
    assert "x + 2y + 2z − 12 = 0" in statement_text(d)


def test_jupyter_shows_a_solution_as_html_with_mathml():
    html = solve(load_problem(ROOT / "problems" / "lambert-abc.toml"))._repr_html_()
    assert html.startswith('<div class="cgsolve" lang="en">') and "<math>" in html and "<script" not in html


def test_the_text_renderer_prints_every_section():
    d = doc("lambert-abc", "en")
    text = TextRenderer().render(d)
    for head in ("Statement:", "Conventions used:", "Worked solution:", "Answers:"):
        assert head in text
    assert all(isinstance(p, (Text, Math)) for b in d.statement for p in b.parts)


def test_depth_sort_tabulates_extents_and_keys_and_shortens_later_pairs():
    d = doc("depthsort-cycle", "vi")
    table = d.sections[0].blocks[0]
    assert isinstance(table, Table)
    rows = {plain(r[0]): [plain(c).replace(" ", "") for c in r[1:]] for r in table.rows}
    # A: z = 12 everywhere; B: z 17, 17, 1, 1 → mean 9; C: z 4, 8, 8, 4 → mean 6
    assert rows == {"A": ["[0;9]", "[0;2]", "[12;12]", "12"], "B": ["[3;9]", "[0;8]", "[1;17]", "9"],
                    "C": ["[0;6]", "[0;8]", "[4;8]", "6"]}
    text = TextRenderer().render(d)
    assert len(text.splitlines()) < 260                     # was about 460 with every test in full
    assert "Cặp (B; C)" in text and "−2x + y + z − 4 = 0" in text   # C's plane: (−2, 1, 1, −4); ";" in Vietnamese
