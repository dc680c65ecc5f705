"""Figures of the solution book (solver/report/figures.py): what each topic's figure shows,
checked against values worked out by hand (course/NOTES.md seeds, the problem files' own
comments), and the escaping of untrusted labels in SVG and TikZ (parsed and compiled)."""

from __future__ import annotations

import io
import math
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import time

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from solver import load_problem, solve
from solver.problem import parse_problem
from solver.report.figures import Figure, Mark, figures, label_box, number_label, place_labels, tex_escape, to_svg, to_tikz

PROBLEMS = Path(__file__).resolve().parent.parent / "problems"
SVG = "{http://www.w3.org/2000/svg}"
HOSTILE = r"<script>alert(1)</script> & \input{secret} \write18{touch pwned} $ % # _ { } ~ ^ \ end"
NAME = r"<script>alert(1)</script>&\input{secret}\write18{pw}$%#_{}~^\end"   # a surface name: no space, 64 characters


def figs_of(name: str, lang: str = "vi"):
    return figures(solve(load_problem(PROBLEMS / f"{name}.toml")), lang)


def points(fig: Figure) -> dict:
    """Name → position of every labelled point mark (the name: the label's first line, before
    any " = value")."""
    return {name(m): m.points[0] for m in fig.marks if m.kind == "point" and m.label}


def name(m: Mark) -> str:
    return m.label.split("\n")[0].split(" = ")[0]


def pixel(fig: Figure, xy) -> tuple:
    img = Image.open(io.BytesIO(fig.png)).convert("RGB")
    return img.getpixel((int(xy[0]), int(xy[1])))


def close(a, b, tol=0.51) -> bool:
    return math.dist(a, b) <= tol


# --- back-face: seed 1 (NOTES.md): visible AED, CDE, ABE; hidden BCE, ADCB -----------------------

def test_backface_seed_dashes_exactly_the_edges_of_hidden_faces_only():
    (fig,) = figs_of("backface-pyramid-p555")
    where = points(fig)
    assert set(where) == set("ABCDE")
    # edges of BCE and ADCB not shared with a visible face: only BC (AB, CD, DA, CE, EB are shared)
    dashed = [m for m in fig.marks if m.kind == "segment" and m.style == "hidden"]
    assert len(dashed) == 1
    ends = dashed[0].points
    assert {close(ends[0], where["B"]) or close(ends[0], where["C"]),
            close(ends[1], where["B"]) or close(ends[1], where["C"])} == {True}
    solid = [m for m in fig.marks if m.kind == "segment" and m.style == "solid"]
    assert len(solid) == 7                      # 8 edges of the pyramid, BC dashed
    faces = {m.label for m in fig.marks if m.kind == "label"}
    assert faces == {"AED", "CDE", "ABE"}


def test_backface_visible_faces_are_shaded_in_the_raster():
    (fig,) = figs_of("backface-pyramid-p555")
    centre = next(m.points[0] for m in fig.marks if m.kind == "label" and m.label == "AED")
    assert pixel(fig, centre) != (255, 255, 255)
    assert fig.png is not None and Image.open(io.BytesIO(fig.png)).size == (fig.width, fig.height)


def test_backface_caption_names_the_eye_in_each_language():
    (vi,) = figs_of("backface-pyramid-p555", "vi")
    (en,) = figs_of("backface-pyramid-p555", "en")
    assert "P(5; 5; 5)" in vi.caption and "nét đứt" in vi.caption
    assert "P(5, 5, 5)" in en.caption and "dashed" in en.caption
    assert "AED" in vi.alt and "BCE" in vi.alt


# --- Gouraud: seed 3, the rectangle at P(0.5, 0.5) ----------------------------------------------

@pytest.mark.parametrize("lang, text", [("vi", "y = 0,5"), ("en", "y = 0.5")])
def test_gouraud_rectangle_scan_line_through_P(lang, text):
    (fig,) = figs_of("gouraud-rectangle", lang)
    where = points(fig)
    line = next(m for m in fig.marks if m.kind == "segment" and m.label.startswith("y ="))
    assert line.label == text
    (x0, y0), (x1, y1) = line.points
    assert y0 == y1 and abs(y0 - where["P"][1]) < 1e-9
    # by hand: y = 0.5 cuts AD at (0, 0.5) and BC at (1, 0.5); P is their midpoint,
    # and halfway between A (y = 0) and D (y = 1)
    assert abs(where["I₄"][0] - where["A"][0]) < 1e-9 and abs(where["I₅"][0] - where["B"][0]) < 1e-9
    assert close(where["P"], ((where["I₄"][0] + where["I₅"][0]) / 2, where["I₄"][1]), 1e-9)
    assert abs(where["P"][1] - (where["A"][1] + where["D"][1]) / 2) < 1e-9
    assert x0 < where["I₄"][0] and x1 > where["I₅"][0]
    assert text in fig.caption


