"""What the renderer draws: a mesh, a camera, lights and a material, as frozen data.

Coordinates are world coordinates (right-handed, as in the problem files). A face lists its
vertices in order; its normal is the slides' N = (v2 − v1) × (v3 − v1) (the first three
vertices), which is what back-face culling tests, exactly as the solver does.

Two cameras:

* :class:`Camera` — an eye, a point looked at and an up vector, with a perspective (vertical
  field of view) or orthographic projection, like ``gluLookAt`` + ``gluPerspective``/``glOrtho``.
* :class:`ScreenCamera` — the course's parallel view along +z for the depth-buffer, depth-sort
  and shading problems: window x = ox + s·x, window y = oy − s·y (y up on the picture), depth
  (z − z0)·k, so smaller z is nearer, and a problem's pixel or point lands on a pixel centre.

Both give a 4 × 4 matrix from world coordinates to homogeneous *window* coordinates
(x_w, y_w, z_w, w): divided by w, x and y are in pixels (y down, pixel (i, j) has its centre at
(i + ½, j + ½)) and z is in [0, 1], 0 nearest.

>>> m = Mesh.from_faces([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)])
>>> m.counts.tolist(), m.faces.tolist()
([3], [[0, 1, 2]])
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..conventions import CONVENTIONS
from ..errors import SolverError

#: The conventions the renderer follows (course/NOTES.md defaults; a problem's own override them).
DEFAULT_CONVENTIONS = {name: CONVENTIONS[name].default for name in (
    "view_vector", "edge_on", "light_vector", "clamp", "attenuation", "vertex_normal", "depth_test")}


class RenderError(SolverError):
    """A scene that cannot be drawn: a malformed mesh file, NaN coordinates, an unknown mesh name."""


# --- meshes ---------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class Mesh:
    """Points (V × 3), faces as vertex indices padded with −1 (F × K) and their vertex counts.

    ``normals`` (V × 3) are given vertex normals (None: computed from the faces, the slides'
    rule); ``intensities`` (V) are given vertex intensities (Gouraud problems); ``colors``
    (F × 3, 0…1) tint the faces of a figure; ``names`` name the faces (problem figures).
    """

    points: np.ndarray
    faces: np.ndarray
    counts: np.ndarray
    names: tuple = ()
    normals: np.ndarray | None = None
    intensities: np.ndarray | None = None
    colors: np.ndarray | None = None

    @classmethod
    def from_faces(cls, points, faces: Sequence[Sequence[int]], **kw) -> "Mesh":
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        counts = np.array([len(f) for f in faces], dtype=np.int64)
        K = int(counts.max()) if len(faces) else 3
        arr = np.full((len(faces), K), -1, dtype=np.int64)
        for i, f in enumerate(faces):
            arr[i, :len(f)] = f
        return cls(pts, arr, counts, **kw)

    @classmethod
    def triangles(cls, points, tris, **kw) -> "Mesh":
        """A mesh of triangles from a (T × 3) index array (fast: no Python loop)."""
        tris = np.asarray(tris, dtype=np.int64).reshape(-1, 3)
        return cls(np.asarray(points, dtype=np.float64).reshape(-1, 3), tris,
                   np.full(len(tris), 3, dtype=np.int64), **kw)

    @property
    def face_count(self) -> int:
        return len(self.counts)


def uv_sphere(segments: int = 32, rings: int = 16, radius: float = 1.0) -> Mesh:
    """A closed UV sphere: ``segments`` around the axis, ``rings`` from pole to pole (triangles,
    counter-clockwise seen from outside, so the listed normals point outward)."""
    segments, rings = max(3, int(segments)), max(2, int(rings))
    theta = np.linspace(0, np.pi, rings + 1)[1:-1]
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring_pts = np.stack([np.sin(t) * np.cos(p), np.cos(t), -np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    pts = np.vstack([[0, 1, 0], ring_pts, [0, -1, 0]]) * radius
    top, bottom = 0, len(pts) - 1
    idx = 1 + np.arange((rings - 1) * segments).reshape(rings - 1, segments)
    nxt = np.roll(idx, -1, axis=1)
    tris = [np.stack([np.full(segments, top), idx[0], nxt[0]], 1)]
    a, b, c, d = idx[:-1], nxt[:-1], idx[1:], nxt[1:]
    tris += [np.stack([a, c, d], -1).reshape(-1, 3), np.stack([a, d, b], -1).reshape(-1, 3)]
    tris.append(np.stack([idx[-1], np.full(segments, bottom), nxt[-1]], 1))
    return Mesh.triangles(pts, np.vstack(tris), normals=pts / radius)


def cube(size: float = 1.0) -> Mesh:
    """The cube [−size/2, size/2]³ as six quads, counter-clockwise seen from outside."""
    h = size / 2
    pts = [(x, y, z) for x in (-h, h) for y in (-h, h) for z in (-h, h)]
    ix = {p: i for i, p in enumerate(pts)}

    def v(x, y, z):
        return ix[(x * h, y * h, z * h)]
    faces = [
        (v(1, -1, -1), v(1, 1, -1), v(1, 1, 1), v(1, -1, 1)),     # x = +h
        (v(-1, -1, -1), v(-1, -1, 1), v(-1, 1, 1), v(-1, 1, -1)),  # x = −h
        (v(-1, 1, -1), v(-1, 1, 1), v(1, 1, 1), v(1, 1, -1)),     # y = +h
        (v(-1, -1, -1), v(1, -1, -1), v(1, -1, 1), v(-1, -1, 1)),  # y = −h
        (v(-1, -1, 1), v(1, -1, 1), v(1, 1, 1), v(-1, 1, 1)),     # z = +h
        (v(-1, -1, -1), v(-1, 1, -1), v(1, 1, -1), v(1, -1, -1)),  # z = −h
    ]
    return Mesh.from_faces(pts, faces, names=("x+", "x-", "y+", "y-", "z+", "z-"))


def torus(segments: int = 48, rings: int = 24, major: float = 1.0, minor: float = 0.4) -> Mesh:
    """A torus around the y axis: ``segments`` around the big circle, ``rings`` around the tube."""
    segments, rings = max(3, int(segments)), max(3, int(rings))
    u = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    v = np.linspace(0, 2 * np.pi, rings, endpoint=False)
    U, V = np.meshgrid(u, v, indexing="ij")
    r = major + minor * np.cos(V)
    pts = np.stack([r * np.cos(U), minor * np.sin(V), -r * np.sin(U)], -1).reshape(-1, 3)
    centre = np.stack([major * np.cos(U), 0 * U, -major * np.sin(U)], -1).reshape(-1, 3)
    idx = np.arange(segments * rings).reshape(segments, rings)
    a, b = idx, np.roll(idx, -1, axis=0)
    c, d = np.roll(idx, -1, axis=1), np.roll(b, -1, axis=1)
    tris = np.vstack([np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)])
    return Mesh.triangles(pts, tris, normals=(pts - centre) / minor)


# What a frame costs, measured with /usr/bin/time on `cgsolve render` (torus:1024x512 at 64² for
# triangles; sphere:128x64 with Phong at 4096², cube at 8192² for pixels, shading and the PNG
# written in blocks): about 41 bytes per pixel (134 before the blocks) and 225 per triangle,
# beyond a fixed ~210 MB; 48 leaves a margin.
BYTES_PER_PIXEL = 48
BYTES_PER_TRIANGLE = 225
MAX_RENDER_BYTES = 3 * 2**30          # refuse a frame that would need more than 3 GiB


def check_render_memory(size: tuple | None, triangles: int) -> None:
    """Refuse, before any work, a frame (W x H pixels, or None: the mesh alone) whose buffers
    would pass MAX_RENDER_BYTES."""
    width, height = size or (0, 0)
    if size is not None and (width < 1 or height < 1):
        raise RenderError(f"image size must be at least 1 x 1, got {width} x {height}")
    need = width * height * BYTES_PER_PIXEL + triangles * BYTES_PER_TRIANGLE
    if need > MAX_RENDER_BYTES:
        what = [f"{width} x {height} pixels"] if size else []
        what += [f"{triangles:,} triangles"] if triangles else []
        raise RenderError(f"{' with '.join(what)} would need about "
                          f"{need / 2**30:.1f} GiB of memory (limit {MAX_RENDER_BYTES / 2**30:.0f} GiB): "
                          "use a smaller --size or a coarser mesh")


def builtin_mesh(spec: str) -> Mesh:
    """``sphere``, ``sphere:32x16``, ``cube``, ``torus``, ``torus:48x24`` (detail: segments x rings)."""
    name, _, detail = spec.partition(":")
    nums: list[int] = []
    if detail:
        try:
            nums = [int(t) for t in detail.lower().split("x")]
        except ValueError:
            raise RenderError(f"{spec}: the detail is SEGMENTSxRINGS, e.g. sphere:32x16") from None
        if any(n < 2 or n > 4096 for n in nums) or len(nums) > 2:
            raise RenderError(f"{spec}: detail must be one or two numbers from 2 to 4096")
        segments, rings = (nums + nums)[:2]
        check_render_memory(None, 2 * segments * rings)    # the mesh alone, before it is built
    if name == "sphere":
        return uv_sphere(*nums)
    if name == "torus":
        return torus(*nums)
    if name == "cube":
        if nums:
            raise RenderError("cube takes no detail")
        return cube()
    raise RenderError(f"unknown mesh {spec!r}: expected a .toml problem, an .obj file, sphere, cube or torus")


def load_obj(path: str | Path) -> Mesh:
    """A Wavefront OBJ file: ``v`` and ``f`` lines (``f 1/2/3 …``, negative indices allowed);
    ``vn`` normals are used when every vertex of every face names one consistently."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as err:
        raise RenderError(f"{path}: cannot read: {err.strerror}") from None
    verts: list[list[float]] = []
    vnormals: list[list[float]] = []
    faces: list[list[int]] = []
    face_vn: list[list[int | None]] = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        parts = line.split("#", 1)[0].split()
        if not parts:
            continue
        tag, args = parts[0], parts[1:]
        where = f"{path}: line {lineno}"
        if tag in ("v", "vn"):
            if len(args) < 3:
                raise RenderError(f"{where}: {tag} needs three coordinates")
            try:
                xyz = [float(a) for a in args[:3]]
            except ValueError:
                raise RenderError(f"{where}: {tag} coordinates must be numbers, got {' '.join(args[:3])!r}") from None
            if not all(math.isfinite(c) for c in xyz):
                raise RenderError(f"{where}: {tag} has a coordinate that is not a finite number (NaN or inf)")
            (verts if tag == "v" else vnormals).append(xyz)
        elif tag == "f":
            if len(args) < 3:
                raise RenderError(f"{where}: a face needs at least 3 vertices")
            idx, nidx = [], []
            for a in args:
                fields = a.split("/")
                try:
                    i = int(fields[0])
                    n = int(fields[2]) if len(fields) > 2 and fields[2] else None
                except ValueError:
                    raise RenderError(f"{where}: bad face vertex {a!r}") from None
                i = i - 1 if i > 0 else len(verts) + i
                if not 0 <= i < len(verts):
                    raise RenderError(f"{where}: vertex index {fields[0]} out of range (1…{len(verts)})")
                if n is not None:
                    n = n - 1 if n > 0 else len(vnormals) + n
                    if not 0 <= n < len(vnormals):
                        raise RenderError(f"{where}: normal index {fields[2]} out of range")
                idx.append(i)
                nidx.append(n)
            faces.append(idx)
            face_vn.append(nidx)
    if not faces:
        raise RenderError(f"{path}: no faces")
    normals = None
    if vnormals and all(n is not None for f in face_vn for n in f):
        table: dict[int, int] = {}
        consistent = True
        for f, nf in zip(faces, face_vn):
            for i, n in zip(f, nf):
                consistent &= table.setdefault(i, n) == n
        if consistent:
            normals = np.zeros((len(verts), 3))
            for i, n in table.items():
                normals[i] = vnormals[n]
    return Mesh.from_faces(verts, faces, normals=normals)


