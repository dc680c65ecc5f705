"""File names for people's files (a paper, a feedback sheet) made from untrusted student ids.

The name is the id reduced to ASCII letters, digits, ``-`` and ``_`` (Vietnamese letters lose
their marks: ``Nguyễn Văn Đức`` → ``Nguyen_Van_Duc``), at most 60 characters, never a name
Windows reserves (``CON``, ``NUL``, ``COM1`` …) nor one starting with a dot. When anything
was changed, a short digest of the id as written is appended, so two ids that reduce to the
same characters (``a/b`` and ``a\\b``) still get two files, and the same id always gets the
same name, in the exam and in the report.
"""

from __future__ import annotations

import hashlib
import re
import unicodedata

MAX_STEM = 60
_RESERVED = {"CON", "PRN", "AUX", "NUL", *(f"COM{i}" for i in range(10)), *(f"LPT{i}" for i in range(10))}
_UNSAFE = re.compile(r"[^A-Za-z0-9_-]+")


def _ascii(text: str) -> str:
    text = text.replace("đ", "d").replace("Đ", "D")
    decomposed = unicodedata.normalize("NFKD", text)
    return "".join(c for c in decomposed if not unicodedata.combining(c))


def sheet_name(student: str) -> str:
    """The file stem for ``student`` (no extension): safe on Linux, macOS and Windows."""
    stem = _UNSAFE.sub("_", _ascii(student)).strip("_")[:MAX_STEM] or "_"
    if stem.split(".")[0].upper() in _RESERVED:
        stem = f"_{stem}"
    if stem == student:
        return stem
    digest = hashlib.sha256(student.encode("utf-8", "surrogatepass")).hexdigest()[:8]
    return f"{stem}-{digest}"
