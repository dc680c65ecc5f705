"""Issue 9: the reader of working (chains, names, justifications) on hostile text: every
input gets a verdict in bounded time, never a crash (Hypothesis)."""

from __future__ import annotations

import time
from pathlib import Path

from hypothesis import example, given, settings, strategies as st

from solver import load_problem
from solver.grading import Grader
from solver.grading.working import read

ROOT = Path(__file__).resolve().parents[1]
LAMBERT = load_problem(ROOT / "problems" / "lambert-abc.toml")
PYRAMID = load_problem(ROOT / "problems" / "backface-pyramid-p555.toml")
PIECES = st.sampled_from(["=", "≈", "⇒", "=>", " nên ", " vì ", "(", ")", ";", ",", "I", "cos θ", "½", "i", "j", "k",
                          "2,1036", "9·0,25", "<", "0", " ", "khuất", "mặt", "AED", "−", "√", "/", "."])


@settings(max_examples=300, deadline=None)
@given(st.lists(PIECES, max_size=30).map("".join))
@example("k nên (")          # found by the search: "k" read as "không" made the text longer than typed
def test_working_reader_never_fails(text):
    w = read(text)
    assert 0 <= w.offset <= len(text)
    read(text, chain=False)


@settings(max_examples=150, deadline=None)
@given(st.lists(PIECES, max_size=30).map("".join))
def test_every_built_answer_gets_a_verdict(text):
    g = Grader("vi")
    for problem, part in ((LAMBERT, "I"), (LAMBERT, "N"), (PYRAMID, "faces.BCE.status"), (PYRAMID, "visible")):
        r = g.grade_part(problem, part, text)
        assert r.verdict in ("correct", "partial", "incorrect", "invalid", "missing"), r


def test_long_working_is_bounded():
    text = " = ".join(["9·0,25·0,9349"] * 150) + " = 2,1036"      # 2000 characters of chain
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        Grader("en").grade_part(LAMBERT, "I", text)
        best = min(best, time.perf_counter() - start)
    assert best < 5.0