def test_gouraud_several_points_one_label_per_shared_end():
    (fig,) = figs_of("gouraud-mesh-mean")        # P and Q on the same scan line y = 1
    ends = [m for m in fig.marks if m.kind == "point" and name(m) in ("I₄", "I₅")]
    assert sorted(name(m) for m in ends) == ["I₄", "I₅"]


# --- Phong ------------------------------------------------------------------------------------

def test_phong_point_given_P_Q_on_the_scan_line():
    (fig,) = figs_of("phong-quad", "en")
    w = points(fig)
    # square 0…4, M(1, 1): the scan line y = 1 cuts AD at P(0, 1) and BC at Q(4, 1)
    assert abs(w["P"][0] - w["A"][0]) < 1e-9 and abs(w["Q"][0] - w["B"][0]) < 1e-9
    assert abs(w["P"][1] - w["M"][1]) < 1e-9 and abs(w["Q"][1] - w["M"][1]) < 1e-9
    assert abs(w["M"][0] - (w["P"][0] + (w["Q"][0] - w["P"][0]) / 4)) < 1e-9
    assert any(m.label == "y = 1" for m in fig.marks)


def test_phong_segment_ratios_places_P_Q_M_by_the_weights():
    (fig,) = figs_of("phong-segment-ratios", "en")
    w = points(fig)
    # by hand (the file's comment): m = 1/2, n = 1/4, x = 1/3 (weights of A, B, P)
    lerp = lambda t, a, b: (t * a[0] + (1 - t) * b[0], t * a[1] + (1 - t) * b[1])  # noqa: E731
    P, Q = lerp(0.5, w["A"], w["D"]), lerp(0.25, w["B"], w["C"])
    assert close(w["P"], P, 1e-6) and close(w["Q"], Q, 1e-6)
    assert close(w["M"], lerp(1 / 3, P, Q), 1e-6)
    # P and Q are not on one scan line: the segment PQ is drawn, no "y = …" label
    assert not any(m.label.startswith("y =") for m in fig.marks)


# --- Lambert ----------------------------------------------------------------------------------

def test_lambert_normal_and_light_arrows_from_one_point():
    (fig,) = figs_of("lambert-abc")
    arrows = {m.label: m for m in fig.marks if m.kind == "arrow"}
    assert set(arrows) == {"N", "L"}
    assert arrows["N"].points[0] == arrows["L"].points[0]
    # seed 2: cos θ = (7 + √2)/9 ≈ 0.935 > 0, so the arrows make an acute angle and are not
    # parallel (θ ≈ 20.8°): in the picture too, the angle between them is under 90°
    (a, n), (_, l) = arrows["N"].points, arrows["L"].points
    u, v = (n[0] - a[0], n[1] - a[1]), (l[0] - a[0], l[1] - a[1])
    assert u[0] * v[0] + u[1] * v[1] > 0 and abs(u[0] * v[1] - u[1] * v[0]) > 1
    assert set(points(fig)) == {"A", "B", "C"}


def test_lambert_collinear_face_has_no_normal():
    (fig,) = figs_of("lambert-collinear-face")
    assert not any(m.kind == "arrow" and m.label == "N" for m in fig.marks)
    assert "suy biến" in fig.caption


# --- depth buffer: zbuffer-two-rectangles worked by hand -----------------------------------------

def _cells(fig: Figure) -> dict:
    """(x, y) → cell label, from the axis numbers in the margins (columns below, rows left)."""
    labels = [m for m in fig.marks if m.kind == "label"]
    bottom = max(m.points[0][1] for m in labels if m.label.isdigit())
    cols = {int(m.label): m.points[0][0] for m in labels if m.label.isdigit() and m.points[0][1] == bottom}
    left = min(m.points[0][0] for m in labels if m.label.isdigit())
    rows = {int(m.label): m.points[0][1] for m in labels if m.label.isdigit() and m.points[0][0] == left}
    out = {}
    for m in labels:
        for x, cx in cols.items():
            for y, cy in rows.items():
                if close(m.points[0], (cx, cy), 1e-6) and not m.label.isdigit():
                    out[(x, y)] = m.label
    return out


