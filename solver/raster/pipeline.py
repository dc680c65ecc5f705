"""The rasterizer, as a list of stages (tinyrenderer's ``our_gl.cpp``): compiled loops (numba,
:mod:`solver.raster.kernels`) per face (normals and the back-face test in one pass), per vertex
(projection, clip outcodes, the divide), per clipped polygon, per row span, per fragment and
per pixel written; numpy around them (a small frame runs the same loops interpreted, see
:class:`kernels.Kernel`). Why the per-face and per-vertex stages compiled too: once culling halves
the covering, a dozen numpy temporaries per face and vertex were most of a culled frame
(bench/render_speed.py).

    cull        → drop back faces by the solver's rule (V·N, in world space, before any pixel work)
    project     → world points to homogeneous window coordinates (one 4 × 4 matrix)
    clip        → polygons against the near and far planes and the viewport's sides, in the
                  order the faces are given (ties in depth, and the order without one)
    setup       → polygons to triangles (a fan when convex, ear clipping when not)
    cover       → OpenGL's coverage rules: vertices snapped to 1/256 pixel (ties to even),
                  samples at pixel centres, a top-left fill rule; exact spans, one per triangle
                  and row (pixel for pixel what Mesa's llvmpipe covers: tests/test_raster_llvmpipe.py)
    depth/order → hidden surfaces: depth buffer (nearest wins, ties by the ``depth_test``
                  convention), painter's order (later wins, no depths at all) or none (listed order)

cover and depth/order are compiled loops (numba, :mod:`solver.raster.kernels`: numpy reached
4–8x llvmpipe's frame time, the loops 1.5–2.5x, bench/render_speed.py), and the renderer runs them
as one pass (:func:`cover_and_resolve`: each span goes straight into the buffers). :func:`cover`,
:meth:`Spans.expand`, :func:`fragment_depths` and :func:`depth_test` give the same stages one by
one, as spans and fragments, from the same compiled setup, span and depth-test code.
    interpolate → the shader's varyings at each *visible* pixel by the course's scan line over the
                  whole polygon (``formulas.edge_weight``, ``span_weight``, ``lerp``)
    shade       → the shader (a swappable part: it knows the lights, the rasterizer does not)
    write       → a :class:`Frame`: intensity, owner face, depth (a flat shader: one value per
                  polygon, written straight from the owner buffer, no per-pixel list at all)

Window coordinates: x right, y down, pixel (i, j) covers [i, i+1) × [j, j+1) with its sample
at the centre (i + ½, j + ½); depth z in [0, 1], smaller is nearer (the course's convention).
Shading is deferred: only the pixel that survives the hidden-surface stage is interpolated and
shaded, and a flat shader computes one intensity per face.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import formulas
from . import kernels
from .scene import RenderError, Scene

SUB = kernels.SUB         # subpixel steps per pixel: 256 (8 bits, as in llvmpipe and most GPUs)
GUARD = 0                 # pixels kept beyond the viewport's sides before clipping: none, as llvmpipe
HIDDEN = ("zbuffer", "painter", "none")


@dataclass(frozen=True, eq=False)
class Frame:
    """A rendered picture. ``image``: intensity per pixel (0 where nothing is drawn);
    ``owner``: face index per pixel (−1: background); ``depth``: window depth (inf: background),
    None without a depth buffer; ``undefined``: pixels whose intensity is undefined (a zero
    interpolated normal, a degenerate face); ``stats``: what each stage did."""

    image: np.ndarray
    owner: np.ndarray
    depth: np.ndarray | None
    undefined: np.ndarray
    names: tuple = ()
    stats: dict = field(default_factory=dict)

    def pixel_of(self, window_xy) -> tuple[int, int]:
        """(column, row) of the pixel containing a window point."""
        return int(np.floor(window_xy[0])), int(np.floor(window_xy[1]))


SHADE_BLOCK = 1 << 18          # pixels shaded at once (about 256k: a few MB of varyings)


@dataclass(frozen=True, eq=False)
class Polygons:
    """Window-space polygons after clipping: vertex positions (V × 3: x, y, z), the shader's
    varyings (V × C), faces padded with −1 (P × K), vertex counts, and the mesh face of each."""

    xyz: np.ndarray
    var: np.ndarray
    faces: np.ndarray
    counts: np.ndarray
    face: np.ndarray


# --- cull -----------------------------------------------------------------------------------

def face_normals(points: np.ndarray, faces: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """N = (v_j − v_1) × (v_k − v_1) for the first non-collinear triple (the solver's rule:
    (v1, v2, v3), else the next (1, j, k) in order, j < k < the face's vertex count).

    Why here and not after projection: the course decides visibility in world space, and a
    face dropped now costs no projection, clipping or covering. One compiled pass over the
    faces (:func:`kernels.normals_cull`), with :func:`solver.geometry.face_normal`'s arithmetic.
    """
    N, _ = _normals_cull(None, points, faces, counts, None)
    return N


def cull(scene: Scene, points: np.ndarray, faces: np.ndarray, counts: np.ndarray, N: np.ndarray) -> np.ndarray:
    """Visible faces by the solver's back-face rule: V = P − v1 toward the eye (parallel view:
    V = −direction), visible iff V·N ≥ 0; ``view_vector = from_eye`` flips V and the test, and
    ``edge_on = hidden`` makes V·N = 0 hidden. A degenerate face (N = 0) is dropped."""
    return _normals_cull(scene, points, faces, counts, N)[1]


def _normals_cull(scene, points, faces, counts, N):
    """(N, keep) in one pass (:func:`kernels.normals_cull`): N computed when None is given;
    keep by the back-face rule of :func:`cull` when a scene is given, else N ≠ 0."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    counts = np.ascontiguousarray(counts, dtype=np.int64)
    F = len(faces)
    with_normals = N is None
    N = np.empty((F, 3)) if with_normals else np.ascontiguousarray(N, dtype=np.float64).reshape(F, 3)
    keep = np.empty(F, dtype=bool)
    if F == 0:
        return N, keep
    mode, vec, to_eye, keep_edge_on = 0, np.zeros(3), True, True
    if scene is not None:
        cam = scene.camera
        to_eye = scene.convention("view_vector") == "to_eye"
        keep_edge_on = scene.convention("edge_on") != "hidden"
        if cam.parallel:
            d = np.asarray(cam.direction, dtype=np.float64)
            mode, vec = 2, np.ascontiguousarray(-d if to_eye else d)
        else:
            mode, vec = 1, np.ascontiguousarray(np.asarray(cam.eye, dtype=np.float64).reshape(3))
    kernels.normals_cull(points, faces, counts, N, with_normals, mode, vec, to_eye, keep_edge_on, keep)
    return N, keep


