"""Typesetting the solver's Unicode math text as MathML or LaTeX.

Formulas, substitutions and values reach the document as the Unicode text a person reads
(``V · N = 4·1 + 5·1 + 5·(−1)``, ``(7 + √2)/4 ≈ 2,10355``, ``nhìn thấy nếu V · N > 0``):
written once by the wording tables and ``format.py``. This module reads that text into a
few tokens — identifiers, numbers, operators, words, sub- and superscripts, square roots —
and prints them as presentation MathML (browsers render it natively) or as LaTeX math
(lualatex with unicode-math). Text from problem files (face and point names) passes through
here too, so every character is escaped for the target; nothing in the text is markup.

>>> to_latex("√3 ≈ 1,73205")
'\\\\sqrt{3} \\\\approx 1{,}73205'
>>> to_mathml("I₄ = 6")
'<math><msub><mi>I</mi><mn>4</mn></msub><mo>=</mo><mn>6</mn></math>'
"""

from __future__ import annotations

import html
import re
import unicodedata
from dataclasses import dataclass

_SUB = str.maketrans("₀₁₂₃₄₅₆₇₈₉ₐₑₒₓₔₕₖₗₘₙₚₛₜᵢⱼᵣᵤᵥ₊₋", "0123456789aeoxəhklmnpstijruv+-")
_SUP = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻ⁿˢ", "0123456789+-ns")
SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉ₐₑₒₓₔₕₖₗₘₙₚₛₜᵢⱼᵣᵤᵥ₊₋"
SUPERSCRIPTS = "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻ⁿˢ"
FUNCTIONS = {"cos", "sin", "tan", "arccos", "acos", "max", "min", "sign", "sgn", "log", "ln", "exp"}

_TOKEN = re.compile(r"""
    (?P<num>\d+(?:[.,]\d+)*(?:e[+−-]?\d+)?)
  | (?P<word>[^\W\d_""" + SUBSCRIPTS + SUPERSCRIPTS + r"""]+)
  | (?P<sub>[""" + SUBSCRIPTS + r"""]+)
  | (?P<sup>[""" + SUPERSCRIPTS + r"""]+)
  | (?P<usub>_(?:\{[^{}]*\}|[a-z0-9]+|[A-Z][a-z]{2,}(?![^\W_])|[A-Z]{2,}(?![^\W_])|[^\W_]))
  | (?P<sqrt>√)
  | (?P<space>\s+)
  | (?P<op>.)
""", re.VERBOSE | re.DOTALL)


@dataclass
class Tok:
    kind: str        # num | ident | func | text | op | sqrt
    text: str
    sub: str = ""
    sup: str = ""
    hat: bool = False     # a combining circumflex: n̂, the unit normal
    bar: bool = False     # a combining macron: z̄, the average depth (Latin Modern Math has no glyph for it)
    start: int = -1       # where a number began and a word ended in the text (I4: I indexed by 4)
    end: int = -1


_CONTROL = dict.fromkeys([c for c in range(32) if c not in (9, 10)] + [127] + list(range(0xD800, 0xE000))
                         + [0xFFFE, 0xFFFF], "\ufffd")


def clean(text: str) -> str:
    """Text with control characters (which no XML or TeX document may hold) shown as �."""
    return text.translate(_CONTROL)


def _is_word(w: str) -> bool:
    """A run of letters read as words, not as a product of symbols: lowercase words of two or
    more letters (Vietnamese or English) and any letter outside ASCII and Greek."""
    if w.lower() in FUNCTIONS:
        return False
    if any(ord(c) > 0x24F and not ("\u0370" <= c <= "\u03ff") for c in w):
        return True       # Vietnamese letters with stacked accents (ệ, ở …)
    if any(unicodedata.combining(c) for c in unicodedata.normalize("NFD", w)) and len(w) > 1:
        return True
    return len(w) > 1 and any(c.islower() for c in w) and w not in ("dx", "dy")


def tokens(text: str) -> list[Tok]:
    out: list[Tok] = []
    for m in _TOKEN.finditer(clean(text)):
        kind, s = m.lastgroup, m.group()
        if kind == "num":
            out.append(Tok("num", s, start=m.start()))
        elif kind == "word":
            out.append(Tok("func" if s.lower() in FUNCTIONS else "text" if _is_word(s) else "ident", s, end=m.end()))
        elif kind in ("sub", "usub", "sup"):
            base = s.translate(_SUB) if kind == "sub" else s.translate(_SUP) if kind == "sup" else s[1:].strip("{}")
            if out and out[-1].kind != "space":
                setattr(out[-1], "sup" if kind == "sup" else "sub",
                        getattr(out[-1], "sup" if kind == "sup" else "sub") + base)
            else:
                out.append(Tok("op", s))
        elif kind == "space":
            out.append(Tok("space", " "))
        elif s == "\u0302" and out and out[-1].kind == "ident":
            out[-1].hat = True
        elif s == "\u0304" and out and out[-1].kind == "ident":
            out[-1].bar = True
        else:
            out.append(Tok(kind, s))
    return _merge_words(_index_digits(out))