def test_zbuffer_cells_show_owner_and_depth():
    (fig,) = figs_of("zbuffer-two-rectangles", "vi")
    cells = _cells(fig)
    # P: the square z = 5 over [0, 2]²; Q: the plane z = x + y over [1, 3]²; nearer (smaller) wins
    assert cells[(0, 0)] == "P\n5" and cells[(1, 1)] == "Q\n2" and cells[(2, 2)] == "Q\n4"
    assert cells[(2, 0)] == "P\n5" and cells[(3, 3)] == "Q\n6"
    assert cells[(3, 0)] == "nền\n∞" and cells[(0, 3)] == "nền\n∞"
    asked = [m for m in fig.marks if m.kind == "polygon" and m.style == "bold"]
    assert len(asked) == 3                     # pixels (1, 1), (2, 2), (3, 0)
    (en,) = figs_of("zbuffer-two-rectangles", "en")
    assert _cells(en)[(3, 0)] == "bg\n∞"


def test_zbuffer_cell_colours_follow_the_owner():
    (fig,) = figs_of("zbuffer-two-rectangles")
    centre = {}
    for m in fig.marks:
        if m.kind == "label" and "\n" in m.label:
            centre.setdefault(m.label.split("\n")[0], []).append(m.points[0])
    q = {pixel(fig, c) for c in centre["Q"]}
    p = {pixel(fig, c) for c in centre["P"]}
    assert len(q) == 1 and len(p) == 1 and q != p
    assert {pixel(fig, c) for c in centre["nền"]} == {(255, 255, 255)}


def test_zbuffer_large_grid_has_a_legend_not_names():
    (fig,) = figs_of("zbuffer-three-triangles-16")
    names = {m.label for m in fig.marks if m.kind == "label" and not m.label.isdigit()} - {"x", "y"}
    assert names == {"T1", "T2", "T3"}         # the legend only: no name in 256 cells


def test_zbuffer_asked_pixel_outside_the_raster_is_in_the_grid():
    (fig,) = figs_of("zbuffer-slides-increments")   # raster y = 1 … 1, pixel (1, 2) asked too
    cells = _cells(fig)
    assert cells[(1, 2)] == "S" and cells[(1, 1)] == "S\n4,5"   # z = (12 − 1 − 2)/2 = 4.5


# --- depth sort: the slides' scene (average z: G 10, T 6, S 5) ------------------------------------

def test_depthsort_projection_names_and_order_and_side_view():
    xy, side = figs_of("depthsort-slides-scene")
    order = {m.label for m in xy.marks if m.kind == "label"}
    assert order == {"G (1)", "T (2)", "S (3)"}
    assert side.png is None
    assert {m.label for m in side.marks if m.kind == "label" and m.style == "bold"} == {"G", "T", "S"}
    # the side view: z grows to the right, and G (z = 10) lies right of S (z 4 … 6)
    g = next(m for m in side.marks if m.kind == "label" and m.label == "G").points[0][0]
    s = next(m for m in side.marks if m.kind == "label" and m.label == "S").points[0][0]
    assert g > s


def test_a_cache_renders_each_picture_once_for_both_languages():
    solution = solve(load_problem(PROBLEMS / "gouraud-rectangle.toml"))
    cache: dict = {}
    (vi,) = figures(solution, "vi", cache)
    kept = dict(cache)
    (en,) = figures(solution, "en", cache)
    assert all(cache[k] is kept[k] for k in kept)            # the render (and picture) reused
    assert sum(1 for k in cache if len(k) == 3) == 1         # one frame: (id, path, figure)
    assert vi.png == figures(solution, "vi")[0].png
    # only the labels with a decimal differ (by hand: I₅ = 11/2, I_P = 23/4)
    assert {m.label for m in en.marks} - {m.label for m in vi.marks} == {"y = 0.5", "I₅ = 5.5", "P\nI = 5.75"}


ENGLISH = re.compile(r"\b(the|and|of|with|scan|line|face|faces|edge|edges|pixel|grid|view|eye|polygon|"
                     r"visible|hidden|shading|light|normal|side|order|none|bg)\b", re.IGNORECASE)


@pytest.mark.parametrize("file", sorted(p.name for p in PROBLEMS.glob("*.toml")))
def test_every_bundled_problem_has_well_formed_figures(file):
    solution = solve(load_problem(PROBLEMS / file))
    for lang in ("vi", "en"):
        for fig in figures(solution, lang):
            root = ET.fromstring(to_svg(fig))
            assert root.attrib["width"] == str(fig.width) and fig.caption and fig.alt
            if fig.png is not None:
                assert Image.open(io.BytesIO(fig.png)).size == (fig.width, fig.height)
            for m in fig.marks:
                assert m.kind in ("point", "segment", "arrow", "polygon", "label") and m.points
                assert all(math.isfinite(c) for p in m.points for c in p)
            if lang == "vi":
                words = " ".join([fig.caption, fig.alt] + [m.label for m in fig.marks])
                assert not ENGLISH.search(words), ENGLISH.search(words)


