"""Variant files in the bundled problems' own style: compact TOML a person can read.

Top-level keys first (``id``, ``topic``, ``source``, ``title = { vi = …, en = … }``), then one
table per section (``[given]``, ``[conventions]``, ``[grading]`` …), one key per line, every
value inline: ``eye = [6, 7, 3]``, ``points = { A = [0, 0, 1], B = [3, 0, 1] }``. Strings and
keys are escaped by ``tomli_w`` itself (one ``key = value`` document per scalar), so quotes,
backslashes, newlines and control characters survive ``tomllib`` unchanged.

>>> print(dumps({"id": "x@1", "given": {"eye": [6, 7, 3], "points": {"A": [0, 0, 1]}}}), end="")
id = "x@1"
<BLANKLINE>
[given]
eye = [6, 7, 3]
points = { A = [0, 0, 1] }
"""

from __future__ import annotations

import re

import tomli_w

_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


def dumps(data: dict) -> str:
    """The document: scalars and inline tables at the top, then one ``[section]`` per table."""
    top = [f"{_key(k)} = {_value(v)}" for k, v in data.items() if not _is_section(k, v)]
    lines = list(top)
    for k, v in data.items():
        if _is_section(k, v):
            lines += ["", f"[{_key(k)}]"] + [f"{_key(kk)} = {_value(vv)}" for kk, vv in v.items()]
    return "\n".join(lines) + "\n"


def _is_section(key: str, value) -> bool:
    """A table of several keys becomes ``[key]``; the title stays inline (``title = { vi, en }``)."""
    return isinstance(value, dict) and key != "title"


def _key(key) -> str:
    key = str(key)
    return key if _BARE_KEY.fullmatch(key) else _scalar(key)   # fullmatch: "0\n" is not bare


def _value(value) -> str:
    if isinstance(value, dict):
        if not value:
            return "{}"
        return "{ " + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + " }"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    return _scalar(value)


def _scalar(value) -> str:
    """One scalar as ``tomli_w`` writes it (its own escaping of strings, its float format)."""
    text = tomli_w.dumps({"k": value})
    prefix = "k = "
    assert text.startswith(prefix) and text.endswith("\n") and text.count("\n") == 1, text
    return text[len(prefix):-1]
