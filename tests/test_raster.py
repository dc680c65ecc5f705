"""The renderer against the solver: shading values at the problems' points, depth-buffer owners,
painter's order, back-face decisions; the fill rule; degenerate input; the CLI.

Every shading problem is rendered in float64 with a parallel view scaled by a power of two, so
the problem's point is a pixel centre: the pixel must read the solver's value to 1e-9.
"""

from __future__ import annotations

import glob
from fractions import Fraction as Fr
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver import Undefined, load_problem, solve
from solver.raster import (Camera, Light, Mesh, RenderError, Scene, ScreenCamera, builtin_mesh, cube,
                           load_obj, render, torus, uv_sphere)
from solver.raster.pipeline import cover, cull, face_normals, snap
from solver.raster.problems import needs_picture, phong_point, probe_pixel, scene_from_problem
from solver.topics import _span

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = ROOT / "problems"


def problems(topic: str) -> list[str]:
    return sorted(Path(p).name for p in glob.glob(str(PROBLEMS / f"{topic}-*.toml")))


def window_scene(tris, W, H, **kw) -> Scene:
    """Triangles given directly in window coordinates (x, y in pixels, y down; z 0…1)."""
    pts = np.asarray(tris, dtype=np.float64).reshape(-1, 3).copy()
    pts[:, 1] *= -1                                    # ScreenCamera(1, 0, 0) maps y to −y
    mesh = Mesh.triangles(pts, np.arange(len(pts)).reshape(-1, 3))
    return Scene(mesh, ScreenCamera(1.0, 0.0, 0.0), size=(W, H), cull=False, **kw)


# --- shading problems: the pixel at the problem's point is the solver's value ------------------------

def _probe_part(problem, name: str) -> str:
    if problem.topic == "gouraud":
        return "I" if "" in problem.given["points"] else f"I.{name}"
    return "I"


def _on_boundary(problem, point) -> bool:
    """The point is on an edge or a vertex of the polygon (exact): the fill rule may leave it out."""
    gv = problem.given
    names = list(gv["polygon"]) if problem.topic != "phong" else gv["names"]
    pts = [tuple(gv["polygon"][n][:2]) for n in names]
    return _span.find_span(pts, tuple(point)).kind in ("edge", "vertex")


SHADING = [(f, name) for topic in ("lambert", "gouraud", "phong") for f in problems(topic)
           for name in scene_from_problem(load_problem(PROBLEMS / f)).probes]


@pytest.mark.parametrize("file,probe", SHADING)
def test_shading_pixel_equals_solver(file, probe):
    problem = load_problem(PROBLEMS / file)
    scene = scene_from_problem(problem)
    expected = solve(problem, exact=False).answers[_probe_part(problem, probe)]
    if problem.topic == "phong":
        M, on_scan_line = phong_point(problem)
        if not on_scan_line:
            pytest.skip("the ratios name P and Q on different scan lines: the renderer interpolates along "
                        "the scan line through M, the solver along PQ (both as the problem states)")
    frame = render(scene, dtype=np.float64)
    i, j = probe_pixel(scene, probe)
    inside = 0 <= i < scene.size[0] and 0 <= j < scene.size[1]
    drawn = inside and frame.owner[j, i] >= 0
    if isinstance(expected, Undefined):
        assert not drawn or frame.undefined[j, i], f"{probe}: the solver says undefined ({expected.code})"
        return
    if not drawn:   # only a point on the boundary may be left to the neighbour by the top-left rule
        assert problem.topic != "lambert" and _on_boundary(problem, scene.probes[probe])
        return
    assert not frame.undefined[j, i]
    assert frame.image[j, i] == pytest.approx(float(expected), rel=1e-9, abs=1e-9)


def test_gouraud_rectangle_reads_23_over_4():
    """Scan-line interpolation of the whole rectangle, not of two triangles (5 or 6.5)."""
    problem = load_problem(PROBLEMS / "gouraud-rectangle.toml")
    scene = scene_from_problem(problem)
    frame = render(scene, shading="gouraud")
    i, j = probe_pixel(scene, "P")
    assert frame.image[j, i] == pytest.approx(23 / 4, abs=1e-12)


