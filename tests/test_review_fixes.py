"""Regression tests for problems found by reviewing the solver and the grader."""

import os
import stat
from pathlib import Path

import pytest

from solver import load_problem, parse_problem, solve
from solver.grading import Grader
from solver.grading.batch import grade_file
from solver.grading.variants import make_variant

ROOT = Path(__file__).resolve().parents[1]
P = ROOT / "problems"


def problem(topic: str, given: str, conventions: str = "") -> object:
    return parse_problem(f'id = "t"\ntopic = "{topic}"\ntitle = {{ vi = "t", en = "t" }}\n[given]\n{given}\n'
                         + (f"[conventions]\n{conventions}\n" if conventions else ""))


def test_a_zero_in_disguise_is_zero_in_the_float_path_too():
    # sin²(π/7) + cos²(π/7) − 1 = 0: a = (0, 0, 0), so the angle is undefined on both paths
    p = problem("vectors", 'a = ["sin(pi/7)^2+cos(pi/7)^2-1", 0, 0]\nb = [1, 2, 3]')
    assert solve(p).value("cos").code == "zero_vector_named"
    assert solve(p, exact=False).value("cos").code == "zero_vector_named"


def test_float_values_with_huge_coordinates_come_from_the_exact_run():
    # 2^60 offsets: V·N = 14 exactly; plain floats would cancel to 0
    p = load_problem(P / "backface-pyramid-huge-coordinates.toml")
    assert solve(p, exact=False).value("faces.AED.VdotN") == pytest.approx(14, rel=1e-12)
    r = Grader("en").grade(p, {"faces.AED.V": "(4,5,6)", "faces.AED.VdotN": "15"})
    # V = (4, 5, 6) with N = (1, 1, 1) gives 15: the error is carried forward
    assert (r["faces.AED.VdotN"].verdict, r["faces.AED.VdotN"].score) == ("partial", 0.8)


def test_a_ratio_within_rounding_of_one_is_decided_exactly():
    text = (P / "phong-quad.toml").read_text().replace("point = [1, 1]", 'ratios = { m = "1 - 10^-20", n = 0.5, x = 0.5 }')
    p = parse_problem(text)
    assert not any(code == "weight_outside" for code, _ in solve(p, exact=False).warnings)
    assert Grader("en").grade_part(p, "I", "5").verdict in ("incorrect", "partial", "correct")


def test_fractions_in_table_cells():
    # the slides' increments problem: one row of depths 5, 9/2, 4, 7/2
    p = load_problem(P / "zbuffer-slides-increments.toml")
    assert Grader("en").grade_part(p, "depth", "5 9/2 4 7/2").verdict == "correct"
    assert Grader("en").grade_part(p, "depth", "5 4,5 4 3,5").verdict == "correct"


def test_tied_keys_may_be_listed_in_either_order():
    # two squares at z = 5 and a triangle at z = 1: the key order is (P or Q), then R
    p = problem("depthsort", 'polygons = { P = [[0,0,5],[1,0,5],[1,1,5],[0,1,5]], '
                             'Q = [[3,0,5],[4,0,5],[4,1,5],[3,1,5]], R = [[0,3,1],[1,3,1],[0,4,1]] }')
    g = Grader("en")
    assert g.grade_part(p, "sorted", "P, Q, R").verdict == "correct"
    assert g.grade_part(p, "sorted", "Q, P, R").verdict == "correct"
    assert g.grade_part(p, "sorted", "R, P, Q").verdict != "correct"


def test_a_plane_is_the_same_for_any_nonzero_multiple():
    # plane.Q of the two-rectangles problem is (−4, −4, 4, 0): −x − y + z = 0
    p = load_problem(P / "zbuffer-two-rectangles.toml")
    g = Grader("en")
    assert g.grade_part(p, "plane.Q", "(1, 1, -1, 0)").verdict == "correct"
    assert g.grade_part(p, "plane.Q", "(-1, -1, 1, 0)").verdict == "correct"
    assert g.grade_part(p, "plane.Q", "(1, 1, 1, 0)").verdict == "incorrect"


def test_record_parts_are_not_graded_and_not_counted():
    r = Grader("en").grade_part(load_problem(P / "depthsort-cycle.toml"), "tests", "anything")
    assert (r.verdict, r.score, r.max_score) == ("invalid", 0.0, 0.0)


@pytest.mark.parametrize("name", ["phong-quad", "lambert-point-light-ambient", "gouraud-normals-bilinear"])
def test_variants_keep_coefficients_in_range_and_intensities_positive(name):
    base = load_problem(P / f"{name}.toml")
    for seed in range(8):
        g = make_variant(base, seed).given
        assert 0 <= g["kd"] <= 1
        if g.get("ambient"):
            Ia, ka = g["ambient"]
            assert Ia >= 0 and 0 <= ka <= 1
        assert all(light.intensity > 0 for light in g["lights"])


def test_graded_file_has_an_ordinary_mode(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text("student,problem,part,answer\nAn,lambert-abc,I,2.1036\n", encoding="utf-8")
    out = tmp_path / "out.csv"
    grade_file(str(src), str(P), str(out), "en", show_progress=False)
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(out.stat().st_mode) == 0o666 & ~umask


def test_summary_quotes_names_with_commas(tmp_path):
    src = tmp_path / "in.csv"
    src.write_text('student,problem,part,answer\n"Nguyễn, An",lambert-abc,I,2.1036\n', encoding="utf-8")
    summary = grade_file(str(src), str(P), str(tmp_path / "out.csv"), "vi", show_progress=False)
    assert '"Nguyễn, An",1,1' in summary.text()


def test_tan_at_a_pole_is_invalid_not_a_huge_number():
    p = load_problem(P / "lambert-abc.toml")
    for text in ("tan(pi/2)", "tand(90)", "1/((sqrt(2)+sqrt(3))^2-5-2sqrt(6))"):
        assert Grader("en").grade_part(p, "I", text).verdict == "invalid", text
