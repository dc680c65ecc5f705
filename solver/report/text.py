"""Worked solutions as terminal text, in Vietnamese or English (a renderer of the document)."""

from __future__ import annotations

from ..solve import Solution
from .build import build
from .render_text import TextRenderer


def render_text(solution: Solution, lang: str = "en", figure: str | None = None) -> str:
    """The worked solution as text; ``figure`` names a figure file written beside it."""
    return TextRenderer(figure).render(build(solution, lang))


__all__ = ["render_text"]
