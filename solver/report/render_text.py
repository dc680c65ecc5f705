"""The document as terminal text (Unicode, aligned tables)."""

from __future__ import annotations

from .document import Document, Math, Para, Renderer, Section, StepBlock, Table, Text


class TextRenderer(Renderer):
    def __init__(self, figure_note: str | None = None):
        self.figure_note = figure_note     # "Figure: path.png" when a figure file was written

    def _render_Text(self, t: Text) -> str:
        return t.text

    def _render_Math(self, m: Math) -> str:
        return m.text

    def _render_Para(self, p: Para) -> str:
        return "  " + self.inline(p.parts)

    def _render_StepBlock(self, s: StepBlock) -> str:
        lines = [f"  {self._n}. {s.title}"]
        lines += [f"     {self.render(x)}" for x in s.lines]
        if s.given:
            lines[-1] += f"   ({self.labels['substituted']})"
        if s.note:
            lines.append(f"     ({s.note})")
        lines += [f"     ({self.labels.get('exact', '')}: {x.text})" for x in s.exact]
        return "\n".join(lines)

    def _render_ExactForm(self, e) -> str:
        return "\n".join(f"     ({e.label}: {x.text})" for x in e.parts)

    def _render_Table(self, t: Table) -> str:
        rows = [[self.inline(c) for c in t.header]] + [[self.inline(c) for c in r] for r in t.rows]
        width = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        out = [f"  {t.caption}:"] if t.caption else []
        for k, r in enumerate(rows):
            out.append("     " + " | ".join(c.ljust(width[i]) for i, c in enumerate(r)).rstrip())
            if k == 0:
                out.append("     " + "-+-".join("-" * x for x in width))
        return "\n".join(out)

    def _render_Section(self, s: Section) -> str:
        parts = [f"{s.title}:"]
        for b in s.blocks:
            if isinstance(b, StepBlock):
                self._n += 1
            parts.append(self.render(b))
        return "\n".join(parts)

    def _render_Document(self, d: Document) -> str:
        self.labels, self._n = d.labels, 0
        t = d.labels
        out = [f"{t['problem']}: {d.title} [{d.id}]"]
        if d.source:
            out.append(f"{t['source']}: {d.source}")
        if self.figure_note:
            out.append(f"{t['figure']}: {self.figure_note}")
        if d.statement:
            out += ["", f"{t['statement']}:"] + [self.render(b) for b in d.statement]
        out += ["", f"{t['conventions']}:"] + [f"  - {c}" for c in d.conventions]
        for s in d.sections:
            out += ["", self.render(s)]
        if d.warnings:
            out += ["", f"{t['warnings']}:"] + [f"  ! {x}" for x in d.warnings]
        out += ["", f"{t['answers']}:"] + [self.render(b) for b in d.answers]
        return "\n".join(out) + "\n"

    def _render_AnswerBox(self, b) -> str:
        """A label and ruled lines to write on."""
        return "\n".join([f"  [{self.inline(b.parts)}]"] + ["     " + "_" * 60] * b.lines)