def _index_digits(toks: list[Tok]) -> list[Tok]:
    """A single letter written straight before digits is indexed by them, as the slides' I4, x5."""
    out: list[Tok] = []
    for t in toks:
        prev = out[-1] if out else None
        if (t.kind == "num" and t.text.isdigit() and prev is not None and prev.kind == "ident"
                and len(prev.text) == 1 and not prev.sub and not prev.sup and prev.end == t.start):
            prev.sub = t.text
            continue
        out.append(t)
    return out


def _merge_words(toks: list[Tok]) -> list[Tok]:
    """Words separated by spaces (and their punctuation) become one text run."""
    merged: list[Tok] = []
    for t in toks:
        if (t.kind == "text" and merged and merged[-1].kind == "space" and len(merged) > 1
                and merged[-2].kind == "text" and not merged[-2].sub and not merged[-2].sup):
            merged.pop()
            merged[-1].text += " " + t.text
        else:
            merged.append(t)
    return merged


def _groups(toks: list[Tok]) -> list:
    """Tokens with parentheses matched, so that √(…) can take its whole argument."""
    stack: list[list] = [[]]
    for t in toks:
        if t.kind == "op" and t.text == "(":
            stack.append([t])
        elif t.kind == "op" and t.text == ")" and len(stack) > 1:
            group = stack.pop()
            group.append(t)
            stack[-1].append(group)
        else:
            stack[-1].append(t)
    while len(stack) > 1:            # an unclosed "(": keep its tokens as they are
        group = stack.pop()
        stack[-1].extend(group)
    return stack[0]


# --- MathML ------------------------------------------------------------------------
_MO_WORDS = {"−": "−", "-": "−"}


def _ml_script(base: str, t) -> str:
    if isinstance(t, Tok) and t.sub:
        base = f"<msub>{base}{_ml_sub(t.sub)}</msub>"
    if isinstance(t, Tok) and t.sup:
        base = f"<msup>{base}{_ml_sub(t.sup)}</msup>"
    return base


def _ml_sub(s: str) -> str:
    kind = "mn" if s.isdigit() else "mi"
    return f"<{kind}>{html.escape(s)}</{kind}>"


_FENCE = '<mo stretchy="false" lspace="0" rspace="0">{0}</mo>'
_PREFIX_AFTER = set("(;,=<>≤≥≈⇒+−-·×/|[")


def _unary(items: list, i: int) -> bool:
    """A minus sign that negates (after an opening, a separator or another operator)."""
    before = next((x for x in reversed(items[:i]) if not (isinstance(x, Tok) and x.kind == "space")), None)
    return before is None or (isinstance(before, Tok) and before.kind == "op" and before.text in _PREFIX_AFTER)


def _ml(items: list) -> str:
    out: list[str] = []
    i = 0
    while i < len(items):
        t = items[i]
        if isinstance(t, Tok) and t.kind == "op" and t.text in "−-" and _unary(items, i):
            out.append('<mo form="prefix" lspace="0" rspace="0">−</mo>')
            i += 1
            continue
        if isinstance(t, list):
            out.append(_ml_group(t))
        elif t.kind == "sqrt":
            arg = items[i + 1] if i + 1 < len(items) else None
            if isinstance(arg, list):
                out.append(f"<msqrt>{_ml(arg[1:-1])}</msqrt>")
                i += 1
            elif isinstance(arg, Tok) and arg.kind in ("num", "ident"):
                out.append(_ml_script(f"<msqrt>{_ml_atom(Tok(arg.kind, arg.text))}</msqrt>", arg))
                i += 1
            else:
                out.append("<mo>√</mo>")
        elif t.kind != "space" or _next_to_words(items, i):
            out.append(_ml_script(_ml_atom(t), t))
            if t.kind == "func":          # U+2061, function application: the thin space of "cos θ"
                out.append("<mo>&#x2061;</mo>")
        i += 1
    return "".join(o for o in out if o)


