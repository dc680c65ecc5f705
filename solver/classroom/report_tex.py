"""The class report as LaTeX: the overview on the first page (no contents page: the report is a
few sections long), every table a long table (it breaks across pages, its head repeated) at a
readable size — 10 pt, or 9 pt for a wide one — with columns sized from what they hold, never
scaled down to fit.

Column widths are estimated from the cells' text: a column gets the room its longest cell
needs (at most about 45 letters, then its text wraps), and never less than its longest word.
When the wanted widths do not fit the line, each column keeps its longest word and the rest of
the line is shared in proportion to what each wanted more.
"""

from __future__ import annotations

from ..report.document import Table
from ..report.mathtext import escape_tex
from ..report.render_latex import LatexRenderer, _env

TEXT_WIDTH_CM = 17.4                 # A4 with the template's 18 mm margins
PAD_CM = 0.3                         # 2 × \tabcolsep (4 pt) and a rule, per column
SIZES = (("small", 0.19), ("footnotesize", 0.17))      # cm per letter: above Latin Modern's mean
WRAP_AT = 45                         # letters of a cell before its column wraps rather than widens


def _text(cell) -> str:
    return " ".join(getattr(x, "text", "") for x in cell)


def column_widths(table: Table) -> tuple[str, list[float]]:
    """(the font size, each column's width in cm) for ``table``: see the module docstring."""
    rows = (table.header, *table.rows)
    n = len(table.header)
    longest = [max((len(_text(r[j])) for r in rows if j < len(r)), default=1) for j in range(n)]
    word = [max((len(w) for r in rows if j < len(r) for w in _text(r[j]).split()), default=1) for j in range(n)]
    avail = TEXT_WIDTH_CM - PAD_CM * n
    for size, per_letter in SIZES:
        floor = [w * per_letter + 0.25 for w in word]          # a short word's letters are wider than the mean
        want = [max(f, min(c, WRAP_AT) * per_letter + 0.25) for f, c in zip(floor, longest)]
        if sum(want) <= avail:
            return size, want
        if sum(floor) <= avail:
            grow = [w - f for w, f in zip(want, floor)]
            extra = (avail - sum(floor)) / (sum(grow) or 1.0)
            return size, [f + g * extra for f, g in zip(floor, grow)]
    return SIZES[-1][0], floor


class ReportLatex(LatexRenderer):
    """The book's LaTeX renderer with the report's own tables and page."""

    def _render_Table(self, t: Table) -> str:
        size, widths = column_widths(t)
        cols = "|" + "".join(f">{{\\raggedright\\arraybackslash}}p{{{w:.2f}cm}}|" for w in widths)
        head = " & ".join(f"\\textbf{{{self.inline(c)}}}" for c in t.header) + " \\\\ \\hline"
        body = "\n".join(" & ".join(self.inline(c) for c in r) + " \\\\ \\hline" for r in t.rows)
        caption = f"\\par\\noindent\\textbf{{{escape_tex(t.caption)}}}\\par\\nopagebreak\n" if t.caption else ""
        return (f"{caption}{{\\{size}\\setlength{{\\tabcolsep}}{{4pt}}\n\\begin{{longtable}}{{{cols}}}\n\\hline\n"
                f"{head}\n\\endhead\n{body}\n\\end{{longtable}}}}\n")

    def _render_Para(self, p) -> str:
        # a paragraph introduces what follows (a part's name above its tables): kept on its page
        return self.inline(p.parts) + "\\par\\nopagebreak\n"

    def _render_ClassReport(self, r) -> str:
        self.labels = {}
        body = "".join(f"\\section{{{escape_tex(s.title)}}}\n" + "".join(self.render(b) for b in s.blocks)
                       for s in r.sections)
        return _env().get_template("report.tex.j2").render(
            babel="vietnamese" if r.lang == "vi" else "english", title=escape_tex(r.title), body=body)
