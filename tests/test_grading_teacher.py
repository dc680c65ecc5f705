"""Issue 9: a teacher's table. Realistic answers to every topic (right in several forms, the
typical mistakes, nonsense), each with the verdict and score a teacher gives, worked out by
hand from the slides, never from the code. The agreement of the grader with this table is
measured by ``agreement()`` (run this file as a script to print it).

Hand values
  vectors-slides-operations: a = (1, 2, 2), b = (2, −1, 2): |a| = |b| = 3, a + b = (3, 1, 4),
    a·b = 2 − 2 + 4 = 4, a × b = (2·2 − 2·(−1), 2·2 − 1·2, 1·(−1) − 2·2) = (6, 2, −5),
    cos θ = 4/9 = 0.4444, θ = 63.61°.
  backface-pyramid-p555 (NOTES.md): V·N = 14, 4, 4, −6, −10 for AED, CDE, ABE, BCE, ADCB;
    N(AED) = (1, 1, 1), V(AED) = P − A = (4, 5, 5). backface-pyramid-edge-on: P(5, 5, −9),
    V·N(AED) = 0, ABE 18, BCE 8: visible by V·N ≥ 0 AED, ABE, BCE; strictly ABE, BCE.
  lambert-abc (NOTES.md): N = (1, 1, 1), n = (0.5774, …), cos θ = (7 + √2)/9 = 0.93491,
    I = (7 + √2)/4 = 2.10355. lambert-point-light-ambient: I = 1/4 + 1/2 + 1 = 7/4, d₁ = 3.
  gouraud-rectangle (NOTES.md): I4 = 6 (x = 0), I5 = 11/2 (x = 1), I = 23/4; the triangle
    splits give 5 or 6.5.
  phong-quad: M(1, 1) in (0,0)-(4,4): m = n = x = 3/4; N_P = 3/4 N_A + 1/4 N_D = (0, 0, 1),
    N_Q = 3/4 (0.6, 0, 0.8) + 1/4 (0, 0.6, 0.8) = (0.45, 0.15, 0.8), N_M = 3/4 N_P + 1/4 N_Q =
    (0.1125, 0.0375, 0.95), |N_M| = 0.95737, cos θ = 0.95/0.95737 = 0.99230,
    I = 0.2 + 10 · 0.8 · 0.99230 = 8.138; Gouraud 7.8; not renormalized 0.2 + 8 · 0.95 = 7.8.
  zbuffer-two-planes-pixel: z₁ = (12 − 2x − y)/3, z₂ = (4 + x − y)/2; at (1, 1): 3 and 2 → P2;
    at (4, 2): 2/3 and 3 → P1; −A/C of P1 = −2/3.
  depthsort-slides-scene: keys G 10, T (5 + 7 + 6)/3 = 6, S (6 + 6 + 4 + 4)/4 = 5; G is behind
    both, T and S are apart in x: G, T, S and G, S, T paint it right.
  depthsort-piercing: Q (z = 2) cuts P (z from 1 to 5): P.1, Q, P.2.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from solver import load_problem
from solver.grading import Grader

ROOT = Path(__file__).resolve().parents[1]
C, P, I, V, M = "correct", "partial", "incorrect", "invalid", "missing"

# (problem, part, answer, verdict, score) — a single answer, as `cgsolve check` grades it
TABLE = [
    # vectors
    ("vectors-slides-operations", "len_a", "3", C, 1),
    ("vectors-slides-operations", "len_a", "|a| = √(1 + 4 + 4) = 3", C, 1),
    ("vectors-slides-operations", "len_a", "9", I, 0),
    ("vectors-slides-operations", "sum", "(3; 1; 4)", C, 1),
    ("vectors-slides-operations", "sum", "3i + j + 4k", C, 1),
    ("vectors-slides-operations", "dot", "a·b = 1·2 + 2·(−1) + 2·2 = 4", C, 1),
    ("vectors-slides-operations", "dot", "5", I, 0),
    ("vectors-slides-operations", "cross", "(6; 2; −5)", C, 1),
    ("vectors-slides-operations", "cross", "6i + 2j − 5k", C, 1),
    ("vectors-slides-operations", "cross", "(−6; −2; 5)", I, 0),
    ("vectors-slides-operations", "cos", "4/9", C, 1),
    ("vectors-slides-operations", "cos", "0,44", C, 1),
    ("vectors-slides-operations", "cos", "0,4", P, 0.75),     # issue 17: one step too coarse is 0.75
    ("vectors-slides-operations", "cos", "4", I, 0),
    ("vectors-slides-operations", "angle_deg", "63,61°", C, 1),
    ("vectors-slides-operations", "angle_deg", "θ ≈ 63,6°", C, 1),
    ("vectors-slides-operations", "angle_deg", "1,11", I, 0),
    ("vectors-slides-operations", "dot", "abc", V, 0),
    # back-face
    ("backface-pyramid-p555", "visible", "AED, CDE, ABE", C, 1),
    ("backface-pyramid-p555", "visible", "mặt AED, CDE và ABE", C, 1),
    ("backface-pyramid-p555", "visible", "ABE, AED, CDE", C, 1),
    ("backface-pyramid-p555", "visible", "AED, CDE", P, 2 / 3),
    ("backface-pyramid-p555", "visible", "AED, CDE, ABE, BCE", P, 1 / 2),   # issue 17: Moodle's 1 − 1/2 (was 3/4)
    ("backface-pyramid-p555", "visible", "AED, CDE, ABE, BCE, ADCB", I, 0),  # every face listed: nothing
    ("backface-pyramid-p555", "hidden", "BCE, ADCB", C, 1),
    ("backface-pyramid-p555", "faces.BCE.status", "khuất (V·N = −6 < 0)", C, 1),
    ("backface-pyramid-p555", "faces.BCE.status", "bị che", C, 1),
    ("backface-pyramid-p555", "faces.BCE.status", "nhìn thấy", I, 0),
    ("backface-pyramid-p555", "faces.AED.N", "(2; 2; 2)", C, 1),
    ("backface-pyramid-p555", "faces.AED.N", "(−1; −1; −1)", I, 0),
    ("backface-pyramid-p555", "faces.AED.VdotN", "V·N = 4·1 + 5·1 + 5·1 = 14", C, 1),
    ("backface-pyramid-p555", "faces.AED.V", "(5; 5; 5)", I, 0),
    ("backface-pyramid-p555", "faces.ADCB.VdotN", "−10", C, 1),
    ("backface-pyramid-p555", "visible", "xyz", V, 0),
    ("backface-pyramid-edge-on", "visible", "AED, ABE, BCE", C, 1),
    ("backface-pyramid-edge-on", "visible", "ABE, BCE", C, 1),
    ("backface-pyramid-edge-on", "faces.AED.status", "theo cạnh", C, 1),
    # Lambert
    ("lambert-abc", "I", "(7+√2)/4", C, 1),
    ("lambert-abc", "I", "2,1036", C, 1),
    ("lambert-abc", "I", "I = 9·0,25·0,9349 = 2,1036", C, 1),
    ("lambert-abc", "I", "2,10", C, 1),
    ("lambert-abc", "I", "2,1", P, 0.75),
    ("lambert-abc", "I", "2,103", C, 1),
    ("lambert-abc", "I", "2,2", I, 0),
    ("lambert-abc", "I", "z - 1/2", V, 0),
    ("lambert-abc", "N", "N = (1; 1; 1)", C, 1),
    ("lambert-abc", "N", "(−1; −1; −1)", I, 0),
    ("lambert-abc", "cos.1", "cos θ = 0,9349", C, 1),
    ("lambert-abc", "cos.1", "0,93", C, 1),
    ("lambert-abc", "n", "(0,58; 0,58; 0,58)", C, 1),
    ("lambert-abc", "n", "(1; 1; 1)", I, 0),
    ("lambert-abc", "L.1", "(√2; 3; 4)", I, 0),
    ("lambert-abc", "I", "", M, 0),
    ("lambert-point-light-ambient", "I", "7/4", C, 1),
    ("lambert-point-light-ambient", "I", "1,5", I, 0),
    ("lambert-point-light-ambient", "d.1", "3", C, 1),
    # Gouraud
    ("gouraud-rectangle", "I", "23/4", C, 1),
    ("gouraud-rectangle", "I", "5,75", C, 1),
    ("gouraud-rectangle", "I", "23/4 = 5,75", C, 1),
    ("gouraud-rectangle", "I", "I = 0,5·6 + 0,5·5,5 = 5,75", C, 1),
    ("gouraud-rectangle", "I", "5,8", P, 0.75),
    ("gouraud-rectangle", "I", "5", I, 0),
    ("gouraud-rectangle", "I", "6,5", I, 0),
    ("gouraud-rectangle", "left.I", "I4 = 6", C, 1),
    ("gouraud-rectangle", "right.I", "5,5", C, 1),
    ("gouraud-rectangle", "right.I", "11/2", C, 1),
    ("gouraud-rectangle", "left.x", "0", C, 1),
    ("gouraud-rectangle", "I", "abc", V, 0),
    # Phong
    ("phong-quad", "m", "3/4", C, 1),
    ("phong-quad", "m", "0,75", C, 1),
    ("phong-quad", "m", "1/3", P, 0.5),       # AP/PD = 1/3 read as the weight: the slides' rule, 0.5
    ("phong-quad", "n", "0,75", C, 1),
    ("phong-quad", "x", "1/3", P, 0.5),
    ("phong-quad", "N_Q", "(0,45; 0,15; 0,8)", C, 1),
    ("phong-quad", "N_M", "N_M = (9/80; 3/80; 19/20)", C, 1),
    ("phong-quad", "cos", "0,99", C, 1),
    ("phong-quad", "cos", "0,95", I, 0),
    ("phong-quad", "I", "8,14", C, 1),
    ("phong-quad", "I", "I ≈ 8,139", C, 1),
    ("phong-quad", "I", "8,1", P, 0.75),
    ("phong-quad", "I", "7,8", I, 0),
    ("phong-quad", "m", "1,25", I, 0),
    # depth buffer
    ("zbuffer-two-planes-pixel", "visible.1,1", "P2", C, 1),
    ("zbuffer-two-planes-pixel", "visible.1,1", "mặt P2", C, 1),
    ("zbuffer-two-planes-pixel", "visible.1,1", "P1", I, 0),
    ("zbuffer-two-planes-pixel", "visible.4,2", "P1", C, 1),
    ("zbuffer-two-planes-pixel", "z.P1.1,1", "3", C, 1),
    ("zbuffer-two-planes-pixel", "z.P1.1,1", "z = (12 − 2·1 − 1)/3 = 3", C, 1),
    ("zbuffer-two-planes-pixel", "z.P1.4,2", "2/3", C, 1),
    ("zbuffer-two-planes-pixel", "z.P1.4,2", "0,67", C, 1),
    ("zbuffer-two-planes-pixel", "z.P2.4,2", "3", C, 1),
    ("zbuffer-two-planes-pixel", "dzdx.P1", "−2/3", C, 1),
    ("zbuffer-two-planes-pixel", "dzdx.P1", "2/3", I, 0),
    ("zbuffer-two-planes-pixel", "plane.P1", "(2; 1; 3; −12)", C, 1),
    ("zbuffer-two-planes-pixel", "plane.P1", "(4; 2; 6; −24)", C, 1),
    ("zbuffer-two-planes-pixel", "visible.1,1", "P3", V, 0),
    # depth sort
    ("depthsort-slides-scene", "draw_order", "G, T, S", C, 1),
    ("depthsort-slides-scene", "draw_order", "G, S, T", C, 1),
    ("depthsort-slides-scene", "draw_order", "T, S, G", I, 0),
    ("depthsort-slides-scene", "draw_order", "S, T, G", I, 0),
    ("depthsort-slides-scene", "draw_order", "G, T", P, 0.5),   # issue 17: one polygon missing, about half
    ("depthsort-slides-scene", "draw_order", "G, T, X", V, 0),
    ("depthsort-slides-scene", "key.T", "6", C, 1),
    ("depthsort-slides-scene", "key.S", "(6 + 6 + 4 + 4)/4 = 5", C, 1),
    ("depthsort-slides-scene", "key.T", "7", I, 0),
    ("depthsort-slides-scene", "sorted", "G, T, S", C, 1),
    ("depthsort-slides-scene", "sorted", "G > T > S", C, 1),
    ("depthsort-piercing", "draw_order", "P.1, Q, P.2", C, 1),
    ("depthsort-piercing", "draw_order", "P_1, Q, P_2", C, 1),
    ("depthsort-piercing", "draw_order", "Q, P", I, 0),
]

# whole papers (error carried forward, diagnoses on the paper): (problem, answers, part, verdict, score)
PAPERS = [
    ("lambert-abc", {"N": "(1; 2; 3)", "I": "2,2468"}, "I", P, 0.8),     # 9·0.25·(√2 + 6 + 12)/(√14·√27)
    ("lambert-abc", {"N": "(1; 2; 3)", "I": "2,2468"}, "N", I, 0),
    ("backface-pyramid-p555", {"faces.AED.N": "(1; 2; 3)", "faces.AED.VdotN": "29"}, "faces.AED.VdotN", P, 0.8),
    ("backface-pyramid-p555", {"faces.BCE.N": "(−1; 1; −1)", "faces.BCE.VdotN": "−6", "faces.BCE.status": "khuất"},
     "faces.BCE.status", C, 1),
    ("lambert-point-light-ambient", {"d.1": "2", "L.1": "(0; 0; 1)", "diffuse.1": "1,125"}, "diffuse.1", P, 0.8),
    ("gouraud-rectangle", {"left.I": "6", "right.I": "5", "I": "5,5"}, "I", P, 0.8),   # (6 + 5)/2 from own I5
]

_problems: dict = {}


def _p(name):
    if name not in _problems:
        _problems[name] = load_problem(ROOT / "problems" / f"{name}.toml")
    return _problems[name]


def _agrees(result, verdict, score) -> bool:
    return result.verdict == verdict and abs(result.score - score) < 0.01


@pytest.mark.parametrize("problem, part, answer, verdict, score", TABLE,
                         ids=[f"{r[0]}:{r[1]}={r[2]!r}" for r in TABLE])
def test_teacher_table(problem, part, answer, verdict, score):
    for lang in ("vi", "en"):
        r = Grader(lang).grade_part(_p(problem), part, answer)
        assert _agrees(r, verdict, score), (lang, r)


@pytest.mark.parametrize("problem, answers, part, verdict, score", PAPERS,
                         ids=[f"{r[0]}:{r[2]}" for r in PAPERS])
def test_teacher_papers(problem, answers, part, verdict, score):
    r = Grader("vi").grade(_p(problem), answers)[part]
    assert _agrees(r, verdict, score), r


def test_agreement_counts_disagreements():
    ok, total, bad = agreement()
    assert ok == total - len(bad) and not bad, bad


def test_at_least_ten_answers_per_topic():
    topics = {}
    for row in TABLE:
        topics[_p(row[0]).topic] = topics.get(_p(row[0]).topic, 0) + 1
    assert len(topics) == 7 and min(topics.values()) >= 10, topics


def agreement() -> tuple[int, int, list]:
    """(rows the grader agrees on, rows, the disagreements) over the table and the papers."""
    bad = []    # (a disagreement is counted as one: `x or not bad.append(…)` counted it as agreeing)
    for problem, part, answer, verdict, score in TABLE:
        r = Grader("vi").grade_part(_p(problem), part, answer)
        if not _agrees(r, verdict, score):
            bad.append((problem, part, answer, verdict, score, r))
    for problem, answers, part, verdict, score in PAPERS:
        r = Grader("vi").grade(_p(problem), answers)[part]
        if not _agrees(r, verdict, score):
            bad.append((problem, part, answers, verdict, score, r))
    total = len(TABLE) + len(PAPERS)
    return total - len(bad), total, bad


if __name__ == "__main__":
    ok, total, bad = agreement()
    for row in bad:
        print("disagrees:", row)
    print(f"agreement: {ok}/{total} = {100 * ok / total:.1f} %")