def _ml_group(g: list) -> str:
    inner = _ml(g[1:-1]) if len(g) > 1 and isinstance(g[-1], Tok) and g[-1].text == ")" else _ml(g[1:])
    close = _FENCE.format(")") if len(g) > 1 and isinstance(g[-1], Tok) and g[-1].text == ")" else ""
    row = f"<mrow>{_FENCE.format('(')}{inner}{close}</mrow>"
    last = g[-1] if isinstance(g[-1], Tok) else None
    return _ml_script(row, last) if last is not None and (last.sub or last.sup) else row


def _ml_atom(t: Tok) -> str:
    e = html.escape(t.text)
    if t.kind == "num":
        sci = _sci(t.text)
        if sci:
            mant, exp = sci
            head = "" if mant == "1" else f"<mn>{html.escape(mant)}</mn><mo>·</mo>"
            return f"<mrow>{head}<msup><mn>10</mn><mn>{html.escape(exp)}</mn></msup></mrow>"
        return f"<mn>{e}</mn>"
    if t.kind == "ident":
        if t.bar:
            return f'<mover accent="true"><mi>{e}</mi><mo>¯</mo></mover>'
        return f"<mover><mi>{e}</mi><mo>^</mo></mover>" if t.hat else f"<mi>{e}</mi>"
    if t.kind == "func":
        return f'<mi mathvariant="normal">{e}</mi>'
    if t.kind == "text":
        return f"<mtext>{e}</mtext>"
    if t.kind == "space":
        return "<mspace width=\"0.3em\"/>"
    if t.text in "()|/":
        return _FENCE.format(t.text)
    return f"<mo>{html.escape(_MO_WORDS.get(t.text, t.text))}</mo>"


def to_mathml(text: str, display: bool = False) -> str:
    """One ``<math>`` element for a line of Unicode math text."""
    attr = ' display="block"' if display else ""
    return f"<math{attr}>{_ml(_groups(tokens(text)))}</math>"


_BEFORE = (" = ", " ≈ ", " ⇒ ", " + ", " − ", " < ", " > ", " ≤ ", " ≥ ", " ∈ ")


def break_points(text: str, in_roots: bool = False) -> list[str]:
    """``text`` cut where a line may break: after "; " and ", " (inside a tuple too), before a
    relation or a + or − outside parentheses, and between words; inside a square root (whose bar
    spans its argument) only when ``in_roots`` (a long exact form, whose root is then written
    with its parentheses). The pieces joined by spaces are the text again."""
    if len(text) <= 40:          # fits any column: one piece, spaced as MathML spaces it
        return [text]
    pieces, start, depth, root_depth, i = [], 0, 0, None, 0
    while i < len(text):
        c = text[i]
        if c == "(":
            depth += 1
            if root_depth is None and i > 0 and text[i - 1] == "√" and not in_roots:
                root_depth = depth
        elif c == ")":
            if root_depth == depth:
                root_depth = None
            depth = max(0, depth - 1)
        elif c == " " and root_depth is None and i > start:
            before, after = text[i - 1], text[i + 1:i + 2]
            cut = (before in ";," or _words_around(text, i)
                   or (depth == 0 or in_roots) and any(text.startswith(op, i) for op in _BEFORE)
                   and i - start > 12)           # a short symbol stays with its "=" (N_A = …)
            if cut:
                pieces.append(text[start:i])
                start = i + 1
        i += 1
    pieces.append(text[start:])
    return [p for p in pieces if p]


def _words_around(text: str, i: int) -> bool:
    """The space at ``i`` stands between two words (tại mỗi), not beside a symbol (k_a, cos θ)."""
    left = text[:i].rsplit(" ", 1)[-1].lstrip("(")
    right = text[i + 1:].split(" ", 1)[0].rstrip("),;:.")
    return all(w.isalpha() and _is_word(w) for w in (left, right))


def to_mathml_inline(text: str, in_roots: bool = False) -> str:
    """A line of math text as ``<math>`` pieces the browser may wrap between (MathML itself never
    breaks a line): a long tuple or sum stays inside its column."""
    pieces = break_points(text, in_roots)
    if len(pieces) == 1:
        return to_mathml(text)
    return '<span class="m">' + " ".join(to_mathml(p) for p in pieces) + "</span>"


