"""Phong shading: exact answers worked out by hand.

N_P = m N_A + (1 − m) N_D, N_Q = n N_B + (1 − n) N_C, N_M = x N_P + (1 − x) N_Q with m, n, x
*weights* (errata: m = PD/AD is the weight of A, x = MQ/PQ the weight of P); vertex normals
are normalized first, N_M is renormalized, then Lambert (+ specular ks I_j max(0, R·V)^s with
R = 2(n·L)n − L, 0 when cos ≤ 0). I_gouraud interpolates the Lambert vertex intensities
with the same weights. Each row's comment is the hand computation.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from support import UND, same
import support
from solver import ProblemError, Undefined, load_problem, solve

R = sp.Rational
sqrt = sp.sqrt


# --- helpers (the shared ones are in tests/support.py) -------------------------------

def make_problem(given: dict, conventions: dict | None = None, topic: str = "phong", extra: str = ""):
    return support.make_problem(given, conventions, topic, extra)



def vec(k, *cs):
    """k·(c1, c2, c3) as a tuple of sympy numbers."""
    return tuple(k * c for c in cs)


# --- the table -----------------------------------------------------------------------------

SQ = {"A": [0, 0], "B": [4, 0], "C": [4, 4], "D": [0, 4]}
UP = {"A": [0, 0, 1], "B": [0, 0, 1], "C": [0, 0, 1], "D": [0, 0, 1]}

# n_A = (0,0,1), n_B = (3,0,4)/5, n_C = (0,3,4)/5, n_D = (0,0,2)/2 = (0,0,1); light 10 toward +z, kd 1/2.
# Weights m = 1/2, n = 1/4, x = 1/3:
#   N_P = (0,0,1); N_Q = (1/4)(3/5,0,4/5) + (3/4)(0,3/5,4/5) = (3/20, 9/20, 4/5);
#   N_M = (1/3)(0,0,1) + (2/3)(3/20, 9/20, 4/5) = (1/10, 3/10, 1/3 + 8/15) = (3, 9, 26)/30;
#   |N_M| = √(9 + 81 + 676)/30 = √766/30; n_M = (3, 9, 26)/√766; cos = 26/√766; I = 10·(1/2)·26/√766 = 130/√766.
#   Gouraud: vertex I = A 5, B 10·(1/2)·(4/5) = 4, C 4, D 5; I_P = 5, I_Q = 4; I_g = 5/3 + 8/3 = 13/3.
RATIO_GIVEN = {"polygon": SQ, "normals": {"A": [0, 0, 1], "B": [3, 0, 4], "C": [0, 3, 4], "D": [0, 0, 2]},
               "kd": 0.5, "lights": [{"intensity": 10, "direction": [0, 0, 1]}]}
RATIO_EXPECTED = {"N_P": (0, 0, 1), "N_Q": (R(3, 20), R(9, 20), R(4, 5)), "N_M": (R(1, 10), R(3, 10), R(13, 15)),
                  "n_M": vec(1 / sqrt(766), 3, 9, 26), "cos": 26 / sqrt(766), "I": 130 / sqrt(766),
                  "I_gouraud": R(13, 3)}

# n_A = (0,0,1), n_B = (4,0,3)/5, n_C = (0,0,1), n_D = (0,4,3)/5; light 2 toward +z, kd 1.
# M(1,3): y = 3; P on AD: m = (3 − 4)/(0 − 4) = 1/4, x_P = 0; Q on BC: n = 1/4, x_Q = 4; x = (4 − 1)/4 = 3/4.
#   N_P = (1/4)(0,0,1) + (3/4)(0,4/5,3/5) = (0, 3/5, 7/10); N_Q = (1/4)(4/5,0,3/5) + (3/4)(0,0,1) = (1/5, 0, 9/10);
#   N_M = (3/4)N_P + (1/4)N_Q = (1/20, 9/20, 21/40 + 9/40) = (1, 9, 15)/20; n_M = (1, 9, 15)/√307;
#   cos = 15/√307; I = 30/√307.
#   Gouraud: vertex I = A 2, B 6/5, C 2, D 6/5; I_P = 1/2 + 9/10 = 7/5; I_Q = 3/10 + 3/2 = 9/5;
#   I_g = (3/4)(7/5) + (1/4)(9/5) = 3/2 (≠ I ≈ 1.712).
PT_NORMALS = {"A": [0, 0, 1], "B": [4, 0, 3], "C": [0, 0, 1], "D": [0, 4, 3]}
PT_GIVEN = {"polygon": SQ, "normals": PT_NORMALS, "kd": 1, "lights": [{"intensity": 2, "direction": [0, 0, 1]}]}

SPEC_GIVEN = {"polygon": SQ, "normals": UP, "kd": 0.5, "ratios": {"m": 0.5, "n": 0.5, "x": 0.5},
              "lights": [{"intensity": 10, "direction": [0, 3, 4]}]}

CASES = [
    ("ratios-as-weights", {**RATIO_GIVEN, "ratios": {"m": "1/2", "n": "1/4", "x": "1/3"}}, None,
     {"m": R(1, 2), "n": R(1, 4), "x": R(1, 3), **RATIO_EXPECTED}),
    # segment_ratios: AP/PD = 1 → weight of A 1/(1+1) = 1/2; BQ/QC = 3 → 1/4; MP/MQ = 2 → 1/3: same as above.
    ("segment-ratios", {**RATIO_GIVEN, "ratios": {"m": 1, "n": 3, "x": 2}}, {"phong_ratios": "segment_ratios"},
     {"m": R(1, 2), "n": R(1, 4), "x": R(1, 3), **RATIO_EXPECTED}),
    ("point-square", {**PT_GIVEN, "point": [1, 3]}, None,
     {"m": R(1, 4), "n": R(1, 4), "x": R(3, 4), "N_P": (0, R(3, 5), R(7, 10)), "N_Q": (R(1, 5), 0, R(9, 10)),
      "N_M": (R(1, 20), R(9, 20), R(3, 4)), "n_M": vec(1 / sqrt(307), 1, 9, 15),
      "cos": 15 / sqrt(307), "I": 30 / sqrt(307), "I_gouraud": R(3, 2)}),
    # Two lights: + light 1 toward (0,1,0): cos.2 = 9/√307, diffuse 9/√307; I = 39/√307.
    # Gouraud, light 2 at the vertices: n_D·(0,1,0) = 4/5, others 0 → vertex I = A 2, B 6/5, C 2, D 2;
    # I_P = 2, I_Q = 9/5, I_g = 3/2 + 9/20 = 39/20.
    ("point-two-lights", {**PT_GIVEN, "lights": [{"intensity": 2, "direction": [0, 0, 1]},
                                                 {"intensity": 1, "direction": [0, 1, 0]}], "point": [1, 3]}, None,
     {"cos.1": 15 / sqrt(307), "cos.2": 9 / sqrt(307), "I": 39 / sqrt(307), "I_gouraud": R(39, 20)}),
    # Trapezoid A(0,0) B(6,0) C(4,4) D(1,4), M(3,1): AD at y = 1: x_P = 1/4, m = (1−4)/(0−4) = 3/4;
    # BC: x_Q = 6 − 2/4 = 11/2, n = 3/4; x = (11/2 − 3)/(11/2 − 1/4) = (5/2)/(21/4) = 10/21.
    # Normals A (0,0,1), B (1,0,0), C (0,1,0), D (0,0,1): N_P = (0,0,1), N_Q = (3/4, 1/4, 0);
    # N_M = (10/21)(0,0,1) + (11/21)(3/4,1/4,0) = (33, 11, 40)/84; light 1 toward +z, kd 1: I = cos = 40/√2810.
    # Gouraud: vertex I = 1, 0, 0, 1; I_P = 1, I_Q = 0, I_g = 10/21.
    ("point-trapezoid", {"polygon": {"A": [0, 0], "B": [6, 0], "C": [4, 4], "D": [1, 4]},
                         "normals": {"A": [0, 0, 1], "B": [1, 0, 0], "C": [0, 1, 0], "D": [0, 0, 1]}, "kd": 1,
                         "lights": [{"intensity": 1, "direction": [0, 0, 1]}], "point": [3, 1]}, None,
     {"m": R(3, 4), "n": R(3, 4), "x": R(10, 21), "N_P": (0, 0, 1), "N_Q": (R(3, 4), R(1, 4), 0),
      "N_M": (R(33, 84), R(11, 84), R(40, 84)), "cos": 40 / sqrt(2810), "I": 40 / sqrt(2810),
      "I_gouraud": R(10, 21)}),
    # Triangle A(0,0) B(4,0) C(0,4), M(1,1): P on AC, m = 3/4; Q on BC at x = 3, n = 3/4; x = (3 − 1)/3 = 2/3.
    # Normals A (0,0,1), B (1,0,0), C (0,1,0): N_P = (0, 1/4, 3/4), N_Q = (3/4, 1/4, 0),
    # N_M = (1/4, 1/4, 1/2) (= the barycentric mix 1/2, 1/4, 1/4); n_M = (1,1,2)/√6; light 6 toward +z, kd 1:
    # I = 6·2/√6 = 2√6; Gouraud: I_P = (3/4)·6 = 9/2, I_Q = 0, I_g = 3.
    ("point-triangle", {"polygon": {"A": [0, 0], "B": [4, 0], "C": [0, 4]},
                        "normals": {"A": [0, 0, 1], "B": [1, 0, 0], "C": [0, 1, 0]}, "kd": 1,
                        "lights": [{"intensity": 6, "direction": [0, 0, 1]}], "point": [1, 1]}, None,
     {"m": R(3, 4), "n": R(3, 4), "x": R(2, 3), "N_M": (R(1, 4), R(1, 4), R(1, 2)),
      "n_M": vec(1 / sqrt(6), 1, 1, 2), "I": 2 * sqrt(6), "I_gouraud": 3}),
    # M exactly on vertex D: N_M = n_D = (0, 4/5, 3/5); I = 2·3/5 = 6/5 = I_gouraud.
    ("point-on-vertex", {**PT_GIVEN, "point": [0, 4]}, None,
     {"n_M": (0, R(4, 5), R(3, 5)), "cos": R(3, 5), "I": R(6, 5), "I_gouraud": R(6, 5)}),
    # M(0,1) on edge AD: weight of A = (1 − 4)/(0 − 4) = 3/4; N_M = (3/4)(0,0,1) + (1/4)(0,4/5,3/5) = (0, 1/5, 9/10);
    # |N_M| = √85/10, n_M = (0, 2, 9)/√85; I = 18/√85; I_g = (3/4)·2 + (1/4)(6/5) = 9/5.
    ("point-on-edge", {**PT_GIVEN, "point": [0, 1]}, None,
     {"m": R(3, 4), "N_M": (0, R(1, 5), R(9, 10)), "n_M": vec(1 / sqrt(85), 0, 2, 9), "I": 18 / sqrt(85),
      "I_gouraud": R(9, 5)}),
    # M(1,0) on the horizontal edge AB: weight of A by x = (1 − 4)/(0 − 4) = 3/4;
    # N_M = (3/4)(0,0,1) + (1/4)(4/5,0,3/5) = (1/5, 0, 9/10); I = 18/√85; I_g = 9/5.
    ("point-on-horizontal-edge", {**PT_GIVEN, "point": [1, 0]}, None,
     {"N_M": (R(1, 5), 0, R(9, 10)), "n_M": vec(1 / sqrt(85), 2, 0, 9), "I": 18 / sqrt(85), "I_gouraud": R(9, 5)}),
    ("point-outside", {**PT_GIVEN, "point": [5, 1]}, None, {"n_M": UND(), "I": UND(), "I_gouraud": UND()}),
    # Specular: n_M = (0,0,1), L = (0,3,4)/5, cos = 4/5, diffuse 10·(1/2)·(4/5) = 4;
    # R = 2·(4/5)(0,0,1) − (0,3/5,4/5) = (0, −3/5, 4/5); V = (0,0,1): R·V = 4/5;
    # specular = (1/2)·10·(4/5)² = 16/5; I = 4 + 16/5 = 36/5. Gouraud with the same lighting model:
    # every vertex normal is (0,0,1), so each vertex gets 4 + 16/5 = 36/5 too: I_gouraud = 36/5.
    ("specular", {**SPEC_GIVEN, "specular": {"ks": 0.5, "shininess": 2, "viewer": [0, 0, 1]}}, None,
     {"cos": R(4, 5), "specular.1": R(16, 5), "I": R(36, 5), "I_gouraud": R(36, 5)}),
    # Viewer (0,0,2) → V = (0,0,1); shininess 3: specular = 5·(4/5)³ = 64/25; I = 4 + 64/25 = 164/25.
    ("specular-cubed-viewer-not-unit", {**SPEC_GIVEN, "specular": {"ks": 0.5, "shininess": 3, "viewer": [0, 0, 2]}},
     None, {"specular.1": R(64, 25), "I": R(164, 25)}),
    # Viewer on the mirror ray, V = (0,−3,4)/5 = R: R·V = 1, specular = 5; I = 9.
    ("specular-mirror", {**SPEC_GIVEN, "specular": {"ks": 0.5, "shininess": 7, "viewer": [0, -3, 4]}}, None,
     {"specular.1": 5, "I": 9}),
    # Viewer (0,1,0): R·V = −3/5 < 0 → specular 0; I = 4.
    ("specular-away", {**SPEC_GIVEN, "specular": {"ks": 0.5, "shininess": 2, "viewer": [0, 1, 0]}}, None,
     {"specular.1": 0, "I": 4}),
    # Light behind: L = (0,0,−1), cos = −1 → diffuse 0; R = 2(−1)(0,0,1) − (0,0,−1) = (0,0,−1) and V = (0,0,−1)
    # give R·V = 1, but cos ≤ 0 → specular 0; ambient 1·(1/5): I = 1/5.
    ("specular-light-behind", {**SPEC_GIVEN, "ambient": {"Ia": 1, "ka": 0.2},
                               "lights": [{"intensity": 10, "direction": [0, 0, -1]}],
                               "specular": {"ks": 0.5, "shininess": 2, "viewer": [0, 0, -1]}}, None,
     {"cos": -1, "specular.1": 0, "I": R(1, 5)}),
    # Light grazing: L = (1,0,0), cos = 0; R = −L, V = (−1,0,0): R·V = 1 but cos ≤ 0 → specular 0; I = 0.
    ("specular-light-perpendicular", {**SPEC_GIVEN, "lights": [{"intensity": 10, "direction": [1, 0, 0]}],
                                      "specular": {"ks": 0.5, "shininess": 2, "viewer": [-1, 0, 0]}}, None,
     {"cos": 0, "specular.1": 0, "I": 0}),
    # Two lights: + 5 toward (0,0,1): cos.2 = 1, diffuse 5/2, R_2 = (0,0,1), R·V = 1, specular 5/2;
    # I = 4 + 5/2 + 16/5 + 5/2 = 61/5.
    ("specular-two-lights", {**SPEC_GIVEN, "lights": [{"intensity": 10, "direction": [0, 3, 4]},
                                                      {"intensity": 5, "direction": [0, 0, 1]}],
                             "specular": {"ks": 0.5, "shininess": 2, "viewer": [0, 0, 1]}}, None,
     {"cos.1": R(4, 5), "cos.2": 1, "specular.1": R(16, 5), "specular.2": R(5, 2), "I": R(61, 5)}),
    # Zero viewer direction: V undefined → specular and I undefined (diffuse still 4); Gouraud uses the
    # same lighting model at the vertices, so its vertex intensities and I_gouraud are undefined too.
    ("specular-zero-viewer", {**SPEC_GIVEN, "specular": {"ks": 0.5, "shininess": 2, "viewer": [0, 0, 0]}}, None,
     {"cos": R(4, 5), "specular.1": UND(), "I": UND(), "I_gouraud": UND("depends_on_undefined")}),
    # Zero interpolated normal: n_A = n_D = (0,0,1), n_B = n_C = (0,0,−1); N_P = (0,0,1), N_Q = (0,0,−1),
    # x = 1/2 → N_M = (0,0,0): n_M, cos, I undefined. Gouraud is still defined: vertex I = 5, 0, 0, 5
    # (B, C clamped), I_P = 5, I_Q = 0, I_g = 5/2.
    ("zero-interpolated-normal", {"polygon": SQ, "normals": {"A": [0, 0, 1], "B": [0, 0, -1], "C": [0, 0, -1],
                                                             "D": [0, 0, 1]}, "kd": 0.5,
                                  "lights": [{"intensity": 10, "direction": [0, 0, 1]}],
                                  "ratios": {"m": 0.5, "n": 0.5, "x": 0.5}}, None,
     {"N_P": (0, 0, 1), "N_Q": (0, 0, -1), "N_M": (0, 0, 0), "n_M": UND("interpolated_normal_zero"),
      "cos": UND(), "I": UND(), "I_gouraud": R(5, 2)}),
    # The same with a point: M(2,2) gives m = n = x = 1/2.
    ("zero-interpolated-normal-point", {"polygon": SQ, "normals": {"A": [0, 0, 1], "B": [0, 0, -1],
                                                                   "C": [0, 0, -1], "D": [0, 0, 1]}, "kd": 0.5,
                                        "lights": [{"intensity": 10, "direction": [0, 0, 1]}], "point": [2, 2]}, None,
     {"x": R(1, 2), "N_M": (0, 0, 0), "n_M": UND("interpolated_normal_zero"), "I": UND(), "I_gouraud": R(5, 2)}),
    # A zero vertex normal: n_A undefined → N_P, N_M, n_M, I undefined.
    ("zero-vertex-normal", {**RATIO_GIVEN, "normals": {**RATIO_GIVEN["normals"], "A": [0, 0, 0]},
                            "ratios": {"m": "1/2", "n": "1/4", "x": "1/3"}}, None,
     {"N_P": UND(), "N_M": UND(), "n_M": UND(), "I": UND()}),
    # 3D polygon, point light: A(0,0,0) B(4,0,0) C(4,4,0) D(0,4,0), normals +z, M(1,3): M3 = (1,3,0);
    # S = (1,6,4): SM = (0,3,4), d = 5, cos = 4/5; diffuse = 50·(1/2)·(4/5)/25 = 4/5.
    # Gouraud: each vertex lit from its own position, cos = 4/d, diffuse = 25·4/d³:
    #   A: (1,6,4), d² = 53; B: (−3,6,4), d² = 61; C: (−3,2,4), d² = 29; D: (1,2,4), d² = 21;
    #   weights m = n = 1/4, x = 3/4: I_g = (3/4)((1/4)I_A + (3/4)I_D) + (1/4)((1/4)I_B + (3/4)I_C).
    ("point-light-3d", {"polygon": {"A": [0, 0, 0], "B": [4, 0, 0], "C": [4, 4, 0], "D": [0, 4, 0]}, "normals": UP,
                        "kd": 0.5, "lights": [{"intensity": 50, "position": [1, 6, 4]}], "point": [1, 3]}, None,
     {"cos": R(4, 5), "I": R(4, 5),
      "I_gouraud": R(3, 16) * 100 / 53 / sqrt(53) + R(9, 16) * 100 / 21 / sqrt(21)
      + R(1, 16) * 100 / 61 / sqrt(61) + R(3, 16) * 100 / 29 / sqrt(29)}),
    # Specular with a point light (attenuated by 1/d² like the diffuse term, the usual
    # f_att·I_j (kd cos + ks (R·V)^s)): n = (0,0,1), S = (1,6,4) seen from M3 = (1,3,0): L = (0,3,4)/5, d = 5;
    # R = (0,−3/5,4/5), V = (0,0,1): R·V = 4/5; specular = (1/2)·50·(16/25)/25 = 16/25; I = 4/5 + 16/25 = 36/25.
    ("specular-point-light", {"polygon": {"A": [0, 0, 0], "B": [4, 0, 0], "C": [4, 4, 0], "D": [0, 4, 0]},
                              "normals": UP, "kd": 0.5, "lights": [{"intensity": 50, "position": [1, 6, 4]}],
                              "specular": {"ks": 0.5, "shininess": 2, "viewer": [0, 0, 1]}, "point": [1, 3]}, None,
     {"specular.1": R(16, 25), "I": R(36, 25)}),
]


@pytest.mark.parametrize("given,conventions,expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_exact(given, conventions, expected):
    support.assert_exact(make_problem(given, conventions), expected)


@pytest.mark.parametrize("given,conventions,expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_float_path_never_nan(given, conventions, expected):
    """The float path has the same undefined parts and no NaN/inf anywhere."""
    support.assert_float_path_like_exact(make_problem(given, conventions))


def test_zero_normal_has_reason():
    sol = solve(make_problem(CASES[[c[0] for c in CASES].index("zero-interpolated-normal")][1]))
    assert "zero" in sol.value("n_M").reason


def test_parts_listed():
    p = make_problem({**PT_GIVEN, "point": [1, 3]})
    assert p.parts() == ["m", "n", "x", "N_P", "N_Q", "N_M", "n_M", "cos", "I", "I_gouraud"]
    p = make_problem({**SPEC_GIVEN, "lights": [{"intensity": 1, "direction": [0, 0, 1]}] * 2,
                      "specular": {"ks": 1, "shininess": 1, "viewer": [0, 0, 1]}})
    assert p.parts() == ["m", "n", "x", "N_P", "N_Q", "N_M", "n_M", "cos.1", "cos.2",
                         "specular.1", "specular.2", "I", "I_gouraud"]


def test_weights_not_segment_ratios_by_default():
    # The same numbers read as weights (default) vs the slides' ratios: m = 1 as a weight puts P at A
    # (N_P = n_A), as AP/PD = 1 it is the midpoint (weight 1/2).
    g = {**RATIO_GIVEN, "ratios": {"m": 1, "n": 1, "x": 1}}
    w = solve(make_problem(g))
    assert w.value("N_M") == (0, 0, 1)                 # x = 1 → N_M = N_P = n_A
    s = solve(make_problem(g, {"phong_ratios": "segment_ratios"}))
    # weights 1/2: N_P = (0,0,1), N_Q = (3/10, 3/10, 4/5), N_M = (3/20, 3/20, 9/10)
    assert s.value("N_M") == (R(3, 20), R(3, 20), R(9, 10))


# --- the problem files ------------------------------------------------------------------------

ROOT = Path(__file__).resolve().parents[1]

PROBLEM_FILES = [
    # phong-quad (numbers ours): M(1,1) in the 4×4 square: m = n = x = 3/4; N_Q = (9/20, 3/20, 4/5);
    # N_M = (3/4)(0,0,1) + (1/4)N_Q = (9/80, 3/80, 19/20), |N_M| = √5866/80; cos = 76/√5866;
    # I = 1/5 + 10·(4/5)·76/√5866 = 1/5 + 608/√5866; Gouraud: 41/5, 33/5, 33/5, 41/5 → I_P = 41/5,
    # I_Q = 33/5, I_g = (3/4)(41/5) + (1/4)(33/5) = 39/5.
    ("phong-quad.toml", {"m": R(3, 4), "n": R(3, 4), "x": R(3, 4), "N_M": (R(9, 80), R(3, 80), R(19, 20)),
                         "cos": 76 / sqrt(5866), "I": R(1, 5) + 608 / sqrt(5866), "I_gouraud": R(39, 5)}),
    # segment ratios 1, 3, 2 → weights 1/2, 1/4, 1/3 (see RATIO_EXPECTED)
    ("phong-segment-ratios.toml", {"m": R(1, 2), "n": R(1, 4), "x": R(1, 3), **RATIO_EXPECTED}),
    # specular 16/5, I = 36/5; the vertices lit the same way (all normals (0,0,1)): I_gouraud = 36/5
    ("phong-specular.toml", {"cos": R(4, 5), "specular.1": R(16, 5), "I": R(36, 5), "I_gouraud": R(36, 5)}),
    # N_M = 0 → n_M undefined; I_gouraud = 5/2
    ("phong-zero-normal.toml", {"x": R(1, 2), "N_M": (0, 0, 0), "n_M": UND("interpolated_normal_zero"),
                                "cos": UND(), "I": UND(), "I_gouraud": R(5, 2)}),
    # trapezoid, ambient 1/5: I = 1/5 + 40/√2810; I_gouraud = (10/21)(6/5) + (11/21)(1/5) = 71/105
    ("phong-trapezoid-point.toml", {"m": R(3, 4), "n": R(3, 4), "x": R(10, 21), "cos": 40 / sqrt(2810),
                                    "I": R(1, 5) + 40 / sqrt(2810), "I_gouraud": R(71, 105)}),
]


@pytest.mark.parametrize("name,expected", PROBLEM_FILES, ids=[f[0] for f in PROBLEM_FILES])
def test_problem_files(name, expected):
    sol = solve(load_problem(ROOT / "problems" / name))
    for part, want in expected.items():
        assert same(sol.value(part), want), (part, sol.value(part), want)


# --- known bugs and regressions ---------------------------------------------------------------------------------

@pytest.mark.parametrize("exact", [True, False])
def test_segment_ratio_minus_one(exact):
    try:
        p = make_problem({**RATIO_GIVEN, "ratios": {"m": -1, "n": 3, "x": 2}}, {"phong_ratios": "segment_ratios"})
    except ProblemError:
        return                                       # refusing the file is a fine answer
    sol = solve(p, exact=exact)
    assert isinstance(sol.value("m"), Undefined) and isinstance(sol.value("I"), Undefined)


def test_text_report_of_zero_interpolated_normal(tmp_path):
    """Regression: the text report used to crash expanding n·L with n = Undefined."""
    f = tmp_path / "phong-zero.toml"
    f.write_text('id = "z"\ntopic = "phong"\ntitle = { vi = "z", en = "z" }\n[given]\n'
                 'polygon = { A = [0, 0], B = [4, 0], C = [4, 4], D = [0, 4] }\n'
                 'normals = { A = [0, 0, 1], B = [0, 0, -1], C = [0, 0, -1], D = [0, 0, 1] }\n'
                 'kd = 0.5\nlights = [ { intensity = 10, direction = [0, 0, 1] } ]\npoint = [2, 2]\n',
                 encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "solver", "solve", str(f), "--lang", "vi"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and "internal error" not in run.stderr, run.stderr
