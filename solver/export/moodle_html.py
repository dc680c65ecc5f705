"""The worked solution as HTML for Moodle: formulas as ``\\( … \\)`` LaTeX, which Moodle's
default MathJax filter typesets (Moodle's HTML cleaning does not reliably keep MathML).

One method per document node, as every renderer (:mod:`solver.report.document`). Every text
from a problem file is HTML-escaped, and every ``{`` is written as ``&#123;`` so that no text,
title or formula can be read by Moodle's Cloze parser as an answer blank (``{1:NUMERICAL:…}``).
"""

from __future__ import annotations

import html
import re

from ..report.document import Document, Math, Para, Section, StepBlock
from ..report.mathtext import to_latex
from ..report.render_html import HtmlRenderer, esc, prose


_BLANK_START = re.compile(r"\{(?=[0-9]*:)")


def no_blanks(markup: str) -> str:
    """HTML in which no ``{`` opens a Cloze blank: Moodle reads ``{`` + digits + ``:`` as the
    start of one, so that ``{`` is written ``&#123;`` (the browser still shows ``{``)."""
    return _BLANK_START.sub("&#123;", markup)


def latex(text: str) -> str:
    """Unicode math text as an inline MathJax formula, escaped for HTML. ``\\allowbreak`` (a
    line-break hint for LaTeX pages) is left out: MathJax 2, which Moodle 4 ships, does not know it."""
    tex = to_latex(text).replace(r"\allowbreak ", "").replace(r"\allowbreak", "")
    return no_blanks(r"\(" + html.escape(tex, quote=False) + r"\)")


class MoodleHtmlRenderer(HtmlRenderer):
    def _render_Text(self, t) -> str:
        return no_blanks(prose(t.text))

    def _render_Math(self, m: Math) -> str:
        return latex(m.text)

    def _render_Para(self, p: Para) -> str:
        return f"<p>{self.inline(p.parts)}</p>"

    def _render_StepBlock(self, s: StepBlock) -> str:
        lines = "".join(f"<div>{self.render(x)}</div>" for x in s.lines)     # a Math formula or a sentence (Text)
        given = f" <em>({no_blanks(esc(self.labels['substituted']))})</em>" if s.given else ""
        note = f"<p><em>{no_blanks(prose(s.note))}</em></p>" if s.note else ""
        return f"<li><p><strong>{no_blanks(prose(s.title))}</strong>{given}</p>{lines}{note}</li>"

    def _render_Section(self, s: Section) -> str:
        out, items = [no_blanks(f"<h4>{esc(s.title)}</h4>")], []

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
        out = [no_blanks(f"<h4>{esc(t['conventions'])}</h4>"),
               "<ul>" + "".join(f"<li>{no_blanks(prose(c))}</li>" for c in d.conventions) + "</ul>"]
        out += [self.render(s) for s in d.sections]
        if d.warnings:
            out.append(no_blanks(f"<h4>{esc(t['warnings'])}</h4>") + "<ul>"
                       + "".join(f"<li>{no_blanks(prose(x))}</li>" for x in d.warnings) + "</ul>")
        out.append(no_blanks(f"<h4>{esc(t['answers'])}</h4>") + "".join(self.render(b) for b in d.answers))
        return "".join(out)


def blocks_html(blocks) -> str:
    """Statement paragraphs (from :func:`solver.report.layout.statement`) as HTML."""
    r = MoodleHtmlRenderer()
    return "".join(r.render(b) for b in blocks)


def solution_html(doc: Document) -> str:
    return MoodleHtmlRenderer().render(doc)