def test_phong_zero_normal_is_undefined_not_nan():
    problem = load_problem(PROBLEMS / "phong-zero-normal.toml")
    scene = scene_from_problem(problem)
    frame = render(scene)
    i, j = probe_pixel(scene, "M")
    assert frame.undefined[j, i] and frame.image[j, i] == 0
    assert np.isfinite(frame.image).all()


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_float32_buffers(shading):
    scene = scene_from_problem(load_problem(PROBLEMS / "phong-quad.toml"))
    f64, f32 = render(scene, shading=shading), render(scene, shading=shading, dtype=np.float32)
    assert f32.image.dtype == np.float32 and f32.depth.dtype == np.float32
    assert (f32.owner == f64.owner).all()
    assert np.allclose(f32.image, f64.image, rtol=1e-6, atol=1e-6)


# --- depth buffer: the owner of every sample pixel is the solver's ---------------------------------

def _on_edge(poly, x, y) -> bool:
    q = [(Fr(str(v[0])), Fr(str(v[1]))) for v in poly]
    for a, b in zip(q, q[1:] + q[:1]):
        cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])
        if cross == 0 and min(a[0], b[0]) <= x <= max(a[0], b[0]) and min(a[1], b[1]) <= y <= max(a[1], b[1]):
            return True
    return False


@pytest.mark.parametrize("file", problems("zbuffer"))
def test_zbuffer_owner_equals_solver_frame(file):
    problem = load_problem(PROBLEMS / file)
    scene = scene_from_problem(problem)
    frame = render(scene, hidden="zbuffer")
    answers = solve(problem, exact=False).answers
    gv = problem.given
    polys = [s["verts"] for s in gv["surfaces"].values() if s["verts"] is not None]
    expected = {}
    if "frame" in answers:
        t = answers["frame"]
        for r, row in enumerate(t):
            for c, cell in enumerate(row):
                expected[(t.x0 + c, t.y0 + r)] = cell
    for key, (x, y) in gv["pixels"].items():
        expected[(int(x), int(y))] = answers[f"visible.{key}"]
    compared = 0
    for (x, y), cell in expected.items():
        if any(_on_edge(p, x, y) for p in polys):
            continue
        i, j = probe_pixel(scene, f"{x},{y}")
        owner = frame.owner[j, i]
        got = scene.mesh.names[owner] if owner >= 0 else gv["background"]
        assert got == cell, f"pixel ({x}, {y})"
        compared += 1
    assert compared > 0


# --- painter's algorithm: the solver's order (with its pieces) paints the depth buffer's picture -----

@pytest.mark.parametrize("file", problems("depthsort"))
def test_painter_equals_depth_buffer(file):
    scene = scene_from_problem(load_problem(PROBLEMS / file))
    assert scene.painter is not None
    painted = render(scene, hidden="painter")
    buffered = render(scene, hidden="zbuffer")
    assert painted.depth is None
    assert (painted.owner >= 0).any()
    assert (painted.owner == buffered.owner).all()


def test_painter_order_for_a_mesh_by_the_solver():
    """Any scene: its window-space triangles are depth-sorted by the solver (splits included)."""
    mesh = cube(1.0)
    scene = Scene(mesh, Camera((2.0, 1.5, 3.0), (0, 0, 0)), size=(48, 48), lights=(Light(1.0, (1, 2, 3)),))
    for cull_faces in (True, False):
        painted = render(scene, hidden="painter", cull_faces=cull_faces)
        buffered = render(scene, hidden="zbuffer", cull_faces=cull_faces)
        assert (painted.owner == buffered.owner).mean() > 0.995   # only pixels on faces' shared edges may differ
        assert (painted.owner >= 0).sum() == (buffered.owner >= 0).sum()