def test_no_figure_for_vectors():
    assert figs_of("vectors-slides-operations") == ()


# --- labels: numbers and placement -----------------------------------------------------------------

@pytest.mark.parametrize("x, vi, en", [
    (sp.Rational(1, 2), "0,5", "0.5"), (sp.Rational(-9, 2), "−4,5", "−4.5"), (sp.Integer(7), "7", "7"),
    (sp.Rational(1, 3), "0,3333", "0.3333"), (sp.sqrt(2), "1,414", "1.414"), (0.25, "0,25", "0.25")])
def test_number_label(x, vi, en):
    assert number_label(x, "vi") == vi and number_label(x, "en") == en


def test_place_labels_moves_a_colliding_label():
    a = Mark("point", ((100.0, 100.0),), "S", anchor="ne")
    b = Mark("point", ((104.0, 100.0),), "C", anchor="ne")
    placed = place_labels([a, b])
    # two points 4 px apart: the labels go to opposite sides (S to the left, C to the right),
    # each nearer its own point than the other one
    assert placed[0].anchor != placed[1].anchor
    boxes = [label_box(m) for m in placed]
    assert boxes[0][2] <= boxes[1][0] or boxes[1][2] <= boxes[0][0] or boxes[0][3] <= boxes[1][1] \
        or boxes[1][3] <= boxes[0][1]
    assert boxes[0][2] <= 100 and boxes[1][0] >= 104


# --- escaping: SVG parsed, TikZ compiled -----------------------------------------------------------

def hostile_problem():
    return parse_problem(f'''
id = "hostile"
topic = "zbuffer"
title = {{ vi = "x", en = "x" }}
[given]
surfaces = {{ {_toml_str(NAME)} = [[0, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1]] }}
raster = {{ x = [0, 1], y = [0, 1] }}
''')


def _toml_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def test_svg_escapes_a_hostile_surface_name():
    (fig,) = figures(solve(hostile_problem()), "en")
    svg = to_svg(fig)
    root = ET.fromstring(svg)                  # well-formed XML
    assert root.tag == f"{SVG}svg"
    assert not any(el.tag.endswith("script") for el in root.iter())
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert any(t.startswith(NAME[:11] + "…") for t in texts)     # a figure's label is cut to 12 characters
    hrefs = [v for el in root.iter() for k, v in el.attrib.items() if k.endswith("href")]
    assert hrefs and all(h.startswith("data:image/png;base64,") for h in hrefs)


def test_svg_of_a_figure_with_hostile_alt_and_label():
    fig = Figure(None, 100, 50, (Mark("label", ((10, 10),), HOSTILE + "\x00\x07"),), HOSTILE, HOSTILE)
    root = ET.fromstring(to_svg(fig))
    assert root.attrib["aria-label"] == HOSTILE
    assert "".join(root.find(f"{SVG}title").itertext()) == HOSTILE


def test_tikz_refuses_an_unsafe_picture_path():
    (fig,) = figs_of("gouraud-rectangle")
    with pytest.raises(ValueError):
        to_tikz(fig, r"x}\input{secret", 8.0)
    tikz = to_tikz(fig, "fig/gouraud-rectangle.png", 8.0)
    assert r"\includegraphics[width=8.0000cm]{fig/gouraud-rectangle.png}" in tikz


def test_tex_escape_leaves_no_active_character():
    out = tex_escape(HOSTILE + "\n₄")
    assert out.endswith(r"\\\textsubscript{4}")
    known = (r"\\(textbackslash|textasciitilde|textasciicircum|textless|textgreater|textbar|textquotedbl)\{\}"
             r"|\\[{}$&%#_]|\{\[\}|\{\]\}|\\\\|\\textsubscript\{4\}")
    assert not any(c in re.sub(known, "", out) for c in "\\{}$&%#_~^")


@pytest.mark.skipif(shutil.which("lualatex") is None or shutil.which("pdftotext") is None,
                    reason="needs lualatex and pdftotext (texlive-luatex, poppler-utils)")
