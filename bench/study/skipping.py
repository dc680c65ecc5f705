"""Finding 4: skipping what is not needed.

- one part asked against all parts (the solver computes a part's dependencies only);
- back-face culling on a closed mesh (half the faces never reach coverage);
- no depth buffer when the painter's order is exact (triangles listed far to near);
- nothing rasterized for a question that needs no picture.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from sympy.core.cache import clear_cache

from solver import load_problem, solve
from solver.raster import Camera, Light, Mesh, Scene, ScreenCamera, render, uv_sphere
from solver.raster.problems import needs_picture, scene_from_problem

ROOT = Path(__file__).resolve().parents[2]
ONE_PART = (("zbuffer-three-triangles-16", "plane.T1"), ("depthsort-slides-scene", "key.T"),
            ("gouraud-mesh-two-faces", "vertex_normal.A"), ("backface-cube-face-table", "faces.x=1.status"),
            ("phong-quad", "N_M"))


def best(fn, repeat: int = 5, clear: bool = False) -> float:
    fn()
    times = []
    for _ in range(repeat):
        if clear:
            clear_cache()          # sympy's cache: a repeated problem would otherwise be free
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def one_part_rows():
    rows = []
    for pid, part in ONE_PART:
        p = load_problem(ROOT / "problems" / f"{pid}.toml")
        for exact in (True, False):
            t_all = best(lambda: solve(p, exact=exact, ask=["*"]), clear=True)
            t_one = best(lambda: solve(p, exact=exact, ask=[part]), clear=True)
            rows.append({"problem": pid, "title": dict(p.title), "part": part, "path": "exact" if exact else "bounded float",
                         "all_ms": t_all * 1e3, "one_ms": t_one * 1e3})
    return rows


def far_to_near_triangles(rng, n: int, W: int) -> Scene:
    """n random triangles in window coordinates, listed far to near (so the listed order is an
    exact painter's order), a mesh-like load covering the image about twice."""
    r = np.sqrt(2.0 * W * W / n / 0.23)
    c = rng.uniform(0, W, (n, 1, 2))
    ang = rng.uniform(0, 2 * np.pi, (n, 3))
    xy = c + np.stack([np.cos(ang), np.sin(ang)], -1) * (r * np.sqrt(rng.uniform(0, 1, (n, 3))))[..., None]
    z = np.repeat(np.linspace(0.9, 0.1, n)[:, None], 3, axis=1)
    pts = np.concatenate([np.clip(xy, 0, W), z[..., None]], -1).reshape(-1, 3)
    pts[:, 1] *= -1
    mesh = Mesh.triangles(pts, np.arange(len(pts)).reshape(-1, 3))
    return Scene(mesh, ScreenCamera(1.0, 0.0, 0.0), size=(W, W), cull=False, ambient=(1.0, 1.0))


def run(log=print) -> dict:
    out = {"one_part": one_part_rows()}
    sphere = Scene(uv_sphere(256, 128), Camera((0.0, 0.0, 3.0), (0, 0, 0), fov=45.0), size=(512, 512),
                   lights=(Light(1.0, direction=(1.0, 1.0, 2.0)),))
    on = best(lambda: render(sphere, cull_faces=True, shading="flat"))
    off = best(lambda: render(sphere, cull_faces=False, shading="flat"))
    same = bool((render(sphere, cull_faces=True, shading="flat").owner
                 == render(sphere, cull_faces=False, shading="flat").owner).all())
    out["culling"] = {"triangles": sphere.mesh.face_count, "on_ms": on * 1e3, "off_ms": off * 1e3, "same": same}
    scene = far_to_near_triangles(np.random.default_rng(7), 10_000, 512)
    zb = best(lambda: render(scene, hidden="zbuffer"))
    none = best(lambda: render(scene, hidden="none"))
    same = bool((render(scene, hidden="zbuffer").owner == render(scene, hidden="none").owner).all())
    out["painter"] = {"triangles": 10_000, "zbuffer_ms": zb * 1e3, "none_ms": none * 1e3, "same": same}
    vec = load_problem(ROOT / "problems" / "vectors-slides-operations.toml")
    zbp = load_problem(ROOT / "problems" / "zbuffer-three-triangles-16.toml")
    out["no_picture"] = {"decide_us": best(lambda: needs_picture(vec)) * 1e6,
                         "needs": needs_picture(vec),
                         "figure_ms": best(lambda: render(scene_from_problem(zbp))) * 1e3}
    log("  finding 4: done")
    return out
