"""Figures' labels are readable: no label box crosses a drawn line (an outline, an edge, an arrow,
a scan line, a grid line) or another label, on every bundled problem and 20 seeded variants of
each, in both languages; and the boxes the placement works with hold the text Chromium draws."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from solver import load_problem, solve
from solver.report.figures import Mark, figures, label_box, leader, place_labels, to_svg

from pages import VARIANTS_PER_PROBLEM, bundled_and_variants

PROBLEMS = sorted((Path(__file__).resolve().parent.parent / "problems").glob("*.toml"))


def drawn_lines(marks) -> list:
    """Every line a figure draws, from its marks (not from the code under test)."""
    out = []
    for m in marks:
        if m.kind in ("segment", "arrow"):
            out.append((m.points[0], m.points[-1]))
        elif m.kind == "polygon":
            out += [(m.points[k], m.points[(k + 1) % len(m.points)]) for k in range(len(m.points))]
    return out


def crosses(seg, box, inset: float = 0.5) -> bool:
    """Whether segment ``seg`` passes through the inside of ``box``: sampled densely (a plain
    check, independent of the clipping the figures use)."""
    (x0, y0), (x1, y1) = seg
    n = max(2, int(math.hypot(x1 - x0, y1 - y0) * 2))
    t = np.linspace(0.0, 1.0, n + 1)
    xs, ys = x0 + (x1 - x0) * t, y0 + (y1 - y0) * t
    return bool(np.any((xs > box[0] + inset) & (xs < box[2] - inset) & (ys > box[1] + inset) & (ys < box[3] - inset)))


def overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def clashes(fig, boxes=None) -> list:
    """Every (label, what it runs into) of a figure: a drawn line, another label, or a leader
    line running through another label."""
    labelled = [m for m in fig.marks if m.label]
    boxes = boxes or [label_box(m) for m in labelled]
    lines = drawn_lines(fig.marks)
    out = []
    for i, (m, box) in enumerate(zip(labelled, boxes)):
        near = [s for s in lines if _near(s, box)]
        out += [(m.label, "line", s) for s in near if crosses(s, box)]
        out += [(m.label, "label", n.label) for n, b in zip(labelled[i + 1:], boxes[i + 1:]) if overlap(box, b)]
        line = leader(m)
        if line:
            out += [(m.label, "leader through", n.label) for n, b in zip(labelled, boxes) if n is not m and crosses(line, b)]
    return out


def _near(seg, box) -> bool:
    (x0, y0), (x1, y1) = seg
    return min(x0, x1) < box[2] and max(x0, x1) > box[0] and min(y0, y1) < box[3] and max(y0, y1) > box[1]


def _family(path: Path) -> list:
    """The bundled problem and its seeded variants."""
    stem = load_problem(path).id
    return [p for p in bundled_and_variants() if p.id == stem or p.id.startswith(stem + "@")]


@pytest.mark.parametrize("path", PROBLEMS, ids=[p.stem for p in PROBLEMS])
def test_no_label_crosses_a_line_or_another_label(path):
    problems = _family(path)
    assert len(problems) <= VARIANTS_PER_PROBLEM + 1
    for problem in problems:
        solution, cache = solve(problem), {}
        for lang in ("vi", "en"):
            for k, fig in enumerate(figures(solution, lang, cache)):
                found = clashes(fig)
                assert not found, f"{problem.id} figure {k + 1} ({lang}): {found[:3]}"


# --- the placement on hand-made marks -------------------------------------------------------------

def test_a_label_leaves_the_side_where_a_line_runs():
    # a vertex at (100, 100) with an edge going up and right: the label's first choice, "ne",
    # would sit on the edge; any other side is free
    edge = Mark("segment", ((100.0, 100.0), (160.0, 40.0)))
    vertex = Mark("point", ((100.0, 100.0),), "A", anchor="ne")
    placed = place_labels([edge, vertex])[1]
    assert placed.anchor != "ne" and placed.at is None and not crosses(edge.points, label_box(placed))


def test_a_label_with_no_free_side_gets_a_leader_line():
    # a vertex with 8 edges around it (every 45°, 40 px long): no side near it is free, so the
    # label moves past the edges' ends and a leader line joins it to its point
    p = (200.0, 200.0)
    spokes = [Mark("segment", (p, (p[0] + 40 * math.cos(k * math.pi / 4), p[1] + 40 * math.sin(k * math.pi / 4))))
              for k in range(8)]
    spokes += [Mark("segment", (p, (p[0] + 40 * math.cos((k + 0.5) * math.pi / 4),
                                    p[1] + 40 * math.sin((k + 0.5) * math.pi / 4)))) for k in range(8)]
    placed = place_labels(spokes + [Mark("point", (p,), "E", anchor="n")])[-1]
    box = label_box(placed)
    assert not any(crosses(s.points, box) for s in spokes)
    line = leader(placed)
    assert line is not None and line[0] == p and math.dist(p, line[1]) > 30


def test_a_cell_label_stays_in_its_cell_beside_a_line_through_its_middle():
    cell = (0.0, 0.0, 80.0, 80.0)
    outline = Mark("segment", ((40.0, -10.0), (40.0, 90.0)), style="dashed")    # through the middle
    label = Mark("label", ((40.0, 40.0),), "T1\n3", anchor="c", room=(2.0, 2.0, 78.0, 78.0))
    placed = place_labels([outline, label])[1]
    box = label_box(placed)
    assert cell[0] <= box[0] and box[2] <= cell[2] and cell[1] <= box[1] and box[3] <= cell[3]
    assert not crosses(outline.points, box) and leader(placed) is None


def test_labels_on_a_canvas_stay_on_it():
    at_edge = Mark("point", ((95.0, 5.0),), "Q", anchor="ne")
    placed = place_labels([at_edge], bounds=(0, 0, 100, 100))[0]
    x0, y0, x1, y1 = label_box(placed)
    assert x0 >= 0 and y0 >= 0 and x1 <= 100 and y1 <= 100


# --- the boxes hold what Chromium draws ----------------------------------------------------------------

from test_report_html import browser  # noqa: E402,F401 - the shared browser fixture

TEXT_BOXES = """() => Array.from(document.querySelectorAll('svg')).map(svg =>
    Array.from(svg.querySelectorAll('text')).map(t => { const b = t.getBBox();
        return [b.x, b.y, b.x + b.width, b.y + b.height]; }))"""


def test_chromium_draws_each_label_inside_its_box_and_clear_of_lines(browser, tmp_path):  # noqa: F811
    figs = []
    for path in PROBLEMS:
        solution, cache = solve(load_problem(path)), {}
        for lang in ("vi", "en"):
            figs += [(path.stem, lang, f) for f in figures(solution, lang, cache)]
    page_file = tmp_path / "figures.html"
    page_file.write_text("<!DOCTYPE html><html><head><meta charset='utf-8'></head><body>"
                         + "".join(f"<div>{to_svg(f)}</div>" for _, _, f in figs) + "</body></html>", encoding="utf-8")
    page = browser.new_page()
    page.goto(page_file.as_uri(), wait_until="load")
    drawn = page.evaluate(TEXT_BOXES)
    page.close()
    assert len(drawn) == len(figs)
    for (name, lang, fig), real in zip(figs, drawn):
        labelled = [m for m in fig.marks if m.label]
        assert len(real) == len(labelled), name
        for m, r, b in zip(labelled, real, (label_box(m) for m in labelled)):
            # the glyphs' box (ascent to descent) may reach a pixel past the estimated line box
            assert b[0] - 1 <= r[0] and r[2] <= b[2] + 1 and b[1] - 2 <= r[1] and r[3] <= b[3] + 2, \
                (name, lang, m.label, r, b)
        found = clashes(fig, [(r[0] + 1, r[1] + 2, r[2] - 1, r[3] - 2) for r in real])
        assert not found, (name, lang, found[:3])