def test_hidden_none_draws_in_listed_order():
    tris = [[(2, 2, 0.1), (14, 2, 0.1), (2, 14, 0.1)], [(2, 2, 0.9), (14, 2, 0.9), (2, 14, 0.9)]]
    scene = window_scene(tris, 16, 16)
    assert (render(scene, hidden="none").owner[3, 3]) == 1       # the later one, though farther
    assert (render(scene, hidden="zbuffer").owner[3, 3]) == 0


# --- back-face culling: the solver's decisions -------------------------------------------------------

@pytest.mark.parametrize("file", problems("backface"))
def test_cull_equals_solver_status(file):
    problem = load_problem(PROBLEMS / file)
    scene = scene_from_problem(problem)
    m = scene.mesh
    N = face_normals(m.points, m.faces, m.counts)
    kept = cull(scene, m.points, m.faces, m.counts, N)
    status = solve(problem, exact=False).answers
    for F, keep in zip(m.names, kept):
        s = status[f"faces.{F}.status"]
        assert keep == (s in ("visible", "edge_on")), F


def test_culling_before_covering_saves_fragments():
    scene = Scene(uv_sphere(32, 16), Camera((0, 0, 4), (0, 0, 0)), size=(64, 64))
    on, off = render(scene, cull_faces=True), render(scene, cull_faces=False)
    assert (on.owner >= 0).sum() == (off.owner >= 0).sum()
    assert on.stats["fragments"] < 0.6 * off.stats["fragments"]


# --- coverage: OpenGL's rules -------------------------------------------------------------------------

def test_snap_is_round_to_nearest_even_on_the_256_grid():
    x = np.array([0.5, 0.5 + 1 / 512, 0.5 + 3 / 512, 1.0, -1 / 512])
    assert snap(x).tolist() == [0, 0, 2, 128, -128]


def test_shared_edges_draw_each_pixel_once():
    """A grid of quads split along both diagonals, vertices on pixel centres: every pixel once."""
    rng = np.random.default_rng(3)
    W = H = 40
    n = 8
    g = np.mgrid[0:n + 1, 0:n + 1].astype(float) * 4 + 2.5
    g += rng.integers(-1, 2, g.shape) * 0.5              # jitter on the half-pixel grid
    P = np.stack([g[0], g[1], np.full(g[0].shape, 0.5)], -1)
    tris = []
    for a in range(n):
        for b in range(n):
            p, q, r, s = P[a, b], P[a + 1, b], P[a + 1, b + 1], P[a, b + 1]
            tris += [[p, q, r], [p, r, s]] if (a + b) % 2 else [[p, q, s], [q, r, s]]
    scene = window_scene(tris, W, H)
    frame = render(scene, hidden="none")
    assert frame.stats["fragments"] == frame.stats["visible_pixels"]


def test_pixel_on_top_and_left_edges_only():
    # the square [1, 3] x [1, 3] in window space: samples at 1.5, 2.5 only
    tris = [[(1, 1, .5), (3, 1, .5), (3, 3, .5)], [(1, 1, .5), (3, 3, .5), (1, 3, .5)]]
    f = render(window_scene(tris, 5, 5))
    assert (f.owner >= 0).sum() == 4
    # a square with its edges through sample points: [0.5, 2.5]: top and left edges in, the others out
    tris = [[(.5, .5, .5), (2.5, .5, .5), (2.5, 2.5, .5)], [(.5, .5, .5), (2.5, 2.5, .5), (.5, 2.5, .5)]]
    f = render(window_scene(tris, 5, 5))
    assert sorted(zip(*np.nonzero(f.owner >= 0))) == [(0, 0), (0, 1), (1, 0), (1, 1)]


