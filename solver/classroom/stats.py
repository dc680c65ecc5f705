"""Statistics of a graded class, as Moodle's quiz statistics report defines them.

Pure functions on a score matrix: one row per student, one column per *item*; an item is
(exercise, part), the exercise being the problem id without ``@SEED``, so every student's own
variant of a problem counts as one exercise.

Decisions (also in the README):

* **Standard deviations are sample SDs** (divide by n − 1), as Moodle's are; so is every
  variance in Cronbach's α (the ratio is the same with n). One student has no SD.
* **A student with no row for an item scores 0 for it** (an unanswered question), and the
  statistics are over every student of the class (``n`` is the number of students).
* **A duplicated row counts once: the first** in the class file (the matrix keeps the first
  score given for a student and an item; later ones are ignored, :func:`score_matrix`).
* Rows naming an unknown problem or part, or a broken problem file, are no item; the report
  counts them apart (``solver.classroom.report``).
* **Discrimination index**: Pearson's correlation of the item's score with the rest of the
  test (total − item), a number in [−1, 1]; **facility**: the item's mean / its maximum.
* **Cronbach's α** = k/(k − 1) · (1 − Σ var(item) / var(total)).
* A value that does not exist is an :class:`Undefined` with its reason, never NaN: an SD of one
  student, a discrimination where the item or the rest of the test is the same for everyone,
  an α of fewer than two items or two students, or of totals that do not vary.
* **Flags** (parts to review): facility < 0.3, or discrimination < 0.2. An undefined
  discrimination flags nothing by itself (nothing to judge: every student scored the same
  there, or the rest of the test did); its reason is shown instead.

>>> m = score_matrix([("A", "q1", 1, 1), ("A", "q2", 0, 1), ("B", "q1", 0, 1), ("B", "q2", 0, 1)])
>>> describe(m.totals()).mean, item_stats(m, 1).discrimination
(0.5, Undefined(reason='constant_item'))
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable

import numpy as np

LOW_FACILITY = 0.3
LOW_DISCRIMINATION = 0.2


@dataclass(frozen=True)
class Undefined:
    """A statistic that does not exist here, and why (a code the report words in vi and en):
    ``no_students``, ``one_student``, ``constant_item``, ``constant_rest``, ``one_item``,
    ``constant_total``, ``no_points``."""
    reason: str



@dataclass(frozen=True)
class ScoreMatrix:
    students: tuple          # in the order of their first row
    items: tuple             # (exercise, part), in the order given or of their first row
    scores: np.ndarray       # float, shape (students, items); 0 where a student has no row
    max_scores: tuple        # per item

    def totals(self) -> np.ndarray:
        return self.scores.sum(axis=1) if self.scores.size else np.zeros(len(self.students))


def score_matrix(entries: Iterable[tuple], items: Iterable | None = None) -> ScoreMatrix:
    """The matrix of ``(student, item, score, max_score)`` entries: the first entry of a
    student for an item counts, a missing one scores 0; an item's maximum is the largest
    ``max_score`` given for it. ``items`` fixes the columns' order (others follow)."""
    first: dict[tuple, float] = {}
    students: dict[str, int] = {}
    order: dict = {item: None for item in (items or ())}
    max_scores: dict = {}
    for student, item, score, max_score in entries:
        students.setdefault(student, len(students))
        order.setdefault(item, None)
        max_scores[item] = max(max_scores.get(item, 0.0), float(max_score))
        first.setdefault((student, item), float(score))
    columns = {item: j for j, item in enumerate(order)}
    scores = np.zeros((len(students), len(columns)))
    for (student, item), score in first.items():
        scores[students[student], columns[item]] = score
    return ScoreMatrix(tuple(students), tuple(columns), scores, tuple(max_scores.get(i, 0.0) for i in columns))


@dataclass(frozen=True)
class Description:
    n: int
    mean: "float | Undefined"
    median: "float | Undefined"
    sd: "float | Undefined"