# --- LaTeX -------------------------------------------------------------------------
_TEX_OPS = {
    "·": r"\cdot ", "×": r"\times ", "≈": r"\approx ", "⇒": r"\Rightarrow ", "⇔": r"\Leftrightarrow ",
    "→": r"\to ", "−": "-", "≥": r"\geq ", "≤": r"\leq ", "≠": r"\neq ", "∅": r"\emptyset ",
    "Σ": r"\Sigma ", "∞": r"\infty ", "°": r"\text{°}", "|": r"\vert ", "∈": r"\in ", "…": r"\ldots ",
    "{": r"\{", "}": r"\}", "#": r"\#", "$": r"\$", "%": r"\%", "&": r"\&", "_": r"\_",
    "~": r"\text{\textasciitilde}", "^": r"\text{\textasciicircum}", "\\": r"\text{\textbackslash}",
    '"': r"\text{\textquotedbl}", "'": r"\text{'}",
    "∂": r"\partial ", "′": "'", "∧": r"\wedge ", "±": r"\pm ",
    ";": r";\allowbreak ", ",": r",\allowbreak ",          # a long tuple may break between components
}
_TEXT_SPECIALS = {"\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "#": r"\#", "$": r"\$",
                  "%": r"\%", "&": r"\&", "_": r"\_", "~": r"\textasciitilde{}",
                  "^": r"\textasciicircum{}", '"': r"\textquotedbl{}",
                  # lualatex stops on a U+FFFD in its input ("invalid utf-8 sequence"), and clean()
                  # shows every control character as one: the character by its code instead, in
                  # DejaVu Sans (fonts-dejavu-core), since Latin Modern has no glyph for it
                  "\ufffd": r'{\fontspec{DejaVu Sans}\char"FFFD}'}


SYMBOL_SUB = re.compile(r"(?<![^\W_])([A-Za-zθ]\u0302?)_(\{[^{}]*\}|[A-Za-z0-9]+)")
_PLAIN_SUB = dict(zip("0123456789aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ"))
_AT = {"vi": "{0} tại {1}", "en": "{0} at {1}"}          # N_P: the normal at the point P
_OF = {"vi": "{0} của {1}", "en": "{0} of {1}"}          # N_ABCD: the normal of the face ABCD


def plain_symbols(text: str, lang: str = "en") -> str:
    """The lecture's indexed symbols in plain text, without an underscore a reader would take for
    the program's (a feedback cell, a terminal): an index Unicode can write as a subscript is one
    (θ₁, k_a → kₐ), a point's name is said as the lecture says it ("pháp tuyến tại P": N_P → N tại P,
    n̂_M → n̂ tại M), a face's the same way (N_ABCD → N của ABCD), any other index in brackets
    k_d as typed (kd), any other index in brackets (I_Gouraud → I (Gouraud))."""
    def plain(m: re.Match) -> str:
        base, index = m.group(1), m.group(2).strip("{}")
        if all(c in _PLAIN_SUB for c in index):
            return base + "".join(_PLAIN_SUB[c] for c in index)
        if index.isupper() and index.isalpha():
            return (_AT if len(index) == 1 else _OF).get(lang, _AT["en"]).format(base, index)
        if len(index) == 1 and index.islower():
            return base + index          # k_d, which Unicode has no subscript for: kd, as typed
        return f"{base} ({index})"
    return SYMBOL_SUB.sub(plain, text)


def split_symbols(text: str) -> list[tuple[str, str]]:
    """Prose cut into ("text", …) and ("sub", base, index) pieces: "N_A" in a sentence is the
    symbol N with index A, as the lecture prints it."""
    out, last = [], 0
    for m in SYMBOL_SUB.finditer(text):
        if m.start() > last:
            out.append(("text", text[last:m.start()]))
        out.append(("sub", m.group(1), m.group(2).strip("{}")))
        last = m.end()
    if last < len(text):
        out.append(("text", text[last:]))
    return out


def escape_tex(text: str) -> str:
    """Text for a LaTeX paragraph: every special character printed as itself."""
    return "".join(_TEXT_SPECIALS.get(c, c) for c in clean(text))


# TeX's ligatures turn -- into –, ``x'' into “x”, ' into ’ and !` into ¡: right for prose, wrong for
# what a person typed (an answer "--5", a name "O'Neil"), which must come back as it was written.
_LITERAL = {"'": r"\textquotesingle{}", "`": r"\textasciigrave{}"}
_DASHES = re.compile(r"-(?=-)")


def escape_literal_tex(text: str) -> str:
    """Untrusted text (a student's id, name or answer) for LaTeX exactly as written: escaped as
    :func:`escape_tex`, quotes as their ASCII signs, and no two dashes joined into one."""
    out = _DASHES.sub(r"-\\kern0pt{}", escape_tex(text))
    return "".join(_LITERAL.get(c, c) for c in out)


def _tex_script(base: str, t) -> str:
    if isinstance(t, Tok) and t.sub:
        base = f"{{{base}}}_{{{_tex_plain(t.sub)}}}"
    if isinstance(t, Tok) and t.sup:
        base = f"{{{base}}}^{{{_tex_plain(t.sup)}}}"
    return base