# --- project --------------------------------------------------------------------------------

def project(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """Homogeneous window coordinates (x·w, y·w, z·w, w): one matrix product for every vertex.
    The divide by w waits until after clipping (a point behind the eye has w ≤ 0)."""
    return _affine(points, matrix)


def _affine(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """[points, 1] @ matrix.T, entry by entry (:func:`kernels.affine`): a product with an inner
    size of 4 gains nothing from BLAS, and BLAS threads fight the renderer for the cores."""
    points = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    matrix = np.ascontiguousarray(matrix, dtype=np.float64)
    return kernels.affine(points, matrix, np.empty((len(points), matrix.shape[0])))


# --- clip -----------------------------------------------------------------------------------

def _planes(W: int, H: int) -> list:
    """Clip planes as (a, b, c, d): inside iff a x + b y + c z + d w ≥ 0 (homogeneous window
    coordinates): near (z ≥ 0), far (z ≤ w), and the viewport's four sides."""
    return [(0, 0, 1, 0), (0, 0, -1, 1),
            (1, 0, 0, GUARD), (-1, 0, 0, W + GUARD), (0, 1, 0, GUARD), (0, -1, 0, H + GUARD)]


def clip(hom: np.ndarray, var: np.ndarray, faces: np.ndarray, counts: np.ndarray,
         face_ids: np.ndarray, W: int, H: int) -> Polygons:
    """Sutherland–Hodgman in homogeneous coordinates, for the few polygons that cross a plane.

    Why: a vertex behind the eye has no window position, and edge functions must stay within
    int64. A polygon inside the view is left exactly as projected (no new vertices); one that
    crosses a side is cut at that side, as llvmpipe cuts it (measured: its coverage of such
    triangles then matches pixel for pixel), so the new vertices snap to the same subpixels.
    The polygons keep the order of the faces (:func:`kernels.clip_polygons`): on an exact depth
    tie the earlier face wins, as OpenGL draws primitives in the order they are given.
    """
    planes = np.array(_planes(W, H), dtype=np.float64)
    hom = np.ascontiguousarray(hom, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    xyz0 = np.empty((len(hom), 3))
    status = kernels.clip_classify(hom, faces, planes, xyz0)
    if not (status == 1).any():              # nothing crosses a plane: no new vertices
        inside = status == 0
        return Polygons(xyz0, var, faces[inside], counts[inside], face_ids[inside])
    var = np.ascontiguousarray(var, dtype=np.float64).reshape(len(hom), -1)
    out = kernels.clip_polygons(hom, var, faces, np.ascontiguousarray(counts, dtype=np.int64), status,
                                planes, xyz0, np.ascontiguousarray(face_ids, dtype=np.int64))
    return Polygons(*out)


# --- setup ----------------------------------------------------------------------------------

def triangulate(polys: Polygons) -> tuple[np.ndarray, np.ndarray]:
    """Triangles (T × 3 vertex indices) and the polygon each belongs to.

    A convex polygon is a fan from its first vertex (the top-left rule then draws a pixel on a
    diagonal once, so the union is the polygon); a non-convex one is ear-clipped (the solver's
    exact 2D code). Zero-area pieces are dropped later by the cover stage.
    """
    faces, counts = polys.faces, polys.counts
    P, K = faces.shape
    if K == 3:                                   # a mesh of triangles: nothing to do
        return faces.copy(), np.arange(P)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    tri, own, convex = kernels.fans(np.ascontiguousarray(polys.xyz, dtype=np.float64), faces,
                                    np.ascontiguousarray(counts, dtype=np.int64))
    if convex.all():                             # in the listed (drawing) order already
        return tri, own
    tris, owner = [tri], [own]
    for p in np.nonzero(~convex)[0]:
        from ..topics._polygon2d import triangulate as ear_clip
        ids = faces[p, :counts[p]]
        pts = [tuple(polys.xyz[v, :2]) for v in ids]
        where = {pt: v for pt, v in zip(pts, ids)}
        try:
            pieces = ear_clip(pts)
        except ValueError:           # not simple after projection: draw nothing rather than guess
            continue
        for t in pieces:
            tris.append(np.array([[where[t[0]], where[t[1]], where[t[2]]]]))
            owner.append(np.array([p]))
    tri = np.vstack(tris).astype(np.int64)
    own = np.concatenate(owner).astype(np.int64)
    order = np.argsort(own, kind="stable")      # keep the listed (drawing) order of the faces
    return tri[order], own[order]


# --- cover ----------------------------------------------------------------------------------

def snap(xy: np.ndarray) -> np.ndarray:
    """Window x or y to integer subpixel units measured from the pixel-centre lattice
    (sample of pixel i at i·256): round(256·x) − 128, ties to even (as llvmpipe's lrintf)."""
    return (np.rint(xy * SUB) - SUB // 2).astype(np.int64)


@dataclass(frozen=True, eq=False)
class Spans:
    """Covered samples as row spans: triangle, row j, first column ``lo``, ``count`` pixels, and
    the window depth at the span's first pixel and its step per pixel (when depth is wanted)."""

    tri: np.ndarray
    j: np.ndarray
    lo: np.ndarray
    count: np.ndarray
    z_lo: np.ndarray | None = None
    z_dx: np.ndarray | None = None

    @property
    def fragments(self) -> int:
        return int(self.count.sum())

    def expand(self, W: int):
        """Per fragment: pixel index (row·W + column), triangle, column offset in its span, and
        the span it belongs to (int32 throughout: half the memory traffic)."""
        return kernels.expand_spans(self.tri, self.j, self.lo, self.count, W)


def cover(X: np.ndarray, Y: np.ndarray, W: int, H: int, planes=None) -> Spans:
    """Every (triangle, pixel) whose sample is inside, as exact spans row by row.

    Setup: each snapped triangle is oriented so its signed area is positive (zero area after
    snapping draws nothing), and each edge gets a bias: 0 for a top or left edge, 1 otherwise,
    so that an integer edge value E − bias ≥ 0 reads "inside, or on a top/left edge" (the fill
    rule: a pixel whose centre lies on an edge shared by two triangles is drawn exactly once).
    In window space with y down a positive area runs clockwise on screen, the interior lies
    to the right of each edge: an edge going up (dy < 0) is a left edge, a horizontal edge
    going right (dy = 0, dx > 0) is a top edge.

    Edge e keeps the samples with A·i + B·j + C ≥ 0 (integers: 1/256-pixel units, the fill
    rule's bias in C). On row j that is i ≥ q or i ≤ q with q = −(B·j + C)/A: one division,
    exact in float64 here (|A·i|, |B·j|, |C| < 2^53, and a non-integer quotient is at least
    1/|A| from an integer). A horizontal edge (A = 0) only limits the rows. Why spans: no
    sample outside a triangle is ever looked at, small and large triangles take one path.
    The spans come triangle by triangle, row by row (:func:`kernels.cover_spans`).
    ``planes`` (from :func:`depth_planes`) adds each span's depth at its first pixel.
    """
    X = np.ascontiguousarray(X, dtype=np.int64).reshape(-1, 3)
    Y = np.ascontiguousarray(Y, dtype=np.int64).reshape(-1, 3)
    if planes is None:
        none = np.zeros(0)
        tri, j, lo, count, _, _ = kernels.cover_spans(X, Y, W, H, False, none, none, none, none, none)
        return Spans(tri, j, lo, count)
    px0, py0, pz0, gx, gy = (np.ascontiguousarray(a, dtype=np.float64) for a in planes)
    return Spans(*kernels.cover_spans(X, Y, W, H, True, px0, py0, pz0, gx, gy))


# --- depth ----------------------------------------------------------------------------------

def depth_planes(x: np.ndarray, y: np.ndarray, Z: np.ndarray):
    """z = z0 + gx·(i − x0) + gy·(j − y0) per triangle, i, j on the sample lattice (pixel i's
    centre at i), from the vertices' window positions as projected (not snapped): depth is
    linear in window space, as OpenGL interpolates it (llvmpipe sets up the plane the same way).
    """
    x, y = x - 0.5, y - 0.5
    ex1, ey1, ez1 = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], Z[:, 1] - Z[:, 0]
    ex2, ey2, ez2 = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], Z[:, 2] - Z[:, 0]
    area = ex1 * ey2 - ex2 * ey1
    with np.errstate(divide="ignore", invalid="ignore"):
        gx = (ez1 * ey2 - ez2 * ey1) / area
        gy = (ex1 * ez2 - ex2 * ez1) / area
    return x[:, 0], y[:, 0], Z[:, 0], gx, gy


def fragment_depths(spans: Spans, k: np.ndarray, span: np.ndarray, dtype) -> np.ndarray:
    """Depth of each fragment: the plane at its span's first pixel, then a step per pixel
    (in the buffers' precision)."""
    dtype = np.dtype(dtype)
    z_lo, z_dx = spans.z_lo.astype(dtype), spans.z_dx.astype(dtype)
    return kernels.fragment_depths(z_lo, z_dx, k, span, np.empty(len(k), dtype=dtype))


def depth_test(pix: np.ndarray, tri: np.ndarray, z: np.ndarray, n_pix: int, later_wins: bool, dtype):
    """The depth buffer, resolved in one pass over the fragments: the nearest depth per pixel,
    and among the fragments at that depth the first drawn (test z < Depth) or the last drawn
    (z ≤ Depth) — exactly what the sequential loop of the slides leaves in the buffers."""
    depth = np.full(n_pix, np.inf, dtype=dtype)
    owner = np.full(n_pix, -1, dtype=np.int32)
    kernels.depth_resolve(pix, tri.astype(np.int32, copy=False), np.asarray(z, dtype=dtype),
                          depth, owner, bool(later_wins))
    return owner, depth


def cover_and_resolve(X: np.ndarray, Y: np.ndarray, W: int, H: int, planes, later_wins: bool, dtype):
    """cover → depth/order in one pass, as the renderer runs them: each span of :func:`cover`
    goes straight into the buffers, with the depth of :func:`fragment_depths` and the test of
    :func:`depth_test` (``planes`` given), or the painter's order (``planes`` None: triangles come
    in drawing order, the last one wins, no depth is computed at all).

    Why one pass: the list of fragments (two per pixel at depth complexity 2) cost more to
    write and read back than covering and testing them (measured: bench/render_speed.py).
    Returns (owner triangle per pixel, −1: none; depth buffer or None; fragment count).
    """
    X = np.ascontiguousarray(X, dtype=np.int64).reshape(-1, 3)
    Y = np.ascontiguousarray(Y, dtype=np.int64).reshape(-1, 3)
    owner = np.full(W * H, -1, dtype=np.int32)
    if planes is None:
        none = np.zeros(0)
        n = kernels.cover_resolve(X, Y, W, H, False, False, none, none, none, none, none,
                                  np.zeros(3, dtype=dtype), owner)
        return owner, None, n
    depth = np.full(W * H, np.inf, dtype=dtype)
    px0, py0, pz0, gx, gy = (np.ascontiguousarray(a, dtype=np.float64) for a in planes)
    n = kernels.cover_resolve(X, Y, W, H, True, bool(later_wins), px0, py0, pz0, gx, gy, depth, owner)
    return owner, depth, n


# --- interpolate ----------------------------------------------------------------------------

def scanline_interpolate(polys: Polygons, pid: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """The varyings at points (px, py) of polygons ``pid``, by the course's scan line:
    on the line y = py, the nearest edge crossing on each side (the slides' I4 and I5: a
    weight along the edge by y), then along the span by x (I6). Horizontal edges are skipped
    (0/0), as the solver skips them; a point on an edge or a vertex takes that edge's value.

    Why the whole polygon and not its triangles: the Gouraud rectangle reads 23/4 at its
    centre, as in the solver, and not 5 or 6.5 (which diagonal would it be?).
    """
    out = np.empty((len(pid), polys.var.shape[1]))
    kernels.scanline_interpolate(np.ascontiguousarray(polys.xyz, dtype=np.float64),
                                 np.ascontiguousarray(polys.var, dtype=np.float64),
                                 np.ascontiguousarray(polys.faces, dtype=np.int64),
                                 np.ascontiguousarray(polys.counts, dtype=np.int64),
                                 np.ascontiguousarray(pid, dtype=np.int64),
                                 np.ascontiguousarray(px, dtype=np.float64),
                                 np.ascontiguousarray(py, dtype=np.float64), out)
    return out


# --- the pipeline ---------------------------------------------------------------------------

def render(scene: Scene, size: tuple | None = None, shading=None, hidden: str | None = None,
           cull_faces: bool | None = None, dtype=np.float64) -> Frame:
    """Draw ``scene``. ``shading``: "flat", "gouraud", "phong" or a shader object (see
    :mod:`solver.raster.shaders`); ``hidden``: "zbuffer", "painter" or "none"; ``cull_faces``:
    back-face culling (default: the scene's); ``dtype``: float64 or float32 buffers."""
    from .shaders import make_shader

    W, H = size or scene.size
    if not (1 <= W <= 16384 and 1 <= H <= 16384):
        raise RenderError(f"image size {W} x {H}: each side must be 1 to 16384 pixels")
    hidden = hidden or scene.hidden
    if hidden not in HIDDEN:
        raise RenderError(f"hidden-surface method {hidden!r}: expected one of {', '.join(HIDDEN)}")
    dtype = np.dtype(dtype)
    shader = make_shader(shading or scene.shading, scene)
    mesh = scene.mesh
    pts = mesh.points
    if not np.isfinite(pts).all():
        raise RenderError("the mesh has a coordinate that is not a finite number (NaN or inf)")
    stats = {"faces": mesh.face_count}
    n_pix = W * H
    faces, counts = mesh.faces, mesh.counts
    ids = np.arange(mesh.face_count)
    # cull
    do_cull = cull_faces if cull_faces is not None else scene.cull
    N, keep = _normals_cull(scene if do_cull else None, pts, faces, counts, None)
    stats["culled"] = int(len(ids) - keep.sum())
    # vertex stage of the shader (per vertex or per face, only for faces kept)
    var = shader.vertex(scene, N, keep)
    # project + clip
    hom = project(pts, scene.camera.matrix(W, H))
    polys = clip(hom, var, faces[keep], counts[keep], ids[keep], W, H)
    stats["polygons"] = len(polys.counts)
    # setup + cover + hidden surfaces
    depth = None
    if hidden == "painter" and scene.painter is None:
        from .painter import painter_polygons
        draw, draw_pid = painter_polygons(polys)
    elif hidden == "painter":
        from .painter import scene_pieces
        draw, draw_pid = scene_pieces(scene, polys, W, H)
    else:
        draw, draw_pid = polys, np.arange(len(polys.counts))
    tri, tri_poly = triangulate(draw)
    tri_pid = draw_pid[tri_poly]
    corners = draw.xyz[tri] if len(tri) else np.zeros((0, 3, 3))
    x, y = corners[:, :, 0], corners[:, :, 1]
    zbuffer = hidden == "zbuffer"
    later = scene.convention("depth_test") == "<="
    planes = depth_planes(x, y, corners[:, :, 2]) if zbuffer else None
    owner_tri, depth, n_frag = cover_and_resolve(snap(x), snap(y), W, H, planes, later, dtype)
    stats["triangles"], stats["fragments"] = len(tri), n_frag
    # interpolate + shade, only where a face survived
    image = np.empty(n_pix, dtype=dtype)
    undefined = np.empty(n_pix, dtype=bool)
    owner = np.empty(n_pix, dtype=np.int32)
    if getattr(shader, "per_face", False):      # flat: one value per polygon, no pixel positions
        P = len(polys.counts)
        values = shader.fragment(polys, np.arange(P), polys.face, None, None)
        values = np.ascontiguousarray(np.broadcast_to(np.asarray(values, dtype=dtype), (P,)))
        n_vis = kernels.write_per_polygon(owner_tri, tri_pid, polys.face, values, image, owner, undefined)
    else:
        vis, pid, face = kernels.visible(owner_tri, tri_pid, polys.face)
        image[:] = 0
        undefined[:] = False
        owner[:] = -1
        # shaded in blocks of pixels: a shader's varyings and normals cost tens of bytes a
        # pixel, so a whole large frame at once would hold them all (each pixel is independent)
        for lo in range(0, len(vis), SHADE_BLOCK):
            v, p, f = vis[lo:lo + SHADE_BLOCK], pid[lo:lo + SHADE_BLOCK], face[lo:lo + SHADE_BLOCK]
            values = shader.fragment(polys, p, f, (v % W) + 0.5, (v // W) + 0.5)
            values = np.ascontiguousarray(np.broadcast_to(np.asarray(values, dtype=dtype), v.shape))
            kernels.write_values(v, values, f, image, owner, undefined)
        n_vis = len(vis)
    stats["visible_pixels"] = int(n_vis)
    return Frame(image.reshape(H, W), owner.reshape(H, W),
                 None if depth is None else depth.reshape(H, W), undefined.reshape(H, W),
                 tuple(mesh.names), stats)