def test_cover_spans_match_brute_force():
    rng = np.random.default_rng(7)
    W, H = 24, 20
    xy = rng.integers(-40, 24 * 16 + 40, (60, 3, 2)) / 16
    X, Y = snap(xy[..., 0]), snap(xy[..., 1])
    pix, tri, _, _ = cover(X, Y, W, H).expand(W)
    got = set(zip(tri.tolist(), pix.tolist()))
    assert len(got) == len(pix)
    want = set()
    jj, ii = np.mgrid[0:H, 0:W]
    for t in range(len(X)):
        x, y = X[t].tolist(), Y[t].tolist()
        area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])
        if area == 0:
            continue
        if area < 0:
            x, y = [x[0], x[2], x[1]], [y[0], y[2], y[1]]
        ok = np.ones((H, W), bool)
        for e in range(3):
            f = (e + 1) % 3
            dx, dy = x[f] - x[e], y[f] - y[e]
            E = dx * (jj * 256 - y[e]) - dy * (ii * 256 - x[e])
            tl = dy < 0 or (dy == 0 and dx > 0)
            ok &= (E > 0) | ((E == 0) & tl)
        want |= {(t, int(p)) for p in np.nonzero(ok.ravel())[0]}
    assert got == want


# --- degenerate input --------------------------------------------------------------------------------

def test_zero_area_triangles_draw_nothing():
    tris = [[(1, 1, .5), (5, 5, .5), (9, 9, .5)], [(3.5, 3.5, .5)] * 3, [(1, 2, .5), (1, 2, .5), (8, 9, .5)]]
    f = render(window_scene(tris, 12, 12))
    assert (f.owner < 0).all() and f.stats["fragments"] == 0


def test_geometry_behind_the_camera_draws_nothing():
    scene = Scene(uv_sphere(12, 6), Camera((0, 0, 5), (0, 0, 10)), size=(32, 32))
    for hidden in ("zbuffer", "none"):
        f = render(scene, hidden=hidden, cull_faces=False)
        assert (f.owner < 0).all()


def test_camera_inside_a_sphere_is_clipped_by_the_near_plane():
    scene = Scene(uv_sphere(24, 12), Camera((0, 0, 0.2), (0, 0, -1)), size=(32, 32),
                  lights=(Light(1.0, (0, 0, 1)),))
    f = render(scene, cull_faces=False, shading="phong")
    assert (f.owner >= 0).all()               # the inside of the sphere fills the view
    assert np.isfinite(f.depth).all() and (f.depth >= 0).all() and (f.depth <= 1).all()


def test_huge_triangles_crossing_the_guard_band():
    tris = [[(-1e7, -1e7, .3), (1e7, -1e7, .3), (0, 1e7, .3)]]
    f = render(window_scene(tris, 16, 16))
    assert (f.owner == 0).all()
    assert np.allclose(f.depth, 0.3)