def _tex_plain(s: str) -> str:
    if re.fullmatch(r"[A-Za-z0-9]+", s):
        return s
    return r"\text{" + escape_tex(s) + "}"


def _tex(items: list) -> str:
    out: list[str] = []
    i = 0
    while i < len(items):
        t = items[i]
        if isinstance(t, list):
            out.append(_tex_group(t))
        elif t.kind == "sqrt":
            arg = items[i + 1] if i + 1 < len(items) else None
            if isinstance(arg, list):
                out.append(r"\sqrt{" + _tex(arg[1:-1]) + "}")
                i += 1
            elif isinstance(arg, Tok) and arg.kind in ("num", "ident"):
                out.append(_tex_script(r"\sqrt{" + _tex_atom(Tok(arg.kind, arg.text)) + "}", arg))
                i += 1
            else:
                out.append(r"\surd ")
        elif t.kind == "space":
            if _next_to_words(items, i):
                out.append(r"\ ")
        else:
            out.append(_tex_script(_tex_atom(t), t))
        i += 1
    return " ".join(o for o in out if o).replace("  ", " ").strip()


def _next_to_words(items: list, i: int) -> bool:
    """A space that separates a word from what stands beside it (kept: words need their spaces)."""
    near = [items[j] for j in (i - 1, i + 1) if 0 <= j < len(items)]
    return any(isinstance(x, Tok) and x.kind == "text" for x in near)


def _tex_group(g: list) -> str:
    closed = len(g) > 1 and isinstance(g[-1], Tok) and g[-1].text == ")"
    body = "(" + _tex(g[1:-1] if closed else g[1:]) + (")" if closed else "")
    last = g[-1] if closed else None
    return _tex_script(body, last) if last is not None and (last.sub or last.sup) else body


_SCI = re.compile(r"^(?P<m>\d+(?:[.,]\d+)*)e(?P<e>[+−-]?\d+)$")


def _sci(text: str):
    """(mantissa, exponent) of a number written 1e−20 or 1,4e+18; None for a plain one."""
    m = _SCI.match(text)
    if m is None:
        return None
    e = m.group("e").replace("+", "").replace("-", "−").lstrip("0") or "0"
    if e.startswith("−0"):
        e = "−" + e[1:].lstrip("0")
    return m.group("m"), e


def _tex_atom(t: Tok) -> str:
    if t.kind == "num":
        sci = _sci(t.text)
        if sci:
            mant, e = sci
            head = "" if mant == "1" else mant.replace(",", "{,}") + r" \cdot "
            return head + "10^{" + e.replace("−", "-") + "}"
        return t.text.replace(",", "{,}").replace("−", "-")
    if t.kind == "ident":
        name = t.text if re.fullmatch(r"[A-Za-z\u0370-\u03ff]+", t.text) else r"\text{" + escape_tex(t.text) + "}"
        if t.bar:
            return r"\bar{" + name + "}"
        return r"\hat{" + name + "}" if t.hat else name
    if t.kind == "func":
        return r"\operatorname{" + t.text + "}"
    if t.kind == "text":
        return r"\text{" + escape_tex(t.text) + "}"
    if t.text in _TEX_OPS:
        return _TEX_OPS[t.text]
    shown = clean(t.text)
    if "\ufffd" in shown:      # lualatex stops on a raw U+FFFD (a control character is one too)
        return r"\text{" + escape_tex(shown) + "}"
    return shown


def to_latex(text: str) -> str:
    """LaTeX math (without the surrounding $) for a line of Unicode math text."""
    return _tex(_groups(tokens(text)))


def to_latex_inline(text: str) -> str:
    """A line for a paragraph: its formulas in $…$ and its words as text, so that a long line
    of words breaks at the page's edge (a word run inside math would not)."""
    out, run = [], []

    def flush():
        trailing = bool(run) and isinstance(run[-1], Tok) and run[-1].kind == "space"
        math = _tex(run).strip() if run else ""
        if math:
            out.append(f"${math}$" + (" " if trailing else ""))
        run.clear()
    for t in _groups(tokens(text)):
        wordlike = isinstance(t, Tok) and (t.kind == "text" and not t.sub and not t.sup
                                           or t.kind == "op" and t.text in ",:.;" and not run)
        if wordlike:
            flush()
            out.append(escape_tex(t.text))
        elif isinstance(t, Tok) and t.kind == "space" and not run:
            out.append(" ")
        else:
            run.append(t)
    flush()
    return "".join(out).strip()
