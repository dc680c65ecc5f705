"""A small class graded for real, shared by the feedback-sheet tests (test_sheets*.py).

Values worked out by hand:

vectors-slides-operations, a = (1, 2, 2), b = (2, −1, 2):
    |a| = √(1 + 4 + 4) = 3, |b| = √(4 + 1 + 4) = 3, a + b = (3, 1, 4),
    a · b = 2 − 2 + 4 = 4, a × b = (2·2 − 2·(−1), 2·2 − 1·2, 1·(−1) − 2·2) = (6, 2, −5),
    cos θ = 4/9; with the student's |b| = 9 (the square, not the length): 4/(3·9) = 4/27.
lambert-abc@3 (A(0, 0, 1), B(1, 0, 0), C(0, 1, 0), k_d = 0,24, a far light of intensity 8
toward (√2, 3, 3)):
    AB = (1, 0, −1), AC = (0, 1, −1), N = AB × AC = (1, 1, 1), |N| = √3,
    ℓ = (√2, 3, 3), |ℓ| = √20 = 2√5, N · ℓ = 6 + √2,
    cos θ = (6 + √2)/(2√15) ≈ 0,957171,
    I = 8 · 0,24 · cos θ = 24(6 + √2)/(25√15) = 8√15(6 + √2)/125 ≈ 1,83777;
    with N not normalised, cos θ = N · ℓ/|ℓ| = (6 + √2)/(2√5) and I = 1,92 · 1,657863 ≈ 3,1831.
"""

from pathlib import Path

from solver.classroom.model import GradedRow
from solver.grading.batch import ProblemSet, grade_rows
from solver.grading.grade import Grader

ROOT = Path(__file__).resolve().parents[1]
VECTORS, LAMBERT = "vectors-slides-operations", "lambert-abc@3"
LAMBERT_GIVEN = {"face": "ABC", "points": {"A": [0, 0, 1], "B": [1, 0, 0], "C": [0, 1, 0]}}
HOSTILE = r"<script>alert(1)</script> <img src=x onerror=alert(1)> \input{/etc/passwd} \write18{touch x} $ % # _ { } ~ ^ \ "

CLASS = [
    ("SV01", VECTORS, "len_a", "3"),                 # right
    ("SV01", VECTORS, "len_b", "9"),                 # wrong (|a| = 3 right: not the squared-length rule)
    ("SV01", VECTORS, "sum", "(3; 1; 4)"),           # right
    ("SV01", VECTORS, "cross", "(-6; -2; 5)"),       # b × a: the rule "cross_reversed"
    ("SV01", VECTORS, "dot", ""),                    # missing
    ("SV01", LAMBERT, "N", "(1; 1; 1)"),             # right
    ("SV01", LAMBERT, "L.1", "(1; 2"),               # invalid: unclosed bracket
    ("SV01", LAMBERT, "diffuse.1", ""),              # missing
    ("SV01", LAMBERT, "I", "3,1831"),                # N not normalised: the rule "unnormalized_normal"
    ("SV02", VECTORS, "len_b", "9"),                 # the squared length, named
    ("SV02", VECTORS, "cos", "4/27"),                # follows from |b| = 9: error carried forward
    ("SV03", "no-such-problem", "I", "2"),           # unknown problem: still on the sheet
    (HOSTILE, VECTORS, "len_a", HOSTILE),            # hostile id and answer
]


def problems() -> ProblemSet:
    return ProblemSet(ROOT / "problems")


def graded(lang: str = "vi", rows=CLASS, problem_set: ProblemSet | None = None):
    """(graded rows, problem set, the grader that graded them)."""
    ps = problem_set or problems()
    grader = Grader(lang)
    dicts = [dict(zip(("student", "problem", "part", "answer"), r)) for r in rows]
    results = grade_rows(dicts, ps, grader)
    return [GradedRow(*r, res) for r, res in zip(rows, results)], ps, grader
