"""Figures of the solution book: a raster layer from the renderer and labelled vector marks.

Each topic with a picture gets figures labelled like the lecture's drawings:

* backface — the solid seen from the eye (the renderer culls by the solver's rule: visible
  faces shaded), the edges of hidden faces dashed, vertices and visible faces named;
* zbuffer — the pixel grid, each cell in its owner's colour (the renderer's owner at the
  cell's sample) with the owner's name and depth when the cells are large enough, a legend
  otherwise; the asked pixels framed;
* depthsort — two figures: the projection (x, y) drawn by the painter's algorithm in the
  solver's order, each polygon named with its place in that order, and a side view (z
  across, x or y up) showing how the polygons overlap in depth;
* gouraud, phong — the shaded polygon, its vertices, the scan line through the point
  ("y = …"), the span's ends on the edges (Gouraud: I₄, I₅; Phong: P, Q) and the point;
* lambert — the face seen obliquely, its normal N and the light direction L as arrows.

Every position comes from the problem, the solution's steps or the raster scene
(:func:`solver.raster.problems.scene_from_problem`); nothing here recomputes a course formula.
:func:`to_svg` and :func:`to_tikz` lay a figure out for HTML and LaTeX; labels are untrusted
text (problem files) and are escaped for each format.
"""

from __future__ import annotations

import base64
import dataclasses
import io
import math
import re
from dataclasses import dataclass
from html import escape as _xml_escape

import numpy as np

__all__ = ["Figure", "Mark", "figures", "label_box", "number_label", "place_labels", "png_size", "tex_escape",
           "to_svg", "to_tikz"]

SIZE = 480            # raster pixels across: about 8 cm in print (150 dpi), the HTML column width
MARGIN = 8            # pixels kept around a cropped picture, past its labels
KINDS = ("point", "segment", "arrow", "polygon", "label")
STYLES = ("solid", "dashed", "thin", "bold", "hidden")
ANCHORS = ("n", "ne", "e", "se", "s", "sw", "w", "nw", "c")


@dataclass(frozen=True)
class Mark:
    """One vector-overlay primitive, in figure units (see :class:`Figure`)."""

    kind: str                    # "point" | "segment" | "arrow" | "polygon" | "label"
    points: tuple[tuple[float, float], ...]
    label: str = ""              # plain Unicode text (vertex name, "N", "L", "P", "y = 0,5" ...)
    style: str = "solid"         # "solid" | "dashed" | "thin" | "bold" | "hidden" (dashed grey)
    anchor: str = "ne"           # where the label sits relative to points[0] (an arrow's: its end)
    at: tuple[float, float] | None = None   # the label moved off its point (place_labels): its reference
    room: tuple[float, float, float, float] | None = None   # a box the label must stay in (a z-buffer cell)

    def __post_init__(self):
        if self.kind not in KINDS or self.style not in STYLES or self.anchor not in ANCHORS:
            raise ValueError(f"mark {self.kind!r}, style {self.style!r}, anchor {self.anchor!r}: "
                             f"expected one of {KINDS}, {STYLES}, {ANCHORS}")
        if any(len(line) > LABEL_CHARS for line in str(self.label).split("\n")):
            object.__setattr__(self, "label", _elided(str(self.label)))


LABEL_CHARS = 12      # a label's line on a figure (names may have 64): the canvas grows by at most 12 characters


def _elided(label: str) -> str:
    """Each line cut to LABEL_CHARS with "…": the figure is a sketch, the worked text names it in full."""
    return "\n".join(line if len(line) <= LABEL_CHARS else line[:LABEL_CHARS - 1] + "…" for line in label.split("\n"))


@dataclass(frozen=True)
class Figure:
    """A raster layer (PNG from :mod:`solver.raster`, drawn at (0, 0)) and marks on top.

    Figure units are raster pixels, origin top-left, y down; ``png`` may be None (marks only)."""

    png: bytes | None
    width: int
    height: int
    marks: tuple[Mark, ...]
    caption: str                 # in the asked language (vi has no English words)
    alt: str                     # short accessible description, same language


# --- wording (the figures' own few sentences, vi and en) --------------------------------------

WORDS = {
    "vi": {
        "backface_eye": "Khối đa diện nhìn từ mắt P{eye}: các mặt nhìn thấy được tô màu, "
                        "cạnh của các mặt khuất vẽ nét đứt.",
        "backface_inside": "Mắt P{eye} nằm trong khối, hình vẽ nhìn từ ngoài: nét đậm là véc tơ pháp "
                           "tuyến N của từng mặt (kèm kết quả), nét mảnh là V = P − v₁ từ đỉnh đầu của "
                           "mặt tới mắt; V và N ngược phía nên V·N < 0: mặt bị khuất, cạnh vẽ nét đứt.",
        "verdicts": {"visible": "nhìn thấy", "hidden": "bị khuất", "edge_on": "V·N = 0", "degenerate": "suy biến"},
        "backface_dir": "Khối đa diện nhìn theo hướng {dir} (phép chiếu song song): "
                        "các mặt nhìn thấy được tô màu, cạnh của các mặt khuất vẽ nét đứt.",
        "backface_alt": "Hình khối đa diện; mặt nhìn thấy: {visible}; mặt khuất: {hidden}.",
        "backface_covered": " Mặt {faces} hướng về phía mắt nhưng bị các mặt gần hơn che khuất: "
                            "các cạnh bị che vẽ nét đứt.",
        "zbuffer": "Lưới điểm ảnh x = {x0} … {x1}, y = {y0} … {y1}: mỗi ô mang màu của mặt "
                   "được vẽ tại điểm ảnh đó{depth}{asked}.",
        "zbuffer_asked": "; ô viền đậm là điểm ảnh đề bài hỏi",
        "zbuffer_depth": ", kèm độ sâu z",
        "zbuffer_alt": "Lưới vùng đệm độ sâu; mặt được vẽ theo từng điểm ảnh.",
        "zbuffer_none": "không mặt nào",
        "background": "nền",
        "depthsort_xy": "Hình chiếu lên mặt phẳng (x, y): các đa giác vẽ theo thứ tự của thuật "
                        "toán sắp xếp theo chiều sâu (số trong ngoặc là thứ tự vẽ, từ xa đến gần).",
        "depthsort_xy_none": "Hình chiếu lên mặt phẳng (x, y): thuật toán không cho thứ tự vẽ "
                             "(xem lời giải).",
        "depthsort_xy_alt": "Hình chiếu các đa giác; thứ tự vẽ: {order}.",
        "depthsort_side": "Hình nhìn ngang ({axis} theo z): mắt nhìn theo chiều z tăng, "
                          "z nhỏ hơn là gần hơn; khoảng z của các đa giác chồng lên nhau ở đâu thì "
                          "cần các phép kiểm tra.",
        "depthsort_side_alt": "Hình nhìn ngang các đa giác theo trục z.",
        "eye": "mắt",
        "gouraud": "{shape} {poly} tô bóng Gouraud; dòng quét {lines} cắt các cạnh tại các điểm "
                   "có cường độ I₄, I₅; điểm cần tính: {points}.",
        "gouraud_lines": "{shape} {poly} tô bóng Gouraud; các dòng quét {lines} cắt các cạnh tại các "
                         "điểm có cường độ I₄, I₅; điểm cần tính: {points}.",
        "gouraud_one": "{shape} {poly} tô bóng Gouraud; dòng quét {line} qua {P} cắt {left} (bên trái, "
                       "cường độ I₄) và {right} (bên phải, cường độ I₅).",
        "gouraud_plain": "{shape} {poly} tô bóng Gouraud; điểm cần tính: {points}.",
        "gouraud_alt": "{shape} {poly} với dòng quét qua {points}.",
        "phong_edges": "{shape} {poly} tô bóng Phong; P nằm trên {pe}, Q nằm trên {qe}, M nằm trên đoạn PQ{line}.",
        "phong": "{shape} {poly} tô bóng Phong; P và Q nằm trên các cạnh, M nằm trên đoạn PQ{line}.",
        "phong_line": " (dòng quét {line})",
        "phong_alt": "{shape} {poly} với các điểm P, Q, M.",
        "lambert": "Mặt {face} với pháp tuyến N và hướng tới nguồn sáng {lights}.",
        "lambert_none": "Mặt {face} suy biến: không có pháp tuyến.",
        "lambert_given": "Mặt phẳng có pháp tuyến N cho trước, với hướng tới nguồn sáng {lights}.",
        "lambert_alt": "Mặt {face}, véc tơ N và {lights}.",
        "lambert_given_alt": "Mặt phẳng, véc tơ N và {lights}.",
        "and": " và ",
        "shapes": ("Tam giác", "Tứ giác", "Đa giác"),
    },
    "en": {
        "backface_eye": "The solid seen from the eye P{eye}: visible faces shaded, edges of hidden "
                        "faces dashed.",
        "backface_inside": "The eye P{eye} is inside the solid, drawn from outside: the bold arrows are "
                           "each face's normal N (with its verdict), the thin ones V = P − v₁ from the face's "
                           "first vertex to the eye; V and N point to opposite sides, so V·N < 0: the face is "
                           "hidden, its edges dashed.",
        "verdicts": {"visible": "visible", "hidden": "hidden", "edge_on": "V·N = 0", "degenerate": "degenerate"},
        "backface_dir": "The solid seen along {dir} (parallel projection): visible faces shaded, "
                        "edges of hidden faces dashed.",
        "backface_alt": "Picture of the solid; visible faces: {visible}; hidden faces: {hidden}.",
        "backface_covered": " Face {faces} is turned to the eye but lies wholly behind nearer faces: "
                            "its covered edges are dashed.",
        "zbuffer": "Pixel grid x = {x0} … {x1}, y = {y0} … {y1}: each cell has the colour of the surface "
                   "drawn at that pixel{depth}{asked}.",
        "zbuffer_asked": "; the framed cells are the pixels asked about",
        "zbuffer_depth": ", with its depth z",
        "zbuffer_alt": "Depth-buffer grid; the surface drawn at each pixel.",
        "zbuffer_none": "none",
        "background": "bg",
        "depthsort_xy": "Projection onto the (x, y) plane: the polygons drawn in the depth sort's order "
                        "(the number in brackets is the drawing order, far to near).",
        "depthsort_xy_none": "Projection onto the (x, y) plane: the depth sort gives no drawing order "
                             "(see the solution).",
        "depthsort_xy_alt": "Projection of the polygons; drawing order: {order}.",
        "depthsort_side": "Side view ({axis} against z): the eye looks towards increasing z, smaller "
                          "z is nearer; where the polygons' z ranges overlap, the tests are needed.",
        "depthsort_side_alt": "Side view of the polygons along the z axis.",
        "eye": "eye",
        "gouraud": "{shape} {poly} with Gouraud shading; the scan line {lines} cuts the edges at the points "
                   "with intensities I₄, I₅; asked at {points}.",
        "gouraud_lines": "{shape} {poly} with Gouraud shading; the scan lines {lines} cut the edges at the "
                         "points with intensities I₄, I₅; asked at {points}.",
        "gouraud_one": "{shape} {poly} with Gouraud shading; the scan line {line} through {P} cuts {left} "
                       "(left, intensity I₄) and {right} (right, intensity I₅).",
        "gouraud_plain": "{shape} {poly} with Gouraud shading; asked at {points}.",
        "gouraud_alt": "{shape} {poly} with the scan line through {points}.",
        "phong_edges": "{shape} {poly} with Phong shading; P lies on {pe}, Q on {qe}, M on the segment PQ{line}.",
        "phong": "{shape} {poly} with Phong shading; P and Q lie on the edges, M on the segment PQ{line}.",
        "phong_line": " (scan line {line})",
        "phong_alt": "{shape} {poly} with the points P, Q, M.",
        "lambert": "Face {face} with its normal N and the direction towards the light {lights}.",
        "lambert_none": "Face {face} is degenerate: it has no normal.",
        "lambert_given": "A plane with the given normal N and the direction towards the light {lights}.",
        "lambert_alt": "Face {face}, the vector N and {lights}.",
        "lambert_given_alt": "A plane, the vector N and {lights}.",
        "and": " and ",
        "shapes": ("Triangle", "Quad", "Polygon"),
    },
}


