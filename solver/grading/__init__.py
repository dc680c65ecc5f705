"""Grading students' answers against the solver (safe parsing, tolerant and exact
comparison, partial credit, error carried forward, misconception feedback, batches)."""

from .grade import GradeResult, Grader, GradingConfig, VERDICTS

__all__ = ["GradeResult", "Grader", "GradingConfig", "VERDICTS"]
