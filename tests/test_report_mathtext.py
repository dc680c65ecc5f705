"""The Unicode math text of the worked solutions, typeset as MathML and LaTeX."""

import xml.etree.ElementTree as ET

import pytest
from hypothesis import given, settings, strategies as st

from solver.report.mathtext import escape_tex, to_latex, to_mathml, tokens


def kinds(text):
    return [(t.kind, t.text, t.sub, t.sup) for t in tokens(text) if t.kind != "space"]


def test_symbols_numbers_words_and_scripts_are_told_apart():
    assert kinds("I₄ = 6") == [("ident", "I", "4", ""), ("op", "=", "", ""), ("num", "6", "", "")]
    assert kinds("V_yN_y") == [("ident", "V", "y", ""), ("ident", "N", "y", "")]
    assert kinds("d_j²") == [("ident", "d", "j", "2")]
    assert kinds("0,57735") == [("num", "0,57735", "", "")]           # a decimal comma stays in the number
    assert kinds("(1, 1)")[1:4] == [("num", "1", "", ""), ("op", ",", "", ""), ("num", "1", "", "")]
    assert kinds("nhìn thấy nếu V · N > 0")[0] == ("text", "nhìn thấy nếu", "", "")
    assert kinds("cos θ")[0] == ("func", "cos", "", "")
    assert kinds("AED")[0] == ("ident", "AED", "", "")               # a face name is a symbol, not a word


@pytest.mark.parametrize("text, latex", [
    ("√3 ≈ 1,73205", r"\sqrt{3} \approx 1{,}73205"),
    ("|N| = √(1² + 1² + 1²)", r"\vert N \vert = \sqrt{{1}^{2} + {1}^{2} + {1}^{2}}"),
    ("I₄ = I₁ (y₄ − y₂)", r"{I}_{4} = {I}_{1} ({y}_{4} - {y}_{2})"),
    ("V · N = 14 > 0 ⇒ x", r"V \cdot N = 14 > 0 \Rightarrow x"),
    ("n̂_M", r"{\hat{n}}_{M}"),
])
def test_latex_of_formulas(text, latex):
    assert to_latex(text) == latex


def test_mathml_of_a_root_and_a_subscript():
    assert to_mathml("√2") == "<math><msqrt><mn>2</mn></msqrt></math>"
    assert to_mathml("N_M") == "<math><msub><mi>N</mi><mi>M</mi></msub></math>"
    assert "<mtext>nhìn thấy</mtext>" in to_mathml("nhìn thấy")


HOSTILE = r"<script>alert(1)</script> & \input{../../secret} \write18{touch x} $ % # _ { } ~ ^ \ "


def test_hostile_text_is_escaped():
    ml = to_mathml(HOSTILE)
    root = ET.fromstring(ml)                          # well-formed: nothing opened that was not closed
    assert "<script" not in ml and not root.findall(".//script")
    assert "".join(root.itertext()).replace(" ", "") == HOSTILE.replace(" ", "")   # shown as written
    tex = escape_tex(HOSTILE)
    assert r"\input" not in tex and r"\write18" not in tex
    assert r"\textbackslash{}input\{../../secret\}" in tex
    for special in "$%#_&":
        assert f"\\{special}" in tex
    math = to_latex(HOSTILE)
    assert r"\input" not in math.replace(r"\text{\textbackslash}", "") and "$" not in math.replace(r"\$", "")


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=60))
def test_any_text_gives_well_formed_mathml(text):
    ET.fromstring(to_mathml(text))


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet=st.sampled_from(list("\\{}$%#&_^~ax1 (),;√₂²")), max_size=40))
def test_tex_escaping_leaves_no_bare_special(text):
    out = escape_tex(text)
    bare = out.replace(r"\textbackslash{}", "").replace(r"\textasciitilde{}", "").replace(r"\textasciicircum{}", "")
    for c in "$%#&_{}":
        bare = bare.replace("\\" + c, "")
    assert not any(c in bare for c in "\\$%#&_^~{}")