def _w(lang: str, key: str, **kw) -> str:
    return WORDS["vi" if lang == "vi" else "en"][key].format(**kw)


def _shape(vertices, lang: str) -> str:
    """Tam giác / Tứ giác / Đa giác by the number of vertices (a name per vertex)."""
    n = len(vertices)
    return WORDS["vi" if lang == "vi" else "en"]["shapes"][0 if n == 3 else (1 if n == 4 else 2)]


# --- numbers as short labels ------------------------------------------------------------------

def number_label(x, lang: str) -> str:
    """A short label for a value: an integer or a short terminating decimal exactly ("0,5" in
    vi, as the problem states it), anything else to 4 significant digits; "−" for minus."""
    import sympy as sp
    from . import format as fmt
    if isinstance(x, str):
        return x
    v = sp.nsimplify(x) if isinstance(x, float) and math.isfinite(x) and x == round(x, 6) else x
    if isinstance(v, (int, sp.Rational)):
        text = fmt.given_number(sp.Rational(v), lang)
        if "/" not in text:
            return text
    f = float(v)
    s = "∞" if math.isinf(f) else f"{f:.4g}".replace("-", "−")
    return s.replace(".", ",") if lang == "vi" else s


def _vector_label(v, lang: str) -> str:
    sep = "; " if lang == "vi" else ", "
    return "(" + sep.join(number_label(c, lang) for c in v) + ")"


# --- shared pieces ------------------------------------------------------------------------------

def figures(solution, lang: str, cache: dict | None = None) -> tuple[Figure, ...]:
    """The figures of ``solution`` in ``lang``; () for a topic or question without a picture.

    ``cache``: a dict the caller keeps for one book: each problem's pictures are rendered once
    and shared by every language (only the labels and captions differ)."""
    from ..raster.problems import needs_picture
    problem = solution.problem
    build = _BUILDERS.get(problem.topic)
    if build is None or not needs_picture(problem):
        return ()
    renders = _Renders(cache if cache is not None else {}, (problem.id, str(problem.path)))
    return tuple(build(solution, lang, renders))


class _Renders:
    """The renderer's frames of one problem, by figure name, kept in the caller's cache."""

    def __init__(self, cache: dict, key: tuple):
        self.cache, self.key = cache, key

    def frame(self, name: str, scene):
        from ..raster import render
        return self._kept((name,), lambda: render(scene))

    def rgb(self, name: str, make) -> np.ndarray:
        """The picture's colours (``make()``), once."""
        return self._kept((name, "rgb"), make)

    def png(self, name: str, rgb: np.ndarray, box: tuple) -> bytes:
        """The PNG of ``rgb`` cut to ``box``, once per box (both languages often cut the same)."""
        return self._kept((name, "png", box), lambda: _png(_window(rgb, *box)))

    def _kept(self, key: tuple, make):
        key = self.key + key
        if key not in self.cache:
            self.cache[key] = make()
        return self.cache[key]


def _steps(solution) -> dict:
    return {s.name: s for s in solution.steps}


def _values(solution, names) -> dict:
    """Steps' values by name; the ones ``solution`` did not compute (a question asking for
    less) from one more run asking for them."""
    steps = {s.name: s.value for s in solution.steps}
    missing = [n for n in names if n not in steps]
    if missing:
        from ..solve import solve
        steps.update(solve(solution.problem, exact=solution.exact, ask=missing).answers)
    return {n: steps.get(n) for n in names}


def _value(solution, name: str):
    return _values(solution, [name])[name]


def _png(rgb: np.ndarray) -> bytes:
    """RGB bytes as a PNG (lossless: a palette would band the shading's gradients)."""
    from PIL import Image
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb), mode="RGB").save(out, format="PNG", compress_level=3)
    return out.getvalue()


def _rgb(frame, colors=None, tint=None) -> np.ndarray:
    """The renderer's picture on a white page: intensity 0 … the largest drawn as black …
    full colour, tinted by the face colours or by ``tint`` (the mapping of
    :func:`solver.raster.image.to_rgb`; only the drawn pixels are computed, in float32),
    undefined pixels magenta, the background white; nothing lit at all: the shape in grey."""
    from ..raster.image import UNDEFINED_RGB
    H, W = frame.owner.shape
    out = np.full((H * W, 3), 255, dtype=np.uint8)
    drawn = np.flatnonzero(frame.owner.ravel() >= 0)
    if not len(drawn):
        return out.reshape(H, W, 3)
    undefined = frame.undefined.ravel()[drawn]
    image = frame.image.ravel()[drawn].astype(np.float32)
    top = float(image[~undefined].max(initial=0.0))
    if top > 0:
        grey = np.clip(image * np.float32(1.0 / top), 0.0, 1.0)[:, None]
        if colors is not None:
            tint_of = np.asarray(colors, dtype=np.float32)[frame.owner.ravel()[drawn]]
        else:
            tint_of = np.asarray(tint or (1.0, 1.0, 1.0), dtype=np.float32)[None, :]
        out[drawn] = np.round(grey * tint_of * 255).astype(np.uint8)
    else:
        out[drawn] = 210
    out[drawn[undefined]] = np.round(np.array(UNDEFINED_RGB) * 255).astype(np.uint8)
    return out.reshape(H, W, 3)


LAMP = (1.0, 0.82, 0.55)   # the tint of a shaded picture: its brightest pixel stands out from the page


def _crop_box(mask: np.ndarray, points, margin: int = MARGIN) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1): the drawn pixels and the marks' points with a margin (may reach past
    the raster: the picture is then padded with white)."""
    H, W = mask.shape
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    xs = [float(c) for c in cols[[0, -1]]] if len(cols) else []
    ys = [float(r) for r in rows[[0, -1]]] if len(rows) else []
    xs += [p[0] for p in points]
    ys += [p[1] for p in points]
    if not xs:
        return 0, 0, W, H
    return (int(math.floor(min(xs))) - margin, int(math.floor(min(ys))) - margin,
            int(math.ceil(max(xs))) + margin + 1, int(math.ceil(max(ys))) + margin + 1)


def _window(rgb: np.ndarray, x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
    """rgb[y0:y1, x0:x1], white where the box reaches past the picture."""
    H, W = rgb.shape[:2]
    out = np.full((y1 - y0, x1 - x0, 3), 255, dtype=np.uint8)
    sx0, sy0, sx1, sy1 = max(x0, 0), max(y0, 0), min(x1, W), min(y1, H)
    if sx1 > sx0 and sy1 > sy0:
        out[sy0 - y0:sy1 - y0, sx0 - x0:sx1 - x0] = rgb[sy0:sy1, sx0:sx1]
    return out


def _shift(marks, dx: float, dy: float) -> tuple[Mark, ...]:
    def moved(m: Mark) -> Mark:
        at = None if m.at is None else (m.at[0] - dx, m.at[1] - dy)
        room = None if m.room is None else (m.room[0] - dx, m.room[1] - dy, m.room[2] - dx, m.room[3] - dy)
        return dataclasses.replace(m, points=tuple((x - dx, y - dy) for x, y in m.points), at=at, room=room)
    return tuple(moved(m) for m in marks)


def _cropped(renders: _Renders, name: str, rgb: np.ndarray, marks, caption: str, alt: str,
             mask: np.ndarray) -> Figure:
    """A figure of ``rgb`` cut to what is drawn (``mask``), the marks and their labels (moved
    with it)."""
    marks = place_labels(marks)
    pts = [p for m in marks for p in m.points]
    pts += [c for m in marks if m.label for c in _corners(label_box(m))]
    x0, y0, x1, y1 = box = _crop_box(mask, pts)
    return Figure(renders.png(name, rgb, box), x1 - x0, y1 - y0, _shift(marks, x0, y0), caption, alt)


def _corners(box):
    return [(box[0], box[1]), (box[2], box[3])]


def _window_points(scene, points3d) -> list:
    """Window (x, y) of world points through the scene's camera; None behind the eye."""
    W, H = scene.size
    M = scene.camera.matrix(W, H)
    out = []
    for p in points3d:
        p3 = list(float(c) for c in p) + [0.0] * (3 - len(p))
        h = M @ np.array(p3 + [1.0])
        out.append((float(h[0] / h[3]), float(h[1] / h[3])) if h[3] > 1e-9 else None)
    return out