def test_nan_in_obj_is_a_clear_error(tmp_path):
    path = tmp_path / "bad.obj"
    path.write_text("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(RenderError, match="line 2.*finite"):
        load_obj(path)


def test_nan_in_a_mesh_is_a_clear_error():
    mesh = Mesh.triangles([(0, 0, 0), (1, np.nan, 0), (0, 1, 0)], [(0, 1, 2)])
    with pytest.raises(RenderError, match="finite"):
        render(Scene(mesh, Camera((0, 0, 3), (0, 0, 0)), size=(8, 8)))


@pytest.mark.parametrize("text,match", [("v 0 0\nf 1 2 3\n", "three"), ("v 0 0 0\nf 1 2 5\n", "out of range"),
                                        ("# nothing\n", "no faces"), ("v a b c\n", "numbers")])
def test_bad_obj_files(tmp_path, text, match):
    path = tmp_path / "m.obj"
    path.write_text(text)
    with pytest.raises(RenderError, match=match):
        load_obj(path)


def test_obj_quads_and_normals(tmp_path):
    path = tmp_path / "q.obj"
    path.write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n")
    mesh = load_obj(path)
    assert mesh.counts.tolist() == [4] and mesh.normals is not None
    scene = Scene(mesh, Camera((0, 0, 3), (0, 0, 0)), size=(16, 16), lights=(Light(2.0, (0, 0, 1)),), kd=0.5)
    f = render(scene, shading="gouraud")
    assert np.allclose(f.image[f.owner >= 0], 1.0)


def test_empty_and_degenerate_meshes():
    empty = Mesh.triangles(np.zeros((0, 3)), np.zeros((0, 3), int))
    f = render(Scene(empty, Camera((0, 0, 3), (0, 0, 0)), size=(8, 8)))
    assert (f.owner < 0).all()
    line = Mesh.from_faces([(0, 0, 0), (1, 1, 1), (2, 2, 2)], [(0, 1, 2)])
    for shading in ("flat", "gouraud", "phong"):
        f = render(Scene(line, Camera((0, 0, 5), (0, 0, 0)), size=(8, 8), lights=(Light(1.0, (0, 0, 1)),)),
                   shading=shading, cull_faces=False)
        assert (f.owner < 0).all()


@pytest.mark.parametrize("spec", ["sphere", "sphere:12x6", "cube", "torus:16x8"])
def test_builtin_meshes_are_closed_and_outward(spec):
    mesh = builtin_mesh(spec)
    N = face_normals(mesh.points, mesh.faces, mesh.counts)
    v1 = mesh.points[mesh.faces[:, 0]]
    if spec.startswith("torus"):
        r = np.hypot(v1[:, 0], v1[:, 2])
        centre = np.stack([v1[:, 0] / r, 0 * r, v1[:, 2] / r], 1)
        out = v1 - centre
    else:
        out = v1
    assert (np.einsum("ij,ij->i", N, out) > 0).all()
    edges = {}
    for f, n in zip(mesh.faces, mesh.counts):
        for a, b in zip(f[:n], np.roll(f[:n], -1)):
            edges[(a, b)] = edges.get((a, b), 0) + 1
    assert all(edges.get((b, a)) == 1 for (a, b) in edges)       # every edge once each way: closed


@pytest.mark.parametrize("spec", ["ball", "sphere:1x1", "sphere:ax3", "cube:3"])
def test_bad_builtin_names(spec):
    with pytest.raises(RenderError):
        builtin_mesh(spec)


def test_torus_renders_in_all_modes():
    scene = Scene(torus(24, 12), Camera((0, 2, 3), (0, 0, 0)), size=(40, 40),
                  lights=(Light(1.0, (1, 2, 3)), Light(2.0, position=(0, 3, 0))), ambient=(1.0, 0.1))
    z = render(scene, shading="phong")
    assert (z.owner >= 0).sum() > 200 and np.isfinite(z.image).all() and not z.undefined.any()


def test_no_picture_for_vectors_or_plane_questions():
    assert not needs_picture(load_problem(PROBLEMS / "vectors-slides-operations.toml"))
    with pytest.raises(RenderError, match="no picture"):
        scene_from_problem(load_problem(PROBLEMS / "vectors-zero-vector.toml"))
    p = load_problem(PROBLEMS / "zbuffer-slides-increments.toml")
    import dataclasses
    assert not needs_picture(dataclasses.replace(p, ask=("plane", "dzdx")))
    assert needs_picture(p)


def test_bad_arguments():
    scene = Scene(cube(), Camera((2, 2, 2), (0, 0, 0)), size=(8, 8))
    with pytest.raises(RenderError):
        render(scene, shading="toon")
    with pytest.raises(RenderError):
        render(scene, hidden="sorted")
    with pytest.raises(RenderError):
        render(scene, size=(0, 8))


# --- the command line ---------------------------------------------------------------------------------

def test_cli_render_problem_and_mesh(tmp_path, capsys):
    from PIL import Image

    from solver.cli import main
    out, depth = tmp_path / "r.png", tmp_path / "d.png"
    assert main(["render", str(PROBLEMS / "gouraud-rectangle.toml"), "-o", str(out), "--depth-out", str(depth)]) == 0
    assert Image.open(out).size == Image.open(depth).size
    assert main(["render", "torus:24x12", "-o", str(out), "--size", "64", "48", "--shading", "phong",
                 "--no-cull"]) == 0
    assert Image.open(out).size == (64, 48)
    assert main(["render", str(PROBLEMS / "depthsort-piercing.toml"), "-o", str(out), "--hidden", "painter"]) == 0
    assert main(["render", str(PROBLEMS / "vectors-zero-vector.toml"), "-o", str(out)]) == 2
    assert "no picture" in capsys.readouterr().err
    assert main(["render", str(PROBLEMS / "depthsort-piercing.toml"), "-o", str(out), "--hidden", "painter",
                 "--depth-out", str(depth)]) == 2


def test_worked_solutions_can_include_their_figures(tmp_path):
    """`cgsolve solve --figures DIR` draws each problem's figure and names it in the text."""
    import subprocess
    import sys
    root = Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-m", "solver", "solve", str(root / "problems/gouraud-rectangle.toml"),
                          str(root / "problems/vectors-zero-vector.toml"), "--figures", str(tmp_path), "--lang", "en"],
                         capture_output=True, text=True, cwd=root)
    assert out.returncode == 0, out.stderr
    png = tmp_path / "gouraud-rectangle.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"Figure: {png}" in out.stdout
    assert not (tmp_path / "vectors-zero-vector.png").exists()    # vector algebra has no picture


