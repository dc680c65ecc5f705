"""The renderer against a real reference: Mesa's llvmpipe, through moderngl on headless EGL.

The same window-space triangles go to both. Inside the viewport the coverage must be
identical (0 differing pixels, and the same triangle in each pixel: each triangle draws its
own colour) over random and fill-rule-stress scenes — vertices on the half-pixel grid, on the
1/256 snapping grid and off it (ties included), meshes with shared edges, fans, slivers,
sub-pixel triangles — and the depth within 1e-4 in window z. Geometry crossing the viewport
(and, with perspective, the near plane) is clipped by both in their own arithmetic (float32
there, float64 here): at most 1e-5 of the pixels may differ. A stack of faces at one depth,
some crossing the viewport's sides, checks the order of exact ties through clipping: the
first drawn face wins under the test z < Depth, the last under z <= Depth and with no depth
test (the painter's order in the order given).

Coordinates are chosen exactly representable in float32 and the image sides are powers of
two, so llvmpipe's viewport transform is exact and both rasterizers see the same vertices.
Depths follow a smooth field (as on a mesh): llvmpipe evaluates depth planes in float32, and
a random depth per vertex of a sliver would turn its rounding into large errors.

When the EGL libraries are missing the tests are skipped, with the reason; in CI (CI set)
a missing library fails the run instead.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from solver.raster import Scene, render
from solver.raster.scene import window_matrix

VS = """#version 330
in vec4 in_pos; in float in_id; flat out float v_id;
void main() { gl_Position = in_pos; v_id = in_id; }"""
FS = """#version 330
flat in float v_id; out vec4 colour;
void main() { colour = vec4(v_id, 0.0, 0.0, 1.0); }"""


def _context():
    try:
        import moderngl
        return moderngl, moderngl.create_standalone_context(backend="egl")
    except Exception as err:          # ImportError, or EGL/libGL/Mesa not installed
        reason = (f"llvmpipe through moderngl/EGL is not available ({type(err).__name__}: {err}); "
                  "install the Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 and "
                  "pip install moderngl (the project's test extra)")
        if os.environ.get("CI"):
            pytest.fail("CI: " + reason)
        pytest.skip(reason)


@pytest.fixture(scope="module")
def gl():
    moderngl, ctx = _context()
    info = ctx.info.get("GL_RENDERER", "")
    if "llvmpipe" not in info:
        msg = f"the EGL context is {info!r}, not Mesa's llvmpipe"
        if os.environ.get("CI"):
            pytest.fail("CI: " + msg)
        pytest.skip(msg)
    yield moderngl, ctx
    ctx.release()


def gl_render(gl, clip: np.ndarray, W: int, H: int, depth_func: str | None = "<"):
    """Triangles in homogeneous *window-matrix* space → (owner, depth) from llvmpipe.

    ``clip`` is (T, 3, 4) clip coordinates as our pipeline forms them before the window
    matrix; y is negated for OpenGL so that its row 0 is our row 0 (y down), where
    llvmpipe's rule in memory order is the top-left rule. ``depth_func``: OpenGL's depth
    test ("<" or "<="), or None for no depth test (drawn in the order given).
    """
    moderngl, ctx = gl
    prog = ctx.program(vertex_shader=VS, fragment_shader=FS)
    c = clip.astype("f4").copy()
    c[..., 1] *= -1
    ids = np.repeat(np.arange(len(c), dtype="f4") + 1, 3)[:, None]
    data = np.hstack([c.reshape(-1, 4), ids]).astype("f4")
    vbo = ctx.buffer(data.tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "4f 1f", "in_pos", "in_id")])
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H), 4, dtype="f4")],
                          depth_attachment=ctx.depth_renderbuffer((W, H)))
    fbo.use()
    ctx.viewport = (0, 0, W, H)
    if depth_func is None:
        ctx.disable(moderngl.DEPTH_TEST)
    else:
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = depth_func
    ctx.disable(moderngl.CULL_FACE)
    fbo.clear(0.0, 0.0, 0.0, 0.0, 1.0)
    if len(c):
        vao.render(moderngl.TRIANGLES)
    col = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(H, W, 4)
    dep = np.frombuffer(fbo.read(attachment=-1, components=1, dtype="f4"), "f4").reshape(H, W)
    for o in (vao, vbo, fbo, prog):
        o.release()
    return col[..., 0].astype(np.int64) - 1, dep.astype(np.float64)


def ours(clip, W, H):
    """Our stages (clip, setup, cover, depth test) on the same clip coordinates (w may be ≠ 1)."""
    from solver.raster import pipeline as pl
    hom = clip.reshape(-1, 4) @ window_matrix(W, H).T
    T = len(clip)
    faces = np.arange(3 * T).reshape(-1, 3)
    counts = np.full(T, 3)
    var = np.zeros((3 * T, 0))
    polys = pl.clip(hom, var, faces, counts, np.arange(T), W, H)
    tri, tri_poly = pl.triangulate(polys)
    if not len(tri):
        return np.full((H, W), -1), np.full((H, W), np.inf)
    xyz = polys.xyz[tri]
    spans = pl.cover(pl.snap(xyz[..., 0]), pl.snap(xyz[..., 1]), W, H,
                     pl.depth_planes(xyz[..., 0], xyz[..., 1], xyz[..., 2]))
    pix, ftri, k, span = spans.expand(W)
    z = pl.fragment_depths(spans, k, span, np.float64)
    owner_tri, depth = pl.depth_test(pix, ftri, z, W * H, False, np.float64)
    owner = np.where(owner_tri >= 0, polys.face[tri_poly[np.maximum(owner_tri, 0)]], -1)
    return owner.reshape(H, W), depth.reshape(H, W)


def to_clip(win: np.ndarray, W: int, H: int) -> np.ndarray:
    """Window coordinates (x, y down, z 0…1) → clip coordinates with w = 1 (exact: powers of two)."""
    c = np.empty(win.shape[:-1] + (4,))
    c[..., 0] = win[..., 0] / (W / 2) - 1
    c[..., 1] = 1 - win[..., 1] / (H / 2)
    c[..., 2] = win[..., 2] * 2 - 1
    c[..., 3] = 1
    assert (c.astype("f4") == c).all(), "coordinates must be exact in float32"
    return c


def depth_field(rng, xy, W, H):
    a, b = rng.uniform(-0.3, 0.3, 2)
    z = 0.5 + a * (xy[..., 0] / W - 0.5) + b * (xy[..., 1] / H - 0.5) + rng.uniform(-0.02, 0.02, xy.shape[:-1])
    return np.round(z * 2 ** 16) / 2 ** 16


# --- scenes ------------------------------------------------------------------------------------------

def random_triangles(rng, n, W, H, step, rmax=30.0):
    c = rng.uniform(0, 1, (n, 1, 2)) * [W, H]
    r = rng.uniform(0.3, rmax, (n, 1, 1))
    xy = np.clip(c + rng.uniform(-1, 1, (n, 3, 2)) * r, 0, [W, H])
    xy = np.clip(np.round(xy / step) * step, 0, [W, H])
    return np.concatenate([xy, depth_field(rng, xy, W, H)[..., None]], -1)


def grid_mesh(rng, W, H, cell, step):
    """Quads with jittered corners (on a grid of ``step``), split along alternating diagonals."""
    nx, ny = int(W // cell), int(H // cell)
    gx, gy = np.meshgrid(np.arange(nx + 1) * cell, np.arange(ny + 1) * cell, indexing="ij")
    g = np.stack([gx, gy], -1).astype(float) + 0.5
    g += np.round(rng.uniform(-cell / 3, cell / 3, g.shape) / step) * step
    g = np.clip(g, 0, [W, H])
    z = depth_field(rng, g, W, H)
    P = np.concatenate([g, z[..., None]], -1)
    tris = []
    for a in range(nx):
        for b in range(ny):
            p, q, r, s = P[a, b], P[a + 1, b], P[a + 1, b + 1], P[a, b + 1]
            tris += [[p, q, r], [p, r, s]] if (a + b) % 2 else [[p, q, s], [q, r, s]]
    return np.array(tris)


def fans(rng, W, H, step):
    """Triangle fans around centres on pixel centres and corners: many edges through samples."""
    tris = []
    for _ in range(12):
        c = np.round(rng.uniform(8, [W - 8, H - 8]) * 2) / 2
        k = int(rng.integers(5, 13))
        ang = np.sort(rng.uniform(0, 2 * np.pi, k))
        rad = rng.uniform(2, 8, k)
        ring = c + np.stack([np.cos(ang), np.sin(ang)], 1) * rad[:, None]
        ring = np.round(ring / step) * step
        for i in range(k):
            tris.append([c, ring[i], ring[(i + 1) % k]])
    xy = np.clip(np.array(tris), 0, [W, H])
    return np.concatenate([xy, depth_field(rng, xy, W, H)[..., None]], -1)


def slivers(rng, W, H, step):
    """Long thin triangles (some thinner than the snapping step) and sub-pixel ones."""
    n = 150
    a = rng.uniform(0, [W, H], (n, 2))
    b = rng.uniform(0, [W, H], (n, 2))
    d = (b - a) / np.linalg.norm(b - a, axis=1)[:, None]
    normal = np.stack([-d[:, 1], d[:, 0]], 1)
    t = rng.uniform(0.1, 0.9, (n, 1))
    c = a + t * (b - a) + normal * rng.uniform(-0.6, 0.6, (n, 1))
    small = rng.uniform(0, [W, H], (n, 1, 2)) + rng.uniform(-0.7, 0.7, (n, 3, 2))
    xy = np.concatenate([np.stack([a, b, c], 1), small])
    xy = np.clip(np.round(xy / step) * step, 0, [W, H])
    return np.concatenate([xy, depth_field(rng, xy, W, H)[..., None]], -1)


STEPS = [0.5, 1 / 256, 1 / 512, 2 ** -12]
SIZES = [(128, 64), (64, 128), (256, 256)]


def inside_scenes():
    rng = np.random.default_rng(20240501)
    out = []
    for k, step in enumerate(STEPS):
        W, H = SIZES[k % len(SIZES)]
        out += [(f"random-{step}", random_triangles(rng, 300, W, H, step), W, H),
                (f"tiny-{step}", random_triangles(rng, 400, W, H, step, rmax=1.5), W, H),
                (f"mesh-{step}", grid_mesh(rng, W, H, 8, step), W, H),
                (f"fans-{step}", fans(rng, W, H, step), W, H),
                (f"slivers-{step}", slivers(rng, W, H, step), W, H)]
    return out


INSIDE = inside_scenes()


@pytest.mark.parametrize("name,win,W,H", INSIDE, ids=[s[0] for s in INSIDE])
def test_coverage_and_depth_inside_the_viewport(gl, name, win, W, H):
    clip = to_clip(win, W, H)
    o_gl, d_gl = gl_render(gl, clip, W, H)
    o, d = ours(clip, W, H)
    cov_gl, cov = o_gl >= 0, o >= 0
    assert cov.sum() > 0
    assert int((cov_gl != cov).sum()) == 0, "coverage differs from llvmpipe"
    assert int((o_gl != o).sum()) == 0, "a pixel shows another triangle than in llvmpipe"
    assert np.abs(d_gl[cov] - d[cov]).max() <= 1e-4


def crossing_scenes():
    """Big triangles through the viewport's sides, in window space and in perspective."""
    rng = np.random.default_rng(77)
    out = []
    for k in range(6):
        W, H = SIZES[k % len(SIZES)]
        n = 120
        xy = rng.uniform(-1, 2, (n, 3, 2)) * [W, H]
        xy = np.round(xy * 64) / 64
        win = np.concatenate([xy, depth_field(rng, xy, W, H)[..., None]], -1)
        out.append((f"window-{k}", to_clip(win, W, H), W, H))
    for k in range(6):   # a perspective view of triangles around the eye: some cross the near plane
        W, H = SIZES[k % len(SIZES)]
        n = 150
        world = rng.uniform(-4, 4, (n, 1, 3)) + rng.uniform(-1.5, 1.5, (n, 3, 3))
        world[..., 2] -= 3
        near, far, t = 0.5, 20.0, 1.0
        P = np.array([[t * H / W, 0, 0, 0], [0, t, 0, 0],
                      [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)], [0, 0, -1, 0]])
        clip = np.concatenate([world, np.ones((n, 3, 1))], -1) @ P.T
        clip = clip.astype("f4").astype(np.float64)
        out.append((f"perspective-{k}", clip, W, H))
    return out


