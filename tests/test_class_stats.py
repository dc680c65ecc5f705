"""The class statistics (solver/classroom/stats.py): a small class worked out by hand, a
generated class of 500 against numpy, and random small matrices (hypothesis)."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.classroom.stats import (ScoreMatrix, Undefined, cronbach_alpha, describe, item_stats, pearson,
                                    sample_sd, score_matrix)

# The small class: 5 students, 3 parts; a and b out of 1, c out of 2 and the same for everyone.
#            a    b    c    total
#   S1       1    1    0.5  2.5
#   S2       1    1    0.5  2.5     (a tie with S1)
#   S3       1    0.5  0.5  2
#   S4       0    1    0.5  1.5
#   S5       0    0    0.5  0.5
HAND = [("S1", 1, 1, 0.5), ("S2", 1, 1, 0.5), ("S3", 1, 0.5, 0.5), ("S4", 0, 1, 0.5), ("S5", 0, 0, 0.5)]
MAX = {"a": 1, "b": 1, "c": 2}


def _hand_matrix() -> ScoreMatrix:
    entries = [(s, item, score, MAX[item]) for s, *scores in HAND for item, score in zip("abc", scores)]
    return score_matrix(entries)


def test_totals_mean_median_sd_by_hand():
    d = describe(_hand_matrix().totals())
    assert d.n == 5
    # mean = (2.5 + 2.5 + 2 + 1.5 + 0.5)/5 = 9/5
    assert d.mean == pytest.approx(1.8, abs=1e-9)
    # sorted 0.5, 1.5, 2, 2.5, 2.5: the middle one
    assert d.median == pytest.approx(2.0, abs=1e-9)
    # deviations 0.7, 0.7, 0.2, −0.3, −1.3; squares 0.49 + 0.49 + 0.04 + 0.09 + 1.69 = 2.8; /(5 − 1) = 0.7
    assert d.sd == pytest.approx(math.sqrt(0.7), abs=1e-9)


def test_item_a_by_hand():
    a = item_stats(_hand_matrix(), 0)
    # scores 1, 1, 1, 0, 0: mean 0.6 = facility (max 1); deviations 0.4 ×3, −0.6 ×2: 0.48 + 0.72 = 1.2, /4 = 0.3
    assert (a.n, a.max_score) == (5, 1.0)
    assert a.mean == pytest.approx(0.6, abs=1e-9) and a.facility == pytest.approx(0.6, abs=1e-9)
    assert a.sd == pytest.approx(math.sqrt(0.3), abs=1e-9)
    # rest = total − a = 1.5, 1.5, 1, 1.5, 0.5: mean 1.2, deviations 0.3, 0.3, −0.2, 0.3, −0.7 (squares 0.8)
    # Σ products with a's deviations: 0.12 + 0.12 − 0.08 − 0.18 + 0.42 = 0.4; r = 0.4/√(1.2 · 0.8) = 1/√6
    assert a.discrimination == pytest.approx(1 / math.sqrt(6), abs=1e-9)
    assert a.flags() == ()


def test_item_b_by_hand():
    b = item_stats(_hand_matrix(), 1)
    # scores 1, 1, 0.5, 1, 0: mean 3.5/5 = 0.7; deviations 0.3, 0.3, −0.2, 0.3, −0.7: 0.8/4 = 0.2
    assert b.mean == pytest.approx(0.7, abs=1e-9) and b.facility == pytest.approx(0.7, abs=1e-9)
    assert b.sd == pytest.approx(math.sqrt(0.2), abs=1e-9)
    # rest = a + c = 1.5, 1.5, 1.5, 0.5, 0.5: deviations 0.4 ×3, −0.6 ×2 (squares 1.2);
    # Σ products: 0.12 + 0.12 − 0.08 − 0.18 + 0.42 = 0.4; r = 0.4/√(0.8 · 1.2) = 1/√6 (c is constant,
    # so rest of a is b + 0.5 and rest of b is a + 0.5: both are corr(a, b))
    assert b.discrimination == pytest.approx(1 / math.sqrt(6), abs=1e-9)


def test_the_constant_item_has_no_discrimination_and_says_why():
    c = item_stats(_hand_matrix(), 2)
    # 0.5 of 2 for everyone: mean 0.5, facility 0.25 (< 0.3: flagged), SD 0
    assert c.mean == pytest.approx(0.5, abs=1e-9) and c.facility == pytest.approx(0.25, abs=1e-9)
    assert c.sd == 0.0
    assert c.discrimination == Undefined("constant_item")
    assert c.flags() == ("low_facility",)


def test_cronbach_alpha_by_hand():
    # k = 3; Σ var(item) = 0.3 + 0.2 + 0 = 0.5; var(total) = 0.7; α = 3/2 · (1 − 0.5/0.7) = 3/2 · 2/7 = 3/7
    assert cronbach_alpha(_hand_matrix()) == pytest.approx(3 / 7, abs=1e-9)


def test_a_missing_row_scores_zero_and_a_duplicate_counts_once():
    m = score_matrix([("A", "q1", 1, 1), ("A", "q1", 0, 1), ("B", "q2", 1, 2)])
    # A's second q1 row is a duplicate: the first (1) counts; A has no q2 (0), B no q1 (0)
    assert m.students == ("A", "B") and m.items == ("q1", "q2")
    assert m.scores.tolist() == [[1.0, 0.0], [0.0, 1.0]]
    assert m.max_scores == (1.0, 2.0)


def test_low_discrimination_is_flagged():
    # q1: 1, 0, 1, 0; rest (q2): 0, 1, 0, 1: r = −1 (< 0.2)
    m = score_matrix([(s, q, v, 1) for s, v1, v2 in (("A", 1, 0), ("B", 0, 1), ("C", 1, 0), ("D", 0, 1))
                      for q, v in (("q1", v1), ("q2", v2))])
    q1 = item_stats(m, 0)
    assert q1.discrimination == pytest.approx(-1.0, abs=1e-12)
    assert q1.flags() == ("low_discrimination",)
    # totals are 1 for everyone: α is undefined, said so
    assert cronbach_alpha(m) == Undefined("constant_total")


@pytest.mark.parametrize("entries, reason", [
    ([("A", "q1", 1, 1), ("A", "q2", 0, 1)], "one_student"),
    ([("A", "q1", 1, 1), ("B", "q1", 0, 1)], "one_item"),
])
def test_alpha_undefined_cases(entries, reason):
    assert cronbach_alpha(score_matrix(entries)) == Undefined(reason)


def test_one_student_and_no_students():
    assert sample_sd([3.0]) == Undefined("one_student")
    d = describe([])
    assert d.n == 0 and d.mean == Undefined("no_students") and d.sd == Undefined("no_students")
    one = item_stats(score_matrix([("A", "q1", 1, 1)]), 0)
    assert one.sd == Undefined("one_student") and one.discrimination == Undefined("one_student")
    assert pearson([1, 2], [5, 5]) == Undefined("constant_rest")


def test_a_generated_class_of_500_against_numpy():
    rng = np.random.default_rng(11)
    ability = rng.normal(size=500)
    maxima = np.array([1, 1, 2, 1, 3, 1, 1, 2, 1, 1], dtype=float)
    # a score that grows with ability, in steps of 0.5 up to the item's maximum
    raw = ability[:, None] + rng.normal(size=(500, 10)) + np.linspace(-1, 1, 10)
    scores = np.clip(np.round((raw + 1.5) * maxima), 0, 2 * maxima) / 2
    entries = [(f"S{i}", f"q{j}", scores[i, j], maxima[j]) for i in range(500) for j in range(10)]
    m = score_matrix(entries)
    totals = scores.sum(axis=1)
    d = describe(m.totals())
    assert d.mean == pytest.approx(totals.mean(), abs=1e-9)
    assert d.median == pytest.approx(np.median(totals), abs=1e-9)
    assert d.sd == pytest.approx(np.std(totals, ddof=1), abs=1e-9)
    for j in range(10):
        s = item_stats(m, j)
        assert s.facility == pytest.approx(scores[:, j].mean() / maxima[j], abs=1e-9)
        assert s.sd == pytest.approx(np.std(scores[:, j], ddof=1), abs=1e-9)
        assert s.discrimination == pytest.approx(np.corrcoef(scores[:, j], totals - scores[:, j])[0, 1], abs=1e-9)
    alpha = 10 / 9 * (1 - np.var(scores, axis=0, ddof=1).sum() / np.var(totals, ddof=1))
    assert cronbach_alpha(m) == pytest.approx(alpha, abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.lists(st.sampled_from([0.0, 0.5, 1.0, 0.8, 2.0, 1e-9, 3.0]), min_size=1, max_size=5),
                min_size=1, max_size=8).filter(lambda rows: len({len(r) for r in rows}) == 1))
def test_random_small_matrices_give_numbers_in_range_or_a_reason(rows):
    entries = [(f"S{i}", f"q{j}", v, 3.0) for i, r in enumerate(rows) for j, v in enumerate(r)]
    m = score_matrix(entries)
    d = describe(m.totals())
    for value in (d.mean, d.median, d.sd):
        assert isinstance(value, Undefined) or math.isfinite(value)
    for j in range(len(m.items)):
        s = item_stats(m, j)
        for value in (s.mean, s.facility, s.sd):
            assert isinstance(value, Undefined) or math.isfinite(value)
        r = s.discrimination
        assert isinstance(r, Undefined) or -1.0 <= r <= 1.0
    alpha = cronbach_alpha(m)
    assert isinstance(alpha, Undefined) or (math.isfinite(alpha) and alpha <= 1.0)


def test_a_negative_discrimination_says_the_weaker_students_did_better():
    # q1: 1, 0, 1, 0 against the rest 0, 1, 0, 1: r = −1, the students who lost the rest got q1;
    # and a part at r = 0,1 (between 0 and 0,2) is still "alike"
    from solver.classroom.report import _flag_text
    m = score_matrix([(s, q, v, 1) for s, v1, v2 in (("A", 1, 0), ("B", 0, 1), ("C", 1, 0), ("D", 0, 1))
                      for q, v in (("q1", v1), ("q2", v2))])
    q1 = item_stats(m, 0)
    vi, en = _flag_text(q1, "low_discrimination", "vi"), _flag_text(q1, "low_discrimination", "en")
    assert vi.startswith("độ phân biệt −1") and "sinh viên yếu làm câu này tốt hơn sinh viên giỏi" in vi
    assert "weaker students did better" in en and "alike" not in en
    weak = dataclasses.replace(q1, discrimination=0.1)
    assert "như nhau" in _flag_text(weak, "low_discrimination", "vi")