# --- the kernels run interpreted (small work) or compiled (large): the same source, the same bits ----

def _mode_scenes():
    light = (Light(1.0, (1, 2, 3)),)
    inside_sphere = Scene(uv_sphere(24, 12), Camera((0, 0, 0.2), (0, 0, -1)), size=(40, 32), lights=light)
    torus_view = Scene(builtin_mesh("torus:24x12"), Camera((0.5, 2.0, 1.2), (0, 0, 0), fov=70.0, near=0.3),
                       size=(48, 40), lights=light)      # the torus crosses the viewport's sides
    cube_view = Scene(cube(1.0), Camera((2.0, 1.5, 3.0), (0, 0, 0)), size=(32, 32), lights=light)
    rng = np.random.default_rng(5)
    win = np.concatenate([rng.uniform(-8, 40, (30, 3, 2)), rng.uniform(-0.2, 1.2, (30, 3, 1))], -1)
    return [(inside_sphere, dict(cull_faces=False, shading="phong")),
            (inside_sphere, dict(cull_faces=False, shading="gouraud", dtype=np.float32)),
            (torus_view, dict(shading="gouraud")), (torus_view, dict(hidden="none", shading="flat")),
            (cube_view, dict(hidden="painter")),
            (window_scene(win, 32, 32), dict(shading="flat")),   # crossing the sides, near and far
            (window_scene(win, 32, 32, conventions={"depth_test": "<="}), dict(dtype=np.float32))]


@pytest.mark.parametrize("k", range(7))
def test_kernels_interpreted_and_compiled_give_the_same_frame(k):
    from solver.raster import kernels
    scene, kw = _mode_scenes()[k]
    with kernels.mode("interpreted"):
        a = render(scene, **kw)
    with kernels.mode("compiled"):
        b = render(scene, **kw)
    assert (a.owner >= 0).any() and a.stats == b.stats
    for name in ("image", "owner", "undefined", "depth"):
        x, y = getattr(a, name), getattr(b, name)
        assert (x is None and y is None) or (x.dtype == y.dtype and np.array_equal(x, y)), name


_coord = st.floats(-40, 72, allow_nan=False).map(lambda v: round(v * 64) / 64)
_depth = st.floats(-0.5, 1.5, allow_nan=False)
_triangle = st.tuples(*[st.tuples(_coord, _coord, _depth)] * 3)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tris=st.lists(_triangle, min_size=1, max_size=12), hidden=st.sampled_from(["zbuffer", "none"]),
       le=st.booleans(), f32=st.booleans())
def test_kernels_interpreted_and_compiled_agree_on_any_triangles(tris, hidden, le, f32):
    """Triangles anywhere (across the sides, the near and the far plane, degenerate, tied)."""
    from solver.raster import kernels
    scene = window_scene(tris, 32, 32, conventions={"depth_test": "<=" if le else "<"})
    kw = dict(hidden=hidden, dtype=np.float32 if f32 else np.float64)
    with kernels.mode("interpreted"):
        a = render(scene, **kw)
    with kernels.mode("compiled"):
        b = render(scene, **kw)
    assert np.array_equal(a.owner, b.owner) and np.array_equal(a.image, b.image)
    assert (a.depth is None and b.depth is None) or np.array_equal(a.depth, b.depth)