CROSSING = crossing_scenes()


def test_geometry_crossing_the_viewport(gl):
    """A pixel differs if one side covers it and the other not, or their depths differ by > 1e-4;
    it shows another triangle when both cover it with different ones (a near tie of depths
    clipped in float32 there and float64 here)."""
    differ = other = total = 0
    for name, clip, W, H in CROSSING:
        o_gl, d_gl = gl_render(gl, clip, W, H)
        o, d = ours(clip, W, H)
        cov_gl, cov = o_gl >= 0, o >= 0
        both = cov_gl & cov
        far = np.zeros_like(both)
        far[both] = np.abs(d_gl[both] - d[both]) > 1e-4
        differ += int((cov_gl != cov).sum() + far.sum())
        other += int((both & (o_gl != o)).sum())
        total += W * H
    assert differ <= 1e-5 * total, f"{differ} of {total} pixels differ"
    assert other <= 1e-5 * total, f"{other} of {total} pixels show another triangle"


def coplanar_stack(rng, n, W, H):
    """n triangles at one window depth (z = 1/2 exactly, so every depth ties exactly, in float32
    and float64 alike), a third of them crossing the viewport's sides, listed in random order."""
    big = rng.uniform(-0.75, 1.75, (n, 3, 2)) * [W, H]
    small = rng.uniform(0.1, 0.9, (n, 1, 2)) * [W, H] + rng.uniform(-0.3, 0.3, (n, 3, 2)) * [W, H]
    xy = np.where((np.arange(n) % 3 == 0)[:, None, None], big, np.clip(small, 0, [W, H]))
    xy = np.round(xy * 64) / 64
    return np.concatenate([xy, np.full((n, 3, 1), 0.5)], -1)


