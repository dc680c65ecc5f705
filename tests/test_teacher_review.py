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