def test_tikz_compiles_every_topic_and_prints_a_hostile_label_literally(tmp_path):
    """One LuaLaTeX run (no shell escape) of a figure per topic and of the hostile one: it
    compiles, the labels read back as written, nothing is input or executed."""
    figs = list(figures(solve(hostile_problem()), "en"))
    pieces = [NAME[i:i + 11] for i in range(0, len(NAME), 11)]     # a label is cut to 12 characters: the name in pieces
    figs.append(Figure(None, 300, 160, tuple(Mark("label", ((10, 12 + 24 * k),), p) for k, p in enumerate(pieces)),
                       "", ""))
    for name in ("backface-pyramid-p555", "zbuffer-two-rectangles", "depthsort-slides-scene", "gouraud-rectangle",
                 "phong-quad", "lambert-abc"):
        figs += figs_of(name)
    parts = []
    for k, fig in enumerate(figs):
        if fig.png is not None:
            (tmp_path / f"f{k}.png").write_bytes(fig.png)
        parts.append(to_tikz(fig, f"f{k}.png", 8.0) + "\n\n")
    (tmp_path / "secret.tex").write_text("SECRETCONTENTS", encoding="utf-8")
    doc = "\n".join([r"\documentclass{article}", r"\usepackage{fontspec}", r"\usepackage{tikz}",
                     r"\begin{document}", *parts, r"\end{document}"])
    (tmp_path / "t.tex").write_text(doc, encoding="utf-8")
    run = subprocess.run(["lualatex", "-no-shell-escape", "-interaction=nonstopmode", "-halt-on-error", "t.tex"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-2000:]
    text = subprocess.run(["pdftotext", "-layout", "t.pdf", "-"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60).stdout
    assert all(p in text.replace(" ", "") for p in pieces) and NAME[:11] + "…" in text.replace(" ", "")
    assert "SECRETCONTENTS" not in text
    assert not (tmp_path / "pwned").exists() and not (tmp_path / "touch_pwned").exists()
    for label in ("y = 0,5", "I4", "I5", "G (1)", "T (2)", "S (3)", "AED", "nền"):
        assert label in text, label


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=60))
def test_any_label_is_well_formed_svg_and_prints_as_written(label):
    one_line = label.replace("\n", " ").replace("\r", " ")
    fig = Figure(None, 100, 50, (Mark("label", ((10, 10),), one_line), Mark("point", ((5, 5),), one_line)),
                 one_line, one_line)
    root = ET.fromstring(to_svg(fig))
    shown = one_line if len(one_line) <= 12 else one_line[:11] + "…"      # a label's line is cut to 12 characters
    kept = "".join(ch for ch in shown if ch == "\t" or 0x20 <= ord(ch) <= 0xD7FF or 0xE000 <= ord(ch) <= 0xFFFD
                   or ord(ch) >= 0x10000)
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert texts == ([kept, kept] if one_line else [])        # an empty label draws no text
    assert not any(el.tag.endswith("script") or el.tag.endswith("foreignObject") for el in root.iter())


TEX_KNOWN = re.compile(r"\\(textbackslash|textasciitilde|textasciicircum|textless|textgreater|textbar|"
                       r"textquotedbl)\{\}|\\[{}$&%#_]|\{\[\}|\{\]\}|\\\\|\\textsubscript\{\d\}")


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=60))
def test_any_label_leaves_tex_nothing_to_execute(label):
    out = TEX_KNOWN.sub("", tex_escape(label))
    assert not any(c in out for c in "\\{}$&%#_~^")
    assert not any(ord(c) < 32 or ord(c) == 127 for c in out)


def test_a_large_depth_buffer_figure_is_bounded():
    """64 x 64 pixels (the largest raster a problem file may ask for, README "Limits"): colours
    and a legend, no mark per cell, in bounded time (a generous bound, the best of three tries
    on fresh caches)."""
    problem = parse_problem('''
id = "large"
topic = "zbuffer"
title = { vi = "x", en = "x" }
[given]
surfaces = { A = [[0, 0, 1], [62, 0, 1], [62, 48, 3]], B = [[6, 3, 2], [63, 63, 0], [0, 63, 5]] }
raster = { x = [0, 63], y = [0, 63] }
''')
    solution = solve(problem, exact=False)
    figures(solution, "en")                          # warm-up: imports, compiled kernels
    elapsed = []
    for _ in range(3):
        start = time.perf_counter()
        (fig,) = figures(solution, "en", {})
        elapsed.append(time.perf_counter() - start)
    assert min(elapsed) < 3.0, f"{min(elapsed):.2f} s"
    assert len(fig.marks) < 200 and max(fig.width, fig.height) < 1000
    assert {m.label for m in fig.marks if m.kind == "label" and not m.label.isdigit()} == {"A", "B", "x", "y"}