@pytest.mark.parametrize("hidden,depth_test,gl_func", [("zbuffer", "<", "<"), ("zbuffer", "<=", "<="),
                                                       ("none", "<", None)])
def test_exact_ties_keep_the_order_given_through_clipping(gl, hidden, depth_test, gl_func):
    """Regression: clipped faces went after all the others, so a clipped face won a tie it
    should lose (z < Depth) and painted over later faces without a depth test."""
    from solver.raster import Mesh, ScreenCamera
    rng = np.random.default_rng(1212)
    W, H = 128, 128
    win = coplanar_stack(rng, 24, W, H)
    o_gl, _ = gl_render(gl, to_clip(win, W, H), W, H, depth_func=gl_func)
    pts = win.reshape(-1, 3).copy()
    pts[:, 1] *= -1                                  # ScreenCamera: window y = −world y
    scene = Scene(Mesh.triangles(pts, np.arange(len(pts)).reshape(-1, 3)), ScreenCamera(1.0, 0.0, 0.0),
                  size=(W, H), cull=False, conventions={"depth_test": depth_test})
    frame = render(scene, hidden=hidden, shading="flat")
    crossing = ((win[..., :2] < 0) | (win[..., :2] > [W, H])).any(axis=(1, 2))
    assert crossing.sum() >= 5 and (o_gl >= 0).mean() > 0.8     # the stack covers most of the image
    assert np.isin(o_gl, np.nonzero(crossing)[0]).sum() > 1000  # clipped faces show, and hide others
    assert int((frame.owner != o_gl).sum()) == 0, "a pixel shows another face than in llvmpipe"