# --- cameras ---------------------------------------------------------------------------------

def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    n = float(np.sqrt(v @ v))
    if not n > 0:
        raise RenderError("a camera direction is the zero vector")
    return v / n


def window_matrix(W: int, H: int) -> np.ndarray:
    """Normalized device coordinates → homogeneous window coordinates (y down, depth 0…1)."""
    return np.array([[W / 2, 0, 0, W / 2], [0, -H / 2, 0, H / 2], [0, 0, 0.5, 0.5], [0, 0, 0, 1.0]])


@dataclass(frozen=True)
class Camera:
    """Eye, look-at point and up vector; ``projection`` "perspective" (``fov`` degrees, vertical)
    or "orthographic" (``height`` world units seen vertically); near and far planes."""

    eye: tuple
    target: tuple
    up: tuple = (0.0, 1.0, 0.0)
    projection: str = "perspective"
    fov: float = 45.0
    height: float = 2.0
    near: float = 0.1
    far: float = 100.0

    @property
    def parallel(self) -> bool:
        return self.projection == "orthographic"

    @property
    def direction(self) -> np.ndarray:
        """The viewing direction (from the eye toward the target), unit."""
        return _unit(np.subtract(self.target, self.eye))

    def view(self) -> np.ndarray:
        f = self.direction
        s = np.cross(f, _unit(self.up))
        if not np.linalg.norm(s) > 1e-12:
            raise RenderError("the camera's up vector is parallel to its viewing direction")
        s = s / np.linalg.norm(s)
        u = np.cross(s, f)
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = s, u, -f
        m[:3, 3] = -m[:3, :3] @ np.asarray(self.eye, dtype=np.float64)
        return m

    def projection_matrix(self, aspect: float) -> np.ndarray:
        n, f = self.near, self.far
        if not 0 < n < f if not self.parallel else not n < f:
            raise RenderError(f"bad near/far planes: {n}, {f}")
        if self.parallel:
            t = self.height / 2
            r = t * aspect
            return np.array([[1 / r, 0, 0, 0], [0, 1 / t, 0, 0],
                             [0, 0, -2 / (f - n), -(f + n) / (f - n)], [0, 0, 0, 1.0]])
        t = 1 / math.tan(math.radians(self.fov) / 2)
        return np.array([[t / aspect, 0, 0, 0], [0, t, 0, 0],
                         [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)], [0, 0, -1.0, 0]])

    def matrix(self, W: int, H: int) -> np.ndarray:
        return window_matrix(W, H) @ self.projection_matrix(W / H) @ self.view()


