"""Worked solutions as terminal text, in Vietnamese or English (a renderer of the document)."""

from __future__ import annotations

import re

from ..solve import Solution


def render_text(solution: Solution, lang: str = "en", figure: str | None = None) -> str:
    """The worked solution as text; ``figure`` names a figure file written beside it."""
    from .build import build           # the document's builder: not imported by ``grade``'s summary (on_terminal)
    from .render_text import TextRenderer
    return TextRenderer(figure).render(build(solution, lang))


# Printed as they are, control characters (ESC, BEL, C1) from a problem file or a class file run
# as terminal commands (clear the screen, retitle the window) and bidirectional overrides reverse
# the text after them.
_TERMINAL_UNSAFE = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")


def on_terminal(text: str) -> str:
    """Text for a terminal: such characters shown escaped (``\\x1b``, ``\\u202e``); lines and tabs kept."""
    return _TERMINAL_UNSAFE.sub(lambda m: m[0].encode("unicode_escape").decode("ascii"), text)


__all__ = ["on_terminal", "render_text"]
