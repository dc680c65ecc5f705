"""The study's own arithmetic (python -m bench): error measures, number formatting, the
incremental-depth and shading references, the grade benchmark's runs, self-contained HTML.
Expected values are worked out by hand."""

import csv
import math
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

pytest.importorskip("matplotlib")

from bench import report  # noqa: E402
from bench.study import incremental, shading, topics  # noqa: E402


@pytest.mark.parametrize("x, lang, text", [
    (2.10355, "en", "2.1"), (2.10355, "vi", "2,1"), (0.0001234, "en", "1.23×10⁻⁴"),
    (-2.5e-16, "vi", "−2,5×10⁻¹⁶"), (1e-7, "en", "10⁻⁷"), (12345, "vi", "12 345"), (12345, "en", "12,345"),
    (0.0, "en", "0"), (1234.5, "en", "1234"),
])
def test_numbers_for_a_reader(x, lang, text):
    assert report.num(x, lang) == text


def test_relative_error_caps_and_floors():
    assert topics.rel_err(0.5, sp.Rational(1, 2)) == 0.0
    assert topics.rel_err(1e-17, sp.Integer(0)) == 1.0                   # nonzero for an exact zero
    assert topics.rel_err(1e-17, sp.Integer(0), floor=1.0) == 1e-17      # the bounded path's guarantee
    assert topics.rel_err(-1.0, sp.Integer(1)) == 1.0                    # capped
    assert math.isclose(topics.rel_err((3.0, 4.0 + 5e-9), (3, 4)), 1e-9, rel_tol=1e-6)   # against |(3, 4)| = 5


def test_sign_flips_count_components_of_the_wrong_sign():
    tiny = -sp.Integer(1) / 10 ** 20
    assert topics.sign_flips((1e-17, -1.0), (tiny, sp.Integer(-1))) == 1
    assert topics.sign_flips(0.0, sp.Integer(0)) == 0
    assert topics.sign_flips(1e-30, sp.Integer(0)) == 1


def test_clamp_verdict_from_the_intensity():
    assert topics._clamp(0.0) == "clamped" and topics._clamp(sp.Integer(0)) == "clamped"
    assert topics._clamp(0.3) == "lit" and topics._clamp(float("nan")) == "undefined"


def test_incremental_depth_is_exact_with_a_binary_step():
    # z = −(x − 8)/4: A/C = 1/4 is exact in binary, every increment is exact in float32 too
    k = np.array([0.25, 0.0, 1, 0, 4, -8], dtype=np.float32)
    xs, ys = np.arange(1000, dtype=np.float32), np.arange(3, dtype=np.float32)
    for mode in (0, 1, 2):
        assert incremental._errors(k, xs, ys, mode) == (0.0, 0.0)


def test_incremental_depth_error_grows_with_a_non_binary_step():
    # A/C = 1/3 rounds: after 10⁴ float32 steps of about 0.33 the error is far above one rounding of z
    k = np.array([np.float32(1) / np.float32(3), 0.0, 1, 0, 3, -30000], dtype=np.float32)
    worst, _ = incremental._errors(k, np.arange(10_000, dtype=np.float32), np.arange(1, dtype=np.float32), 1)
    assert worst > 1e-3 * 10_000 / 3 * 2 ** -24 * 100


def test_shading_reference_at_a_pixel_by_hand():
    # a 2 × 2 image sees [−1.2, 1.2]²: pixel centres at ±0.6; the top-right one is (0.6, 0.6)
    ref, inside = shading.reference(2, 2)
    assert inside.all()
    expected = (0.6 + 0.6 + 2 * math.sqrt(1 - 0.72)) / math.sqrt(6)    # n·L, L = (1, 1, 2)/√6
    assert math.isclose(ref[0, 1], expected, rel_tol=1e-12)
    # bottom-left (−0.6, −0.6): n·L = (−1.2 + 2·√0.28)/√6 ≈ −0.058 < 0, clamped to 0
    assert ref[1, 0] == 0.0


def test_grade_benchmark_times_both_paths_on_the_same_rows(tmp_path):
    """The benchmark's runs on six rows graded by hand (lambert-abc's I = (7 + √2)/4 ≈ 2.103553):
    every run's verdicts are these, and its graded.csv the baseline's bytes (else it raises)."""
    sys.path.insert(0, str(ROOT / "bench"))
    import grade_speed
    src = tmp_path / "rows.csv"
    with src.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "problem", "part", "answer"])
        for i, a in enumerate(["2,1036", "(7+sqrt(2))/4", "2,102", "2,2", "abc", ""]):
            w.writerow([f"S{i}", "lambert-abc", "I", a])
    r = grade_speed.measure("six", src, str(ROOT / "problems"), tmp_path, repeat=1)
    # 2,102 is 7.4e-4 relative from 2.10355: inside the default 1e-3; 2,2 is 4.6 % away; abc is no
    # number; the last is empty
    assert r["cells"] == 6
    assert r["verdicts"] == {"correct": 3, "incorrect": 1, "invalid": 1, "missing": 1}
    assert set(r["runs"]) == {f"{k}{s}" for k in ("baseline", "jobs1", "jobs2") for s in ("", "_report")}
    assert all(v["ms_per_cell"] > 0 and v["cpu_ms_per_cell"] > 0 for v in r["runs"].values())


def test_html_is_self_contained():
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots()
    ax.plot([1, 2], [3, 4])
    doc = report.Document("t", "en", [report.Section("s", ["a < b", report.Table(["x"], [["1"]]),
                                                           report.Figure(report.svg_of(fig), "c")])])
    html = report.to_html(doc)
    assert "<svg" in html and "a &lt; b" in html
    links = [m for m in __import__("re").findall(r"(?:href|src)=\"([^\"]+)\"", html) if not m.startswith("#")]
    assert links == []
    assert "<script" not in html and "<link" not in html
