"""A feedback sheet's layout: one self-contained HTML page, or LaTeX for one lualatex run.

The renderers are the solution book's (MathML and LaTeX for the steps, the same escaping),
with the sheet's own nodes added (:class:`PartResults`, :class:`Verbatim`) and the page of a
sheet in place of a solution's article. A step block shared by many sheets (the same variant,
the same wrong part) is laid out once per renderer and reused.
"""

from __future__ import annotations

import html
from functools import lru_cache

from markupsafe import Markup

from ..report.document import Document, PartResult, PartResults, StepBlock, Table, Verbatim, WorkedSteps
from ..report.mathtext import clean, escape_literal_tex, escape_tex, to_mathml
from ..report.render_html import HtmlRenderer, _env, prose
from ..report.render_latex import LatexRenderer, _env as _tex_env

# Laid out once per class: a graded row (the same variant, part and answer give the same result,
# feedback and expected answer), found by equality as each sheet builds its own; and each block
# of worked steps, the very object every sheet needing it shares (SheetMaker builds it once),
# found by identity (hashing a few dozen step blocks per sheet costs more than the lookup saves).
# A problem's whole set of steps is not kept: which parts a student got wrong varies too much.
_BY_VALUE = (PartResult,)
_BY_IDENTITY = (StepBlock, Table)


def _esc(text: str) -> str:
    return html.escape(clean(text))


class _Memo:
    """Lays out each shared node once: a class repeats the same rows and steps on many sheets."""

    MEMO_CHARS = 20_000_000         # the laid-out text kept (about 40 MB): a huge, varied class stays bounded

    def render(self, node) -> str:
        if isinstance(node, _BY_IDENTITY):
            key = (self.labels["sheet"], id(node))
            hit = self._memo().get(key)
            if hit is not None and hit[0] is node:        # the entry keeps its node alive: ids are not reused
                return hit[1]
            return self._remember(key, (node, super().render(node)))[1]
        if isinstance(node, _BY_VALUE):
            key = (self.labels["sheet"], node)            # the words around a node are the sheet's language's
            text = self._memo().get(key)
            return text if text is not None else self._remember(key, super().render(node))
        return super().render(node)

    def _memo(self) -> dict:
        return self.__dict__.setdefault("_memo_entries", {})

    def _remember(self, key, entry):
        text = entry[1] if isinstance(entry, tuple) else entry
        memo = self._memo()
        self._memo_chars = getattr(self, "_memo_chars", 0) + len(text)
        if self._memo_chars > self.MEMO_CHARS:
            memo.clear()
            self._memo_chars = len(text)
        memo[key] = entry
        return entry


class _Numbered:
    """A sheet numbers each problem's steps from 1 (a student reads them problem by problem)."""

    def _render_WorkedSteps(self, w: WorkedSteps) -> str:
        self._n = 0                         # each problem's steps are numbered from 1
        return self._render_Section(w)


class SheetHtml(_Memo, _Numbered, HtmlRenderer):
    def _render_StepBlock(self, s: StepBlock) -> str:
        return wrapped_step(self, s)

    def _render_Verbatim(self, v: Verbatim) -> str:
        return f'<span class="written">{_esc(v.text)}</span>'

    def _render_PartResults(self, p: PartResults) -> str:
        head = _table_head(self.labels["quantity"], self.labels["answer"], self.labels["verdict"],
                           self.labels["score"], self.labels["expected"])
        body = "".join(self.render(r) for r in p.rows)
        return f'<table class="parts"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'

    def _render_PartResult(self, r: PartResult) -> str:
        t = self.labels
        answer = (f'<span class="written">{_esc(r.answer)}</span>' if r.answer.strip()
                  else f'<span class="blank">{_esc(t["blank"])}</span>')
        if r.answer_note:
            answer += f' <span class="blank">{_esc(r.answer_note)}</span>'
        return (f'<tr class="{_esc(r.verdict)}"><td>{self.render(r.quantity)}</td><td>{answer}</td>'
                f'<td class="verdict">{_esc(r.verdict_text)}</td><td>{_esc(r.score)}</td>'
                f"<td>{_expected_html(r.expected)}</td></tr>"
                + (f'<tr class="feedback"><td colspan="5">{_esc(t["feedback"])}: {_esc(r.feedback)}</td></tr>'
                   if r.feedback != r.verdict_text else ""))      # a bare "đúng" says nothing the verdict does not

    def _render_Document(self, d: Document) -> str:
        self.labels, self._n = d.labels, 0
        out = ['<article class="sheet">', f"<h1>{_esc(d.title)}</h1>", '<div class="student">']
        out += [self.render(b) for b in d.statement]
        out += ["</div>", '<div class="total">'] + [self.render(b) for b in d.answers] + ["</div>"]
        out += [self.render(s) for s in d.sections]
        out.append("</article>")
        return "".join(out)

    def page(self, d: Document) -> str:
        """The sheet as one HTML file."""
        title = f"{d.title} — {d.id}" if d.id else d.title     # the tab says whose sheet it is (escaped by jinja2)
        return _env().get_template("sheet.html.j2").render(lang=d.lang, title=clean(title), body=Markup(self.render(d)))


