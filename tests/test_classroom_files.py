"""File names made from student ids: inside the folder, stable, distinct, portable."""

import re

from hypothesis import given, strategies as st

from solver.classroom.files import sheet_name

PORTABLE = re.compile(r"^[A-Za-z0-9_-]{1,69}$")


def test_plain_ids_are_kept():
    assert sheet_name("SV001") == "SV001"
    assert sheet_name("2012345_a") == "2012345_a"


def test_vietnamese_names_lose_their_marks_and_keep_their_letters():
    assert sheet_name("Nguyễn Văn Đức").startswith("Nguyen_Van_Duc-")


def test_paths_and_reserved_names_stay_inside_and_are_not_reserved():
    for bad in ("../../x", "/etc/passwd", "..", ".", "CON", "nul", "COM1", "lpt9", "a:b", "x\x00y"):
        name = sheet_name(bad)
        assert PORTABLE.match(name), (bad, name)
        assert name.split("-")[0].upper() not in {"CON", "NUL", "COM1", "LPT9"}


def test_ids_that_reduce_alike_get_different_names():
    assert sheet_name("a/b") != sheet_name("a\\b") != sheet_name("a_b")


@given(st.text(max_size=300))
def test_any_id_gives_a_portable_stable_name(student):
    name = sheet_name(student)
    assert PORTABLE.match(name)
    assert name == sheet_name(student)
