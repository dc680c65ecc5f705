"""The study's report as a document (sections of paragraphs, tables and figures), written as
self-contained HTML (inline CSS, inline SVG plots, no network) and as Markdown (the same
tables), in English and Vietnamese (decimal comma, no English words in the Vietnamese text).
"""

from __future__ import annotations

import html
import io
import math
import re
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update({"svg.fonttype": "none", "font.size": 9, "figure.dpi": 96})

_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def num(x, lang: str, digits: int = 3) -> str:
    """A number for a reader: 3 significant digits, ×10ⁿ outside [1e-3, 1e6), decimal comma in vi."""
    if x is None:
        return "—"
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int):
        text = f"{x:,}".replace(",", " " if lang == "vi" else ",")
        return text
    if x != x:
        return "NaN"
    if x == 0:
        return "0"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    ax = abs(x)
    if 1e-3 <= ax < 1e6:
        text = f"{x:.{digits}g}"
        if "e" in text:
            text = f"{x:.0f}"
    else:
        mant, exp = f"{x:.{digits - 1}e}".split("e")
        mant = mant.rstrip("0").rstrip(".")
        text = f"{mant}×10{str(int(exp)).translate(_SUP)}"
        if mant == "1":
            text = f"10{str(int(exp)).translate(_SUP)}"
    text = text.replace("-", "−")
    return text.replace(".", ",") if lang == "vi" else text


def pct(x, lang: str) -> str:
    if x is None:
        return "—"
    return num(100 * x, lang, 3) + " %"


@dataclass
class Table:
    header: list
    rows: list
    caption: str = ""


@dataclass
class Figure:
    svg: str
    caption: str = ""


@dataclass
class Section:
    title: str
    blocks: list = field(default_factory=list)     # str (a paragraph), Table, Figure, ("pre", text)


@dataclass
class Document:
    title: str
    lang: str
    sections: list


def svg_of(fig) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight")
    plt.close(fig)
    text = buf.getvalue()
    text = text[text.index("<svg"):]                       # drop the XML prolog and DOCTYPE
    return re.sub(r"<metadata>.*?</metadata>", "", text, flags=re.S)


def comma_axis(ax, lang: str) -> None:
    """Tick labels with the decimal comma in Vietnamese."""
    if lang != "vi":
        return
    from matplotlib.ticker import FuncFormatter
    for axis in (ax.xaxis, ax.yaxis):
        if axis.get_scale() != "log":
            axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}".replace(".", ",").replace("-", "−")))


CSS = """body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;max-width:64rem;margin:2rem auto;
padding:0 1rem;color:#1b1b1b;line-height:1.45}h1{font-size:1.6rem}h2{font-size:1.25rem;margin-top:2.2rem;
border-bottom:1px solid #ccc}table{border-collapse:collapse;margin:.8rem 0;font-size:.85rem}
th,td{border:1px solid #ccc;padding:.2rem .45rem;text-align:left;vertical-align:top}th{background:#f2f2f2}
td.n{text-align:right;white-space:nowrap}.wide{overflow-x:auto}caption{caption-side:top;text-align:left;font-weight:600;
padding:.3rem 0}figure{margin:1rem 0}figcaption{font-size:.85rem;color:#444}pre{background:#f6f6f6;
padding:.6rem;overflow-x:auto;font-size:.8rem}svg{max-width:100%;height:auto}"""


def to_html(doc: Document) -> str:
    out = [f'<!DOCTYPE html>\n<html lang="{doc.lang}"><head><meta charset="utf-8">',
           f"<title>{html.escape(doc.title)}</title><style>{CSS}</style></head><body>",
           f"<h1>{html.escape(doc.title)}</h1>"]
    for s in doc.sections:
        out.append(f"<h2>{html.escape(s.title)}</h2>")
        for b in s.blocks:
            if isinstance(b, str):
                out.append(f"<p>{html.escape(b)}</p>")
            elif isinstance(b, Table):
                out.append('<div class="wide"><table>')
                if b.caption:
                    out.append(f"<caption>{html.escape(b.caption)}</caption>")
                out.append("<tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in b.header) + "</tr>")
                for r in b.rows:
                    out.append("<tr>" + "".join(_td(c) for c in r) + "</tr>")
                out.append("</table></div>")
            elif isinstance(b, Figure):
                out.append(f"<figure>{b.svg}<figcaption>{html.escape(b.caption)}</figcaption></figure>")
            elif isinstance(b, tuple) and b[0] == "pre":
                out.append(f"<pre>{html.escape(b[1])}</pre>")
    out.append("</body></html>\n")
    return "\n".join(out)


_NUMERIC = re.compile(r"^[−\-+]?[\d ,.]+(×10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?( ?[%×])?( / [\d ,.]+)?$|^10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+$|^—$")


def _td(c) -> str:
    text = str(c)
    cls = ' class="n"' if _NUMERIC.match(text) else ""
    return f"<td{cls}>{html.escape(text)}</td>"


def _md_cell(c) -> str:
    return str(c).replace("|", "\\|").replace("\n", " ")


def to_markdown(doc: Document, figures_note: str) -> str:
    out = [f"# {doc.title}", ""]
    for s in doc.sections:
        out += [f"## {s.title}", ""]
        for b in s.blocks:
            if isinstance(b, str):
                out += [b, ""]
            elif isinstance(b, Table):
                if b.caption:
                    out += [f"**{b.caption}**", ""]
                out.append("| " + " | ".join(_md_cell(h) for h in b.header) + " |")
                out.append("|" + "|".join("---" for _ in b.header) + "|")
                out += ["| " + " | ".join(_md_cell(c) for c in r) + " |" for r in b.rows]
                out.append("")
            elif isinstance(b, Figure):
                out += [f"*{figures_note}: {b.caption}*", ""]
            elif isinstance(b, tuple) and b[0] == "pre":
                out += ["```", b[1].rstrip("\n"), "```", ""]
    return "\n".join(out)
