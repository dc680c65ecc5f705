"""Issue 9, structure: answer kinds belong to the topics. A topic declares its parts with their
answer kind (``ANSWER_PARTS``); the grader has one class per kind and names no part. A toy
topic added here, touching nothing under solver/grading/, is graded fully."""

from __future__ import annotations

import re
import sys
import types
from pathlib import Path

import pytest

from solver import conventions, load_problem, problem as problem_module, solve
from solver.grading import Grader
from solver.grading.kinds import KINDS, kind_of
from solver.parts import Kind, Part, find_part
from solver.topics import topic_module

ROOT = Path(__file__).resolve().parents[1]


def _toy_module():
    """A toy topic: the perimeter p = 2(w + h) and the diagonal vector (w; h) of a rectangle."""
    m = types.ModuleType("solver.topics.toy")
    m.ANSWER_PARTS = (Part("perimeter", Kind.NUMBER, "chu vi p", "the perimeter p", range=(0, None)),
                      Part("diagonal", Kind.VECTOR, "véc tơ đường chéo", "the diagonal vector"))

    def read_given(f):
        return {"w": f.number("w"), "h": f.number("h")}

    def parts(problem):
        return ["perimeter", "diagonal"]

    def solve_parts(problem, d, wanted):
        w, h = (d.arith.num(problem.given[k]) for k in ("w", "h"))
        for part in wanted:
            if part == "perimeter":
                d.step("perimeter", "substituted", lambda: 2 * (w + h), inputs={"w": w, "h": h},
                       params={"name": "p"})
            else:
                d.step("diagonal", "substituted", lambda: (w, h), inputs={"w": w, "h": h}, params={"name": "d"})
    m.read_given, m.parts, m.solve_parts = read_given, parts, solve_parts
    return m


@pytest.fixture
def toy(monkeypatch):
    monkeypatch.setitem(sys.modules, "solver.topics.toy", _toy_module())
    monkeypatch.setattr(problem_module, "TOPICS", problem_module.TOPICS + ("toy",))
    import solver.topics as topics
    monkeypatch.setattr(topics, "TOPICS", problem_module.TOPICS)
    monkeypatch.setitem(conventions.TOPIC_CONVENTIONS, "toy", ())
    if hasattr(problem_module, "SIZE_LIMITS"):      # the problem file's size limits, per topic
        monkeypatch.setitem(problem_module.SIZE_LIMITS, "toy", {})
    text = 'id = "toy-1"\ntopic = "toy"\ntitle = { vi = "t", en = "t" }\n[given]\nw = 3\nh = 1.5\n'
    return problem_module.parse_problem(text, "<toy>")


def test_a_toy_topic_is_graded_without_touching_the_grader(toy):
    # p = 2 (3 + 1,5) = 9; diagonal (3; 1,5)
    g = Grader("vi")
    assert g.grade_part(toy, "perimeter", "p = 2·(3 + 1,5) = 9").verdict == "correct"
    assert g.grade_part(toy, "perimeter", "8").verdict == "incorrect"
    assert g.grade_part(toy, "diagonal", "(3; 1,5)").verdict == "correct"
    assert g.grade_part(toy, "diagonal", "3i + 1,5j").verdict == "invalid"        # i/j/k is 3D only
    assert g.grade_part(toy, "perimeter", "chín").verdict == "correct"        # a number in words (issue 17)
    assert g.grade_part(toy, "perimeter", "khá dài").verdict == "invalid"        # prose, no number


def test_every_bundled_part_is_declared_by_its_topic():
    for f in sorted((ROOT / "problems").glob("*.toml")):
        p = load_problem(f)
        table = topic_module(p.topic).ANSWER_PARTS
        for part in solve(p).answers:
            assert find_part(table, part) is not None, (f.stem, part)


def test_one_class_per_kind():
    assert set(KINDS) == set(Kind)
    for kind, cls in KINDS.items():
        assert cls.kind is kind
        assert all(callable(getattr(cls, m)) for m in ("parse", "compare", "feedback"))