def _anchor_away(p, centre) -> str:
    """The label anchor pointing from ``centre`` through ``p`` (labels sit outside the shape)."""
    dx, dy = p[0] - centre[0], p[1] - centre[1]
    if abs(dx) < 1e-9 and abs(dy) < 1e-9:
        return "ne"
    angle = math.degrees(math.atan2(-dy, dx)) % 360        # y down: north is −y
    return ("e", "ne", "n", "nw", "w", "sw", "s", "se")[int(((angle + 22.5) % 360) // 45)]


def _mean(points) -> tuple[float, float]:
    pts = [p for p in points if p is not None]
    return (sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)) if pts else (0.0, 0.0)


def _names(items, lang: str) -> str:
    items = list(items)
    return ", ".join(items) if items else ("không có" if lang == "vi" else "none")


# --- back-face ----------------------------------------------------------------------------------

def _backface(solution, lang: str, renders: _Renders):
    from ..raster.problems import scene_from_problem
    problem = solution.problem
    gv = problem.given
    scene = scene_from_problem(problem, (SIZE, SIZE), solution=solution)
    wanted = {F: f"faces.{F}.status" for F in gv["faces"]}
    found = _values(solution, list(wanted.values()))
    status = {F: found[name] for F, name in wanted.items()}
    if any(code == "eye_inside" for code, _ in solution.warnings):
        yield _backface_outside(solution, lang, scene, status)     # from the eye nothing is seen
        return
    frame = renders.frame("solid", scene)
    names = list(gv["points"])
    window = dict(zip(names, _window_points(scene, scene.mesh.points)))
    shown = {F for F, s in status.items() if s in ("visible", "edge_on")}
    edges: dict[frozenset, set] = {}
    for F, vs in gv["faces"].items():
        for a, b in zip(vs, vs[1:] + vs[:1]):
            edges.setdefault(frozenset((a, b)), set()).add(F)
    marks = []
    for edge, faces in edges.items():
        a, b = sorted(edge, key=names.index)
        if window[a] is None or window[b] is None:
            continue                      # behind the eye (an eye inside the solid)
        style = "solid" if faces & shown else ("hidden" if any(status[F] == "hidden" for F in faces) else "thin")
        if style == "solid":           # a face turned to the eye may still lie behind a nearer one
            own = {k for k, F in enumerate(gv["faces"]) if F in faces}
            marks += [Mark("segment", piece, style="solid" if seen else "hidden")
                      for piece, seen in _edge_pieces(frame.owner, window[a], window[b], own)]
        else:
            marks.append(Mark("segment", (window[a], window[b]), style=style))
    marks.sort(key=lambda m: m.style != "hidden")      # dashed lines first, solid ones over them
    centre = _mean(window.values())
    for n in names:
        if window[n] is not None:
            marks.append(Mark("point", (window[n],), n, anchor=_anchor_away(window[n], centre)))
    seen_at = _owned_middles(frame.owner, len(gv["faces"]))
    behind = []                        # turned to the eye, yet no pixel of them is drawn: covered
    for k, F in enumerate(gv["faces"]):
        if status[F] == "visible":
            if seen_at[k] is not None:
                marks.append(Mark("label", (seen_at[k],), F, style="thin", anchor="c"))
            else:
                behind.append(F)
    if "eye" in gv:
        caption = _w(lang, "backface_eye", eye=_vector_label(gv["eye"], lang))
    else:
        caption = _w(lang, "backface_dir", dir=_vector_label(gv["view_direction"], lang))
    if behind:
        caption += _w(lang, "backface_covered", faces=", ".join(behind))
    visible = [F for F in gv["faces"] if F in shown]
    hidden = [F for F in gv["faces"] if status[F] == "hidden"]
    alt = _w(lang, "backface_alt", visible=_names(visible, lang), hidden=_names(hidden, lang))
    rgb = renders.rgb("solid", lambda: _rgb(frame, _pale(scene.mesh.colors, 0.75)))
    yield _cropped(renders, "solid", rgb, marks, caption, alt, mask=frame.owner >= 0)


OUTSIDE = (0.48, 0.3, 0.82)    # from the solid's middle towards the camera of the outside view: three faces show


def _backface_outside(solution, lang: str, scene, status: dict) -> Figure:
    """An eye inside the solid sees no face: the solid drawn from outside instead (marks only),
    the eye P in it, each face's normal N (the solver's) from its middle with the face's name
    and verdict, and each face's V = P − v₁ (the solver's) running from its first vertex to P."""
    from ..raster.problems import look_from
    gv = solution.problem.given
    names = list(gv["points"])
    pts = {n: np.asarray(p, dtype=np.float64) for n, p in zip(names, scene.mesh.points)}
    eye = np.asarray(scene.camera.eye, dtype=np.float64)
    middle = np.mean(list(pts.values()), axis=0)
    radius = max(float(np.linalg.norm(p - middle)) for p in pts.values()) or 1.0
    normals = _values(solution, [f"faces.{F}.N" for F in gv["faces"]])
    tips = {}
    for F, vs in gv["faces"].items():
        N = normals[f"faces.{F}.N"]
        if isinstance(N, tuple) and any(N):
            c = np.mean([pts[v] for v in vs], axis=0)
            tips[F] = (c, c + 0.5 * radius * _display_unit(N))
    seen = np.vstack(list(pts.values()) + [eye] + [t for pair in tips.values() for t in pair])
    d = np.asarray(OUTSIDE) / np.linalg.norm(OUTSIDE)
    view = dataclasses.replace(scene, camera=look_from(middle + 4 * radius * d, middle, seen, 1.0))
    at = lambda p: _window_points(view, [p])[0]          # noqa: E731
    window = {n: at(p) for n, p in pts.items()}
    shown = {F for F, s in status.items() if s in ("visible", "edge_on")}
    marks, drawn = [], set()
    for F, vs in gv["faces"].items():
        for a, b in zip(vs, vs[1:] + vs[:1]):
            if frozenset((a, b)) not in drawn:
                drawn.add(frozenset((a, b)))
                faces = {G for G, ws in gv["faces"].items() if a in ws and b in ws}
                marks.append(Mark("segment", (window[a], window[b]), style="solid" if faces & shown else "hidden"))
    wp = at(eye)
    for F, vs in gv["faces"].items():            # V = P − v₁ ends at the eye: one line per first vertex
        if vs[0] not in drawn:
            drawn.add(vs[0])
            marks.append(Mark("arrow", (window[vs[0]], wp), style="thin"))
    for F, (c, tip) in tips.items():
        verdict = WORDS["vi" if lang == "vi" else "en"]["verdicts"].get(status[F], "")
        marks.append(Mark("arrow", (at(c), at(tip)), f"{F}\n{verdict}" if verdict else F, style="bold",
                          anchor=_anchor_away(at(tip), at(c))))
    centre = _mean(window.values())
    marks += [Mark("point", (p,), n, anchor=_anchor_away(p, centre)) for n, p in window.items()]
    marks.append(Mark("point", (wp,), "P", style="bold", anchor="n"))
    marks = place_labels(marks)
    pts2 = [q for m in marks for q in m.points] + [c for m in marks if m.label for c in _corners(label_box(m))]
    x0, y0 = min(q[0] for q in pts2) - MARGIN, min(q[1] for q in pts2) - MARGIN
    x1, y1 = max(q[0] for q in pts2) + MARGIN, max(q[1] for q in pts2) + MARGIN
    x0, y0 = math.floor(x0), math.floor(y0)
    caption = _w(lang, "backface_inside", eye=_vector_label(gv["eye"], lang))
    hidden = [F for F in gv["faces"] if status[F] == "hidden"]
    visible = [F for F in gv["faces"] if F in shown]
    alt = _w(lang, "backface_alt", visible=_names(visible, lang), hidden=_names(hidden, lang))
    return Figure(None, math.ceil(x1 - x0), math.ceil(y1 - y0), _shift(marks, x0, y0), caption, alt)


def _owned_middles(owner: np.ndarray, n: int) -> list:
    """Per face, the middle (mean pixel centre) of the pixels the renderer drew it on (its
    z-buffer kept it nearest there); None for a face with no pixel."""
    flat = owner.ravel()
    keep = flat >= 0
    rows, cols = np.divmod(np.flatnonzero(keep), owner.shape[1])
    faces = flat[keep]
    count = np.bincount(faces, minlength=n)
    sx, sy = np.bincount(faces, cols + 0.5, minlength=n), np.bincount(faces, rows + 0.5, minlength=n)
    return [(float(sx[k] / count[k]), float(sy[k] / count[k])) if count[k] else None for k in range(n)]


EDGE_STEP = 2.0       # pixels between the samples along an edge
EDGE_REACH = 2        # pixels around a sample where one of the edge's own faces must be drawn
EDGE_RUN_MIN = 4      # samples: a shorter stretch (a vertex's corner) goes with its neighbours


def _edge_pieces(owner: np.ndarray, a, b, own: set) -> list:
    """The edge a–b cut into stretches seen and covered: seen where one of its own faces (or the
    background: an outline) is drawn within EDGE_REACH pixels, covered where only other faces
    are (the renderer's depth buffer put them in front). [((p, q), seen), ...] in order."""
    H, W = owner.shape
    n = max(2, int(math.dist(a, b) / EDGE_STEP) + 1)
    ts = np.linspace(0.0, 1.0, n)
    cols = np.floor(a[0] + ts * (b[0] - a[0])).astype(np.int64)
    rows = np.floor(a[1] + ts * (b[1] - a[1])).astype(np.int64)
    reach = np.arange(-EDGE_REACH, EDGE_REACH + 1)
    ii = cols[:, None, None] + reach[None, None, :]          # each sample's square of pixels
    jj = rows[:, None, None] + reach[None, :, None]
    ii, jj = np.broadcast_arrays(ii, jj)
    inside = (ii >= 0) & (ii < W) & (jj >= 0) & (jj < H)
    values = np.where(inside, owner[np.clip(jj, 0, H - 1), np.clip(ii, 0, W - 1)], -1)   # off the picture: background
    seen = [bool(v) for v in np.isin(values, list(own) + [-1]).any(axis=(1, 2))]
    runs = _runs(seen)
    pieces = []
    for start, end, flag in runs:
        t0, t1 = ts[start], ts[min(end, n - 1)]
        p = (a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1]))
        q = (a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]))
        pieces.append(((p, q), flag))
    return pieces


def _runs(flags: list) -> list:
    """(first, one past the last — the next run's first, flag) of each stretch of equal flags,
    stretches shorter than EDGE_RUN_MIN merged into the one before (or after, at the start)."""
    runs = []
    for k, f in enumerate(flags):
        if runs and runs[-1][2] == f:
            runs[-1][1] = k + 1
        else:
            runs.append([k, k + 1, f])
    merged = []
    for r in runs:
        if merged and (r[1] - r[0] < EDGE_RUN_MIN or merged[-1][2] == r[2]):
            merged[-1][1] = r[1]
        else:
            merged.append(r)
    if len(merged) > 1 and merged[0][1] - merged[0][0] < EDGE_RUN_MIN:
        merged[1][0] = merged[0][0]
        merged.pop(0)
    # each stretch ends where the next begins (the lines meet)
    return [(r[0], merged[k + 1][0] if k + 1 < len(merged) else r[1] - 1, r[2]) for k, r in enumerate(merged)]


# --- depth buffer --------------------------------------------------------------------------------

CELL_NAME_MIN = 34        # pixels a cell needs for its owner's name
CELL_DEPTH_MIN = 56       # … and for its depth under the name
CELL_LINES_MIN = 6        # … and for its outline (a larger raster: the colours only)
PALE = 0.55               # owner colours mixed with white: the names stay readable on them


