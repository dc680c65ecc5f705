"""What the class report and the feedback sheets read: one graded row of a class file."""

from __future__ import annotations

from dataclasses import dataclass

from ..grading.grade import GradeResult
from ..grading.variants import split_variant_id


@dataclass(frozen=True)
class GradedRow:
    student: str        # as written in the class file (untrusted text)
    problem: str        # as written: an id, or ID@SEED for a student's own variant
    part: str
    answer: str         # as written (untrusted text)
    result: GradeResult

    @property
    def exercise(self) -> str:
        """The problem the row belongs to in the statistics: variants of one problem count as
        one exercise (every student answers their own ``ID@SEED`` of the same ``ID``)."""
        split = split_variant_id(self.problem)
        return split[0] if split else self.problem
