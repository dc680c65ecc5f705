"""The document as one self-contained HTML page: MathML for every formula and value, figures
inline as SVG, CSS inline with a print (A4) stylesheet, no script and nothing from the network.

Every text from a problem file (titles, statements, names) is escaped: it is shown, never run.
"""

from __future__ import annotations

import html
from functools import lru_cache

import jinja2
from markupsafe import Markup

from .build import outline
from .document import Book, Document, ExactForm, Math, Para, Renderer, Section, StepBlock, Table, Text
from .mathtext import clean, split_symbols, to_mathml, to_mathml_inline


def esc(text: str) -> str:
    return html.escape(clean(text))


def prose(text: str) -> str:
    """Words with the lecture's indexed symbols (N_A) printed as N<sub>A</sub>."""
    return "".join(esc(p[1]) if p[0] == "text" else f"<i>{esc(p[1])}</i><sub>{esc(p[2])}</sub>"
                   for p in split_symbols(text))


class HtmlRenderer(Renderer):
    def _render_Text(self, t: Text) -> str:
        return prose(t.text)

    def _render_Code(self, c) -> str:
        return f"<code>{html.escape(clean(c.text))}</code>"

    def _render_Verbatim(self, v) -> str:
        """Untrusted text as written (an answer, an id): escaped, no symbol reading."""
        return f'<span class="written">{html.escape(clean(v.text))}</span>'

    def _render_Math(self, m: Math) -> str:
        return to_mathml_inline(m.text)      # pieces the line may wrap between

    def _render_Para(self, p: Para) -> str:
        return f"<p>{self.inline(p.parts)}</p>"

    def _render_StepBlock(self, s: StepBlock) -> str:
        lines = "".join(f'<div class="line">{self.render(x)}</div>' for x in s.lines)   # a formula, or a sentence
        given = f' <span class="given">({esc(self.labels["substituted"])})</span>' if s.given else ""
        note = f'<p class="note">{prose(s.note)}</p>' if s.note else ""
        exact = self.render(ExactForm(s.exact, self.labels.get("exact", ""))) if s.exact else ""
        return f'<li><p class="step-title">{prose(s.title)}{given}</p>{lines}{exact}{note}</li>'

    def _render_ExactForm(self, e: ExactForm) -> str:
        """Folded: the page shows the decimal, a click shows the exact form (each on its own line)."""
        lines = "".join(f'<div class="line">{to_mathml_inline(x.text, in_roots=True)}</div>' for x in e.parts)
        return f'<details class="exact"><summary>{esc(e.label)}</summary>{lines}</details>'

    def _render_Table(self, t: Table) -> str:
        head = "".join(f"<th>{self.inline(c)}</th>" for c in t.header)
        body = "".join("<tr>" + "".join(f"<td>{self.inline(c)}</td>" for c in r) + "</tr>" for r in t.rows)
        caption = f"<caption>{esc(t.caption)}</caption>" if t.caption else ""
        return f'<table>{caption}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'

    def _render_Section(self, s: Section) -> str:
        out, items = [f"<section><h3>{esc(s.title)}</h3>"], []

        def flush():
            if items:
                out.append(f'<ol class="steps" start="{self._n - len(items) + 1}">{"".join(items)}</ol>')
                items.clear()
        for b in s.blocks:
            if isinstance(b, StepBlock):
                self._n += 1
                items.append(self.render(b))
            else:
                flush()
                out.append(self.render(b))
        flush()
        out.append("</section>")
        return "".join(out)

    def _render_Figure(self, f) -> str:
        from .figures import to_svg
        return (f'<figure role="img" aria-label="{esc(f.alt)}">{to_svg(f)}'
                f"<figcaption>{esc(f.caption)}</figcaption></figure>")

    def _render_Document(self, d: Document) -> str:
        self.labels, self._n = d.labels, 0
        t = d.labels
        out = [f'<article id="{esc(d.id)}"><h2>{esc(d.title)}</h2>']
        if d.source:
            out.append(f'<p class="source">{esc(t["source"])}: {esc(d.source)}</p>')
        if d.statement:
            out.append(f'<section class="statement"><h3>{esc(t["statement"])}</h3>'
                       + "".join(self.render(b) for b in d.statement) + "</section>")
        if d.figures:
            out.append('<div class="figures">' + "".join(self.render(f) for f in d.figures) + "</div>")
        if d.conventions:          # (a key's later variants say them once, with the first)
            out.append(f'<section class="conventions"><h3>{esc(t["conventions"])}</h3><ul>'
                       + "".join(f"<li>{prose(c)}</li>" for c in d.conventions) + "</ul></section>")
        out += [self.render(s) for s in d.sections]
        if d.warnings:
            out.append(f'<section class="warnings"><h3>{esc(t["warnings"])}</h3><ul>'
                       + "".join(f"<li>{prose(x)}</li>" for x in d.warnings) + "</ul></section>")
        if d.answers:              # (a key's answers are its table of boxes)
            out.append(f'<section class="answers"><h3>{esc(t["answers"])}</h3>'
                       + "".join(self.render(b) for b in d.answers) + "</section>")
        return "".join(out) + "</article>"

    def _render_Book(self, b: Book) -> str:
        toc, body = [], []
        for k, (part, topics) in enumerate(outline(b), 1):
            entries = "".join(f"<li>{esc(topic)}<ol>"
                              + "".join(f'<li><a href="#{esc(d.id)}">{esc(d.title)}</a></li>' for d in docs)
                              + "</ol></li>" for topic, docs in topics)
            docs = "".join(self.render(d) for _, ds in topics for d in ds)
            if part is None:
                toc.append(entries)
                body.append(docs)
            else:      # a part of the book (the lecture's examples, exercises, edge cases): its own heading
                toc.append(f'<li class="part">{esc(part)}<ol>{entries}</ol></li>')
                body.append(f'<section class="part" id="part-{k}"><h1 class="part">{esc(part)}</h1>{docs}</section>')
        toc = toc if len(b.documents) > 1 else []        # one problem: no contents to read
        return _page(b.lang, b.title, b.labels["contents"], Markup("".join(toc)), Markup("".join(body)))

    # the class report -------------------------------------------------------------------
    def _render_Link(self, link) -> str:
        return f'<a href="{esc(link.href)}">{esc(link.text)}</a>'

    def _render_Chart(self, c) -> str:
        """The SVG as an image (its ids and styles stay its own, and it can run nothing)."""
        import base64
        data = base64.b64encode(c.svg.encode("utf-8")).decode("ascii")
        return (f'<figure class="chart"><img src="data:image/svg+xml;base64,{data}" alt="{esc(c.alt)}" '
                f'style="max-width:100%;height:auto">'
                f"<figcaption>{esc(c.caption)}</figcaption></figure>")

    def _render_ClassReport(self, r) -> str:
        self.labels = {}
        toc = "".join(f'<li><a href="#part-{i}">{esc(s.title)}</a></li>' for i, s in enumerate(r.sections, 1))
        body = "".join(f'<section id="part-{i}"><h2>{esc(s.title)}</h2>' + "".join(self.render(b) for b in s.blocks)
                       + "</section>" for i, s in enumerate(r.sections, 1))
        return _page(r.lang, r.title, r.contents, Markup(toc), Markup(body))

    def _render_AnswerBox(self, b) -> str:
        """A labelled empty box with room for ``b.lines`` lines of writing (its height grows with them)."""
        return (f'<div class="answer-box" style="min-height: {2 + 1.6 * b.lines:.1f}em">'
                f'<span class="box-label">{self.inline(b.parts)}</span></div>')


@lru_cache(maxsize=1)
def _env() -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.PackageLoader("solver.report", "templates"),
                              autoescape=True, keep_trailing_newline=True)


def _page(lang: str, title: str, contents: str, toc, body) -> str:
    return _env().get_template("book.html.j2").render(lang=lang, title=title, contents=contents,
                                                       toc=toc, body=body)


def render_html(book: Book) -> str:
    """A solution book (one or more documents) as one HTML file."""
    return HtmlRenderer().render(book)


def document_html(doc: Document) -> str:
    """One document as an HTML fragment (Jupyter's ``_repr_html_``)."""
    return f'<div class="cgsolve" lang="{esc(doc.lang)}">{HtmlRenderer().render(doc)}</div>'