def _zbuffer(solution, lang: str, renders: _Renders):
    from ..raster.problems import scene_from_problem, zbuffer_grid
    problem = solution.problem
    x0, x1, y0, y1 = grid = zbuffer_grid(problem)
    nx, ny = x1 - x0 + 1, y1 - y0 + 1
    s = _cell_size(solution, nx, ny)
    scene = scene_from_problem(problem, ((nx + 2) * s, (ny + 2) * s))
    s = int(scene.camera.scale)
    frame = renders.frame("grid", scene)
    names = tuple(scene.mesh.names)
    owners = _owner_grid(solution, scene, frame, grid, s)
    colors = _pale(scene.mesh.colors) if scene.mesh.colors is not None and names else np.zeros((0, 3))
    legend = s < CELL_NAME_MIN and len(colors)
    # the canvas: the cells, margins for the axis numbers (and the legend), and the surfaces'
    # outlines where they reach past the grid (up to the scene's own margin of one cell)
    i0, j0 = _pixel(scene, x0, y1)                     # the top-left cell's sample, in the scene
    outside = _shift(_zbuffer_outlines(problem, scene), i0 - s // 2, j0 - s // 2)   # grid's corner at 0, 0
    xs = [p[0] for m in outside for p in m.points] or [0.0]
    ys = [p[1] for m in outside for p in m.points] or [0.0]
    reach = lambda v: int(min(s, max(0.0, v)))         # noqa: E731
    left, top = 30 + reach(-min(xs)), (44 if legend else 24) + reach(-min(ys))
    W, H = left + nx * s + 18 + reach(max(xs) - nx * s), top + ny * s + 24 + reach(max(ys) - ny * s)
    dx, dy = i0 - s // 2 - left, j0 - s // 2 - top     # scene window → canvas
    palette = np.round(255 * np.vstack([colors, [[1.0, 1.0, 1.0]]])).astype(np.uint8)   # −1: white
    rgb = np.full((H, W, 3), 255, dtype=np.uint8)
    rgb[top:top + ny * s, left:left + nx * s] = np.repeat(np.repeat(palette[owners], s, axis=0), s, axis=1)
    marks = _grid_lines(left, top, nx, ny, s) if s >= CELL_LINES_MIN else []
    depth_table = solution.answers.get("depth")
    if s >= CELL_NAME_MIN:
        for r in range(ny):
            for c in range(nx):
                owner = names[owners[r, c]] if owners[r, c] >= 0 else None
                label = _cell_label(owner, depth_table, x0 + c, y1 - r, s, lang)
                cell = (left + c * s + 2, top + r * s + 2, left + (c + 1) * s - 2, top + (r + 1) * s - 2)
                marks.append(Mark("label", ((left + c * s + s / 2, top + r * s + s / 2),), label,
                                  style="solid" if s >= CELL_DEPTH_MIN else "thin", anchor="c", room=cell))
    marks += _shift(_asked_pixels(problem, scene, s) + _zbuffer_outlines(problem, scene), dx, dy)
    marks += _grid_axes(left, top, s, grid)
    if legend:
        marks += _legend(rgb, names, colors, left)
    depth_words = _w(lang, "zbuffer_depth") if s >= CELL_DEPTH_MIN and depth_table is not None else ""
    asked = _w(lang, "zbuffer_asked") if problem.given.get("pixels") else ""
    caption = _w(lang, "zbuffer", x0=x0, x1=x1, y0=y0, y1=y1, depth=depth_words, asked=asked)
    yield Figure(renders.png("grid", rgb, (0, 0, W, H)), W, H, place_labels(marks, bounds=(0, 0, W, H)), caption,
                 _w(lang, "zbuffer_alt"))


def _cell_size(solution, nx: int, ny: int) -> int:
    """Pixels per cell: the grid SIZE wide with one cell of margin each side (as the scene keeps);
    cells that show depths grown (up to twice) until a cell's label fits in half of it, beside an
    outline through its middle. The same in both languages (their pictures are one render)."""
    s = max(1, SIZE // (max(nx, ny) + 2))
    table = solution.answers.get("depth")
    if s < CELL_DEPTH_MIN or not hasattr(table, "y0"):
        return s
    depths = {"∞" if z == "max" else number_label(z, lang) for row in table for z in row for lang in ("vi", "en")}
    texts = {_elided(str(n)) for n in solution.problem.given["surfaces"]} | {t for t in depths if len(t) <= 7}
    texts |= {_w(lang, "background") for lang in ("vi", "en")}
    widest = max(FONT_PX * _em(t) + 2 for t in texts)
    return int(min(2 * s, max(s, math.ceil(2 * widest + 8))))


def _grid_lines(left, top, nx, ny, s) -> list:
    """The cells' outlines: nx + 1 vertical and ny + 1 horizontal lines."""
    right, bottom = left + nx * s, top + ny * s
    return ([Mark("segment", ((left + c * s, top), (left + c * s, bottom)), style="thin") for c in range(nx + 1)] +
            [Mark("segment", ((left, top + r * s), (right, top + r * s)), style="thin") for r in range(ny + 1)])


def _owner_grid(solution, scene, frame, grid, s) -> np.ndarray:
    """Rows from y1 down to y0, columns x0 … x1: the index of the surface drawn at each pixel
    (−1: the background). The solver's answer where it has one (its frame table, its verdict
    at an asked pixel); elsewhere the renderer's owner at the pixel's sample. (On a polygon's
    edge the two may differ: the renderer keeps OpenGL's top-left rule, the course counts an
    edge pixel as inside.)"""
    x0, x1, y0, y1 = grid
    nx, ny = x1 - x0 + 1, y1 - y0 + 1
    i0, j0 = _pixel(scene, x0, y1)
    cols = np.clip(i0 + s * np.arange(nx), 0, frame.owner.shape[1] - 1)
    rows = np.clip(j0 + s * np.arange(ny), 0, frame.owner.shape[0] - 1)
    out = frame.owner[np.ix_(rows, cols)].astype(np.int64)
    index = {n: k for k, n in enumerate(scene.mesh.names)}
    answers = solution.answers
    table = answers.get("frame")
    raster = solution.problem.given.get("raster")
    if table is not None and raster is not None:
        # a Table knows its origin; the float path's plain rows start at the raster's corner
        tx0, ty0 = getattr(table, "x0", raster[0][0]), getattr(table, "y0", raster[1][0])
        for t, row in enumerate(table):
            y = ty0 + t
            if y0 <= y <= y1:
                c0 = tx0 - x0
                out[y1 - y, c0:c0 + len(row)] = [index.get(n, -1) for n in row][:max(0, nx - c0)]
    for key, (x, y) in (solution.problem.given.get("pixels") or {}).items():
        name = answers.get(f"visible.{key}")
        if isinstance(name, str):
            out[y1 - int(y), int(x) - x0] = index.get(name, -1)
    return out


def _cell_label(owner, depth_table, x, y, s, lang) -> str:
    """The owner's name and, in large cells, its depth from the solver's depth table."""
    if s < CELL_NAME_MIN:
        return ""
    name = owner if owner is not None else _w(lang, "background")
    if s >= CELL_DEPTH_MIN and hasattr(depth_table, "y0") and _in_table(depth_table, x, y):
        z = depth_table[y - depth_table.y0][x - depth_table.x0]
        z_text = "∞" if z == "max" else number_label(z, lang)
        if len(z_text) <= 7:
            return f"{name}\n{z_text}"
    return name


def _in_table(t, x, y) -> bool:
    return 0 <= y - t.y0 < len(t) and 0 <= x - t.x0 < len(t[0])


def _pixel(scene, x: int, y: int) -> tuple[int, int]:
    """(column, row) of the picture pixel on whose centre the problem's pixel (x, y) lands
    (:func:`solver.raster.problems.probe_pixel`)."""
    from ..raster.problems import probe_pixel
    key = f"{x},{y}"
    if key in scene.probes:
        return probe_pixel(scene, key)
    wx, wy = _window_points(scene, [(x, y, 0)])[0]
    return int(math.floor(wx)), int(math.floor(wy))


def _asked_pixels(problem, scene, s) -> list:
    out = []
    for x, y in (problem.given.get("pixels") or {}).values():
        i, j = _pixel(scene, int(x), int(y))
        l, t = i - s // 2, j - s // 2
        out.append(Mark("polygon", ((l, t), (l + s, t), (l + s, t + s), (l, t + s)), style="bold"))
    return out


def _zbuffer_outlines(problem, scene) -> list:
    """The surfaces' true outlines (given by vertices), dashed over the cells."""
    out = []
    mesh = scene.mesh
    for f in range(mesh.face_count):
        S = mesh.names[f]
        if problem.given["surfaces"][S]["verts"] is None:
            continue                               # a plane spans the whole raster
        ids = mesh.faces[f, :mesh.counts[f]]
        pts = _window_points(scene, mesh.points[ids])
        if all(p is not None for p in pts):
            out.append(Mark("polygon", tuple(pts), style="dashed"))
    return out


def _grid_axes(left: int, top: int, s: int, grid) -> list:
    """Column numbers under the grid, row numbers left of it (every one, or every 2nd, 5th,
    10th … so that they fit), the axis names past the last column and above the last row."""
    x0, x1, y0, y1 = grid
    nx, ny = x1 - x0 + 1, y1 - y0 + 1
    step = next(k for k in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000) if k * s >= 22 or k == 1000)
    below, beside = top + ny * s + 11, left - 14
    out = [Mark("label", ((left + c * s + s / 2, below),), str(x0 + c), style="thin", anchor="c")
           for c in range(0, nx, step)]
    out += [Mark("label", ((beside, top + (y1 - y) * s + s / 2),), str(y), style="thin", anchor="c")
            for y in range(y0, y1 + 1, step)]
    out.append(Mark("label", ((left + nx * s + 9, below),), "x", anchor="c"))
    out.append(Mark("label", ((beside, top - 11),), "y", anchor="c"))
    return out


def _legend(rgb: np.ndarray, names, colors, left: int) -> list:
    """Small cells: the surfaces' colours painted as squares above the grid, each named."""
    out = []
    x, side, top = left, 14, 4
    for f, name in enumerate(names):
        if x + side >= rgb.shape[1]:
            break
        rgb[top:top + side, x:x + side] = np.round(255 * colors[f])
        out.append(Mark("polygon", ((x, top), (x + side, top), (x + side, top + side), (x, top + side)), style="thin"))
        out.append(Mark("label", ((x + side + 2, top + side / 2),), name, style="thin", anchor="e"))
        x += side + 30 + 9 * len(name)
    return out


# --- depth sort ---------------------------------------------------------------------------------

def _depthsort(solution, lang: str, renders: _Renders):
    yield _depthsort_projection(solution, lang, renders)
    yield _depthsort_side(solution, lang)


def _depthsort_projection(solution, lang: str, renders: _Renders) -> Figure:
    from ..raster.problems import scene_from_problem
    from ..topics.depthsort import pieces
    problem = solution.problem
    scene = scene_from_problem(problem, (SIZE, SIZE), solution=solution)
    frame = renders.frame("projection", scene)
    marks = []
    for name, verts in problem.given["polygons"].items():
        pts = _window_points(scene, verts)
        marks.append(Mark("polygon", tuple(pts), style="thin"))
    drawn = pieces(solution)
    for k, (name, verts) in enumerate(drawn.items(), start=1):
        marks.append(Mark("label", (_mean(_window_points(scene, verts)),), f"{name} ({k})", style="bold", anchor="c"))
    if not drawn:
        for name, verts in problem.given["polygons"].items():
            marks.append(Mark("label", (_mean(_window_points(scene, verts)),), name, style="bold", anchor="c"))
    caption = _w(lang, "depthsort_xy" if drawn else "depthsort_xy_none")
    order = " → ".join(drawn) if drawn else _w(lang, "zbuffer_none")
    rgb = renders.rgb("projection", lambda: _rgb(frame, _pale(scene.mesh.colors)))
    return _cropped(renders, "projection", rgb, marks, caption, _w(lang, "depthsort_xy_alt", order=order),
                    mask=frame.owner >= 0)


def _pale(colors, amount: float = PALE):
    """Face colours mixed with white (labels stay readable on them)."""
    return None if colors is None else 1 - amount + amount * np.asarray(colors)


def _depthsort_side(solution, lang: str) -> Figure:
    """z across (the eye on the left, looking towards +z), x or y up (:func:`side_axis`)."""
    polys = solution.problem.given["polygons"]
    pts = [tuple(float(c) for c in v) for vs in polys.values() for v in vs]
    k = side_axis(polys)
    axis = "xy"[k]
    z_lo, z_hi = min(p[2] for p in pts), max(p[2] for p in pts)
    a_lo, a_hi = min(p[k] for p in pts), max(p[k] for p in pts)
    W, H = 420, 280
    left, right, top, bottom = 72, 34, 34, 66
    sz = (W - left - right) / ((z_hi - z_lo) or 1.0)
    sa = (H - top - bottom) / ((a_hi - a_lo) or 1.0)

    def at(z, a):
        return (left + (z - z_lo) * sz, H - bottom - (a - a_lo) * sa)
    marks = []
    for name, vs in polys.items():
        side = tuple(at(float(v[2]), float(v[k])) for v in vs)
        marks.append(Mark("polygon", side, style="solid"))
        top_pt = min(side, key=lambda p: (p[1], p[0]))
        marks.append(Mark("label", (top_pt,), name, style="bold", anchor="ne"))
    base = H - bottom + 14
    marks.append(Mark("arrow", ((left - 10, base), (W - right + 10, base)), "z", style="thin", anchor="e"))
    marks.append(Mark("arrow", ((left - 30, H - bottom), (left - 30, top - 18)), axis, style="thin",
                      anchor="e"))
    for z in sorted({z_lo, z_hi}):
        marks.append(Mark("label", ((at(z, a_lo)[0], base + 2),), number_label(_exact(z), lang),
                          style="thin", anchor="s"))
    for a in sorted({a_lo, a_hi}):
        marks.append(Mark("label", ((left - 34, at(z_lo, a)[1]),), number_label(_exact(a), lang),
                          style="thin", anchor="w"))
    marks.append(Mark("label", ((left - 30, base + 18),), _w(lang, "eye") + " →", style="thin", anchor="s"))
    return Figure(None, W, H, place_labels(marks, bounds=(0, 0, W, H)), _w(lang, "depthsort_side", axis=axis),
                  _w(lang, "depthsort_side_alt"))


def side_axis(polygons: dict) -> int:
    """The side view's upward axis, 0 (x) or 1 (y): the one along which the most pairs of
    polygons swap depth (one nearer at some x, the other nearer at another: they pierce each
    other or overlap in a cycle), the view where the crossing shows; on a tie, the axis along
    which the scene is wider, so the polygons spread out."""
    polys = [[tuple(float(c) for c in v) for v in vs] for vs in polygons.values()]
    swaps = [sum(_swap(P, Q, k) for i, P in enumerate(polys) for Q in polys[i + 1:]) for k in (0, 1)]
    if swaps[0] != swaps[1]:
        return 0 if swaps[0] > swaps[1] else 1
    pts = [p for P in polys for p in P]
    spread = [max(p[k] for p in pts) - min(p[k] for p in pts) for k in (0, 1)]
    return 0 if spread[0] >= spread[1] else 1


def _swap(P, Q, k: int) -> bool:
    """Whether P is wholly nearer than Q (smaller z) across the plane x_k = a for some a and
    wholly farther for another (the sections' z ranges are piecewise linear in a: the vertices'
    coordinates and the midpoints between them are enough to see it)."""
    cuts = sorted({p[k] for p in P + Q})
    ahead = set()
    for a in cuts + [(u + v) / 2 for u, v in zip(cuts, cuts[1:])]:
        p, q = _section(P, k, a), _section(Q, k, a)
        if p and q:
            if p[1] < q[0] - 1e-9:
                ahead.add("P")
            elif q[1] < p[0] - 1e-9:
                ahead.add("Q")
    return len(ahead) == 2


def _section(poly, k: int, a: float):
    """(z min, z max) of the polygon's points on the plane x_k = a; None when it misses it."""
    zs = []
    for u, v in zip(poly, poly[1:] + poly[:1]):
        if min(u[k], v[k]) <= a <= max(u[k], v[k]):
            if u[k] == v[k]:
                zs += [u[2], v[2]]
            else:
                t = (a - u[k]) / (v[k] - u[k])
                zs.append(u[2] + t * (v[2] - u[2]))
    return (min(zs), max(zs)) if zs else None


def _exact(f: float):
    import sympy as sp
    return sp.nsimplify(f) if f == round(f, 6) else f


# --- Gouraud and Phong --------------------------------------------------------------------------

def _polygon_marks(scene, polygon: dict, values: dict | None = None, lang: str = "en") -> tuple[list, dict]:
    """The polygon's outline and its labelled vertices (labels outside, away from its middle);
    ``values``: a vertex's intensity, written under its name ("I = …")."""
    camera = scene.camera
    window = {n: camera.to_window(float(v[0]), float(v[1])) for n, v in polygon.items()}
    centre = _mean(window.values())
    marks = [Mark("polygon", tuple(window.values()), style="solid")]
    marks += [Mark("point", (p,), _valued(n, (values or {}).get(n), lang, "\n"), anchor=_anchor_away(p, centre))
              for n, p in window.items()]
    return marks, window


def _valued(name: str, value, lang: str, sep: str) -> str:
    """"A" and, when the value is a number, "I = 8" after it (a line under it, or on the line)."""
    from ..derivation import Undefined
    if value is None or isinstance(value, (Undefined, str, tuple)):
        return name
    return f"{name}{sep}I = {number_label(value, lang)}" if sep == "\n" else f"{name} = {number_label(value, lang)}"


def _vertex_intensities(solution) -> dict:
    """The intensity at each vertex of the shaded face: given, or the solver's I at the vertex."""
    gv = solution.problem.given
    if gv.get("intensities"):
        return dict(gv["intensities"])
    found = _values(solution, [f"vertex_I.{n}" for n in gv["polygon"]])
    return {n: found[f"vertex_I.{n}"] for n in gv["polygon"]}


def _scan_line(scene, window: dict, y, lang: str) -> Mark:
    """The scan line y = y_P across the polygon (a little beyond it), labelled at its right."""
    camera = scene.camera
    xs = [p[0] for p in window.values()]
    span = max(xs) - min(xs)
    _, wy = camera.to_window(0.0, float(y))
    return Mark("segment", ((min(xs) - 0.12 * span, wy), (max(xs) + 0.12 * span, wy)),
                f"y = {number_label(y, lang)}", style="dashed", anchor="e")


def _gouraud(solution, lang: str, renders: _Renders):
    from ..raster.problems import scene_from_problem
    problem = solution.problem
    gv = problem.given
    scene = scene_from_problem(problem, (SIZE, SIZE))
    frame = renders.frame("shaded", scene)
    shown = gv["all_points"] if gv["mesh"] is not None else gv["polygon"]
    marks, window = _polygon_marks(scene, {n: shown[n] for n in gv["polygon"]}, _vertex_intensities(solution), lang)
    if gv["mesh"] is not None:
        marks += _mesh_marks(scene, gv, window)
    steps = _steps(solution)
    lines, ends_drawn = [], set()
    for name, p in gv["points"].items():
        marks += _gouraud_point_marks(scene, window, steps, name, p, lines, ends_drawn, lang)
    caption, alt = _gouraud_words(gv, steps, lines, lang)
    rgb = renders.rgb("shaded", lambda: _rgb(frame, tint=LAMP))
    yield _cropped(renders, "shaded", rgb, marks, caption, alt, mask=frame.owner >= 0)


def _gouraud_point_marks(scene, window, steps, name, p, lines, ends_drawn, lang) -> list:
    """One point asked: its scan line (once per y), the span's ends on the edges (the lecture's
    I₄ left, I₅ right: the solver's left.x, right.x; once per place) and the point itself."""
    camera, s = scene.camera, f".{name}" if name else ""
    wp = camera.to_window(float(p[0]), float(p[1]))
    marks = []
    if f"left.x{s}" in steps and f"right.x{s}" in steps:
        if p[1] not in lines:
            marks.append(_scan_line(scene, window, p[1], lang))
            lines.append(p[1])
        for side, sub in (("left", "I₄"), ("right", "I₅")):
            we = camera.to_window(float(steps[f"{side}.x{s}"].value), float(p[1]))
            key = (round(we[0], 6), round(we[1], 6))
            if abs(we[0] - wp[0]) > 1e-6 and key not in ends_drawn:   # two points on one scan line share it
                ends_drawn.add(key)
                value = steps.get(f"{side}.I{s}")
                marks.append(Mark("point", (we,), _valued(sub, None if value is None else value.value, lang, " = "),
                                  anchor="nw" if side == "left" else "ne"))
    value = steps.get(f"I{s}")
    marks.append(Mark("point", (wp,), _valued(name or "P", None if value is None else value.value, lang, "\n"), style="bold", anchor="n"))
    return marks


def _gouraud_words(gv, steps, lines, lang) -> tuple[str, str]:
    """The caption (one point: the scan line and the edges it cuts, as the lecture says it)
    and the alt text."""
    poly, shape = "".join(gv["polygon"]), _shape(gv["polygon"], lang)
    names = [n or "P" for n in gv["points"]]
    edges = [steps[f"{side}.x"].params.get("edge") if f"{side}.x" in steps else None for side in ("left", "right")]
    if len(names) == 1 and lines and all(edges):
        caption = _w(lang, "gouraud_one", shape=shape, poly=poly, line=f"y = {number_label(lines[0], lang)}",
                     P=names[0], left=edges[0], right=edges[1])
    elif lines:
        text = (", " if lang == "en" else "; ").join(f"y = {number_label(y, lang)}" for y in sorted(lines))
        caption = _w(lang, "gouraud_lines" if len(lines) > 1 else "gouraud", shape=shape, poly=poly, lines=text,
                     points=", ".join(names))
    else:
        caption = _w(lang, "gouraud_plain", shape=shape, poly=poly, points=", ".join(names))
    return caption, _w(lang, "gouraud_alt", shape=shape, poly=poly, points=", ".join(names))


def _mesh_marks(scene, gv, window) -> list:
    """A Gouraud mesh: the other faces' edges (thin) and the vertices not on the shaded face."""
    camera = scene.camera
    pts = {n: camera.to_window(float(v[0]), float(v[1])) for n, v in gv["all_points"].items()}
    centre = _mean(pts.values())
    marks = []
    for F, vs in gv["mesh"].items():
        marks.append(Mark("polygon", tuple(pts[v] for v in vs), style="thin"))
    marks += [Mark("point", (p,), n, anchor=_anchor_away(p, centre)) for n, p in pts.items() if n not in window]
    return marks


def _phong(solution, lang: str, renders: _Renders):
    from ..raster.problems import phong_point, phong_points, scene_from_problem
    problem = solution.problem
    gv = problem.given
    scene = scene_from_problem(problem, (SIZE, SIZE), solution=solution)
    frame = renders.frame("shaded", scene)
    camera = scene.camera
    marks, window = _polygon_marks(scene, {n: gv["polygon"][n] for n in gv["names"]})
    where = phong_points(problem, solution)
    _, on_scan_line = phong_point(problem, solution)
    M = where["M"]
    wm = camera.to_window(float(M[0]), float(M[1]))
    line = ""
    if where["P"] is not None:
        wP = camera.to_window(float(where["P"][0]), float(where["P"][1]))
        wQ = camera.to_window(float(where["Q"][0]), float(where["Q"][1]))
        if on_scan_line:
            marks.append(_scan_line(scene, window, M[1], lang))
            line = _w(lang, "phong_line", line=f"y = {number_label(M[1], lang)}")
        else:
            marks.append(Mark("segment", (wP, wQ), style="dashed"))
        for label, wpt, anchor in (("P", wP, "nw"), ("Q", wQ, "ne")):
            if math.dist(wpt, wm) > 1e-6:
                marks.append(Mark("point", (wpt,), label, anchor=anchor))
    marks.append(Mark("point", (wm,), "M", style="bold", anchor="n"))
    poly, shape = "".join(gv["names"]), _shape(gv["names"], lang)
    edges = _phong_edges(gv, _steps(solution))
    caption = (_w(lang, "phong_edges", shape=shape, poly=poly, line=line, pe=edges[0], qe=edges[1]) if edges
               else _w(lang, "phong", shape=shape, poly=poly, line=line))
    alt = _w(lang, "phong_alt", shape=shape, poly=poly)
    rgb = renders.rgb("shaded", lambda: _rgb(frame, tint=LAMP))
    yield _cropped(renders, "shaded", rgb, marks, caption, alt, mask=frame.owner >= 0)


def _phong_edges(gv, steps):
    """(edge of P, edge of Q) as the solver names them: AD and BC for ratios, the scan line's
    edges (its x_P, x_Q steps) for a point; None when P or Q is no point of an edge's inside."""
    if gv["ratios"] is not None:
        A, B, C, D = gv["names"]
        return A + D, B + C
    edges = tuple(steps[k].params.get("edge") if k in steps else None for k in ("x_P", "x_Q"))
    return edges if all(edges) else None


# --- Lambert ------------------------------------------------------------------------------------

OBLIQUE = 0.55        # how much of the view direction is along N: the face and both arrows show


def _lambert(solution, lang: str, renders: _Renders):
    from ..raster.problems import look_from, scene_from_problem
    problem = solution.problem
    gv = problem.given
    scene = scene_from_problem(problem, (SIZE, SIZE))
    verts = scene.mesh.points[scene.mesh.faces[0, :scene.mesh.counts[0]]]
    at = np.asarray(scene.probes["I"], dtype=np.float64)
    radius = float(np.max(np.linalg.norm(verts - at, axis=1))) or 1.0
    N = _value(solution, "N")
    has_normal = isinstance(N, tuple)
    lights = [(j, _value(solution, f"L.{j}")) for j in range(1, len(gv["lights"]) + 1)]
    lights = [(j, L) for j, L in lights if isinstance(L, tuple)]
    n_hat = _display_unit(N) if has_normal else np.array([0.0, 0.0, 1.0])
    tips = {"N": at + radius * n_hat} if has_normal else {}
    for j, L in lights:
        # toward the light: a point light near enough is reached, a far one shown by its direction
        S = gv["lights"][j - 1].position
        S = None if S is None else np.array([float(c) for c in S])
        near = S is not None and 0 < np.linalg.norm(S - at) <= LAMP_REACH * radius
        tips["L" if len(gv["lights"]) == 1 else f"L{_subscript(j)}"] = S if near else at + radius * _display_unit(L)
    # look across the plane of N and L (both arrows at their true angle), tilted towards N
    across = np.cross(n_hat, _display_unit(lights[0][1])) if lights else np.zeros(3)
    if not np.linalg.norm(across) > 1e-9:
        across = np.cross(n_hat, [1.0, 0, 0] if abs(n_hat[0]) < 0.9 else [0, 1.0, 0])
    view = OBLIQUE * n_hat + math.sqrt(1 - OBLIQUE ** 2) * across / np.linalg.norm(across)
    everything = np.vstack([verts] + [t[None] for t in tips.values()])
    camera = look_from(at + view * 4 * radius, at, everything, 1.0)
    camera = dataclasses.replace(camera, up=tuple(n_hat))      # N points up the page
    scene = dataclasses.replace(scene, camera=camera)
    frame = renders.frame("oblique", scene)
    window = _window_points(scene, verts)
    names = list(gv["face"]) if gv["face"] is not None else []
    marks = [Mark("polygon", tuple(window), style="solid")] if all(window) else []
    centre = _mean(window)
    marks += [Mark("point", (p,), n, anchor=_anchor_away(p, centre)) for n, p in zip(names, window) if p]
    base = _window_points(scene, [at])[0]
    arrows: dict = {}                      # one arrow for vectors of one direction: "N, L₁"
    for label, tip in tips.items():
        end = _window_points(scene, [tip])[0]
        if base and end:
            same = next((k for k in arrows if math.dist(k, end) < 1.0), end)
            arrows.setdefault(same, []).append(label)
    for end, labels in arrows.items():
        marks.append(Mark("arrow", (base, end), ", ".join(labels), style="bold", anchor=_anchor_away(end, base)))
    for end, labels in arrows.items():           # a sun on another arrow's line would read as its light
        sun = _sun(base, end) if any(k != "N" for k in labels) else []
        others = np.array([(*base, *e) for e in arrows if e != end]).reshape(-1, 4)
        if sun and not segments_crossing(others, label_box_of_marks(sun)).any():
            marks += sun
    if base:
        marks.append(Mark("point", (base,), ""))
    face = "".join(names)
    light_names = [k for k in tips if k != "N"]
    joined = _w(lang, "and").join(light_names) if light_names else "L"
    key = "lambert_given" if not names else ("lambert" if has_normal else "lambert_none")
    caption = _w(lang, key, face=face, lights=joined)
    alt = _w(lang, "lambert_alt" if names else "lambert_given_alt", face=face, lights=joined)
    rgb = renders.rgb("oblique", lambda: _rgb(frame, tint=LAMP))
    yield _cropped(renders, "oblique", rgb, marks, caption, alt, mask=frame.owner >= 0)


LAMP_REACH = 3.0      # a point light at most this many face radii away: its arrow ends on it
SUN_GAP, SUN_R = 16.0, 6.0    # the light's sign: a small sun this far past the arrow's tip


def _sun(base, tip) -> list:
    """The light's sign past the arrow's tip (base → tip points toward the light): a small
    circle and 8 rays."""
    d = math.dist(base, tip)
    if d < 1e-9:
        return []
    ux, uy = (tip[0] - base[0]) / d, (tip[1] - base[1]) / d
    cx, cy = tip[0] + SUN_GAP * ux, tip[1] + SUN_GAP * uy
    ring = tuple((cx + SUN_R * math.cos(k * math.pi / 6), cy + SUN_R * math.sin(k * math.pi / 6)) for k in range(12))
    rays = [Mark("segment", ((cx + 1.5 * SUN_R * math.cos(t), cy + 1.5 * SUN_R * math.sin(t)),
                             (cx + 2.2 * SUN_R * math.cos(t), cy + 2.2 * SUN_R * math.sin(t))), style="thin")
            for t in (k * math.pi / 4 for k in range(8))]
    return [Mark("polygon", ring, style="thin")] + rays


def label_box_of_marks(marks) -> tuple:
    """The box around the points of ``marks``."""
    xs, ys = [p[0] for m in marks for p in m.points], [p[1] for m in marks for p in m.points]
    return min(xs), min(ys), max(xs), max(ys)


def _display_unit(v) -> np.ndarray:
    """A direction to draw (an arrow of fixed length): not a course quantity."""
    a = np.array([float(c) for c in v])
    n = np.linalg.norm(a)
    return a / n if n > 0 else a


_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _subscript(j: int) -> str:
    return str(j).translate(_SUB)


_BUILDERS = {"backface": _backface, "zbuffer": _zbuffer, "depthsort": _depthsort,
             "gouraud": _gouraud, "phong": _phong, "lambert": _lambert}


# --- SVG ----------------------------------------------------------------------------------------

FONT_PX = 15
STROKE = {"solid": ("#1a1a1a", 2.0, None), "dashed": ("#1a1a1a", 1.6, "7 5"), "thin": ("#555", 1.0, None),
          "bold": ("#000", 3.0, None), "hidden": ("#808080", 1.5, "6 4")}
# label offset (unit direction, y down) for each anchor: the label sits on that side of its point
_DIR = {"n": (0, -1), "ne": (0.75, -0.75), "e": (1, 0), "se": (0.75, 0.75), "s": (0, 1),
        "sw": (-0.75, 0.75), "w": (-1, 0), "nw": (-0.75, -0.75), "c": (0, 0)}


def _xml_char(ch: str) -> bool:
    """A character XML 1.0 allows (and keeps: a parser turns \r into \n)."""
    c = ord(ch)
    return c in (0x9, 0xA) or 0x20 <= c <= 0xD7FF or 0xE000 <= c <= 0xFFFD or 0x10000 <= c <= 0x10FFFF


def _esc(text: str) -> str:
    """XML text and attribute escaping; characters XML does not allow (controls) dropped."""
    return _xml_escape("".join(ch for ch in str(text) if _xml_char(ch)), quote=True)


def _f(v: float) -> str:
    # Rounded to 6 places first: a coordinate on a half-hundredth (243.525 ± one ulp, which another
    # numpy or CPU may give) then prints the same on every machine.
    return f"{round(v, 6):.2f}".rstrip("0").rstrip(".")


def to_svg(fig: Figure) -> str:
    """One ``<svg>`` element: the PNG as a data: URI ``<image>``, then the marks.

    Self-contained: no script, no external reference, no ids (many figures share a page)."""
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{fig.width}" height="{fig.height}" '
           f'viewBox="0 0 {fig.width} {fig.height}" role="img" aria-label="{_esc(fig.alt)}" '
           f'font-family="DejaVu Sans, Liberation Sans, Arial, sans-serif" font-size="{FONT_PX}">',
           f"<title>{_esc(fig.alt)}</title>"]
    if fig.png is not None:
        w, h = png_size(fig.png)
        data = base64.b64encode(fig.png).decode("ascii")
        out.append(f'<image x="0" y="0" width="{w}" height="{h}" href="data:image/png;base64,{data}"/>')
    shapes, labels = [], []
    for m in fig.marks:
        shapes.append(_svg_shape(m))
        if m.label:
            labels.append(_svg_label(m))
            line = leader(m)
            if line:
                shapes.append(_svg_shape(Mark("segment", line, style="thin")))
    out += [s for s in shapes if s] + labels + ["</svg>"]
    return "\n".join(out)