def test_the_full_pipeline_matches_on_a_mesh(gl):
    """A scene through every stage (camera, cull, clip) against llvmpipe drawing the same faces."""
    from solver.raster import Camera, uv_sphere
    from solver.raster.pipeline import cull, face_normals, project
    mesh = uv_sphere(48, 24)
    W, H = 256, 128
    scene = Scene(mesh, Camera((0.3, 0.4, 2.6), (0, 0, 0), fov=50.0, near=0.5, far=10.0), size=(W, H))
    frame = render(scene, hidden="zbuffer")
    N = face_normals(mesh.points, mesh.faces, mesh.counts)
    keep = cull(scene, mesh.points, mesh.faces, mesh.counts, N)
    hom = project(mesh.points, scene.camera.matrix(W, H))
    clip = (hom @ np.linalg.inv(window_matrix(W, H)).T)[mesh.faces[keep]]
    o_gl, d_gl = gl_render(gl, clip, W, H)
    differ = int(((o_gl >= 0) != (frame.owner >= 0)).sum())
    assert differ <= 2                          # float32 vs float64 projection of the same vertices
    both = (o_gl >= 0) & (frame.owner >= 0)
    face_gl = np.nonzero(keep)[0][np.maximum(o_gl, 0)]      # llvmpipe drew the kept faces in order
    assert int((both & (face_gl != frame.owner)).sum()) <= 2
    assert np.abs(d_gl[both] - frame.depth[both]).max() <= 1e-4