def describe(values) -> Description:
    """n, mean, median and sample SD of a list of numbers (the students' totals)."""
    x = np.asarray(values, dtype=float)
    n = len(x)
    if n == 0:
        none = Undefined("no_students")
        return Description(0, none, none, none)
    return Description(n, _mean(x), float(np.median(x)), sample_sd(x))


def _mean(x: np.ndarray) -> float:
    return math.fsum(x) / len(x)


def sample_sd(values) -> "float | Undefined":
    """The SD with n − 1 (Moodle's); one student (or none) has none."""
    var = sample_variance(values)
    return var if isinstance(var, Undefined) else math.sqrt(var)


def sample_variance(values) -> "float | Undefined":
    x = np.asarray(values, dtype=float)
    if len(x) < 2:
        return Undefined("one_student" if len(x) == 1 else "no_students")
    deviations = x - _mean(x)
    return math.fsum(deviations * deviations) / (len(x) - 1)


def pearson(x, y, constant_x: str = "constant_item", constant_y: str = "constant_rest") -> "float | Undefined":
    """Pearson's correlation, in [−1, 1]; undefined when either side does not vary (a
    constant column is told exactly, not by a rounding of its variance to 0)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if len(x) < 2:
        return Undefined("one_student" if len(x) == 1 else "no_students")
    if np.all(x == x[0]):
        return Undefined(constant_x)
    if np.all(y == y[0]):
        return Undefined(constant_y)
    dx, dy = x - _mean(x), y - _mean(y)
    sxx, syy = math.fsum(dx * dx), math.fsum(dy * dy)
    if sxx == 0.0 or syy == 0.0:        # varies only below rounding: as good as constant
        return Undefined(constant_x if sxx == 0.0 else constant_y)
    r = math.fsum(dx * dy) / math.sqrt(sxx * syy)
    return min(1.0, max(-1.0, r))       # rounding may step past ±1


@dataclass(frozen=True)
class ItemStats:
    n: int
    mean: "float | Undefined"
    max_score: float
    facility: "float | Undefined"
    sd: "float | Undefined"
    discrimination: "float | Undefined"

    def flags(self) -> tuple:
        """Why the item should be reviewed: ``low_facility``, ``low_discrimination``."""
        out = []
        if isinstance(self.facility, float) and self.facility < LOW_FACILITY:
            out.append("low_facility")
        if isinstance(self.discrimination, float) and self.discrimination < LOW_DISCRIMINATION:
            out.append("low_discrimination")
        return tuple(out)


def item_stats(m: ScoreMatrix, j: int) -> ItemStats:
    """Mean, facility, SD and discrimination of item ``j``."""
    column = m.scores[:, j]
    n = len(column)
    if n == 0:
        none = Undefined("no_students")
        return ItemStats(0, none, m.max_scores[j], none, none, none)
    mean = _mean(column)
    facility = mean / m.max_scores[j] if m.max_scores[j] > 0 else Undefined("no_points")
    rest = m.totals() - column
    return ItemStats(n, mean, m.max_scores[j], facility, sample_sd(column), pearson(column, rest))


def cronbach_alpha(m: ScoreMatrix) -> "float | Undefined":
    """k/(k − 1) · (1 − Σ var(item) / var(total)), at most 1."""
    n, k = m.scores.shape if m.scores.ndim == 2 else (0, 0)
    if n < 2:
        return Undefined("one_student" if n == 1 else "no_students")
    if k < 2:
        return Undefined("one_item")
    total_var = sample_variance(m.totals())
    if total_var == 0.0 or np.all(m.totals() == m.totals()[0]):
        return Undefined("constant_total")
    item_var = math.fsum(sample_variance(m.scores[:, j]) for j in range(k))
    alpha = k / (k - 1) * (1.0 - item_var / total_var)
    return min(1.0, alpha)     # var(total) ≤ k Σ var(item) (Cauchy–Schwarz): only rounding passes 1