def png_size(png: bytes) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    return int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")


def _stroke_attrs(style: str) -> str:
    colour, width, dash = STROKE.get(style, STROKE["solid"])
    return (f'fill="none" stroke="{colour}" stroke-width="{_f(width)}" stroke-linecap="round" '
            f'stroke-linejoin="round"' + (f' stroke-dasharray="{dash}"' if dash else ""))


def _svg_shape(m: Mark) -> str:
    pts = m.points
    if m.kind == "point":
        x, y = pts[0]
        r = 5 if m.style == "bold" else 3.5
        return f'<circle cx="{_f(x)}" cy="{_f(y)}" r="{r}" fill="#000" stroke="#fff" stroke-width="1.5"/>'
    if m.kind == "segment":
        (x1, y1), (x2, y2) = pts[0], pts[-1]
        return f'<line x1="{_f(x1)}" y1="{_f(y1)}" x2="{_f(x2)}" y2="{_f(y2)}" {_stroke_attrs(m.style)}/>'
    if m.kind == "polygon":
        return f'<polygon points="{" ".join(f"{_f(x)},{_f(y)}" for x, y in pts)}" {_stroke_attrs(m.style)}/>'
    if m.kind == "arrow":
        (x1, y1), (x2, y2) = pts[0], pts[-1]
        head = _arrow_head((x1, y1), (x2, y2), 14 if m.style == "bold" else 10)
        colour = STROKE.get(m.style, STROKE["solid"])[0]
        line_end = head[0] if head else (x2, y2)
        return (f'<line x1="{_f(x1)}" y1="{_f(y1)}" x2="{_f(line_end[0])}" y2="{_f(line_end[1])}" '
                f'{_stroke_attrs(m.style)}/>' +
                (f'<polygon points="{" ".join(f"{_f(x)},{_f(y)}" for x, y in head[1:])}" fill="{colour}"/>'
                 if head else ""))
    return ""


