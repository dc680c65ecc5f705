"""Issue 10, problem files: sizes, nesting depth, [grading] values and non-planar faces
are checked at load, each refusal one ProblemError naming the file, the field and the
reason (exit status 2 on the command line), in bounded time."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import sympy as sp

from solver import parse_problem
from solver.cli import main
from solver.errors import ProblemError
from solver.problem import MAX_NESTING, SIZE_LIMITS

from hostile import cold_seconds

ROOT = Path(__file__).resolve().parents[1]
LAMBERT = (ROOT / "problems" / "lambert-abc.toml").read_text(encoding="utf-8")
PYRAMID = (ROOT / "problems" / "backface-pyramid-p555.toml").read_text(encoding="utf-8")


def refused(text: str, field: str, reason: str, bound: float = 0.5) -> None:
    def load():
        with pytest.raises(ProblemError) as err:
            parse_problem(text, "bad.toml")
        assert err.value.file == "bad.toml"
        assert err.value.field.startswith(field), err.value
        assert reason in err.value.reason, err.value
    assert cold_seconds(load) < bound


@pytest.mark.parametrize("depth", [MAX_NESTING + 1, 900, 5000])
def test_deep_nesting_is_a_clear_error(depth):
    text = LAMBERT + "\n[deep]\nx = " + "[" * depth + "]" * depth + "\n"
    refused(text, "", "nested", bound=1.0)
    with pytest.raises(ProblemError) as err:
        parse_problem(text, "bad.toml")
    assert err.value.field == ""               # the whole file: no field to name
    if depth == MAX_NESTING + 1:        # counted, and said with the limit
        counted = re.search(r"nested (\d+) deep \(limit (\d+)\)", err.value.reason)
        assert counted and int(counted[1]) > MAX_NESTING and int(counted[2]) == MAX_NESTING, err.value
    else:                               # deeper than TOML's own reader goes
        assert err.value.reason == "bad TOML: tables or lists nested too deeply", err.value


def test_deep_nesting_on_the_command_line_is_one_line(tmp_path, capsys):
    bad = tmp_path / "deep.toml"
    bad.write_text(LAMBERT + "\nx = " + "[" * 900 + "]" * 900 + "\n", encoding="utf-8")
    for args in (["check", str(bad), "I", "1"], ["solve", str(bad)], ["render", str(bad), "-o", str(tmp_path / "x.png")]):
        assert main(args) == 2
        err = capsys.readouterr().err
        assert str(bad) in err and "nested" in err and "RecursionError" not in err


@pytest.mark.parametrize("grading, field, reason", [
    ('rtol = "abc"', "grading.rtol", "expected a number"),
    ("rtol = 1e400", "grading.rtol", "out of range"),
    ("rtol = -0.1", "grading.rtol", "out of range"),
    ("atol = inf", "", "not a finite number"),
    ("atol = 5", "grading.atol", "out of range"),
    ("partial = 2", "grading.partial", "out of range"),
    ("ecf_credit = true", "grading.ecf_credit", "got a boolean"),
    ("points = 3", "grading.points", "expected a table"),
    ("points = { I = -1 }", "grading.points.I", "out of range"),
    ("points = { Q = 1 }", "grading.points.Q", "unknown part"),
    ('form = { I = "exactly" }', "grading.form.I", "expected \"exact\""),
    ("form = { I = 1 }", "grading.form.I", "expected \"exact\""),
])
def test_grading_values_are_checked_at_load(grading, field, reason):
    refused(LAMBERT + "\n[grading]\n" + grading + "\n", field, reason)


def test_grading_values_in_range_load():
    p = parse_problem(LAMBERT + '\n[grading]\nrtol = 0.01\natol = 0\npoints = { I = 2 }\nform = { I = "exact" }\n')
    assert p.raw["grading"]["rtol"] == sp.Rational(1, 100)


def test_a_bad_grading_value_is_exit_2_in_check(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(LAMBERT + '\n[grading]\nrtol = "abc"\n', encoding="utf-8")
    assert main(["check", str(bad), "I", "1"]) == 2
    err = capsys.readouterr().err
    assert "grading.rtol" in err and "Traceback" not in err


def test_a_non_planar_backface_face_is_refused_naming_the_vertex():
    # ADCB of the slides' pyramid lies in y = 0; lift C to y = 1 and it is no longer planar
    text = PYRAMID.replace("C = [-1, 0, 0]", "C = [-1, 1, 0]")
    # the plane is taken through the first non-collinear triple A, D, C: B is the vertex off it
    refused(text, "given.faces.ADCB", "vertex B is off the plane through A, D, C")


def test_a_planar_face_and_a_collinear_face_still_load():
    # the square base ADCB is planar (y = 0); AMC is collinear (on the x-axis) and CMAD lies in y = 0
    pyramid = parse_problem(PYRAMID)
    assert pyramid.given["faces"] == {"AED": ["A", "E", "D"], "CDE": ["C", "D", "E"], "ABE": ["A", "B", "E"],
                                      "BCE": ["B", "C", "E"], "ADCB": ["A", "D", "C", "B"]}
    degenerate = parse_problem((ROOT / "problems" / "backface-degenerate-face.toml").read_text(encoding="utf-8"))
    assert degenerate.given["faces"]["AMC"] == ["A", "M", "C"] and degenerate.given["faces"]["CMAD"] == ["C", "M", "A", "D"]
    assert degenerate.given["points"]["M"] == (0, 0, 0)


def polygons(n: int, verts: int = 3) -> str:
    body = ", ".join(f"P{i} = [" + ", ".join(f"[{i + k}, {k * k}, {i}]" for k in range(verts)) + "]" for i in range(n))
    return f'id = "d"\ntopic = "depthsort"\ntitle = {{ vi = "d", en = "d" }}\n[given]\npolygons = {{ {body} }}\n'


def test_depthsort_polygon_count_is_limited():
    most = SIZE_LIMITS["depthsort"]["polygons"][0]
    refused(polygons(most + 1), "given.polygons", f"at most {most}")
    refused(polygons(2000), "given.polygons", f"at most {most}")


def test_vertices_per_polygon_are_limited():
    text = polygons(1, 3).replace("[[0, 0, 0], [1, 1, 0], [2, 4, 0]]", "[" + ", ".join(["[0, 0, 0]"] * 20_000) + "]")
    refused(text, "given.polygons.P0", "at most 64", bound=2.0)


def test_a_huge_pixel_list_is_refused():
    zb = (ROOT / "problems" / "zbuffer-two-rectangles.toml").read_text(encoding="utf-8")
    text = zb.replace("pixels = [[1, 1], [2, 2], [3, 0]]", "pixels = [" + ", ".join(["[1, 1]"] * 10_000) + "]")
    refused(text, "given.pixels", "at most 4096", bound=1.0)
    text = zb.replace("pixels = [[1, 1], [2, 2], [3, 0]]", "pixels = [" + ", ".join(["[1, 1]"] * 100_000) + "]")
    refused(text, "", "file too large", bound=0.1)        # the audit's 100k pixels: refused before parsing
    refused(zb.replace("x = [0, 3], y = [0, 3]", "x = [0, 999], y = [0, 999]"), "given.raster", "at most 4096")


def test_a_file_too_large_is_refused_before_parsing():
    refused(LAMBERT + "#" + "x" * 300_001 + "\n", "", "file too large", bound=0.05)


def test_every_topic_has_documented_limits():
    from solver.problem import TOPICS
    assert set(SIZE_LIMITS) == set(TOPICS)
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for topic, fields in SIZE_LIMITS.items():
        for field, (most, _) in fields.items():
            assert f"{field} ≤ {most}" in readme, (topic, field)
