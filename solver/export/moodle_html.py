"""The worked solution as HTML for Moodle: formulas as ``\\( … \\)`` LaTeX, which Moodle's
default MathJax filter typesets (Moodle's HTML cleaning does not reliably keep MathML).

One method per document node, as every renderer (:mod:`solver.report.document`). Every text
from a problem file is HTML-escaped; a ``{`` that could open a Cloze blank (``{1:NUMERICAL:…}``)
or be read as one's place (``{#1}``) is written ``&#123;``; a text holding a MathJax delimiter
(``\\(``, ``$$``) is shown as written (:func:`no_tex`).
"""

from __future__ import annotations

import html
import re

from ..report.document import Document, Math, Para, Section, StepBlock
from ..report.mathtext import to_latex
from ..report.render_html import HtmlRenderer, esc, prose


_BLANK_START = re.compile(r"\{(?=[0-9]*:|#)")


def no_blanks(markup: str) -> str:
    """HTML in which no ``{`` opens a Cloze blank or names a blank's place: Moodle reads ``{`` +
    digits + ``:`` as the start of one, and ``{#1}`` in the stored text as the place of blank 1,
    so that ``{`` is written ``&#123;`` (the browser still shows ``{``)."""
    return _BLANK_START.sub("&#123;", markup)


def no_tex(markup: str) -> str:
    """Text (HTML) shown as written where MathJax typesets: Moodle's filter looks for ``\\(``,
    ``\\[`` and ``$$`` in the HTML (numeric entities hide them from it), MathJax for the same
    signs in the page's text (a ``tex2jax_ignore`` element is skipped)."""
    if "\\" not in markup and "$" not in markup:
        return markup
    return ('<span class="tex2jax_ignore">' + markup.replace("\\", "&#92;").replace("$", "&#36;")
            + "</span>")


def text_html(text: str) -> str:
    """Prose (lecture symbols as N<sub>A</sub>) for the question: no blank, no formula."""
    return no_tex(no_blanks(prose(text)))


def plain_html(text: str) -> str:
    """A name or a sentence, escaped, for the question: no blank, no formula."""
    return no_tex(no_blanks(esc(text)))


# What MathJax 2 (Moodle 4.5's) prints literally, and what it typesets instead: a text-mode
# command inside \text{} is not TeX it knows. "^" in the lecture's text is a power (R·V)^s.
_MATHJAX = [(re.compile(r"\\text\{\\textasciicircum\}\s*(\{[^{}]*\}|\\?[A-Za-z0-9.]+)"), r"{}^{\1}"),
            (re.compile(r"\\text\{\\textasciicircum\}"), r"{}^{\\wedge}"),
            (re.compile(r"\\text\{\\textbackslash\}"), r"\\backslash "),
            (re.compile(r"\\text\{\\textquotedbl\}"), r'\\text{"}'),
            (re.compile(r"\\text\{\\textasciitilde\}"), r"\\sim "),
            # z̄ (a combining macron, which MathJax sets beside the letter): \bar{z}
            (re.compile("([A-Za-z])\\s*(?:\\{\u0304\\}|\u0304)"), r"\\bar{\1}")]


def mathjax_tex(tex: str) -> str:
    """LaTeX made for lualatex as MathJax 2 typesets it. ``\\allowbreak`` (a line-break hint
    for LaTeX pages) is left out: MathJax 2 does not know it."""
    tex = tex.replace(r"\allowbreak ", "").replace(r"\allowbreak", "")
    for pattern, replacement in _MATHJAX:
        tex = pattern.sub(replacement, tex)
    return tex


def latex(text: str) -> str:
    """Unicode math text as an inline MathJax formula, escaped for HTML."""
    return no_blanks(r"\(" + html.escape(mathjax_tex(to_latex(text)), quote=False) + r"\)")


class MoodleHtmlRenderer(HtmlRenderer):
    def _render_Text(self, t) -> str:
        return text_html(t.text)

    def _render_Verbatim(self, v) -> str:
        return no_tex(no_blanks(super()._render_Verbatim(v)))

    def _render_Math(self, m: Math) -> str:
        return latex(m.text)

    def _render_Para(self, p: Para) -> str:
        return f"<p>{self.inline(p.parts)}</p>"

    def _render_StepBlock(self, s: StepBlock) -> str:
        lines = "".join(f"<div>{self.render(x)}</div>" for x in s.lines)     # a Math formula or a sentence (Text)
        given = f" <em>({plain_html(self.labels['substituted'])})</em>" if s.given else ""
        note = f"<p><em>{text_html(s.note)}</em></p>" if s.note else ""
        return f"<li><p><strong>{text_html(s.title)}</strong>{given}</p>{lines}{note}</li>"

    def _render_Section(self, s: Section) -> str:
        out, items = [f"<h4>{plain_html(s.title)}</h4>"], []

        def flush():   # consecutive steps are one numbered list, numbering across sections
            if items:
                out.append(f'<ol start="{self._n - len(items) + 1}">{"".join(items)}</ol>')
                items.clear()
        for b in s.blocks:
            if isinstance(b, StepBlock):
                self._n += 1
                items.append(self.render(b))
            else:
                flush()
                out.append(self.render(b))
        flush()
        return "".join(out)

    def _render_Figure(self, f) -> str:
        return ""          # figures are SVG; a question bank carries text and formulas only

    def _render_Table(self, t) -> str:
        body = super()._render_Table(t)
        return body.replace("<table>", '<table class="generaltable">', 1)

    def _render_Document(self, d: Document) -> str:
        """The solution only (the statement is the question text): conventions, steps,
        warnings, answers."""
        self.labels, self._n = d.labels, 0
        t = d.labels
        out = [f"<h4>{plain_html(t['conventions'])}</h4>",
               "<ul>" + "".join(f"<li>{text_html(c)}</li>" for c in d.conventions) + "</ul>"]
        out += [self.render(s) for s in d.sections]
        if d.warnings:
            out.append(f"<h4>{plain_html(t['warnings'])}</h4>" + "<ul>"
                       + "".join(f"<li>{text_html(x)}</li>" for x in d.warnings) + "</ul>")
        out.append(f"<h4>{plain_html(t['answers'])}</h4>" + "".join(self.render(b) for b in d.answers))
        return "".join(out)


def blocks_html(blocks) -> str:
    """Statement paragraphs (from :func:`solver.report.layout.statement`) as HTML."""
    r = MoodleHtmlRenderer()
    return "".join(r.render(b) for b in blocks)


def solution_html(doc: Document) -> str:
    return MoodleHtmlRenderer().render(doc)