def _arrow_head(a, b, size: float):
    """(base of the head, tip, left barb, right barb), or None for a zero-length arrow."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.hypot(dx, dy)
    if length < 1e-9:
        return None
    size = min(size, 0.6 * length)
    ux, uy = dx / length, dy / length
    bx, by = b[0] - ux * size, b[1] - uy * size
    w = size * 0.45
    return (bx, by), b, (bx - uy * w, by + ux * w), (bx + uy * w, by - ux * w)


# DejaVu Sans Bold's advance widths of " " … "~" in hundredths of an em (the SVG's font; the bold
# face is the wider, so the box bounds the regular text too, and TikZ's narrower Latin Modern Sans)
_ADVANCE = (35, 46, 53, 84, 70, 101, 88, 31, 46, 46, 53, 84, 38, 42, 38, 37, 70, 70, 70, 70, 70, 70, 70, 70, 70,
            70, 40, 40, 84, 84, 84, 59, 100, 78, 77, 74, 84, 69, 69, 83, 84, 38, 38, 78, 64, 100, 84, 86, 74, 86,
            78, 73, 69, 82, 78, 111, 78, 73, 73, 46, 37, 46, 84, 50, 50, 68, 72, 60, 72, 68, 44, 72, 72, 35, 35,
            67, 35, 105, 72, 69, 72, 72, 50, 60, 48, 72, 66, 93, 65, 66, 59, 72, 37, 72, 84)
GAP = 9               # pixels between a point and its label


def _em(line: str) -> float:
    """The width of a line of text in em: a table, not the font file, so the same on every machine
    (a letter with a diacritic as wide as its base letter, a subscript digit 0.44, anything else 1)."""
    import unicodedata
    total = 0
    for ch in line:
        base = unicodedata.normalize("NFD", ch)[0]
        if 32 <= ord(base) < 127:
            total += _ADVANCE[ord(base) - 32]
        else:
            total += 44 if ch in _SUBSCRIPTS else 100
    return total / 100


def _label_at(m: Mark) -> tuple[float, float]:
    """Where a mark's label is anchored: the point it names (an arrow's or segment's end)."""
    return m.points[-1] if m.kind in ("arrow", "segment") else m.points[0]


