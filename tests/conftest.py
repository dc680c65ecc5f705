"""Lets the test modules import their shared helpers (tests/support.py), and chooses how
Hypothesis searches.

Under ``CI`` (any non-empty value) property tests are derandomized: the same examples on every
run, no example database, so a good submission is never refused by a lucky draw. Elsewhere the
default profile searches afresh each run; whatever it finds is kept in the test as an
``@example`` (the failure prints the blob that reproduces it)."""

import os
import sys
from pathlib import Path

from hypothesis import settings

sys.path.insert(0, str(Path(__file__).resolve().parent))

settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.register_profile("dev", print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "dev")


# --- a test that sees a crash ---------------------------------------------------------------
# The grader turns an exception into the verdict `error` (one bad row never stops a class), so a
# test that accepts any verdict would pass on a grader broken everywhere. Any GradeResult with
# verdict `error` made during a test fails it, unless the test is marked @pytest.mark.allow_error.

import pytest  # noqa: E402


@pytest.fixture(autouse=True)
def _no_error_verdicts(request, monkeypatch):
    from solver.grading.grade import GradeResult
    seen: list = []
    made = GradeResult.__init__

    def init(self, *args, **kwargs):
        made(self, *args, **kwargs)
        if self.verdict == "error":
            seen.append(self)
    monkeypatch.setattr(GradeResult, "__init__", init)
    yield
    if seen and request.node.get_closest_marker("allow_error") is None:
        shown = "; ".join(f"{r.part}: {r.feedback}" for r in seen[:3])
        pytest.fail(f"{len(seen)} answer(s) graded `error` (mark the test allow_error if it expects it): {shown}",
                    pytrace=False)
