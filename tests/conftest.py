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