def _label_ref(m: Mark) -> tuple[float, float]:
    """The point the label's anchor is taken from: its own point, or where place_labels moved it."""
    return m.at if m.at is not None else _label_at(m)


def _font_px(m: Mark) -> int:
    return FONT_PX - 2 if m.style == "thin" else (FONT_PX + 2 if m.style == "bold" else FONT_PX)


def _gap(m: Mark) -> float:
    return 0 if m.anchor == "c" else GAP


def label_box(m: Mark) -> tuple[float, float, float, float]:
    """The (x0, y0, x1, y1) a mark's label covers, in figure units, as :func:`to_svg` and
    :func:`to_tikz` place it (the text's width from DejaVu Sans' advance widths)."""
    x, y = _label_ref(m)
    dx, dy = _DIR.get(m.anchor, _DIR["ne"])
    x, y = x + dx * _gap(m), y + dy * _gap(m)
    size = _font_px(m)
    lines = str(m.label).split("\n")
    width = size * max(_em(t) for t in lines) + 2
    height = size * 1.15 * len(lines)
    left = x if dx > 0.1 else (x - width if dx < -0.1 else x - width / 2)
    top = y - height if dy < -0.1 else (y if dy > 0.1 else y - height / 2)
    return left, top, left + width, top + height


def leader(m: Mark):
    """The thin line from a label's point to its label, when place_labels moved the label away
    from it (no free place nearby); None when the label sits at its point or in its room."""
    if m.at is None or m.room is not None:
        return None
    p = _label_at(m)
    box = label_box(m)
    q = (min(max(p[0], box[0]), box[2]), min(max(p[1], box[1]), box[3]))   # the box's point nearest p
    return (p, q) if math.dist(p, q) > LEADER_MIN else None


LEADER_MIN = 12       # a label farther than this from its point gets a leader line


def _box_distance(box, p) -> float:
    return math.hypot(max(box[0] - p[0], 0, p[0] - box[2]), max(box[1] - p[1], 0, p[1] - box[3]))


def _along(line, lines: np.ndarray) -> int:
    """1 when a leader runs along a drawn line (its middle within 2 pixels of one: unseen)."""
    if not len(lines):
        return 0
    (x0, y0), (x1, y1) = line
    px, py = (x0 + x1) / 2, (y0 + y1) / 2
    ax, ay, dx, dy = lines[:, 0], lines[:, 1], lines[:, 2] - lines[:, 0], lines[:, 3] - lines[:, 1]
    t = np.clip(((px - ax) * dx + (py - ay) * dy) / np.maximum(dx * dx + dy * dy, 1e-12), 0, 1)
    return int(np.any(np.hypot(ax + t * dx - px, ay + t * dy - py) < 2))


