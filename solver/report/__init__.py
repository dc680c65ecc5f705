"""Printing at the edge: wording (vi/en), number formats, text/JSON (and later HTML/LaTeX)."""