def test_the_grader_names_no_part():
    source = "\n".join((ROOT / "solver" / "grading" / f).read_text(encoding="utf-8")
                       for f in ("grade.py", "kinds.py", "compare.py", "batch.py"))
    for name in ('"draw_order"', '"sorted"', '"faces.', '"N"', '"key.', '== "status"', "_VECTOR_NAMES", "_ORDER_PARTS",
                 "_SET_PARTS"):
        assert name not in source, name


def test_one_vietnamese_spelling_throughout():
    # issue 9: one spelling (toạ độ, khoá, hoá, thoả: the tone mark on the second vowel)
    import re
    for f in (ROOT / "solver").rglob("*.py"):
        text = f.read_text(encoding="utf-8")
        found = [m.group() for m in re.finditer(r"\w*(?:òa|óa|ỏa|õa|ọa|òe|óe|ỏe|õe|ọe|ủy|ũy|ụy)\w*", text)]
        assert not found, (f, found)


_ENGLISH = re.compile(r"\b(the|is|are|of|and|own|moved|before|split|background|cannot|grade|disjoint|extents|"
                      r"undefined|order|expected|correct|incorrect|missing|extra|face|not|with|from|possibly|"
                      r"[a-z]+_[a-z0-9]+)\b")


def test_vietnamese_grading_output_has_no_english():
    """Every part of every bundled problem, answered wrong and right-ish, graded in Vietnamese."""
    tries = {"number": ["0", "abc", "1/0"], "angle": ["0"], "vector": ["(0; 0; 1)", "1 2"], "normal": ["(-1; -1; -1)"],
             "plane": ["(0; 0; 1; 0)"], "faces": ["∅", "ZZZ"], "order": ["X"], "table": ["1 2"],
             "status": ["khuất", "nhìn thấy"], "label": ["nền", "ZZ"], "record": ["x"]}
    g = Grader("vi")
    for f in sorted((ROOT / "problems").glob("*.toml")):
        p = load_problem(f)
        sol = solve(p)
        for part, value in sol.answers.items():
            kind = kind_of(p, part)[0].kind.value
            answers = list(tries[kind]) + ([", ".join(reversed(value))] if isinstance(value, list) else [])
            for a in answers:
                r = g.grade_part(p, part, a)
                assert r.verdict != "error", (f.stem, part, a, r.feedback)       # a crash reads as no English too
                assert r.expected or kind == "record", (f.stem, part)            # the key's answer is said
                for text in (r.feedback, r.expected):
                    assert not _ENGLISH.search(text), (f.stem, part, a, text)


def test_a_vector_with_every_sign_turned_is_said_as_such():
    """vectors-slides-operations: a = (1, 2, 2), b = (2, −1, 2), so a + b = (3, 1, 4) by hand.
    (−3; −1; −4) is a + b with every sign turned: one slip, said once, not "component 1 is wrong";
    (−3; 1; 4) has only its first component wrong, and says that."""
    problem = load_problem(ROOT / "problems" / "vectors-slides-operations.toml")
    said = {lang: Grader(lang).grade(problem, {"sum": "(-3; -1; -4)"})["sum"] for lang in ("vi", "en")}
    assert said["vi"].score == 0 and said["vi"].feedback == "mọi thành phần đều sai dấu: đáp số là (3; 1; 4)"
    assert said["en"].feedback == "every component has the wrong sign: expected (3, 1, 4)"
    one = Grader("vi").grade(problem, {"sum": "(-3; 1; 4)"})["sum"]
    assert one.feedback == "thành phần thứ 1 sai: đáp số là (3; 1; 4)"
    # two signs of three turned is no single slip: the first wrong component is named
    assert Grader("vi").grade(problem, {"sum": "(-3; -1; 4)"})["sum"].feedback.startswith("thành phần thứ 1 sai")