class SheetLatex(_Memo, _Numbered, LatexRenderer):
    def _render_Verbatim(self, v: Verbatim) -> str:
        return escape_literal_tex(v.text)      # as the student wrote it: no TeX ligature

    def _render_PartResults(self, p: PartResults) -> str:
        """One row per part (quantity, answer, verdict, score, expected), the feedback under a
        row that is not fully right: a long table at the text's size, breaking across pages."""
        t = self.labels
        head = " & ".join(f"\\textbf{{{escape_tex(t[k])}}}" for k in ("quantity", "answer", "verdict", "score", "expected"))
        return (f"{{\\small\\begin{{longtable}}{{@{{}}{_PARTS_COLUMNS}@{{}}}}\n\\hline\n{head}\\\\\\hline\n"
                "\\endhead\n" + "".join(self.render(r) for r in p.rows) + "\\end{longtable}}\n")

    def _render_PartResult(self, r: PartResult) -> str:
        t = self.labels
        answer = breakable_tex(r.answer) if r.answer.strip() else f"\\textit{{{escape_tex(t['blank'])}}}"
        if r.answer_note:
            answer += f" \\textit{{{escape_tex(r.answer_note)}}}"
        grid = "\n" in r.expected           # a buffer's rows: under the row, the width of the page
        if grid and r.verdict == "correct":
            grid, expected = False, f"\\textit{{{escape_tex(t['as_written'])}}}"
        else:
            expected = f"\\textit{{{escape_tex(t['grid_below'])}}}" if grid else _expected_tex(r.expected)
        row = f"{self.render(r.quantity)} & {answer} & {escape_tex(r.verdict_text)} & {escape_tex(r.score)} & {expected}"
        below = []                           # each kept on the page of its row
        if r.feedback != r.verdict_text:     # a bare "đúng" says nothing the verdict does not
            below.append(f"\\itshape {escape_tex(t['feedback'])}: {breakable_tex(r.feedback)}")
        if grid:
            below.append(f"{escape_tex(t['expected'])}:\\newline {_expected_tex(r.expected)}")
        return row + "".join("\\\\*\n\\multicolumn{5}{@{}p{\\linewidth}@{}}{\\hspace*{1em}" + b + "}"
                             for b in below) + "\\\\\\hline\n"

    def _render_Document(self, d: Document) -> str:
        self.labels, self._n, self._doc_id, self._fig_index = d.labels, 0, "sheet", 1
        out = [f"\\section*{{{escape_tex(d.title)}}}\n"]
        out += [self.render(b) for b in d.statement]
        out += [f"\\textbf{{{self.render(b).strip()}}}\n\n" for b in d.answers]
        out += [self.render(s) for s in d.sections]
        return "".join(out)

    def page(self, d: Document) -> str:
        """The sheet as a LaTeX file for lualatex (no contents: one run is enough)."""
        return self.pages([d])

    def pages(self, docs) -> str:
        """Several sheets (of one language) in one LaTeX file: one TeX run typesets them all,
        and :func:`solver.classroom.pdfs.split_pages` cuts the PDF back into one file per sheet."""
        body = "".join(f"\\cgsheet\n{self.render(d)}" for d in docs)
        lang = docs[0].lang if docs else "en"
        return _tex_env().get_template("sheet.tex.j2").render(
            babel="vietnamese" if lang == "vi" else "english", body=body)


