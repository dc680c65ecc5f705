"""Finding 3: flat, Gouraud and Phong shading of a sphere as its tessellation grows, against a
per-pixel Lambert reference on the true sphere.

The renderer draws a UV sphere of radius 1 (``uv_sphere(s, s/2)``: vertices on the sphere, the
sphere's own normals at the vertices) with an orthographic camera looking down −z, one far light
and kd = 1. The reference at a pixel is Lambert's law on the true sphere under the pixel's centre
(X, Y): n = (X, Y, √(1 − X² − Y²)), I = kd·Il·max(0, n·L), computed in float64; a sample of pixels
is also computed exactly (sympy) to show the reference's own error. Errors are taken over the
pixels both the mesh and the true sphere cover (the faceted silhouette lies inside the circle).
"""

from __future__ import annotations

import time

import numpy as np
import sympy as sp

from solver.raster import Camera, Light, Scene, render, uv_sphere

SIZE = 256
LIGHT = (1.0, 1.0, 2.0)                 # toward the light
SEGMENTS = (8, 16, 32, 64, 128, 256)
HALF_HEIGHT = 1.2                        # the camera sees [−1.2, 1.2]² (square image)


def pixel_centres(W: int, H: int):
    px = (np.arange(W) + 0.5 - W / 2) / (W / 2) * HALF_HEIGHT
    py = (H / 2 - (np.arange(H) + 0.5)) / (H / 2) * HALF_HEIGHT
    return np.meshgrid(px, py)                                      # X, Y per pixel (rows by y)


def reference(W: int, H: int):
    X, Y = pixel_centres(W, H)
    r2 = X * X + Y * Y
    inside = r2 < 1
    Z = np.sqrt(np.where(inside, 1 - r2, 0))
    L = np.asarray(LIGHT) / np.linalg.norm(LIGHT)
    I = np.maximum(0.0, X * L[0] + Y * L[1] + Z * L[2])
    return np.where(inside, I, 0.0), inside


def exact_reference_error(W: int, H: int, samples: int = 12) -> float:
    """Max |float64 reference − exact| over a few pixels (sympy, pixel centres as rationals)."""
    ref, inside = reference(W, H)
    rows, cols = np.nonzero(inside)
    pick = np.linspace(0, len(rows) - 1, samples).astype(int)
    Lx, Ly, Lz = (sp.nsimplify(c) for c in LIGHT)
    norm = sp.sqrt(Lx ** 2 + Ly ** 2 + Lz ** 2)
    h = sp.Rational(HALF_HEIGHT).limit_denominator(1000)
    worst = 0.0
    for k in pick:
        j, i = int(rows[k]), int(cols[k])
        X = (sp.Integer(2 * i + 1) - W) / W * h
        Y = (H - sp.Integer(2 * j + 1)) / H * h
        exact = sp.Max(0, (X * Lx + Y * Ly + sp.sqrt(1 - X ** 2 - Y ** 2) * Lz) / norm)
        worst = max(worst, abs(float(sp.N(exact - sp.Float(ref[j, i], 20), 30))))
    return worst


def scene_of(segments: int, shading: str) -> Scene:
    camera = Camera((0.0, 0.0, 3.0), (0.0, 0.0, 0.0), projection="orthographic", height=2 * HALF_HEIGHT)
    return Scene(uv_sphere(segments, max(2, segments // 2)), camera, size=(SIZE, SIZE),
                 lights=(Light(1.0, direction=LIGHT),), kd=1.0, shading=shading)


def best_time(fn, repeat: int = 3) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def run(log=print) -> dict:
    ref, inside = reference(SIZE, SIZE)
    rows = []
    for segments in SEGMENTS:
        for shading in ("flat", "gouraud", "phong"):
            scene = scene_of(segments, shading)
            frame = render(scene)
            both = inside & (frame.owner >= 0)
            diff = (frame.image - ref)[both]
            t = best_time(lambda: render(scene))
            rows.append({"segments": segments, "triangles": scene.mesh.face_count, "shading": shading,
                         "rmse": float(np.sqrt(np.mean(diff ** 2))), "max": float(np.abs(diff).max()),
                         "pixels": int(both.sum()), "ms": t * 1e3})
    log(f"  finding 3: {len(rows)} renders")
    return {"rows": rows, "size": SIZE, "light": LIGHT, "reference_error": exact_reference_error(SIZE, SIZE)}
