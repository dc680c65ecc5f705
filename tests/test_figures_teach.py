"""What the figures teach (issue 18): the depth sort's side view is the plane where two polygons
cross, the eye inside a cube is drawn from outside with every face's normal and verdict, a
Gouraud figure carries the intensities, a face turned to the eye but covered is not drawn over
the face in front of it, and every Vietnamese figure text keeps to the lecture's words. Values
are worked out by hand from the problem files (their comments say how)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from solver import load_problem, solve
from solver.report.figures import Mark, figures

from pages import VARIANTS_PER_PROBLEM, problem_names, unknown_words
from solver.grading.variants import make_variant

PROBLEMS = Path(__file__).resolve().parent.parent / "problems"


def figs_of(name: str, lang: str = "vi"):
    return figures(solve(load_problem(PROBLEMS / f"{name}.toml")), lang)


def named(fig) -> dict:
    """Name (the label's first line, before " = ") → the point mark."""
    return {m.label.split("\n")[0].split(" = ")[0]: m for m in fig.marks if m.kind == "point" and m.label}


# --- the depth sort's side view -------------------------------------------------------------------

def _side_scale(fig):
    """Maps (z, a) → figure (x, y) from the side view's tick labels (two z ticks, two a ticks)."""
    ticks = [m for m in fig.marks if m.kind == "label" and m.style == "thin" and m.anchor in ("s", "w")
             and m.label.replace("−", "-").replace(",", ".").lstrip("-").replace(".", "", 1).isdigit()]
    zs = sorted((float(m.label.replace("−", "-").replace(",", ".")), m.points[0][0]) for m in ticks if m.anchor == "s")
    as_ = sorted((float(m.label.replace("−", "-").replace(",", ".")), m.points[0][1]) for m in ticks if m.anchor == "w")
    (z0, x0), (z1, x1) = zs[0], zs[-1]
    (a0, y0), (a1, y1) = as_[0], as_[-1]
    return lambda z, a: (x0 + (z - z0) * (x1 - x0) / (z1 - z0), y0 + (a - a0) * (y1 - y0) / (a1 - a0))


def test_depthsort_piercing_side_view_is_the_plane_of_the_piercing():
    # by hand: P rises from z = 1 (y = 1) to z = 5 (y = 3) and is flat in x; Q is the plane z = 2.
    # Seen along x (the (y, z) plane) P is the segment (z, y) = (1, 1) – (5, 3), Q the segment
    # z = 2, y = 0 … 4: they cross at z = 2, y = 3/2. Seen along y, P would be a rectangle
    # around Q's segment: no crossing to see.
    _, side = figs_of("depthsort-piercing")
    assert "(y theo z)" in side.caption
    assert any(m.kind == "arrow" and m.label == "y" for m in side.marks)
    at = _side_scale(side)
    P, Q = [m for m in side.marks if m.kind == "polygon"][:2]
    assert {tuple(round(c, 6) for c in p) for p in P.points} == {tuple(round(c, 6) for c in at(1, 1)),
                                                                  tuple(round(c, 6) for c in at(5, 3))}
    assert {tuple(round(c, 6) for c in p) for p in Q.points} == {tuple(round(c, 6) for c in at(2, 0)),
                                                                  tuple(round(c, 6) for c in at(2, 4))}
    # P's segment passes through (z, y) = (2, 3/2), on Q's
    (px0, py0), (px1, py1) = at(1, 1), at(5, 3)
    cx, cy = at(2, 1.5)
    assert abs((px1 - px0) * (cy - py0) - (py1 - py0) * (cx - px0)) < 1e-6


def _spans(poly: Mark, y: float):
    """The x range where the outline ``poly`` meets the horizontal line at ``y`` (None: misses)."""
    xs = []
    pts = poly.points
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        if min(y0, y1) <= y <= max(y0, y1):
            xs += [x0, x1] if y0 == y1 else [x0 + (y - y0) * (x1 - x0) / (y1 - y0)]
    return (min(xs), max(xs)) if xs else None


@pytest.mark.parametrize("seed", range(VARIANTS_PER_PROBLEM + 1))
def test_the_side_view_shows_the_two_polygons_swap_depth(seed):
    # in the side view (z across, nearer to the left), P is wholly nearer than Q at some height
    # and wholly farther at another: the picture shows them crossing (the problem and 20 variants)
    variant = load_problem(PROBLEMS / "depthsort-piercing.toml")
    variant = make_variant(variant, seed) if seed else variant
    _, side = figures(solve(variant), "en")
    P, Q = [m for m in side.marks if m.kind == "polygon"][:2]
    ys = sorted({p[1] for p in P.points + Q.points})
    ys += [(a + b) / 2 for a, b in zip(ys, ys[1:])]
    order = set()
    for y in ys:
        p, q = _spans(P, y), _spans(Q, y)
        if p and q:
            order |= {"P first"} if p[1] < q[0] - 1e-6 else ({"Q first"} if q[1] < p[0] - 1e-6 else set())
    assert order == {"P first", "Q first"}, variant.id


# --- the eye inside the cube -------------------------------------------------------------------------

def _inside(p, hull) -> bool:
    """Whether p is inside the convex hull of ``hull`` (2D, gift wrapping)."""
    pts = sorted(set(hull))
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for q in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    for q in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    ring = lower[:-1] + upper[:-1]
    return all(cross(ring[k], ring[(k + 1) % len(ring)], p) > 0 for k in range(len(ring)))


@pytest.mark.parametrize("lang, verdict", [("vi", "bị khuất"), ("en", "hidden")])
def test_the_eye_inside_the_cube_is_drawn_from_outside_with_normals_and_verdicts(lang, verdict):
    # by hand (the file): the eye (1/2, 1/2, 1/2) is inside the unit cube; every face's V·N = −1/2:
    # all six hidden. V = P − v₁ runs from each face's first vertex (X, O, Y, O, Z, O) to the eye.
    (fig,) = figs_of("backface-cube-eye-inside", lang)
    where = named(fig)
    corners = ["O", "X", "Y", "Z", "XY", "XZ", "YZ", "XYZ"]
    assert set(corners) | {"P"} == set(where)
    eye = where["P"].points[0]
    assert _inside(eye, [where[n].points[0] for n in corners])
    normals = [m for m in fig.marks if m.kind == "arrow" and m.style == "bold"]
    assert sorted(m.label for m in normals) == sorted(f"{F}\n{verdict}" for F in
                                                      ("x=1", "x=0", "y=1", "y=0", "z=1", "z=0"))
    views = [m for m in fig.marks if m.kind == "arrow" and m.style == "thin"]
    assert all(math.dist(m.points[-1], eye) < 1e-9 for m in views)
    starts = {n for n in corners for m in views if math.dist(m.points[0], where[n].points[0]) < 1e-9}
    assert starts == {"X", "O", "Y", "Z"}
    edges = [m for m in fig.marks if m.kind == "segment"]
    assert len(edges) == 12 and all(m.style == "hidden" for m in edges)     # no face is seen


def test_each_normal_points_out_of_the_cube():
    # outward normals: each arrow's tip is farther from the projected eye (the cube's middle) than
    # its base, for the four side faces (x = 0, 1, y = 0, 1) seen across the view
    (fig,) = figs_of("backface-cube-eye-inside", "en")
    eye = named(fig)["P"].points[0]
    for m in fig.marks:
        if m.kind == "arrow" and m.style == "bold" and m.label.split("\n")[0][0] in "xy":
            assert math.dist(m.points[1], eye) > math.dist(m.points[0], eye), m.label


# --- Gouraud: the intensities ----------------------------------------------------------------------------

@pytest.mark.parametrize("lang, labels", [
    # by hand: I_A = 8, I_B = 9, I_C = 2, I_D = 4 (given); y = 1/2: I₄ = (8 + 4)/2 = 6 on AD,
    # I₅ = (9 + 2)/2 = 11/2 on BC, P halfway: (6 + 11/2)/2 = 23/4
    ("vi", {"A\nI = 8", "B\nI = 9", "C\nI = 2", "D\nI = 4", "I₄ = 6", "I₅ = 5,5", "P\nI = 5,75"}),
    ("en", {"A\nI = 8", "B\nI = 9", "C\nI = 2", "D\nI = 4", "I₄ = 6", "I₅ = 5.5", "P\nI = 5.75"}),
])
def test_gouraud_rectangle_shows_every_intensity(lang, labels):
    (fig,) = figs_of("gouraud-rectangle", lang)
    assert {m.label for m in fig.marks if m.kind == "point"} == labels


def test_gouraud_vertex_intensities_from_the_normals():
    # by hand (the file): A = B = C = 11/2, D = 9/2; P = 79/16 = 4.9375
    (fig,) = figs_of("gouraud-normals-bilinear", "en")
    labels = {m.label for m in fig.marks if m.kind == "point"}
    assert {"A\nI = 5.5", "B\nI = 5.5", "C\nI = 5.5", "D\nI = 4.5", "P\nI = 4.9375"} <= labels


def test_gouraud_mesh_vertices_and_both_points():
    # by hand (the file): A = D = 5, B = C = 9/2; P(1, 1) = 19/4, Q(1/2, 1) = 39/8 = 4.875
    (fig,) = figs_of("gouraud-mesh-mean", "en")
    labels = {m.label for m in fig.marks if m.kind == "point"}
    assert {"A\nI = 5", "D\nI = 5", "B\nI = 4.5", "C\nI = 4.5", "P\nI = 4.75", "Q\nI = 4.875"} <= labels


# --- back-face: a face turned to the eye but covered -------------------------------------------------------

def _in_triangle(p, a, b, c) -> bool:
    def s(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
    d = [s(a, b, p), s(b, c, p), s(c, a, p)]
    return all(x > 1 for x in d) or all(x < -1 for x in d)


@pytest.mark.parametrize("lang", ["vi", "en"])
def test_the_hidden_base_is_not_drawn_over_AED(lang):
    # by hand (the file): the eye (5, 5, 5) is above the base plane y = 0; the base CMAD, listed
    # outward, has N = CM × CD = (0, −1, 0) and V·N = (6, 5, 5)·(0, −1, 0) = −5 < 0: hidden, and it
    # lies below AED as the eye sees it (AED: V·N = 14, visible): no solid line and no base label
    # inside AED's triangle, the base's edge C–M–A dashed where it runs behind AED
    (fig,) = figs_of("backface-degenerate-face", lang)
    w = {n: m.points[0] for n, m in named(fig).items()}
    A, E, D = w["A"], w["E"], w["D"]
    for m in fig.marks:
        if m.kind == "segment" and m.style == "solid":
            for t in (0.25, 0.5, 0.75):
                p = tuple(m.points[0][k] + t * (m.points[1][k] - m.points[0][k]) for k in (0, 1))
                assert not _in_triangle(p, A, E, D), m
    assert not [m for m in fig.marks if m.label == "CMAD" and _in_triangle(m.points[0], A, E, D)]
    hidden_words = {"vi": "mặt khuất: CMAD", "en": "hidden faces: CMAD"}[lang]
    assert hidden_words in fig.alt, fig.alt
    behind = [m for m in fig.marks if m.kind == "segment" and m.style == "hidden"]
    assert any(_in_triangle(((m.points[0][0] + m.points[1][0]) / 2, (m.points[0][1] + m.points[1][1]) / 2), A, E, D)
               for m in behind)
    # AED's own label is on AED
    (aed,) = [m for m in fig.marks if m.label == "AED"]
    assert _in_triangle(aed.points[0], A, E, D)


# --- Vietnamese words --------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.toml")), ids=lambda p: p.stem)
def test_every_vietnamese_figure_text_keeps_to_the_word_list(path):
    problem = load_problem(path)
    names = problem_names(problem)
    bad = []
    for fig in figures(solve(problem), "vi"):
        for text in [fig.caption, fig.alt] + [m.label for m in fig.marks if m.label]:
            bad += unknown_words(text, names)
    assert not bad, bad


# --- Lambert: the light's arrow points to the light ----------------------------------------------------------

def _light_arrows(fig):
    return [m for m in fig.marks if m.kind == "arrow" and any(k.strip().startswith("L") for k in m.label.split(","))]


def _sun_centres(fig) -> list:
    """The middles of the small circles (12-point polygons) drawn as the lights' signs."""
    return [(sum(p[0] for p in m.points) / 12, sum(p[1] for p in m.points) / 12)
            for m in fig.marks if m.kind == "polygon" and len(m.points) == 12 and m.style == "thin"]


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("lambert-*.toml")), ids=lambda p: p.stem)
def test_each_light_arrow_runs_from_the_surface_point_to_its_light(path):
    (fig,) = figures(solve(load_problem(path)), "en")
    (base,) = [m.points[0] for m in fig.marks if m.kind == "point" and not m.label]
    suns = _sun_centres(fig)
    arrows = _light_arrows(fig)
    assert arrows and suns
    for m in arrows:
        assert math.dist(m.points[0], base) < 1e-9                  # from the surface point …
        tip = m.points[1]
        ux, uy = (tip[0] - base[0]) / math.dist(tip, base), (tip[1] - base[1]) / math.dist(tip, base)
        # … to the light's sign just past the tip, or along a longer light arrow of the same direction
        past = [c for c in suns if abs((c[0] - tip[0]) * uy - (c[1] - tip[1]) * ux) < 1e-6
                and 0 < (c[0] - tip[0]) * ux + (c[1] - tip[1]) * uy < 30]
        longer = [o for o in arrows if o is not m and math.dist(o.points[1], base) > math.dist(tip, base)
                  and abs((o.points[1][0] - base[0]) * uy - (o.points[1][1] - base[1]) * ux) < 1e-6]
        assert past or longer, (path.stem, m.label)


def test_a_point_light_arrow_ends_at_the_light():
    # by hand: the light S(1, 2, 3) is straight above the point (1, 2, 0) along N = (0, 0, 1), 3 away;
    # the drawn normal is as long as the face (a square of half-side 1 around the point: √2 < 3):
    # L₁ runs along N's arrow and past its tip, to the light
    (fig,) = figs_of("lambert-point-light-ambient", "en")
    (L1,) = [m for m in fig.marks if m.kind == "arrow" and m.label == "L₁"]
    (N,) = [m for m in fig.marks if m.kind == "arrow" and m.label.startswith("N")]
    assert "L₂" in N.label                    # the far light (0, 0, 1) is along N too
    base = N.points[0]
    assert L1.points[0] == base
    cross = (L1.points[1][0] - base[0]) * (N.points[1][1] - base[1]) - (L1.points[1][1] - base[1]) * (N.points[1][0] - base[0])
    assert abs(cross) < 1e-6 and math.dist(L1.points[1], base) > math.dist(N.points[1], base)
