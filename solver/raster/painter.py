"""Painter's algorithm: the solver's depth-sort order, split pieces included.

Two sources of the order, one use of it:

* a depth-sort problem's own solution (``Scene.painter``, made by :mod:`solver.raster.problems`
  from :func:`solver.topics.depthsort.pieces`): pieces in world coordinates, drawn in the order
  of ``draw_order``;
* any other scene: the visible polygons in *window* coordinates (x, y in pixels, z the window
  depth, smaller nearer: the course's parallel view along +z) are handed to the depth-sort
  solver as a problem of their own (float path, exact fallback), as triangles (a triangle is
  planar in floats, a projected quad need not be).

Either way the result is a set of polygons to cover in order, each with the index of the
clipped polygon whose shading it takes (a piece is shaded as a part of its whole polygon).
"""

from __future__ import annotations

import numpy as np

from .pipeline import Polygons, clip, project, triangulate
from .scene import RenderError, Scene

MAX_SORTED = 200          # polygons handed to the depth-sort solver (its pair tests are O(n²) in Python)


def _polygons(verts: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    K = max((len(v) for v in verts), default=3)
    faces = np.full((len(verts), K), -1, dtype=np.int64)
    start = 0
    for i, v in enumerate(verts):
        faces[i, :len(v)] = np.arange(start, start + len(v))
        start += len(v)
    counts = np.array([len(v) for v in verts], dtype=np.int64)
    return faces, counts, (np.vstack(verts) if verts else np.zeros((0, 3)))


def scene_pieces(scene: Scene, polys: Polygons, W: int, H: int):
    """The scene's painter list (face index, world vertices) as window polygons to cover."""
    pid_of_face = {int(f): p for p, f in enumerate(polys.face)}
    items = [(pid_of_face[f], np.asarray(v, dtype=np.float64)) for f, v in scene.painter if f in pid_of_face]
    faces, counts, pts = _polygons([v for _, v in items])
    hom = project(pts, scene.camera.matrix(W, H))
    owner = np.array([p for p, _ in items], dtype=np.int64)
    out = clip(hom, np.zeros((len(pts), 0)), faces, counts, np.arange(len(items)), W, H)
    return out, owner[out.face]


def painter_polygons(polys: Polygons):
    """Sort the window-space polygons with the depth-sort solver and return its pieces in order."""
    from ..problem import parse_problem
    from ..solve import solve
    from ..topics.depthsort import Undefined

    tri, tri_poly = triangulate(polys)
    xyz = polys.xyz
    e1 = xyz[tri[:, 1], :2] - xyz[tri[:, 0], :2]
    e2 = xyz[tri[:, 2], :2] - xyz[tri[:, 0], :2]
    area = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    tri, tri_poly = tri[area != 0], tri_poly[area != 0]
    if len(tri) > MAX_SORTED:
        raise RenderError(f"painter's algorithm: {len(tri)} triangles to depth-sort, at most {MAX_SORTED} "
                          "(the solver's exact depth sort); use the depth buffer (--hidden zbuffer)")
    if not len(tri):
        return _empty()
    lines = ['id = "render-painter"', 'topic = "depthsort"', 'title = { vi = "painter", en = "painter" }',
             "[given.polygons]"]
    for t, ids in enumerate(tri):
        lines.append(f"t{t} = [" + ", ".join("[" + ", ".join(repr(float(c)) for c in xyz[v]) + "]" for v in ids) + "]")
    solution = solve(parse_problem("\n".join(lines)), exact=False, ask=["draw_order"])
    order = solution.answers.get("draw_order")
    if order is None or isinstance(order, Undefined):
        reason = getattr(order, "code", "no order")
        raise RenderError(f"painter's algorithm: the depth sort found no drawing order ({reason}); "
                          "use the depth buffer (--hidden zbuffer)")
    steps = {s.name: s.value for s in solution.steps}
    verts, owner = [], []
    for name in order:
        root = int(name.split(".", 1)[0][1:])
        if name.startswith(f"t{root}") and "." not in name:
            v = xyz[tri[root]]
        else:
            v = np.array([[float(c) for c in p] for p in steps[f"piece.{name}"]])
        verts.append(v)
        owner.append(tri_poly[root])
    faces, counts, pts = _polygons(verts)
    return Polygons(pts, np.zeros((len(pts), 0)), faces, counts, np.arange(len(verts))), np.array(owner)


def _empty():
    z = np.zeros((0, 3), dtype=np.int64)
    return Polygons(np.zeros((0, 3)), np.zeros((0, 0)), z, np.zeros(0, dtype=np.int64),
                    np.zeros(0, dtype=np.int64)), np.zeros(0, dtype=np.int64)
