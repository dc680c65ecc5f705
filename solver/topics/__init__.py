"""One module per topic of the course, each with the same small interface:

- ``read_given(fields) -> dict``: validate the problem file's ``[given]`` table;
- ``parts(problem) -> list[str]``: the answer parts this problem has;
- ``solve_parts(problem, d, parts)``: compute those parts (and only what they need)
  as named steps of the derivation ``d``;
- optionally ``part_path(problem, part) -> tuple[str, ...]``: the levels of a part's name
  (``faces.x=1.5.N`` → ``("faces", "x=1.5", "N")``) where a name of the problem may hold a
  dot; without it a part's levels are its dot-separated words;
- optionally ``require(problem, asked, fail)``: refuse (``fail(field, reason)``) a problem
  missing an input that one of the asked parts depends on, when ``read_given`` left it
  optional because other parts do without it.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from ..problem import TOPICS


def topic_module(name: str) -> ModuleType:
    if name not in TOPICS:
        raise KeyError(name)
    return importlib.import_module(f"{__name__}.{name}")


def part_path(problem, part: str) -> tuple[str, ...]:
    """The levels of ``part``'s name, as the JSON answers nest it."""
    module = topic_module(problem.topic)
    if hasattr(module, "part_path"):
        return module.part_path(problem, part)
    return tuple(part.split("."))
