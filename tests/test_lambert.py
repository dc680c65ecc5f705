"""Lambert (constant) shading: exact answers worked out by hand.

Each row of CASES is (id, given, conventions, expected parts). The comment above a
row is the hand computation; the expected numbers are built directly as sympy
objects (nothing evaluates text). Conventions (course/NOTES.md): N = (v2 − v1) × (v3 − v1),
L = unit vector toward the light, cos = n·L, diffuse_j = I_j kd max(0, cos) / d² (d only
for point lights), I = Ia ka + Σ diffuse_j.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from support import UND, same
import support
from solver import load_problem, solve

R = sp.Rational
s2, s3 = sp.sqrt(2), sp.sqrt(3)


# --- helpers -------------------------------------------------------------------------------

def make_problem(given: dict, conventions: dict | None = None, topic: str = "lambert", extra: str = ""):
    return support.make_problem(given, conventions, topic, extra)



# --- the table -----------------------------------------------------------------------------

SEED = {"points": {"A": [0, 0, 1], "B": [1, 0, 0], "C": [0, 1, 0]}, "face": "ABC", "kd": 0.25,
        "lights": [{"intensity": 9, "direction": ["sqrt(2)", 3, 4]}]}
FLAT = {"normal": [0, 0, 1], "kd": "1/2"}     # n = (0, 0, 1), kd = 1/2

CASES = [
    # Seed (slides): AB = (1,0,-1), AC = (0,1,-1), AB×AC = (0·(-1)-(-1)·1, (-1)·0-1·(-1), 1·1-0·0) = (1,1,1);
    # |ℓ| = √(2+9+16) = 3√3, n·L = (√2+3+4)/(√3·3√3) = (7+√2)/9; I = 9·(1/4)·(7+√2)/9 = (7+√2)/4.
    ("seed", SEED, None,
     {"N": (1, 1, 1), "n": (1 / s3, 1 / s3, 1 / s3), "L.1": (s2 / (3 * s3), 1 / s3, 4 / (3 * s3)),
      "cos.1": (7 + s2) / 9, "diffuse.1": (7 + s2) / 4, "I": (7 + s2) / 4}),
    # Reversed vertex order ACB: N = AC×AB = -(1,1,1); cos = -(7+√2)/9 < 0 → clamped: diffuse 0, I 0.
    ("seed-reversed-order", {**SEED, "face": "ACB"}, None,
     {"N": (-1, -1, -1), "cos.1": -(7 + s2) / 9, "diffuse.1": 0, "I": 0}),
    # Same, unclamped: diffuse = 9·(1/4)·(−(7+√2)/9) = −(7+√2)/4.
    ("seed-reversed-unclamped", {**SEED, "face": "ACB"}, {"clamp": False},
     {"diffuse.1": -(7 + s2) / 4, "I": -(7 + s2) / 4}),
    # along_rays: L = −(√2,3,4)/(3√3) → cos = −(7+√2)/9 → clamped to 0.
    ("seed-along-rays", SEED, {"light_vector": "along_rays"},
     {"L.1": (-s2 / (3 * s3), -1 / s3, -4 / (3 * s3)), "cos.1": -(7 + s2) / 9, "diffuse.1": 0, "I": 0}),
    # Given normal (0,0,5): n = (0,0,1); cos = 4/(3√3) = 4√3/9; I = 9·(1/4)·4√3/9 = √3.
    ("given-normal-not-unit", {"normal": [0, 0, 5], "kd": 0.25, "lights": SEED["lights"]}, None,
     {"n": (0, 0, 1), "cos.1": 4 * s3 / 9, "I": s3}),
    # Ambient: Ia ka = 2·0.1 = 1/5 (0.1 read exactly); L = (0,3,4)/5, cos = 4/5;
    # diffuse = 10·(1/2)·(4/5) = 4; I = 1/5 + 4 = 21/5.
    ("ambient", {**FLAT, "ambient": {"Ia": 2, "ka": 0.1}, "lights": [{"intensity": 10, "direction": [0, 3, 4]}]},
     None, {"n": (0, 0, 1), "L.1": (0, R(3, 5), R(4, 5)), "cos.1": R(4, 5), "ambient": R(1, 5),
            "diffuse.1": 4, "I": R(21, 5)}),
    # Point light at S(0,3,4), surface point at=(0,0,0): SP = (0,3,4), d = 5, L = (0,3/5,4/5), cos = 4/5;
    # diffuse = 50·(1/2)·(4/5)/5² = 20/25 = 4/5.
    ("point-light", {**FLAT, "at": [0, 0, 0], "lights": [{"intensity": 50, "position": [0, 3, 4]}]}, None,
     {"L.1": (0, R(3, 5), R(4, 5)), "d.1": 5, "cos.1": R(4, 5), "diffuse.1": R(4, 5), "I": R(4, 5)}),
    # Same, attenuation = "none": diffuse = 50·(1/2)·(4/5) = 20 (d is still reported).
    ("point-light-no-attenuation", {**FLAT, "at": [0, 0, 0], "lights": [{"intensity": 50, "position": [0, 3, 4]}]},
     {"attenuation": "none"}, {"d.1": 5, "diffuse.1": 20, "I": 20}),
    # Point light at the face centroid: A(0,0,0) B(3,0,0) C(0,3,0): N = (3,0,0)×(0,3,0) = (0,0,9), n = (0,0,1);
    # centroid (1,1,0); S = (1,1,2): SP = (0,0,2), d = 2, cos = 1; diffuse = 8·1·1/4 = 2.
    ("point-light-centroid", {"points": {"A": [0, 0, 0], "B": [3, 0, 0], "C": [0, 3, 0]}, "face": "ABC", "kd": 1,
                              "lights": [{"intensity": 8, "position": [1, 1, 2]}]}, None,
     {"N": (0, 0, 9), "n": (0, 0, 1), "L.1": (0, 0, 1), "d.1": 2, "cos.1": 1, "diffuse.1": 2, "I": 2}),
    # along_rays does not touch point lights (L is from the position): same as point-light.
    ("point-light-along-rays", {**FLAT, "at": [0, 0, 0], "lights": [{"intensity": 50, "position": [0, 3, 4]}]},
     {"light_vector": "along_rays"}, {"L.1": (0, R(3, 5), R(4, 5)), "I": R(4, 5)}),
    # Point light behind, unclamped: S = (0,0,-2), at origin: d = 2, L = (0,0,-1), cos = -1;
    # diffuse = 8·(1/2)·(-1)/4 = -1.
    ("point-light-behind-unclamped", {**FLAT, "at": [0, 0, 0], "lights": [{"intensity": 8, "position": [0, 0, -2]}]},
     {"clamp": False}, {"d.1": 2, "cos.1": -1, "diffuse.1": -1, "I": -1}),
    # Two far lights: 4 toward (0,0,1): cos 1, diffuse 4·(1/2) = 2; 6 toward (1,0,1): L = (1,0,1)/√2,
    # cos = √2/2, diffuse = 6·(1/2)·√2/2 = 3√2/2; I = 2 + 3√2/2.
    ("two-lights", {**FLAT, "lights": [{"intensity": 4, "direction": [0, 0, 1]},
                                       {"intensity": 6, "direction": [1, 0, 1]}]}, None,
     {"cos.1": 1, "cos.2": s2 / 2, "L.2": (1 / s2, 0, 1 / s2), "diffuse.1": 2, "diffuse.2": 3 * s2 / 2,
      "I": 2 + 3 * s2 / 2}),
    # Mixed: ambient 1·(1/4); point light 9 at (1,2,3), at (1,2,0): d = 3, cos 1, diffuse 9·(1/2)/9 = 1/2;
    # far light 2 toward (0,0,1): diffuse 2·(1/2) = 1 (not attenuated); I = 1/4 + 1/2 + 1 = 7/4.
    ("ambient-point-and-far", {**FLAT, "at": [1, 2, 0], "ambient": {"Ia": 1, "ka": "1/4"},
                               "lights": [{"intensity": 9, "position": [1, 2, 3]},
                                          {"intensity": 2, "direction": [0, 0, 1]}]}, None,
     {"d.1": 3, "ambient": R(1, 4), "diffuse.1": R(1, 2), "diffuse.2": 1, "I": R(7, 4)}),
    # Perpendicular: n = (0,0,1), light toward (1,0,0): cos = 0 → diffuse 0; with ambient 1·(1/2): I = 1/2.
    ("perpendicular", {**FLAT, "ambient": {"Ia": 1, "ka": "1/2"}, "lights": [{"intensity": 5, "direction": [1, 0, 0]}]},
     None, {"cos.1": 0, "diffuse.1": 0, "I": R(1, 2)}),
    # Perpendicular with irrational components: N = (1,1,1) (seed face), ℓ = (√2, √3, −√2−√3):
    # N·ℓ = 0 exactly → cos 0, diffuse 0 (also unclamped).
    ("perpendicular-radicals", {**SEED, "lights": [{"intensity": 9, "direction": ["sqrt(2)", "sqrt(3)",
                                                                                  "-sqrt(2)-sqrt(3)"]}]},
     {"clamp": False}, {"cos.1": 0, "diffuse.1": 0, "I": 0}),
    # Behind: L = (0,3,-4)/5, cos = -4/5 → clamped 0.
    ("behind-clamped", {**FLAT, "lights": [{"intensity": 5, "direction": [0, 3, -4]}]}, None,
     {"cos.1": R(-4, 5), "diffuse.1": 0, "I": 0}),
    # Behind, unclamped: diffuse = 5·(1/2)·(−4/5) = −2.
    ("behind-unclamped", {**FLAT, "lights": [{"intensity": 5, "direction": [0, 3, -4]}]}, {"clamp": False},
     {"cos.1": R(-4, 5), "diffuse.1": -2, "I": -2}),
    # along_rays: rays travel along (0,-3,-4) → L = (0,3,4)/5, cos 4/5, diffuse 10·(1/2)·(4/5) = 4.
    ("along-rays", {**FLAT, "lights": [{"intensity": 10, "direction": [0, -3, -4]}]}, {"light_vector": "along_rays"},
     {"L.1": (0, R(3, 5), R(4, 5)), "cos.1": R(4, 5), "I": 4}),
    # Collinear face A(0,0,0) B(1,1,1) C(2,2,2): no normal → N, n, cos, I undefined (never NaN).
    ("collinear-face", {"points": {"A": [0, 0, 0], "B": [1, 1, 1], "C": [2, 2, 2]}, "face": "ABC", "kd": 1,
                        "lights": [{"intensity": 1, "direction": [0, 0, 1]}]}, None,
     {"N": UND("collinear_face"), "n": UND(), "cos.1": UND(), "diffuse.1": UND(), "I": UND()}),
    # Quad ABCD with A, B, C collinear: the first non-collinear triple is A, B, D:
    # N = AB×AD = (1,0,0)×(0,1,0) = (0,0,1).
    ("first-three-collinear", {"points": {"A": [0, 0, 0], "B": [1, 0, 0], "C": [2, 0, 0], "D": [0, 1, 0]},
                               "face": "ABCD", "kd": 1, "lights": [{"intensity": 3, "direction": [0, 0, 1]}]}, None,
     {"N": (0, 0, 1), "cos.1": 1, "I": 3}),
    # Zero light direction: L.1 undefined (zero_light_direction); cos, diffuse, I undefined.
    ("zero-light-direction", {**FLAT, "lights": [{"intensity": 5, "direction": [0, 0, 0]}]}, None,
     {"L.1": UND("zero_light_direction"), "cos.1": UND(), "diffuse.1": UND(), "I": UND()}),
    # Point light exactly at the surface point: d = 0 → undefined (light_at_surface).
    ("light-at-surface", {**FLAT, "at": [1, 1, 0], "lights": [{"intensity": 5, "position": [1, 1, 0]}]}, None,
     {"d.1": UND("light_at_surface"), "I": UND()}),
]


@pytest.mark.parametrize("given,conventions,expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_exact(given, conventions, expected):
    support.assert_exact(make_problem(given, conventions), expected)


@pytest.mark.parametrize("given,conventions,expected", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_float_path_never_nan(given, conventions, expected):
    """The float path has the same undefined parts and no NaN/inf anywhere."""
    support.assert_float_path_like_exact(make_problem(given, conventions))


def test_parts_listed():
    p = make_problem({**FLAT, "at": [0, 0, 0], "ambient": {"Ia": 1, "ka": 1},
                      "lights": [{"intensity": 1, "direction": [0, 0, 1]}, {"intensity": 1, "position": [0, 0, 1]}]})
    assert p.parts() == ["n", "L.1", "cos.1", "L.2", "d.2", "cos.2", "ambient", "diffuse.1", "diffuse.2", "I"]
    assert make_problem(SEED).parts() == ["N", "n", "L.1", "cos.1", "diffuse.1", "I"]


def test_undefined_has_reason():
    sol = solve(make_problem({"points": {"A": [0, 0, 0], "B": [1, 1, 1], "C": [2, 2, 2]}, "face": "ABC", "kd": 1,
                              "lights": [{"intensity": 1, "direction": [0, 0, 1]}]}))
    assert "collinear" in sol.value("N").reason
    assert sol.value("I").reason


def test_notes_on_perpendicular_and_behind():
    perp = solve(make_problem({**FLAT, "lights": [{"intensity": 5, "direction": [1, 0, 0]}]}))
    assert perp.step("diffuse.1").note == "light_perpendicular"
    behind = solve(make_problem({**FLAT, "lights": [{"intensity": 5, "direction": [0, 0, -1]}]}))
    assert behind.step("diffuse.1").note == "light_behind_clamped"
    kept = solve(make_problem({**FLAT, "lights": [{"intensity": 5, "direction": [0, 0, -1]}]}, {"clamp": False}))
    assert kept.step("diffuse.1").note == "light_behind_unclamped"


def test_seed_float_value():
    # (7 + √2)/4 = 2.1035533905932737...
    sol = solve(make_problem(SEED), exact=False)
    assert sol.value("I") == pytest.approx((7 + math.sqrt(2)) / 4, rel=1e-12)


# --- the problem files ------------------------------------------------------------------------

ROOT = Path(__file__).resolve().parents[1]

PROBLEM_FILES = [
    # the seed (slides): I = (7 + √2)/4
    ("lambert-abc.toml", {"N": (1, 1, 1), "cos.1": (7 + s2) / 9, "I": (7 + s2) / 4}),
    # ambient 1/4, point light d = 3 → 9·(1/2)/9 = 1/2, far light 2·(1/2) = 1: I = 7/4
    ("lambert-point-light-ambient.toml", {"d.1": 3, "ambient": R(1, 4), "diffuse.1": R(1, 2), "diffuse.2": 1,
                                          "I": R(7, 4)}),
    # ACB: N = (−1,−1,−1), cos = −(7+√2)/9, not clamped: I = −(7+√2)/4
    ("lambert-behind-unclamped.toml", {"N": (-1, -1, -1), "cos.1": -(7 + s2) / 9, "I": -(7 + s2) / 4}),
    # along rays: L.1 = (0,3,4)/5, cos 4/5, diffuse 4; L.2 = (−1,0,0), cos 0: I = 4
    ("lambert-along-rays-two-lights.toml", {"N": (0, 0, 9), "L.1": (0, R(3, 5), R(4, 5)), "cos.1": R(4, 5),
                                            "L.2": (-1, 0, 0), "cos.2": 0, "diffuse.2": 0, "I": 4}),
    # grazing light: cos.1 = 0; point light at (1,1,1) from the centroid: d = 2√3/3, cos 1,
    # diffuse 3·(1/4)/(4/3) = 9/16; ambient 1/5: I = 61/80
    ("lambert-grazing-light.toml", {"cos.1": 0, "diffuse.1": 0, "d.2": 2 * s3 / 3, "cos.2": 1,
                                    "diffuse.2": R(9, 16), "I": R(61, 80)}),
    # AC = 2 AB: no normal; everything after it undefined
    ("lambert-collinear-face.toml", {"N": UND("collinear_face"), "n": UND(), "cos.1": UND(), "I": UND()}),
]


@pytest.mark.parametrize("name,expected", PROBLEM_FILES, ids=[f[0] for f in PROBLEM_FILES])
def test_problem_files(name, expected):
    sol = solve(load_problem(ROOT / "problems" / name))
    for part, want in expected.items():
        assert same(sol.value(part), want), (part, sol.value(part), want)


# --- known bugs and regressions ---------------------------------------------------------------------------------

def test_perpendicular_with_radicals_noted():
    sol = solve(make_problem({**SEED, "lights": [{"intensity": 9, "direction": ["sqrt(2)", "sqrt(3)",
                                                                                "-sqrt(2)-sqrt(3)"]}]}))
    assert sol.step("diffuse.1").note == "light_perpendicular"
    assert sol.value("cos.1") == 0 and sol.value("diffuse.1") == 0


def test_text_report_of_collinear_face(tmp_path):
    """Regression: the text report of a degenerate face used to crash (steps.py iterated an Undefined input)."""
    f = tmp_path / "lambert-collinear.toml"
    f.write_text('id = "c"\ntopic = "lambert"\ntitle = { vi = "c", en = "c" }\n[given]\n'
                 'points = { A = [0, 0, 0], B = [1, 1, 1], C = [2, 2, 2] }\nface = "ABC"\nkd = 1\n'
                 'lights = [ { intensity = 1, direction = [0, 0, 1] } ]\n', encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "solver", "solve", str(f), "--lang", "vi"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and "internal error" not in run.stderr, run.stderr