def _cross(s, t) -> bool:
    """Whether two segments ((x, y), (x, y)) cross (touching ends do not count)."""
    def side(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    d1, d2 = side(t[0], t[1], s[0]), side(t[0], t[1], s[1])
    d3, d4 = side(s[0], s[1], t[0]), side(s[0], s[1], t[1])
    return d1 * d2 < 0 and d3 * d4 < 0


def _overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def outline_segments(marks) -> list:
    """Every drawn line of ``marks`` as ((x0, y0), (x1, y1)): segments, arrows' shafts, polygons' edges."""
    out = []
    for m in marks:
        if m.kind in ("segment", "arrow"):
            out.append((m.points[0], m.points[-1]))
        elif m.kind == "polygon":
            out += list(zip(m.points, m.points[1:] + m.points[:1]))
    return out


def segments_crossing(segments: np.ndarray, box, inset: float = 0.5) -> np.ndarray:
    """Which of ``segments`` (an (n, 4) array x0, y0, x1, y1) pass through ``box`` shrunk by
    ``inset`` (a line grazing an edge does not cross the text): Liang–Barsky clipping."""
    if not len(segments):
        return np.zeros(0, dtype=bool)
    x0, y0, x1, y1 = box[0] + inset, box[1] + inset, box[2] - inset, box[3] - inset
    px, py = segments[:, 0], segments[:, 1]
    dx, dy = segments[:, 2] - px, segments[:, 3] - py
    lo, hi = np.zeros(len(segments)), np.ones(len(segments))
    inside = np.ones(len(segments), dtype=bool)
    for p, q in ((-dx, px - x0), (dx, x1 - px), (-dy, py - y0), (dy, y1 - py)):
        parallel = np.abs(p) < 1e-12
        inside &= ~(parallel & (q < 0))
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(parallel, 0.0, q / np.where(parallel, 1.0, p))
        lo = np.where(~parallel & (p < 0), np.maximum(lo, t), lo)
        hi = np.where(~parallel & (p > 0), np.minimum(hi, t), hi)
    return inside & (lo <= hi)


_TRY_ANCHORS = ("ne", "nw", "se", "sw", "n", "s", "e", "w")
_FAR = (14, 24, 38, 56, 80, 110)   # distances a label moves away from its point, with a leader line


class _Page:
    """What a label must keep clear of: the drawn lines, the points' dots, the labels placed so
    far (and their leader lines), the canvas."""

    def __init__(self, marks, bounds):
        self.lines = np.array([(*a, *b) for a, b in outline_segments(marks)], dtype=float).reshape(-1, 4)
        self.dots = [(p[0] - 4, p[1] - 4, p[0] + 4, p[1] + 4) for m in marks if m.kind == "point" for p in m.points]
        self.boxes: dict = {}            # index of the mark → its label's box
        self.leaders: dict = {}          # index of the mark → its leader line (x0, y0, x1, y1)
        self.bounds = bounds

    def clashes(self, m: Mark) -> int:
        """How many things the label of ``m`` (as placed) runs into; 0: a free place."""
        box = label_box(m)
        room = m.room or self.bounds
        n = 0 if room is None or (room[0] <= box[0] and room[1] <= box[1] and box[2] <= room[2]
                                  and box[3] <= room[3]) else 100
        own = (m.points[0][0] - 4, m.points[0][1] - 4, m.points[0][0] + 4, m.points[0][1] + 4) \
            if m.kind == "point" else None
        lines = np.vstack([self.lines] + [np.array([s]) for s in self.leaders.values()])
        n += int(segments_crossing(lines, box).sum())
        n += sum(_overlap(box, b) for b in self.dots if b != own)
        n += sum(_overlap(box, b) for b in self.boxes.values())
        line = leader(m)
        if line is not None:           # a leader crossing another label or leader would point at it
            seg = np.array([[*line[0], *line[1]]])
            n += sum(bool(segments_crossing(seg, b)[0]) for b in self.boxes.values())
            n += sum(_cross(line, (s[:2], s[2:])) for s in self.leaders.values())
            n += _along(line, self.lines)
        elif m.kind == "point":        # read with the point nearest it: that must be its own
            mine = _box_distance(box, _label_at(m))
            n += sum(_box_distance(box, ((b[0] + b[2]) / 2, (b[1] + b[3]) / 2)) < mine - 1 for b in self.dots if b != own)
        return n

    def take(self, k: int, m: Mark) -> None:
        self.boxes[k] = label_box(m)
        line = leader(m)
        if line is not None:
            self.leaders[k] = (*line[0], *line[1])

    def drop(self, k: int) -> None:
        self.boxes.pop(k, None)
        self.leaders.pop(k, None)

    def first_free(self, m: Mark):
        """The first of ``m``'s places that clashes with nothing; None when there is none."""
        return next((o for o in _label_options(m) if self.clashes(o) == 0), None)


def place_labels(marks, bounds=None) -> tuple[Mark, ...]:
    """Each label put where it crosses no drawn line, no point and no label placed before it:
    the first free place among its candidates (its own side of the point first, then the other
    sides, then farther away with a leader line). A label with no free place may move one label
    it runs into to another free place; failing that it takes the place with the fewest clashes.
    ``bounds``: the canvas (x0, y0, x1, y1) labels must stay on (None: the figure grows to hold
    them); a mark's ``room``: the box its label must stay in."""
    page = _Page(marks, bounds)
    out = list(marks)
    stuck = []
    for k, m in enumerate(out):
        if m.label:
            free = page.first_free(m)
            if free is None:
                stuck.append(k)
                free = min(_label_options(m), key=page.clashes)      # the first of the fewest
            out[k] = free
            page.take(k, free)
    for k in stuck:
        _unstick(page, out, marks, k)
    return tuple(out)


def _unstick(page: _Page, out: list, marks, k: int) -> None:
    """Make room for label ``k`` by moving one label its box runs into to another free place."""
    box = label_box(out[k])
    for j in [j for j, b in page.boxes.items() if j != k and _overlap(box, b)]:
        page.drop(k)
        page.drop(j)
        for other in _label_options(marks[j]):
            if page.clashes(other) == 0:
                page.take(j, other)
                mine = page.first_free(marks[k])
                if mine is not None:
                    out[j], out[k] = other, mine
                    page.take(k, mine)
                    return
                page.drop(j)
        page.take(j, out[j])
        page.take(k, out[k])


def _label_options(m: Mark):
    """Candidate places of a label, the preferred first."""
    yield m
    x, y = _label_at(m)
    if m.room is not None:                   # anywhere in its room, the nearer its middle the better
        yield from _room_options(m)
        return
    if m.anchor == "c" or m.kind == "label":
        step = _font_px(m) * 0.6
        shifts = sorted({(i, j) for i in range(-6, 7) for j in range(-6, 7) if (i, j) != (0, 0)},
                        key=lambda ij: (ij[0] ** 2 + ij[1] ** 2, abs(ij[0]), ij))
        if m.kind == "label" and m.anchor != "c":          # a tick or an axis name: up and down first
            shifts = sorted(shifts, key=lambda ij: (ij[0] != 0, ij[0] ** 2 + ij[1] ** 2, ij))
        for i, j in shifts:
            yield dataclasses.replace(m, at=(x + i * step, y + j * step))
        return
    for a in _TRY_ANCHORS:
        if a != m.anchor:
            yield dataclasses.replace(m, anchor=a)
    for far in _FAR:
        for k in range(16):
            t = 2 * math.pi * k / 16
            ux, uy = math.cos(t), -math.sin(t)
            yield dataclasses.replace(m, anchor=_anchor_of(ux, uy), at=(x + far * ux, y + far * uy))


def _anchor_of(ux: float, uy: float) -> str:
    angle = math.degrees(math.atan2(-uy, ux)) % 360
    return ("e", "ne", "n", "nw", "w", "sw", "s", "se")[int(((angle + 22.5) % 360) // 45)]


def _room_options(m: Mark):
    """A label in a box (a z-buffer cell): its middle, then 7 × 7 places across the box."""
    x0, y0, x1, y1 = m.room
    bx0, by0, bx1, by1 = label_box(dataclasses.replace(m, at=None))
    w, h = bx1 - bx0, by1 - by0
    cx, cy = _label_at(m)
    spots = [(x0 + w / 2 + (x1 - x0 - w) * i / 6, y0 + h / 2 + (y1 - y0 - h) * j / 6)
             for i in range(7) for j in range(7)]
    spots.sort(key=lambda p: (round((p[0] - cx) ** 2 + (p[1] - cy) ** 2, 6), p))
    for p in spots:
        yield dataclasses.replace(m, at=p)


def _svg_label(m: Mark) -> str:
    x, y = _label_ref(m)
    dx, dy = _DIR.get(m.anchor, _DIR["ne"])
    x, y = x + dx * _gap(m), y + dy * _gap(m)
    text_anchor = "start" if dx > 0.1 else ("end" if dx < -0.1 else "middle")
    size = _font_px(m)
    lines = str(m.label).split("\n")
    # the block of lines sits above, below or centred on the point, as the anchor says
    height = size * 1.15 * len(lines)
    top = y - height if dy < -0.1 else (y if dy > 0.1 else y - height / 2)
    weight = ' font-weight="bold"' if m.style == "bold" else ""
    tspans = "".join(f'<tspan x="{_f(x)}" y="{_f(top + size * (0.9 + 1.15 * k))}">{_esc(t)}</tspan>'
                     for k, t in enumerate(lines))
    return (f'<text text-anchor="{text_anchor}" font-size="{size}"{weight} fill="#000" stroke="#fff" '
            f'stroke-width="3.5" stroke-linejoin="round" paint-order="stroke">{tspans}</text>')


# --- TikZ ---------------------------------------------------------------------------------------

_TEX_SPECIAL = {"\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "%": r"\%",
                "#": r"\#", "_": r"\_", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}", '"': r"\textquotedbl{}",
                "[": "{[}", "]": "{]}", "\ufffd": r'{\fontspec{DejaVu Sans}\char"FFFD}'}     # lualatex stops on U+FFFD itself
_SUBSCRIPTS = {ch: str(i) for i, ch in enumerate("₀₁₂₃₄₅₆₇₈₉")}


def tex_escape(text: str) -> str:
    """Untrusted text printed literally by (Lua)LaTeX: every special character made a letter,
    control characters dropped, subscript digits as \\textsubscript (fonts lack their glyphs)."""
    out = []
    for ch in str(text):
        if ch in _TEX_SPECIAL:
            out.append(_TEX_SPECIAL[ch])
        elif ch in _SUBSCRIPTS:
            out.append(r"\textsubscript{" + _SUBSCRIPTS[ch] + "}")
        elif ch == "\n":
            out.append(r"\\")
        elif ord(ch) < 32 or ord(ch) == 127:
            continue
        else:
            out.append(ch)
    return "".join(out)


_SAFE_PATH = re.compile(r"[A-Za-z0-9._/\-]+")
_TIKZ_STYLE = {"solid": "line width=0.9pt", "dashed": "line width=0.7pt, dashed", "thin": "line width=0.4pt, gray",
               "bold": "line width=1.3pt", "hidden": "line width=0.6pt, gray, densely dashed"}
_TIKZ_ANCHOR = {"n": "south", "ne": "south west", "e": "west", "se": "north west", "s": "north",
                "sw": "north east", "w": "east", "nw": "south east", "c": "center"}


def to_tikz(fig: Figure, png_path: str, width_cm: float) -> str:
    """A ``tikzpicture``: ``\\includegraphics`` of ``png_path`` (the lead writes the PNG there),
    the marks on top, ``width_cm`` wide. Needs only ``tikz`` and ``graphicx``.

    ``png_path`` must be a plain relative or absolute path (letters, digits, ``. _ / -``): it
    is written into the document unescaped, so anything else is refused."""
    if fig.png is not None and not _SAFE_PATH.fullmatch(png_path or ""):
        raise ValueError(f"figure path {png_path!r}: use letters, digits and . _ / - only")
    u = width_cm / fig.width
    lines = [rf"\begin{{tikzpicture}}[x={u:.5f}cm, y=-{u:.5f}cm, font=\sffamily]",
             rf"\path[use as bounding box] (0,0) rectangle ({fig.width},{fig.height});"]
    if fig.png is not None:
        w, _ = png_size(fig.png)
        lines.append(rf"\node[anchor=north west, inner sep=0pt] at (0,0) "
                     rf"{{\includegraphics[width={w * u:.4f}cm]{{{png_path}}}}};")
    labels = []
    for m in fig.marks:
        shape = _tikz_shape(m)
        if shape:
            lines.append(shape)
        if m.label:
            labels.append(_tikz_label(m, u))
            line = leader(m)
            if line:
                lines.append(_tikz_shape(Mark("segment", line, style="thin")))
    lines += labels + [r"\end{tikzpicture}"]
    return "\n".join(lines)


def _c(p) -> str:
    return f"({_f(p[0])},{_f(p[1])})"


def _tikz_shape(m: Mark) -> str:
    style = _TIKZ_STYLE.get(m.style, _TIKZ_STYLE["solid"])
    if m.kind == "point":
        r = "2.2pt" if m.style == "bold" else "1.6pt"
        return rf"\fill[black, draw=white, line width=0.5pt] {_c(m.points[0])} circle[radius={r}];"
    if m.kind == "segment":
        return rf"\draw[{style}] {_c(m.points[0])} -- {_c(m.points[-1])};"
    if m.kind == "polygon":
        return rf"\draw[{style}] " + " -- ".join(_c(p) for p in m.points) + " -- cycle;"
    if m.kind == "arrow":
        return rf"\draw[{style}, -latex] {_c(m.points[0])} -- {_c(m.points[-1])};"
    return ""


def _tikz_label(m: Mark, u: float) -> str:
    """The label as a node the size of the SVG's (the font in figure units, ``u`` cm each), so the
    places :func:`place_labels` found hold on the PDF page too."""
    anchor = _TIKZ_ANCHOR.get(m.anchor, "south west")
    pt = _font_px(m) * u * PT_PER_CM
    weight = r"\bfseries" if m.style == "bold" else ""
    # the box keeps clear of its point (outer sep), as the SVG label keeps its gap
    dx, dy = _DIR.get(m.anchor, _DIR["ne"])
    gap = (f"inner xsep={u * PT_PER_CM:.2f}pt, inner ysep=0pt, outer xsep={abs(dx) * _gap(m) * u * PT_PER_CM:.2f}pt, "
           f"outer ysep={abs(dy) * _gap(m) * u * PT_PER_CM:.2f}pt")
    return (rf"\node[anchor={anchor}, {gap}, fill=white, fill opacity=0.75, text opacity=1, "
            rf"align=center, font=\sffamily\fontsize{{{pt:.2f}pt}}{{{1.15 * pt:.2f}pt}}\selectfont{weight}] "
            rf"at {_c(_label_ref(m))} {{{tex_escape(m.label)}}};")


PT_PER_CM = 72.27 / 2.54
CM_PER_PX = 9.0 / FONT_PX / PT_PER_CM     # a label's 15 figure units print at 9 pt
FIGURE_MAX_CM = 16.0                      # the page's text width, less a little


def print_width_cm(fig: Figure) -> float:
    """How wide the PDF prints ``fig``: labels at 9 pt, a wide figure narrowed to the page."""
    return round(min(FIGURE_MAX_CM, fig.width * CM_PER_PX), 3)
