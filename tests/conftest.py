"""Lets the test modules import their shared helpers (tests/support.py)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