@dataclass(frozen=True)
class ScreenCamera:
    """The course's parallel view along +z: window (ox + s·x, oy − s·y), depth (z − z0)·k."""

    scale: float
    ox: float
    oy: float
    z0: float = 0.0
    zscale: float = 1.0

    parallel = True
    eye = None

    @property
    def direction(self) -> np.ndarray:
        return np.array([0.0, 0.0, 1.0])

    def matrix(self, W: int, H: int) -> np.ndarray:
        s = self.scale
        return np.array([[s, 0, 0, self.ox], [0, -s, 0, self.oy],
                         [0, 0, self.zscale, -self.z0 * self.zscale], [0, 0, 0, 1.0]])

    def to_window(self, x, y) -> tuple:
        return self.ox + self.scale * x, self.oy - self.scale * y


# --- lights and the scene --------------------------------------------------------------------

@dataclass(frozen=True)
class Light:
    """``direction`` toward the light (or along its rays, by convention) for a far light,
    or ``position`` for a point light."""

    intensity: float
    direction: tuple | None = None
    position: tuple | None = None


@dataclass(frozen=True)
class Specular:
    """k_s (R·V)^s; ``viewer`` a direction toward the viewer, or ``viewer_position`` a point."""

    ks: float
    shininess: int
    viewer: tuple | None = None
    viewer_position: tuple | None = None


@dataclass(frozen=True, eq=False)
class Scene:
    """Everything a picture needs. ``painter``: (face index, piece vertices) in drawing order,
    from the solver's depth sort (splits included); ``probes``: name → world point to read back;
    ``face_points``: the surface point a point light is evaluated at per face (default centroid)."""

    mesh: Mesh
    camera: Camera | ScreenCamera
    size: tuple = (256, 256)
    lights: tuple = ()
    kd: float = 1.0
    ambient: tuple | None = None
    specular: Specular | None = None
    conventions: Mapping = field(default_factory=lambda: dict(DEFAULT_CONVENTIONS))
    cull: bool = True
    hidden: str = "zbuffer"
    shading: str = "flat"
    painter: tuple | None = None
    probes: Mapping = field(default_factory=dict)
    face_points: np.ndarray | None = None
    title: str = ""
    notes: tuple = ()

    def convention(self, name: str):
        return self.conventions.get(name, DEFAULT_CONVENTIONS.get(name))