def wrapped_step(renderer, s: StepBlock) -> str:
    """A worked step in HTML as the book lays it out, but a long line of math in pieces cut after
    its top-level "; " (a convention, a list of cases): a browser does not break a <math>, and a
    line wider than an A4 page would be cut off in print."""
    lines = []
    for x in s.lines:
        pieces = _top_level_pieces(x.text) if len(x.text) > WRAP_MATH else [x.text]
        lines.append('<div class="line">' + " ".join(to_mathml(p) for p in pieces) + "</div>")
    given = f' <span class="given">({html.escape(renderer.labels["substituted"])})</span>' if s.given else ""
    note = f'<p class="note">{prose(s.note)}</p>' if s.note else ""
    return f'<li><p class="step-title">{prose(s.title)}{given}</p>{"".join(lines)}{note}</li>'


WRAP_MATH = 60          # characters of a line of math beyond which it is cut into pieces


_BREAKS = (";", ":", ",", "—")     # where a sentence of the steps may end a line (outside brackets)


def _top_level_pieces(text: str) -> list[str]:
    """``text`` cut after each "; ", ": ", ", " or " — " outside brackets, the sign kept with the
    piece before it (a vector's "(1; 2)" or a point's "(1, 2)" stays whole).

    >>> _top_level_pieces("a ≥ 0 (rule); a = 0: (1; 2) edge-on")
    ['a ≥ 0 (rule);', 'a = 0:', '(1; 2) edge-on']
    """
    pieces, depth, start = [], 0, 0
    for k, c in enumerate(text):
        depth += (c in "([{") - (c in ")]}")
        if c in _BREAKS and depth == 0 and text[k + 1:k + 2] == " ":
            pieces.append(text[start:k + 1])
            start = k + 2
    return [p for p in pieces + [text[start:]] if p]


@lru_cache(maxsize=8)
def _table_head(*labels: str) -> str:
    return "".join(f"<th>{_esc(label)}</th>" for label in labels)


def _expected_html(text: str) -> str:
    """The expected answer; a table (a depth buffer written as rows) keeps its lines and columns."""
    if "\n" in text:
        return f'<span class="grid">{_esc(text)}</span>'
    return _esc(text or "—")


# quantity, answer, verdict, score, expected: 17.4 cm of text on A4 with 18 mm margins
_LEFT = ">{\\raggedright\\arraybackslash}"
_PARTS_COLUMNS = (f"{_LEFT}p{{3.6cm}}{_LEFT}p{{4.0cm}}{_LEFT}p{{2.0cm}}{_LEFT}p{{1.0cm}}"
                  f"{_LEFT}p{{\\dimexpr\\linewidth-10.6cm-8\\tabcolsep\\relax}}")
_CHUNK = 10                     # characters of an unbroken word between two places TeX may break it


def breakable_tex(text: str) -> str:
    """Untrusted text as written (:func:`escape_literal_tex`) that TeX may break inside a long
    word (a 2,000-letter answer, a long formula without spaces) to stay in its column."""
    words = []
    for word in text.split(" "):
        chunks = [word[k:k + _CHUNK] for k in range(0, len(word), _CHUNK)] or [""]
        words.append("\\allowbreak{}".join(escape_literal_tex(c) for c in chunks))
    return " ".join(words)


def _expected_tex(text: str) -> str:
    if "\n" in text:
        # each row in a box: TeX drops the glue after a line break, which would eat a row's leading spaces
        rows = ("\\mbox{" + escape_tex(line).replace(" ", "~") + "}" for line in text.splitlines())
        return "{\\ttfamily\\small " + "\\newline\n".join(rows) + "}"
    return breakable_tex(text or "—")


