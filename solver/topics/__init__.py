"""One module per topic of the course, each with the same small interface:

- ``read_given(fields) -> dict``: validate the problem file's ``[given]`` table;
- ``parts(problem) -> list[str]``: the answer parts this problem has;
- ``solve_parts(problem, d, parts)``: compute those parts (and only what they need)
  as named steps of the derivation ``d``.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from ..problem import TOPICS


def topic_module(name: str) -> ModuleType:
    if name not in TOPICS:
        raise KeyError(name)
    return importlib.import_module(f"{__name__}.{name}")