@settings(max_examples=60, deadline=None)
@given(tris=st.lists(_triangle, min_size=1, max_size=16), w=st.floats(0.25, 4.0))
def test_clipping_keeps_the_order_of_the_faces(tris, w):
    """Whatever crosses which plane, the clipped polygons come in the order of their faces, and
    a face is dropped only when no part of it is inside (its window box misses the view)."""
    from solver.raster.pipeline import clip
    win = np.asarray(tris, dtype=np.float64)
    hom = np.concatenate([win.reshape(-1, 3), np.ones((win.size // 3, 1))], 1) * w
    T = len(win)
    polys = clip(hom, np.zeros((3 * T, 0)), np.arange(3 * T).reshape(T, 3), np.full(T, 3),
                 np.arange(T) + 100, 32, 32)
    assert list(polys.face) == sorted(set(polys.face))                # in order, once each
    outside = ((win[..., 0] < 0).all(1) | (win[..., 0] > 32).all(1) | (win[..., 1] < 0).all(1)
               | (win[..., 1] > 32).all(1) | (win[..., 2] < 0).all(1) | (win[..., 2] > 1).all(1))
    assert set(np.nonzero(outside)[0] + 100).isdisjoint(polys.face)


def test_interpreted_kernels_divide_by_zero_as_compiled_ones():
    """The eye on the sphere's vertices (w = 0): inf and NaN, no warning, as numba's numpy
    error model, and the same frame both ways."""
    import warnings
    from solver.raster import kernels
    scene = Scene(uv_sphere(12, 6), Camera((0.0, 0.0, 1.0), (0, 0, -1)), size=(32, 32))
    frames = []
    for how in ("interpreted", "compiled"):
        with warnings.catch_warnings(), kernels.mode(how):
            warnings.simplefilter("error")
            frames.append(render(scene, cull_faces=False))
    a, b = frames
    assert (a.owner >= 0).any() and np.array_equal(a.owner, b.owner) and np.array_equal(a.depth, b.depth)


def test_kernels_are_interpreted_while_small_and_few_then_compiled():
    """Tiered, as a JIT: the dispatch rule only (the compiled function stood in by a probe)."""
    from solver.raster import kernels

    class Probe(kernels.Kernel):
        @property
        def compiled(self):
            self._compiled = lambda n: "compiled"
            return self._compiled

    def probe():
        return Probe(lambda n: "interpreted", cost=lambda n: n)

    step = kernels.INTERPRET_BUDGET // 2
    few = kernels.HOT // step
    kernel = probe()
    assert [kernel(step) for _ in range(few)] == ["interpreted"] * few
    assert kernel(step) == "compiled"                          # hot: compiled, and it stays so
    assert kernel(1) == "compiled"
    assert probe()(kernels.INTERPRET_BUDGET) == "interpreted"
    assert probe()(kernels.INTERPRET_BUDGET + 1) == "compiled"   # one large call
    with kernels.mode("interpreted"):
        assert kernel(10 ** 9) == "interpreted"
    with kernels.mode("compiled"):
        assert probe()(1) == "compiled"
    with pytest.raises(ValueError, match="kernel mode"):
        with kernels.mode("fast"):
            pass


def test_kernels_compile_without_a_cache_when_no_folder_can_hold_one():
    """numba finds no cache folder for a function with no source file (as for a package where
    neither __pycache__ nor the user's cache directory is writable): compiled all the same."""
    from solver.raster import kernels
    ns = {}
    exec(compile("def add_one(x):\n    return x + 1\n", "<no source file>", "exec"), ns)
    compiled = kernels._njit(ns["add_one"], {})
    assert compiled(41) == 42 and compiled.signatures
